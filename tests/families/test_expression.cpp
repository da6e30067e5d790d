// A teacher's expression against the families that compute the same thing, to the text of the
// key's components: every function of the language by an independent route.
#include "algebra/format.h"
#include "families/expression/exercise.h"
#include "families/family.h"
#include "families/random.h"
#include "families/steps.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

using namespace hamilton;

namespace {

/// The family of one expression with these fixed values.
const Family& expression_of(const std::string& ask, const Params& given) {
    return expression::expression_family(expression::single_ask(ask, given));
}

/// The key's components; a complex number as the quaternion w + xi it also is (the family's
/// q = 3 + 4i is a quaternion, the expression's given "3 + 4i" a complex number).
std::vector<std::string> key_of(const Family& f, const Params& params, const std::string& part = "") {
    Value v = f.solve(params).answer(part);
    if (v.kind == Kind::complex) v = {Kind::quaternion, {v.components[0], v.components[1], 0, 0}};
    return component_texts(v);
}

std::string value_of(const Params& p, const std::string& name) {
    for (const auto& [n, v] : p)
        if (n == name) return v;
    FAIL("no parameter " << name);
    return {};
}

const Family& family(const char* name) {
    const Family* f = find_family(name);
    REQUIRE_MESSAGE(f, "no family " << name);
    return *f;
}

/// For 12 draws of the family: the expression with the family's parameters renamed agrees with
/// the family's key, component for component.
void agrees_with(const char* family_name, const std::string& ask, const std::vector<std::pair<std::string, std::string>>& names,
                 const std::string& part = "") {
    const Family& f = family(family_name);
    int solved = 0;
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
        Rng rng(derive_seed(2025, int(seed), family_name));
        const Params drawn = f.draw(rng);
        Params given;
        for (const auto& [as, from] : names) given.emplace_back(as, value_of(drawn, from));
        std::vector<std::string> want;
        try {
            want = key_of(f, drawn, part);
        } catch (const ParamError&) {
            continue;  // a draw the family itself refuses (slerp off the table angles)
        }
        CAPTURE(ask);
        CAPTURE(seed);
        CHECK(key_of(expression_of(ask, given), {}) == want);
        ++solved;
    }
    CHECK(solved >= 6);
}

}  // namespace

TEST_CASE("expression: rotate, rotor and matrix agree with the rotation families") {
    agrees_with("rotation.point", "rotate(r, u, t)", {{"r", "point"}, {"u", "axis"}, {"t", "angle"}});
    agrees_with("rotation.point", "rotate(r, rotor(u, t))", {{"r", "point"}, {"u", "axis"}, {"t", "angle"}});
    agrees_with("rotation.quaternion", "rotor(u, t)", {{"u", "axis"}, {"t", "angle"}});
    agrees_with("rotation.matrix", "matrix(rotor(u, t))", {{"u", "axis"}, {"t", "angle"}});
    agrees_with("rotation.compose", "rotor(b, s) rotor(a, t)", {{"a", "axis1"}, {"t", "angle1"}, {"b", "axis2"}, {"s", "angle2"}});
    agrees_with("rotation.slerp", "slerp(rotor(a, s), rotor(b, t), h)",
                {{"a", "axis1"}, {"s", "angle1"}, {"b", "axis2"}, {"t", "angle2"}, {"h", "t"}});
}

TEST_CASE("expression: quaternion algebra agrees with the quaternion families") {
    agrees_with("quaternion.inverse", "inv(q)", {{"q", "q"}});
    agrees_with("quaternion.inverse", "q^-1", {{"q", "q"}});
    agrees_with("quaternion.product", "p q", {{"p", "p"}, {"q", "q"}});
    agrees_with("quaternion.sandwich", "p q conj(p)", {{"p", "p"}, {"q", "q"}});
    agrees_with("quaternion.conjugate", "conj(q)", {{"q", "q"}});
    agrees_with("quaternion.modulus", "abs(q)", {{"q", "q"}});
    agrees_with("quaternion.normalise", "normalise(q)", {{"q", "q"}});
    agrees_with("quaternion.add", "p + q", {{"p", "p"}, {"q", "q"}});
    agrees_with("quaternion.sub", "p - q", {{"p", "p"}, {"q", "q"}});
}

