// Grading a class: the answer key (key.json), the submissions CSV streamed row by row, the report.
#pragma once

#include "common/text.h"

#include "common/atomic_file.h"
#include "common/error.h"

#include "families/grading_options.h"
#include "grader/check.h"
#include "grader/verdict.h"
#include "key/sheet_key.h"

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <memory>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace hamilton {

/// One gradable question of a variant: an exercise id, or "id.part" for a part.
struct KeyQuestion {
    std::string id;
    std::string exercise;  ///< the exercise id ("q4")
    std::string part;      ///< the part ("A"), empty for a single-answer exercise
    std::shared_ptr<const PreparedQuestion> prepared;
    GradingOptions options;   ///< options.points is this question's maximum
};

struct KeyVariant {
    long variant = 0;
    std::vector<KeyQuestion> questions;  ///< in the key's order
    std::unordered_map<std::string, std::size_t> index;  ///< id → position in questions
};

struct AnswerKey {
    std::string title;
    std::vector<KeyVariant> variants;
    std::unordered_map<long, std::size_t> index;  ///< variant number → position
    std::vector<KeyStudent> students;             ///< the roster, in class order (empty without one)
    std::unordered_map<std::string, std::size_t> student_index;  ///< id → position in students

    const KeyVariant* find(long variant) const;
    const KeyStudent* student(const std::string& id) const;
};

/// A key made ready for grading: each question prepared once from its family and params (so
/// misconceptions are known), against the key's value of each part where it has one; a
/// question without a family is graded against its answers alone. A question's points are
/// shared equally by its parts unless a part has its own. `file` names the key in messages
/// (a parameter the family refuses, a part it does not have). Throws InputError.
AnswerKey prepare_key(const SheetKey& key, const std::string& file);
/// read_key (key/sheet_key.h), then prepare_key. Throws InputError.
AnswerKey parse_key(const nlohmann::ordered_json& key, const std::string& file);
/// Reads and parses a key file. Throws InputError.
AnswerKey load_key(const std::string& path);

/// What a report row is (CONTRACT.md): an answer graded, one flagged for the teacher (an
/// undecided verdict), a row that could not be graded, a score the teacher set by hand.
enum class RowStatus { graded, review, problem, override_mark };
std::string_view row_status_name(RowStatus s);

/// One graded answer of a student (or the `missing` verdict for a question not submitted).
struct GradedAnswer {
    std::string question;
    std::string answer;
    double score = 0;   ///< verdict score × max
    double max = 0;
    std::size_t line = 0;  ///< the submissions line, 0 when not submitted
    std::shared_ptr<const Verdict> verdict;
    RowStatus status = RowStatus::graded;
    std::string comment;  ///< an override's comment
};

/// A student is a (student, variant) pair seen in the submissions (with a roster key: every
/// student of the roster, in class order); every question of that variant is listed, in the
/// key's order.
struct StudentReport {
    std::string student;
    std::string name;  ///< from the key's roster, else empty
    std::string email; ///< from the key's roster, when it has emails
    long variant = 0;
    double total = 0;
    double max = 0;
    std::vector<GradedAnswer> answers;
};

/// A row that was not graded: its line, why, and what it said (for the report's problem rows).
struct Problem {
    std::size_t line = 0;
    std::string reason;
    std::string student;   ///< as typed (the row is listed with that student's rows when known)
    std::string question;
    std::string answer;
    std::string file = {};  ///< empty: the submissions; else the overrides file
};

struct GradeReport {
    std::vector<StudentReport> students;  ///< roster order with a roster key, else order of first appearance
    std::vector<Problem> problems;        ///< by line: submissions first, then overrides
};

/// Grades a submissions CSV (RFC 4180, UTF-8, optional BOM, LF or CRLF; header
/// student,variant,question,answer in any order, or student,question,answer with a roster
/// key, where an empty variant means the student's own). Rows that cannot be graded (wrong
/// column count, invalid UTF-8, unknown variant, question or roster student, a variant that
/// is not the student's, no student, a second answer of the same student and question: the
/// first that is not blank counts) are problems with their line. Throws InputError for a
/// missing or wrong header.
GradeReport grade_submissions(const AnswerKey& key, std::istream& in, const std::string& file);
/// The same for a file. Throws InputError when it cannot be opened.
GradeReport grade_submissions_file(const AnswerKey& key, const std::string& path);

/// The teacher's own scores (student,question,score,comment), applied after grading: the
/// row's status becomes `override`, the totals follow. A row naming a student or question
/// the report does not have is a problem row. Throws InputError naming the file and line
/// for a bad header, a score that is not a number in [0, the question's points], or a
/// second override of the same answer.
void apply_overrides(GradeReport& report, const std::string& path);

/// The report CSV (docs/GRADING.md): header
/// student,name,variant,question,line,answer,parsed,score,max,correct,status,feedback,message;
/// each student's rows together — every question of their variant, then their problem rows,
/// then one row with question TOTAL and status `total` — and last the problem rows of no
/// known student. Feedback codes joined by ';'; cells a spreadsheet would run as a formula
/// (= + - @ tab CR first) get a leading '.
void write_report_csv(const GradeReport& report, std::ostream& out);
/// Writes it to path whole or not at all. Throws std::runtime_error.
void write_report_file(const GradeReport& report, const std::string& path);

/// {"students": [{"student", "name", "variant", "total", "max", "answers": [{"question",
/// "answer", "parsed", "score", "max", "correct", "status", "feedback", "message"}],
/// "working": [working_json …]}], "problems": [{"line", "reason", "student", "question", "answer"}]}.
/// With the key, a student whose variant has follow-through exercises also gets "working":
/// their working corrected (grader/working.h), one entry per such exercise.
nlohmann::ordered_json report_json(const GradeReport& report, const AnswerKey* key = nullptr);

/// The gradebook of the report (grader/gradebook.h), written.
void write_gradebook_csv(const GradeReport& report, std::ostream& out);

/// A score or a maximum as a JSON number: a whole number (within 1e-9) as an integer, else
/// rounded to 6 decimals, so 1/3 of a point is 0.333333 wherever hamilton writes JSON.
nlohmann::ordered_json score_json(double x);

/// CONTRACT.md's `check --json` object of one verdict: {"correct", "score" (an integer when
/// whole), "feedback", "message", "parsed", "parsed_latex"}. `check --json` and `serve` print it.
nlohmann::ordered_json check_json(const Verdict& v);

}  // namespace hamilton
