// Exercises in steps in `hamilton serve`: follow-through from a student's stored earlier answers,
// and their working corrected for the solution page.
#pragma once

#include "grader/follow_through.h"
#include "grader/grade.h"
#include "grader/verdict.h"
#include "server/storage.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hamilton::server {

/// Held by an answer to a part of a follow-through exercise from reading the student's
/// earlier answers until its attempt is stored, so that the earlier answers an attempt was
/// graded with are exactly the student's attempts stored before it (one of a fixed set of
/// locks, chosen by the student's id).
std::mutex& steps_lock(const std::string& student);

/// Whether the exercise of that id is asked in steps with follow-through.
bool follows_through(const KeyVariant& variant, const std::string& exercise);

/// The student's answers to the parts of `exercise` as they stood before the attempt `before`
/// (an attempt id; default: all of them): each part's latest attempt, read (an unreadable
/// latest attempt leaves the part without a value). `except` (a question id) is left out.
StepAnswers standing_answers(const KeyVariant& variant, const std::string& exercise, const std::vector<AttemptRecord>& attempts,
                             const std::string& except = "",
                             std::int64_t before = std::numeric_limits<std::int64_t>::max());

/// The verdict of a typed answer to `question` with follow-through from the student's stored
/// attempts (follow_through(), the same function as `hamilton grade`), or `alone` unchanged
/// when follow-through does not apply. Needs the GiNaC lock.
Verdict graded_in_steps(const KeyVariant& variant, const KeyQuestion& question, const std::vector<AttemptRecord>& attempts,
                        std::string_view typed, Verdict alone);

/// The working corrected (grader/working.h, working_json) of a follow-through exercise from
/// the student's attempts: for each part the attempt that counts (the most points; the latest
/// of equals), with the earlier answers as they stood when it was made. nullopt for an
/// exercise without follow-through. Needs the GiNaC lock.
std::optional<nlohmann::ordered_json> served_working(const KeyVariant& variant, const std::string& exercise,
                                                     const std::vector<AttemptRecord>& attempts);

/// The served workings of one course, each remembered until the student's next attempt at
/// its exercise (a class opening its solutions at once does not queue on the GiNaC lock).
/// Safe to call from several threads.
class WorkingCache {
public:
    /// served_working(variant, exercise, attempts) of one student's attempts, remembered.
    /// Needs the GiNaC lock.
    std::optional<nlohmann::ordered_json> working(const KeyVariant& variant, const std::string& exercise,
                                                  const std::vector<AttemptRecord>& attempts);

private:
    std::mutex mutex_;
    std::map<std::string, nlohmann::ordered_json> memo_;
};

}  // namespace hamilton::server
