// Equivalence: kinds adapted, components proven equal exactly, decimals judged by the mode's rule.
#include "grader/equivalence.h"

#include "algebra/exact.h"
#include "algebra/exact_zero.h"
#include "algebra/turns.h"
#include "grader/decimal_rule.h"

#include <ginac/ginac.h>

#include <algorithm>
#include <cmath>

namespace hamilton {

using namespace GiNaC;

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
// The fast reject: values further apart than this (relative) are surely different.
// Only a rejection is ever taken from doubles; equality is always proven exactly.
constexpr double kRejectRelative = 1e-7;

double safe_approx(const ex& e) {
    try {
        return approx(e);
    } catch (const std::exception&) {
        return std::nan("");
    }
}

ex safe_canonical(const ex& e) {
    try {
        return canonical(e);
    } catch (const std::exception&) {
        return e;
    }
}

Operand make(Kind kind, std::vector<ex> exact, std::vector<double> approx) {
    Operand o;
    o.kind = kind;
    o.exact = std::move(exact);
    o.approx = std::move(approx);
    if (kind == Kind::polar) {
        o.magnitude = std::fabs(o.approx[0]);
    } else {
        double s = 0;
        for (double d : o.approx) s += d * d;
        o.magnitude = std::sqrt(s);
    }
    if (!std::isfinite(o.magnitude)) o.magnitude = 0;
    return o;
}

/// Could a and b be equal? False only when the doubles prove they are not.
bool maybe_equal(double a, double b) {
    if (std::isnan(a) || std::isnan(b)) return true;
    const double scale = std::max({1.0, std::fabs(a), std::fabs(b)});
    return std::fabs(a - b) <= kRejectRelative * scale;
}

/// The distance of a − b from the nearest multiple of 2π.
double angle_distance(double a, double b) {
    double d = a - b;
    d -= kTwoPi * std::nearbyint(d / kTwoPi);
    return std::fabs(d);
}

bool maybe_congruent(double a, double b) {
    if (std::isnan(a) || std::isnan(b)) return true;
    const double scale = std::max({1.0, std::fabs(a), std::fabs(b)});
    return angle_distance(a, b) <= kRejectRelative * scale;
}

/// Proven zero (the double may only reject).
bool proven_zero(const Operand& o, std::size_t i) {
    if (!std::isnan(o.approx[i]) && std::fabs(o.approx[i]) > 1e-9) return false;
    return is_zero_exactly(o.exact[i]) == Truth::yes;
}

ComponentMatch exact_match(const ex& g, double gd, const ex& e, double ed, bool& unproven) {
    if (maybe_equal(gd, ed)) {
        const Truth t = equal_exactly(g, e);
        if (t == Truth::yes) return ComponentMatch::equal;
        if (t == Truth::unknown) unproven = true;
    }
    if (ed != 0 && maybe_equal(gd, -ed) && equal_exactly(g, -e) == Truth::yes) return ComponentMatch::negated;
    return ComponentMatch::different;
}

ComponentMatch angle_match(const ex& g, double gd, const ex& e, double ed, bool& unproven) {
    if (maybe_congruent(gd, ed)) {
        const Truth t = angles_congruent(g, e);
        if (t == Truth::yes) return ComponentMatch::equal;
        if (t == Truth::unknown) unproven = true;
    }
    if (maybe_congruent(gd, -ed) && angles_congruent(g, -e) == Truth::yes) return ComponentMatch::negated;
    return ComponentMatch::different;
}

ComponentMatch approx_match(double gd, double ed, double allowance) {
    if (std::isnan(gd) || std::isnan(ed)) return ComponentMatch::different;
    if (std::fabs(gd - ed) <= allowance) return ComponentMatch::equal;
    if (std::fabs(ed) > allowance && std::fabs(gd + ed) <= allowance) return ComponentMatch::negated;
    return ComponentMatch::different;
}

ComponentMatch approx_angle_match(double gd, double ed, double allowance) {
    if (std::isnan(gd) || std::isnan(ed)) return ComponentMatch::different;
    if (angle_distance(gd, ed) <= allowance) return ComponentMatch::equal;
    if (angle_distance(gd, -ed) <= allowance) return ComponentMatch::negated;
    return ComponentMatch::different;
}

bool all_equal(const std::vector<ComponentMatch>& m) {
    return std::all_of(m.begin(), m.end(), [](ComponentMatch c) { return c == ComponentMatch::equal; });
}

bool angle_in_range(const ex& theta, ArgRange range) {
    try {
        return in_range(theta, range);
    } catch (const std::exception&) {
        return true;  // cannot be placed: the range is not held against the student
    }
}

/// The polar form as the complex number it denotes.
Operand polar_to_complex(const Operand& p) {
    const auto [c, s] = exact_cos_sin(p.exact[1]);
    std::vector<ex> exact = {safe_canonical(p.exact[0] * c), safe_canonical(p.exact[0] * s)};
    std::vector<double> d = {safe_approx(exact[0]), safe_approx(exact[1])};
    return make(Kind::complex, std::move(exact), std::move(d));
}

}  // namespace

