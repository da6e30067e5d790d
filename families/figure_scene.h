// The geometry of a family's figure, computed as its solution is (families/scene.h).
#pragma once

#include "families/figure.h"
#include "families/scene.h"
#include "families/solution.h"

namespace hamilton {

class ParamSet;

/// What `fig` shows for this solution, on the problem sheet and in the solutions: read from
/// the exact parameters and answers, as doubles and LaTeX labels. Throws what reading a
/// parameter throws (ParamError); an empty Scene where a mode has nothing to show.
SolutionFigure figure_of(const Figure& fig, const ParamSet& ps, const Solution& s);

}  // namespace hamilton
