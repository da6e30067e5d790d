// Grading mode names as the spec and the key write them.
#include "generator/grading_options.h"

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
    throw std::invalid_argument("grading mode must be auto, exact or numeric, not \"" + name + "\"");
}

}  // namespace hamilton
