// The third edition's decimal rule: one literal, one tolerance, decided exactly. The cases of
// issue 22 (wrong answers that the old rule accepted, a right one it refused), and the rule's
// edges: a literal bounds only the components it produces, scaled as it moves them.
#include <doctest/doctest.h>

#include "grader/decimal_rule.h"
#include "grader/equivalence.h"
#include "grader_support.h"

#include <ginac/ginac.h>

using namespace hamilton;
using namespace hamilton::test;
using GiNaC::ex;
using GiNaC::numeric;
using GiNaC::Pi;

namespace {

Outcome outcome(const std::string& typed, const Value& expected, GradingMode mode = GradingMode::automatic) {
    EquivalenceOptions o;
    o.mode = mode;
    return compare(typed, read_answer(typed), expected, o).outcome;
}

const ex s2 = GiNaC::sqrt(ex(2));
const ex s3 = GiNaC::sqrt(ex(3));

}  // namespace

TEST_CASE("decimal rule: a literal whose half unit is astronomically wide is not correct (issue 22)") {
    for (const char* typed : {"1.00e400", "5.00e399", "-1.00e400", "1.00e399", "9.99e399"}) {
        const Verdict v = grade("complex.add", "z=1/4;w=1/4", typed);
        CAPTURE(typed);
        CHECK_FALSE(v.correct);
        CHECK(v.score == 0);
        CHECK(first_code(v) == "too-imprecise");
    }
    const Verdict q = grade("quaternion.product", "p=2+3i+k;q=4+2i+3j", "1.00e400 + 1.00e400i - 1.00e400j + 9.99e399k");
    CHECK_FALSE(q.correct);
    CHECK(q.score == 0);
    // the same literal at the key's own scale is judged as any other
    CHECK(outcome("5.00e-1", Value::scalar(numeric(1, 2))) == Outcome::equal);
    CHECK(outcome("5.01e-1", Value::scalar(numeric(1, 2))) == Outcome::different);
}

TEST_CASE("decimal rule: a literal multiplied by an exact 0 widens nothing (issue 22)") {
    const struct {
        const char* family;
        const char* params;
        const char* typed;
    } cases[] = {
        {"complex.modulus", "z=7+5i", "sqrt(2) + 0*1.00e5"},
        {"complex.modulus", "z=7+5i", "sqrt(74) + 0.0400 + 0*10.0"},  // off by 0.04
        {"complex.modulus", "z=7+5i", "sqrt(74) + (1-1)*1.00e5 + 0.01"},
        {"complex.polar", "z=-5-12i", "13 cis(0*1.00e3)"},
        {"quaternion.inverse", "q=2-3i+j+4k", "0*1.00e3"},
        {"rotation.point", "point=(1,2,3);axis=(1,1,1);angle=120deg", "(sqrt(3), pi, 2) + 0*1.00e3"},
        {"rotation.point", "point=(1,2,3);axis=(1,1,1);angle=120deg", "(3, 1, 2) + 0*1.00e3 + 0.001i"},
    };
    for (const auto& c : cases) {
        const Verdict v = grade(c.family, c.params, c.typed);
        CAPTURE(c.typed);
        CHECK_FALSE(v.correct);
        CHECK(v.score == 0);
    }
    // and the right value dressed the same way is right: 0*1.00e5 is exact zero
    CHECK(grade("complex.modulus", "z=7+5i", "sqrt(74) + 0*1.00e5").correct);
    CHECK(grade("rotation.point", "point=(1,2,3);axis=(1,1,1);angle=120deg", "(3, 1, 2) + 0*1.00e3").correct);
}

TEST_CASE("decimal rule: an exactly right decimal is never too-imprecise (issue 22)") {
    // q for 240° about (0, 3, -4): w = cos 120° = -1/2 exactly, (x, y, z) = (√3/2)(0, 3/5, -4/5)
    const Verdict v = grade("rotation.quaternion", "axis=(0,3,-4);angle=240deg", "-0.5 + 0.520j - 0.693k");
    CHECK(v.correct);
    CHECK(first_code(v) == "correct");
    CHECK(v.message == "Correct to the precision you gave.");
    CHECK_FALSE(grade("rotation.quaternion", "axis=(0,3,-4);angle=240deg", "-0.5 + 0.521j - 0.693k").correct);
}

