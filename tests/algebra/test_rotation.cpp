// Rotations by q r q^-1: the notes' examples, and cross-checks against the rotation matrix.
#include "algebra/rotation.h"

#include "tests/test_support.h"

#include <random>

using namespace hamilton;
using namespace GiNaC;
using hamilton::test::ex_of;
using hamilton::test::same;

namespace {
bool same_point(const Vec3& a, const Vec3& b) { return same(a[0], b[0]) && same(a[1], b[1]) && same(a[2], b[2]); }
Vec3 matrix_times(const std::array<ex, 9>& m, const Vec3& r) {
    Vec3 out;
    for (int i = 0; i < 3; ++i) out[i] = canonical(m[3 * i] * r[0] + m[3 * i + 1] * r[1] + m[3 * i + 2] * r[2]);
    return out;
}
}  // namespace

TEST_CASE("rotation: (1,2,3) through 120 degrees about (1,1,1) goes to (3,1,2) via q r = -3 + i + 2k") {
    const Quaternion q = rotation_quaternion({1, 1, 1}, 2 * Pi / 3);
    CHECK(same(q, "1/2", "1/2", "1/2", "1/2"));
    const Quaternion qr = q * Quaternion::pure(1, 2, 3);
    CHECK(qr == Quaternion(-3, 1, 0, 2));
    CHECK(qr * q.inverse() == Quaternion(0, 3, 1, 2));
    CHECK(same_point(rotate(q, {1, 2, 3}), {3, 1, 2}));
}

TEST_CASE("rotation: (1,2,3) through 90 degrees about the z-axis goes to (-2,1,3) via q r = (-3 - i + 3j + 3k)/sqrt(2)") {
    const Quaternion q = rotation_quaternion({0, 0, 1}, Pi / 2);
    CHECK(same(q, "sqrt(2)/2", "0", "0", "sqrt(2)/2"));
    const Quaternion qr = q * Quaternion::pure(1, 2, 3);
    CHECK(same(qr, "-3/sqrt(2)", "-1/sqrt(2)", "3/sqrt(2)", "3/sqrt(2)"));
    CHECK(same_point(rotate(q, {1, 2, 3}), {-2, 1, 3}));
}

TEST_CASE("rotation: the notes' triangle turned 60 degrees about z, area 3 sqrt(2) before and after") {
    const Quaternion q = rotation_quaternion({0, 0, 1}, Pi / 3);
    const Vec3 a{1, -1, 0}, b{2, 1, -1}, c{-1, 1, 2};
    const Vec3 a2 = rotate(q, a), b2 = rotate(q, b), c2 = rotate(q, c);
    CHECK(same_point(a2, {ex_of("(1+sqrt(3))/2"), ex_of("(sqrt(3)-1)/2"), 0}));
    CHECK(same_point(b2, {ex_of("1-sqrt(3)/2"), ex_of("sqrt(3)+1/2"), -1}));
    CHECK(same_point(c2, {ex_of("-(1+sqrt(3))/2"), ex_of("(1-sqrt(3))/2"), 2}));
    // the notes' decimals: A'(1.366, 0.366, 0), B'(0.134, 2.23, -1), C'(-1.366, -0.366, 2)
    CHECK(approx(a2[0]) == doctest::Approx(1.366).epsilon(0.001));
    CHECK(approx(b2[1]) == doctest::Approx(2.23).epsilon(0.001));
    CHECK(same(triangle_area(a, b, c), 3 * sqrt(ex(2))));
    CHECK(same(triangle_area(a2, b2, c2), 3 * sqrt(ex(2))));
}

TEST_CASE("rotation: a non-unit axis is normalised, and a zero axis is refused") {
    const Vec3 n = normalise({1, 2, 2});
    CHECK(same_point(n, {ex_of("1/3"), ex_of("2/3"), ex_of("2/3")}));
    CHECK_THROWS_AS(normalise({0, 0, 0}), std::domain_error);
}

TEST_CASE("rotation: random draws agree with the rotation matrix, undo with -theta, keep lengths") {
    std::mt19937_64 rng(hamilton::test::test_seed());
    const std::vector<Vec3> axes = {{0, 0, 1}, {1, 1, 1}, {1, 2, 2}, {0, 3, 4}, {2, -3, 6}, {1, -1, 0}};
    std::uniform_int_distribution<int> d(-5, 5), pick(0, static_cast<int>(axes.size()) - 1), twelfth(-12, 12);
    for (int n = 0; n < 40; ++n) {
        const Vec3 axis = axes[pick(rng)], r{d(rng), d(rng), d(rng)};
        const ex theta = numeric(twelfth(rng), 6) * Pi;  // multiples of 30°
        CAPTURE(n);
        CAPTURE(theta);
        const Quaternion q = rotation_quaternion(axis, theta);
        CHECK(same(q.squaredNorm(), 1));
        const Vec3 image = rotate(q, r);
        CHECK(same_point(image, matrix_times(rotation_matrix(q), r)));
        CHECK(same_point(rotate(rotation_quaternion(axis, -theta), image), r));
        CHECK(same(dot(image, image), dot(r, r)));
        // composition: rotating twice equals rotating by q2 q1
        const Quaternion q2 = rotation_quaternion(axes[pick(rng)], numeric(twelfth(rng), 4) * Pi);
        CHECK(same_point(rotate(q2, image), rotate(q2 * q, r)));
    }
}
