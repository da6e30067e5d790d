// Quaternion: exact Hamilton algebra over GiNaC expressions.
#include "algebra/quaternion.h"

#include "algebra/exact.h"
#include "algebra/value.h"
#include "common/error.h"

#include <ginac/ginac.h>

#include <stdexcept>

namespace hamilton {

using GiNaC::ex;

Quaternion::Quaternion(const ex& w, const ex& x, const ex& y, const ex& z)
    : c_{canonical(w), canonical(x), canonical(y), canonical(z)} {}

namespace {
/// Sums and products of canonical elements of ℚ(√2, √3, …) stay canonical once expanded;
/// products of nested radicals or of trig functions need the whole canonical form
/// (√a√b, cos²x + sin²x).
ex expanded_canonical(const ex& e) {
    const ex x = e.expand();
    return is_flat_canonical(x) || !has_atom_products(x) ? x : canonical(x);
}
}  // namespace

Quaternion::Quaternion(std::array<ex, 4> c, Expanded)
    : c_{expanded_canonical(c[0]), expanded_canonical(c[1]), expanded_canonical(c[2]), expanded_canonical(c[3])} {}

Quaternion Quaternion::pure(const ex& x, const ex& y, const ex& z) { return {0, x, y, z}; }

Quaternion Quaternion::conjugate() const { return {{w(), -x(), -y(), -z()}, Expanded{}}; }

ex Quaternion::squaredNorm() const {
    return canonical(w() * w() + x() * x() + y() * y() + z() * z());
}

ex Quaternion::norm() const { return exact_sqrt(squaredNorm()); }

bool Quaternion::is_zero() const {
    return c_[0].is_zero() && c_[1].is_zero() && c_[2].is_zero() && c_[3].is_zero();
}

Quaternion Quaternion::inverse() const {
    if (is_zero()) throw DomainError("Quaternion::inverse(): zero quaternion");
    return conjugate().scaled(1 / squaredNorm());
}

Quaternion Quaternion::normalized() const {
    if (is_zero()) throw DomainError("Quaternion::normalized(): zero quaternion");
    return scaled(1 / norm());
}

bool Quaternion::operator==(const Quaternion& o) const {
    for (std::size_t i = 0; i < 4; ++i)
        if (!(c_[i] - o.c_[i]).expand().is_zero()) return false;
    return true;
}

Quaternion Quaternion::operator+(const Quaternion& o) const {
    return {{w() + o.w(), x() + o.x(), y() + o.y(), z() + o.z()}, Expanded{}};
}

Quaternion Quaternion::operator-(const Quaternion& o) const {
    return {{w() - o.w(), x() - o.x(), y() - o.y(), z() - o.z()}, Expanded{}};
}

Quaternion Quaternion::operator-() const { return {{-w(), -x(), -y(), -z()}, Expanded{}}; }

Quaternion Quaternion::operator*(const Quaternion& o) const {
    // (w + v)(w' + v') = ww' − v·v' + w v' + w' v + v × v'
    return {{w() * o.w() - x() * o.x() - y() * o.y() - z() * o.z(),
             w() * o.x() + x() * o.w() + y() * o.z() - z() * o.y(),
             w() * o.y() + y() * o.w() + z() * o.x() - x() * o.z(),
             w() * o.z() + z() * o.w() + x() * o.y() - y() * o.x()},
            Expanded{}};
}

Quaternion Quaternion::scaled(const ex& s) const {
    const ex c = canonical(s);
    return {{c * w(), c * x(), c * y(), c * z()}, Expanded{}};
}

Quaternion Quaternion::of(const Value& v) {
    if (v.kind != Kind::quaternion || v.components.size() != 4) throw InternalError("Quaternion::of(): not a quaternion");
    return {v.components[0], v.components[1], v.components[2], v.components[3]};
}

Value Quaternion::to_value() const { return {Kind::quaternion, {w(), x(), y(), z()}}; }

Value Quaternion::to_point() const { return Value::point(x(), y(), z()); }

}  // namespace hamilton