TEST_CASE("decimal rule: one coarse component never widens another") {
    const Value z = Value::complex(s2 / 2, s2 / 2);  // 0.70710678… (1 + i)
    CHECK(outcome("0.707 + 0.7071i", z) == Outcome::equal);
    CHECK(outcome("0.7 + 0.7071i", z) == Outcome::too_imprecise);   // 0.7 is right to its one figure
    CHECK(outcome("0.7 + 0.7072i", z) == Outcome::different);       // 0.7072 is not, whatever 0.7 allows
    CHECK(outcome("0.708 + 0.707i", z) == Outcome::different);
    // within one component the finest literal binds: 0.04 cannot hide behind 10.0
    CHECK(outcome("10.0 - 10 + 0.7471 - 0.04 + 0.707i", z) == Outcome::equal);
    CHECK(outcome("10.0 - 10 + 0.7471 - 0.0400 + 0.707i", z) == Outcome::equal);
    CHECK(outcome("10.0 - 10 + 0.7871 - 0.0400 + 0.707i", z) == Outcome::different);
}

TEST_CASE("decimal rule: the tolerance is the literal's half unit as it moves the component") {
    const Value big = Value::scalar(1000 * s2);  // 1414.2135…
    CHECK(outcome("1000*1.414", big) == Outcome::equal);          // 1.414 ± 0.0005, times 1000
    CHECK(outcome("1000*1.415", big) == Outcome::different);
    CHECK(outcome("1.414/2", Value::scalar(s2 / 2)) == Outcome::equal);
    CHECK(outcome("1.4142*10^3", big) == Outcome::equal);
    CHECK(outcome("1.4143*10^3", big) == Outcome::different);
    // the last stated digit of 45.0° is a tenth of a degree, in radians as θ is compared
    const Value p = Value::polar(2, Pi / 4);
    CHECK(outcome("2 cis(45.0°)", p) == Outcome::equal);
    CHECK(outcome("2 cis(45.00°)", p) == Outcome::equal);
    CHECK(outcome("2 cis(45.04°)", p) == Outcome::different);  // 45.0 would allow 0.04° off; 45.04 states ±0.005°
    CHECK(outcome("2 cis(45.1°)", p) == Outcome::different);
    // a product of literals: each bounds it as it moves it, and the finest binds
    CHECK(outcome("0.5(1.732 + i)", Value::complex(s3 / 2, numeric(1, 2))) == Outcome::equal);
    CHECK(outcome("0.5(1.734 + i)", Value::complex(s3 / 2, numeric(1, 2))) == Outcome::different);
}

TEST_CASE("decimal rule: the bound itself is decided exactly, inclusive") {
    // 0.500 states [0.4995, 0.5005]: 1001/2000 lies on the bound, 10011/20000 beyond it
    CHECK(outcome("0.500", Value::scalar(numeric(1001, 2000))) == Outcome::equal);
    CHECK(outcome("0.500", Value::scalar(numeric(999, 2000))) == Outcome::equal);
    CHECK(outcome("0.500", Value::scalar(numeric(10011, 20000))) == Outcome::different);
    CHECK(outcome("0.50", Value::scalar(numeric(101, 200))) == Outcome::too_imprecise);  // right, to 2 figures
    CHECK(within(numeric(1, 2), numeric(101, 200), numeric(1, 200), false) == Truth::yes);
    CHECK(within(numeric(1, 2), numeric(1011, 2000), numeric(1, 200), false) == Truth::no);
    // an irrational key near a bound: √2 = 1.41421356…, 1.4142 states ±0.00005
    CHECK(within(numeric(14142, 10000), s2, numeric(1, 20000), false) == Truth::yes);
    CHECK(within(numeric(14141, 10000), s2, numeric(1, 20000), false) == Truth::no);
    // angles: 2π·10^30 + π/4 is π/4 modulo 2π, exactly
    CHECK(within(2 * Pi * numeric(10).power(30) + Pi / 4, Pi / 4, numeric(1, 1000000), true) == Truth::yes);
    CHECK(within(2 * Pi * numeric(10).power(30) + Pi / 4 + numeric(1, 1000), Pi / 4, numeric(1, 1000000), true) ==
          Truth::no);
}

