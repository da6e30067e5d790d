// The worked steps of single operations that more than one family writes (and a teacher's
// expression, families/expression/), each with one implementation: a complex product, the
// rotation's inverse and products, and slerp.
#pragma once

#include "algebra/quaternion.h"
#include "algebra/rotation.h"
#include "families/solution.h"

#include <ginac/ex.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hamilton {

/// (a + bi)(c + di) expanded term by term, then i² = −1 applied: the two steps and the
/// product (re, im).
std::pair<std::vector<Step>, std::pair<GiNaC::ex, GiNaC::ex>> multiply_steps(const Formula& lhs, const std::pair<GiNaC::ex, GiNaC::ex>& z,
                                                                            const std::pair<GiNaC::ex, GiNaC::ex>& w);

/// q⁻¹ = q̄ for a unit quaternion, with |q|² = 1 shown: one step.
Quaternion unit_inverse(const Quaternion& q, std::vector<Step>& steps);
/// q r, the point as a pure quaternion multiplied by q: one step (`name` is the point's, "r").
Quaternion times_point(const Quaternion& q, const Vec3& point, const std::string& name, std::vector<Step>& steps);
/// (q r) q⁻¹: one step.
Quaternion times_inverse(const Quaternion& qr, const Quaternion& inv, const std::string& name, std::vector<Step>& steps);
/// q r, then (q r) q⁻¹ (reduced to cos θ, sin θ where the half angle has no closed form),
/// then the point read off: the image.
Vec3 rotate_steps(const Quaternion& q, const Quaternion& inv, const Vec3& point, const std::string& name,
                  std::vector<Step>& steps, const Vec3& axis, const GiNaC::ex& angle);

/// q₁·q₂ = w₁w₂ + x₁x₂ + y₁y₂ + z₁z₂.
GiNaC::ex dot4(const Quaternion& a, const Quaternion& b);

/// slerp(q₁, q₂; t) = sin((1−t)Ω)/sin Ω q₁ + sin(tΩ)/sin Ω q₂ along the shorter arc.
struct Slerp {
    Quaternion q1, q2, end;  ///< end: q₂, or −q₂ when q₁·q₂ < 0
    GiNaC::ex t, dot, omega;  ///< dot = q₁·end = cos Ω ≥ 0
    GiNaC::ex a, b;           ///< the weights of q₁ and end
    Quaternion result;
    bool flipped = false, same = false;
};
/// Each component reduced in the cyclotomic field of its angles (algebra/cyclotomic.h).
Quaternion reduced(const Quaternion& q);
/// The interpolation with the shorter arc, or (long) the longer one, q₂ as given. `reduce`:
/// the result reduced in its cyclotomic field (else the weighted sum as it comes, for a caller
/// with a closed form). Throws ParamError (on "angle2") when Ω is no table angle.
Slerp slerp_of(const Quaternion& q1, const Quaternion& q2, const GiNaC::ex& t, bool long_arc = false, bool reduce = true);
/// For rotations about one axis n̂ (or its opposite) by rational multiples of π, the slerp in
/// closed form cos γ + n̂ sin γ, γ = (1 − t)α + tβ (shorter than the weighted sum's nested
/// radicals); nullopt for axes that are not parallel.
std::optional<Quaternion> slerp_about_one_axis(const Vec3& axis1, const GiNaC::ex& angle1, const Vec3& axis2,
                                               const GiNaC::ex& angle2, const Slerp& s);
/// True if some factor of e is a power with a negative exponent of anything but a number: a
/// trig function or a nested radical left below a fraction bar.
bool irrational_denominator(const GiNaC::ex& e);

}  // namespace hamilton
