// The reports: the CSV grouped by student (answers, problem rows, the total), the JSON of
// CONTRACT.md, and the gradebook; each written whole or not at all.
#include "grader/grade.h"

#include "common/number_format.h"
#include "grader/cells.h"
#include "grader/working.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <ostream>

namespace hamilton {

using nlohmann::ordered_json;

std::string_view row_status_name(RowStatus s) {
    switch (s) {
    case RowStatus::graded: return "graded";
    case RowStatus::review: return "review";
    case RowStatus::problem: return "problem";
    case RowStatus::override_mark: return "override";
    }
    return "graded";
}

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

ordered_json score_json(double x) {
    const double r = std::round(x);
    if (std::fabs(x - r) < 1e-9 && std::fabs(r) < 9e15) return static_cast<long long>(r);
    return std::round(x * 1e6) / 1e6;
}

namespace {

const char* const kReportHeader =
    "student,name,variant,question,line,answer,parsed,score,max,correct,status,feedback,message\r\n";

std::string line_cell(std::size_t line) { return line ? std::to_string(line) : std::string(); }

std::string answer_row(const StudentReport& s, const GradedAnswer& a) {
    std::string codes;
    for (const auto& c : a.verdict->feedback) codes += (codes.empty() ? "" : ";") + c;
    const std::string message = a.status == RowStatus::override_mark && !a.comment.empty() ? a.comment : a.verdict->message;
    return csv_cell(s.student) + ',' + csv_cell(s.name) + ',' + std::to_string(s.variant) + ',' + csv_cell(a.question) + ',' +
           line_cell(a.line) + ',' + csv_cell(a.answer) + ',' + csv_cell(a.verdict->parsed) + ',' + format_decimal(a.score) +
           ',' + format_decimal(a.max) + ',' + (a.verdict->correct ? "true" : "false") + ',' +
           std::string(row_status_name(a.status)) + ',' + csv_cell(codes) + ',' + csv_cell(message) + "\r\n";
}

std::string problem_row(const std::string& student, const std::string& name, const Problem& p) {
    const std::string where = p.file.empty() ? "" : p.file + ":" + std::to_string(p.line) + ": ";
    return csv_cell(student) + ',' + csv_cell(name) + ",," + csv_cell(p.question) + ',' + (p.file.empty() ? line_cell(p.line) : "") +
           ',' + csv_cell(p.answer) + ",,,,,problem,," + csv_cell(where + p.reason) + "\r\n";
}

std::string total_row(const StudentReport& s) {
    return csv_cell(s.student) + ',' + csv_cell(s.name) + ',' + std::to_string(s.variant) + ",TOTAL,,,," +
           format_decimal(s.total) + ',' + format_decimal(s.max) + ",,total,,\r\n";
}

}  // namespace

void write_report_csv(const GradeReport& report, std::ostream& out) {
    out << kReportHeader;
    // each problem row goes with the first student of that id (a row naming no known student last)
    std::map<std::string, std::vector<const Problem*>> by_student;
    std::vector<const Problem*> unplaced;
    std::set<std::string> known;
    for (const StudentReport& s : report.students) known.insert(s.student);
    for (const Problem& p : report.problems) {
        if (known.count(p.student)) by_student[p.student].push_back(&p);
        else unplaced.push_back(&p);
    }
    for (const StudentReport& s : report.students) {
        for (const GradedAnswer& a : s.answers) out << answer_row(s, a);
        auto it = by_student.find(s.student);
        if (it != by_student.end()) {
            for (const Problem* p : it->second) out << problem_row(s.student, s.name, *p);
            by_student.erase(it);
        }
        out << total_row(s);
    }
    for (const Problem* p : unplaced) out << problem_row(p->student, "", *p);
}

void write_report_file(const GradeReport& report, const std::string& path) {
    write_file_atomically(path, [&](std::ostream& out) { write_report_csv(report, out); });
}

ordered_json report_json(const GradeReport& report, const AnswerKey* key) {
    ordered_json students = ordered_json::array();
    std::map<std::string, ordered_json> workings;  // each exercise's working, once per set of typed answers
    for (const StudentReport& s : report.students) {
        ordered_json answers = ordered_json::array();
        for (const GradedAnswer& a : s.answers) {
            ordered_json j = {{"question", a.question},
                              {"answer", a.answer},
                              {"parsed", a.verdict->parsed},
                              {"score", score_json(a.score)},
                              {"max", score_json(a.max)},
                              {"correct", a.verdict->correct},
                              {"status", std::string(row_status_name(a.status))},
                              {"feedback", a.verdict->feedback},
                              {"message", a.verdict->message}};
            if (a.status == RowStatus::override_mark) j["comment"] = a.comment;
            answers.push_back(std::move(j));
        }
        ordered_json st = {{"student", s.student},
                           {"name", s.name},
                           {"variant", s.variant},
                           {"total", score_json(s.total)},
                           {"max", score_json(s.max)},
                           {"answers", std::move(answers)}};
        if (const KeyVariant* kv = key ? key->find(s.variant) : nullptr) {
            ordered_json working = workings_json(*kv, s.answers, workings);
            if (!working.empty()) st["working"] = std::move(working);
        }
        students.push_back(std::move(st));
    }
    ordered_json problems = ordered_json::array();
    for (const Problem& p : report.problems) {
        ordered_json j = {{"line", p.line}, {"reason", p.reason}, {"student", p.student}, {"question", p.question}, {"answer", p.answer}};
        if (!p.file.empty()) j["file"] = p.file;
        problems.push_back(std::move(j));
    }
    return {{"students", std::move(students)}, {"problems", std::move(problems)}};
}

}  // namespace hamilton
