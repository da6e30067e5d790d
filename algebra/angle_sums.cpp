// Angle sums of inverse trig atoms: cos(a ± b) and the half-angle formulas, exactly.
#include "algebra/angle_sums.h"

#include "algebra/arg_relations.h"
#include "algebra/exact.h"
#include "algebra/exact_zero.h"

#include <ginac/ginac.h>

#include <cmath>
#include <map>

namespace hamilton {

using namespace GiNaC;

namespace {

constexpr long kMaxMultiple = 12;
constexpr std::size_t kMaxAtoms = 4;

/// cos T and sin T of one atom.
std::pair<ex, ex> of_atom(const ex& t) {
    const ex a = t.op(0);
    if (is_ex_the_function(t, atan)) {
        const ex h = exact_sqrt(canonical(1 + a * a));
        return {canonical(1 / h), canonical(a / h)};
    }
    const ex co = exact_sqrt(canonical(1 - a * a));
    if (is_ex_the_function(t, acos)) return {a, co};
    return {co, a};  // asin
}

/// (cos, sin) of n·T from those of T, by (cos T + i sin T)ⁿ multiplied out step by step.
std::pair<ex, ex> multiple(const std::pair<ex, ex>& cs, long n) {
    ex c = 1, s = 0;
    const long m = n < 0 ? -n : n;
    for (long k = 0; k < m; ++k) {
        const ex c2 = canonical(c * cs.first - s * cs.second), s2 = canonical(s * cs.first + c * cs.second);
        c = c2;
        s = s2;
    }
    return {c, n < 0 ? canonical(-s) : s};
}

std::pair<ex, ex> angle_add(const std::pair<ex, ex>& a, const std::pair<ex, ex>& b) {
    return {canonical(a.first * b.first - a.second * b.second), canonical(a.second * b.first + a.first * b.second)};
}

}  // namespace

std::optional<std::pair<ex, ex>> cos_sin_of_angle_sum(const ex& angle) {
    // the angle as Σ c·atom + r·π, every coefficient rational
    std::map<ex, numeric, ex_is_less> atoms;
    numeric pi_part = 0;
    const ex e = expand(angle);
    for (std::size_t i = 0; i < (is_a<add>(e) ? e.nops() : 1); ++i) {
        const ex term = is_a<add>(e) ? e.op(i) : e;
        numeric c = 1;
        ex atom;
        for (const ex& f : is_a<mul>(term) ? exvector(term.begin(), term.end()) : exvector{term}) {
            if (is_a<numeric>(f) && ex_to<numeric>(f).is_rational()) c *= ex_to<numeric>(f);
            else if (atom.is_zero() && (is_inverse_trig(f) || f.is_equal(Pi))) atom = f;
            else return std::nullopt;
        }
        if (atom.is_zero()) return std::nullopt;  // a rational number of radians: no closed form
        if (atom.is_equal(Pi)) pi_part += c;
        else atoms[atom] += c;
    }
    if (atoms.empty() || atoms.size() > kMaxAtoms) return std::nullopt;
    // A = B/2 with B of integer coefficients
    bool halves = !pi_part.is_integer();
    for (const auto& [t, c] : atoms) {
        if (!(2 * c).is_integer() || abs(2 * c) > numeric(2 * kMaxMultiple)) return std::nullopt;
        halves = halves || !c.is_integer();
    }
    if (!(2 * pi_part).is_integer()) return std::nullopt;
    const numeric scale = halves ? 2 : 1;
    std::pair<ex, ex> b{1, 0};
    for (const auto& [t, c] : atoms) b = angle_add(b, multiple(of_atom(t), (scale * c).to_long()));
    const numeric pi_turns = scale * pi_part;  // cos(B + mπ) = (−1)^m cos B
    if (!(irem(pi_turns.numer(), 2)).is_zero()) b = {canonical(-b.first), canonical(-b.second)};
    if (!halves) return b;
    // half angle: cos(B/2) = ±√((1 + cos B)/2), sin(B/2) = ±√((1 − cos B)/2), signs from A itself
    const double a = approx(angle);
    if (!std::isfinite(a)) return std::nullopt;
    const double ca = std::cos(a), sa = std::sin(a);
    if (std::fabs(ca) < 1e-9 || std::fabs(sa) < 1e-9) return std::nullopt;
    const ex c = exact_sqrt(canonical((1 + b.first) / 2)), s = exact_sqrt(canonical((1 - b.first) / 2));
    return std::make_pair(ca > 0 ? c : canonical(-c), sa > 0 ? s : canonical(-s));
}

}  // namespace hamilton