TEST_CASE("expression: complex arithmetic and the polar form agree with the complex families") {
    agrees_with("complex.mul", "z w", {{"z", "z"}, {"w", "w"}});
    agrees_with("complex.div", "z/w", {{"z", "z"}, {"w", "w"}});
    agrees_with("complex.reciprocal", "inv(z)", {{"z", "z"}});
    agrees_with("complex.conjugate", "conj(z)", {{"z", "z"}});
    agrees_with("complex.modulus", "abs(z)", {{"z", "z"}});
    agrees_with("complex.polar", "polar(z)", {{"z", "z"}});
    agrees_with("complex.power", "z^n", {{"z", "z"}, {"n", "n"}});
}

TEST_CASE("expression: q q⁻¹ = 1, and the functions with no family, by hand") {
    for (const char* q : {"1+2i+2j+4k", "3 - j + 2k", "(1+i+j+k)/2"})
        CHECK(key_of(expression_of("q inv(q)", {{"q", q}}), {}) == std::vector<std::string>{"1", "0", "0", "0"});
    // (1, 2, 3)·(4, 5, 6) = 32; (1, 2, 3) × (4, 5, 6) = (−3, 6, −3)
    const Params ab{{"a", "(1,2,3)"}, {"b", "(4,5,6)"}};
    CHECK(key_of(expression_of("dot(a, b)", ab), {}) == std::vector<std::string>{"32"});
    CHECK(key_of(expression_of("cross(a, b)", ab), {}) == std::vector<std::string>{"-3", "6", "-3"});
    CHECK(key_of(expression_of("vec(q)", {{"q", "2 + 3i - j + 4k"}}), {}) == std::vector<std::string>{"3", "-1", "4"});
    CHECK(key_of(expression_of("re(z) + im(z)", {{"z", "3 - 4i"}}), {}) == std::vector<std::string>{"-1"});
    // −1 − i lies in the third quadrant: arg = 5π/4 in [0, 2π)
    CHECK(key_of(expression_of("arg(z)", {{"z", "-1 - i"}}), {}) == std::vector<std::string>{"5*pi/4"});
    CHECK(key_of(expression_of("cos(t) + sin(t)", {{"t", "30deg"}}), {}) == std::vector<std::string>{"(1 + sqrt(3))/2"});
    // a point in a product is the pure quaternion: i (1, 0, 0) = i·i = −1
    CHECK(key_of(expression_of("i r", {{"r", "(1,0,0)"}}), {}) == std::vector<std::string>{"-1", "0", "0", "0"});
    // (2 + i)³ = 2 + 11i, written as a power and as a product
    CHECK(key_of(expression_of("z^3", {{"z", "2+i"}}), {}) == std::vector<std::string>{"2", "11", "0", "0"});
    CHECK(key_of(expression_of("z z z", {{"z", "2+i"}}), {}) == std::vector<std::string>{"2", "11", "0", "0"});
}

TEST_CASE("expression: the parts of one exercise, each from the parts before it") {
    expression::Definition d = expression::single_ask("", {{"r", "(1,2,3)"}, {"u", "(1,1,1)"}, {"t", "120deg"}});
    d.parts = {{"q", "rotor(u, t)"}, {"qinv", "inv(q)"}, {"image", "rotate(r, q)"}};
    const Family& f = expression::expression_family(d);
    const Solution s = f.solve({});
    // the 120° turn about (1, 1, 1) permutes the axes: (1, 2, 3) → (3, 1, 2)
    CHECK(component_texts(s.answer("q")) == std::vector<std::string>{"1/2", "1/2", "1/2", "1/2"});
    CHECK(component_texts(s.answer("qinv")) == std::vector<std::string>{"1/2", "-1/2", "-1/2", "-1/2"});
    CHECK(component_texts(s.answer("image")) == std::vector<std::string>{"3", "1", "2"});
    REQUIRE(f.steps().find("image"));
    CHECK(f.steps().find("image")->depends == std::vector<std::string>{"q"});
    CHECK(f.steps().find("qinv")->depends == std::vector<std::string>{"q"});
    // the same definition is the same family; its JSON makes it again
    CHECK(&expression::expression_family(d) == &f);
    CHECK(&expression::expression_family(f.definition()) == &f);
}

