// The class summary as a document: summary.pdf of `hamilton grade --summary`, typeset from
// templates/summary.tex and the grader's counts (grader/summary.h's summary_json).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace hamilton {

/// The LaTeX of the class summary (pgfplots): per question a bar chart of the score
/// distribution and one of the feedback codes, and the most common wrong answers, cut short
/// and ASCII only (they are students' text; a student's emoji must not stop pdflatex).
/// `summary` is {"title", "questions": [{"question", "students", "answered", "max",
/// "mean_score", "share_correct", "score_bins", "feedback", "common_wrong"}]}.
std::string class_summary_latex(const nlohmann::ordered_json& summary);

}  // namespace hamilton
