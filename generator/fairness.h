// Fair variants: every variant of a drawn exercise is as much work as the exercise's typical draw.
#pragma once

#include "families/solution.h"

#include <optional>
#include <string>
#include <vector>

namespace hamilton {

/// A range of sizes [lo, hi] in which any two keep the balance rule: the largest is at most
/// 3 × the smallest + 12 (characters of answer, or a denominator).
struct Window {
    long lo = 0, hi = 0;
    bool holds(long v) const { return v >= lo && v <= hi; }
};

/// The window around a typical size R: [⌈R/2⌉, 3⌈R/2⌉ + 12], which always holds R.
Window balance_window(long typical);

/// How much an exercise's answers are: their text, all parts together, in characters; and
/// the largest denominator among their numbers (families/draw_rules.h's largest_denominator).
long answer_length(const Solution& s);
long answer_denominator(const Solution& s);

/// What every variant of one drawn exercise keeps to, fixed once for the exercise.
struct Fairness {
    Params shared;                     ///< parameters drawn once (n): the same in every variant
    std::optional<Window> length;      ///< of answer_length
    std::optional<Window> denominator; ///< of answer_denominator

    /// Why `s` is not a fair variant ("the answers are 250 characters together, outside the
    /// 20 to 72 of this exercise's fair variants"), or nullopt.
    std::optional<std::string> broken(const Solution& s) const;
    /// "answers of 20 to 72 characters, denominators up to 15" (empty without windows).
    std::string describe() const;
};

/// How many usable draws the exercise's typical work is judged from.
constexpr int kReferenceDraws = 16;

/// The windows of answer length and denominator that hold the most reference draws (none when
/// `reference` is empty).
Fairness fairness_from(const std::vector<Solution>& reference, Params shared);

}  // namespace hamilton
