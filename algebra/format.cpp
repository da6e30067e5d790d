// House-style printers for exact expressions and values (docs/HOUSE-STYLE.md).
#include "algebra/format.h"

#include "algebra/exact.h"
#include "algebra/exact_zero.h"
#include "algebra/quaternion.h"
#include "common/error.h"

#include <ginac/ginac.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hamilton {

using namespace GiNaC;

Formula& Formula::operator+=(const Formula& o) {
    text += o.text;
    latex += o.latex;
    return *this;
}

namespace {

enum class Style { text, latex };

std::string print(const ex& e, Style s);

std::string str(const numeric& n) {
    if (n.is_integer() && abs(n) < numeric(1000000000000L)) return std::to_string(n.to_long());  // the common case, without a stream
    std::ostringstream os;
    os << n;
    return os.str();
}

std::string print_rational(const numeric& n, Style s) {
    if (n.is_integer()) return str(n);
    const std::string sign = n.is_negative() ? "-" : "";
    const numeric a = abs(n);
    if (s == Style::text) return sign + str(a.numer()) + "/" + str(a.denom());
    return sign + "\\frac{" + str(a.numer()) + "}{" + str(a.denom()) + "}";
}

bool is_prime_radical(const ex& e) {
    return is_a<power>(e) && is_a<numeric>(e.op(0)) && ex_to<numeric>(e.op(0)).is_pos_integer() &&
           e.op(1).is_equal(numeric(1, 2));
}

/// A double for ordering terms and reading a single term's sign. Sums, products and
/// rational powers of rationals are evaluated in machine arithmetic (the printers ask this
/// of every term); anything else (π, functions) goes through CLN with approx().
double quick_value(const ex& e) {
    if (is_a<numeric>(e)) {
        const numeric& n = ex_to<numeric>(e);
        if (n.is_rational()) return n.to_double();
    } else if (is_a<power>(e) && is_a<numeric>(e.op(0)) && is_a<numeric>(e.op(1))) {
        const numeric &b = ex_to<numeric>(e.op(0)), &x = ex_to<numeric>(e.op(1));
        if (b.is_rational() && b.is_positive() && x.is_rational()) return std::pow(b.to_double(), x.to_double());
    } else if (is_a<mul>(e) || is_a<add>(e)) {
        const bool product = is_a<mul>(e);
        double v = product ? 1 : 0;
        for (std::size_t i = 0; i < e.nops(); ++i) {
            const double f = quick_value(e.op(i));
            if (std::isnan(f)) return approx(e);
            v = product ? v * f : v + f;
        }
        return v;
    }
    return approx(e);
}

/// A product split for display: rational coefficient, one combined radicand of the
/// √p factors, the other factors upstairs and downstairs.
struct Term {
    numeric coeff = 1;
    numeric radicand = 1;
    exvector up, down;
};

Term split_term(const ex& e) {
    Term t;
    const exvector factors = factors_of(e);
    for (const ex& f : factors) {
        if (is_a<numeric>(f) && ex_to<numeric>(f).is_rational())
            t.coeff *= ex_to<numeric>(f);
        else if (is_prime_radical(f))
            t.radicand *= ex_to<numeric>(f.op(0));
        else if (is_a<power>(f) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_negative())
            t.down.push_back(pow(f.op(0), -f.op(1)));
        else if (is_a<add>(f) && quick_value(f) < 0) {
            // a bracket reads with its larger terms positive: -(3√2 − √6), not +(√6 − 3√2)
            t.coeff = -t.coeff;
            t.up.push_back(expand(-f));
        } else
            t.up.push_back(f);
    }
    // GiNaC orders factors by hash; a lecturer writes the roots first and the functions
    // last, the same way in every term: ⁷√2 cos(2π/7), never cos(2π/7) ⁷√2 beside it
    // (and a bracketed sum of coefficients before the radicals it multiplies)
    const auto rank = [](const ex& f) {
        return is_a<function>(f) ? 3 : is_a<power>(f) && is_a<numeric>(f.op(0)) ? 0 : is_a<add>(f) ? 1 : 2;
    };
    // within a rank by the printed text: GiNaC's own order hashes type addresses, so it changes
    // from one run to the next, and √(2−√2)·√(10+2√5) came out either way round
    if (t.up.size() > 1) {
        std::vector<std::pair<int, std::string>> keys;
        for (const ex& f : t.up) keys.emplace_back(rank(f), print(f, Style::text));
        std::vector<std::size_t> order(t.up.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
        exvector sorted;
        for (std::size_t i : order) sorted.push_back(t.up[i]);
        t.up = std::move(sorted);
    }
    return t;
}

std::string print_factor(const ex& f, Style s) {
    const bool tx = s == Style::text;
    if (f.is_equal(Pi)) return tx ? "pi" : "\\pi";
    if (is_a<power>(f)) {
        const ex b = f.op(0), x = f.op(1);
        if (x.is_equal(numeric(1, 2))) return tx ? "sqrt(" + print(b, s) + ")" : "\\sqrt{" + print(b, s) + "}";
        if (is_a<numeric>(x) && ex_to<numeric>(x).is_rational() && ex_to<numeric>(x).numer() == 1) {
            const std::string k = str(ex_to<numeric>(x).denom());
            // 2^(1/7) as a lecturer types it; brackets only where the base needs them, (1/2)^(1/7)
            const bool bare = (is_a<numeric>(b) && ex_to<numeric>(b).is_pos_integer()) || is_a<symbol>(b);
            const std::string base = bare ? print(b, s) : "(" + print(b, s) + ")";
            return tx ? base + "^(1/" + k + ")" : "\\sqrt[" + k + "]{" + print(b, s) + "}";
        }
        const bool simple_base = is_a<numeric>(b) || is_a<symbol>(b) || is_a<constant>(b);
        const std::string base = simple_base ? print(b, s) : (tx ? "(" + print(b, s) + ")" : "\\left(" + print(b, s) + "\\right)");
        return tx ? base + "^(" + print(x, s) + ")" : base + "^{" + print(x, s) + "}";
    }
    if (is_a<function>(f)) {
        const std::string name = ex_to<function>(f).get_name();
        std::string args;
        for (std::size_t i = 0; i < f.nops(); ++i) args += (i ? ", " : "") + print(f.op(i), s);
        if (tx) return name + "(" + args + ")";
        if (name == "atan") return "\\tan^{-1}\\left(" + args + "\\right)";
        if (name == "cos" || name == "sin" || name == "tan" || name == "exp")
            return "\\" + name + "\\left(" + args + "\\right)";
        return "\\operatorname{" + name + "}\\left(" + args + "\\right)";
    }
    if (is_a<add>(f)) return tx ? "(" + print(f, s) + ")" : "\\left(" + print(f, s) + "\\right)";
    std::ostringstream os;
    os << f;
    return os.str();
}

/// |coefficient| × factors of one term, with the denominator `den` (≥ 1) below.
std::string print_magnitude(const Term& t, const numeric& den, Style s) {
    const bool tx = s == Style::text;
    const numeric c = abs(t.coeff) * den;  // scaled coefficient; den is the term's common denominator
    std::vector<std::string> up;
    if (t.radicand != 1) up.push_back(tx ? "sqrt(" + str(t.radicand) + ")" : "\\sqrt{" + str(t.radicand) + "}");
    for (const ex& f : t.up) up.push_back(print_factor(f, s));
    std::string num;
    const numeric cn = c.numer();
    numeric cd = c.denom() * 1;
    if (cn != 1 || up.empty()) num = str(cn);
    for (const auto& u : up) num += (num.empty() ? "" : (tx ? "*" : " ")) + u;
    if (!tx && num.size() > 1 && std::isdigit(static_cast<unsigned char>(num[0])) && !up.empty() && cn != 1) {
        // "3 \sqrt{2}" reads better as "3\sqrt{2}"
        num.erase(num.find(' '), 1);
    }
    std::vector<std::string> down;
    if (cd != 1) down.push_back(str(cd));
    for (const ex& f : t.down) down.push_back(print_factor(f, s));
    if (down.empty()) return num;
    std::string d;
    for (const auto& x : down) d += (d.empty() ? "" : (tx ? "*" : " ")) + x;
    if (tx) return num + "/" + (down.size() > 1 ? "(" + d + ")" : d);
    return "\\frac{" + num + "}{" + d + "}";
}

int term_rank(const Term& t) {
    if (t.up.empty() && t.down.empty()) return t.radicand == 1 ? 0 : 1;
    return 2;
}

/// The terms of a sum in print order, over their common denominator: split and sorted once
/// for both styles.
struct SortedSum {
    std::vector<Term> terms;  ///< coefficients scaled by den (integers)
    numeric den = 1;
};

/// The terms of a sum that share their nested radicals or functions, their coefficients (rationals and √p)
/// summed in one bracket: ((3√2 + √6)√(2+√2) + (√6 − √2)√(2−√2))/16, the table values a
/// lecturer multiplies, where the expanded sum has four terms. Every term of every answer is
/// written this one way; display_form() has taken coefficients under a root only where the
/// radicand stays as short.
ex group_shared_radicals(const ex& e) {
    std::vector<std::pair<ex, ex>> groups;  // radical part → sum of coefficients, in first-seen order
    std::vector<int> counts;
    exvector others;
    for (const ex& t : e) {
        ex part = 1, coefficient = 1;
        bool atoms = false;  // a nested radical or a function among the factors
        for (const ex& f : factors_of(t)) {
            if ((is_a<numeric>(f) && ex_to<numeric>(f).is_rational()) || is_prime_radical(f)) {
                coefficient *= f;
            } else {
                part *= f;
                atoms = atoms || is_nested_root(f) || is_a<function>(f);
            }
        }
        if (!atoms) {
            others.push_back(t);
            continue;
        }
        const auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first.is_equal(part); });
        if (it == groups.end()) {
            groups.emplace_back(part, coefficient);
            counts.push_back(1);
        } else {
            it->second += coefficient;
            ++counts[static_cast<std::size_t>(it - groups.begin())];
        }
    }
    if (std::none_of(counts.begin(), counts.end(), [](int c) { return c > 1; })) return e;
    ex out = add(others);
    for (std::size_t g = 0; g < groups.size(); ++g) {
        const ex coefficient = expand(groups[g].second);
        if (counts[g] < 2 || !is_a<add>(coefficient)) {
            out += coefficient * groups[g].first;
            continue;
        }
        // the bracket's content outside it, with its sign when every term is negative
        numeric num = 0, den = 1;
        bool all_negative = true;
        for (const ex& t : coefficient) {
            const numeric c = split_term(t).coeff;
            num = gcd(num, c.numer());
            den = lcm(den, c.denom());
            all_negative = all_negative && c.is_negative();
        }
        const numeric content = (all_negative ? -num : num) / den;
        out += content * (expand(coefficient / content) * groups[g].first);
    }
    return out;
}

