// Angles built from π and inverse trig, decided through e^{iθ}: θ is a whole number of turns
// exactly when e^{iθ} = 1, and for such θ that number is algebraic, so it can be computed
// and compared exactly (2 acos(1/5) = π − 2 asin(1/5); atan √2 + atan(√2/2) = π/2).
#pragma once

#include "algebra/exact_zero.h"

#include <ginac/ex.h>

namespace hamilton {

/// θ ∈ 2πℤ, for θ = qπ + Σ nₖ fₖ(xₖ) with integers nₖ (|nₖ| summing to at most 48), fₖ atan,
/// acos or asin of a real radical expression, and cos qπ, sin qπ known exactly (exact.h);
/// unknown for any other θ.
Truth is_whole_turns(const GiNaC::ex& theta);

/// θ = 0 for θ as above but with rational nₖ and q: Nθ is a whole number of turns (N the
/// common denominator) and |θ| < π/N, or Nθ is not one; unknown for any other θ.
Truth zero_by_turns(const GiNaC::ex& theta);

}  // namespace hamilton
