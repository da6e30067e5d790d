// Grading one typed answer to one exercise: equivalence, accepted alternatives, misconceptions, codes.
#pragma once

#include "algebra/angle.h"
#include "families/family.h"
#include "families/grading_options.h"
#include "grader/equivalence.h"
#include "grader/verdict.h"

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hamilton {

/// Everything the grader needs about one question, prepared once and shared by every
/// answer to it: the expected answer for fast comparison, and (computed on first need,
/// since most answers are right) the family's accepted alternatives and misconceptions.
class PreparedQuestion {
public:
    struct Alternative {
        Operand value;
        std::string message;
    };
    struct Mistake {
        Operand value;
        std::string code;
        std::string message;
    };

    /// family may be null (a bare value: no alternatives, no misconceptions).
    PreparedQuestion(const Family* family, Params params, std::string part, const Value& expected);

    const Operand& expected() const { return expected_; }
    /// Polar answers: the asked principal range (the `argument` parameter, default [0,2π)).
    const std::optional<ArgRange>& principal() const { return principal_; }
    const std::vector<Alternative>& accepted() const;
    const std::vector<Mistake>& mistakes() const;
    /// The family's message if the answer is right by a rule (Family::accepts).
    std::optional<std::string> accepted_by_rule(const Value& answer) const;
    const std::string& part() const { return part_; }
    /// An angle asked in degrees (PartInfo::degrees): a bare number typed for it is read in degrees.
    bool degrees() const { return degrees_; }
    /// The family (null for a bare value) and the parameters it was solved with.
    const Family* family() const { return family_; }
    const Params& params() const { return params_; }
    /// For a part of a chain of steps (families/steps.h): the feedback code and message a
    /// wrong answer gets when its value is not admissible for the part (not-unit), if any.
    std::optional<std::pair<std::string, std::string>> inadmissible(const Value& answer) const;

private:
    void load() const;

    const Family* family_;
    Params params_;
    std::string part_;
    Operand expected_;
    std::optional<ArgRange> principal_;
    bool degrees_ = false;
    mutable std::once_flag loaded_;
    mutable std::vector<Alternative> accepted_;
    mutable std::vector<Mistake> mistakes_;
};

/// Solves (family, params, part) and prepares it, through a process-wide cache (a class
/// grades the same question hundreds of times). A part of the family's chain of steps that
/// is not one of its plain parts (rotation.point's q) is solved in steps (solve_in_steps). Throws ParamError for bad parameters and
/// std::out_of_range for an unknown part.
std::shared_ptr<const PreparedQuestion> prepare_question(const Family& family, const Params& params,
                                                        const std::string& part);
/// The same with the expected answer given (a key's answer components): nothing is solved;
/// the family's misconceptions and alternatives still come on first need (an exception
/// there leaves them empty). The caller vouches that params name the family's parameters.
std::shared_ptr<const PreparedQuestion> prepare_question(const Family& family, const Params& params,
                                                        const std::string& part, const Value& expected);
/// A question with a known answer and no family (no misconceptions, no alternatives).
std::shared_ptr<const PreparedQuestion> prepare_value(const Value& expected);

/// Grades one typed answer:
///  missing (empty or blank) → `missing`; unreadable → `unreadable` with the column;
///  equal to the answer or to an accepted alternative → `correct`;
///  right at the stated precision but not acceptable → `argument-not-principal`,
///  `too-imprecise` or `decimal-when-exact`; equal to a misconception (decimals allowed)
///  → its code and message; otherwise `wrong-kind`, `argument-quadrant`, `sign-error`,
///  `partly-correct` (with `partial: components`, score = share of right components)
///  or `incorrect`. Never throws for any typed text.
Verdict check_answer(const PreparedQuestion& question, const GradingOptions& options, std::string_view typed);

/// The same, solving (through the cache) first. Throws ParamError / std::out_of_range
/// for bad parameters or an unknown part, as prepare_question.
Verdict check_answer(const Family& family, const Params& params, const std::string& part,
                     const GradingOptions& options, std::string_view typed);

/// How a typed answer is read, without grading it: exactly the reading check_answer grades
/// (`parsed`, `parsed_latex`), or, when it cannot be read, the message check_answer gives
/// with `missing` or `unreadable`. Says nothing about right or wrong. Never throws.
struct AnswerEcho {
    bool readable = false;
    std::string parsed;
    std::string parsed_latex;
    std::string message;  ///< empty when readable
};
AnswerEcho echo_answer(std::string_view typed);


}  // namespace hamilton