TEST_CASE("decimal rule: a value just past the bound is rejected, at any precision it takes (verdict fuzzer finds)") {
    // 92.5 moves the value by 2 per unit: ±0.1; 10^-45 and 10^-62 beyond it are still beyond it
    const Value key = Value::scalar(2 * Pi / 9);
    CHECK(outcome("2*pi/9 + 2*(92.5 - 185/2) - 1/10 - 10^(-45)", key) == Outcome::different);
    CHECK(outcome("2*pi/9 + 2*(92.5 - 185/2) - 1/10 - 10^(-62)", key) == Outcome::different);
    CHECK(outcome("2*pi/9 + 2*(92.5 - 185/2) - 1/10 + 10^(-62)", key) == Outcome::equal);  // just inside
    CHECK(outcome("1/3 + (92.5 - 185/2) - 1/20 - 10^(-45)", Value::scalar(numeric(1, 3))) == Outcome::different);
    CHECK(within(2 * Pi / 9 - numeric(1, 20) - GiNaC::pow(ex(10), -45), 2 * Pi / 9, numeric(1, 20), false) == Truth::no);
    CHECK(within(2 * Pi / 9 - numeric(1, 20) + GiNaC::pow(ex(10), -45), 2 * Pi / 9, numeric(1, 20), false) == Truth::yes);
}

TEST_CASE("decimal rule: the last read's attempts (a coarse literal scaled down, a zero of one figure at 10^400)") {
    const Value root2 = Value::scalar(s2);
    // 1.00e5 moves the value by 10^-4 per unit (±0.05), but 1.4142 binds: right
    CHECK(outcome("1.4142 + 0.0001*(1.00e5 - 100000)", root2) == Outcome::equal);
    // 1.415 built from three literals: the finest, 1.00e2 scaled to ±2.5·10^-5, binds: wrong
    CHECK(outcome("1.41 + 10^(-3)*1.00e2*0.05", root2) == Outcome::different);
    // 1/1000 lies within ±0.005·10^400 of 0, but 0.00e400 states one figure: too-imprecise
    CHECK(outcome("0.00e400", Value::scalar(numeric(1, 1000))) == Outcome::too_imprecise);
    CHECK(outcome("0.00e400", Value::scalar(0)) == Outcome::equal);
    CHECK(outcome("2.00∠60.0°", Value::polar(2, Pi / 3)) == Outcome::equal);
    CHECK(outcome("2.00∠60.1°", Value::polar(2, Pi / 3)) == Outcome::different);
}

TEST_CASE("decimal rule: too_coarse only where the literal's width reaches a nonzero key") {
    CHECK(too_coarse(numeric(1, 2), numeric(5, 1) * numeric(10).power(397)) == Truth::yes);
    CHECK(too_coarse(numeric(1, 2), numeric(1, 20)) == Truth::no);
    CHECK(too_coarse(ex(0), numeric(1, 20)) == Truth::no);
}

TEST_CASE("decimal rule: a literal that cannot be moved bounds nothing") {
    // acos(1.0) moved up leaves acos's domain, so it is moved down; exact 0 is still exact
    CHECK(outcome("acos(1.0)", Value::scalar(0)) == Outcome::equal);
    CHECK(outcome("acos(0.500)", Value::scalar(Pi / 3)) == Outcome::equal);
    CHECK(outcome("acos(0.501)", Value::scalar(Pi / 3)) == Outcome::different);
    const auto probes = probe_decimals("1.5 + 1.5i + 0.25j");
    REQUIRE(probes.size() == 2);  // 1.5 twice is one literal: they move together
    CHECK(probes[0].text == "1.5");
    CHECK(probes[0].half_unit == numeric(1, 20));
    CHECK(probes[0].significant == 2);
    CHECK(probes[1].half_unit == numeric(1, 200));
    CHECK(probes[0].moved);
    CHECK(probe_decimals("2 + 3i").empty());
    CHECK(probe_decimals("1.00e400")[0].half_unit == numeric(5) * numeric(10).power(397));
    CHECK(probe_decimals("0.0400")[0].significant == 3);
}

TEST_CASE("decimal rule: exact and numeric modes") {
    const Value v = Value::scalar(s2);
    CHECK(outcome("1.414", v, GradingMode::exact) == Outcome::decimal_when_exact);
    CHECK(outcome("sqrt(2) + 0*1.00e5", v, GradingMode::exact) == Outcome::equal);
    CHECK(outcome("1.00e400", Value::scalar(numeric(1, 2)), GradingMode::numeric) == Outcome::different);
    CHECK(outcome("1.00e400", Value::scalar(numeric(1, 2)), GradingMode::exact) == Outcome::different);
}
