// Grading a class: the answer key (key.json), the submissions CSV streamed row by row, the report.
#pragma once

#include "common/atomic_file.h"
#include "common/error.h"

#include "families/grading_options.h"
#include "grader/check.h"
#include "grader/verdict.h"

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

/// The key or the submissions file cannot be used at all: a one-line message naming
/// the file and the field or line ("key.json: variants[0].questions[2].family: unknown
/// family \"x\""). The CLI maps it to exit status 2.
class InputError : public Error {
public:
    explicit InputError(const std::string& message) : Error(message, Status::usage) {}
};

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

    const KeyVariant* find(long variant) const;
};

/// Reads a key object ("hamilton-key/1"): each question is re-solved from its family and
/// params (so misconceptions are known); a question without a family is graded against
/// its `answer` components. An exercise's points are shared equally by its parts unless
/// a part carries its own "points". `file` names the source in messages. Throws InputError.
AnswerKey parse_key(const nlohmann::ordered_json& key, const std::string& file);
/// Reads and parses a key file. Throws InputError.
AnswerKey load_key(const std::string& path);

/// One graded answer of a student (or the `missing` verdict for a question not submitted).
struct GradedAnswer {
    std::string question;
    std::string answer;
    double score = 0;   ///< verdict score × max
    double max = 0;
    std::size_t line = 0;  ///< the submissions line, 0 when not submitted
    std::shared_ptr<const Verdict> verdict;
};

/// A student is a (student, variant) pair seen in the submissions; every question of
/// that variant is listed, in the key's order.
struct StudentReport {
    std::string student;
    long variant = 0;
    double total = 0;
    double max = 0;
    std::vector<GradedAnswer> answers;
};

struct Problem {
    std::size_t line = 0;
    std::string reason;
};

struct GradeReport {
    std::vector<StudentReport> students;  ///< in order of first appearance
    std::vector<Problem> problems;        ///< by line
};

/// Grades a submissions CSV (RFC 4180, UTF-8, optional BOM, LF or CRLF; header
/// student,variant,question,answer) read from `in` chunk by chunk. Rows that cannot be
/// graded (wrong column count, invalid UTF-8, unknown variant or question, no student,
/// a second answer of the same student, variant and question: the first counts) are
/// reported as problems with their line. Throws InputError for a missing or wrong header.
GradeReport grade_submissions(const AnswerKey& key, std::istream& in, const std::string& file);
/// The same for a file. Throws InputError when it cannot be opened.
GradeReport grade_submissions_file(const AnswerKey& key, const std::string& path);

/// What a streamed grading leaves besides the report: the rows not graded, and how many students.
struct StreamSummary {
    std::vector<Problem> problems;
    std::size_t students = 0;
};

/// Grades the submissions file straight into the report CSV: each answer's row is written
/// as it is graded, then every student's unsubmitted answers and total row. Memory grows
/// with the number of students, not of rows (docs/PERFORMANCE.md). Throws InputError.
StreamSummary grade_submissions_to_csv(const AnswerKey& key, const std::string& submissions, std::ostream& out);

/// Writes path through a temporary file in the same folder and a rename, so no partial
/// file is ever left behind. Throws std::runtime_error.


/// The report CSV: header student,variant,question,answer,score,max,correct,feedback,message;
/// one row per answer, then the student's total row (question "TOTAL", correct = the
/// number of correct answers); feedback codes joined by ';'; cells that a spreadsheet
/// would run as a formula (= + - @ tab CR first) get a leading '.
void write_report_csv(const GradeReport& report, std::ostream& out);
/// Writes it to path through a temporary file in the same folder and a rename, so no
/// partial file is ever left behind. Throws std::runtime_error.
void write_report_file(const GradeReport& report, const std::string& path);

/// {"students": [{"student", "variant", "total", "max", "answers": [{"question", "answer",
/// "score", "max", "correct", "feedback", "message", "parsed"}]}], "problems": [{"line", "reason"}]}.
nlohmann::ordered_json report_json(const GradeReport& report);

/// A score or a maximum as a JSON number: a whole number (within 1e-9) as an integer, else
/// rounded to 6 decimals, so 1/3 of a point is 0.333333 wherever hamilton writes JSON.
nlohmann::ordered_json score_json(double x);

/// CONTRACT.md's `check --json` object of one verdict: {"correct", "score" (an integer when
/// whole), "feedback", "message", "parsed", "parsed_latex"}. `check --json` and `serve` print it.
nlohmann::ordered_json check_json(const Verdict& v);

/// One CSV cell, formula-neutralised and quoted when needed.
std::string csv_cell(const std::string& s);

/// True if s is valid UTF-8 (no overlong forms, no surrogates, nothing above U+10FFFF).
bool valid_utf8(std::string_view s);

}  // namespace hamilton