TEST_CASE("expression: the finds of a read of the pages and of the fuzzer stay fixed") {
    // vec and im of a number read past its components (a crash)
    CHECK(key_of(expression_of("vec(z)", {{"z", "1+i"}}), {}) == std::vector<std::string>{"1", "0", "0"});
    CHECK(key_of(expression_of("im(s)", {{"s", "2"}}), {}) == std::vector<std::string>{"0"});
    // an angle in bare radians would give cos(1) in the key: refused, as the rotation families refuse it
    CHECK_THROWS_AS(expression_of("rotate(r, u, t)", {{"r", "(1,0,0)"}, {"u", "(1,2,2)"}, {"t", "2"}}), expression::DefinitionError);
    // q̄ for the rotor of 120° about (1, 1, 1) is the turn the other way, not −(the 240° one) it also is
    const auto mistakes = expression_of("rotor(u, t)", {{"u", "(1,1,1)"}, {"t", "120deg"}}).misconceptions({}, "");
    const auto conjugate = std::find_if(mistakes.begin(), mistakes.end(), [](const Misconception& m) {
        return component_texts(m.value) == std::vector<std::string>{"1/2", "-1/2", "-1/2", "-1/2"};
    });
    REQUIRE(conjugate != mistakes.end());
    CHECK(conjugate->code == Feedback::wrong_direction);
    // the independent judge's finds (tests/expression): bracketed exponents that name a given,
    // an argument that is a multiple of π though its components hold cos(2π/9), and slerp
    // where Ω is off the table but the answer is not
    CHECK(key_of(expression_of("z^(n-1)", {{"z", "1+i"}, {"n", "3"}}), {}) == std::vector<std::string>{"0", "2", "0", "0"});
    CHECK(key_of(expression_of("z^(-n)", {{"z", "1+i"}, {"n", "2"}}), {}) == std::vector<std::string>{"0", "-1/2", "0", "0"});
    CHECK(key_of(expression_of("polar((cos(t) + i sin(t))^n)", {{"t", "20deg"}, {"n", "4"}}), {}) ==
          std::vector<std::string>{"1", "4*pi/9"});
    // halfway between 20° and 100° about one axis is the turn through 60°
    CHECK(key_of(expression_of("slerp(rotor(u, a), rotor(u, b), 1/2)", {{"u", "(1,0,0)"}, {"a", "20deg"}, {"b", "100deg"}}), {}) ==
          std::vector<std::string>{"sqrt(3)/2", "1/2", "0", "0"});
    // q₁·q₂ = 3/4 is no table cosine, but halfway is (q₁ + q₂)/|q₁ + q₂|, |q₁ + q₂|² = 7/2
    CHECK(key_of(expression_of("slerp(rotor((1,0,0), 60deg), rotor((0,1,0), 60deg), 1/2)", {}), {}) ==
          std::vector<std::string>{"sqrt(42)/7", "sqrt(14)/14", "sqrt(14)/14", "0"});
    CHECK(key_of(expression_of("dot(p, q)", {{"p", "1+i"}, {"q", "2+i+j"}}), {}) == std::vector<std::string>{"3"});
    // z/w as complex.div writes it: by the conjugate of the bottom; (1 + 2i)/(3 − i) = (1 + 7i)/10
    CHECK(key_of(expression_of("z/w", {{"z", "1+2i"}, {"w", "3-i"}}), {}) == std::vector<std::string>{"1/10", "7/10", "0", "0"});
}
