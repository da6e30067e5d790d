// The decimal rule of the third edition ("Decimals: one literal, one tolerance"): a decimal
// literal bounds only the components it produces, by half a unit of its own last digit, as
// that literal moves them; a component no literal moves is judged exactly. Every bound is
// decided in exact or high-precision arithmetic on the literal, never in doubles.
#pragma once

#include "algebra/exact_zero.h"

#include <ginac/ex.h>
#include <ginac/numeric.h>

#include <optional>
#include <vector>

namespace hamilton {

/// How one decimal literal moves one component: moved by `delta`, the literal moved the
/// component by `shift` (exact). `known` is false where the answer could not be read with
/// the literal moved: its influence is unknown, and the component gets no tolerance at all.
struct LiteralShift {
    bool known = false;
    GiNaC::ex shift;
    GiNaC::numeric delta;
    GiNaC::numeric half_unit;
    int significant = 0;
};

/// The half-width a component may lie from the key: the least |shift/delta|·half_unit over
/// the literals that move it (so a coarse literal never widens what a finer one states), and
/// the significant figures of the literal that sets it.
struct ComponentTolerance {
    GiNaC::ex width;       ///< exact and ≥ 0; 0 when some literal's influence is unknown
    int significant = 0;
};

/// nullopt when no literal moves the component (a shift proven zero, as for 0*1.00e5):
/// the component is then judged exactly.
std::optional<ComponentTolerance> component_tolerance(const std::vector<LiteralShift>& shifts);

/// |a − b| ≤ width, decided: yes, no, or unknown when a − b lies within the evaluation's
/// error of ±width and is not proven to be exactly ±width. With `angle`, the distance of
/// a − b from the nearest multiple of 2π.
Truth within(const GiNaC::ex& a, const GiNaC::ex& b, const GiNaC::ex& width, bool angle);

/// A literal too coarse to state the key's size: its width reaches |key| (1.00e400 for ½).
Truth too_coarse(const GiNaC::ex& key, const GiNaC::ex& width);

}  // namespace hamilton
