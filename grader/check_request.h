// `hamilton check` read and checked: the family's parameters and part, and the grading flags,
// into one prepared question (the CLI only turns its arguments into a CheckRequest).
#pragma once

#include "families/family.h"
#include "families/grading_options.h"
#include "grader/check.h"

#include <memory>
#include <optional>
#include <string>

namespace hamilton {

/// One answer to check, as the command line gives it.
struct CheckRequest {
    const Family* family = nullptr;
    Params params;                       ///< NAME=VALUE, quotes already taken off
    std::optional<std::string> part;     ///< --part; matched without case, or a step's name
    std::optional<std::string> mode, form, tolerance;
};

/// The question it asks and the options to grade it with.
struct CheckQuestion {
    std::shared_ptr<const PreparedQuestion> question;
    GradingOptions options;
};

/// Every parameter known to the family, the part resolved (a part of the parameters, or of
/// the chain of steps), the flags read by set_grading_option (a tolerance is numeric mode's
/// only), the question prepared. Throws a usage Error with one line for each of these.
CheckQuestion prepare_check(const CheckRequest& request);

}  // namespace hamilton
