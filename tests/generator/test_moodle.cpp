// Moodle export: the example sheet as Moodle XML, parsed back and checked against the key.
#include "algebra/exact_zero.h"
#include "algebra/reader.h"
#include "families/family.h"
#include "generator/moodle.h"
#include "generator/sheet.h"
#include "generator/spec.h"

#include "tests/binary_runner.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>
#include <ginac/ginac.h>
#include <pugixml.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

using namespace hamilton;
namespace fs = std::filesystem;

namespace {

const Sheet& example_sheet() {
    static const Sheet sheet = build_sheet(read_spec(HAMILTON_SOURCE_DIR "/examples/sheet.yaml", SpecOverrides{std::nullopt, 3}));
    return sheet;
}

struct SubAnswer {
    int weight;
    double value;
    double tolerance;
    std::string value_text;
};

/// The Cloze NUMERICAL sub-answers of a question text, in order; fails on any other Cloze.
std::vector<SubAnswer> sub_answers(const std::string& html) {
    // Moodle's NUMBER_REGEX: -?(([0-9]+[.,]?[0-9]*|[.,][0-9]+)([eE][-+]?[0-9]+)?)
    static const std::regex number("-?([0-9]+\\.?[0-9]*|\\.[0-9]+)");
    static const std::regex any_cloze("\\{[0-9]*:[A-Z_]+:[^}]*\\}");
    static const std::regex numerical("\\{([0-9]*):NUMERICAL:=([^:}]+):([^:}]+)\\}");
    std::vector<SubAnswer> out;
    for (auto it = std::sregex_iterator(html.begin(), html.end(), any_cloze); it != std::sregex_iterator(); ++it) {
        const std::string s = it->str();
        std::smatch m;
        REQUIRE_MESSAGE(std::regex_match(s, m, numerical), s);
        CHECK_MESSAGE(std::regex_match(m[2].str(), number), m[2].str());
        CHECK_MESSAGE(std::regex_match(m[3].str(), number), m[3].str());
        out.push_back({m[1].str().empty() ? 1 : std::stoi(m[1].str()), std::stod(m[2].str()), std::stod(m[3].str()),
                       m[2].str()});
    }
    return out;
}

/// The key's exact components of a question, in order (parts in the key's order), evaluated.
std::vector<double> key_values(const nlohmann::ordered_json& q) {
    std::vector<double> out;
    auto add = [&](const nlohmann::ordered_json& answer) {
        // an angle asked in degrees is typed in degrees in Moodle; its components are radians
        const bool degrees = answer.value("unit", "") == "deg";
        for (const auto& c : answer.at("components")) {
            const Reading r = read_answer(c.get<std::string>());
            REQUIRE(r.value.components.size() == 1);
            out.push_back(approx(r.value.components[0]) * (degrees ? 180 / M_PI : 1.0));
        }
    };
    if (q.contains("parts"))
        for (const auto& [part, answer] : q.at("parts").items()) add(answer);
    else
        add(q.at("answer"));
    return out;
}

fs::path scratch(const std::string& name) { return hamilton::test::scratch("moodle", name); }
using hamilton::test::slurp;

}  // namespace

TEST_CASE("moodle: decimals for NUMERICAL sub-answers") {
    CHECK(moodle_decimal(0) == "0");
    CHECK(moodle_decimal(-0.0) == "0");
    CHECK(moodle_decimal(2.5) == "2.5");
    CHECK(moodle_decimal(-0.5) == "-0.5");
    CHECK(moodle_decimal(12) == "12");
    CHECK(moodle_decimal(std::sqrt(3.0) / 2) == "0.8660254038");
    CHECK(moodle_decimal(1 + std::sqrt(3.0)) == "2.732050808");
    CHECK(moodle_decimal(0.001366025404) == "0.001366025404");
    CHECK(moodle_decimal(123456789012.0) == "123456789000");
    CHECK(moodle_decimal(1.0 / 3, 3) == "0.333");
    CHECK_THROWS(moodle_decimal(std::nan("")));
    CHECK(cloze_numerical(2.5, 0.001) == "{1:NUMERICAL:=2.5:0.001}");
    CHECK(moodle_default_tolerance(0.5) == doctest::Approx(0.001));
    CHECK(moodle_default_tolerance(-40) == doctest::Approx(0.04));
}

