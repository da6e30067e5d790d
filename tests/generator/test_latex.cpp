// The LaTeX printer and the diagrams: golden files, line breaking, prose typesetting.
//
// Golden files live in tests/generator/golden/. After an intended change of the output,
// regenerate them with:  HAMILTON_UPDATE_GOLDEN=1 ./test_generator -tc='latex: golden*'
// and review the diff before committing.
#include "generator/diagram.h"
#include "families/family.h"
#include "families/random.h"
#include "generator/latex_printer.h"

#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace hamilton;
namespace fs = std::filesystem;

namespace {

Solution solve(const std::string& family, const Params& ps) {
    const Family* f = find_family(family);
    REQUIRE(f != nullptr);
    return f->solve(ps);
}

void check_golden(const std::string& name, const std::string& actual) {
    const fs::path p = fs::path(HAMILTON_SOURCE_DIR) / "tests" / "generator" / "golden" / name;
    if (std::getenv("HAMILTON_UPDATE_GOLDEN")) {
        fs::create_directories(p.parent_path());
        std::ofstream(p, std::ios::binary) << actual;
        MESSAGE("updated " << p.string());
        return;
    }
    std::ifstream in(p, std::ios::binary);
    REQUIRE_MESSAGE(in.good(), "missing golden file " << p.string() << " (HAMILTON_UPDATE_GOLDEN=1 writes it)");
    std::stringstream s;
    s << in.rdbuf();
    CHECK_MESSAGE(s.str() == actual, "output differs from " << p.string() << "; actual:\n" << actual);
}

int count(const std::string& s, const std::string& what) {
    int n = 0;
    for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
    return n;
}

}  // namespace

TEST_CASE("latex: golden worked solution of the notes' product (2+3i+k)(4+2i+3j)") {
    check_golden("product.tex", render_latex(solve("quaternion.product", {{"p", "2+3i+k"}, {"q", "4+2i+3j"}})));
}

TEST_CASE("latex: golden diagram of the notes' rotation of (1,2,3) about (1,1,1) by 120 degrees") {
    const Solution s = solve("rotation.point", {{"point", "(1,2,3)"}, {"axis", "(1,1,1)"}, {"angle", "120deg"}});
    check_golden("rotation_point_diagram.tex", diagram_latex(s, DiagramMode::solution));
}

TEST_CASE("latex: golden Argand diagram of the polar form of 3+3i") {
    check_golden("polar_diagram.tex", diagram_latex(solve("complex.polar", {{"z", "3+3i"}}), DiagramMode::solution));
}

TEST_CASE("latex: a worked solution has run-in titles, aligned lines and a framed answer") {
    const std::string l = render_latex(solve("quaternion.inverse", {{"q", "2-3i+j+4k"}}));
    CHECK(l.find("\\textbf{") != std::string::npos);
    CHECK(count(l, "\\begin{align*}") == count(l, "\\end{align*}"));
    CHECK(l.find("&=") != std::string::npos);
    CHECK(l.find("\\fbox{") != std::string::npos);
    CHECK(l.find('?') == std::string::npos);  // no Unicode lost on the way
}

TEST_CASE("latex: a part-exercise lists every part's answer") {
    const std::string a = render_answer_latex(solve(
        "rotation.triangle",
        {{"a", "(1,-1,0)"}, {"b", "(2,1,-1)"}, {"c", "(-1,1,2)"}, {"axis", "(0,0,1)"}, {"angle", "60deg"}}));
    CHECK(a.find("A' = ") != std::string::npos);
    CHECK(a.find("C' = ") != std::string::npos);
    CHECK(a.find("\\text{area} = 3\\sqrt{2}") != std::string::npos);
}

TEST_CASE("latex: a long display line is broken across align rows at + and inside \\left( \\right)") {
    MathLine line;
    line.lhs = Formula::same("q r q^{-1}");
    std::string rhs = "\\left(";
    for (int k = 0; k < 12; ++k) rhs += (k ? " + " : "") + std::string("\\frac{1+\\sqrt{3}}{2}i");
    rhs += "\\right) \\cdot \\left(\\frac{1}{2} - \\frac{1}{2}k\\right)";
    line.rhs = Formula::same(rhs);
    const LatexLayout layout;
    const auto rows = align_rows(line, latex_width(line.lhs.latex), layout);
    REQUIRE(rows.size() >= 2);
    CHECK(rows[0].rfind("q r q^{-1} &= ", 0) == 0);
    for (std::size_t k = 0; k < rows.size(); ++k) {
        CHECK(count(rows[k], "\\left") == count(rows[k], "\\right"));
        if (k) CHECK(rows[k].rfind("&\\quad ", 0) == 0);
        CHECK(latex_width(rows[k]) <= layout.line_units);
    }
    // a short line stays one row, exactly as given
    MathLine shortl{Formula::same("p q"), Formula::same("2 + 13i + 8j + 13k")};
    CHECK(align_rows(shortl, 2, layout) == std::vector<std::string>{"p q &= 2 + 13i + 8j + 13k"});
}

