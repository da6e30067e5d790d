// The gradebook: one row per student, the shape an LMS's CSV grade import reads
// (docs/MOODLE.md). `grade --gradebook` and serve's /api/gradebook.csv both write it here.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace hamilton {

struct GradeReport;

struct Gradebook {
    struct Row {
        std::string student, name, email;
        double total = 0, max = 0;
        std::vector<std::optional<double>> scores;  ///< by `questions`; nullopt: the variant has no such question
    };
    std::vector<std::string> questions;  ///< the columns after max, in the key's order
    std::vector<Row> rows;               ///< in roster (or report) order
};

/// The gradebook of a graded class: the question ids as the students' answers list them.
Gradebook gradebook_of(const GradeReport& report);

/// student,name[,email],total,max,<question ids…>: the email column only when some student
/// has one (a roster with the column). Ids as they are (csv_id_cell), names and emails
/// neutralised against spreadsheet formulas (csv_cell); CRLF lines.
void write_gradebook_csv(const Gradebook& book, std::ostream& out);

}  // namespace hamilton