Operand Operand::of(const Value& v) {
    std::vector<ex> exact;
    std::vector<double> d;
    exact.reserve(v.components.size());
    d.reserve(v.components.size());
    for (const ex& c : v.components) {
        exact.push_back(safe_canonical(c));
        d.push_back(safe_approx(exact.back()));
    }
    return make(v.kind, std::move(exact), std::move(d));
}

std::pair<ex, ex> exact_cos_sin(const ex& theta) {
    const ex t = safe_canonical(theta);
    if (t.has(Pi)) {
        const symbol s;
        const ex p = expand(t.subs(Pi == s));
        if (p.is_polynomial(s) && p.degree(s) == 1 && p.ldegree(s) >= 0) {
            const ex q = p.coeff(s, 1), rest = p.coeff(s, 0);
            if (is_a<numeric>(q) && ex_to<numeric>(q).is_rational() && !rest.has(s)) {
                const numeric qn = ex_to<numeric>(q);
                const auto cq = exact_cos_pi(qn), sq = exact_sin_pi(qn);
                if (cq && sq) {
                    if (rest.is_zero()) return {*cq, *sq};
                    const ex cr = exact_cos(rest), sr = exact_sin(rest);
                    return {safe_canonical(*cq * cr - *sq * sr), safe_canonical(*sq * cr + *cq * sr)};
                }
            }
        }
    }
    return {exact_cos(t), exact_sin(t)};
}

Truth angles_congruent(const ex& a, const ex& b) {
    ex d;
    try {
        d = canonical(a - b);
    } catch (const std::exception&) {
        return Truth::unknown;
    }
    if (auto q = rational_multiple_of_pi(d)) return (*q / 2).is_integer() ? Truth::yes : Truth::no;
    if (const Truth turns = is_whole_turns(d); turns != Truth::unknown) return turns;
    const auto [ca, sa] = exact_cos_sin(a);
    const auto [cb, sb] = exact_cos_sin(b);
    const Truth c = equal_exactly(ca, cb);
    if (c == Truth::no) return Truth::no;
    const Truth s = equal_exactly(sa, sb);
    if (s == Truth::no) return Truth::no;
    return (c == Truth::yes && s == Truth::yes) ? Truth::yes : Truth::unknown;
}

