// Angles and the principal argument, found by quadrant reasoning rather than floats.
#pragma once

#include <ginac/ex.h>

#include <optional>
#include <string>

namespace hamilton {

/// The principal range asked for an argument: [0, 2π) as in the notes, or (−π, π].
enum class ArgRange { zero_to_two_pi, minus_pi_to_pi };

/// "[0,2pi)" / "(-pi,pi]"; throws std::invalid_argument otherwise.
ArgRange arg_range_from_text(const std::string& text);
std::string arg_range_text(ArgRange r);

/// Where a point of the Argand diagram lies, as the solution explains it.
enum class Placement { origin, positive_real, negative_real, positive_imaginary,
                       negative_imaginary, first, second, third, fourth };

struct Argument {
    GiNaC::ex theta;       ///< exact, in the asked range: π/4, 2π/3, π + atan(2)…
    GiNaC::ex reference;   ///< the acute reference angle α = atan(|y|/|x|), exact
    Placement placement;
};

/// The principal argument of x + iy (exact reals, not both 0): the quadrant from the
/// signs of x and y, the reference angle from the exact table of tan values (or
/// atan(·) when |y/x| is not the tangent of a rational multiple of π), then θ = α,
/// π − α, π + α or 2π − α (−π + α, −α in the other range).
/// Throws std::domain_error for x = y = 0.
Argument principal_argument(const GiNaC::ex& x, const GiNaC::ex& y, ArgRange range);

/// θ reduced into the range exactly (θ must be a real exact expression).
GiNaC::ex reduce_angle(const GiNaC::ex& theta, ArgRange range);

/// True if theta lies in the range (exact comparison).
bool in_range(const GiNaC::ex& theta, ArgRange range);

/// The angle θ in [0, π] with cos θ = c, when θ is a rational multiple of π whose cosine the
/// exact table knows (acos(−1/2) = 2π/3, acos((√6+√2)/4) = π/12) or that is written as a
/// cosine (acos(cos(π/9)) = π/9), denominators up to 72; nullopt otherwise, also for |c| > 1. Reading a rotation angle back off a quaternion (θ = 2 acos w) and the slerp
/// angle (cos Ω = q₁·q₂) need this rather than GiNaC's acos, which leaves most of them unevaluated.
std::optional<GiNaC::ex> table_acos(const GiNaC::ex& c);

}  // namespace hamilton