TEST_CASE("moodle: prose and inline math become HTML with TeX") {
    CHECK(formula_html(prose("x = 3 > 0 & θ = α")) == "x = 3 &gt; 0 &amp; θ = α");
    const Formula mixed = prose("Find ") + inline_math(Formula{"p<q", "p < q"}) + prose(" for 50% of q̄ {ok}");
    const std::string h = formula_html(mixed);
    CHECK(h.find("Find \\(p &lt; q\\)") == 0);
    CHECK(h.find("50%") != std::string::npos);
    CHECK(h.find("{ok}") != std::string::npos);
    CHECK(h.find("\\(\\bar{q}\\)") != std::string::npos);
    CHECK(h.find("ensuremath") == std::string::npos);
}

TEST_CASE("moodle: the example sheet, 3 variants, parsed back") {
    const Sheet& sheet = example_sheet();
    REQUIRE(sheet.variants.size() == 3);
    const std::string xml = moodle_quiz_xml(sheet);

    pugi::xml_document doc;
    const pugi::xml_parse_result parsed = doc.load_buffer(xml.data(), xml.size(), pugi::parse_default | pugi::parse_declaration);
    REQUIRE_MESSAGE(parsed, parsed.description() << " at offset " << parsed.offset);
    CHECK(xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", 0) == 0);
    CHECK(xml.find("<?xml", 1) == std::string::npos);  // one declaration, at the start
    CHECK(doc.first_child().type() == pugi::node_declaration);
    const pugi::xml_node quiz = doc.child("quiz");
    REQUIRE(quiz);
    CHECK(doc.document_element() == quiz);

    const nlohmann::ordered_json key = key_json(sheet);
    const std::string prefix = "$course$/" + sheet.spec.title + "/";
    std::string category;
    std::set<std::string> categories;
    std::map<std::string, int> per_exercise;
    std::size_t clozes = 0;
    std::size_t fields_checked = 0;
    bool saw_triangle = false;

    for (const pugi::xml_node q : quiz.children("question")) {
        const std::string type = q.attribute("type").value();
        if (type == "category") {
            category = q.child("category").child("text").text().get();
            CHECK(category.rfind(prefix, 0) == 0);
            CHECK(categories.insert(category).second);
            continue;
        }
        REQUIRE(type == "cloze");
        ++clozes;
        const std::string name = q.child("name").child("text").text().get();
        static const std::regex name_re("([A-Za-z0-9_-]+) \\(([a-z._]+)\\), variant ([0-9]+)");
        std::smatch m;
        REQUIRE_MESSAGE(std::regex_match(name, m, name_re), name);
        const std::string id = m[1].str();
        const int variant = std::stoi(m[3].str());
        ++per_exercise[id];
        // every question lies in its exercise's category
        CHECK(category == prefix + id);

        const pugi::xml_node text = q.child("questiontext");
        CHECK(std::string(text.attribute("format").value()) == "html");
        // the question text is one CDATA section
        CHECK(text.child("text").first_child().type() == pugi::node_cdata);
        const std::string html = text.child("text").text().get();
        CHECK(html.find("\\(") != std::string::npos);
        CHECK(html.find("$$") == std::string::npos);
        const pugi::xml_node fb = q.child("generalfeedback");
        CHECK(std::string(fb.attribute("format").value()) == "html");
        const std::string feedback = fb.child("text").text().get();
        CHECK(feedback.find("\\begin{aligned}") != std::string::npos);
        for (const char* latex_only : {"\\textbf", "\\par", "align*", "\\fbox", "\\noindent", "\\ensuremath"}) {
            CHECK_MESSAGE(feedback.find(latex_only) == std::string::npos, name << ": " << latex_only);
            CHECK_MESSAGE(html.find(latex_only) == std::string::npos, name << ": " << latex_only);
        }
        CHECK(std::string(q.child("penalty").text().get()) == "0.3333333");
        CHECK(std::string(q.child("hidden").text().get()) == "0");

        // the key's question for this variant and id
        const auto& questions = key.at("variants").at(static_cast<std::size_t>(variant - 1)).at("questions");
        const auto kq = std::find_if(questions.begin(), questions.end(), [&](const auto& j) { return j.at("id") == id; });
        REQUIRE(kq != questions.end());
        CHECK(m[2].str() == kq->at("family").template get<std::string>());
        const std::vector<double> expected = key_values(*kq);
        const std::vector<SubAnswer> subs = sub_answers(html);
        REQUIRE_MESSAGE(subs.size() == expected.size(), name);

        const ExerciseSpec& ex = *std::find_if(sheet.spec.exercises.begin(), sheet.spec.exercises.end(),
                                              [&](const ExerciseSpec& s) { return s.id == id; });
        const auto near = [](double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(b)); };
        // a rotation's quaternion may be entered as -q: only where the question says so, and
        // then the fields hold the sign it states (the first nonzero of w, x, y, z positive)
        const bool states_sign = html.find("enter the one with w &gt; 0") != std::string::npos;
        std::vector<double> negated(expected.size());
        std::vector<bool> flipped(expected.size(), false);
        for (std::size_t k = 0; k < expected.size(); ++k) negated[k] = -expected[k];
        for (std::size_t g = 0; states_sign && g + 4 <= subs.size(); g += 4) {
            bool all_negated = true, all_same = true;
            for (std::size_t k = g; k < g + 4; ++k) {
                all_negated = all_negated && near(subs[k].value, negated[k]);
                all_same = all_same && near(subs[k].value, expected[k]);
            }
            if (!all_negated || all_same) continue;
            for (std::size_t k = g; k < g + 4; ++k) flipped[k] = true;
            const auto first = std::find_if(subs.begin() + static_cast<long>(g), subs.begin() + static_cast<long>(g) + 4,
                                            [](const SubAnswer& a) { return std::fabs(a.value) > 1e-12; });
            CHECK_MESSAGE((first != subs.begin() + static_cast<long>(g) + 4 && first->value > 0), name);
        }
        for (std::size_t k = 0; k < subs.size(); ++k) {
            INFO(name << " field " << k << ": " << subs[k].value_text);
            CHECK(subs[k].weight == 1);
            // 10 significant digits: equal to the exact value well inside any tolerance
            CHECK(near(subs[k].value, flipped[k] ? negated[k] : expected[k]));
            // auto and exact: half a unit of the third decimal place the question asks for, as
            // `check` bounds such a decimal; numeric: its own tolerance
            const double tol = ex.grading.mode != GradingMode::numeric ? 0.0005
                               : ex.grading.tolerance                 ? *ex.grading.tolerance
                                                                      : 0.001 * std::max(1.0, std::fabs(expected[k]));
            CHECK(subs[k].tolerance == doctest::Approx(tol).epsilon(1e-8));
            ++fields_checked;
        }

        if (id == "tri1") {
            saw_triangle = true;
            CHECK(subs.size() == 10);  // A', B', C' (3 each) and the area
            // the HTML escapes the prime (&#39;); MathJax reads the decoded A' as TeX
            for (const char* label : {"\\(A&#39; =\\)", "\\(B&#39; =\\)", "\\(C&#39; =\\)", "\\(\\text{area} =\\)"})
                CHECK_MESSAGE(html.find(label) != std::string::npos, label);
            CHECK(feedback.find("3\\sqrt{2}") != std::string::npos);
        }
        if (id == "rot1") CHECK(html.find(":0.001}") != std::string::npos);  // the spec's numeric tolerance
        CHECK(html.find("to at least 3 decimal places") != std::string::npos);
        if (id == "polar3") {
            CHECK(html.find("(-\\pi, \\pi]") != std::string::npos);
            CHECK(subs.size() == 2);
            CHECK(subs[1].value == doctest::Approx(-5 * M_PI / 6));  // θ in radians, principal range
        }
        if (id == "polar1") CHECK(html.find("[0, 2\\pi)") != std::string::npos);
        if (id == "r4") {
            CHECK(subs.size() == 9);  // row by row
            CHECK(html.find("<div>\\(R =\\) <table") != std::string::npos);
        }
        CHECK(html.find("<p><table") == std::string::npos);
    }

    CHECK(saw_triangle);
    CHECK(clozes == sheet.spec.exercises.size() * 3);
    CHECK(categories.size() == sheet.spec.exercises.size());
    for (const ExerciseSpec& ex : sheet.spec.exercises) {
        CHECK(categories.count(prefix + ex.id) == 1);
        CHECK(per_exercise[ex.id] == 3);
    }
    CHECK(fields_checked > 3 * 60);
    // reproducible: the same sheet gives the same bytes
    CHECK(moodle_quiz_xml(sheet) == xml);

    // a strict XML parser agrees (libxml2-utils, installed by scripts/setup.sh)
    REQUIRE_MESSAGE(std::system("command -v xmllint >/dev/null 2>&1") == 0, "xmllint missing: run scripts/setup.sh");
    const fs::path f = scratch("xmllint") / "quiz.xml";
    write_file_atomically(f, xml);
    CHECK(std::system(("xmllint --noout '" + f.string() + "'").c_str()) == 0);
    fs::remove_all(f.parent_path());
}

