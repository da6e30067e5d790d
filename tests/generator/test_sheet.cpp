// Sheets: variants drawn reproducibly and distinctly, the key's format, all-or-nothing output,
// and (when pdflatex is installed) sheets that compile without errors or overfull boxes.
#include "families/family.h"
#include "generator/pdf.h"
#include "generator/sheet.h"
#include "generator/spec.h"

#include "tests/binary_runner.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

using namespace hamilton;
namespace fs = std::filesystem;

namespace {

using hamilton::test::Run;
using hamilton::test::slurp;
using hamilton::test::spit;

Run run_hamilton(const std::string& args) { return hamilton::test::run_hamilton(args); }
fs::path scratch(const std::string& name) { return hamilton::test::scratch("sheet", name); }

std::map<std::string, std::string> dir_contents(const fs::path& d) {
    std::map<std::string, std::string> out;
    for (const auto& e : fs::directory_iterator(d)) out[e.path().filename().string()] = slurp(e.path());
    return out;
}

Templates templates() { return Templates::load(fs::path(HAMILTON_SOURCE_DIR) / "templates"); }

const std::string kSpec =
    "title: Test sheet\n"
    "course: Maths 101\n"
    "seed: 2026\n"
    "variants: 4\n"
    "exercises:\n"
    "  - id: q1\n"
    "    family: quaternion.product\n"
    "    params: {p: \"2+3i+k\", q: \"4+2i+3j\"}\n"
    "  - id: q2\n"
    "    family: quaternion.inverse\n"
    "  - id: q3\n"
    "    family: rotation.point\n"
    "    params: {point: \"(1,2,3)\", axis: \"(1,1,1)\", angle: \"120deg\"}\n"
    "    grading: {mode: numeric, tolerance: 0.001}\n"
    "    points: 2\n"
    "    diagram: true\n"
    "  - id: q4\n"
    "    family: rotation.triangle\n"
    "    params: {a: \"(1,-1,0)\", b: \"(2,1,-1)\", c: \"(-1,1,2)\", axis: \"(0,0,1)\", angle: \"60deg\"}\n"
    "    partial: components\n"
    "    diagram: true\n"
    "  - id: p1\n"
    "    family: complex.polar\n"
    "    diagram: true\n"
    "  - id: t1\n"
    "    family: complex.rotate\n"
    "    params: {z: \"1+i\"}\n";

}  // namespace

TEST_CASE("sheet: the same spec and seed give byte-identical files") {
    const SheetSpec spec = parse_spec(kSpec, "t.yaml");
    const auto a = sheet_files(build_sheet(spec), templates());
    const auto b = sheet_files(build_sheet(spec), templates());
    REQUIRE(a.size() == 10);  // 4 sheets, 4 solutions, the answer table, key
    for (std::size_t k = 0; k < a.size(); ++k) {
        CHECK(a[k].name == b[k].name);
        CHECK(a[k].content == b[k].content);
    }
    CHECK(a[0].name == "sheet-01.tex");
    CHECK(a[4].name == "solutions-01.tex");
    CHECK(a[8].name == "answers.tex");
    CHECK(a[9].name == "key.json");
    // another seed draws other exercises
    const auto c = sheet_files(build_sheet(parse_spec(kSpec, "t.yaml", SpecOverrides{99, {}})), templates());
    CHECK(c[8].content != a[8].content);
}

TEST_CASE("sheet: drawn exercises differ between variants; fixed ones are the same in all") {
    const Sheet s = build_sheet(parse_spec(
        "title: T\nseed: 5\nvariants: 40\nexercises:\n"
        "  - {id: a, family: quaternion.inverse}\n"
        "  - {id: b, family: quaternion.product, params: {p: \"1+i\", q: \"j\"}}\n"
        "  - {id: c, family: complex.rotate, params: {z: \"1+i\"}}\n",
        "t.yaml"));
    REQUIRE(s.variants.size() == 40);
    std::set<std::string> drawn, fixed, partly;
    for (const Variant& v : s.variants) {
        REQUIRE(v.exercises.size() == 3);
        drawn.insert(v.exercises[0].params.at(0).second);
        fixed.insert(v.exercises[1].params.at(0).second + v.exercises[1].params.at(1).second);
        CHECK(v.exercises[2].params.at(0).second == "1+i");  // the fixed part of a partly drawn exercise
        partly.insert(v.exercises[2].params.at(1).second);
    }
    CHECK(drawn.size() == 40);
    CHECK(fixed.size() == 1);
    CHECK(partly.size() > 1);  // few nice angles: repeats allowed once they run out
}

