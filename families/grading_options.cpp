// Grading mode names as the spec and the key write them.
#include "families/grading_options.h"

#include "common/error.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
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

namespace {

/// A decimal number as written (no hex, nan or inf), or nullopt.
std::optional<double> number_of(const std::string& s) {
    if (s.empty() || s.find_first_of("xXnN") != std::string::npos) return std::nullopt;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (*end != '\0' || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
    return v;
}

/// true, false and YAML's other spellings of them, or nullopt.
std::optional<bool> truth_of(const std::string& s) {
    static const std::set<std::string> yes{"true", "True", "TRUE", "yes", "Yes", "on", "On"};
    static const std::set<std::string> no{"false", "False", "FALSE", "no", "No", "off", "Off"};
    if (yes.count(s)) return true;
    if (no.count(s)) return false;
    return std::nullopt;
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

}  // namespace

std::optional<std::string> set_grading_option(GradingOptions& o, const std::string& name, const std::string& value) {
    try {
        if (name == "mode") {
            o.mode = grading_mode_from_name(value);
            return std::nullopt;
        }
        if (name == "form") {
            o.form = answer_form_from_name(value);
            return std::nullopt;
        }
    } catch (const LookupError&) {
        return quoted(value) + (name == "mode" ? " is not a grading mode; expected auto, exact or numeric"
                                               : " is not an answer form; expected evaluated, any or simplest");
    }
    if (name == "partial") {
        if (value == "components") o.partial_components = true;
        else if (value == "none" || truth_of(value) == false) o.partial_components = false;
        else return quoted(value) + " is not a partial-credit rule; expected components or none";
        return std::nullopt;
    }
    if (name == "follow-through") {
        if (value == "normalise") {
            o.follow_through = o.follow_through_normalise = true;
        } else if (const std::optional<bool> t = truth_of(value)) {
            o.follow_through = *t;
        } else {
            return quoted(value) + " is not a follow-through rule; expected true, false or normalise";
        }
        return std::nullopt;
    }
    if (name == "follow-through-normalise") {
        const std::optional<bool> t = truth_of(value);
        if (!t) return quoted(value) + " is not true or false";
        o.follow_through_normalise = *t;
        return std::nullopt;
    }
    const std::optional<double> x = number_of(value);
    if (name == "tolerance") {
        if (!x || !(*x > 0)) return "must be a positive number, not " + quoted(value);
        o.tolerance = *x;
        return std::nullopt;
    }
    if (name == "points") {
        if (!x) return quoted(value) + " is not a number of points; " + points_problem(-1);
        if (std::string why = points_problem(*x); !why.empty()) return why;
        o.points = *x;
        return std::nullopt;
    }
    if (name == "follow-through-credit") {
        if (!x || !(*x >= 0 && *x <= 1)) return "must be between 0 and 1 (the share of the part's points), not " + quoted(value);
        o.follow_through_credit = *x;
        return std::nullopt;
    }
    throw LookupError("no grading option " + quoted(name));
}

}  // namespace hamilton