TEST_CASE("moodle: category paths escape slashes as Moodle does") {
    SheetSpec spec = parse_spec(
        "title: Sheet 1/2\nseed: 1\nexercises:\n  - id: q1\n    family: complex.add\n    params: {z: \"1+i\", w: \"2-i\"}\n",
        "t.yaml");
    const Sheet sheet = build_sheet(spec);
    CHECK(moodle_category(sheet, sheet.spec.exercises[0]) == "$course$/Sheet 1//2/q1");
    CHECK(moodle_question_name(sheet, sheet.variants[0].exercises[0], 1) == "q1 (complex.add), variant 1");
    const std::string html = moodle_question_html(sheet, sheet.variants[0].exercises[0]);
    CHECK(html.find("{1:NUMERICAL:=3:0.0005} \\(+\\) {1:NUMERICAL:=0:0.0005}\\(\\,i\\)") != std::string::npos);
}

TEST_CASE("moodle and the answer table: the identity rotation's axis, which any unit axis answers, has no number fields and says so (issue 24)") {
    const SheetSpec spec = parse_spec("title: Identity\nseed: 1\nexercises:\n  - id: aa\n    family: rotation.axis_angle\n"
                                      "    params: {q: \"1\"}\n  - id: ab\n    family: rotation.axis_angle\n"
                                      "    params: {q: \"-1/2+1/2i+1/2j+1/2k\"}\n",
                                      "t.yaml");
    const Sheet sheet = build_sheet(spec);
    const Exercise& identity = sheet.variants[0].exercises[0];
    REQUIRE(identity.solution.answers.at(0).rule == "any unit axis");
    const std::vector<MoodleField> fields = moodle_fields(sheet, identity);
    REQUIRE(fields.size() == 1);  // θ alone
    CHECK(fields[0].part == "angle");
    CHECK(moodle_question_html(sheet, identity).find("any unit axis: not marked here") != std::string::npos);
    // a turn that is not the identity keeps its axis fields
    const Exercise& turn = sheet.variants[0].exercises[1];
    CHECK(turn.solution.answers.at(0).rule.empty());
    CHECK(moodle_fields(sheet, turn).size() == 4);
    // the markers' table says the rule beside the axis it shows
    std::string answers;
    for (const OutputFile& f : sheet_files(sheet, Templates::load(Templates::default_dir())))
        if (f.name == "answers.tex") answers = f.content;
    CHECK(answers.find("\\(\\displaystyle (0, 0, 1)\\) {\\footnotesize(any unit axis)}") != std::string::npos);
    CHECK(answers.find("(any unit axis)") == answers.rfind("(any unit axis)"));  // once: the identity only
}

