// The SVG printer of a Drawing: the same picture as the TikZ printer's, for a web page.
#pragma once

#include "generator/drawing.h"

#include <string>

namespace hamilton {

/// SVG user units are the Drawing's cm, with y pointing down: the TikZ point (x, y) is the
/// SVG point (x, −y), written with three decimals like the TikZ printer's.
/// A picture is shown at this many CSS pixels per cm (its width and height attributes): its
/// \small labels (0.33 cm) at 20 px, beside the page's 17 px text.
constexpr double kSvgPixelsPerCm = 60;

/// A standalone `<svg>` element of the drawing, "" for an empty one: shapes drawn with
/// presentation attributes only (no style attribute or element, no script, no reference to
/// anything outside it, no id), labels as text in Unicode (unicode_math; scripts as raised
/// or lowered tspans) set in KaTeX_Main where the page has KaTeX's fonts, every string XML-
/// escaped. `role="img"` and an `aria-label` and `<title>` saying what it shows: "Diagram:
/// " + the caption in Unicode, then the labels. The caption itself is not drawn (a page sets
/// it as text beside the picture: svg_caption).
std::string svg_picture(const Drawing& d);

/// The caption of the drawing as Unicode text ("Rotation by 120° about n⃗ = (1, 1, 1)").
std::string svg_caption(const Drawing& d);

}  // namespace hamilton
