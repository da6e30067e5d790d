// A teacher's exercise in the spec: every mistake is one SpecError at file:line:column.
#include "families/family.h"
#include "generator/spec.h"

#include <doctest/doctest.h>

#include <string>

using namespace hamilton;

namespace {

const std::string kHead = "title: Own\nseed: 7\nexercises:\n  - id: c1\n";

SpecError expression_error(const std::string& exercise) {
    try {
        (void)parse_spec(kHead + exercise, "own.yaml");
    } catch (const SpecError& e) {
        return e;
    }
    FAIL("no SpecError for:\n" << exercise);
    return SpecError("", 0, "", "");
}

}  // namespace

TEST_CASE("spec: a teacher's exercise reads into a family with its parts in order") {
    const SheetSpec s = parse_spec(kHead +
                                       "    given: {r: \"(1,2,3)\", u: {draw: axis}, t: {draw: angle, from: [60deg, 120deg]}}\n"
                                       "    parts:\n      q: \"rotor(u, t)\"\n      image: \"rotate(r, q)\"\n"
                                       "    follow-through: true\n",
                                   "own.yaml");
    REQUIRE(s.exercises.size() == 1);
    const ExerciseSpec& ex = s.exercises[0];
    CHECK(ex.steps);
    CHECK(ex.grading.follow_through);
    REQUIRE(ex.family->parts().size() == 2);
    CHECK(ex.family->parts()[0].name == "q");
    CHECK(ex.family->parts()[1].name == "image");
    CHECK(!ex.fully_fixed());  // u and t are drawn
}

TEST_CASE("spec: each mistake in a teacher's exercise is one line at file:line:column") {
    // line 5 is `    ask: "…"`: the expression's first character is column 11
    const SpecError unknown = expression_error("    given: {p: \"1+i\"}\n    ask: \"p x\"\n");
    CHECK(std::string(unknown.what()) == "own.yaml:6:13: exercises[0].ask: unknown name \"x\" (did you mean p?)");
    const SpecError function = expression_error("    given: {q: \"1+j\"}\n    ask: \"conjugate(q)\"\n");
    CHECK(std::string(function.what()).rfind("own.yaml:6:11: exercises[0].ask: unknown function \"conjugate\"", 0) == 0);
    const SpecError kinds = expression_error("    given: {z: \"1+i\", q: \"1+j\"}\n    ask: \"rotate(z, q)\"\n");
    CHECK(std::string(kinds.what()) ==
          "own.yaml:6:11: exercises[0].ask: rotate takes (point, quaternion) or (point, axis, angle), not (complex, quaternion)");
    const SpecError exponent = expression_error("    given: {q: \"1+j\"}\n    ask: \"q^13\"\n");
    CHECK(std::string(exponent.what()) == "own.yaml:6:13: exercises[0].ask: an exponent must be a whole number from -12 to 12");
    const SpecError later = expression_error("    given: {q: \"1+j\"}\n    parts:\n      a: \"b q\"\n      b: \"inv(q)\"\n");
    CHECK(std::string(later.what()) == "own.yaml:7:11: exercises[0].parts.a: b is a later part: a part may use only the parts before it");
    const SpecError never = expression_error("    given: {q: {draw: quaternion}}\n    ask: \"inv(q - q)\"\n");
    CHECK(never.line() == 6);  // the ask that divides by q − q = 0, whatever is drawn
    CHECK(never.field() == "exercises[0].ask");
    CHECK(never.reason().find("no draw of the given values makes this exercise possible") != std::string::npos);
    const SpecError exponent_draw = expression_error("    given: {z: \"1+i\", n: {draw: integer, from: 3, to: 20}}\n    ask: \"z^n\"\n");
    CHECK(exponent_draw.field() == "exercises[0].given.n");
    CHECK(exponent_draw.reason() == "n is an exponent: draw it from -12 to 12 at most");
    const SpecError unused = expression_error("    given: {p: \"1+i\", q: \"j\"}\n    ask: \"p p\"\n");
    CHECK(unused.reason() == "q is given but no expression uses it");
    const SpecError no_picture = expression_error("    given: {p: \"1+i\"}\n    ask: \"p p\"\n    diagram: true\n");
    CHECK(no_picture.field() == "exercises[0].diagram");
    const SpecError reserved = expression_error("    given: {q: \"1+j\", conj: \"2\"}\n    ask: \"q\"\n");
    CHECK(reserved.reason().find("\"conj\" is a function or constant of the language") != std::string::npos);
    const SpecError both = expression_error("    family: complex.add\n    given: {q: \"1+j\"}\n    ask: \"q\"\n");
    CHECK(both.line() == 5);
    CHECK(both.field() == "exercises[0].family");
    const SpecError deep = expression_error("    given: {q: \"1+j\"}\n    ask: \"" + std::string(40, '(') + "q" + std::string(40, ')') + "\"\n");
    CHECK(deep.reason().find("nests deeper than 32 levels") != std::string::npos);
    const SpecError range = expression_error("    given: {q: {draw: quaternion, range: [3, 1]}}\n    ask: \"q\"\n");
    CHECK(range.reason() == "the range is empty: from 3 to 1");
    const SpecError long_one = expression_error("    given: {q: \"1+j\"}\n    ask: \"" + std::string(2100, 'q') + "\"\n");
    CHECK(long_one.reason().find("an expression has at most 2048") != std::string::npos);
    const SpecError no_follow = expression_error("    given: {q: \"1+j\"}\n    ask: \"inv(q)\"\n    follow-through: true\n");
    CHECK(no_follow.reason() == "follow-through needs parts (the parts it follows)");
}