TEST_CASE("latex: a rotation matrix keeps its three rows (regression: 2(xz / -wy) split across align rows)") {
    const Solution s = solve("rotation.matrix", {{"axis", "(1,2,2)"}, {"angle", "120deg"}});
    const LatexLayout layout;
    int matrices = 0;
    for (const Step& step : s.steps) {
        for (const MathLine& l : step.lines) {
            if (l.rhs.latex.find("\\begin{pmatrix}") == std::string::npos) continue;
            ++matrices;
            const auto rows = align_rows(l, latex_width(l.lhs.latex), layout);
            REQUIRE(rows.size() == 1);
            const std::string& row = rows[0];
            const std::size_t begin = row.find("\\begin{pmatrix}");
            const std::size_t end = row.find("\\end{pmatrix}");
            REQUIRE(end != std::string::npos);
            CHECK(count(row.substr(begin, end - begin), "\\\\") == 2);  // three matrix rows
        }
    }
    CHECK(matrices == 2);  // the formula for R, then R itself
}

TEST_CASE("latex: a long line breaks at top-level signs, never inside a bracket that fits a row") {
    MathLine line;
    line.lhs = Formula::same("x");
    std::string rhs;
    for (int k = 0; k < 8; ++k) rhs += (k ? " + " : "") + std::string("2(xz - wy)\\left(\\frac{1}{3} - \\frac{\\sqrt{3}}{2}j\\right)");
    line.rhs = Formula::same(rhs);
    const LatexLayout layout;
    const auto rows = align_rows(line, 1, layout);
    REQUIRE(rows.size() >= 2);
    for (std::size_t k = 0; k < rows.size(); ++k) {
        CHECK(count(rows[k], "(") - count(rows[k], "\\left(") == count(rows[k], ")") - count(rows[k], "\\right)"));
        CHECK(count(rows[k], "\\left(") == count(rows[k], "\\right)"));
        CHECK(rows[k].find("\\right.") == std::string::npos);
        if (k) CHECK(rows[k].rfind("&\\quad + 2 ( x z - w y )", 0) == 0);  // each row starts at a top-level +
    }
}

TEST_CASE("latex: the width of a matrix is its widest cells side by side, not all its cells") {
    const std::string m = "\\begin{pmatrix} 1 & 2 \\\\ 3 & 4 \\end{pmatrix}";
    CHECK(latex_width(m) == doctest::Approx(6));  // two digits, one gap of 2, the delimiters 2
}

TEST_CASE("latex: prose keeps its Unicode mathematics and escapes TeX's specials") {
    CHECK(prose_latex("Use i² = −1") == "Use i\\textsuperscript{2} = \\(-\\)1");
    CHECK(prose_latex("q̄ and q⁻¹") == "\\(\\bar{q}\\) and q\\textsuperscript{\\(-\\)1}");
    CHECK(prose_latex("θ/2, π") == "\\(\\theta\\)/2, \\(\\pi\\)");
    CHECK(prose_latex("100% & $x_1$ #{}") == "100\\% \\& \\$x\\_1\\$ \\#\\{\\}");
    CHECK(prose_latex("Institiúid") == "Institiúid");
    CHECK(prose_latex("\\input{x}").find("\\input") == std::string::npos);
}

TEST_CASE("latex: diagrams exist for the complex and rotation families, and hide the answer on problem sheets") {
    const Solution s = solve("complex.rotate", {{"z", "1+i"}, {"angle", "90deg"}});
    const std::string sol = diagram_latex(s, DiagramMode::solution);
    const std::string prob = diagram_latex(s, DiagramMode::problem);
    CHECK(sol.rfind("\\begin{tikzpicture}", 0) == 0);
    CHECK(sol.find("z'") != std::string::npos);
    CHECK(prob.find("z'") == std::string::npos);
    CHECK(prob.find("90^\\circ") != std::string::npos);
    CHECK(diagram_latex(solve("quaternion.modulus", {{"q", "1+i"}}), DiagramMode::solution).empty());
    // every complex and rotation family declares a figure, and each declared one draws
    Rng rng(7);
    for (const Family* f : all_families()) {
        CHECK_MESSAGE(has_diagram(*f) == (f->name().rfind("complex.", 0) == 0 || f->name().rfind("rotation.", 0) == 0),
                      f->name());
        if (has_diagram(*f))
            CHECK_MESSAGE(diagram_latex(f->solve(f->draw(rng)), DiagramMode::solution).rfind("\\begin{tikzpicture}", 0) == 0,
                          f->name());
    }
}

TEST_CASE("latex: the answer box sets its fractions at display size (regression: script-size fractions in the frame)") {
    const std::string a = render_answer_latex(solve("quaternion.inverse", {{"q", "2-3i+j+4k"}}));
    CHECK(a.find("\\textbf{Answer:} \\(\\displaystyle \\frac{1}{15}") != std::string::npos);
}