SortedSum sort_terms(const ex& e) {
    std::vector<std::pair<Term, double>> terms;
    numeric den = 1;
    for (const ex& op : e) {
        Term t = split_term(op);
        den = lcm(den, t.coeff.denom());
        terms.emplace_back(std::move(t), quick_value(op));
    }
    std::stable_sort(terms.begin(), terms.end(), [](const auto& a, const auto& b) {
        const bool na = a.first.coeff.is_negative(), nb = b.first.coeff.is_negative();
        if (na != nb) return !na;
        if (term_rank(a.first) != term_rank(b.first)) return term_rank(a.first) < term_rank(b.first);
        return std::fabs(a.second) > std::fabs(b.second);
    });
    SortedSum out;
    out.den = den;
    for (auto& [t, v] : terms) {
        t.coeff *= den;
        out.terms.push_back(std::move(t));
    }
    return out;
}

/// True if every term of the sum is negative (positive terms sort first, so the first tells).
bool all_negative(const SortedSum& sum) { return !sum.terms.empty() && sum.terms.front().coeff.is_negative(); }

std::string render_sum(const SortedSum& sum, Style s) {
    const bool tx = s == Style::text;
    // a fraction whose numerator is all minus signs is written with its sign in front,
    // as a lecturer does: -(1 + √3)/4, not (-1 - √3)/4
    const bool sign_in_front = sum.den != 1 && all_negative(sum);
    std::string out;
    for (const Term& t : sum.terms) {
        const std::string mag = print_magnitude(t, 1, s);
        const bool minus = t.coeff.is_negative() != sign_in_front;
        if (out.empty())
            out = (minus ? "-" : "") + mag;
        else
            out += (minus ? " - " : " + ") + mag;
    }
    if (sum.den == 1) return out;
    const std::string sign = sign_in_front ? "-" : "";
    if (tx) return sign + "(" + out + ")/" + str(sum.den);
    return sign + "\\frac{" + out + "}{" + str(sum.den) + "}";
}

