// Equivalence: kind adaptation, angles modulo 2π, exact components, the decimal rules.
#include <doctest/doctest.h>

#include "algebra/reader.h"
#include "grader/equivalence.h"

#include <ginac/ginac.h>

using namespace hamilton;
using GiNaC::ex;
using GiNaC::numeric;
using GiNaC::Pi;

namespace {

Comparison cmp(const std::string& typed, const Value& expected, GradingMode mode = GradingMode::automatic,
               std::optional<double> tolerance = std::nullopt, std::optional<ArgRange> range = std::nullopt) {
    EquivalenceOptions o;
    o.mode = mode;
    o.tolerance = tolerance;
    o.principal = range;
    return compare(typed, read_answer(typed), expected, o);
}

Value quat(ex w, ex x, ex y, ex z) { return {Kind::quaternion, {w, x, y, z}}; }
const ex s2 = sqrt(ex(2)), s3 = sqrt(ex(3));

}  // namespace

TEST_CASE("equivalence: a point accepts a pure quaternion, not one with a real part") {
    const Value p = Value::point(3, 1, 2);
    CHECK(cmp("(3,1,2)", p).outcome == Outcome::equal);
    CHECK(cmp("3i + j + 2k", p).outcome == Outcome::equal);
    CHECK(cmp("(0,3,1,2)", p).outcome == Outcome::equal);
    CHECK(cmp("1 + 3i + j + 2k", p).outcome == Outcome::wrong_kind);
    CHECK(cmp("3i", Value::point(3, 0, 0)).outcome == Outcome::equal);
    CHECK(cmp("0", Value::point(0, 0, 0)).outcome == Outcome::equal);
    CHECK(cmp("[[1,0,0],[0,1,0],[0,0,1]]", p).outcome == Outcome::wrong_kind);
}

TEST_CASE("equivalence: a quaternion accepts complex numbers and reals, embedded") {
    CHECK(cmp("2 + 3i", quat(2, 3, 0, 0)).outcome == Outcome::equal);
    CHECK(cmp("5", quat(5, 0, 0, 0)).outcome == Outcome::equal);
    CHECK(cmp("sqrt(2) cis(pi/4)", quat(1, 1, 0, 0)).outcome == Outcome::equal);
    CHECK(cmp("(3,1,2)", quat(0, 3, 1, 2)).outcome == Outcome::wrong_kind);
}

TEST_CASE("equivalence: a complex number accepts reals and quaternions without j, k; a real needs zero imaginary part") {
    CHECK(cmp("4", Value::complex(4, 0)).outcome == Outcome::equal);
    CHECK(cmp("1 + 2i + 0j + 0k", Value::complex(1, 2)).outcome == Outcome::equal);
    CHECK(cmp("1 + 2i + j", Value::complex(1, 2)).outcome == Outcome::wrong_kind);
    CHECK(cmp("5 + 0i", Value::scalar(5)).outcome == Outcome::equal);
    CHECK(cmp("5 + i", Value::scalar(5)).outcome == Outcome::wrong_kind);
    CHECK(cmp("5 + 0i + 0j + 0k", Value::scalar(5)).outcome == Outcome::equal);
}

TEST_CASE("equivalence: a polar form needs a polar answer; the Cartesian one of equal value is flagged") {
    const Value p = Value::polar(s2, Pi / 4);
    const Comparison c = cmp("1 + i", p);
    CHECK(c.outcome == Outcome::wrong_kind);
    CHECK(c.same_value);
    const Comparison d = cmp("1 - i", p);
    CHECK(d.outcome == Outcome::wrong_kind);
    CHECK_FALSE(d.same_value);
}

TEST_CASE("equivalence: polar angles are equal modulo 2π, and the principal range is checked when asked") {
    const Value p = Value::polar(s2, Pi / 4);
    CHECK(cmp("sqrt(2) cis(9pi/4)", p).outcome == Outcome::equal);
    CHECK(cmp("sqrt(2) cis(9pi/4)", p, GradingMode::automatic, std::nullopt, ArgRange::zero_to_two_pi).outcome ==
          Outcome::not_principal);
    CHECK(cmp("sqrt(2) cis(pi/4)", p, GradingMode::automatic, std::nullopt, ArgRange::zero_to_two_pi).outcome ==
          Outcome::equal);
    const Value q = Value::polar(s2, -3 * Pi / 4);
    CHECK(cmp("sqrt(2) cis(5pi/4)", q, GradingMode::automatic, std::nullopt, ArgRange::minus_pi_to_pi).outcome ==
          Outcome::not_principal);
    CHECK(cmp("sqrt(2) cis(-135deg)", q, GradingMode::automatic, std::nullopt, ArgRange::minus_pi_to_pi).outcome ==
          Outcome::equal);
    // θ + π and −θ: the quadrant mistakes
    CHECK(cmp("sqrt(2) cis(5pi/4)", p).argument_quadrant);
    CHECK(cmp("sqrt(2) cis(-pi/4)", p).argument_quadrant);
    CHECK_FALSE(cmp("sqrt(2) cis(pi/3)", p).argument_quadrant);
}