TEST_CASE("sheet: key.json has the contract's format") {
    const Sheet s = build_sheet(parse_spec(kSpec, "t.yaml"));
    const nlohmann::ordered_json key = key_json(s);
    CHECK(key["format"] == "hamilton-key/1");
    CHECK(key["title"] == "Test sheet");
    CHECK(key["seed"] == 2026);
    REQUIRE(key["variants"].size() == 4);
    const auto& v1 = key["variants"][0];
    CHECK(v1["variant"] == 1);
    const auto& q1 = v1["questions"][0];
    CHECK(q1["id"] == "q1");
    CHECK(q1["family"] == "quaternion.product");
    CHECK(q1["params"]["p"] == "2+3i+k");
    CHECK(q1["points"] == 1);
    CHECK(q1["grading"] == nlohmann::ordered_json{{"mode", "auto"}});
    CHECK(q1["answer"]["components"] == nlohmann::json{"2", "13", "8", "13"});
    const auto& q3 = v1["questions"][2];
    CHECK(q3["points"] == 2);
    CHECK(q3["grading"]["mode"] == "numeric");
    CHECK(q3["grading"]["tolerance"] == 0.001);
    CHECK(q3["answer"]["components"] == nlohmann::json{"3", "1", "2"});
    const auto& q4 = v1["questions"][3];
    CHECK(q4["grading"]["partial"] == "components");
    CHECK(!q4.contains("answer"));
    for (const char* part : {"A", "B", "C", "area"}) CHECK(q4["parts"].contains(part));
    // drawn parameters are in the key and re-solve to the same answer
    for (const auto& q : key["variants"][2]["questions"]) {
        const Family* f = find_family(q["family"].get<std::string>());
        REQUIRE(f != nullptr);
        Params ps;
        for (const auto& [k, v] : q["params"].items()) ps.emplace_back(k, v.get<std::string>());
        CHECK_NOTHROW((void)f->solve(ps));
    }
}

TEST_CASE("sheet: variant files are numbered with two digits, three past 99") {
    CHECK(variant_file_name("sheet", 7, 30, ".tex") == "sheet-07.tex");
    CHECK(variant_file_name("solutions", 12, 99, ".tex") == "solutions-12.tex");
    CHECK(variant_file_name("sheet", 7, 120, ".tex") == "sheet-007.tex");
}

TEST_CASE("sheet: templates escape teacher text and the diagram flag puts a picture on the problem sheet") {
    const Sheet s = build_sheet(parse_spec(
        "title: \"50% of \\\\input{x} & $y$\"\nseed: 1\nexercises:\n"
        "  - {id: a, family: rotation.point, params: {point: \"(1,2,3)\", axis: \"(0,0,1)\", angle: 90deg}, diagram: true}\n"
        "  - {id: b, family: rotation.point, params: {point: \"(1,2,3)\", axis: \"(0,0,1)\", angle: 90deg}}\n",
        "t.yaml"));
    const std::string sheet = render_problem_sheet(s, s.variants[0], templates());
    CHECK(sheet.find("50\\% of \\textbackslash{}input\\{x\\} \\& \\$y\\$") != std::string::npos);
    CHECK(sheet.find("\\input{x}") == std::string::npos);
    // one picture (exercise a) on the problem sheet, without the image point P'
    std::size_t pictures = 0;
    for (std::size_t at = sheet.find("\\begin{tikzpicture}"); at != std::string::npos; at = sheet.find("\\begin{tikzpicture}", at + 1)) ++pictures;
    CHECK(pictures == 1);
    CHECK(sheet.find("P'") == std::string::npos);
    const std::string sol = render_solutions_sheet(s, s.variants[0], templates());
    CHECK(sol.find("P'") != std::string::npos);
    CHECK(sol.find("\\begin{align*}") != std::string::npos);
}

TEST_CASE("sheet: points are written as the report writes scores, one mark in the singular") {
    const Sheet s = build_sheet(parse_spec(
        "title: T\nseed: 1\nexercises:\n"
        "  - {id: a, family: quaternion.inverse}\n"
        "  - {id: b, family: quaternion.inverse, points: 0.5}\n"
        "  - {id: c, family: quaternion.inverse, points: 0.3333333}\n"
        "  - {id: d, family: quaternion.inverse, points: 1000}\n",
        "t.yaml"));
    const std::string sheet = render_problem_sheet(s, s.variants[0], templates());
    CHECK(sheet.find("\\exerciseheading{1}{1 mark}") != std::string::npos);
    CHECK(sheet.find("\\exerciseheading{2}{0.5 marks}") != std::string::npos);
    CHECK(sheet.find("\\exerciseheading{3}{0.3333 marks}") != std::string::npos);  // a stream wrote 0.333333
    CHECK(sheet.find("\\exerciseheading{4}{1000 marks}") != std::string::npos);
    CHECK(sheet.find("Total: 1001.8333 marks.") != std::string::npos);
}

