// Rotations by unit quaternions, and the vector algebra they need.
#include "algebra/rotation.h"

#include "algebra/exact.h"
#include "common/error.h"

#include <ginac/ginac.h>

#include <stdexcept>

namespace hamilton {

using GiNaC::ex;

ex dot(const Vec3& a, const Vec3& b) { return canonical(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]); }

ex length(const Vec3& v) { return exact_sqrt(dot(v, v)); }

Vec3 cross(const Vec3& a, const Vec3& b) {
    return {canonical(a[1] * b[2] - a[2] * b[1]), canonical(a[2] * b[0] - a[0] * b[2]),
            canonical(a[0] * b[1] - a[1] * b[0])};
}

Vec3 normalise(const Vec3& n) {
    const ex len = length(n);
    if (len.is_zero()) throw DomainError("normalise(): zero axis");
    return {canonical(n[0] / len), canonical(n[1] / len), canonical(n[2] / len)};
}

Quaternion rotation_quaternion(const Vec3& axis, const ex& angle) {
    const Vec3 n = normalise(axis);
    const ex c = exact_cos(angle / 2), s = exact_sin(angle / 2);
    return {c, s * n[0], s * n[1], s * n[2]};
}

Vec3 rotate(const Quaternion& q, const Vec3& point) {
    const Quaternion r = q * Quaternion::pure(point[0], point[1], point[2]) * q.inverse();
    return {r.x(), r.y(), r.z()};
}

std::array<ex, 9> rotation_matrix(const Quaternion& q) {
    const ex w = q.w(), x = q.x(), y = q.y(), z = q.z();
    const ex n = q.squaredNorm();  // 1 for a unit quaternion; kept so any q works
    auto c = [&](const ex& e) { return canonical(e / n); };
    return {c(w * w + x * x - y * y - z * z), c(2 * (x * y - w * z)), c(2 * (x * z + w * y)),
            c(2 * (x * y + w * z)), c(w * w - x * x + y * y - z * z), c(2 * (y * z - w * x)),
            c(2 * (x * z - w * y)), c(2 * (y * z + w * x)), c(w * w - x * x - y * y + z * z)};
}

ex triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 ab{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, ac{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    return canonical(length(cross(ab, ac)) / 2);
}

}  // namespace hamilton