TEST_CASE("equivalence: angles_congruent proves, never guesses") {
    const ex a = atan(ex(2));
    CHECK(angles_congruent(Pi / 4, 9 * Pi / 4) == Truth::yes);
    CHECK(angles_congruent(Pi / 4, -7 * Pi / 4) == Truth::yes);
    CHECK(angles_congruent(Pi / 4, 3 * Pi / 4) == Truth::no);
    CHECK(angles_congruent(Pi / 4, Pi / 4 + Pi) == Truth::no);
    CHECK(angles_congruent(Pi - a, -Pi - a) == Truth::yes);
    CHECK(angles_congruent(a, a + 2 * Pi) == Truth::yes);
    CHECK(angles_congruent(a, atan(ex(3))) == Truth::no);
    const auto [c, s] = exact_cos_sin(Pi - a);
    CHECK(equal_exactly(c, -sqrt(ex(5)) / 5) == Truth::yes);
    CHECK(equal_exactly(s, 2 * sqrt(ex(5)) / 5) == Truth::yes);
}

TEST_CASE("equivalence: radicals in any form, nested radicals and exact trig are equal exactly") {
    CHECK(cmp("sqrt(8)/2", Value::scalar(s2)).outcome == Outcome::equal);
    CHECK(cmp("2/sqrt(2)", Value::scalar(s2)).outcome == Outcome::equal);
    CHECK(cmp("sqrt(2)*sqrt(3)", Value::scalar(sqrt(ex(6)))).outcome == Outcome::equal);
    CHECK(cmp("sqrt(2+sqrt(3))", Value::scalar((sqrt(ex(6)) + s2) / 2)).outcome == Outcome::equal);
    CHECK(cmp("cos(pi/12)", Value::scalar((sqrt(ex(6)) + s2) / 4)).outcome == Outcome::equal);
    CHECK(cmp("cos(pi/8)", Value::scalar(sqrt(2 + s2) / 2)).outcome == Outcome::equal);
    CHECK(cmp("sqrt(2)/2", Value::scalar(s3 / 2)).outcome == Outcome::different);
}

TEST_CASE("equivalence: an unproven equality is never accepted") {
    // cos²(√2) + sin²(√2) = 1, but no sound route here proves it: the answer must not be accepted
    const Operand answer = Operand::of(Value::scalar(pow(cos(sqrt(ex(2))), 2) + pow(sin(sqrt(ex(2))), 2)));
    const Operand expected = Operand::of(Value::scalar(1));
    for (GradingMode m : {GradingMode::exact, GradingMode::automatic}) {
        EquivalenceOptions o;
        o.mode = m;
        const Comparison c = compare(answer, AnswerDecimals{}, expected, o);
        CHECK(c.outcome != Outcome::equal);
        CHECK(c.unproven);
    }
}

TEST_CASE("equivalence: components report equal, negated and different") {
    const Comparison c = cmp("2 + 13i - 8j + 1k", quat(2, 13, 8, 13));
    REQUIRE(c.components.size() == 4);
    CHECK(c.components[0] == ComponentMatch::equal);
    CHECK(c.components[1] == ComponentMatch::equal);
    CHECK(c.components[2] == ComponentMatch::negated);
    CHECK(c.components[3] == ComponentMatch::different);
}

TEST_CASE("decimals: an exactly equal decimal is simply correct in every mode") {
    for (GradingMode m : {GradingMode::exact, GradingMode::automatic, GradingMode::numeric}) {
        const Comparison c = cmp("0.5 + 0.25i", Value::complex(numeric(1, 2), numeric(1, 4)), m);
        CHECK(c.outcome == Outcome::equal);
        CHECK_FALSE(c.by_decimals);
    }
}