std::optional<Operand> adapt(const Operand& g, Kind want) {
    if (g.kind == want) return g;
    const auto pick = [&](Kind kind, std::initializer_list<int> idx) {
        std::vector<ex> exact;
        std::vector<double> d;
        for (int i : idx) {
            exact.push_back(i < 0 ? ex(0) : g.exact[static_cast<std::size_t>(i)]);
            d.push_back(i < 0 ? 0.0 : g.approx[static_cast<std::size_t>(i)]);
        }
        return make(kind, std::move(exact), std::move(d));
    };
    switch (want) {
    case Kind::quaternion:
        if (g.kind == Kind::complex) return pick(Kind::quaternion, {0, 1, -1, -1});
        if (g.kind == Kind::scalar) return pick(Kind::quaternion, {0, -1, -1, -1});
        if (g.kind == Kind::polar) return adapt(polar_to_complex(g), want);
        return std::nullopt;
    case Kind::complex:
        if (g.kind == Kind::scalar) return pick(Kind::complex, {0, -1});
        if (g.kind == Kind::polar) return polar_to_complex(g);
        if (g.kind == Kind::quaternion && proven_zero(g, 2) && proven_zero(g, 3))
            return pick(Kind::complex, {0, 1});
        return std::nullopt;
    case Kind::scalar:
        if (g.kind == Kind::complex && proven_zero(g, 1)) return pick(Kind::scalar, {0});
        if (g.kind == Kind::quaternion && proven_zero(g, 1) && proven_zero(g, 2) && proven_zero(g, 3))
            return pick(Kind::scalar, {0});
        if (g.kind == Kind::polar) return adapt(polar_to_complex(g), want);
        return std::nullopt;
    case Kind::point:
        if (g.kind == Kind::quaternion && proven_zero(g, 0)) return pick(Kind::point, {1, 2, 3});
        if (g.kind == Kind::complex && proven_zero(g, 0)) return pick(Kind::point, {1, -1, -1});
        if (g.kind == Kind::scalar && proven_zero(g, 0)) return pick(Kind::point, {-1, -1, -1});
        return std::nullopt;
    case Kind::polar:
    case Kind::matrix:
        return std::nullopt;
    }
    return std::nullopt;
}

double numeric_tolerance(double expected_component, const EquivalenceOptions& options) {
    if (options.tolerance) return *options.tolerance;
    return 0.001 * std::max(1.0, std::isnan(expected_component) ? 1.0 : std::fabs(expected_component));
}

AnswerDecimals AnswerDecimals::of(std::string_view typed, const DecimalUse& use) {
    AnswerDecimals out;
    if (!use.any) return out;
    try {
        for (const DecimalProbe& p : probe_decimals(typed)) {
            Literal l{p.half_unit, p.significant, p.delta, std::nullopt};
            if (p.moved) l.moved = Operand::of(p.nudged);
            out.literals.push_back(std::move(l));
        }
    } catch (const std::exception&) {
        out.literals.clear();
    }
    if (out.literals.empty()) out.literals.push_back(Literal{numeric(0), 0, numeric(1), std::nullopt});
    return out;
}

namespace {

/// How each literal moves component i of the answer g, taken as the expected kind.
std::vector<LiteralShift> shifts_of(const Operand& g, std::size_t i, const std::vector<std::optional<Operand>>& moved,
                                    const AnswerDecimals& decimals) {
    std::vector<LiteralShift> out;
    for (std::size_t l = 0; l < decimals.literals.size(); ++l) {
        const AnswerDecimals::Literal& lit = decimals.literals[l];
        LiteralShift s;
        s.half_unit = lit.half_unit;
        s.significant = lit.significant;
        s.delta = lit.delta;
        if (moved[l] && moved[l]->exact.size() == g.exact.size()) {
            s.known = true;
            s.shift = safe_canonical(moved[l]->exact[i] - g.exact[i]);
        }
        out.push_back(std::move(s));
    }
    return out;
}

/// Component i by the decimal rule: equal or negated within its tolerance, else different;
/// `unknown` set where the bound could not be decided. `tolerance` is what the rule gave.
ComponentMatch decimal_match(const ex& g, const ex& e, const ComponentTolerance& tolerance, bool angle,
                             bool& unknown) {
    const Truth t = within(g, e, tolerance.width, angle);
    if (t == Truth::yes) return ComponentMatch::equal;
    if (t == Truth::unknown) unknown = true;
    if (!e.is_zero() && within(g, -e, tolerance.width, angle) == Truth::yes) return ComponentMatch::negated;
    return ComponentMatch::different;
}

}  // namespace

