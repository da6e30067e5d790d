// PDFs: what a pdflatex log reports (overfull lines, warnings, reruns), and sheets of every
// family in many variants that build with nothing into the margin and no LaTeX warning.
#include "families/family.h"
#include "families/steps.h"
#include "generator/pdf.h"
#include "generator/sheet.h"
#include "generator/spec.h"

#include "tests/binary_runner.h"

#include <doctest/doctest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

using namespace hamilton;
namespace fs = std::filesystem;

namespace {

/// Writes every file of the sheet with the built-in templates into `dir`; the .tex names.
std::vector<std::string> write_sheet_files(const Sheet& s, const fs::path& dir) {
    std::vector<std::string> tex;
    for (const OutputFile& f : sheet_files(s, Templates::load(fs::path(HAMILTON_SOURCE_DIR) / "templates"))) {
        hamilton::test::spit(dir / f.name, f.content);
        if (f.name.size() > 4 && f.name.compare(f.name.size() - 4, 4, ".tex") == 0) tex.push_back(f.name);
    }
    return tex;
}

/// Each file that failed and each warning, as a failed check naming the file.
void check_no_failure_nor_warning(const PdfReport& report, const fs::path& dir) {
    for (const PdfFailure& f : report.failures) FAIL_CHECK((dir / f.file).string() << ": " << f.error);
    for (const PdfWarning& w : report.warnings) FAIL_CHECK((dir / w.file).string() << ": " << w.message);
}

}  // namespace

TEST_CASE("pdf: every overfull line over 1pt, underfull box and LaTeX warning is named with its exercise and line") {
    const std::string tex = "\\begin{document}\n\\exerciseheading{1}{1 mark}\nx\n\\exerciseheading{2}{2 marks}\ny\nz\n";
    const std::string log =
        "Overfull \\hbox (81.2pt too wide) in paragraph at lines 5--6\n"
        "Overfull \\hbox (0.9pt too wide) in paragraph at lines 3--3\n"
        "Overfull \\hbox (1.54999pt too wide) detected at line 3\n"
        "Overfull \\vbox (12.0pt too high) has occurred while \\output is active\n"
        "LaTeX Warning: Reference `LastPage' on page 1 undefined on input line 5.\n"
        "LaTeX Font Warning: Font shape `T1/ppl/m/scit' undefined\n"
        "(Font)              using `T1/ppl/m/sc' instead on input line 3.\n"
        "Package needspace Warning: something odd.\n"
        "Underfull \\hbox (badness 10000) in paragraph at lines 3--3\n";
    CHECK(log_warnings(log, tex) ==
          std::vector<std::string>{"exercise 2: a line 81.2pt too wide (line 5)",
                                   "exercise 1: a line 1.5pt too wide (line 3)",
                                   "a page 12.0pt too high",
                                   "exercise 2: LaTeX Warning: Reference `LastPage' on page 1 undefined (line 5)",
                                   "exercise 1: LaTeX Font Warning: Font shape `T1/ppl/m/scit' undefined using `T1/ppl/m/sc' instead (line 3)",
                                   "Package needspace Warning: something odd.",
                                   "exercise 1: a line underfull (badness 10000) (line 3)"});
    CHECK(overfull_lines(log, tex) ==
          std::vector<std::string>{"exercise 2: a line 81.2pt too wide (line 5)", "exercise 1: a line 1.5pt too wide (line 3)"});
}

TEST_CASE("pdf: a log asks for another pass when a label or a table changed, not otherwise") {
    CHECK(log_asks_rerun("LaTeX Warning: Label(s) may have changed. Rerun to get cross-references right.\n"));
    CHECK(log_asks_rerun("Package longtable Warning: Table widths have changed. Rerun LaTeX.\n"));
    CHECK(log_asks_rerun("Package rerunfilecheck Warning: File `x.out' has changed.\n(rerunfilecheck)                Rerun to get outlines right\n"));
    CHECK_FALSE(log_asks_rerun("Output written on sheet-01.pdf (17 pages, 118686 bytes).\n"));
    CHECK_FALSE(log_asks_rerun("[]\\T1/ppl/m/n/10.95 Rerun the experiment\n"));
}

