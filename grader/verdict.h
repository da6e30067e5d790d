// Verdict: what the grader says about one typed answer, for the student and for the report.
#pragma once

#include <string>
#include <vector>

namespace hamilton {

/// The feedback codes of CONTRACT.md, spelled as the contract spells them.
namespace feedback {
inline constexpr const char* correct = "correct";
inline constexpr const char* unreadable = "unreadable";
inline constexpr const char* missing = "missing";
inline constexpr const char* wrong_kind = "wrong-kind";
inline constexpr const char* order_reversed = "order-reversed";
inline constexpr const char* conjugate_not_inverse = "conjugate-not-inverse";
inline constexpr const char* modulus_squared = "modulus-squared";
inline constexpr const char* full_angle = "full-angle";
inline constexpr const char* wrong_direction = "wrong-direction";
inline constexpr const char* axis_not_normalised = "axis-not-normalised";
inline constexpr const char* argument_quadrant = "argument-quadrant";
inline constexpr const char* argument_not_principal = "argument-not-principal";
inline constexpr const char* sign_error = "sign-error";
inline constexpr const char* decimal_when_exact = "decimal-when-exact";
inline constexpr const char* too_imprecise = "too-imprecise";
inline constexpr const char* partly_correct = "partly-correct";
inline constexpr const char* incorrect = "incorrect";
inline constexpr const char* not_evaluated = "not-evaluated";
inline constexpr const char* not_simplest = "not-simplest";
inline constexpr const char* undecided = "undecided";
inline constexpr const char* degrees_as_radians = "degrees-as-radians";
}  // namespace feedback

/// The grade of one answer. `score` is in [0, 1] (multiplied by the question's points
/// when totalled); `feedback` holds one or more codes, the first the main one;
/// `message` is one sentence for the student; `parsed` is the answer as read (plain
/// syntax, every product shown), empty when it could not be read.
struct Verdict {
    bool correct = false;
    double score = 0;
    std::vector<std::string> feedback;
    std::string message;
    std::string parsed;
    std::string parsed_latex;
};

}  // namespace hamilton
