// Diagrams laid out from a solution's figure (Argand diagrams, 3-D rotation pictures): one
// layout, printed as TikZ for the sheets and as SVG for the web page.
#pragma once

#include "families/solution.h"
#include "generator/drawing.h"

#include <string>
#include <string_view>

namespace hamilton {

/// On a problem sheet a diagram shows only the data of the question; in the solutions
/// it also shows the answer (the rotated point, the argument θ, …).
enum class DiagramMode { problem, solution };

/// The laid-out picture of the solution, from the geometry its family's solve put in
/// s.figure (families/scene.h), or an empty Drawing when it has none in this mode. Nothing
/// is read here from parameters or exact values; no label overlaps another or covers a
/// point while there is room; black and white only.
Drawing diagram_drawing(const Solution& s, DiagramMode mode);

/// diagram_drawing as a self-contained `tikzpicture` (needs \usepackage{tikz}), or "".
std::string diagram_latex(const Solution& s, DiagramMode mode);

/// diagram_drawing as a standalone SVG element (generator/svg_printer.h), or "".
std::string diagram_svg(const Solution& s, DiagramMode mode);

/// Where the drawing puts the labels, points and faces of the same picture (empty when it
/// draws none), for checking its layout.
PictureLayout diagram_layout(const Solution& s, DiagramMode mode);

}  // namespace hamilton
