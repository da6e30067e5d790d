// How a sheet's exercise is to be graded (the spec's `grading:` and `points:`).
#pragma once

#include <optional>
#include <string>

namespace hamilton {

enum class GradingMode { automatic, exact, numeric };

std::string grading_mode_name(GradingMode m);  ///< "auto", "exact", "numeric"
/// Throws LookupError for another name.
GradingMode grading_mode_from_name(const std::string& name);

/// How far an equal answer must be worked out (CONTRACT.md, grading option `form`):
/// `evaluated` (default: arithmetic left undone scores 0 as not-evaluated), `any` (every
/// equal answer is correct), `simplest` (not-simplest scores 0 too).
enum class AnswerForm { evaluated, any, simplest };

std::string answer_form_name(AnswerForm f);  ///< "evaluated", "any", "simplest"
/// Throws LookupError for another name.
AnswerForm answer_form_from_name(const std::string& name);

/// The one rule for a question's (or a part's) points, shared by the spec and the key:
/// a number in (0, 1000]. Returns what is wrong ("must be a number of points in (0, 1000]"),
/// or an empty string when p is fine.
std::string points_problem(double p);

/// Half a unit of the last of `places` decimal places (0.0005 for 3): the tolerance the
/// decimal rule (grader/decimal_rule.h) gives a component typed as a decimal with that many
/// places, and so the one the Moodle export marks `auto` and `exact` fields with.
double half_unit_of_places(int places);

struct GradingOptions {
    GradingMode mode = GradingMode::automatic;
    std::optional<double> tolerance;   ///< numeric mode: absolute; default 0.001·max(1,|value|)
    double points = 1;
    bool partial_components = false;   ///< `partial: components`
    AnswerForm form = AnswerForm::evaluated;
    /// Exercises in steps (`follow-through: true`): a wrong part right for the student's own
    /// earlier answers scores `follow_through_credit` (in [0, 1]) of its points.
    bool follow_through = false;
    double follow_through_credit = 1;
    /// `follow-through: normalise`: an earlier rotation quaternion that is not unit (q, q⁻¹,
    /// q₁, q₂; its own part still `not-unit`) is followed through as q/|q|.
    bool follow_through_normalise = false;
};

/// The one reader of grading options, for the spec (YAML), the key (JSON), `compare`'s lines
/// and `check`'s flags alike: the option `name` set in `o` from its value as written (YAML's
/// scalar; a JSON string, number or boolean as its text), or the reason it cannot be, a phrase
/// such as `"fuzzy" is not a grading mode; expected auto, exact or numeric` that the caller
/// places after its file and field. The names: mode, tolerance, points, partial, form,
/// follow-through (true, false or normalise), follow-through-credit, follow-through-normalise.
/// A name it does not know is a LookupError: the callers list which names they take.
std::optional<std::string> set_grading_option(GradingOptions& o, const std::string& name, const std::string& value);

}  // namespace hamilton