namespace {

/// An answer of another kind: wrong_kind, and for a polar form asked, whether the answer is its
/// value written in Cartesian form.
Comparison wrong_kind(const Operand& answer, const Operand& expected) {
    Comparison c;
    c.outcome = Outcome::wrong_kind;
    if (expected.kind != Kind::polar) return c;
    const auto as_complex = adapt(answer, Kind::complex);
    if (!as_complex) return c;
    const Operand e = polar_to_complex(expected);
    bool unproven = false;
    c.same_value = true;
    for (std::size_t i = 0; i < 2; ++i)
        if (exact_match(as_complex->exact[i], as_complex->approx[i], e.exact[i], e.approx[i], unproven) != ComponentMatch::equal)
            c.same_value = false;
    return c;
}

/// What one comparison knows as it goes: the answer as the expected kind, and which of the
/// components are neither proven equal nor different.
struct Judging {
    const Operand& g;
    const Operand& expected;
    const EquivalenceOptions& options;
    bool polar;
    std::vector<bool> unknown_at;

    bool principal_ok() const { return !(polar && options.principal) || angle_in_range(g.exact[1], *options.principal); }
};

/// Every component compared exactly; undecided when nothing is proven different and
/// something is not proven equal.
void compare_exactly(Comparison& c, Judging& j) {
    const std::size_t n = j.expected.exact.size();
    c.components.resize(n);
    j.unknown_at.assign(n, false);
    bool any_unknown = false, proven_different = false;
    for (std::size_t i = 0; i < n; ++i) {
        bool u = false;
        c.components[i] = (j.polar && i == 1) ? angle_match(j.g.exact[i], j.g.approx[i], j.expected.exact[i], j.expected.approx[i], u)
                                              : exact_match(j.g.exact[i], j.g.approx[i], j.expected.exact[i], j.expected.approx[i], u);
        c.unproven = c.unproven || u;
        if (c.components[i] == ComponentMatch::equal) continue;
        j.unknown_at[i] = u && c.components[i] == ComponentMatch::different;
        if (j.unknown_at[i]) any_unknown = true;
        else proven_different = true;
    }
    c.undecided = any_unknown && !proven_different;
}

/// Numeric mode: an absolute tolerance per component, decimals or not (doubles: NaN and ∞
/// never match).
Comparison compare_numerically(Comparison c, const Judging& j) {
    const std::size_t n = j.expected.exact.size();
    std::vector<ComponentMatch> m = c.components;
    for (std::size_t i = 0; i < n; ++i) {
        if (m[i] == ComponentMatch::equal) continue;
        const double allowance = numeric_tolerance(j.expected.approx[i], j.options);
        m[i] = (j.polar && i == 1) ? approx_angle_match(j.g.approx[i], j.expected.approx[i], allowance)
                                   : approx_match(j.g.approx[i], j.expected.approx[i], allowance);
    }
    c.components = m;
    if (all_equal(m)) {
        c.unproven = false;
        c.undecided = false;
        c.outcome = j.principal_ok() ? Outcome::equal : Outcome::not_principal;
        c.by_decimals = true;
        return c;
    }
    if (j.polar && c.components[0] == ComponentMatch::equal) {
        const double sd = j.expected.approx[1] + M_PI;
        if (c.components[1] == ComponentMatch::negated ||
            approx_angle_match(j.g.approx[1], sd, numeric_tolerance(j.expected.approx[1], j.options)) == ComponentMatch::equal)
            c.argument_quadrant = true;
    }
    c.outcome = Outcome::different;
    return c;
}

/// The decimal rule's bound on each component its literals produce (none: unbounded).
struct Tolerances {
    std::vector<ComponentTolerance> of;
    std::vector<bool> has;
};

/// Exact and auto modes: the decimal rule, component by component. A verdict when it
/// settles the comparison; otherwise c is updated (undecided, unproven) and nullopt.
std::optional<Comparison> compare_by_decimals(Comparison& c, const Judging& j, const AnswerDecimals& decimals, Tolerances& t) {
    const std::size_t n = j.expected.exact.size();
    std::vector<std::optional<Operand>> moved;
    for (const auto& l : decimals.literals) moved.push_back(l.moved ? adapt(*l.moved, j.expected.kind) : std::nullopt);
    std::vector<ComponentMatch> m = c.components;
    bool unknown = false, different = false, imprecise = false, coarse = false;
    for (std::size_t i = 0; i < n; ++i) {
        if (m[i] == ComponentMatch::equal) continue;  // exact: its decimals are no approximation
        const auto tol = component_tolerance(shifts_of(j.g, i, moved, decimals));
        if (!tol) {  // no literal produces it: judged exactly, as above
            (j.unknown_at[i] ? unknown : different) = true;
            continue;
        }
        t.of[i] = *tol;
        t.has[i] = true;
        bool u = false;
        m[i] = decimal_match(j.g.exact[i], j.expected.exact[i], *tol, j.polar && i == 1, u);
        if (m[i] == ComponentMatch::equal) {
            if (tol->significant < 3) imprecise = true;
            continue;
        }
        if (u) unknown = true;
        else if (j.options.require_figures && too_coarse(j.expected.exact[i], tol->width) == Truth::yes) coarse = true;
        else different = true;
    }
    c.components = m;
    if (all_equal(m)) {
        c.unproven = false;
        c.undecided = false;
        if (!j.principal_ok()) {
            c.outcome = Outcome::not_principal;
        } else if (j.options.mode == GradingMode::exact) {
            c.outcome = Outcome::decimal_when_exact;
        } else if (j.options.require_figures && imprecise) {
            c.outcome = Outcome::too_imprecise;
        } else {
            c.outcome = Outcome::equal;
            c.by_decimals = true;
        }
        return c;
    }
    if (coarse && !different && !unknown && j.options.mode == GradingMode::automatic) {
        c.outcome = Outcome::too_coarse;
        return c;
    }
    c.undecided = unknown && !different;
    c.unproven = c.unproven || unknown;
    return std::nullopt;
}

/// A polar answer of the right modulus whose argument is off by π: the wrong quadrant.
bool off_by_half_turn(const Comparison& c, const Judging& j, const Tolerances& t) {
    if (!j.polar || c.components[0] != ComponentMatch::equal) return false;
    if (c.components[1] == ComponentMatch::negated) return true;
    const ex shifted = j.expected.exact[1] + Pi;
    const double sd = j.expected.approx[1] + M_PI;
    if (maybe_congruent(j.g.approx[1], sd) && angles_congruent(j.g.exact[1], shifted) == Truth::yes) return true;
    return t.has[1] && within(j.g.exact[1], shifted, t.of[1].width, true) == Truth::yes;
}

}  // namespace

