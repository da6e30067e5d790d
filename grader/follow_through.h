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

/// Adds the typed answer to `part` when it can be read; a blank or unreadable answer leaves
/// the part out (there is nothing to follow from it). Never throws for any typed text.
void add_step_answer(StepAnswers& answers, const std::string& part, std::string_view typed);

/// One earlier value a part is worked from.
struct EarlierValue {
    std::string part;    ///< "q", "qinv"
    std::string symbol;  ///< how messages name it: "q⁻¹"
    Value value;         ///< of the part's kind: the student's answer, or q/|q| (normalised)
    bool normalised = false;
};

/// The student's earlier values a part of an exercise in steps is worked from, or why none.
struct StepBasis {
    std::vector<EarlierValue> inputs;  ///< one per `depends`, in order; empty when `why` is set
    std::string why;                   ///< empty when usable; else a phrase ("your q = 1 cannot be followed: …")
};

/// The earlier answers `question`'s part follows from: each must be admissible for its step,
/// and so must every answer it was built on, back to the start of the chain (q = 1 cannot be
/// laundered through a consistent q⁻¹). With options.follow_through_normalise a rotation
/// quaternion that is only `not-unit` stands as q/|q| (if that is admissible). A part without
/// dependencies has none (`why` says so); so does a question outside a chain.
StepBasis step_basis(const KeyQuestion& question, const GradingOptions& options, const StepAnswers& answers);

/// For a part of an exercise in steps whose verdict `current` on the typed answer is not
/// correct: when `options.follow_through` is on and the answer is right for the value the
/// family's chain computes from the student's own answers to the parts it depends on
/// (step_basis), the verdict `follow-through` (score = options.follow_through_credit, never
/// below the current score, never marked correct) with a message naming those answers.
/// nullopt otherwise: a correct answer, a part without dependencies, an earlier answer missing
/// or not admissible (q not a unit quaternion, q = ±1, r ≤ 0), or earlier values that give the
/// part no value. `hamilton grade` and `hamilton serve` both grade with it.
std::optional<Verdict> follow_through(const KeyQuestion& question, const GradingOptions& options,
                                      const StepAnswers& answers, std::string_view typed, const Verdict& current);

/// One student's graded answers (key question index, answer) to follow-through exercises of
/// a variant, regraded in place: each answer's verdict and score where follow-through applies.
void follow_through_answers(const KeyVariant& variant, std::vector<std::pair<std::size_t, GradedAnswer>>& answers);

}  // namespace hamilton
