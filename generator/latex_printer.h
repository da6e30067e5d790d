// The worked solution as LaTeX: steps with run-in titles, aligned display lines, a framed answer.
#pragma once

#include "families/solution.h"

#include <string>
#include <vector>

namespace hamilton {

/// How wide a display line may be, in units of one digit's width (0.5em); lines wider
/// than this are broken across align rows at + − · (inside \left…\right too).
/// A tuple "(a, b, c)" wider than `room` units (latex_width) as a column vector
/// (pmatrix), which a line breaker cannot shorten otherwise; anything else as it is.
std::string column_if_wider(const std::string& math, double room);

/// A matrix (pmatrix) whose entries hold fractions with them at display size (\dfrac, and
/// 8pt more between its rows) when it still fits in `room` units; anything else as it is.
/// Only an entry's own fractions grow, not those inside its \left…\right (cos(5π/18)).
std::string display_matrix_if_fits(const std::string& math, double room);

struct LatexLayout {
    double line_units = 70;
};

/// The whole worked solution as a LaTeX fragment (needs amsmath): the statement, every
/// step (bold run-in title, the note, its lines in an align* with "&=" under each
/// other), and the answer in a framed line. Used by `solve --latex` and solutions sheets.
std::string render_latex(const Solution& s, const LatexLayout& layout = {});

/// The statement alone, as a paragraph of LaTeX.
std::string render_statement_latex(const Solution& s);

/// The steps alone (no statement, no answer).
std::string render_steps_latex(const Solution& s, const LatexLayout& layout = {});

/// The answer (or every part's answer) in a framed line that breaks like prose.
std::string render_answer_latex(const Solution& s);

/// How a part is named in a statement, as its family declares it ("the image \(A'\) of \(A\)").
std::string part_label_latex(const PartAnswer& a);
/// The left-hand side for a part's answer, as its family declares it: "A'", "\text{area}" (math mode).
std::string part_symbol_latex(const PartAnswer& a);
/// The same for a part named by its id (\text{id} if the solution has no such part).
std::string part_symbol_latex(const Solution& s, const std::string& part);

/// One display line as align* rows (without the environment): "lhs &= a + b" or,
/// when too wide, "lhs &= a \\ &\quad + b". `lhs_units` is the width reserved left of "&".
std::vector<std::string> align_rows(const MathLine& line, double lhs_units, const LatexLayout& layout);

/// Plain prose (UTF-8) as LaTeX text: specials escaped, and the Unicode of mathematical
/// prose typeset ("i² = −1" → "i\textsuperscript{2} = \(-\)1", "q̄" → "\(\bar{q}\)", θ, π, ⁻¹, ·, √, ₁).
/// Latin-1 letters pass through (T1 + utf8); other characters become "?".
std::string prose_latex(const std::string& text);

/// A Formula's LaTeX for prose: when it is just the escaped text (prose()), the text is
/// typeset again with prose_latex so that its Unicode survives; otherwise its LaTeX as is.
std::string prose_formula_latex(const Formula& f);

/// Estimated width of a LaTeX math string in digit widths (exposed for tests).
double latex_width(const std::string& math);

/// Estimated width, in digit widths, of the widest piece of `math` set as inline maths
/// (fractions in text style, or display style when `math` begins with \displaystyle) that it cannot break (TeX breaks a formula in a paragraph only after a top-level relation or
/// sum sign): the narrowest column that holds it without running into the next.
double widest_unbreakable_width(const std::string& math);

}  // namespace hamilton