TEST_CASE("pdf: sheets, solutions and the answer table of every family, 8 variants, with nothing into the margin and no warning") {
    // scripts/setup.sh installs TeX Live: a missing pdflatex is a broken set-up, not a skip
    REQUIRE_MESSAGE(!find_pdflatex().empty(), "pdflatex is not on PATH: run scripts/setup.sh");
    // every family drawn with its diagram on the sheet too, and asked in steps where it has a chain
    std::string text = "title: Every family\ncourse: Quaternions\nseed: 4711\nvariants: 8\nexercises:\n";
    int k = 0;
    for (const Family* f : all_families()) {
        text += "  - {id: e" + std::to_string(k++) + ", family: " + std::string(f->name()) + ", diagram: true}\n";
        if (!f->steps().empty())
            text += "  - {id: e" + std::to_string(k++) + ", family: " + std::string(f->name()) + ", ask: steps, points: 4}\n";
    }
    const Sheet s = build_sheet(parse_spec(text, "every.yaml"));
    const fs::path d = hamilton::test::scratch("pdf", "every-family");
    const std::vector<std::string> tex = write_sheet_files(s, d);
    REQUIRE(tex.size() == 17);  // 8 sheets, 8 solutions, the answer table
    const PdfReport report = build_pdfs(d, tex);
    check_no_failure_nor_warning(report, d);
    CHECK(report.built.size() == 17);
    CHECK(report.formats == 1);  // the sheets and the solutions share their preamble
    for (const PdfBuilt& b : report.details) {
        CHECK_MESSAGE(b.pages > 0, b.pdf);
        // "Page k of N" in the foot needs no second pass (the pages are held), nor does longtable
        CHECK_MESSAGE(b.passes == 1, b.pdf << " took " << b.passes << " passes");
    }
}

TEST_CASE("pdf: 'Page k of N' in the foot takes one pass; the last page referred to in the body takes a second (regression: it kept the question marks of an unknown reference)") {
    REQUIRE_MESSAGE(!find_pdflatex().empty(), "pdflatex is not on PATH: run scripts/setup.sh");
    const fs::path d = hamilton::test::scratch("pdf", "lastpage");
    const std::string preamble =
        "\\documentclass{article}\n\\usepackage{fancyhdr}\n\\usepackage{lastpage}\n\\csname endofdump\\endcsname\n"
        "\\pagestyle{fancy}\\fancyhf{}\\fancyfoot[C]{Page \\thepage\\ of \\pageref{LastPage}}\n\\begin{document}\n";
    const std::string pages = "A\\newpage B\\newpage C\n\\end{document}\n";
    hamilton::test::spit(d / "foot-1.tex", preamble + pages);
    hamilton::test::spit(d / "foot-2.tex", preamble + pages);
    hamilton::test::spit(d / "body.tex", preamble + "This has \\pageref{LastPage} pages.\\newpage " + pages);
    const PdfReport report = build_pdfs(d, {"foot-1.tex", "foot-2.tex", "body.tex"});
    REQUIRE(report.failures.empty());
    for (const PdfWarning& w : report.warnings) FAIL_CHECK(w.file << ": " << w.message);
    REQUIRE(report.details.size() == 3);
    CHECK(report.formats == 1);  // body.tex's preamble is the same up to the marker
    CHECK(report.details[0].passes == 1);
    CHECK(report.details[1].passes == 1);
    CHECK(report.details[2].passes == 2);
    CHECK(report.details[0].pages == 3);
    CHECK(report.details[2].pages == 4);
    // the second pass read the label the first wrote
    CHECK(hamilton::test::slurp(d / "build" / "body.aux").find("\\newlabel{LastPage}{{}{4}}") != std::string::npos);
}

TEST_CASE("pdf: a document of 140 pages and 100 tables builds, its pages held to the end (issue 24: the answers of a class of 300, \"Output loop---100 consecutive dead cycles\")") {
    REQUIRE_MESSAGE(!find_pdflatex().empty(), "pdflatex is not on PATH: run scripts/setup.sh");
    const fs::path d = hamilton::test::scratch("pdf", "long");
    std::string tex =
        "\\documentclass{article}\n\\usepackage{longtable}\n\\usepackage{fancyhdr}\n\\usepackage{lastpage}\n"
        "\\csname endofdump\\endcsname\n\\pagestyle{fancy}\\fancyhf{}\\fancyfoot[C]{Page \\thepage\\ of \\pageref{LastPage}}\n"
        "\\begin{document}\n";
    for (int k = 0; k < 100; ++k) tex += "\\begin{longtable}{ll}a & b\\\\\n\\end{longtable}\n";
    for (int k = 0; k < 140; ++k) tex += "Page " + std::to_string(k) + ".\\newpage\n";
    tex += "\\end{document}\n";
    hamilton::test::spit(d / "long.tex", tex);
    const PdfReport report = build_pdfs(d, {"long.tex"});
    for (const PdfFailure& f : report.failures) FAIL_CHECK(f.file << ": " << f.error);
    REQUIRE(report.details.size() == 1);
    CHECK(report.details[0].pages > 140);  // the tables take a few pages before the 140
    CHECK(report.details[0].passes == 1);  // still "Page k of N" in one pass
}

