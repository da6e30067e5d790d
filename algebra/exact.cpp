// The canonical form of radical expressions and the exact trig table.
#include "algebra/exact.h"

#include "algebra/angle_sums.h"
#include "algebra/trig_products.h"

#include <cln/integer.h>
#include <ginac/ginac.h>

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace hamilton {

using namespace GiNaC;

namespace {

// Radicands are bounded by the reader, so trial division this far leaves at most
// one cofactor; below kTrialLimit² that cofactor is prime (exact_zero.cpp relies on it).
constexpr long kTrialLimit = 100000;

ex canon(const ex& e);

constexpr std::size_t kMaxProductTerms = 20000;

std::size_t term_count(const ex& e) { return is_a<add>(e) ? e.nops() : 1; }

/// a·b, saturating at kMaxProductTerms + 1.
std::size_t times(std::size_t a, std::size_t b) {
    return b != 0 && a > (kMaxProductTerms + 1) / b ? kMaxProductTerms + 1 : a * b;
}

/// Expanding multiplies the factors' term counts: refuse before expanding, not after.
void bound_product(std::size_t terms) {
    if (terms > kMaxProductTerms) throw CanonicalTooLarge("canonical(): a product too large to expand exactly");
}

/// The number of terms of base^n expanded is at most term_count(base)^n.
void bound_power(const ex& base, const numeric& n) {
    std::size_t terms = 1;
    const std::size_t t = term_count(base);
    if (t == 1) return;
    for (numeric k = 0; k < n && terms <= kMaxProductTerms; k += 1) terms = times(terms, t);
    bound_product(terms);
}

/// √n for a positive integer n as s·√p₁·√p₂… (p distinct primes, or one large cofactor).
ex sqrt_of_integer(const numeric& n) {
    if (n < numeric(4611686018427387904L)) {
        // the common case, in machine integers: trial division is the cost here
        unsigned long long rest = static_cast<unsigned long long>(n.to_long()), outside = 1;
        ex inside = 1;
        auto take = [&](unsigned long long p) {
            int e = 0;
            while (rest % p == 0) {
                rest /= p;
                ++e;
            }
            for (int i = 0; i < e / 2; ++i) outside *= p;
            if (e % 2) inside *= pow(ex(numeric(static_cast<long>(p))), numeric(1, 2));
        };
        take(2);
        for (unsigned long long p = 3; p < static_cast<unsigned long long>(kTrialLimit) && p * p <= rest; p += 2) take(p);
        if (rest > 1) {
            const numeric r(static_cast<long>(rest));
            const numeric s = isqrt(r);
            if (s * s == r)
                outside *= static_cast<unsigned long long>(s.to_long());
            else
                inside *= pow(ex(r), numeric(1, 2));
        }
        return ex(numeric(static_cast<long>(outside))) * inside;
    }
    numeric rest = n;
    numeric outside = 1;
    ex inside = 1;
    auto take = [&](const numeric& p) {
        int e = 0;
        while (irem(rest, p).is_zero()) {
            rest = iquo(rest, p);
            ++e;
        }
        for (int i = 0; i < e / 2; ++i) outside *= p;
        if (e % 2) inside *= pow(ex(p), numeric(1, 2));
    };
    take(2);
    for (long p = 3; p < kTrialLimit && numeric(p) * numeric(p) <= rest; p += 2) take(numeric(p));
    if (rest > 1) {
        numeric r = isqrt(rest);
        if (r * r == rest)
            outside *= r;
        else
            inside *= pow(ex(rest), numeric(1, 2));
    }
    return ex(outside) * inside;
}

/// r^(p/k) for a positive rational r: square roots split into prime radicals.
ex rational_power(numeric r, numeric e) {
    if (e.is_negative()) {
        r = r.inverse();
        e = -e;
    }
    const numeric p = e.numer(), k = e.denom();
    if (k == 2) {
        // √(a/b) = √(ab)/b
        ex root = sqrt_of_integer(r.numer() * r.denom()) / ex(r.denom());
        return expand(pow(root, p));
    }
    return pow(ex(r), e);  // cube roots and beyond: GiNaC's own form, kept as an atom
}

bool is_prime_radical(const ex& e) {
    return is_a<power>(e) && is_a<numeric>(e.op(0)) && ex_to<numeric>(e.op(0)).is_pos_integer() &&
           e.op(1).is_equal(numeric(1, 2));
}

/// The prime radicals of e's terms and factors. Not those inside a nested radical or a
/// function: conjugating √(2+√2) into √(2−√2) clears nothing from a divisor, it only makes
/// it larger (and costs 2^k expansions of it).
void collect_prime_radicals(const ex& e, std::set<ex, ex_is_less>& out) {
    if (is_prime_radical(e)) {
        out.insert(e);
        return;
    }
    if (is_a<function>(e)) return;
    if (is_a<power>(e)) {
        if (is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_integer()) collect_prime_radicals(e.op(0), out);
        return;
    }
    for (std::size_t i = 0; i < e.nops(); ++i) collect_prime_radicals(e.op(i), out);
}

constexpr std::size_t kMaxRationalisedNodes = 400;

/// 1/b with the square roots of rationals cleared from the denominator by
/// multiplying with conjugates, one prime radical at a time.
ex reciprocal(const ex& b) {
    if (is_a<numeric>(b)) {
        if (b.is_zero()) throw DomainError("canonical(): division by zero");
        return ex(ex_to<numeric>(b).inverse());
    }
    // a divisor this large only comes from hostile input (functions and nested radicals
    // inside): conjugating it would cost seconds for a form nobody reads, so 1/b stays as is
    if (has_more_nodes_than(b, kMaxRationalisedNodes)) return pow(b, -1);
    std::set<ex, ex_is_less> radicals;
    collect_prime_radicals(b, radicals);
    if (radicals.empty()) return pow(b, -1);
    ex numerator = 1, denominator = b;
    for (const ex& r : radicals) {
        const ex conj = denominator.subs(r == -r);
        bound_product(times(term_count(numerator), term_count(conj)));
        bound_product(times(term_count(denominator), term_count(conj)));
        numerator = expand(numerator * conj);
        denominator = expand(denominator * conj);
    }
    if (denominator.is_zero()) throw DomainError("canonical(): division by zero");
    if (is_a<numeric>(denominator)) return expand(numerator * ex_to<numeric>(denominator).inverse());
    return expand(numerator * pow(denominator, -1));
}

numeric numeric_coefficient(const ex& term) {
    if (is_a<numeric>(term)) return ex_to<numeric>(term);
    if (is_a<mul>(term)) {
        numeric c = 1;
        for (std::size_t i = 0; i < term.nops(); ++i)
            if (is_a<numeric>(term.op(i))) c *= ex_to<numeric>(term.op(i));
        return c;
    }
    return 1;
}

bool is_canonical_term(const ex& t);

/// √(A + B√c) = √x ± √y with x, y = (A ± d)/2 when d² = A² − B²c is a rational square
/// (√(2 − √3) = (√6 − √2)/2); nullopt when R is not of that shape or does not denest.
std::optional<ex> denested_sqrt(const ex& r) {
    if (!is_a<add>(r) || r.nops() != 2) return std::nullopt;
    numeric a = 0, b = 0;
    ex radical;
    for (std::size_t i = 0; i < 2; ++i) {
        const ex& t = r.op(i);
        if (is_a<numeric>(t)) {
            a = ex_to<numeric>(t);
            continue;
        }
        const numeric c = numeric_coefficient(t);
        const ex rest = t / c;
        if (!is_canonical_term(rest) || is_a<numeric>(rest)) return std::nullopt;
        b = c;
        radical = rest;
    }
    if (b.is_zero() || !a.is_rational() || !a.is_positive() || radical.is_zero()) return std::nullopt;
    const ex square = expand(radical * radical);
    if (!is_a<numeric>(square)) return std::nullopt;
    const numeric d2 = a * a - b * b * ex_to<numeric>(square);
    if (d2.is_negative()) return std::nullopt;
    const numeric dn = isqrt(d2.numer()), dd = isqrt(d2.denom());
    if (dn * dn != d2.numer() || dd * dd != d2.denom()) return std::nullopt;
    const numeric d = dn / dd;
    const numeric x = (a + d) / 2, y = (a - d) / 2;
    const ex root_x = rational_power(x, numeric(1, 2)), root_y = y.is_zero() ? ex(0) : rational_power(y, numeric(1, 2));
    return expand(b.is_positive() ? root_x + root_y : root_x - root_y);
}

/// √s for a sum s: integer coefficients inside, squares and denominators outside
/// (√(1/2 + √2/4) → √(2+√2)/2, √(10+2√5) kept), so equal nested radicals print and compare alike.
ex nested_sqrt(const ex& s) {
    numeric den = 1, num = 0;
    for (const ex& t : terms_of(s)) {
        const numeric c = numeric_coefficient(t);
        den = lcm(den, c.denom());
        num = gcd(num, c.numer());
    }
    if (num.is_zero()) return 0;
    // s = (p/q)·s' with s' of coprime integer coefficients; √(p/q · s') = √(pq · s')/q
    const numeric p = num, q = den;
    const ex inner = expand(s * ex(q / p));
    // pq = a²·m: a comes out, m goes back inside
    const ex root_pq = sqrt_of_integer(p * q);
    numeric a = 1;
    ex m = 1;
    for (const ex& f : factors_of(root_pq)) {
        if (is_a<numeric>(f)) a *= ex_to<numeric>(f);
        else m *= f.op(0);
    }
    const ex radicand = expand(m * inner);
    if (auto d = denested_sqrt(radicand)) return expand(ex(a / q) * *d);
    return expand(ex(a / q) * pow(radicand, numeric(1, 2)));
}

/// Is n a prime below kTrialLimit? A sieve built once: the canonical-form check asks often.
bool is_small_prime(const numeric& n) {
    static const std::vector<bool> sieve = [] {
        std::vector<bool> s(kTrialLimit, true);
        s[0] = s[1] = false;
        for (long p = 2; p * p < kTrialLimit; ++p)
            if (s[p])
                for (long m = p * p; m < kTrialLimit; m += p) s[m] = false;
        return s;
    }();
    return n.is_pos_integer() && n < numeric(kTrialLimit) && sieve[n.to_long()];
}

/// √p for a small prime p: canonical as it stands.
bool is_small_prime_radical(const ex& e) { return is_prime_radical(e) && is_small_prime(ex_to<numeric>(e.op(0))); }

/// A rational times distinct small prime radicals (GiNaC merges equal bases in a product).
bool is_canonical_term(const ex& t) {
    if (is_a<numeric>(t)) return ex_to<numeric>(t).is_rational();
    if (is_a<mul>(t)) {
        for (std::size_t i = 0; i < t.nops(); ++i) {
            const ex& f = t.op(i);
            if (!(is_a<numeric>(f) ? ex_to<numeric>(f).is_rational() : is_small_prime_radical(f))) return false;
        }
        return true;
    }
    return is_small_prime_radical(t);
}

/// An element of ℚ(√2, √3, √5, …) already written the canonical way: canon() would rebuild
/// it unchanged, so it is returned as it is (most calls from the printers are of this kind).
bool is_canonical_flat(const ex& e) {
    if (!is_a<add>(e)) return is_canonical_term(e);
    for (std::size_t i = 0; i < e.nops(); ++i)
        if (!is_canonical_term(e.op(i))) return false;
    return true;
}

/// A power canon() has to rebuild (√p for a small prime never gets here).
ex canon_power(const ex& e) {
    const ex base = canon(e.op(0));
    const ex expo = e.op(1);
    if (!is_a<numeric>(expo) || !ex_to<numeric>(expo).is_rational()) return pow(base, canon(expo));
    const numeric x = ex_to<numeric>(expo);
    if (x.is_integer()) {
        bound_power(base, abs(x));
        if (x.is_positive()) return expand(pow(base, x));
        if (x.is_zero()) return 1;
        const ex r = reciprocal(base);
        bound_power(r, -x);
        return expand(pow(r, -x));
    }
    if (is_a<numeric>(base) && ex_to<numeric>(base).is_rational() && ex_to<numeric>(base).is_positive())
        return rational_power(ex_to<numeric>(base), x);
    const numeric p = x.numer(), k = x.denom();
    ex root = (k == 2 && is_a<add>(base)) ? nested_sqrt(base) : pow(base, numeric(1) / k);
    if (root.is_zero()) return 0;
    bound_power(root, abs(p));
    if (p.is_positive()) return expand(pow(root, p));
    const ex r = reciprocal(root);
    bound_power(r, -p);
    return expand(pow(r, -p));
}

// The table of the outermost live CanonicalMemo scope (null when none is).
constexpr std::size_t kMemoEntries = 4096;  // then start again: a bound, not a policy
thread_local std::unordered_map<ex, ex, ExHash, ex_is_equal>* memo = nullptr;
thread_local int memo_depth = 0;

ex rebuild(const ex& e);

ex canon(const ex& e) {
    if (is_a<numeric>(e) || is_a<symbol>(e) || is_a<constant>(e)) return e;
    if ((is_a<add>(e) || is_a<mul>(e)) && is_canonical_flat(e)) return e;
    if (is_small_prime_radical(e)) return e;
    if (!memo) return rebuild(e);
    if (const auto it = memo->find(e); it != memo->end()) return it->second;
    ex out = rebuild(e);
    if (memo->size() >= kMemoEntries) memo->clear();
    memo->emplace(e, out);
    return out;
}

/// True if x is a real number clearly above 0 (radicands that may be multiplied under one root).
bool clearly_positive(const ex& x) {
    if (!is_exact_real(x)) return false;
    try {
        const ex v = x.evalf();
        return is_a<numeric>(v) && ex_to<numeric>(v).is_real() && ex_to<numeric>(v) > numeric(1, 1000000000);
    } catch (...) {
        return false;
    }
}

/// The nodes of e, counted up to limit + 1 (a bound costs at most that much).
std::size_t node_count(const ex& e, std::size_t limit) {
    std::size_t n = 0;
    std::vector<ex> stack{e};
    while (!stack.empty() && n <= limit) {
        const ex x = stack.back();
        stack.pop_back();
        ++n;
        for (std::size_t i = 0; i < x.nops(); ++i) stack.push_back(x.op(i));
    }
    return n;
}

constexpr std::size_t kMaxMergedNodes = 200;  // radicands past this are left as they are

/// One term with its nested square roots multiplied under one root when the result is no
/// larger: √(8−2√6−2√2)·√(8+2√6+2√2) = √(32−16√3) = 2√6 − 2√2. Only positive radicands:
/// √a√b = √(ab) needs them. Square roots of rationals stay outside, as coefficients that
/// absorb_coefficients() may take in.
ex merge_roots_in_term(const ex& term, bool& changed) {
    if (!is_a<mul>(term)) return term;
    exvector keep, roots;
    for (const ex& f : term) {
        if (is_nested_root(f))
            roots.push_back(f);
        else
            keep.push_back(f);
    }
    if (roots.size() < 2) return term;
    ex radicand = 1;
    for (const ex& r : roots) {
        if (!clearly_positive(r.op(0)) || has_more_nodes_than(r.op(0), kMaxMergedNodes)) return term;
        radicand *= r.op(0);
    }
    std::size_t terms = 1;
    for (const ex& r : roots) terms = times(terms, term_count(r.op(0)));
    if (terms > 64) return term;
    const ex merged = canon(pow(canon(expand(radicand)), numeric(1, 2)));
    if (node_count(merged, 1000) > node_count(mul(roots), 1000)) return term;
    changed = true;
    return mul(keep) * merged;
}

/// True if some term of the sum has a nested radical factor (the cheap gate for the above).
bool has_nested_root_factor(const ex& e) {
    for (const ex& t : terms_of(e))
        for (const ex& f : factors_of(t))
            if (is_nested_root(f)) return true;
    return false;
}

/// The most terms among the radicands of the nested square roots in e's terms.
std::size_t nested_radicand_terms(const ex& e) {
    std::size_t most = 0;
    for (const ex& t : terms_of(e))
        for (const ex& f : factors_of(t))
            if (is_nested_root(f)) most = std::max(most, term_count(f.op(0)));
    return most;
}

/// A sum whose terms c·√N share one nested radical √N, written as ±√(C²N) for the sum C
/// of their coefficients when that is smaller: (1+√5)/16·√(10−2√5) = √(10+2√5)/8, which
/// is sin 72°/2, as half-angle products at 72° give it.
ex absorb_coefficients(const ex& sum, bool& changed) {
    std::map<ex, std::pair<ex, int>, ex_is_less> groups;  // √N → (C, terms)
    exvector others;
    for (const ex& t : terms_of(sum)) {
        ex root, coefficient = 1;
        int roots = 0;
        bool plain = true;
        for (const ex& f : factors_of(t)) {
            if (is_nested_root(f)) {
                root = f;
                ++roots;
            } else if (is_a<numeric>(f) || is_prime_radical(f)) {
                coefficient *= f;
            } else {
                plain = false;
            }
        }
        if (roots == 1 && plain) {
            auto [it, fresh] = groups.emplace(root, std::make_pair(coefficient, 1));
            if (!fresh) {
                it->second.first += coefficient;
                ++it->second.second;
            }
        } else {
            others.push_back(t);
        }
    }
    if (groups.empty()) return sum;
    ex out = add(others);
    bool any = false;
    for (const auto& [root, group] : groups) {
        const ex coefficient = expand(group.first);
        const ex as_is = expand(coefficient * root);
        if (coefficient.is_zero() || is_a<numeric>(coefficient) || !clearly_positive(root.op(0))) {
            out += as_is;
            continue;
        }
        const ex v = coefficient.evalf();
        // the sign goes outside the root: only where the float cannot have it wrong
        if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real() || abs(ex_to<numeric>(v)) < numeric(1, 1000000000000L)) {
            out += as_is;
            continue;
        }
        const ex inside = canon(expand(coefficient * coefficient * root.op(0)));
        if (has_more_nodes_than(inside, kMaxMergedNodes)) {
            out += as_is;
            continue;
        }
        const ex absorbed = canon(pow(inside, numeric(1, 2)));
        // a radicand no longer than the one it replaces: sin 72°/2 for (1+√5)/16·√(10−2√5),
        // 2√(5−√5) for √2·√(10−2√5); a longer one hides the table values a lecturer multiplies
        // ((3√2+√6)√(2+√2)/16 stays, not √(12+6√3+6√2+3√6)/8)
        const bool no_longer = !has_nested_root_factor(absorbed) || nested_radicand_terms(absorbed) <= term_count(root.op(0));
        if (no_longer && node_count(absorbed, 1000) < node_count(as_is, 1000)) {
            out += ex_to<numeric>(v).is_negative() ? -absorbed : absorbed;
            any = true;
        } else {
            out += as_is;
        }
    }
    if (!any) return sum;
    changed = true;
    return out;
}

/// The nested radicals of an expanded sum multiplied under one root where that is smaller
/// (merge_roots_in_term); unchanged if nothing is nested.
ex merge_nested_roots(const ex& e) {
    bool changed = false;
    exvector terms;
    for (const ex& t : terms_of(e)) terms.push_back(merge_roots_in_term(t, changed));
    return changed ? ex(expand(add(terms))) : e;
}

/// What every rebuilt sum or product goes through: trig products as sums, nested radicals merged.
ex finish_sum(const ex& e) {
    const ex linear = linearise_trig(e);
    if (!has_nested_root_factor(linear)) return linear;
    return merge_nested_roots(linear);
}

/// canon() of an expression that is not canonical as it stands.
ex rebuild(const ex& e) {
    if (is_a<power>(e)) return finish_sum(canon_power(e));
    if (is_a<add>(e) || is_a<mul>(e)) {
        exvector ops;
        ops.reserve(e.nops());
        for (std::size_t i = 0; i < e.nops(); ++i) ops.push_back(canon(e.op(i)));
        if (is_a<add>(e)) return finish_sum(expand(add(ops)));
        std::size_t terms = 1;
        for (const ex& op : ops) terms = times(terms, term_count(op));
        bound_product(terms);
        return finish_sum(expand(mul(ops)));
    }
    if (is_ex_the_function(e, cos)) return exact_cos(canon(e.op(0)));
    if (is_ex_the_function(e, sin)) return exact_sin(canon(e.op(0)));
    if (is_ex_the_function(e, tan)) {
        const ex a = canon(e.op(0));
        if (rational_multiple_of_pi(a)) {
            const ex c = exact_cos(a);
            if (c.is_zero()) throw DomainError("tan(): undefined at an odd multiple of pi/2");
            return canon(exact_sin(a) * pow(c, -1));
        }
        return tan(a);
    }
    return e.map([](const ex& x) { return canon(x); });
}

// cos(qπ) for q in [0, 1/2] as a student writes it; sin(qπ) = cos((1/2 − q)π).
const std::vector<std::pair<numeric, ex>>& first_quadrant_cosines() {
    static const std::vector<std::pair<numeric, ex>> table = [] {
        const ex s2 = sqrt(ex(2)), s3 = sqrt(ex(3)), s5 = sqrt(ex(5)), s6 = sqrt(ex(6));
        std::vector<std::pair<numeric, ex>> t = {
            {numeric(0), 1},
            {numeric(1, 12), (s6 + s2) / 4},
            {numeric(1, 10), sqrt(10 + 2 * s5) / 4},
            {numeric(1, 8), sqrt(2 + s2) / 2},
            {numeric(1, 6), s3 / 2},
            {numeric(1, 5), (1 + s5) / 4},
            {numeric(1, 4), s2 / 2},
            {numeric(3, 10), sqrt(10 - 2 * s5) / 4},
            {numeric(1, 3), numeric(1, 2)},
            {numeric(3, 8), sqrt(2 - s2) / 2},
            {numeric(2, 5), (s5 - 1) / 4},
            {numeric(5, 12), (s6 - s2) / 4},
            {numeric(1, 2), 0},
        };
        for (auto& [q, v] : t) v = canon(v);
        return t;
    }();
    return table;
}

std::optional<ex> cos_pi(numeric q, int depth) {
    q = mod_two(q);
    if (q > 1) q = 2 - q;                 // cos(qπ) = cos((2 − q)π)
    if (q > numeric(1, 2)) {              // cos(qπ) = −cos((1 − q)π)
        auto c = cos_pi(1 - q, depth);
        if (!c) return std::nullopt;
        return canon(-*c);
    }
    for (const auto& [t, v] : first_quadrant_cosines())
        if (t == q) return v;
    // half-angle formula, positive in the first quadrant: cos(x/2) = √((1 + cos x)/2)
    if (depth < 4 && q.denom() > 2 && irem(q.denom(), 2).is_zero()) {
        auto c = cos_pi(2 * q, depth + 1);
        if (!c) return std::nullopt;
        return canon(sqrt((1 + *c) / 2));
    }
    return std::nullopt;
}

}  // namespace

