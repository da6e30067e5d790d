// The sheet spec reader: every mistake names file, line and field; good specs read into data.
#include "families/family.h"
#include "generator/spec.h"

#include <doctest/doctest.h>

#include <string>

using namespace hamilton;

namespace {

/// The SpecError that reading `text` as "spec.yaml" throws (fails the test when none).
SpecError spec_error(const std::string& text, const SpecOverrides& o = {}) {
    try {
        (void)parse_spec(text, "spec.yaml", o);
    } catch (const SpecError& e) {
        return e;
    }
    FAIL("no SpecError for:\n" << text);
    return SpecError("", 0, "", "");
}

const std::string kHead = "title: Sheet\nseed: 7\nvariants: 3\nexercises:\n";

}  // namespace

TEST_CASE("spec: a good spec reads title, seed, variants and exercises with their options") {
    const SheetSpec s = parse_spec(kHead +
                                       "  - id: q1\n"
                                       "    family: quaternion.product\n"
                                       "    params: {q: \"4+2i+3j\", p: \"2+3i+k\"}\n"
                                       "  - id: q3\n"
                                       "    family: rotation.point\n"
                                       "    params: {point: \"(1,2,3)\", axis: [1, 1, 1], angle: 120deg}\n"
                                       "    grading: {mode: numeric, tolerance: 0.001}\n"
                                       "    points: 2\n"
                                       "    diagram: true\n"
                                       "  - id: q-4_b\n"
                                       "    family: rotation.triangle\n"
                                       "    partial: components\n",
                                   "spec.yaml");
    CHECK(s.title == "Sheet");
    CHECK(s.seed == 7);
    CHECK(s.variants == 3);
    REQUIRE(s.exercises.size() == 3);
    const ExerciseSpec& q1 = s.exercises[0];
    CHECK(q1.family->name() == "quaternion.product");
    // the family's order, whatever order the spec used
    REQUIRE(q1.params.size() == 2);
    CHECK(q1.params[0] == std::pair<std::string, std::string>{"p", "2+3i+k"});
    CHECK(q1.params[1] == std::pair<std::string, std::string>{"q", "4+2i+3j"});
    CHECK(q1.fully_fixed());
    const ExerciseSpec& q3 = s.exercises[1];
    CHECK(q3.params[1].second == "(1, 1, 1)");  // a YAML list is a tuple
    CHECK(q3.grading.mode == GradingMode::numeric);
    CHECK(*q3.grading.tolerance == doctest::Approx(0.001));
    CHECK(q3.grading.points == 2);
    CHECK(q3.diagram);
    CHECK(q3.line == 8);
    CHECK(!s.exercises[2].fully_fixed());
    CHECK(s.exercises[2].grading.partial_components);
}

TEST_CASE("spec: overrides win over the spec's seed and variants; seed may come from --seed alone") {
    const std::string text = "title: T\nexercises:\n  - {id: a, family: complex.add}\n";
    const SheetSpec s = parse_spec(text, "s.yaml", SpecOverrides{42, 5});
    CHECK(s.seed == 42);
    CHECK(s.variants == 5);
    const SpecError e = spec_error(text);
    CHECK(e.field() == "seed");
    CHECK(std::string(e.what()) == "spec.yaml: seed: missing; give seed: N in the spec or --seed N");
}

TEST_CASE("spec: a YAML syntax error names its line") {
    const SpecError e = spec_error(kHead + "  - id: q1\n    family: [complex.add\n    params: {z: 1}\n");
    CHECK(e.line() >= 6);
    CHECK(std::string(e.what()).rfind("spec.yaml:" + std::to_string(e.line()) + ": YAML syntax error", 0) == 0);
}

TEST_CASE("spec: an unknown family names the field and suggests the nearest name") {
    const SpecError e = spec_error(kHead + "  - id: q1\n    family: quaternion.prodcut\n");
    CHECK(e.line() == 6);
    CHECK(e.field() == "exercises[0].family");
    CHECK(e.reason().find("unknown family \"quaternion.prodcut\"") != std::string::npos);
    CHECK(e.reason().find("did you mean quaternion.product?") != std::string::npos);
}

TEST_CASE("spec: a bad angle is reported on the parameter's line and field, as in the contract") {
    const SpecError e = spec_error(kHead +
                                   "  - id: q1\n"
                                   "    family: complex.add\n"
                                   "  - id: q2\n"
                                   "    family: complex.add\n"
                                   "  - id: q3\n"
                                   "    family: rotation.point\n"
                                   "    params:\n"
                                   "      point: \"(1,2,3)\"\n"
                                   "      axis: \"(1,1,1)\"\n"
                                   "      angle: \"12o deg\"\n");
    CHECK(e.line() == 14);
    CHECK(e.field() == "exercises[2].params.angle");
    CHECK(std::string(e.what()).rfind("spec.yaml:14: exercises[2].params.angle: ", 0) == 0);
    CHECK(e.reason().find("12o deg") != std::string::npos);
}

TEST_CASE("spec: a bad value in a flow mapping is found on its line too") {
    const SpecError e = spec_error(kHead + "  - {id: q1, family: complex.div, params: {z: \"1+i\", w: \"0\"}}\n");
    CHECK(e.line() == 5);
    CHECK(e.field() == "exercises[0].params.w");
}

