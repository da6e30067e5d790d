// The feedback codes of CONTRACT.md, listed once: the enum, the contract's spelling, and the constants.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace hamilton {

// One row per code: its C++ name and the contract's spelling. Add a code here and it exists
// everywhere (a misconception's type, the grader's constants, the names printed).
#define HAMILTON_FEEDBACK_CODES(X)                    \
    X(correct, "correct")                             \
    X(unreadable, "unreadable")                       \
    X(missing, "missing")                             \
    X(wrong_kind, "wrong-kind")                       \
    X(order_reversed, "order-reversed")               \
    X(conjugate_not_inverse, "conjugate-not-inverse") \
    X(modulus_squared, "modulus-squared")             \
    X(full_angle, "full-angle")                       \
    X(wrong_direction, "wrong-direction")             \
    X(axis_not_normalised, "axis-not-normalised")     \
    X(argument_quadrant, "argument-quadrant")         \
    X(argument_not_principal, "argument-not-principal") \
    X(sign_error, "sign-error")                       \
    X(decimal_when_exact, "decimal-when-exact")       \
    X(too_imprecise, "too-imprecise")                 \
    X(partly_correct, "partly-correct")               \
    X(incorrect, "incorrect")                         \
    X(not_evaluated, "not-evaluated")                 \
    X(not_simplest, "not-simplest")                   \
    X(undecided, "undecided")                         \
    X(degrees_as_radians, "degrees-as-radians")       \
    X(radians_as_degrees, "radians-as-degrees")       \
    X(follow_through, "follow-through")               \
    X(not_unit, "not-unit")                           \
    X(long_arc, "long-arc")                           \
    X(angle_not_doubled, "angle-not-doubled")         \
    X(euler_order, "euler-order")                     \
    X(angle_not_multiplied, "angle-not-multiplied")   \
    X(missing_branch, "missing-branch")               \
    X(conjugate_dropped, "conjugate-dropped")

enum class Feedback : std::uint8_t {
#define HAMILTON_FEEDBACK_ENUM(id, name) id,
    HAMILTON_FEEDBACK_CODES(HAMILTON_FEEDBACK_ENUM)
#undef HAMILTON_FEEDBACK_ENUM
};

/// The contract's spelling of a code ("order-reversed").
constexpr std::string_view feedback_name(Feedback f) {
    switch (f) {
#define HAMILTON_FEEDBACK_NAME(id, name) \
    case Feedback::id: return name;
        HAMILTON_FEEDBACK_CODES(HAMILTON_FEEDBACK_NAME)
#undef HAMILTON_FEEDBACK_NAME
    }
    return "incorrect";
}

/// The code of a contract spelling, if there is one.
std::optional<Feedback> feedback_from_name(std::string_view name);

/// The codes as the contract spells them, as constants (feedback::order_reversed), for
/// verdicts that carry codes as text.
namespace feedback {
#define HAMILTON_FEEDBACK_CONSTANT(id, name) inline constexpr const char* id = name;
HAMILTON_FEEDBACK_CODES(HAMILTON_FEEDBACK_CONSTANT)
#undef HAMILTON_FEEDBACK_CONSTANT
}  // namespace feedback

}  // namespace hamilton