TEST_CASE("sheet: a template that does not parse is an error naming it") {
    Templates t = templates();
    t.sheet = "<<#exercises>> unclosed";
    const Sheet s = build_sheet(parse_spec(kSpec, "t.yaml"));
    CHECK_THROWS_WITH_AS(render_problem_sheet(s, s.variants[0], t), doctest::Contains("sheet.tex"), std::runtime_error);
}

TEST_CASE("generate: writes the sheets and the key, byte-identical on a second run") {
    const fs::path d = scratch("identical");
    spit(d / "spec.yaml", kSpec);
    const Run r1 = run_hamilton("generate " + (d / "spec.yaml").string() + " --out " + (d / "out1").string());
    REQUIRE_MESSAGE(r1.status == 0, r1.err);
    CHECK(r1.out.find("wrote 4 problem sheets, 4 solutions sheets, answers.tex and key.json") != std::string::npos);
    const Run r2 = run_hamilton("generate " + (d / "spec.yaml").string() + " --out " + (d / "out2").string());
    REQUIRE(r2.status == 0);
    const auto a = dir_contents(d / "out1"), b = dir_contents(d / "out2");
    CHECK(a.size() == 10);  // 4 sheets, 4 solutions, answers.tex, key.json
    CHECK(a == b);
    // no staging directory is left next to the output
    for (const auto& e : fs::directory_iterator(d)) CHECK(e.path().filename().string().find(".hamilton-") == std::string::npos);
    // --seed and --variants override the spec
    const Run r3 = run_hamilton("generate " + (d / "spec.yaml").string() + " --seed 3 --variants 2 --out " + (d / "out3").string());
    REQUIRE(r3.status == 0);
    CHECK(fs::exists(d / "out3" / "sheet-02.tex"));
    CHECK(!fs::exists(d / "out3" / "sheet-03.tex"));
    CHECK(nlohmann::json::parse(slurp(d / "out3" / "key.json"))["seed"] == 3);
}

TEST_CASE("generate: a spec error exits 2 with one line naming file, line and field, and writes nothing") {
    const fs::path d = scratch("errors");
    const std::string spec = (d / "spec.yaml").string();
    struct Case {
        std::string text, expect;
    };
    const Case cases[] = {
        {"title: T\nseed: 1\nexercises:\n  - id: a\n    family: [oops\n", ": YAML syntax error"},
        {"title: T\nseed: 1\nexercises:\n  - id: a\n    family: quaternion.prodct\n", ":5: exercises[0].family: unknown family"},
        {"title: T\nseed: 1\nexercises:\n  - id: a\n    family: rotation.point\n    params: {angle: \"12o deg\"}\n",
         ":6: exercises[0].params.angle: "},
        {"title: T\nseed: 1\nexercises:\n  - {id: a, family: complex.add}\n  - {id: a, family: complex.sub}\n",
         ":5: exercises[1].id: duplicate id \"a\""},
    };
    // an existing output directory keeps its contents; a missing one is not created
    fs::create_directories(d / "kept");
    spit(d / "kept" / "sheet-01.tex", "the teacher's old sheet");
    for (const Case& c : cases) {
        spit(spec, c.text);
        for (const char* out : {"kept", "new"}) {
            const Run r = run_hamilton("generate " + spec + " --out " + (d / out).string());
            CHECK(r.status == 2);
            CHECK_MESSAGE(r.err.rfind(spec + ":", 0) == 0, r.err);
            CHECK_MESSAGE(r.err.find(c.expect) != std::string::npos, r.err);
            CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        }
        CHECK(!fs::exists(d / "new"));
        CHECK(dir_contents(d / "kept") == std::map<std::string, std::string>{{"sheet-01.tex", "the teacher's old sheet"}});
    }
    for (const auto& e : fs::directory_iterator(d)) CHECK(e.path().filename().string().find(".hamilton-") == std::string::npos);
}

TEST_CASE("generate: a missing spec file is exit 2") {
    const Run r = run_hamilton("generate /nonexistent/spec.yaml --out /tmp/hamilton-never");
    CHECK(r.status == 2);
    CHECK(r.err.find("/nonexistent/spec.yaml: cannot open the spec") == 0);
    CHECK(!fs::exists("/tmp/hamilton-never"));
}

