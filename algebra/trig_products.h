// Cosines and sines of rational multiples of π: reduced angles, and products written as sums.
#pragma once

#include <ginac/ex.h>
#include <ginac/numeric.h>

namespace hamilton {

/// q reduced into [0, 2): the angle qπ taken modulo 2π.
GiNaC::numeric mod_two(const GiNaC::numeric& q);

/// cos(qπ) (sine false) or sin(qπ) (sine true) exactly: the table value of exact.h when
/// there is one, else the function of the angle reduced into [0, π] (cos(2π − x) = cos x,
/// sin(2π − x) = −sin x), so that equal atoms are written alike.
GiNaC::ex trig_of_pi(bool sine, const GiNaC::numeric& q);

/// If f is cos(qπ) or sin(qπ) with q rational, or a positive integer power of one, sets
/// sine, q and the power n and returns true.
bool trig_power(const GiNaC::ex& f, bool& sine, GiNaC::numeric& q, long& n);

/// e (expanded) with each term that multiplies two or more such factors written as a sum
/// of single ones by the product-to-sum rules (2 cos a cos b = cos(a−b) + cos(a+b), …):
/// cos²x + sin²x becomes 1, 2 sin x cos x becomes sin 2x, and no trig function is left
/// squared. The result is canonical. A term of trig degree above 64 is left as it is.
GiNaC::ex linearise_trig(const GiNaC::ex& e);

}  // namespace hamilton