TEST_CASE("pdf: a template's preamble is known before the sheet is solved when its lines up to the marker hold no tag but comments") {
    CHECK(template_preamble("<<! a template comment >>\n% variant <<variant>>\n\\documentclass{article}\n"
                            "\\csname endofdump\\endcsname\n\\title{<<title>>}\n") ==
          "% variant \n\\documentclass{article}\n\\csname endofdump\\endcsname\n");
    CHECK(template_preamble("\\documentclass{article}\n\\begin{document}\n").empty());   // no marker
    CHECK(template_preamble("<<#a>>\n\\csname endofdump\\endcsname\n<</a>>\n").empty());  // a section cut in two
}

TEST_CASE("pdf: a format made before the files is taken by the files whose preamble it is, and only by them") {
    REQUIRE_MESSAGE(!find_pdflatex().empty(), "pdflatex is not on PATH: run scripts/setup.sh");
    const fs::path d = hamilton::test::scratch("pdf", "early");
    const std::string preamble = "% made from a template\n\\documentclass{article}\n\\usepackage{amsmath}\n\\csname endofdump\\endcsname\n";
    const std::string other = "\\documentclass{article}\n\\usepackage{amssymb}\n\\csname endofdump\\endcsname\n";
    const std::string body = "\\begin{document}\n\\(x^2\\)\n\\end{document}\n";
    for (const char* f : {"a-1.tex", "a-2.tex"}) hamilton::test::spit(d / f, "% file " + std::string(f) + "\n" + preamble + body);
    for (const char* f : {"b-1.tex", "b-2.tex"}) hamilton::test::spit(d / f, other + body);
    EarlyFormat early(d / kBuildFolder, preamble);
    PdfOptions opts;
    opts.early = &early;
    const PdfReport r = build_pdfs(d, {"a-1.tex", "a-2.tex", "b-1.tex", "b-2.tex"}, opts);
    CHECK(r.failures.empty());
    CHECK(r.built.size() == 4);
    CHECK(r.formats == 2);
    CHECK(fs::exists(d / kBuildFolder / "preamble-early.fmt"));
    // the a files were compiled with it (their logs name the format), the b files with one of their own
    CHECK(hamilton::test::slurp(d / kBuildFolder / "a-2.log").find("preamble-early") != std::string::npos);
    CHECK(hamilton::test::slurp(d / kBuildFolder / "b-1.log").find("preamble-early") == std::string::npos);
    CHECK(hamilton::test::slurp(d / kBuildFolder / "b-1.log").find("format=preamble-") != std::string::npos);
}

TEST_CASE("pdf: awkward fixed cases (angles off the table, long coordinates, a far-off z) build with nothing into the margin") {
    REQUIRE_MESSAGE(!find_pdflatex().empty(), "pdflatex is not on PATH: run scripts/setup.sh");
    const std::string text = R"YAML(title: Awkward cases
seed: 99
variants: 1
exercises:
  - {id: a1, family: complex.polar, params: {z: "-7-24i"}, diagram: true}
  - {id: a2, family: complex.rotate, params: {z: "3-4i", angle: "72deg"}, diagram: true}
  - {id: a4, family: complex.power, params: {z: "-1+sqrt(3)i", n: "-7"}, diagram: true}
  - {id: a5, family: complex.roots, params: {z: "-16", n: "5"}, diagram: true}
  - {id: a6, family: complex.roots, params: {z: "1+i", n: "7"}}
  - {id: a8, family: quaternion.inverse, params: {q: "7-11i+13j-17k"}}
  - {id: a9, family: quaternion.sandwich, params: {p: "12-7i+5j-9k", q: "-8+3i-11j+6k"}}
  - {id: b1, family: rotation.point, params: {point: "(7,-3,11)", axis: "(2,-3,6)", angle: "35deg"}, diagram: true}
  - {id: b2, family: rotation.triangle, params: {a: "(1,0,0)", b: "(0,1,0)", c: "(0,0,1)", axis: "(1,1,1)", angle: "10deg"}, diagram: true, ask: steps, points: 4}
  - {id: b3, family: rotation.matrix, params: {axis: "(3,-5,7)", angle: "50deg"}}
  - {id: b4, family: rotation.compose, params: {axis1: "(1,2,2)", angle1: "20deg", axis2: "(0,3,4)", angle2: "130deg"}}
  - {id: b6, family: rotation.euler, params: {yaw: "25deg", pitch: "-40deg", roll: "105deg"}}
)YAML";
    const Sheet s = build_sheet(parse_spec(text, "awkward.yaml"));
    const fs::path d = hamilton::test::scratch("pdf", "awkward");
    const std::vector<std::string> tex = write_sheet_files(s, d);
    const PdfReport report = build_pdfs(d, tex);
    check_no_failure_nor_warning(report, d);
    CHECK(report.built.size() == 3);
}
