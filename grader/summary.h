// The class at a glance: per question how many answered, how well, which mistakes, and the
// wrong answers typed most often; as summary.csv and as data for summary.pdf.
#pragma once

#include "grader/grade.h"

#include <nlohmann/json_fwd.hpp>

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace hamilton {

struct QuestionSummary {
    std::string question;
    std::size_t students = 0;   ///< students whose variant has it
    std::size_t answered = 0;   ///< of them, with an answer that is not missing
    double max = 0;
    double mean_score = 0;      ///< over the answered
    double share_correct = 0;   ///< over the answered, 0..1
    std::vector<std::pair<std::string, std::size_t>> feedback;      ///< each code's count, the contract's order
    std::vector<std::pair<std::string, std::size_t>> common_wrong;  ///< up to 3 wrong answers as typed, most frequent first
    std::vector<std::size_t> score_bins;  ///< answered scores in 5 bins: 0, ≤25%, ≤50%, ≤75%, more (100% in the last)
};

/// One entry per question, in the key's order (the first student's variant).
std::vector<QuestionSummary> summarise(const GradeReport& report);

/// question,students,answered,mean_score,max,share_correct,<every code that occurs…>,wrong_1,wrong_2,wrong_3
void write_summary_csv(const std::vector<QuestionSummary>& summary, std::ostream& out);

/// The same counts as data, for the document generator/class_summary.h typesets:
/// {"title", "questions": [{"question", "students", "answered", "max", "mean_score",
/// "share_correct", "score_bins", "feedback": [[code, n]…], "common_wrong": [[answer, n]…]}]}.
nlohmann::ordered_json summary_json(const std::vector<QuestionSummary>& summary, const std::string& title);

}  // namespace hamilton
