// Inverse trig of numbers whose direction is a Gaussian rational, in a basis where relations are visible.
#pragma once

#include <ginac/ex.h>
#include <ginac/numeric.h>

#include <map>
#include <optional>
#include <utility>

namespace hamilton {

/// An angle written as r·π + Σ n_p·θ_p, where θ_p = arg(a + bi) for the Gaussian prime
/// a + bi (a > b > 0, a² + b² = p) over each prime p ≡ 1 (mod 4). The θ_p and π are
/// linearly independent over ℚ (unique factorisation in ℤ[i]), so two such angles are
/// equal exactly when their decompositions are; with Baker's theorem, a linear form
/// A₀ + A_π π + Σ A_p θ_p with algebraic coefficients vanishes only if every A does.
struct ArgDecomposition {
    GiNaC::numeric pi_multiple;               ///< r
    std::map<long, GiNaC::numeric> primes;    ///< p → n_p (non-zero)
};

/// The decomposition of atan(a), acos(a) or asin(a) (a real exact number, |a| ≤ 1 for
/// acos and asin) when the point x + iy whose argument it is — 1 + ia, a + i√(1−a²),
/// √(1−a²) + ia — has y/x rational (or x = 0); nullopt otherwise, or when the Gaussian
/// integer to factor exceeds 10¹² (trial division stays cheap below).
std::optional<ArgDecomposition> decompose_inverse_trig(const GiNaC::ex& atom);

/// The point x + iy whose argument atan(a), acos(a) or asin(a) is: (1, a), (a, √(1−a²)),
/// (√(1−a²), a), exactly; nullopt for another function or an argument that is not real.
std::optional<std::pair<GiNaC::ex, GiNaC::ex>> inverse_trig_point(const GiNaC::ex& atom);

/// True if e is atan, acos or asin of something.
bool is_inverse_trig(const GiNaC::ex& e);

}  // namespace hamilton
