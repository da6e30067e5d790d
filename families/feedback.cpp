// The feedback codes' names read back.
#include "families/feedback.h"

namespace hamilton {

std::optional<Feedback> feedback_from_name(std::string_view name) {
#define HAMILTON_FEEDBACK_LOOKUP(id, text) \
    if (name == text) return Feedback::id;
    HAMILTON_FEEDBACK_CODES(HAMILTON_FEEDBACK_LOOKUP)
#undef HAMILTON_FEEDBACK_LOOKUP
    return std::nullopt;
}

}  // namespace hamilton