std::optional<ex> exact_cos_pi(const numeric& q) { return cos_pi(q, 0); }

std::optional<ex> exact_sin_pi(const numeric& q) { return cos_pi(numeric(1, 2) - q, 0); }

std::optional<numeric> rational_multiple_of_pi(const ex& e) {
    if (e.is_zero()) return numeric(0);
    const ex q = e / Pi;
    if (is_a<numeric>(q) && ex_to<numeric>(q).is_rational()) return ex_to<numeric>(q);
    return std::nullopt;
}

ex exact_cos(const ex& e) {
    if (auto q = rational_multiple_of_pi(e)) return trig_of_pi(false, *q);
    if (auto cs = cos_sin_of_angle_sum(e)) return cs->first;
    const ex c = cos(e);
    return is_ex_the_function(c, cos) ? c : canon(c);
}

ex exact_sin(const ex& e) {
    if (auto q = rational_multiple_of_pi(e)) return trig_of_pi(true, *q);
    if (auto cs = cos_sin_of_angle_sum(e)) return cs->second;
    const ex s = sin(e);
    return is_ex_the_function(s, sin) ? s : canon(s);
}

ex canonical(const ex& e) { return canon(e); }

bool is_nested_root(const ex& f) { return is_a<power>(f) && f.op(1).is_equal(numeric(1, 2)) && is_a<add>(f.op(0)); }

