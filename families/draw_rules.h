// Limits on a family's random draws, so every variant of an exercise is of the same kind of
// difficulty: a family declares its defaults, a sheet's `draw:` block narrows them per exercise.
#pragma once

#include "families/solution.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hamilton {

class Family;

/// Each rule is either unset (no limit) or set. The rules only ever reject a draw, which is
/// then drawn again; they never make a family draw values it would not draw anyway.
struct DrawRules {
    std::optional<bool> on_axis;          ///< false: no drawn complex parameter on the real or imaginary axis
    std::optional<bool> zero_components;  ///< false: no drawn complex, quaternion or point parameter with a zero component
    std::optional<long> max_denominator;  ///< every rational number in the answers has a denominator ≤ this
    std::optional<long> max_answer_length;///< no answer is longer than this many characters as text
    std::optional<bool> balance;          ///< false: no fair-variants window (generator/fairness.h); default true
    std::optional<std::pair<long, long>> n_range;  ///< `n: [3, 6]`: n drawn per variant from this range
    /// The family's parameters drawn once for the exercise, the same in every variant (n, the
    /// power or the count of roots), unless the sheet gives their range. Only a family sets it.
    std::vector<std::string> same_in_every_variant;

    /// These rules with every rule `over` sets in their place (a sheet's block over the family's defaults).
    DrawRules overridden_by(const DrawRules& over) const;
    bool empty() const;
    /// Whether `name` is drawn once for the whole exercise under these rules.
    bool shares(const std::string& name) const;
    /// As a sheet writes them: "{on_axis: false, max_denominator: 60}"; "{}" when empty.
    std::string describe() const;
};

/// The largest value `max_denominator` and `max_answer_length` accept in a spec.
constexpr long kMaxDrawBound = 1000000;

/// Why an exercise broke a rule ("the answer has the denominator 504, more than 60"), or
/// nullopt when it meets them all. `drawn` are the parameters the family drew (not those the
/// sheet fixed: a lecturer who fixes z = 4 asked for it on the axis).
std::optional<std::string> broken_draw_rule(const DrawRules& rules, const Family& family, const Params& drawn,
                                            const Solution& solution);

/// The largest denominator of a rational number in e, exponents aside (√2/2 has 2, not the ½
/// of the square root); 1 when there is none.
long largest_denominator(const GiNaC::ex& e);
/// The largest denominator among an answer's components (1 when there is none).
long largest_denominator(const PartAnswer& a);
/// How long an answer is: its text, as `hamilton solve` prints it, in characters.
std::size_t characters_of(const PartAnswer& a);

}  // namespace hamilton
