// e^{iθ} of angles in π and inverse trig, exactly, as a product of unit complex numbers.
#include "algebra/turns.h"

#include "algebra/arg_relations.h"
#include "algebra/exact.h"

#include <ginac/ginac.h>

#include <cstdlib>
#include <optional>
#include <utility>
#include <vector>

namespace hamilton {

using namespace GiNaC;

namespace {

// e^{iθ} as a product of this many unit factors at most: each costs a product of radicals
constexpr long kMaxFactors = 48;

/// θ = qπ + Σ nₖ atomₖ, read off a canonical sum; nullopt for any other term.
struct AngleTerms {
    numeric pi_multiple = 0;
    std::vector<std::pair<ex, numeric>> atoms;  // inverse trig atom, coefficient
};

std::optional<AngleTerms> angle_terms(const ex& theta) {
    AngleTerms out;
    ex c;
    try {
        c = canonical(theta);
    } catch (const std::exception&) {
        return std::nullopt;
    }
    for (const ex& term : terms_of(c)) {
        numeric n = 1;
        ex rest = 1;
        for (const ex& f : factors_of(term)) {
            if (is_a<numeric>(f) && ex_to<numeric>(f).is_rational()) n *= ex_to<numeric>(f);
            else rest *= f;
        }
        if (rest.is_equal(Pi)) {
            out.pi_multiple += n;
        } else if (is_inverse_trig(rest)) {
            bool merged = false;
            for (auto& [atom, m] : out.atoms)
                if (atom.is_equal(rest)) { m += n; merged = true; }
            if (!merged) out.atoms.emplace_back(rest, n);
        } else {
            return std::nullopt;  // a rational constant, e, cos 1, a product of atoms …
        }
    }
    return out;
}

struct Complex {
    ex re, im;
};

Complex times(const Complex& a, const Complex& b) {
    return {canonical(a.re * b.re - a.im * b.im), canonical(a.re * b.im + a.im * b.re)};
}

/// e^{i·atom}, exactly: the atom's point over its length.
std::optional<Complex> unit_of(const ex& atom) {
    const auto point = inverse_trig_point(atom);
    if (!point) return std::nullopt;
    const ex length = exact_sqrt(canonical(point->first * point->first + point->second * point->second));
    if (length.is_zero()) return std::nullopt;
    return Complex{canonical(point->first / length), canonical(point->second / length)};
}

/// e^{iθ} for θ with integer coefficients, or nullopt.
std::optional<Complex> rotation_of(const AngleTerms& t) {
    long factors = 0;
    for (const auto& [atom, n] : t.atoms) {
        if (!n.is_integer()) return std::nullopt;
        factors += std::labs(n.to_long());
        if (factors > kMaxFactors) return std::nullopt;
    }
    const auto c = exact_cos_pi(t.pi_multiple), s = exact_sin_pi(t.pi_multiple);
    if (!c || !s) return std::nullopt;
    Complex z{*c, *s};
    for (const auto& [atom, n] : t.atoms) {
        auto u = unit_of(atom);
        if (!u) return std::nullopt;
        if (n < 0) u->im = -u->im;  // a unit number's inverse is its conjugate
        for (long k = std::labs(n.to_long()); k > 0; --k) z = times(z, *u);
    }
    return z;
}

Truth is_one(const Complex& z) {
    const Truth re = is_zero_exactly(z.re - 1);
    if (re == Truth::no) return Truth::no;
    const Truth im = is_zero_exactly(z.im);
    if (im == Truth::no) return Truth::no;
    return re == Truth::yes && im == Truth::yes ? Truth::yes : Truth::unknown;
}

/// θ = qπ + α with α algebraic: no whole number of turns unless α = 0 and q is even, since
/// π is transcendental (7π/4 + 10^-28 is not 7π/4 modulo 2π).
Truth turns_of_pi_and_algebraic(const ex& theta) {
    ex c;
    try {
        c = canonical(theta);
    } catch (const std::exception&) {
        return Truth::unknown;
    }
    numeric q = 0;
    ex rest = 0;
    for (const ex& term : terms_of(c)) {
        if (term.is_equal(Pi)) q += 1;
        else if (is_a<mul>(term) && term.nops() == 2 && term.op(0).is_equal(Pi) && is_a<numeric>(term.op(1)))
            q += ex_to<numeric>(term.op(1));
        else if (is_a<mul>(term) && term.nops() == 2 && term.op(1).is_equal(Pi) && is_a<numeric>(term.op(0)))
            q += ex_to<numeric>(term.op(0));
        else rest += term;
    }
    if (!q.is_rational() || !is_algebraic_number(rest)) return Truth::unknown;
    const Truth zero = is_zero_exactly(rest);
    if (zero == Truth::no) return Truth::no;
    if (zero == Truth::yes) return (q / 2).is_integer() ? Truth::yes : Truth::no;
    return Truth::unknown;
}

}  // namespace

Truth is_whole_turns(const ex& theta) {
    try {
        if (const Truth t = turns_of_pi_and_algebraic(theta); t != Truth::unknown) return t;
        const auto t = angle_terms(theta);
        if (!t || t->atoms.empty()) return Truth::unknown;
        const auto z = rotation_of(*t);
        return z ? is_one(*z) : Truth::unknown;
    } catch (const std::exception&) {
        return Truth::unknown;
    }
}

Truth zero_by_turns(const ex& theta) {
    try {
        auto t = angle_terms(theta);
        if (!t || t->atoms.empty()) return Truth::unknown;
        numeric common = t->pi_multiple.denom();
        for (const auto& [atom, n] : t->atoms) common = lcm(common, n.denom());
        if (common > 12) return Truth::unknown;
        t->pi_multiple *= common;
        for (auto& [atom, n] : t->atoms) n *= common;
        const auto z = rotation_of(*t);
        if (!z) return Truth::unknown;
        const Truth whole = is_one(*z);
        if (whole != Truth::yes) return whole;  // N·θ is not a whole number of turns: θ ≠ 0
        // N·θ = 2πk: k = 0 exactly when |θ| < π/N, which a coarse evaluation shows
        const auto v = real_value(theta, 30);
        if (!v) return Truth::unknown;
        return abs(*v) < numeric(1, 1000) ? Truth::yes : Truth::no;
    } catch (const std::exception&) {
        return Truth::unknown;
    }
}

}  // namespace hamilton
