#include "grader/gradebook.h"

#include "common/number_format.h"
#include "grader/cells.h"
#include "grader/grade.h"

#include <algorithm>
#include <ostream>

namespace hamilton {

Gradebook gradebook_of(const GradeReport& report) {
    Gradebook book;
    // the question ids in the key's order, as the first student's variant lists them (every
    // variant of a sheet has the same exercises)
    for (const StudentReport& s : report.students)
        for (const GradedAnswer& a : s.answers)
            if (std::find(book.questions.begin(), book.questions.end(), a.question) == book.questions.end())
                book.questions.push_back(a.question);
    for (const StudentReport& s : report.students) {
        Gradebook::Row row{s.student, s.name, s.email, s.total, s.max, {}};
        for (const std::string& q : book.questions) {
            const auto it = std::find_if(s.answers.begin(), s.answers.end(), [&](const GradedAnswer& a) { return a.question == q; });
            row.scores.push_back(it == s.answers.end() ? std::nullopt : std::optional<double>(it->score));
        }
        book.rows.push_back(std::move(row));
    }
    return book;
}

void write_gradebook_csv(const Gradebook& book, std::ostream& out) {
    const bool emails = std::any_of(book.rows.begin(), book.rows.end(), [](const Gradebook::Row& r) { return !r.email.empty(); });
    out << "student,name" << (emails ? ",email" : "") << ",total,max";
    for (const std::string& q : book.questions) out << ',' << csv_id_cell(q);
    out << "\r\n";
    for (const Gradebook::Row& r : book.rows) {
        out << csv_id_cell(r.student) << ',' << csv_cell(r.name);
        if (emails) out << ',' << csv_id_cell(r.email);  // an address maps like an id: as it is
        out << ',' << format_decimal(r.total) << ',' << format_decimal(r.max);
        for (const std::optional<double>& score : r.scores) out << ',' << (score ? format_decimal(*score) : std::string());
        out << "\r\n";
    }
}

void write_gradebook_csv(const GradeReport& report, std::ostream& out) { write_gradebook_csv(gradebook_of(report), out); }

}  // namespace hamilton
