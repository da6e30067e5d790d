// Quaternion: w + xi + yj + zk with exact GiNaC components, in Eigen's vocabulary.
#pragma once

#include <ginac/ex.h>

#include <array>

namespace hamilton {

struct Value;

/// A quaternion with exact real components. Constructor order is (w, x, y, z),
/// the same as storage and as the notes write it. Components are kept canonical
/// (radicals reduced, expanded) by every operation, so equal results compare equal.
class Quaternion {
public:
    Quaternion() : Quaternion(0, 0, 0, 0) {}
    Quaternion(const GiNaC::ex& w, const GiNaC::ex& x, const GiNaC::ex& y, const GiNaC::ex& z);

    /// The quaternion of a Value of kind quaternion (w, x, y, z); an InternalError otherwise.
    static Quaternion of(const Value& v);
    /// The pure quaternion xi + yj + zk of a point or vector.
    static Quaternion pure(const GiNaC::ex& x, const GiNaC::ex& y, const GiNaC::ex& z);
    static Quaternion unit_i() { return {0, 1, 0, 0}; }
    static Quaternion unit_j() { return {0, 0, 1, 0}; }
    static Quaternion unit_k() { return {0, 0, 0, 1}; }

    const GiNaC::ex& w() const { return c_[0]; }
    const GiNaC::ex& x() const { return c_[1]; }
    const GiNaC::ex& y() const { return c_[2]; }
    const GiNaC::ex& z() const { return c_[3]; }
    const GiNaC::ex& operator[](std::size_t i) const { return c_[i]; }
    const std::array<GiNaC::ex, 4>& components() const { return c_; }

    /// The vector part (0, x, y, z) as a pure quaternion.
    Quaternion vec() const { return pure(x(), y(), z()); }
    Quaternion conjugate() const;
    /// w² + x² + y² + z², exact.
    GiNaC::ex squaredNorm() const;
    /// |q| = √(w² + x² + y² + z²) with radicals reduced.
    GiNaC::ex norm() const;
    /// q̄ / |q|²; throws DomainError("Quaternion::inverse(): zero quaternion") for q = 0.
    Quaternion inverse() const;
    /// q / |q|; throws DomainError for q = 0.
    Quaternion normalized() const;

    bool is_zero() const;
    /// Structural equality of the canonical components (sound and complete for
    /// components in the field of square roots of rationals; see exact_zero.h otherwise).
    bool operator==(const Quaternion& o) const;
    bool operator!=(const Quaternion& o) const { return !(*this == o); }

    Quaternion operator+(const Quaternion& o) const;
    Quaternion operator-(const Quaternion& o) const;
    Quaternion operator-() const;
    /// The Hamilton product: i² = j² = k² = ijk = −1.
    Quaternion operator*(const Quaternion& o) const;
    Quaternion scaled(const GiNaC::ex& s) const;

    /// The contract's component layout.
    Value to_value() const;
    /// A point/vector (x, y, z) from the vector part.
    Value to_point() const;

private:
    struct Expanded {};
    /// Components already canonical up to expansion (sums and products of canonical
    /// forms): only expanded, which keeps them canonical, not re-canonicalised.
    Quaternion(std::array<GiNaC::ex, 4> c, Expanded);

    std::array<GiNaC::ex, 4> c_;
};

}  // namespace hamilton
