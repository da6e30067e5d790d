// The cyclotomic reduction: u = e^{iπ/M}, cos(kπ/M) = (u^k + u^−k)/2, a rational function
// of u reduced modulo Φ₂ₘ(u), and the real part read back as a sum of cosines.
#include "algebra/cyclotomic.h"

#include "algebra/exact.h"
#include "algebra/exact_zero.h"
#include "algebra/format.h"
#include "algebra/trig_products.h"
#include "common/error.h"

#include <ginac/ginac.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace hamilton {

using namespace GiNaC;

namespace {

// Q(e^{iπ/M}) for 2M up to this: slerp's angles have denominators of 36 at most (half of 10°
// steps), the square roots √2, √3, √5 bring in π/4, π/6, π/5 and the nested ones π/8, π/10,
// π/24 (cos 5° beside sin 22.5° is the field of π/72)
constexpr long kMaxOrder = 288;

/// √p as a cosine of the same field: √p = scale·cos(angle·π) + shift.
struct RootAsCosine {
    long prime;
    numeric angle;
    long scale, shift;
};
// √2 = 2 cos(π/4), √3 = 2 cos(π/6), √5 = 4 cos(π/5) − 1
const RootAsCosine kRootsAsCosines[] = {{2, numeric(1, 4), 2, 0}, {3, numeric(1, 6), 2, 0}, {5, numeric(1, 5), 4, -1}};

/// The primes of √n when n is square-free and they are among those of kRootsAsCosines.
std::optional<std::vector<RootAsCosine>> small_root(const ex& e) {
    if (!is_a<power>(e) || !e.op(1).is_equal(numeric(1, 2)) || !is_a<numeric>(e.op(0))) return std::nullopt;
    const numeric n = ex_to<numeric>(e.op(0));
    if (!n.is_pos_integer() || n > 30) return std::nullopt;
    long rest = n.to_long();
    std::vector<RootAsCosine> primes;
    for (const RootAsCosine& r : kRootsAsCosines)
        if (rest % r.prime == 0) {
            rest /= r.prime;
            primes.push_back(r);
        }
    if (rest != 1) return std::nullopt;
    return primes;
}

/// A nested square root that is a table cosine: √N = cos(angle·π)/coefficient.
struct NestedAsCosine {
    numeric angle, coefficient;
};

/// The nested radicals of the exact table (cos π/8 = √(2+√2)/2, sin 18°… cos 7.5°) by radicand:
/// what slerp's weights multiply when a quaternion's half angle is 22.5° or 36°.
const std::map<ex, NestedAsCosine, ex_is_less>& nested_cosines() {
    static const std::map<ex, NestedAsCosine, ex_is_less> table = [] {
        std::map<ex, NestedAsCosine, ex_is_less> t;
        for (long m : {8L, 10L, 16L, 20L, 24L})
            for (long j = 1; 2 * j < m; ++j) {
                const auto c = exact_cos_pi(numeric(j, m));
                if (!c) continue;
                // c·√N with a rational c: the half-angle formula's form
                numeric coefficient = 1;
                ex root;
                int roots = 0;
                for (const ex& f : factors_of(*c)) {
                    if (is_a<numeric>(f) && ex_to<numeric>(f).is_rational()) {
                        coefficient *= ex_to<numeric>(f);
                    } else if (is_nested_root(f)) {
                        root = f;
                        ++roots;
                    } else {
                        roots = 2;  // anything else: not of that form
                    }
                }
                if (roots == 1) t.emplace(root.op(0), NestedAsCosine{numeric(j, m), coefficient});
            }
        return t;
    }();
    return table;
}

/// The table cosine a nested square root is, if it is one.
std::optional<NestedAsCosine> nested_root(const ex& e) {
    if (!is_nested_root(e)) return std::nullopt;
    const auto& table = nested_cosines();
    const auto it = table.find(e.op(0));
    if (it == table.end()) return std::nullopt;
    return it->second;
}

/// k for N^(k/2) with k odd and other than 1 and N a sum (√N below a fraction bar is N^(−1/2)).
std::optional<numeric> odd_power_of_nested_root(const ex& e) {
    if (!is_a<power>(e) || !is_a<add>(e.op(0)) || !is_a<numeric>(e.op(1))) return std::nullopt;
    const numeric x = ex_to<numeric>(e.op(1));
    if (!x.is_rational() || x.denom() != 2 || x == numeric(1, 2)) return std::nullopt;
    return x.numer();
}

/// e with its atoms replaced from the outside in (GiNaC's subs() replaces √2 inside
/// √(2−√2) first, and the nested root is then no longer found).
ex substitute(const ex& e, const exmap& atoms) {
    if (const auto it = atoms.find(e); it != atoms.end()) return it->second;
    if (const auto k = odd_power_of_nested_root(e)) {
        if (const auto it = atoms.find(sqrt(e.op(0))); it != atoms.end()) return pow(it->second, *k);
    }
    if (e.nops() == 0) return e;
    exvector ops;
    for (std::size_t i = 0; i < e.nops(); ++i) ops.push_back(substitute(e.op(i), atoms));
    if (is_a<add>(e)) return add(ops);
    if (is_a<mul>(e)) return mul(ops);
    if (is_a<power>(e)) return pow(ops[0], ops[1]);
    return e;  // collect() let through no other kind with operands
}

/// e among the atoms once, its angles' denominator taken into the common one.
bool add_atom(const ex& e, const numeric& denominator, std::vector<ex>& atoms, numeric& common) {
    for (const ex& a : atoms)
        if (a.is_equal(e)) return true;
    atoms.push_back(e);
    common = lcm(common, denominator);
    return true;
}

/// The atoms cos(qπ), sin(qπ), the small square roots and the table's nested ones of e; false
/// when e has anything else but rationals.
bool collect(const ex& e, std::vector<ex>& atoms, numeric& common) {
    bool sine = false;
    numeric q;
    long n = 0;
    if (const auto primes = small_root(e)) {
        numeric denominator = 1;
        for (const RootAsCosine& r : *primes) denominator = lcm(denominator, r.angle.denom());
        return add_atom(e, denominator, atoms, common);
    }
    if (const auto nested = nested_root(e)) return add_atom(e, nested->angle.denom(), atoms, common);
    if (is_a<function>(e)) {
        if (!trig_power(e, sine, q, n) || n != 1) return false;
        return add_atom(e, q.denom(), atoms, common);
    }
    if (is_a<numeric>(e)) return ex_to<numeric>(e).is_rational();
    if (const auto k = odd_power_of_nested_root(e)) return collect(sqrt(e.op(0)), atoms, common);
    if (is_a<power>(e)) return is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_integer() && collect(e.op(0), atoms, common);
    if (is_a<add>(e) || is_a<mul>(e)) {
        for (std::size_t i = 0; i < e.nops(); ++i)
            if (!collect(e.op(i), atoms, common)) return false;
        return true;
    }
    return false;
}

/// Φₙ(u), the n-th cyclotomic polynomial: uⁿ − 1 divided by Φ_d for the proper divisors d of n.
ex cyclotomic_polynomial(long n, const symbol& u) {
    ex p = pow(u, n) - 1;
    for (long d = 1; d < n; ++d)
        if (n % d == 0) p = quo(p, cyclotomic_polynomial(d, u), u);
    return expand(p);
}

/// a⁻¹ modulo m over ℚ[u] (m irreducible, a not a multiple of it), by the extended Euclid.
ex inverse_mod(const ex& a, const ex& m, const symbol& u) {
    ex r0 = m, r1 = rem(a, m, u), s0 = 0, s1 = 1;
    while (!r1.is_zero()) {
        const ex q = quo(r0, r1, u);
        const ex r2 = expand(r0 - q * r1), s2 = expand(s0 - q * s1);
        r0 = r1;
        r1 = r2;
        s0 = s1;
        s1 = s2;
    }
    // r0 is a nonzero constant: the gcd
    if (r0.degree(u) != 0) throw DomainError("not invertible");
    return expand(s0 / r0);
}

/// cos(qπ) = (u^k + u^−k)/2 with k = qM (an integer for the atoms of the field).
ex cosine_in_u(const symbol& u, long m, const numeric& q) {
    const numeric k = q * m;
    return (pow(u, k) + pow(u, -k)) / 2;
}

/// √p for the product p of `primes`, in u: √6 = (2 cos(π/4))(2 cos(π/6)), and so on.
ex root_in_u(const std::vector<RootAsCosine>& primes, const symbol& u, long m) {
    ex v = 1;
    for (const RootAsCosine& r : primes) v *= r.scale * cosine_in_u(u, m, r.angle) + r.shift;
    return v;
}

/// e as an element of ℚ(u), u = e^{iπ/M}: the polynomial `reduced` of degree below φ(2M)
/// that e is modulo Φ₂ₘ(u). The map from the atoms to u is exact, so e = 0 exactly when
/// reduced = 0.
struct FieldForm {
    symbol u;
    long m = 0;
    ex phi, reduced;
};

/// nullopt when e has anything but the atoms collect() takes, or none of them, or its field
/// is past kMaxOrder; throws when a divisor is 0 in the field (then e is undefined).
std::optional<FieldForm> to_field(const ex& e) {
    std::vector<ex> atoms;
    numeric common = 1;
    if (!collect(e, atoms, common) || atoms.empty()) return std::nullopt;
    FieldForm f;
    f.m = 2 * common.to_long();  // sin(qπ) = cos((q − 1/2)π) needs the halves
    if (2 * f.m > kMaxOrder) return std::nullopt;
    const symbol& u = f.u;
    const long m = f.m;
    exmap to_u;
    for (const ex& a : atoms) {
        bool sine = false;
        numeric q;
        long n = 0;
        if (const auto primes = small_root(a)) {
            to_u[a] = root_in_u(*primes, u, m);
            continue;
        }
        if (const auto nested = nested_root(a)) {
            to_u[a] = cosine_in_u(u, m, nested->angle) / nested->coefficient;
            continue;
        }
        trig_power(a, sine, q, n);
        to_u[a] = cosine_in_u(u, m, sine ? q - numeric(1, 2) : q);
    }
    const ex fraction = normal(substitute(e, to_u));
    const ex nd = fraction.numer_denom();
    f.phi = cyclotomic_polynomial(2 * m, u);
    f.reduced = rem(expand(nd.op(0) * inverse_mod(expand(nd.op(1)), f.phi, u)), f.phi, u);
    return f;
}

}  // namespace