TEST_CASE("sheet: generated sheets and solutions compile with pdflatex, without errors or overfull boxes") {
    // scripts/setup.sh installs TeX Live: a missing pdflatex is a broken set-up, not a skip
    REQUIRE_MESSAGE(!find_pdflatex().empty(), "pdflatex is not on PATH: run scripts/setup.sh");
    // every family once, drawn, plus the notes' fixed examples with diagrams
    std::string text = "title: Compile test\ncourse: Quaternions\nseed: 11\nvariants: 1\nexercises:\n";
    int k = 0;
    for (const Family* f : all_families())
        text += "  - {id: e" + std::to_string(k++) + ", family: " + std::string(f->name()) + ", diagram: true}\n";
    text += "  - {id: s1, family: quaternion.sandwich, params: {p: \"1+i-4j+6k\", q: \"2+4i+3k\"}}\n";
    text += "  - {id: t1, family: rotation.triangle, params: {a: \"(1,-1,0)\", b: \"(2,1,-1)\", c: \"(-1,1,2)\", axis: \"(0,0,1)\", angle: 60deg}, diagram: true}\n";
    text += "  - {id: r1, family: rotation.point, params: {point: \"(1,2,3)\", axis: \"(1,1,1)\", angle: 120deg}, diagram: true}\n";
    text += "  - {id: c1, family: rotation.compose, params: {axis1: \"(2,3,6)\", angle1: 270deg, axis2: \"(1,2,2)\", angle2: 150deg}}\n";
    const Sheet s = build_sheet(parse_spec(text, "compile.yaml"));
    const fs::path d = scratch("pdflatex");
    for (const OutputFile& f : sheet_files(s, templates())) spit(d / f.name, f.content);
    for (const char* name : {"sheet-01", "solutions-01"}) {
        const std::string cmd = "cd " + d.string() + " && pdflatex -interaction=nonstopmode -halt-on-error -no-shell-escape " +
                                name + ".tex >/dev/null 2>&1";
        const int rc = std::system(cmd.c_str());
        const std::string log = slurp(d / (std::string(name) + ".log"));
        CHECK_MESSAGE(rc == 0, name << " failed to compile; see " << (d / name).string() << ".log");
        std::istringstream lines(log);
        for (std::string line; std::getline(lines, line);) {
            CHECK_MESSAGE(line.rfind("!", 0) != 0, name << ": " << line);
            CHECK_MESSAGE(line.find("Overfull") == std::string::npos, name << ": " << line);
        }
    }
}

TEST_CASE("sheet: a generated .tex opens with a readable comment (regression: the template's own tags rendered away)") {
    const Sheet s = build_sheet(parse_spec(kSpec, "t.yaml"));
    const std::string sheet = render_problem_sheet(s, s.variants[1], templates());
    const std::string sol = render_solutions_sheet(s, s.variants[1], templates());
    CHECK(sheet.substr(0, sheet.find('\n')) == "% hamilton problem sheet, variant 2 of 4 (seed 2026).");
    CHECK(sol.substr(0, sol.find('\n')) == "% hamilton worked solutions, variant 2 of 4 (seed 2026).");
    CHECK(sheet.find("%  ") == std::string::npos);
    CHECK(sol.find("%  ") == std::string::npos);
}

TEST_CASE("sheet: in the solutions each step is one unbreakable block, and a diagram shares one with its answer") {
    const Sheet s = build_sheet(parse_spec(kSpec, "t.yaml"));
    const std::string sol = render_solutions_sheet(s, s.variants[0], templates());
    // every align* sits inside a minipage opened in the same step
    std::size_t aligns = 0;
    for (std::size_t at = sol.find("\\begin{align*}"); at != std::string::npos; at = sol.find("\\begin{align*}", at + 1)) {
        ++aligns;
        const std::size_t open = sol.rfind("\\begin{minipage}", at), close = sol.rfind("\\end{minipage}", at);
        CHECK(open != std::string::npos);
        CHECK((close == std::string::npos || close < open));
    }
    CHECK(aligns > 10);
    // every picture is drawn in the block of its answer, right after it
    std::size_t pictures = 0;
    for (std::size_t at = sol.find("\\begin{tikzpicture}"); at != std::string::npos; at = sol.find("\\begin{tikzpicture}", at + 1)) {
        ++pictures;
        const std::size_t block = sol.rfind("\\answerwithdiagram{", at);
        REQUIRE(block != std::string::npos);
        const std::string between = sol.substr(block, at - block);
        CHECK(between.find("\\textbf{Answer") != std::string::npos);
        CHECK(between.find("\\exerciseheading") == std::string::npos);
    }
    CHECK(pictures == 4);  // q3, q4, p1, t1
}

