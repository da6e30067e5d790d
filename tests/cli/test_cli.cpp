// The `hamilton` binary end to end: generate a key, grade a class, check, solve, errors.
#include "tests/binary_runner.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>

#include <filesystem>
#include <string>

namespace fs = std::filesystem;

using hamilton::test::Run;
using hamilton::test::slurp;
using hamilton::test::spit;

namespace {

Run run(const std::string& args) { return hamilton::test::run_hamilton(args); }
fs::path scratch(const std::string& name) { return hamilton::test::scratch("cli", name); }
std::string read(const fs::path& p) { return slurp(p); }
void write(const fs::path& p, const std::string& text) { spit(p, text); }

}  // namespace

TEST_CASE("cli: solve --json gives the contract's answer and intermediate q r for the notes' 120 degree rotation") {
    const Run r = run("solve rotation.point point='(1,2,3)' axis='(1,1,1)' angle=120deg --json");
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["family"] == "rotation.point");
    CHECK(j["answer"]["kind"] == "point");
    CHECK(j["answer"]["components"] == nlohmann::json::array({"3", "1", "2"}));
    bool saw_qr = false;
    for (const auto& s : j["steps"])
        if (s.contains("result") && s["result"]["components"] == nlohmann::json::array({"-3", "1", "0", "2"})) saw_qr = true;
    CHECK(saw_qr);
}

TEST_CASE("cli: solve prints text and LaTeX, families lists every family") {
    const Run t = run("solve quaternion.inverse q=2-3i+j+4k");
    CHECK(t.status == 0);
    CHECK(t.out.find("Answer: 1/15 + (1/10)i - (1/30)j - (2/15)k") != std::string::npos);
    const Run l = run("solve quaternion.inverse q=2-3i+j+4k --latex");
    CHECK(l.status == 0);
    CHECK(l.out.find("\\frac{1}{30}") != std::string::npos);
    const Run f = run("families");
    CHECK(f.status == 0);
    CHECK(f.out.find("rotation.triangle") != std::string::npos);
    CHECK(f.out.find("complex.polar") != std::string::npos);
    // each family's defaults are said: the balance for all, one n for powers and roots
    CHECK(f.out.find("keep the balance by default") != std::string::npos);
    const auto roots = f.out.find("complex.roots —");
    REQUIRE(roots != std::string::npos);
    CHECK(f.out.find("n: the same in every variant", roots) < f.out.find("quaternion.add", roots));
}

TEST_CASE("cli: usage errors exit 2 with one line; no traceback") {
    const Run a = run("solve quaternion.division q=1");
    CHECK(a.status == 2);
    CHECK(a.err.find("unknown family") != std::string::npos);
    CHECK(std::count(a.err.begin(), a.err.end(), '\n') == 1);
    const Run b = run("solve rotation.point point='(1,2,3)' axis='(1,1,1)' angle='12o deg'");
    CHECK(b.status == 2);
    CHECK(b.err.find("angle") != std::string::npos);
    const Run c = run("frobnicate");
    CHECK(c.status == 2);
}

TEST_CASE("cli: check names the misconception and always echoes the reading") {
    const Run r = run("check quaternion.product p=2+3i+k q=4+2i+3j --answer '2+19i+4j-5k' --json");
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["correct"] == false);
    CHECK(j["feedback"] == nlohmann::json::array({"order-reversed"}));
    const Run ok = run("check quaternion.product p=2+3i+k q=4+2i+3j --answer '2 + 13i + 8j + 13k' --json");
    const auto k = nlohmann::json::parse(ok.out);
    CHECK(k["correct"] == true);
    CHECK(k["score"] == 1);
    const Run bad = run("check quaternion.product p=2+3i+k q=4+2i+3j --answer '2 + 13i +' --json");
    CHECK(bad.status == 0);  // an unreadable answer is a verdict, not an error
    const auto u = nlohmann::json::parse(bad.out);
    CHECK(u["feedback"] == nlohmann::json::array({"unreadable"}));
}