Truth zero_in_cyclotomic_field(const ex& e) {
    try {
        const auto f = to_field(e);
        if (!f) return Truth::unknown;
        return f->reduced.is_zero() ? Truth::yes : Truth::no;
    } catch (const std::exception&) {
        return Truth::unknown;
    }
}

ex reduce_cyclotomic(const ex& e) {
    try {
        const auto field = to_field(e);
        if (!field) return e;
        const symbol& u = field->u;
        const long m = field->m;
        const ex& phi = field->phi;
        const ex& reduced = field->reduced;
        ex sum = 0;
        for (int j = 0; j <= reduced.degree(u); ++j) {
            const ex c = reduced.coeff(u, j);
            if (!c.is_zero()) sum += c * trig_of_pi(false, numeric(j, m));
        }
        // each with the angle it names, for ties: sin(11π/72) rather than cos(25π/72)
        std::vector<std::pair<ex, long>> candidates{{canonical(sum), 0}};
        // a rational multiple of one cosine or sine (cos 25° rather than a sum of three cosines),
        // or of √p times one (√6 cos 10° for √6 (sin 40° + sin 20°)/3): cos(jπ/M) is
        // (u^j + u^(2M−j))/2 reduced, and sin(jπ/M) = cos((j − M/2)π/M)
        if (is_a<add>(candidates[0].first)) {
            std::vector<ex> powers{1};  // u^j modulo Φ, j = 0 … 2M − 1
            for (long j = 1; j < 2 * m; ++j) powers.push_back(rem(expand(powers.back() * u), phi, u));
            for (long p : {1L, 2L, 3L, 5L, 6L, 10L, 15L, 30L}) {
                const ex factor = sqrt(ex(p));
                std::vector<RootAsCosine> primes;
                if (p > 1) primes = *small_root(factor);
                // √p in the field, if the field has it
                if (!std::all_of(primes.begin(), primes.end(), [&](const RootAsCosine& r) { return (r.angle * m).is_integer(); }))
                    continue;
                const ex nd_root = normal(root_in_u(primes, u, m)).numer_denom();
                const ex scaled = p == 1 ? reduced
                                         : rem(expand(reduced * nd_root.op(1) * inverse_mod(expand(nd_root.op(0)), phi, u)), phi, u);
                for (long j = 0; j <= m; ++j) {
                    const ex cosine = expand((powers[j] + powers[(2 * m - j) % (2 * m)]) / 2);
                    const int d = cosine.degree(u);
                    const ex lead = cosine.coeff(u, d);
                    if (lead.is_zero() || scaled.degree(u) != d) continue;
                    const ex c = scaled.coeff(u, d) / lead;
                    if (!expand(scaled - c * cosine).is_zero()) continue;
                    candidates.emplace_back(canonical(c * factor * trig_of_pi(false, numeric(j, m))), j);
                    const long k = m / 2 - j;  // cos(jπ/M) = sin((M/2 − j)π/M)
                    candidates.emplace_back(canonical(c * factor * trig_of_pi(true, numeric(k, m))), std::labs(k));
                }
            }
        }
        ex best = e;
        std::pair<std::size_t, long> best_rank{show(e).text.size(), 0};
        bool reduced_any = false;
        for (const auto& [r, angle] : candidates) {
            const std::pair<std::size_t, long> rank{show(r).text.size(), angle};
            const bool better = reduced_any ? rank < best_rank : rank.first < best_rank.first;
            if (better && is_zero_exactly(r - e) == Truth::yes) {
                best = r;
                best_rank = rank;
                reduced_any = true;
            }
        }
        return best;
    } catch (const std::exception&) {
        return e;
    }
}

}  // namespace hamilton
