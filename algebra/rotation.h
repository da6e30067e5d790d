// Rotations of 3-space by unit quaternions: q = cos(θ/2) + sin(θ/2) n̂, r' = q r q⁻¹.
#pragma once

#include "algebra/quaternion.h"

#include <ginac/ex.h>

#include <array>

namespace hamilton {

using Vec3 = std::array<GiNaC::ex, 3>;

/// n / |n| exactly; throws std::domain_error("normalise(): zero axis") for n = 0.
Vec3 normalise(const Vec3& n);
GiNaC::ex length(const Vec3& v);
Vec3 cross(const Vec3& a, const Vec3& b);
GiNaC::ex dot(const Vec3& a, const Vec3& b);

/// The unit quaternion rotating by angle (radians, exact) anticlockwise about axis
/// (right-hand rule); the axis need not be a unit vector.
Quaternion rotation_quaternion(const Vec3& axis, const GiNaC::ex& angle);

/// q r q⁻¹ for the point r as a pure quaternion.
Vec3 rotate(const Quaternion& q, const Vec3& point);

/// The 3×3 matrix of the rotation by the unit quaternion q, acting on column
/// vectors, row by row (from the components, not from q r q⁻¹: an independent route).
std::array<GiNaC::ex, 9> rotation_matrix(const Quaternion& q);

/// The area of the triangle abc: |(b − a) × (c − a)| / 2, radicals reduced.
GiNaC::ex triangle_area(const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace hamilton
