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

/// (cos, sin) of a + b from those of a and b.
std::pair<ex, ex> angle_add(const std::pair<ex, ex>& a, const std::pair<ex, ex>& b) {
    return {canonical(a.first * b.first - a.second * b.second), canonical(a.second * b.first + a.first * b.second)};
}

/// cos T and sin T of one atom: its point (x, y) scaled to length 1 (only atan's is longer).
std::optional<std::pair<ex, ex>> of_atom(const ex& t) {
    const auto xy = inverse_trig_point(t);
    if (!xy || !is_ex_the_function(t, atan)) return xy;
    const ex h = exact_sqrt(canonical(1 + xy->second * xy->second));
    return std::make_pair(canonical(1 / h), canonical(xy->second / h));
}

/// (cos, sin) of n·T from those of T, adding T to itself |n| times.
std::pair<ex, ex> multiple(const std::pair<ex, ex>& cs, long n) {
    std::pair<ex, ex> out{1, 0};
    for (long k = 0; k < (n < 0 ? -n : n); ++k) out = angle_add(out, cs);
    return n < 0 ? std::make_pair(out.first, canonical(-out.second)) : out;
}

}  // namespace

std::optional<std::pair<ex, ex>> cos_sin_of_angle_sum(const ex& angle) {
    // the angle as Σ c·atom + r·π, every coefficient rational
    std::map<ex, numeric, ex_is_less> atoms;
    numeric pi_part = 0;
    for (const ex& term : terms_of(expand(angle))) {
        numeric c = 1;
        ex atom;
        for (const ex& f : factors_of(term)) {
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
    for (const auto& [t, c] : atoms) {
        const auto cs = of_atom(t);
        if (!cs) return std::nullopt;
        b = angle_add(b, multiple(*cs, (scale * c).to_long()));
    }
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
