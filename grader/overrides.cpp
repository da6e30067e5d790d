// The teacher's overrides (student,question,score,comment) applied to a graded class.
#include "grader/grade.h"

#include "common/csv_table.h"
#include "common/number_format.h"
#include "grader/cells.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

namespace hamilton {


void apply_overrides(GradeReport& report, const std::string& path) {
    CsvTable rows;
    try {
        rows = read_csv_table(path);
    } catch (const CsvFileError& e) {
        throw InputError(e.what());
    }
    auto fail = [&](std::size_t line, const std::string& why) { return InputError(fmt::format("{}:{}: {}", path, line, why)); };
    if (rows.rows.empty()) throw fail(1, "the file is empty; expected the header student,question,score,comment");
    const auto& header = rows.rows.front();
    const std::vector<std::string> expected{"student", "question", "score", "comment"};
    bool ok = header.size() == expected.size();
    for (std::size_t i = 0; ok && i < header.size(); ++i) ok = lower(trim(header[i])) == expected[i];
    if (!ok) throw fail(rows.lines.front(), "the header must be student,question,score,comment");

    std::set<std::pair<std::string, std::string>> seen;
    for (std::size_t r = 1; r < rows.rows.size(); ++r) {
        const auto& row = rows.rows[r];
        const std::size_t line = rows.lines[r];
        if (row.size() == 1 && trim(row[0]).empty()) continue;
        if (row.size() != 4) throw fail(line, fmt::format("expected 4 cells (student,question,score,comment), found {}", row.size()));
        for (const auto& cell : row)
            if (!valid_utf8(cell)) throw fail(line, "the row is not valid UTF-8");
        const std::string student = trim(row[0]), question = trim(row[1]), score_text = trim(row[2]);
        char* end = nullptr;
        errno = 0;
        const double score = std::strtod(score_text.c_str(), &end);
        if (score_text.empty() || errno != 0 || *end != '\0' || !std::isfinite(score))
            throw fail(line, "the score " + quote_text(score_text) + " is not a number");
        auto problem = [&](const std::string& why) { report.problems.push_back({line, why, student, question, score_text, path}); };
        // the student's report (with a roster, one per student; else possibly one per variant)
        std::vector<StudentReport*> matches;
        for (StudentReport& s : report.students)
            if (s.student == student) matches.push_back(&s);
        if (matches.empty()) {
            problem("override for student " + quote_text(student) + ", who is not in the report");
            continue;
        }
        if (matches.size() > 1) {
            problem("student " + quote_text(student) + " answered more than one variant: the override cannot say which");
            continue;
        }
        StudentReport& s = *matches.front();
        GradedAnswer* answer = nullptr;
        for (GradedAnswer& a : s.answers)
            if (lower(a.question) == lower(question)) answer = &a;
        if (!answer) {
            problem("override for question " + quote_text(question) + ", which is not in " + quote_text(student) + "'s variant");
            continue;
        }
        if (score < 0 || score > answer->max + 1e-9)
            throw fail(line, fmt::format("the score {} is outside [0, {}] for {}", score_text, format_decimal(answer->max), answer->question));
        if (!seen.emplace(student, answer->question).second)
            throw fail(line, fmt::format("a second override for {} {}", quote_text(student), answer->question));
        s.total += score - answer->score;
        answer->score = score;
        answer->status = RowStatus::override_mark;
        answer->comment = trim(row[3]).empty() ? "score set by the teacher" : trim(row[3]);
    }
}

}  // namespace hamilton
