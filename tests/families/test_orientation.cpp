// The orientation families and the n-th roots: the notes-style examples worked by hand, and
// random draws checked by a second route that shares no code with the family (matrices built
// from cos and sin for Euler angles and gimbal lock, the matrix of q for from_matrix, q rebuilt
// from axis and angle, slerp in doubles, wⁿ multiplied out for the roots).
#include "algebra/exact.h"
#include "algebra/exact_zero.h"
#include "algebra/reader.h"
#include "algebra/rotation.h"
#include "families/family.h"
#include "families/random.h"

#include "tests/test_support.h"

#include <cmath>

using namespace hamilton;
using namespace GiNaC;
using hamilton::test::ex_of;
using hamilton::test::same;

namespace {

using Matrix = std::array<ex, 9>;

const Family& family(const std::string& name) {
    const Family* f = find_family(name);
    REQUIRE(f != nullptr);
    return *f;
}


Quaternion read_quaternion(const std::string& text) {
    std::vector<ex> c = read_answer(text).value.components;
    c.resize(4, 0);
    return {c[0], c[1], c[2], c[3]};
}

ex angle_of(const std::string& text) { return read_answer(text).value.components[0]; }

/// About x (0), y (1) or z (2), from cos and sin: the textbook matrices.
Matrix elementary(int axis, const ex& angle) {
    const ex c = exact_cos(angle), s = exact_sin(angle);
    if (axis == 0) return {1, 0, 0, 0, c, -s, 0, s, c};
    if (axis == 1) return {c, 0, s, 0, 1, 0, -s, 0, c};
    return {c, -s, 0, s, c, 0, 0, 0, 1};
}

Matrix times(const Matrix& a, const Matrix& b) {
    Matrix m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            ex sum = 0;
            for (int k = 0; k < 3; ++k) sum += a[static_cast<std::size_t>(3 * i + k)] * b[static_cast<std::size_t>(3 * k + j)];
            m[static_cast<std::size_t>(3 * i + j)] = canonical(sum);
        }
    return m;
}

bool same_matrix(const Matrix& a, const Matrix& b) {
    for (std::size_t k = 0; k < 9; ++k)
        if (equal_exactly(a[k], b[k]) != Truth::yes) return false;
    return true;
}

bool same_rotation(const Quaternion& a, const Quaternion& b) { return a == b || a == -b; }

Matrix matrix_param(const std::string& text) {
    const Value v = read_answer(text).value;
    REQUIRE(v.kind == Kind::matrix);
    Matrix m;
    for (std::size_t k = 0; k < 9; ++k) m[k] = v.components[k];
    return m;
}

}  // namespace

TEST_CASE("rotation.axis_angle: theta = 2 acos w and n = v / sin(theta/2), with -q taken when w < 0") {
    const Family& f = family("rotation.axis_angle");
    // q = (1 + i + j + k)/2: cos(θ/2) = 1/2, θ = 2π/3, sin(θ/2) = √3/2, n = (1,1,1)/√3 by hand
    Solution s = f.solve({{"q", "1/2+1/2i+1/2j+1/2k"}});
    CHECK(same(s.answer("angle").components[0], 2 * Pi / 3));
    for (int i = 0; i < 3; ++i) CHECK(same(s.answer("axis").components[i], sqrt(ex(3)) / 3));
    // w < 0: −q = (1 − i − j − k)/2, the same rotation with θ = 2π/3 about −(1,1,1)/√3
    s = f.solve({{"q", "-1/2+1/2i+1/2j+1/2k"}});
    CHECK(same(s.answer("angle").components[0], 2 * Pi / 3));
    CHECK(same(s.answer("axis").components[0], -sqrt(ex(3)) / 3));
    CHECK(s.steps[1].title.text.find("w < 0") == 0);
    // a half turn: q = i, θ = π about (1,0,0), and −n̂ is right too
    s = f.solve({{"q", "i"}});
    CHECK(same(s.answer("angle").components[0], Pi));
    REQUIRE(f.also_accepted({{"q", "i"}}, "axis").size() == 1);
    // θ = 0: every unit axis is right, and nothing longer
    s = f.solve({{"q", "1"}});
    CHECK(same(s.answer("angle").components[0], 0));
    CHECK(f.accepts({{"q", "1"}}, "axis", Value::point(0, ex(3) / 5, ex(4) / 5)).has_value());
    CHECK_FALSE(f.accepts({{"q", "1"}}, "axis", Value::point(1, 1, 0)).has_value());
    CHECK_FALSE(f.accepts({{"q", "i"}}, "axis", Value::point(0, 1, 0)).has_value());
    CHECK_THROWS_AS(f.solve({{"q", "1+i"}}), ParamError);  // |q|² = 2: not a rotation

    Rng rng(hamilton::test::test_seed());
    for (int k = 0; k < 30; ++k) {
        const Params p = f.draw(rng);
        CAPTURE(p[0].second);
        const Solution d = f.solve(p);
        const ex theta = d.answer("angle").components[0];
        const auto& n = d.answer("axis").components;
        CHECK(approx(theta) >= 0);
        CHECK(approx(theta) <= M_PI + 1e-12);
        // the second route: cos(θ/2) + sin(θ/2) n̂ rebuilt, equal to ±q
        CHECK(same_rotation(rotation_quaternion({n[0], n[1], n[2]}, theta), read_quaternion(p[0].second)));
    }
}

