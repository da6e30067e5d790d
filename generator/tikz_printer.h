// The TikZ printer of a Drawing: the tikzpicture a sheet's diagram is set with.
#pragma once

#include "generator/drawing.h"

#include <string>

namespace hamilton {

/// A self-contained `tikzpicture` (needs \usepackage{tikz}) of the drawing, "" for an empty
/// one. Coordinates in cm with three decimals; points at the origin of an Argand diagram
/// (its vectors, circles, arcs and the 0) are written relative to (0,0).
std::string tikz_picture(const Drawing& d);

}  // namespace hamilton
