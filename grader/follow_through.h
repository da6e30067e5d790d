// Follow-through for exercises in steps: a wrong part graded again against the value the
// family's chain computes from the student's own earlier answers.
#pragma once

#include "algebra/value.h"
#include "families/grading_options.h"
#include "grader/grade.h"
#include "grader/verdict.h"

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hamilton {

/// The student's readable answers to the parts of one exercise: part id → the value as read.
using StepAnswers = std::map<std::string, Value>;

/// For a part of an exercise in steps whose verdict `current` on the typed answer is not
/// correct: when `options.follow_through` is on and the answer is right for the value the
/// family's chain computes from the student's own answers to the parts it depends on, the
/// verdict `follow-through` (score = options.follow_through_credit, never below the current
/// score, never marked correct) with a message naming those answers. nullopt otherwise: a
/// correct answer, a part without dependencies, an earlier answer missing or not admissible
/// for its step (q not a unit quaternion, q = ±1, r ≤ 0 — checked back to the start of the
/// chain), or earlier values that give the part no value.
std::optional<Verdict> follow_through(const KeyQuestion& question, const GradingOptions& options,
                                      const StepAnswers& answers, std::string_view typed, const Verdict& current);

/// One student's graded answers (key question index, answer) to follow-through exercises of
/// a variant, regraded in place: each answer's verdict and score where follow-through applies.
void follow_through_answers(const KeyVariant& variant, std::vector<std::pair<std::size_t, GradedAnswer>>& answers);

}  // namespace hamilton