std::string print_sum(const ex& e, Style s) { return render_sum(sort_terms(e), s); }

std::string print(const ex& value, Style s) {
    const ex e = is_a<add>(value) ? group_shared_radicals(value) : value;
    if (is_a<numeric>(e)) {
        const numeric& n = ex_to<numeric>(e);
        if (n.is_rational()) return print_rational(n, s);
        std::ostringstream os;
        os << n;
        return os.str();
    }
    if (is_a<add>(e)) return print_sum(e, s);
    const Term t = split_term(e);
    return (t.coeff.is_negative() ? "-" : "") + print_magnitude(t, 1, s);
}

/// Both styles at once: a sum is split and ordered once, not once per style.
Formula print_both(const ex& value) {
    const ex e = is_a<add>(value) ? group_shared_radicals(value) : value;
    if (is_a<add>(e)) {
        const SortedSum sum = sort_terms(e);
        return {render_sum(sum, Style::text), render_sum(sum, Style::latex)};
    }
    if (is_a<numeric>(e)) return {print(e, Style::text), print(e, Style::latex)};
    const Term t = split_term(e);
    const std::string sign = t.coeff.is_negative() ? "-" : "";
    return {sign + print_magnitude(t, 1, Style::text), sign + print_magnitude(t, 1, Style::latex)};
}