TEST_CASE("moodle: a component that is 0, though not written as 0, is written 0") {
    SheetSpec spec = parse_spec(
        "title: Zero\nseed: 1\nexercises:\n  - id: q1\n    family: complex.add\n    params: {z: \"1+i\", w: \"2-i\"}\n",
        "t.yaml");
    const Sheet sheet = build_sheet(spec);
    Exercise e = sheet.variants[0].exercises[0];
    // cos 20° + cos 100° + cos 140° = 0, which evalf makes 5.4e-20 (2^-64)
    const GiNaC::ex zero = GiNaC::cos(GiNaC::Pi / 9) + GiNaC::cos(5 * GiNaC::Pi / 9) + GiNaC::cos(7 * GiNaC::Pi / 9);
    REQUIRE_FALSE(zero.is_zero());
    e.solution.answers.at(0).value.components.at(1) = zero;
    const std::vector<MoodleField> fields = moodle_fields(sheet, e);
    CHECK(fields.at(1).value == 0);
    CHECK(moodle_decimal(fields.at(1).value) == "0");
    CHECK(fields.at(0).value == 3);
}

TEST_CASE("moodle: the quiz file is written whole or not at all") {
    const fs::path d = scratch("atomic");
    const fs::path f = d / "sub" / "quiz.xml";
    write_file_atomically(f, "<quiz/>\n");
    CHECK(slurp(f) == "<quiz/>\n");
    write_file_atomically(f, "<quiz></quiz>\n");
    CHECK(slurp(f) == "<quiz></quiz>\n");
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(d / "sub")) {
        (void)e;
        ++n;
    }
    CHECK(n == 1);  // no temporary file left behind

    // a directory in the way: an error, nothing written
    fs::create_directories(d / "taken.xml");
    CHECK_THROWS_AS(write_file_atomically(d / "taken.xml", "x"), std::runtime_error);
    CHECK(fs::is_directory(d / "taken.xml"));
    n = 0;
    for (const auto& e : fs::directory_iterator(d)) {
        (void)e;
        ++n;
    }
    CHECK(n == 2);  // sub/ and taken.xml/
    fs::remove_all(d.parent_path());
}

