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
    CHECK_THROWS_AS(normalise({0, 0, 0}), DomainError);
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

namespace {
/// True if e has a cos or sin squared (or to any power) or in a denominator.
bool has_trig_power(const ex& e) {
    if (is_a<power>(e) && (is_ex_the_function(e.op(0), cos) || is_ex_the_function(e.op(0), sin))) return true;
    for (std::size_t i = 0; i < e.nops(); ++i)
        if (has_trig_power(e.op(i))) return true;
    return false;
}
}  // namespace

TEST_CASE("rotation: at twenty non-table angles q r q^-1 agrees with Rodrigues' formula, with no trig squared") {
    // Rodrigues: r' = r cos θ + (n × r) sin θ + n (n·r)(1 − cos θ), a second route that never
    // builds a quaternion or a half angle
    const std::vector<numeric> angles = {numeric(1, 9),  numeric(2, 9),   numeric(5, 18), numeric(7, 18),
                                         numeric(4, 9),  numeric(5, 9),   numeric(11, 18), numeric(13, 18),
                                         numeric(7, 9),  numeric(8, 9),   numeric(17, 18), numeric(10, 9),
                                         numeric(1, 18), numeric(1, 7),   numeric(2, 7),  numeric(3, 7),
                                         numeric(5, 7),  numeric(1, 11),  numeric(7, 36), numeric(25, 18)};
    const std::vector<Vec3> axes = {{0, 0, 1}, {1, 2, 2}, {2, 3, 6}, {1, 1, 1}};
    const Vec3 r{1, 2, 3};
    int checked = 0;
    for (std::size_t a = 0; a < angles.size(); ++a) {
        const ex theta = angles[a] * Pi;
        const Vec3 axis = axes[a % axes.size()];
        CAPTURE(theta);
        CAPTURE(axis[0]);
        const Vec3 n = normalise(axis);
        const ex c = exact_cos(theta), s = exact_sin(theta);
        const Vec3 nxr = cross(n, r);
        const ex nr = dot(n, r);
        const Quaternion q = rotation_quaternion(axis, theta);
        CHECK(same(q.squaredNorm(), 1));
        const Vec3 image = rotate(q, r);
        const auto m = rotation_matrix(q);
        for (int i = 0; i < 3; ++i) {
            const ex rodrigues = r[i] * c + nxr[i] * s + n[i] * nr * (1 - c);
            CHECK(equal_exactly(image[i], rodrigues) == Truth::yes);
            CHECK(canonical(image[i] - rodrigues).is_zero());  // the canonical form sees it too
            CHECK_FALSE(has_trig_power(image[i]));
            for (int j = 0; j < 3; ++j) CHECK_FALSE(has_trig_power(m[3 * i + j]));
        }
        // a nudged point is not equal
        CHECK(equal_exactly(image[0], r[0] * c + nxr[0] * s + n[0] * nr * (1 - c) + numeric(1, 1000000)) == Truth::no);
        ++checked;
    }
    CHECK(checked == 20);
}

TEST_CASE("rotation: at 72 and 15 degrees keys are combined radicals (sin 72 from the product of the half angles)") {
    // about z, (1,0,0) goes to (cos θ, sin θ, 0): the display form names the table values
    const Vec3 at72 = rotate(rotation_quaternion({0, 0, 1}, 2 * Pi / 5), {1, 0, 0});
    CHECK(text(at72[0]) == "(sqrt(5) - 1)/4");
    CHECK(text(at72[1]) == "sqrt(10 + 2*sqrt(5))/4");
    const Vec3 at15 = rotate(rotation_quaternion({0, 0, 1}, Pi / 12), {1, 0, 0});
    CHECK(text(at15[0]) == "(sqrt(6) + sqrt(2))/4");
    CHECK(text(at15[1]) == "(sqrt(6) - sqrt(2))/4");
    // √(2−√3) denests: (√6 − √2)/2
    CHECK(text(exact_sqrt(2 - sqrt(ex(3)))) == "(sqrt(6) - sqrt(2))/2");
}