exvector terms_of(const ex& e) { return is_a<add>(e) ? exvector(e.begin(), e.end()) : exvector{e}; }

exvector factors_of(const ex& e) { return is_a<mul>(e) ? exvector(e.begin(), e.end()) : exvector{e}; }

ex display_form(const ex& e) {
    const ex c = canon(e);
    if (!has_nested_root_factor(c)) return c;
    bool changed = false;
    const ex out = absorb_coefficients(c, changed);
    return changed ? expand(out) : c;
}

bool has_atom_products(const ex& e) {
    const auto special = [](const ex& f) {
        return is_ex_the_function(f, cos) || is_ex_the_function(f, sin) || is_nested_root(f);
    };
    for (const ex& t : terms_of(e)) {
        int count = 0;
        for (const ex& f : factors_of(t)) {
            if (special(f)) ++count;
            else if (is_a<power>(f) && special(f.op(0))) count += 2;
        }
        if (count >= 2) return true;
    }
    return false;
}

bool is_flat_canonical(const ex& e) { return is_a<numeric>(e) ? ex_to<numeric>(e).is_rational() : is_canonical_flat(e); }

bool has_more_nodes_than(const ex& e, std::size_t limit) { return node_count(e, limit) > limit; }

CanonicalMemo::CanonicalMemo() {
    if (memo_depth++ == 0) memo = new std::unordered_map<ex, ex, ExHash, ex_is_equal>();
}

