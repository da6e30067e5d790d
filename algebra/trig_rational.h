// Cosines and sines of rational angles (cos 1, sin(1/2)): polynomial identities among them,
// decided through u = e^{ig} (cis(1)² = cis 2, cos²1 − sin²1 = cos 2, 2 sin 1 cos 1 = sin 2).
#pragma once

#include "algebra/exact_zero.h"

#include <ginac/ex.h>

namespace hamilton {

/// e = 0 for e a polynomial in cos rₖ and sin rₖ (rₖ nonzero rationals) with algebraic
/// coefficients: with g the rₖ's greatest common divisor and u = e^{ig}, cos rₖ and sin rₖ
/// are Laurent monomials in u, and since u is transcendental (Lindemann–Weierstrass) e
/// vanishes exactly when every coefficient of the Laurent polynomial does. Unknown for any
/// other e, or when a multiple rₖ/g exceeds 64.
Truth zero_by_exponentials(const GiNaC::ex& e);

}  // namespace hamilton