TEST_CASE("cli: generate writes byte-identical sheets and key for the same seed, and grade marks a class") {
    const fs::path a = scratch("gen-a"), b = scratch("gen-b");
    const std::string spec = std::string(HAMILTON_SOURCE_DIR) + "/examples/sheet.yaml";
    REQUIRE(run("generate " + spec + " --seed 7 --variants 2 --out " + a.string()).status == 0);
    REQUIRE(run("generate " + spec + " --seed 7 --variants 2 --out " + b.string()).status == 0);
    for (const char* f : {"sheet-01.tex", "solutions-01.tex", "sheet-02.tex", "solutions-02.tex", "key.json"}) {
        CAPTURE(f);
        REQUIRE(fs::exists(a / f));
        CHECK(read(a / f) == read(b / f));
    }
    const auto key = nlohmann::json::parse(read(a / "key.json"));
    CHECK(key["format"] == "hamilton-key/1");
    CHECK(key["seed"] == 7);
    REQUIRE(key["variants"].size() == 2);

    // a class: right, wrong (reversed product), unreadable and missing answers
    std::string csv = "student,variant,question,answer\n";
    csv += "ada,1,prod1,2 + 13i + 8j + 13k\n";
    csv += "ada,1,inv1,\"1/30 (2+3i-j-4k)\"\n";
    csv += "bob,1,prod1,2+19i+4j-5k\n";
    csv += "bob,1,inv1,\"2 + 3i - j - 4k\"\n";
    csv += "cy,2,prod1,\"(2, 13, 8\"\n";
    csv += "dee,9,prod1,1\n";
    write(a / "subs.csv", csv);
    const Run g = run("grade " + (a / "key.json").string() + " " + (a / "subs.csv").string() + " --json");
    REQUIRE(g.status == 0);
    const auto rep = nlohmann::json::parse(g.out);
    auto answer = [&](const std::string& student, const std::string& q) -> nlohmann::json {
        for (const auto& s : rep["students"])
            if (s["student"] == student)
                for (const auto& x : s["answers"])
                    if (x["question"] == q) return x;
        return nullptr;
    };
    CHECK(answer("ada", "prod1")["correct"] == true);
    CHECK(answer("ada", "inv1")["correct"] == true);
    CHECK(answer("bob", "prod1")["feedback"] == nlohmann::json::array({"order-reversed"}));
    CHECK(answer("bob", "inv1")["feedback"] == nlohmann::json::array({"conjugate-not-inverse"}));
    CHECK(answer("cy", "prod1")["feedback"] == nlohmann::json::array({"unreadable"}));
    CHECK(answer("cy", "inv1")["feedback"] == nlohmann::json::array({"missing"}));
    // the unknown variant is reported with its line, never dropped
    REQUIRE(rep["problems"].size() == 1);
    CHECK(rep["problems"][0].dump().find("7") != std::string::npos);

    const Run w = run("grade " + (a / "key.json").string() + " " + (a / "subs.csv").string() + " --out " + (a / "report.csv").string());
    CHECK(w.status == 0);
    CHECK(read(a / "report.csv").find("ada") != std::string::npos);
}

TEST_CASE("cli: a broken spec exits 2 naming file and line, and leaves no output folder") {
    const fs::path d = scratch("bad-spec");
    write(d / "bad.yaml", "title: t\nseed: 1\nexercises:\n  - id: a\n    family: rotation.point\n    params: {point: \"(1,2,3)\", axis: \"(1,1,1)\", angle: \"12o deg\"}\n");
    const Run r = run("generate " + (d / "bad.yaml").string() + " --out " + (d / "out").string());
    CHECK(r.status == 2);
    CHECK(r.err.find("bad.yaml:6") != std::string::npos);
    CHECK(r.err.find("angle") != std::string::npos);
    CHECK_FALSE(fs::exists(d / "out"));
}

TEST_CASE("cli: export moodle writes one Cloze question per exercise and variant, and refuses a bad spec") {
    const fs::path d = scratch("moodle");
    const std::string spec = std::string(HAMILTON_SOURCE_DIR) + "/examples/sheet.yaml";
    const Run r = run("export moodle " + spec + " --variants 2 --out " + (d / "quiz.xml").string());
    REQUIRE(r.status == 0);
    const std::string xml = read(d / "quiz.xml");
    std::size_t cloze = 0;
    for (std::size_t at = 0; (at = xml.find("type=\"cloze\"", at)) != std::string::npos; ++at) ++cloze;
    CHECK(cloze == 2 * 42);  // the example's 42 exercises, twice
    CHECK(xml.find(":NUMERICAL:=") != std::string::npos);
    write(d / "bad.yaml", "title: t\nexercises: [\n");
    const Run bad = run("export moodle " + (d / "bad.yaml").string() + " --out " + (d / "q2.xml").string());
    CHECK(bad.status == 2);
    CHECK_FALSE(fs::exists(d / "q2.xml"));
}

