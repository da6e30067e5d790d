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

TEST_CASE("pdf: every overfull line over 1pt and every LaTeX warning is named with its exercise and line") {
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
                                   "Package needspace Warning: something odd."});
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
    std::vector<std::string> tex;
    for (const OutputFile& f : sheet_files(s, Templates::load(fs::path(HAMILTON_SOURCE_DIR) / "templates"))) {
        hamilton::test::spit(d / f.name, f.content);
        if (f.name.size() > 4 && f.name.compare(f.name.size() - 4, 4, ".tex") == 0) tex.push_back(f.name);
    }
    REQUIRE(tex.size() == 17);  // 8 sheets, 8 solutions, the answer table
    const PdfReport report = build_pdfs(d, tex);
    for (const PdfFailure& f : report.failures) FAIL_CHECK((d / f.file).string() << ": " << f.error);
    for (const PdfWarning& w : report.warnings) FAIL_CHECK((d / w.file).string() << ": " << w.message);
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