TEST_CASE("rotation.from_matrix: the branch of the largest of T, R11, R22, R33, and the matrix of q is R again") {
    const Family& f = family("rotation.from_matrix");
    // 90° about z: T = 1 is the largest, w = √2/2, z = (R21 − R12)/(4w) = 2/(2√2) = √2/2
    CHECK(Quaternion::of(f.solve({{"matrix", "[[0,-1,0],[1,0,0],[0,0,1]]"}}).answer()) ==
          Quaternion(sqrt(ex(2)) / 2, 0, 0, sqrt(ex(2)) / 2));
    // a half turn about x: T = −1 < R11 = 1, so x comes first: x = √(1 + 1 + 1 + 1)/2 = 1
    const Solution half = f.solve({{"matrix", "[[1,0,0],[0,-1,0],[0,0,-1]]"}});
    CHECK(Quaternion::of(half.answer()) == Quaternion(0, 1, 0, 0));
    CHECK(half.steps[1].title.text == "Start from x");
    // 120° about (1,1,1): the cyclic permutation, q = (1 + i + j + k)/2
    CHECK(Quaternion::of(f.solve({{"matrix", "[[0,0,1],[1,0,0],[0,1,0]]"}}).answer()) == Quaternion(ex(1) / 2, ex(1) / 2, ex(1) / 2, ex(1) / 2));
    CHECK_THROWS_AS(f.solve({{"matrix", "[[1,0,0],[0,1,0],[0,0,-1]]"}}), ParamError);  // a reflection
    CHECK_THROWS_AS(f.solve({{"matrix", "[[1,1,0],[0,1,0],[0,0,1]]"}}), ParamError);   // not orthogonal

    Rng rng(hamilton::test::test_seed());
    for (int k = 0; k < 30; ++k) {
        const Params p = f.draw(rng);
        CAPTURE(p[0].second);
        const Quaternion q = Quaternion::of(f.solve(p).answer());
        CHECK(approx(q.w()) >= 0);
        CHECK(same(q.squaredNorm(), 1));
        const auto m = rotation_matrix(q);
        CHECK(same_matrix(Matrix(m), matrix_param(p[0].second)));
    }
}

