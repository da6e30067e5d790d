// Right answers a student can reach, which issue 22 found refused or left undecided: inverse
// trig of rationals and surds, sums of such angles with multiples of π, new notations; and a
// bound on work met by a well-formed answer is `undecided` (for review), never `unreadable`.
#include <doctest/doctest.h>

#include "grader/compare.h"
#include "grader_support.h"

#include <nlohmann/json.hpp>

using namespace hamilton;
using namespace hamilton::test;
using nlohmann::json;

namespace {

json compared(const std::string& kind, const std::string& expected, const std::string& answer) {
    const json line = {{"id", 1}, {"kind", kind}, {"expected", expected}, {"answer", answer}, {"mode", "auto"}};
    return json::parse(compare_line(line.dump()));
}

}  // namespace

TEST_CASE("reachable: inverse trig identities are decided equal, and their near misses different") {
    const struct {
        const char* kind;
        const char* expected;
        const char* answer;
        bool equal;
    } cases[] = {
        {"scalar", "2*acos(1/5)", "acos(-23/25)", true},
        {"scalar", "2*acos(1/5)", "π − 2 asin(1/5)", true},
        {"scalar", "pi/2", "asin(1/5) + acos(1/5)", true},
        {"scalar", "pi/2", "atan √2 + atan(√2/2)", true},
        {"polar", "5 cis(pi/9 + 2*atan(1/2))", "5 cis(20° + atan(4/3))", true},
        {"scalar", "2*acos(1/5)", "acos(-22/25)", false},
        {"scalar", "pi/2", "atan √2 + atan(√2/3)", false},
        {"polar", "5 cis(pi/9 + 2*atan(1/2))", "5 cis(20° + atan(3/4))", false},
        {"quaternion", "cos(pi/5) + sin(pi/5)*(i+j)/sqrt(2)", "cos36° + sin36° (i+j)/√2", true},
        {"quaternion", "cos(pi/5) + sin(pi/5)*(i+j)/sqrt(2)", "cos36° + sin37° (i+j)/√2", false},
        {"complex", "cis(2)", "cis(1)^2", true},
        {"complex", "cis(2)", "cis(1)^3", false},
        {"scalar", "cos(2)", "cos(1)^2 - sin(1)^2", true},
        {"complex", "1/2 + i/4", "½ + ¼i", true},
        {"polar", "2 cis(pi/4)", "2∠45°", true},
        {"polar", "2 cis(pi/4)", "2∠(π/4)", true},
        {"polar", "2 cis(pi/4)", "2∠(-π/4)", false},
    };
    for (const auto& c : cases) {
        const json out = compared(c.kind, c.expected, c.answer);
        CAPTURE(c.answer);
        CAPTURE(out.dump());
        REQUIRE(out.contains("equal"));
        REQUIRE(out["equal"].is_boolean());
        CHECK(out["equal"].get<bool>() == c.equal);
    }
}

TEST_CASE("reachable: a well-formed answer too large to evaluate is undecided, for review") {
    std::string big = "(1+sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7)+sqrt(11))";
    std::string text = big;
    for (int k = 0; k < 6; ++k) text += "*" + big;
    const Verdict v = grade("complex.modulus", "z=7+5i", text);
    CHECK_FALSE(v.correct);
    CHECK(first_code(v) == "undecided");
    // a typing slip is still unreadable, with the column
    CHECK(first_code(grade("complex.modulus", "z=7+5i", "sqrt(74) + + ")) == "unreadable");
    // compare says the same: not decided, rather than an error line
    const json out = compared("scalar", "sqrt(74)", text);
    CHECK(out["equal"].is_null());
    CHECK(out["undecided"] == true);
}

TEST_CASE("reachable: an angle asked in degrees reads a bare number in degrees, and says so") {
    const std::string params = "yaw=10deg;roll=200deg";  // ψ' = −190° ≡ 170°
    const Verdict right = grade("rotation.gimbal", params, "170");
    CHECK(right.correct);
    CHECK(right.parsed == "170°");
    const Verdict radians = grade("rotation.gimbal", params, "2.967");
    CHECK_FALSE(radians.correct);
    CHECK(first_code(radians) == "radians-as-degrees");
    CHECK(radians.message.find("170°") != std::string::npos);
    const Verdict unreduced = grade("rotation.gimbal", params, "340/2");
    CHECK(first_code(unreduced) == "not-simplest");
    CHECK(unreduced.parsed == "(340/2)°");
    CHECK(unreduced.message.find("simplest is 170°") != std::string::npos);
    CHECK(grade("rotation.gimbal", params, "17pi/18").correct);
    CHECK(grade("rotation.gimbal", params, "170°").correct);
    CHECK_FALSE(grade("rotation.gimbal", params, "171").correct);
}
