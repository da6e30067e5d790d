// Grading mode names as the spec and the key write them.
#include "families/grading_options.h"

#include "common/error.h"

#include <cmath>
#include <stdexcept>

namespace hamilton {

std::string grading_mode_name(GradingMode m) {
    switch (m) {
        case GradingMode::automatic: return "auto";
        case GradingMode::exact: return "exact";
        case GradingMode::numeric: return "numeric";
    }
    return "auto";
}

GradingMode grading_mode_from_name(const std::string& name) {
    if (name == "auto") return GradingMode::automatic;
    if (name == "exact") return GradingMode::exact;
    if (name == "numeric") return GradingMode::numeric;
    throw LookupError("grading mode must be auto, exact or numeric, not \"" + name + "\"");
}

std::string points_problem(double p) {
    if (!std::isfinite(p) || !(p > 0) || p > 1000) return "must be a number of points in (0, 1000]";
    return {};
}

std::string answer_form_name(AnswerForm f) {
    switch (f) {
        case AnswerForm::evaluated: return "evaluated";
        case AnswerForm::any: return "any";
        case AnswerForm::simplest: return "simplest";
    }
    return "evaluated";
}

AnswerForm answer_form_from_name(const std::string& name) {
    if (name == "evaluated") return AnswerForm::evaluated;
    if (name == "any") return AnswerForm::any;
    if (name == "simplest") return AnswerForm::simplest;
    throw LookupError("answer form must be evaluated, any or simplest, not \"" + name + "\"");
}

double half_unit_of_places(int places) { return 0.5 * std::pow(10.0, -places); }

}  // namespace hamilton
