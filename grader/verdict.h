// Verdict: what the grader says about one typed answer, for the student and for the report.
#pragma once

#include "families/feedback.h"

#include <string>
#include <vector>

namespace hamilton {

// The feedback codes (and the constants feedback::correct, …) are listed once, in families/feedback.h.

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