TEST_CASE("sheet: a part exercise shows its marks per part when they share out whole, and says so otherwise") {
    const std::string spec_head = "title: T\nseed: 1\nexercises:\n";
    const std::string triangle =
        "family: rotation.triangle, params: {a: \"(1,-1,0)\", b: \"(2,1,-1)\", c: \"(-1,1,2)\", axis: \"(0,0,1)\", angle: 60deg}";
    const Sheet whole = build_sheet(parse_spec(spec_head + "  - {id: t, " + triangle + ", points: 4}\n", "t.yaml"));
    const std::string a = render_problem_sheet(whole, whole.variants[0], templates());
    CHECK(a.find("\\exerciseheading{1}{4 marks}") != std::string::npos);
    int per_part = 0;
    for (std::size_t at = a.find(".\\hfill\\textit{[1 mark]}\\answerspace"); at != std::string::npos;
         at = a.find(".\\hfill\\textit{[1 mark]}\\answerspace", at + 1))
        ++per_part;
    CHECK(per_part == 4);  // A', B', C' and the area
    CHECK(a.find("share the marks") == std::string::npos);

    const Sheet shared = build_sheet(parse_spec(spec_head + "  - {id: t, " + triangle + "}\n", "t.yaml"));
    const std::string b = render_problem_sheet(shared, shared.variants[0], templates());
    CHECK(b.find(".\\hfill\\textit{[") == std::string::npos);
    CHECK(b.find("(the parts share the marks equally.)") != std::string::npos);
}

TEST_CASE("sheet: an exercise graded numerically says so under its statement; exact ones say nothing") {
    const Sheet s = build_sheet(parse_spec(kSpec, "t.yaml"));
    const std::string sheet = render_problem_sheet(s, s.variants[0], templates());
    CHECK(sheet.find("(decimal answers within 0.001 of each component are accepted.)") != std::string::npos);
    // a small tolerance is written out, not in exponent form (regression: "1e-05")
    const std::string tiny = std::string(kSpec).replace(std::string(kSpec).find("tolerance: 0.001"), 16, "tolerance: 0.00001");
    const Sheet t = build_sheet(parse_spec(tiny, "t.yaml"));
    CHECK(render_problem_sheet(t, t.variants[0], templates()).find("within 0.00001 of each component") != std::string::npos);
    int notes = 0;
    for (std::size_t at = sheet.find("are accepted.)"); at != std::string::npos; at = sheet.find("are accepted.)", at + 1)) ++notes;
    CHECK(notes == 1);  // only q3 is numeric
}


TEST_CASE("sheet: parts that share their working get its room once, then room for each answer (issue 24: six roots took three pages)") {
    const Sheet sheet = build_sheet(parse_spec(
        "title: T\nseed: 1\nexercises:\n  - {id: r, family: complex.roots, params: {z: \"64\", n: 6}}\n"
        "  - {id: s, family: rotation.point, ask: steps, params: {point: \"(1,2,3)\", axis: \"(1,1,1)\", angle: 120deg}}\n",
        "t.yaml"));
    std::string tex;
    for (const OutputFile& f : sheet_files(sheet, templates()))
        if (f.name == "sheet-1.tex" || f.name == "sheet-01.tex") tex = f.content;
    REQUIRE(!tex.empty());
    const std::string roots = tex.substr(tex.find("\\exerciseheading{1}"), tex.find("\\exerciseheading{2}") - tex.find("\\exerciseheading{1}"));
    const auto count = [](const std::string& s, const std::string& what) {
        std::size_t n = 0;
        for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
        return n;
    };
    // the modulus and the six arguments once (the family's 5cm), then each root a line:
    // "1 + √3i" is one line of 45 characters, 1.2 + 0.8 = 2cm
    CHECK(count(roots, "\\answerspace{5cm}") == 1);
    CHECK(count(roots, "\\answerspace{2cm}") == 6);
    // a step asked as a part is its own working, with no shared room before the steps
    const std::string steps = tex.substr(tex.find("\\exerciseheading{2}"));
    CHECK(count(steps, "\\answerspace{3cm}") == 4);
    CHECK(count(steps, "\\answerspace{") == 4);
}
