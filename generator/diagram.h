// TikZ diagrams drawn from an exercise's exact data: Argand diagrams and 3-D rotation pictures.
#pragma once

#include "families/solution.h"
#include "generator/canvas.h"

#include <string>
#include <string_view>

namespace hamilton {

/// On a problem sheet a diagram shows only the data of the question; in the solutions
/// it also shows the answer (the rotated point, the argument θ, …).
enum class DiagramMode { problem, solution };

class Family;

/// True if the family declares a diagram (families/figure.h).
bool has_diagram(const Family& family);

/// A self-contained `tikzpicture` (needs \usepackage{tikz}) for the solution, drawn from the
/// family's declared Figure, or "" when the family has none or its data cannot be read.
/// Coordinates come from approx() of the exact values; no label overlaps another or covers
/// a point while there is room; black and white only.
std::string diagram_latex(const Solution& s, DiagramMode mode);

/// Where diagram_latex puts the labels, points and faces of the same picture (empty when it
/// draws none), for checking its layout.
PictureLayout diagram_layout(const Solution& s, DiagramMode mode);

}  // namespace hamilton