TEST_CASE("moodle: a rotation's quaternion is marked under the stated sign, w > 0 (issue 24: -q scored 1/4 to 2/4)") {
    const SheetSpec spec = parse_spec(
        "title: Signs\nseed: 1\nexercises:\n"
        "  - {id: a, family: rotation.quaternion, params: {axis: \"(0,0,1)\", angle: 240deg}}\n"  // -1/2 + (√3/2)k
        "  - {id: b, family: rotation.quaternion, params: {axis: \"(0,-1,0)\", angle: 180deg}}\n"  // -j: w = 0
        "  - {id: c, family: quaternion.product, params: {p: \"-1+i\", q: \"2\"}}\n",                 // -2 + 2i, no ±
        "t.yaml");
    const Sheet sheet = build_sheet(spec);
    const auto values = [&](std::size_t i) {
        std::vector<double> out;
        for (const MoodleField& f : moodle_fields(sheet, sheet.variants[0].exercises[i])) out.push_back(f.value);
        return out;
    };
    const std::vector<double> a = values(0);
    REQUIRE(a.size() == 4);
    CHECK(a[0] == doctest::Approx(0.5));
    CHECK(a[3] == doctest::Approx(-std::sqrt(3.0) / 2));
    CHECK(values(1) == std::vector<double>{0, 0, 1, 0});
    CHECK(values(2) == std::vector<double>{-2, 2, 0, 0});
    // the question says which of q and -q to enter; the product, with one answer, does not
    const std::string convention = "enter the one with w &gt; 0";
    CHECK(moodle_question_html(sheet, sheet.variants[0].exercises[0]).find(convention) != std::string::npos);
    CHECK(moodle_feedback_html(sheet, sheet.variants[0].exercises[1]).find(convention) != std::string::npos);
    CHECK(moodle_question_html(sheet, sheet.variants[0].exercises[2]).find(convention) == std::string::npos);
}