/// True if the printed coefficient needs brackets before a unit (a sum, or a fraction in text).
bool needs_brackets(const ex& c, const std::string& printed, Style s) {
    if (is_a<add>(c)) return s == Style::text || printed.rfind("\\frac", 0) != 0;
    return s == Style::text && printed.find('/') != std::string::npos;
}

/// Σ cᵤ u over units ("", "i", "j", "k"): no zero terms (unless `full`), no "1i", no "+ -".
}  // namespace

Formula show_linear(const std::vector<std::pair<ex, Formula>>& terms, bool full) {
    Formula out;
    for (const auto& [c_raw, unit] : terms) {
        const ex c = display_form(c_raw);
        if (c.is_zero() && !full) continue;
        const bool scalar_sum = is_a<add>(c) && unit.text.empty() && unit.latex.empty();
        if (scalar_sum) {
            // a sum with no unit carries its own signs: -2 - 2*sqrt(3), bracketed after a term
            const Formula f = show(c);
            out = out.text.empty() ? f : out + Formula::same(" + ") + Formula("(" + f.text + ")", "\\left(" + f.latex + "\\right)");
            continue;
        }
        // a sum keeps its own signs inside its brackets, + (2 - 2*sqrt(3))i, unless all of
        // them are minus: then the term is subtracted, - (1 + sqrt(3))i
        // the sign as written, not the value's: 2^(1/7) cos(4π/7) is added, though negative
        // (negating it would print a second minus: "--cos(4π/7)")
        const ex written = is_a<add>(c) ? group_shared_radicals(c) : c;
        const bool negative = !c.is_zero() && (is_a<add>(written) ? all_negative(sort_terms(written))
                                                                  : split_term(written).coeff.is_negative());
        const ex m = negative ? canonical(-c) : c;
        Formula mag;
        const Formula printed = print_both(m);
        for (Style s : {Style::text, Style::latex}) {
            std::string p = s == Style::text ? printed.text : printed.latex;
            const std::string& u = s == Style::text ? unit.text : unit.latex;
            if (!u.empty()) {
                if (m.is_equal(1)) p.clear();
                else if (needs_brackets(m, p, s)) p = s == Style::text ? "(" + p + ")" : "\\left(" + p + "\\right)";
            }
            (s == Style::text ? mag.text : mag.latex) = p + u;
        }
        if (out.text.empty())
            out = negative ? Formula("-", "-") + mag : mag;
        else
            out += (negative ? Formula::same(" - ") : Formula::same(" + ")) + mag;
    }
    if (out.text.empty()) out = Formula::same("0");
    return out;
}