Comparison compare(const Operand& answer, const AnswerDecimals& decimals, const Operand& expected,
                   const EquivalenceOptions& options) {
    const std::optional<Operand> adapted = adapt(answer, expected.kind);
    if (!adapted || adapted->exact.size() != expected.exact.size()) return wrong_kind(answer, expected);
    Judging j{*adapted, expected, options, expected.kind == Kind::polar, {}};
    Comparison c;
    compare_exactly(c, j);
    if (all_equal(c.components)) {
        c.unproven = false;
        c.undecided = false;
        c.outcome = j.principal_ok() ? Outcome::equal : Outcome::not_principal;
        return c;
    }
    if (options.mode == GradingMode::numeric) return compare_numerically(std::move(c), j);
    const std::size_t n = expected.exact.size();
    Tolerances t{std::vector<ComponentTolerance>(n), std::vector<bool>(n, false)};
    if (decimals.any())
        if (std::optional<Comparison> settled = compare_by_decimals(c, j, decimals, t)) return std::move(*settled);
    c.argument_quadrant = off_by_half_turn(c, j, t);
    c.outcome = Outcome::different;
    return c;
}

Comparison compare(std::string_view typed, const Reading& answer, const Value& expected,
                   const EquivalenceOptions& options) {
    return compare(Operand::of(answer.value), AnswerDecimals::of(typed, answer.decimals), Operand::of(expected), options);
}

}  // namespace hamilton
