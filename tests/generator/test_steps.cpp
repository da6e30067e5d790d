// `ask: steps` and `follow-through:` in the spec, and the parts they make on the sheet, in the key and in Moodle.
#include "families/family.h"
#include "generator/moodle.h"
#include "generator/sheet.h"
#include "generator/spec.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <string>

using namespace hamilton;

namespace {

const std::string kHead = "title: Steps\nseed: 7\nexercises:\n";

SpecError steps_spec_error(const std::string& text) {
    try {
        (void)parse_spec(kHead + text, "spec.yaml");
    } catch (const SpecError& e) {
        return e;
    }
    FAIL("no SpecError for:\n" << text);
    return SpecError("", 0, "", "");
}

const std::string kPoint = "  - id: q1\n"
                           "    family: rotation.point\n"
                           "    params: {point: \"(1,0,0)\", axis: \"(0,0,1)\", angle: 90deg}\n"
                           "    points: 4\n"
                           "    ask: steps\n"
                           "    follow-through: true\n"
                           "    follow-through-credit: 0.5\n";

}  // namespace

TEST_CASE("spec: ask: steps and follow-through are read, with their defaults") {
    const SheetSpec s = parse_spec(kHead + kPoint + "  - id: q2\n    family: complex.polar\n    ask: steps\n", "spec.yaml");
    REQUIRE(s.exercises.size() == 2);
    CHECK(s.exercises[0].steps);
    CHECK(s.exercises[0].grading.follow_through);
    CHECK(s.exercises[0].grading.follow_through_credit == 0.5);
    CHECK(s.exercises[1].steps);
    CHECK(!s.exercises[1].grading.follow_through);
    CHECK(s.exercises[1].grading.follow_through_credit == 1);
}

TEST_CASE("spec: ask: steps for a family without a chain, and follow-through without steps, are refused with line and field") {
    const SpecError no_chain = steps_spec_error("  - id: q1\n    family: complex.add\n    ask: steps\n");
    CHECK(no_chain.line() == 6);
    CHECK(no_chain.field() == "exercises[0].ask");
    CHECK(no_chain.reason().find("complex.add has no chain of steps") != std::string::npos);
    CHECK(no_chain.reason().find("rotation.point") != std::string::npos);

    const SpecError bad_word = steps_spec_error("  - id: q1\n    family: rotation.point\n    ask: everything\n");
    CHECK(bad_word.line() == 6);
    CHECK(bad_word.field() == "exercises[0].ask");

    const SpecError alone = steps_spec_error("  - id: q1\n    family: rotation.point\n    follow-through: true\n");
    CHECK(alone.line() == 6);
    CHECK(alone.field() == "exercises[0].follow-through");

    const SpecError credit =
        steps_spec_error("  - id: q1\n    family: rotation.point\n    ask: steps\n    follow-through: true\n    follow-through-credit: 1.5\n");
    CHECK(credit.line() == 8);
    CHECK(credit.field() == "exercises[0].follow-through-credit");

    const SpecError credit_alone =
        steps_spec_error("  - id: q1\n    family: rotation.point\n    ask: steps\n    follow-through-credit: 0.5\n");
    CHECK(credit_alone.field() == "exercises[0].follow-through-credit");
}

TEST_CASE("key.json: an exercise in steps lists its parts in order with depends, and its follow-through") {
    const Sheet sheet = build_sheet(parse_spec(kHead + kPoint, "spec.yaml"));
    const nlohmann::ordered_json key = key_json(sheet);
    const auto& q = key["variants"][0]["questions"][0];
    CHECK(q["ask"] == "steps");
    CHECK(q["grading"]["follow-through"] == true);
    CHECK(q["grading"]["follow-through-credit"] == 0.5);
    std::vector<std::string> parts;
    for (auto it = q["parts"].begin(); it != q["parts"].end(); ++it) parts.push_back(it.key());
    CHECK(parts == std::vector<std::string>{"q", "qinv", "qr", "point"});
    CHECK(q["parts"]["q"]["depends"] == nlohmann::ordered_json::array());
    CHECK(q["parts"]["qinv"]["depends"] == nlohmann::ordered_json::array({"q"}));
    CHECK(q["parts"]["qr"]["depends"] == nlohmann::ordered_json::array({"q"}));
    CHECK(q["parts"]["point"]["depends"] == nlohmann::ordered_json::array({"qr", "qinv"}));
    CHECK(q["parts"]["point"]["components"] == nlohmann::ordered_json::array({"0", "1", "0"}));
    CHECK(q["parts"]["qinv"]["kind"] == "quaternion");
}