namespace {
Formula show_terms(const std::vector<std::pair<ex, std::string>>& terms, bool full) {
    std::vector<std::pair<ex, Formula>> t;
    for (const auto& [c, u] : terms) t.emplace_back(c, Formula::same(u));
    return show_linear(t, full);
}
}  // namespace

std::string text(const ex& e) { return print(display_form(e), Style::text); }
std::string latex(const ex& e) { return print(display_form(e), Style::latex); }
Formula show(const ex& e) {
    return print_both(is_a<numeric>(e) ? e : display_form(e));
}

Formula show(const Quaternion& q) {
    return show_terms({{q.w(), ""}, {q.x(), "i"}, {q.y(), "j"}, {q.z(), "k"}}, false);
}

Formula show_full(const Quaternion& q) {
    return show_terms({{q.w(), ""}, {q.x(), "i"}, {q.y(), "j"}, {q.z(), "k"}}, true);
}

Formula show_factored(const Quaternion& q) {
    numeric den = 1;
    for (const ex& c : q.components()) {
        const exvector terms = terms_of(c);
        for (const ex& t : terms) den = lcm(den, split_term(t).coeff.denom());
    }
    if (den == 1) return show(q);
    const Formula inner = show(q.scaled(den));
    const std::string d = str(den);
    return Formula("1/" + d + " (" + inner.text + ")", "\\frac{1}{" + d + "}\\left(" + inner.latex + "\\right)");
}

Formula show(const Value& v) {
    const auto& c = v.components;
    auto list = [&](const std::string& open, const std::string& close) {
        Formula inner;
        for (std::size_t i = 0; i < c.size(); ++i) inner += (i ? Formula::same(", ") : Formula()) + show(c[i]);
        // brackets grow round fractions; (3, 1, 2) stays as plain as it is
        const bool tall = inner.latex.find("\\frac") != std::string::npos;
        return Formula(open, tall ? "\\left" + open : open) + inner + Formula(close, tall ? "\\right" + close : close);
    };
    switch (v.kind) {
        case Kind::scalar: return show(c[0]);
        case Kind::complex: return show_terms({{c[0], ""}, {c[1], "i"}}, false);
        case Kind::quaternion: return show(Quaternion(c[0], c[1], c[2], c[3]));
        case Kind::point: return list("(", ")");
        case Kind::polar: {
            const Formula r = show(c[0]), t = show(c[1]);
            Formula out = c[0].is_equal(1) ? Formula() : r + Formula(" ", "");
            return out + Formula("(cos(" + t.text + ") + i sin(" + t.text + "))",
                                 "\\left(\\cos\\left(" + t.latex + "\\right) + i \\sin\\left(" + t.latex + "\\right)\\right)");
        }
        case Kind::matrix: {
            Formula out("[", "\\begin{pmatrix} ");
            for (int r = 0; r < 3; ++r) {
                out += Formula(r ? ", [" : "[", r ? " \\\\ " : "");
                for (int k = 0; k < 3; ++k)
                    out += (k ? Formula(", ", " & ") : Formula()) + show(c[3 * r + k]);
                out += Formula("]", "");
            }
            return out + Formula("]", " \\end{pmatrix}");
        }
    }
    throw InternalError("show(Value): unknown kind");
}

std::vector<std::string> component_texts(const Value& v) {
    std::vector<std::string> out;
    for (const ex& c : v.components) out.push_back(text(c));
    return out;
}