TEST_CASE("rotation.euler: q_z q_y q_x has the matrix R_z R_y R_x of the three turns") {
    const Family& f = family("rotation.euler");
    // pitch 90°, roll 90°: (√2/2)(1 + j) · (√2/2)(1 + i) = (1 + i + j + ji)/2 = (1 + i + j − k)/2
    CHECK(Quaternion::of(f.solve({{"yaw", "0"}, {"pitch", "90deg"}, {"roll", "90deg"}}).answer()) ==
          Quaternion(ex(1) / 2, ex(1) / 2, ex(1) / 2, ex(-1) / 2));
    Rng rng(hamilton::test::test_seed());
    for (int k = 0; k < 30; ++k) {
        const Params p = f.draw(rng);
        CAPTURE(p[0].second + " " + p[1].second + " " + p[2].second);
        const Quaternion q = Quaternion::of(f.solve(p).answer());
        const Matrix expected = times(elementary(2, angle_of(p[0].second)),
                                      times(elementary(1, angle_of(p[1].second)), elementary(0, angle_of(p[2].second))));
        CHECK(same_matrix(Matrix(rotation_matrix(q)), expected));
    }
}

TEST_CASE("rotation.gimbal: at pitch 90 degrees R_z(yaw) R_y R_x(roll) = R_z(yaw - roll) R_y") {
    const Family& f = family("rotation.gimbal");
    CHECK(same(f.solve({{"yaw", "120deg"}, {"roll", "30deg"}}).answer().components[0], Pi / 2));
    CHECK(same(f.solve({{"yaw", "30deg"}, {"roll", "300deg"}}).answer().components[0], Pi / 2));   // −270° ≡ 90°
    CHECK(same(f.solve({{"yaw", "-90deg"}, {"roll", "90deg"}}).answer().components[0], Pi));       // −180° is outside (−180°, 180°]
    Rng rng(hamilton::test::test_seed());
    for (int k = 0; k < 30; ++k) {
        const Params p = f.draw(rng);
        CAPTURE(p[0].second + " " + p[1].second);
        const ex phi = f.solve(p).answer().components[0];
        CHECK(approx(phi) > -M_PI + 1e-12);
        CHECK(approx(phi) <= M_PI + 1e-12);
        const Matrix locked = times(elementary(2, angle_of(p[0].second)), times(elementary(1, Pi / 2), elementary(0, angle_of(p[1].second))));
        CHECK(same_matrix(locked, times(elementary(2, phi), elementary(1, Pi / 2))));
    }
}

TEST_CASE("rotation.slerp: the shorter arc, a unit quaternion, and the same point as slerp in doubles") {
    const Family& f = family("rotation.slerp");
    // from 1 to the 90° turn about z, a third of the way: the 30° turn, cos 15° + sin 15° k
    const Params third{{"axis1", "(0,0,1)"}, {"angle1", "0deg"}, {"axis2", "(0,0,1)"}, {"angle2", "90deg"}, {"t", "1/3"}};
    const ex c15 = (sqrt(ex(6)) + sqrt(ex(2))) / 4, s15 = (sqrt(ex(6)) - sqrt(ex(2))) / 4;
    CHECK(Quaternion::of(f.solve(third).answer()) == Quaternion(c15, 0, 0, s15));
    // towards the 270° turn: q₁·q₂ = −√2/2 < 0, so −q₂ (the −90° turn) and a third of it, −30°
    Params back = third;
    back[3].second = "270deg";
    CHECK(Quaternion::of(f.solve(back).answer()) == Quaternion(c15, 0, 0, -s15));
    // q₁·q₂ = 0 (1 and k, a half turn about z): both arcs are a quarter circle, and either is right
    Params tie = third;
    tie[3].second = "180deg";
    CHECK(Quaternion::of(f.solve(tie).answer()) == Quaternion(sqrt(ex(3)) / 2, 0, 0, ex(1) / 2));
    REQUIRE(f.also_accepted(tie, "").size() == 3);
    CHECK(Quaternion::of(f.also_accepted(tie, "")[1].value) == Quaternion(sqrt(ex(3)) / 2, 0, 0, ex(-1) / 2));
    Params bad = third;
    bad[4].second = "3/2";
    CHECK_THROWS_AS(f.solve(bad), ParamError);

    Rng rng(hamilton::test::test_seed());
    for (int k = 0; k < 30; ++k) {
        const Params p = f.draw(rng);
        std::string shown;
        for (const auto& [n, v] : p) shown += n + "=" + v + " ";
        CAPTURE(shown);
        const Quaternion q = Quaternion::of(f.solve(p).answer());
        CHECK(same(q.squaredNorm(), 1));
        // the second route, in doubles: q₁, q₂ from the half angles, the shorter arc, the weights
        auto unit = [&](const std::string& axis, const std::string& angle) {
            const Value a = read_answer(axis).value;
            const double th = approx(angle_of(angle)) / 2;
            double v[3], len = 0;
            for (int i = 0; i < 3; ++i) v[i] = approx(a.components[static_cast<std::size_t>(i)]), len += v[i] * v[i];
            len = std::sqrt(len);
            return std::array<double, 4>{std::cos(th), std::sin(th) * v[0] / len, std::sin(th) * v[1] / len, std::sin(th) * v[2] / len};
        };
        const auto q1 = unit(p[0].second, p[1].second);
        auto q2 = unit(p[2].second, p[3].second);
        double d = 0;
        for (int i = 0; i < 4; ++i) d += q1[static_cast<std::size_t>(i)] * q2[static_cast<std::size_t>(i)];
        CHECK(std::fabs(d) > 1e-9);  // drawn away from q₁·q₂ = 0, where both arcs are equally long
        if (d < 0) {
            for (double& x : q2) x = -x;
            d = -d;
        }
        const double t = approx(angle_of(p[4].second)), om = std::acos(std::min(1.0, d));
        for (std::size_t i = 0; i < 4; ++i) {
            const double expected = (std::sin((1 - t) * om) * q1[i] + std::sin(t * om) * q2[i]) / std::sin(om);
            CHECK(approx(q[i]) == doctest::Approx(expected).epsilon(1e-12));
        }
    }
}

