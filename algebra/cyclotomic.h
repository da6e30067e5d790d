// Real numbers built from cos and sin of rational multiples of π, reduced in the cyclotomic
// field they live in: no trig function left in a denominator, sums combined (slerp's weights
// sin((1−t)Ω)/sin Ω times the quaternions' components, where the whole is often 1 or cos 80°).
#pragma once

#include "algebra/exact_zero.h"

#include <ginac/ex.h>

namespace hamilton {

/// e written as Σ cⱼ cos(jπ/M) with rational cⱼ (j below the degree of the field), each
/// cosine through the table where it has a closed form, when e is a rational function with
/// rational coefficients of cos(qπ) and sin(qπ) and that form is proven equal and shorter as
/// printed; e itself otherwise (also for anything else in e, such as a square root).
GiNaC::ex reduce_cyclotomic(const GiNaC::ex& e);

/// e = 0 decided in the cyclotomic field e lives in, for e a rational function with rational
/// coefficients of cos(qπ), sin(qπ), √2, √3, √5 (and their products) and the table's nested
/// radicals (√(2+√2), √(10−2√5), …): those are exact elements of ℚ(e^{iπ/M}), where a number
/// is 0 exactly when its reduction modulo the cyclotomic polynomial is. Unknown for anything
/// else in e, for a field of order past 288, or for a divisor that is 0.
Truth zero_in_cyclotomic_field(const GiNaC::ex& e);

}  // namespace hamilton