CanonicalMemo::~CanonicalMemo() {
    if (--memo_depth == 0) {
        delete memo;
        memo = nullptr;
    }
}

ex exact_sqrt(const ex& e) { return canon(pow(canon(e), numeric(1, 2))); }

namespace {

cln::cl_I integer_of(const numeric& n) { return cln::the<cln::cl_I>(n.to_cl_N()); }

/// Whole m-th powers taken out of the positive integer n (trial division by small primes):
/// returns the part outside; n keeps what stays under the root.
numeric take_out_powers(numeric& n, long m) {
    numeric outside = 1;
    for (long p = 2; p <= 1000; ++p) {
        const numeric pm = numeric(p).power(m);
        if (pm > n) break;
        while (irem(n, pm).is_zero()) {
            n = iquo(n, pm);
            outside *= p;
        }
    }
    return outside;
}

}  // namespace

ex exact_root(const ex& e, long n) {
    const ex x = canon(e);
    if (n == 1) return x;
    numeric q;
    long m = n;
    if (is_a<numeric>(x) && ex_to<numeric>(x).is_rational()) {
        q = ex_to<numeric>(x);
    } else {
        // √R to the 1/n is R to the 1/(2n)
        const ex square = canon(x * x);
        if (!is_a<numeric>(square) || !ex_to<numeric>(square).is_rational() || x.evalf() < 0)
            return canon(pow(x, numeric(1, n)));
        q = ex_to<numeric>(square);
        m = 2 * n;
    }
    if (!q.is_positive() || m > 1000) return canon(pow(x, numeric(1, n)));
    // the largest d | m with numerator and denominator perfect d-th powers: 16^(1/8) = 2^(1/2)
    for (long d = m; d >= 2; --d) {
        if (m % d != 0) continue;
        cln::cl_I a, b;
        if (cln::rootp(integer_of(q.numer()), static_cast<unsigned int>(d), &a) &&
            cln::rootp(integer_of(q.denom()), static_cast<unsigned int>(d), &b)) {
            q = numeric(cln::cl_N(a)) / numeric(cln::cl_N(b));
            m /= d;
            break;
        }
    }
    if (m == 1) return q;
    if (m == 2) return exact_sqrt(q);
    numeric num = q.numer(), den = q.denom();
    const numeric outside = take_out_powers(num, m) / take_out_powers(den, m);
    return canon(outside * pow(ex(num / den), numeric(1, m)));
}

bool is_exact_real(const ex& e) {
    if (is_a<numeric>(e)) return ex_to<numeric>(e).is_rational();
    if (is_a<symbol>(e)) return false;
    if (is_a<constant>(e)) return e.is_equal(Pi);
    if (is_a<power>(e)) {
        // a real radical needs a non-negative radicand
        if (!is_exact_real(e.op(0)) || !is_exact_real(e.op(1))) return false;
        if (is_a<numeric>(e.op(1)) && !ex_to<numeric>(e.op(1)).is_integer()) {
            const ex b = e.op(0).evalf();
            return is_a<numeric>(b) && ex_to<numeric>(b).is_real() && !ex_to<numeric>(b).is_negative();
        }
        return true;
    }
    for (std::size_t i = 0; i < e.nops(); ++i)
        if (!is_exact_real(e.op(i))) return false;
    return true;
}

}  // namespace hamilton