TEST_CASE("latex: a product of two long brackets breaks between its factors (regression: a 92pt overfull q2 q1 line)") {
    MathLine line;
    line.lhs = Formula::same("q_2 q_1");
    const std::string factor = "\\left(\\frac{\\sqrt{6} - \\sqrt{2}}{4} - \\frac{3\\sqrt{2} + \\sqrt{6}}{12} i + \\frac{3\\sqrt{2} + "
                               "\\sqrt{6}}{12} j + \\frac{3\\sqrt{2} + \\sqrt{6}}{12} k\\right)";
    line.rhs = Formula::same(factor + factor);
    const LatexLayout layout;
    const auto rows = align_rows(line, 3, layout);
    REQUIRE(rows.size() == 2);
    CHECK(rows[0].find("\\right)") == rows[0].rfind("\\right)"));  // one whole factor a row
    CHECK(rows[1].find("\\left(") != std::string::npos);
    CHECK(count(rows[1], "\\left(") == count(rows[1], "\\right)"));
}

TEST_CASE("latex: a point too wide for its line is a column of display-size entries (regression: a 70pt overfull rotated point)") {
    CHECK(column_if_wider("(1, 2, 3)", 70) == "(1, 2, 3)");
    CHECK(column_if_wider("(1, 2, 3)", 1) ==
          "\\begin{pmatrix} \\displaystyle 1 \\\\[12pt] \\displaystyle 2 \\\\[12pt] \\displaystyle 3 \\end{pmatrix}");
    // commas inside an entry's own brackets or braces are not the tuple's
    CHECK(column_if_wider("(f(x, y), \\frac{1}{2}, \\{a, b\\})", 1) ==
          "\\begin{pmatrix} \\displaystyle f(x, y) \\\\[12pt] \\displaystyle \\frac{1}{2} \\\\[12pt] \\displaystyle \\{a, b\\} \\end{pmatrix}");
    CHECK(column_if_wider("(a + b)(c, d)", 1) == "(a + b)(c, d)");  // two brackets, not one tuple
    CHECK(column_if_wider("(a + b)", 1) == "(a + b)");              // a bracket without commas
    CHECK(column_if_wider("x + (a, b)", 1) == "x + (a, b)");
    // a matrix's own fractions at display size where it fits; those inside a cos stay small
    const std::string m = "\\begin{pmatrix} \\frac{1}{2} & 0 \\\\ 0 & \\cos\\left(\\frac{\\pi}{7}\\right) \\end{pmatrix}";
    CHECK(display_matrix_if_fits(m, 70) ==
          "\\begin{pmatrix} \\dfrac{1}{2} & 0 \\\\[8pt] 0 & \\cos\\left(\\frac{\\pi}{7}\\right) \\end{pmatrix}");
    CHECK(display_matrix_if_fits(m, 1) == m);
    CHECK(display_matrix_if_fits("\\frac{1}{2}", 70) == "\\frac{1}{2}");
    // brackets grown round fractions are the tuple's own
    CHECK(column_if_wider("\\left(\\frac{1}{2}, 3\\right)", 1) ==
          "\\begin{pmatrix} \\displaystyle \\frac{1}{2} \\\\[12pt] \\displaystyle 3 \\end{pmatrix}");
    CHECK(column_if_wider("\\left(\\frac{1}{2}, 3\\right)", 500) == "\\left(\\frac{1}{2}, 3\\right)");

    // the notes' kind of exercise at an angle off the table: each coordinate a long fraction
    const Solution s = solve("rotation.point", {{"point", "(7,-3,11)"}, {"axis", "(2,-3,6)"}, {"angle", "35deg"}});
    const std::string steps = render_steps_latex(s);
    CHECK(steps.find("r' &= \\begin{pmatrix} \\displaystyle \\frac{178 + 165\\cos") != std::string::npos);
    const std::string answer = render_answer_latex(s);
    CHECK(answer.find("\\textbf{Answer:} \\(\\displaystyle \\begin{pmatrix}") != std::string::npos);
    // a short one stays a row
    const Solution notes = solve("rotation.point", {{"point", "(1,2,3)"}, {"axis", "(1,1,1)"}, {"angle", "120deg"}});
    CHECK(render_answer_latex(notes).find("\\(\\displaystyle (3, 1, 2)\\)") != std::string::npos);
}

TEST_CASE("latex: the problem diagram of the roots shows z, at its own scale (regression: empty axes sized to the roots)") {
    const Solution s = solve("complex.roots", {{"z", "-16"}, {"n", "5"}});
    const std::string prob = diagram_latex(s, DiagramMode::problem);
    CHECK(prob.find("{\\(z\\)}") != std::string::npos);
    CHECK(prob.find("{$-15$}") != std::string::npos);  // a tick beside z = -16
    CHECK(prob.find("w_{") == std::string::npos);
    const std::string sol = diagram_latex(s, DiagramMode::solution);
    CHECK(sol.find("w_{4}") != std::string::npos);
}
