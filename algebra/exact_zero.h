// Deciding e = 0 exactly for real expressions built from rationals, radicals, π and exact trig.
#pragma once

#include <ginac/ex.h>
#include <ginac/numeric.h>

#include <optional>

namespace hamilton {

enum class Truth { yes, no, unknown };

/// Whether e is exactly zero, by a sound route:
///  1. the canonical form (exact.h) is structurally 0 → yes;
///  2. it lies in ℚ(√p₁, …, √pₙ) (no nested radicals, no other atoms) → no, since the
///     square-free radicals are linearly independent over ℚ;
///  3. π is transcendental: e = a₀ + a₁π + … is zero iff every aₖ is;
///  4. otherwise a high-precision evaluation: far from 0 → no; close to 0 → the
///     separation bound of Burnikel–Fleischer–Mehlhorn–Schirra for real radical
///     expressions says how close a nonzero value can come, and evaluating past
///     that bound proves it (nested radicals such as √(2+√3) = (√6+√2)/2);
///  5. unknown when the bound is beyond reach or e holds other transcendental atoms.
Truth is_zero_exactly(const GiNaC::ex& e);

/// a = b decided by is_zero_exactly(a − b).
Truth equal_exactly(const GiNaC::ex& a, const GiNaC::ex& b);

/// e is built from rationals, cos and sin of rational multiples of π, +, × and rational
/// powers only: an algebraic number.
bool is_algebraic_number(const GiNaC::ex& e);

/// e evaluated with `digits` decimal digits; nullopt where it is not a real number.
std::optional<GiNaC::numeric> real_value(const GiNaC::ex& e, long digits);

/// A double approximation (for tolerances, diagrams and the fast reject).
double approx(const GiNaC::ex& e);

}  // namespace hamilton