namespace {

/// The page count pdfinfo (poppler-utils, scripts/setup.sh) reads from a PDF; -1 if none.
int pdf_pages(const fs::path& pdf) {
    const fs::path out = pdf.string() + ".info";
    const std::string cmd = "pdfinfo '" + pdf.string() + "' > '" + out.string() + "' 2>/dev/null";
    if (std::system(cmd.c_str()) != 0) return -1;
    const std::string info = read(out);
    const std::size_t at = info.find("Pages:");
    return at == std::string::npos ? -1 : std::atoi(info.c_str() + at + 6);
}

}  // namespace

TEST_CASE("cli: generate --pdf --combined writes every PDF, the answer table and the sheets for printing, in one build folder") {
    const fs::path d = scratch("pdf-combined");
    write(d / "spec.yaml",
          "title: Two exercises\nseed: 3\nvariants: 3\nexercises:\n"
          "  - {id: a, family: complex.mul}\n"
          "  - {id: t, family: rotation.triangle, points: 4}\n");
    const Run r = run("generate '" + (d / "spec.yaml").string() + "' --out '" + (d / "out").string() + "' --pdf --combined");
    REQUIRE_MESSAGE(r.status == 0, r.err);
    CHECK(r.out.find("built 8 of 8 PDFs") != std::string::npos);  // 3 sheets, 3 solutions, answers, sheets
    CHECK(r.err.find("warning") == std::string::npos);
    for (const char* f : {"sheet-01.pdf", "solutions-03.pdf", "answers.tex", "answers.pdf", "sheets.pdf",
                          "build/preamble-early.fmt", "build/sheet-01.aux"})
        CHECK_MESSAGE(fs::exists(d / "out" / f), f);
    // the format made while the sheet was solved is the one its files use: no second one
    CHECK_FALSE(fs::exists(d / "out" / "build" / "preamble-1.fmt"));
    CHECK_FALSE(fs::exists(d / "out" / "sheet-01.log"));  // logs of built files stay in the build folder
    // each sheet padded to an even count: its students' sheets start on a sheet of paper of their own
    int expected = 0;
    for (const char* s : {"sheet-01.pdf", "sheet-02.pdf", "sheet-03.pdf"}) {
        const int n = pdf_pages(d / "out" / s);
        REQUIRE(n > 0);
        expected += n + n % 2;
    }
    CHECK(pdf_pages(d / "out" / "sheets.pdf") == expected);
    CHECK(pdf_pages(d / "out" / "answers.pdf") == 1);
    const std::string answers = read(d / "out" / "answers.tex");
    CHECK(answers.find("\\textbf{Variant 3}") != std::string::npos);
    CHECK(answers.find("(d)~\\(\\text{area}\\)") != std::string::npos);

    // again into the same folder: the build folder is replaced, the PDFs with it
    const Run again = run("generate '" + (d / "spec.yaml").string() + "' --out '" + (d / "out").string() + "' --pdf");
    REQUIRE_MESSAGE(again.status == 0, again.err);
    CHECK(again.out.find("built 7 of 7 PDFs") != std::string::npos);
    CHECK(fs::exists(d / "out" / "build" / "preamble-early.fmt"));
}

TEST_CASE("cli: generate --combined without --pdf is a usage error, and nothing is written") {
    const fs::path d = scratch("combined-alone");
    write(d / "spec.yaml", "title: T\nseed: 3\nexercises:\n  - {id: a, family: complex.mul}\n");
    const Run r = run("generate '" + (d / "spec.yaml").string() + "' --out '" + (d / "out").string() + "' --combined");
    CHECK(r.status == 2);
    CHECK(r.err.find("--pdf") != std::string::npos);
    CHECK_FALSE(fs::exists(d / "out"));
}