namespace {

/// Unicode that the solutions' prose uses, typeset as mathematics in any mode.
struct UnicodeMath {
    const char* utf8;
    const char* latex;
};
constexpr UnicodeMath kUnicodeMath[] = {
    {"\u2212", "\\ensuremath{-}"},       {"\u00d7", "\\ensuremath{\\times}"}, {"\u00b7", "\\ensuremath{\\cdot}"},
    {"\u03b8", "\\ensuremath{\\theta}"}, {"\u03b1", "\\ensuremath{\\alpha}"}, {"\u03c0", "\\ensuremath{\\pi}"},
    {"\u03c6", "\\ensuremath{\\varphi}"}, {"\u221a", "\\ensuremath{\\surd}"}, {"\u207b\u00b9", "\\ensuremath{^{-1}}"},
    {"\u00b2", "\\ensuremath{^2}"},      {"\u00b3", "\\ensuremath{^3}"},      {"\u2081", "\\ensuremath{_1}"},
    {"\u2082", "\\ensuremath{_2}"},      {"\u00b0", "\\ensuremath{^\\circ}"}, {"\u2032", "\\ensuremath{'}"},
    {"\u2260", "\\ensuremath{\\ne}"},    {"\u2192", "\\ensuremath{\\to}"},    {"\u2013", "--"},
    {"\u2014", "---"},                   {"\u2019", "'"},
    {"\u03c8", "\\ensuremath{\\psi}"},   {"\u03a9", "\\ensuremath{\\Omega}"}, {"\u03c1", "\\ensuremath{\\rho}"},
    {"\u207f", "\\ensuremath{^n}"},      {"\u2265", "\\ensuremath{\\ge}"},    {"\u2264", "\\ensuremath{\\le}"},
    {"\u2080", "\\ensuremath{_0}"},      {"\u2083", "\\ensuremath{_3}"},      {"\u00b1", "\\ensuremath{\\pm}"},
    {"\u2033", "\\ensuremath{''}"},      {"\u2026", "\\ldots{}"},           {"\u1d40", "\\ensuremath{^{T}}"},
};

}  // namespace

std::string latex_escape(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const unsigned char ch = static_cast<unsigned char>(s[i]);
        // a letter with a combining macron or hat: q̄ → \bar{q}, n̂ → \hat{n}
        if (std::isalpha(ch) && i + 2 < s.size() &&
            static_cast<unsigned char>(s[i + 1]) == 0xcc &&
            (static_cast<unsigned char>(s[i + 2]) == 0x84 || static_cast<unsigned char>(s[i + 2]) == 0x82)) {
            out += std::string(static_cast<unsigned char>(s[i + 2]) == 0x84 ? "\\ensuremath{\\bar{" : "\\ensuremath{\\hat{") +
                   static_cast<char>(ch) + "}}";
            i += 2;
            continue;
        }
        if (ch >= 0x80) {
            bool mapped = false;
            for (const auto& m : kUnicodeMath) {
                const std::size_t n = std::char_traits<char>::length(m.utf8);
                if (s.compare(i, n, m.utf8) == 0) {
                    out += m.latex;
                    i += n - 1;
                    mapped = true;
                    break;
                }
            }
            if (mapped) continue;
        }
        switch (ch) {
            case '\\': out += "\\textbackslash{}"; break;
            case '{': out += "\\{"; break;
            case '}': out += "\\}"; break;
            case '$': out += "\\$"; break;
            case '&': out += "\\&"; break;
            case '#': out += "\\#"; break;
            case '_': out += "\\_"; break;
            case '%': out += "\\%"; break;
            case '^': out += "\\^{}"; break;
            case '~': out += "\\~{}"; break;
            case '\n': case '\r': case '\t': out += ' '; break;
            default:
                if (ch < 0x20 || ch == 0x7f) break;  // control characters: dropped
                if (ch < 0x80) {
                    out += static_cast<char>(ch);
                    break;
                }
                {
                    // keep Latin-1 and Latin Extended-A (what utf8 inputenc + T1 typeset); else '?'
                    std::size_t len = (ch >> 5) == 0x6 ? 2 : (ch >> 4) == 0xe ? 3 : (ch >> 3) == 0x1e ? 4 : 0;
                    if (len == 0 || i + len > s.size()) { out += '?'; break; }
                    unsigned cp = len == 2 ? ch & 0x1f : len == 3 ? ch & 0x0f : ch & 0x07;
                    bool ok = true;
                    for (std::size_t k = 1; k < len; ++k) {
                        const unsigned char cc = static_cast<unsigned char>(s[i + k]);
                        if ((cc >> 6) != 0x2) ok = false;
                        cp = (cp << 6) | (cc & 0x3f);
                    }
                    if (ok && cp >= 0xc0 && cp <= 0x17f && cp != 0xd7 && cp != 0xf7)
                        out.append(s, i, len);
                    else
                        out += '?';
                    i += ok ? len - 1 : 0;
                }
        }
    }
    return out;
}

}  // namespace hamilton
