// The reports: the CSV (rows, totals) and the JSON of CONTRACT.md, written whole or not at all.
#include "grader/grade.h"

#include "common/number_format.h"
#include "grader/cells.h"
#include "grader/report_rows.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <ostream>

namespace hamilton {

using nlohmann::ordered_json;

std::string csv_row(const std::string& student, long variant, const GradedAnswer& a) {
    std::string codes;
    for (const auto& c : a.verdict->feedback) codes += (codes.empty() ? "" : ";") + c;
    return csv_cell(student) + ',' + std::to_string(variant) + ',' + csv_cell(a.question) + ',' + csv_cell(a.answer) +
           ',' + format_decimal(a.score) + ',' + format_decimal(a.max) + ',' + (a.verdict->correct ? "true" : "false") + ',' +
           csv_cell(codes) + ',' + csv_cell(a.verdict->message) + "\r\n";
}

std::string csv_total_row(const std::string& student, long variant, double total, double max, std::size_t correct) {
    return csv_cell(student) + ',' + std::to_string(variant) + ",TOTAL,," + format_decimal(total) + ',' +
           format_decimal(max) + ',' + std::to_string(correct) + ",,\r\n";
}

const char* const kReportHeader = "student,variant,question,answer,score,max,correct,feedback,message\r\n";

// ---------------------------------------------------------------- the reports

ordered_json check_json(const Verdict& v) {
    ordered_json j;
    j["correct"] = v.correct;
    j["score"] = score_json(v.score);
    j["feedback"] = v.feedback;
    j["message"] = v.message;
    j["parsed"] = v.parsed;
    j["parsed_latex"] = v.parsed_latex;
    return j;
}

void write_report_csv(const GradeReport& report, std::ostream& out) {
    out << kReportHeader;
    for (const StudentReport& s : report.students) {
        std::size_t correct = 0;
        for (const GradedAnswer& a : s.answers) {
            if (a.verdict->correct) ++correct;
            out << csv_row(s.student, s.variant, a);
        }
        out << csv_total_row(s.student, s.variant, s.total, s.max, correct);
    }
}

void write_report_file(const GradeReport& report, const std::string& path) {
    write_file_atomically(path, [&](std::ostream& out) { write_report_csv(report, out); });
}

ordered_json score_json(double x) {
    const double r = std::round(x);
    if (std::fabs(x - r) < 1e-9 && std::fabs(r) < 9e15) return static_cast<long long>(r);
    return std::round(x * 1e6) / 1e6;
}

ordered_json report_json(const GradeReport& report) {
    ordered_json students = ordered_json::array();
    for (const StudentReport& s : report.students) {
        ordered_json answers = ordered_json::array();
        for (const GradedAnswer& a : s.answers)
            answers.push_back({{"question", a.question},
                               {"answer", a.answer},
                               {"score", score_json(a.score)},
                               {"max", score_json(a.max)},
                               {"correct", a.verdict->correct},
                               {"feedback", a.verdict->feedback},
                               {"message", a.verdict->message},
                               {"parsed", a.verdict->parsed}});
        students.push_back({{"student", s.student},
                            {"variant", s.variant},
                            {"total", score_json(s.total)},
                            {"max", score_json(s.max)},
                            {"answers", std::move(answers)}});
    }
    ordered_json problems = ordered_json::array();
    for (const Problem& p : report.problems) problems.push_back({{"line", p.line}, {"reason", p.reason}});
    return {{"students", std::move(students)}, {"problems", std::move(problems)}};
}

}  // namespace hamilton
