// "Your working, corrected": an exercise in steps worked again from a student's own answers,
// each part's value recomputed by the family's chain from the student's earlier values.
#pragma once

#include "algebra/format.h"
#include "families/solution.h"
#include "grader/follow_through.h"
#include "grader/grade.h"
#include "grader/verdict.h"

#include <nlohmann/json_fwd.hpp>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hamilton {

/// One part of the corrected working.
struct WorkingPart {
    std::string question;      ///< "q4.qr"
    std::string part;          ///< "qr"
    std::string symbol;        ///< "q r"
    std::string symbol_latex;  ///< "q\,r"
    std::string answer;        ///< as typed; empty when not answered
    std::optional<Formula> given;  ///< the answer's value as read; nullopt when missing or unreadable
    Formula expected;          ///< what the part should be, given the student's earlier answers
    bool from_yours = false;   ///< `expected` is worked from the student's earlier answers (else from the key's)
    std::vector<EarlierValue> used;  ///< the earlier values `expected` is worked from (the student's, or the key's)
    std::string note;          ///< why the key's values were used, when they were ("your q = 1 cannot be followed: …")
    Formula key;               ///< the key's answer
    std::string mark;          ///< "right", "follow-through", "wrong" or "review" (undecided), from the verdict
    std::vector<std::string> feedback;
    std::vector<Step> steps;   ///< the family's own steps computing `expected`
};

/// The corrected working of one exercise in steps, its parts in the chain's order.
struct Working {
    std::string exercise;
    std::vector<WorkingPart> parts;
};

/// What one part of an exercise was graded with: its key question, the answer as typed, the
/// verdict it got (follow-through applied), and the student's answers to the exercise's parts
/// as they stood when it was graded (grade: all of them; serve: the attempts before it).
struct GradedPart {
    const KeyQuestion* question = nullptr;
    std::string typed;
    Verdict verdict;
    StepAnswers earlier;
};

/// The working of one exercise from its parts, in the chain's order: each part's expected
/// value worked by the chain (step_work) from the student's earlier values where follow-through
/// can use them (step_basis), else from the key's; its mark from its verdict. Never throws
/// for any typed text: a value the chain cannot work from falls back to the key's.
Working corrected_working(const std::string& exercise, const std::vector<GradedPart>& parts);

/// The working of each follow-through exercise of a student's variant, from their graded
/// answers in the key's order (the report's `answers`), as `grade` grades them.
std::vector<Working> corrected_workings(const KeyVariant& variant, const std::vector<GradedAnswer>& answers);

/// "working" of the report: working_json of each corrected_workings entry, each exercise's
/// made once per variant and answers typed to its parts (`memo`, kept across students: a class
/// types the same chains, and a working depends on nothing else).
nlohmann::ordered_json workings_json(const KeyVariant& variant, const std::vector<GradedAnswer>& answers,
                                     std::map<std::string, nlohmann::ordered_json>& memo);

/// {"exercise", "parts": [{"question", "part", "symbol", "symbol_latex", "answer", "given": {"text", "latex"} | null,
///  "expected": {"text", "latex"}, "from": "yours" | "key", "used": [{"part", "symbol", "text", "latex", "normalised"}],
///  "note", "key": {"text", "latex"}, "mark", "feedback", "steps": [{"title", "title_latex", "note", "note_latex",
///  "text", "latex"}]}]} (docs/GRADING.md).
nlohmann::ordered_json working_json(const Working& w);

}  // namespace hamilton