TEST_CASE("sheet: each step has its statement line, answer box and marks") {
    const Sheet sheet = build_sheet(parse_spec(kHead + kPoint, "spec.yaml"));
    const std::string tex = render_problem_sheet(sheet, sheet.variants.at(0), Templates::load(Templates::default_dir()));
    for (const char* label : {"the unit quaternion \\(q\\) of the rotation", "its inverse \\(q^{-1}\\)",
                              "the product \\(q\\,r\\)", "the rotated point \\(r' = (q\\,r)\\,q^{-1}\\)"})
        CHECK_MESSAGE(tex.find(label) != std::string::npos, "no label " << label);
    std::size_t items = 0;
    for (std::size_t at = tex.find("\\item"); at != std::string::npos; at = tex.find("\\item", at + 1)) ++items;
    CHECK(items == 4);                                   // one answer line and box each
    CHECK(tex.find("[1 mark]") != std::string::npos);   // 4 points shared by 4 parts
}

TEST_CASE("moodle: an exercise in steps is one Cloze field group per part") {
    const Sheet sheet = build_sheet(parse_spec(kHead + kPoint, "spec.yaml"));
    const Exercise& e = sheet.variants.at(0).exercises.at(0);
    const std::vector<MoodleField> fields = moodle_fields(sheet, e);
    CHECK(fields.size() == 4 + 4 + 4 + 3);
    CHECK(fields.front().part == "q");
    CHECK(fields.back().part == "point");
    const std::string html = moodle_question_html(sheet, e);
    CHECK(html.find("(a) \\(q =\\)") != std::string::npos);
    CHECK(html.find("(d) \\(r&#39; =\\)") != std::string::npos);
}

TEST_CASE("spec: follow-through: normalise is follow-through from q/|q|, written in the key; another word is refused") {
    std::string text = kPoint;
    text.replace(text.find("follow-through: true"), std::string("follow-through: true").size(), "follow-through: normalise");
    const SheetSpec s = parse_spec(kHead + text, "spec.yaml");
    CHECK(s.exercises.at(0).grading.follow_through);
    CHECK(s.exercises.at(0).grading.follow_through_normalise);
    CHECK(s.exercises.at(0).grading.follow_through_credit == 0.5);
    const nlohmann::ordered_json key = key_json(build_sheet(s));
    const auto& g = key["variants"][0]["questions"][0]["grading"];
    CHECK(g["follow-through"] == true);
    CHECK(g["follow-through-normalise"] == true);
    // plain true writes no normalise (keys made before it read the same)
    CHECK(!key_json(build_sheet(parse_spec(kHead + kPoint, "spec.yaml")))["variants"][0]["questions"][0]["grading"].contains(
        "follow-through-normalise"));
    CHECK(!parse_spec(kHead + kPoint, "spec.yaml").exercises.at(0).grading.follow_through_normalise);

    const SpecError word = steps_spec_error("  - id: q1\n    family: rotation.point\n    ask: steps\n    follow-through: always\n");
    CHECK(word.line() == 7);
    CHECK(word.field() == "exercises[0].follow-through");
    CHECK(word.reason().find("expected true, false or normalise") != std::string::npos);
    const SpecError alone = steps_spec_error("  - id: q1\n    family: rotation.point\n    follow-through: normalise\n");
    CHECK(alone.field() == "exercises[0].follow-through");
    CHECK(alone.reason().find("needs ask: steps") != std::string::npos);
}
