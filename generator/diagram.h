// Diagrams laid out from a solution's figure (Argand diagrams, 3-D rotation pictures): one
// layout, printed as TikZ for the sheets and as SVG for the web page.
#pragma once

#include "families/solution.h"
#include "generator/drawing.h"
#include "generator/view.h"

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
/// `sheet_view`: the one view of the file's 3-D pictures (sheet_view_of), taken where it
/// serves this picture; else the picture's own best view.
std::string diagram_latex(const Solution& s, DiagramMode mode, const std::optional<View>& sheet_view = std::nullopt);

/// The one view from which the 3-D pictures of these solutions (in this mode) are seen,
/// so that one file does not turn its point of view from diagram to diagram (View::shared_by);
/// nullopt when fewer than two pictures would share one.
std::optional<View> sheet_view_of(const std::vector<const Solution*>& solutions, DiagramMode mode);

/// diagram_drawing as a standalone SVG element (generator/svg_printer.h), or "".
std::string diagram_svg(const Solution& s, DiagramMode mode);

/// Where the drawing puts the labels, points and faces of the same picture (empty when it
/// draws none), for checking its layout.
PictureLayout diagram_layout(const Solution& s, DiagramMode mode);

}  // namespace hamilton