TEST_CASE("complex.roots: n roots, each an n-th root of z, k by k as (theta + 2 pi k)/n") {
    const Family& f = family("complex.roots");
    // 8i: r = 8, θ = π/2; 2 cis(π/6) = √3 + i, 2 cis(5π/6) = −√3 + i, 2 cis(3π/2) = −2i
    const Solution s = f.solve({{"z", "8i"}, {"n", "3"}});
    REQUIRE(s.answers.size() == 3);
    CHECK(same(s.answer("k0").components[0], sqrt(ex(3))));
    CHECK(same(s.answer("k1").components[0], -sqrt(ex(3))));
    CHECK(same(s.answer("k2").components[1], -2));
    CHECK(f.parts_for({{"z", "8i"}, {"n", "3"}}).size() == 3);
    CHECK_THROWS_AS(f.solve({{"z", "8i"}, {"n", "1"}}), ParamError);
    CHECK_THROWS_AS(f.solve({{"z", "8i"}, {"n", "13"}}), ParamError);

    Rng rng(hamilton::test::test_seed());
    for (int k = 0; k < 30; ++k) {
        const Params p = f.draw(rng);
        CAPTURE(p[0].second + " n=" + p[1].second);
        const Value z = read_answer(p[0].second).value;
        std::vector<ex> zc = z.components;
        zc.resize(2, 0);
        const long n = std::stol(p[1].second);
        const Solution d = f.solve(p);
        REQUIRE(d.answers.size() == static_cast<std::size_t>(n));
        for (std::size_t a = 0; a < d.answers.size(); ++a) {
            const auto& w = d.answers[a].value.components;
            // the second route: wⁿ multiplied out in x + yi
            ex re = 1, im = 0;
            for (long m = 0; m < n; ++m) {
                const ex r2 = re * w[0] - im * w[1], i2 = re * w[1] + im * w[0];
                re = canonical(r2);
                im = canonical(i2);
            }
            CHECK(equal_exactly(re, zc[0]) == Truth::yes);
            CHECK(equal_exactly(im, zc[1]) == Truth::yes);
            // distinct: consecutive roots are 2π/n apart on the circle
            if (a > 0) {
                const auto& v = d.answers[a - 1].value.components;
                CHECK(std::fabs(std::atan2(approx(w[1]), approx(w[0])) - std::atan2(approx(v[1]), approx(v[0]))) > 1e-6);
            }
        }
    }
}