TEST_CASE("decimals: auto accepts 3 significant figures within half a unit of the last digit") {
    const Value v = Value::scalar(s2);  // 1.41421…
    CHECK(cmp("1.414", v).outcome == Outcome::equal);
    CHECK(cmp("1.414", v).by_decimals);
    CHECK(cmp("1.41", v).outcome == Outcome::equal);
    CHECK(cmp("1.415", v).outcome == Outcome::different);   // 0.0008 off, half unit 0.0005
    CHECK(cmp("1.42", v).outcome == Outcome::different);
    CHECK(cmp("1.4", v).outcome == Outcome::too_imprecise);
    CHECK(cmp("1", v).outcome == Outcome::different);
    CHECK(cmp("1.41421356", v).outcome == Outcome::equal);
    CHECK(cmp("1.41421357", v).outcome == Outcome::different);
    // 0.333 is not 1/3, but it is right to three figures
    CHECK(cmp("0.333", Value::scalar(numeric(1, 3))).outcome == Outcome::equal);
    CHECK(cmp("0.33", Value::scalar(numeric(1, 3))).outcome == Outcome::too_imprecise);
    CHECK(cmp("0.3333", Value::scalar(numeric(1, 3)), GradingMode::exact).outcome == Outcome::decimal_when_exact);
}

TEST_CASE("decimals: a decimal that is exact excuses its figures; the approximate ones need three") {
    const Value v = Value::complex(numeric(1, 2), s3 / 2);  // 0.5 + 0.8660…i
    CHECK(cmp("0.5 + 0.866i", v).outcome == Outcome::equal);
    CHECK(cmp("0.5 + 0.87i", v).outcome == Outcome::too_imprecise);
    CHECK(cmp("0.5 + 0.840i", v).outcome == Outcome::different);
}

TEST_CASE("decimals: numeric mode uses the tolerance, default 0.001·max(1,|value|)") {
    const Value v = Value::scalar(s2);
    CHECK(cmp("1.414", v, GradingMode::numeric).outcome == Outcome::equal);
    CHECK(cmp("1.4", v, GradingMode::numeric).outcome == Outcome::different);
    CHECK(cmp("1.4", v, GradingMode::numeric, 0.02).outcome == Outcome::equal);
    CHECK(cmp("1.41", v, GradingMode::numeric).outcome == Outcome::different);  // 0.0042 > 0.001
    const Value big = Value::scalar(1000 * s2);  // 1414.21…; tolerance 1.414
    CHECK(cmp("1415", big, GradingMode::numeric).outcome == Outcome::equal);
    CHECK(cmp("1416", big, GradingMode::numeric).outcome == Outcome::different);
    // fewer than 3 figures is no matter in numeric mode
    CHECK(cmp("2", Value::scalar(numeric(20001, 10000)), GradingMode::numeric).outcome == Outcome::equal);
}

TEST_CASE("decimals: exact mode says decimal-when-exact for a numerically right decimal") {
    const Value v = Value::point(s3 / 2, numeric(1, 2), 0);
    CHECK(cmp("(0.866, 0.5, 0)", v, GradingMode::exact).outcome == Outcome::decimal_when_exact);
    CHECK(cmp("(0.866, 0.6, 0)", v, GradingMode::exact).outcome == Outcome::different);
    CHECK(cmp("(sqrt(3)/2, 0.5, 0)", v, GradingMode::exact).outcome == Outcome::equal);
}

TEST_CASE("decimals: polar answers compare r and θ (mod 2π) at the stated precision") {
    const Value p = Value::polar(s2, Pi / 4);
    CHECK(cmp("1.414 cis(0.785)", p).outcome == Outcome::equal);
    CHECK(cmp("1.414 cis(7.069)", p).outcome == Outcome::equal);  // π/4 + 2π = 7.06858…, unranged
    CHECK(cmp("1.414 cis(7.069)", p, GradingMode::automatic, std::nullopt, ArgRange::zero_to_two_pi).outcome ==
          Outcome::not_principal);
    CHECK(cmp("1.414 cis(3.927)", p).argument_quadrant);
}

TEST_CASE("equivalence: numeric mode's default tolerance is per component, as Moodle's Cloze fields") {
    // 100 + i: the real part allows 0.1, the imaginary part 0.001 (0.001·max(1, |c|) each);
    // the norm of the whole value (≈ 100) would have let 1.09 pass for 1
    const Value z = Value::complex(100, 1);
    CHECK(cmp("100.05+1.0005i", z, GradingMode::numeric).outcome == Outcome::equal);
    CHECK(cmp("100+1.09i", z, GradingMode::numeric).outcome != Outcome::equal);
    CHECK(cmp("100.2+i", z, GradingMode::numeric).outcome != Outcome::equal);
}
