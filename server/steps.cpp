// Follow-through in serve: the stored attempts as earlier answers, and the corrected working.
#include "server/steps.h"

#include "grader/working.h"

#include <algorithm>
#include <array>
#include <functional>
#include <map>

namespace hamilton::server {

namespace {

constexpr std::size_t kStepsLocks = 64;      ///< students answering at the same moment rarely share one
constexpr std::size_t kWorkingMemo = 20000;  ///< workings remembered (a class × its exercises in steps)

/// The stored verdict of an attempt, as check_answer gave it (follow-through applied).
Verdict verdict_of(const AttemptRecord& a) {
    Verdict v;
    v.correct = a.correct;
    v.score = a.score;
    v.feedback = split_feedback(a.feedback);
    v.message = a.message;
    v.parsed = a.parsed;
    v.parsed_latex = a.parsed_latex;
    return v;
}

}  // namespace

std::mutex& steps_lock(const std::string& student) {
    static std::array<std::mutex, kStepsLocks> locks;
    return locks[std::hash<std::string>{}(student) % kStepsLocks];
}

bool follows_through(const KeyVariant& variant, const std::string& exercise) {
    for (const KeyQuestion& kq : variant.questions)
        if (kq.exercise == exercise && kq.options.follow_through) return true;
    return false;
}

StepAnswers standing_answers(const KeyVariant& variant, const std::string& exercise, const std::vector<AttemptRecord>& attempts,
                             const std::string& except, std::int64_t before) {
    std::map<std::string, const AttemptRecord*> latest;  // question id → its latest attempt before `before`
    for (const AttemptRecord& a : attempts)
        if (a.id < before && a.question != except) latest[a.question] = &a;  // attempts come in the order made
    StepAnswers out;
    for (const KeyQuestion& kq : variant.questions) {
        if (kq.exercise != exercise || kq.part.empty()) continue;
        auto it = latest.find(kq.id);
        if (it != latest.end()) add_step_answer(out, kq.part, it->second->answer);
    }
    return out;
}

Verdict graded_in_steps(const KeyVariant& variant, const KeyQuestion& question, const std::vector<AttemptRecord>& attempts,
                        std::string_view typed, Verdict alone) {
    if (!question.options.follow_through) return alone;
    const StepAnswers earlier = standing_answers(variant, question.exercise, attempts, question.id);
    if (std::optional<Verdict> v = follow_through(question, question.options, earlier, typed, alone)) return *v;
    return alone;
}

std::optional<nlohmann::ordered_json> served_working(const KeyVariant& variant, const std::string& exercise,
                                                     const std::vector<AttemptRecord>& attempts) {
    std::vector<GradedPart> parts;
    for (const KeyQuestion& kq : variant.questions) {
        if (kq.exercise != exercise || kq.part.empty() || !kq.options.follow_through) continue;
        const AttemptRecord* counted = nullptr;
        for (const AttemptRecord& a : attempts)
            if (a.question == kq.id && (!counted || a.awarded >= counted->awarded)) counted = &a;
        GradedPart p;
        p.question = &kq;
        if (counted) {
            p.typed = counted->answer;
            p.verdict = verdict_of(*counted);
            p.earlier = standing_answers(variant, exercise, attempts, kq.id, counted->id);
        } else {
            p.verdict.feedback = {feedback::missing};
            p.verdict.message = "No answer was given.";
            p.earlier = standing_answers(variant, exercise, attempts, kq.id);
        }
        parts.push_back(std::move(p));
    }
    if (parts.empty()) return std::nullopt;
    return working_json(corrected_working(exercise, parts));
}

std::optional<nlohmann::ordered_json> WorkingCache::working(const KeyVariant& variant, const std::string& exercise,
                                                            const std::vector<AttemptRecord>& attempts) {
    // a working changes only with a new attempt at the exercise (attempts are never changed or
    // removed): remembered by the student, the exercise and its latest attempt
    std::int64_t latest = 0;
    std::string student;
    for (const AttemptRecord& a : attempts)
        if (a.question.compare(0, exercise.size() + 1, exercise + ".") == 0 && a.id > latest) {
            latest = a.id;
            student = a.student;
        }
    const std::string key = student + '\x1f' + std::to_string(variant.variant) + '\x1f' + exercise + '\x1f' + std::to_string(latest);
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (auto it = memo_.find(key); it != memo_.end()) return it->second;
    }
    std::optional<nlohmann::ordered_json> w = served_working(variant, exercise, attempts);
    if (!w) return w;
    std::lock_guard<std::mutex> lock(mutex_);
    if (memo_.size() >= kWorkingMemo) memo_.clear();
    memo_.emplace(key, *w);
    return w;
}

}  // namespace hamilton::server
