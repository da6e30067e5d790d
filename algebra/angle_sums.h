// cos and sin of rational combinations of arctangents, arccosines, arcsines and π, exactly.
#pragma once

#include <ginac/ex.h>

#include <optional>
#include <utility>

namespace hamilton {

/// (cos A, sin A) exactly for A = Σ cⱼ Tⱼ + r π, each Tⱼ an atan, acos or asin of a real
/// exact number and the cⱼ, r rational with denominators 1 or 2: the addition formulas for
/// integer multiples (cos 2T = 2cos²T − 1, …), the half-angle formulas for the halves with
/// the sign read off a high-precision value of A. cos(½(acos(61√130/1040) − atan(11/3)))
/// becomes √((1223 + 33√511)/2080). nullopt for any other argument, for more than four
/// atoms or multiples above 12, or when a half angle sits too close to a sign change.
std::optional<std::pair<GiNaC::ex, GiNaC::ex>> cos_sin_of_angle_sum(const GiNaC::ex& angle);

}  // namespace hamilton