TEST_CASE("spec: duplicate ids and ids outside [A-Za-z0-9_-] are refused") {
    SUBCASE("duplicate") {
        const SpecError e = spec_error(kHead + "  - id: q1\n    family: complex.add\n  - id: q1\n    family: complex.sub\n");
        CHECK(e.line() == 7);
        CHECK(e.field() == "exercises[1].id");
        CHECK(e.reason() == "duplicate id \"q1\" (already used at line 5)");
    }
    SUBCASE("bad characters") {
        const SpecError e = spec_error(kHead + "  - id: \"q 1\"\n    family: complex.add\n");
        CHECK(e.field() == "exercises[0].id");
        CHECK(e.reason().find("not a valid id") != std::string::npos);
    }
    SUBCASE("a dot would clash with id.part") {
        const SpecError e = spec_error(kHead + "  - id: q.1\n    family: complex.add\n");
        CHECK(e.field() == "exercises[0].id");
    }
}

TEST_CASE("spec: unknown parameters and fields are named, with a suggestion") {
    SUBCASE("parameter") {
        const SpecError e = spec_error(kHead + "  - id: r\n    family: rotation.point\n    params: {angel: 90deg}\n");
        CHECK(e.field() == "exercises[0].params.angel");
        CHECK(e.reason().find("did you mean angle?") != std::string::npos);
        CHECK(e.line() == 7);
    }
    SUBCASE("exercise field") {
        const SpecError e = spec_error(kHead + "  - id: r\n    family: rotation.point\n    param: {angle: 90deg}\n");
        CHECK(e.field() == "exercises[0].param");
        CHECK(e.reason().find("did you mean params?") != std::string::npos);
    }
    SUBCASE("top-level field") {
        const SpecError e = spec_error("title: T\nseed: 1\nvariant: 3\nexercises:\n  - {id: a, family: complex.add}\n");
        CHECK(e.field() == "variant");
        CHECK(e.line() == 3);
    }
    SUBCASE("a parameter given twice") {
        const SpecError e = spec_error(kHead + "  - id: r\n    family: complex.add\n    params:\n      z: 1\n      z: 2\n");
        CHECK(e.field() == "exercises[0].params.z");
        CHECK(e.reason() == "given twice");
    }
}

TEST_CASE("spec: bounds on variants, exercises and text lengths") {
    CHECK(spec_error("title: T\nseed: 1\nvariants: 0\nexercises:\n  - {id: a, family: complex.add}\n").field() == "variants");
    CHECK(spec_error("title: T\nseed: 1\nvariants: 501\nexercises:\n  - {id: a, family: complex.add}\n").field() == "variants");
    CHECK(spec_error("title: T\nexercises:\n  - {id: a, family: complex.add}\n", SpecOverrides{1, 600}).field() == "--variants");
    std::string many = "title: T\nseed: 1\nexercises:\n";
    for (int k = 0; k < 101; ++k) many += "  - {id: e" + std::to_string(k) + ", family: complex.add}\n";
    CHECK(spec_error(many).field() == "exercises");
    const SpecError e = spec_error(kHead + "  - {id: a, family: complex.modulus, params: {z: \"" + std::string(201, '1') + "\"}}\n");
    CHECK(e.field() == "exercises[0].params.z");
    CHECK(e.reason().find("at most 200") != std::string::npos);
    CHECK(spec_error("title: " + std::string(300, 'x') + "\nseed: 1\nexercises:\n  - {id: a, family: complex.add}\n").field() == "title");
}

TEST_CASE("spec: grading options are checked") {
    CHECK(spec_error(kHead + "  - {id: a, family: complex.add, grading: {mode: fuzzy}}\n").field() == "exercises[0].grading.mode");
    CHECK(spec_error(kHead + "  - {id: a, family: complex.add, grading: {mode: auto, tolerance: 0.1}}\n").field() ==
          "exercises[0].grading.tolerance");
    CHECK(spec_error(kHead + "  - {id: a, family: complex.add, grading: {mode: numeric, tolerance: -1}}\n").field() ==
          "exercises[0].grading.tolerance");
    CHECK(spec_error(kHead + "  - {id: a, family: complex.add, points: 0}\n").field() == "exercises[0].points");
    CHECK(spec_error(kHead + "  - {id: a, family: complex.add, partial: some}\n").field() == "exercises[0].partial");
    CHECK(spec_error(kHead + "  - {id: a, family: complex.add, diagram: maybe}\n").field() == "exercises[0].diagram");
}

TEST_CASE("spec: the structure must be right: mapping at the top, a list of exercises, none empty") {
    CHECK(spec_error("").reason().find("empty") != std::string::npos);
    CHECK(spec_error("- a\n- b\n").reason().find("mapping") != std::string::npos);
    CHECK(spec_error("title: T\nseed: 1\nexercises: {id: a}\n").field() == "exercises");
    CHECK(spec_error("title: T\nseed: 1\nexercises: []\n").field() == "exercises");
    CHECK(spec_error("seed: 1\nexercises:\n  - {id: a, family: complex.add}\n").field() == "title");
    CHECK(spec_error("title: T\nseed: -3\nexercises:\n  - {id: a, family: complex.add}\n").field() == "seed");
    CHECK(spec_error(kHead + "  - {family: complex.add}\n").field() == "exercises[0]");
    CHECK(spec_error(kHead + "  - {id: a}\n").field() == "exercises[0]");
    CHECK(spec_error(kHead + "  - {id: a, family: complex.add, params: {z: }}\n").field() == "exercises[0].params.z");
}

TEST_CASE("spec: a missing file is a SpecError naming it") {
    try {
        (void)read_spec("/nonexistent/dir/spec.yaml");
        FAIL("no error");
    } catch (const SpecError& e) {
        CHECK(e.file() == "/nonexistent/dir/spec.yaml");
        CHECK(e.line() == 0);
        CHECK(std::string(e.what()).find("cannot open") != std::string::npos);
    }
}
