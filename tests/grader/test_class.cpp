// A class end to end: a roster key (no variant column), blank rows that do not block an
// answer, problem rows in the report, overrides, the gradebook and the summary.
#include <doctest/doctest.h>

#include "key/sheet_key.h"
#include "grader/cells.h"
#include "grader/grade.h"
#include "generator/class_summary.h"
#include "grader/summary.h"
#include "grader_support.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace hamilton;
using namespace hamilton::test;
using nlohmann::ordered_json;
namespace fs = std::filesystem;

namespace {

ordered_json product_question(const std::string& id, const std::string& p, const std::string& q, double points) {
    const Family* f = find_family("quaternion.product");
    REQUIRE(f);
    ordered_json j = {{"id", id}, {"family", "quaternion.product"}, {"params", {{"p", p}, {"q", q}}}, {"points", points},
                      {"grading", {{"mode", "auto"}}}};
    add_answers_json(f->solve({{"p", p}, {"q", q}}), j);
    return j;
}

/// Two variants of two products (q1: 2 points, q2: 1), and a roster: ann and cy on variant 1, bo on 2.
const AnswerKey& roster_key() {
    static const AnswerKey key = [] {
        ordered_json k = {{"format", "hamilton-key/1"}, {"title", "class test"}, {"seed", 3}};
        k["variants"] = ordered_json::array();
        k["variants"].push_back({{"variant", 1},
                                 {"questions", {product_question("q1", "2+3i+k", "4+2i+3j", 2), product_question("q2", "i", "j", 1)}}});
        k["variants"].push_back({{"variant", 2},
                                 {"questions", {product_question("q1", "1+i", "1+j", 2), product_question("q2", "j", "k", 1)}}});
        k["students"] = {{{"student", "ann"}, {"name", "Ann A"}, {"variant", 1}},
                         {{"student", "bo"}, {"name", "Bo B"}, {"variant", 2}},
                         {{"student", "cy"}, {"name", "Cy C"}, {"variant", 1}}};
        return parse_key(k, "key.json");
    }();
    return key;
}

GradeReport grade_text(const std::string& csv) {
    std::istringstream in(csv);
    return grade_submissions(roster_key(), in, "subs.csv");
}

const GradedAnswer& answer_of(const GradeReport& r, const std::string& student, const std::string& q) {
    for (const auto& s : r.students)
        if (s.student == student)
            for (const auto& a : s.answers)
                if (a.question == q) return a;
    FAIL("no answer " << student << " " << q);
    throw 0;
}

fs::path scratch_file(const std::string& name, const std::string& content) {
    const fs::path dir = fs::temp_directory_path() / "hamilton-test-class";
    fs::create_directories(dir);
    std::ofstream(dir / name) << content;
    return dir / name;
}

}  // namespace

TEST_CASE("class: with a roster key the variant column may go; every student is listed in class order") {
    // q1 of variant 1 is 2 + 13i + 8j + 13k; q2 is ij = k; variant 2: (1 + i)(1 + j) = 1 + i + j + k, jk = i
    const GradeReport r = grade_text("student,question,answer\nbo,q1,1+i+j+k\nann,q2,k\nann,q1,2+13i+8j+13k\n");
    REQUIRE(r.students.size() == 3);
    CHECK(r.students[0].student == "ann");
    CHECK(r.students[0].name == "Ann A");
    CHECK(r.students[1].student == "bo");
    CHECK(r.students[1].variant == 2);
    CHECK(r.students[2].student == "cy");  // answered nothing: still listed, all missing
    CHECK(r.students[0].total == 3);
    CHECK(r.students[1].total == 2);
    CHECK(r.students[2].total == 0);
    CHECK(answer_of(r, "cy", "q1").verdict->feedback == std::vector<std::string>{"missing"});
    CHECK(r.problems.empty());
}

TEST_CASE("class: a roster key makes a stranger, a wrong variant and an empty variant what they should be") {
    const GradeReport r = grade_text("student,variant,question,answer\nzed,1,q1,1\nbo,1,q1,1\nann,,q2,k\n");
    REQUIRE(r.problems.size() == 2);
    CHECK(r.problems[0].line == 2);
    CHECK(r.problems[0].reason == "student \"zed\" is not on the key's roster");
    CHECK(r.problems[1].reason == "variant 1 is not \"bo\"'s: their sheet is variant 2");
    CHECK(r.problems[1].student == "bo");
    CHECK(answer_of(r, "ann", "q2").verdict->correct);  // an empty variant is the student's own
}

TEST_CASE("class: a blank row does not block the real answer that follows it (regression)") {
    const GradeReport r = grade_text("student,question,answer\nann,q1,\nann,q1,2+13i+8j+13k\nann,q1,\n");
    CHECK(answer_of(r, "ann", "q1").verdict->correct);
    CHECK(answer_of(r, "ann", "q1").line == 3);
    CHECK(r.problems.empty());
    // two real answers: the first counts and the second is a problem row
    const GradeReport twice = grade_text("student,question,answer\nann,q1,1\nann,q1,2+13i+8j+13k\n");
    CHECK_FALSE(answer_of(twice, "ann", "q1").verdict->correct);
    REQUIRE(twice.problems.size() == 1);
    CHECK(twice.problems[0].line == 3);
}

TEST_CASE("class: without a roster the header needs its variant column") {
    const AnswerKey plain = [] {
        ordered_json k = {{"format", "hamilton-key/1"}, {"title", "t"}, {"seed", 1}};
        k["variants"] = {{{"variant", 1}, {"questions", {product_question("q1", "i", "j", 1)}}}};
        return parse_key(k, "key.json");
    }();
    std::istringstream in("student,question,answer\nann,q1,k\n");
    CHECK_THROWS_WITH_AS(grade_submissions(plain, in, "subs.csv"),
                         "subs.csv: line 1: the header has no variant column, and the key has no roster to find each "
                         "student's variant: expected student,variant,question,answer",
                         InputError);
}

TEST_CASE("class: overrides replace a score, mark the row, move the total; bad rows are problems or errors") {
    GradeReport r = grade_text("student,question,answer\nann,q1,1\nbo,q1,1+i+j+k\n");
    const fs::path ok = scratch_file("ov.csv", "student,question,score,comment\nann,Q1,1.5,\"method right, slip at the end\"\nnobody,q1,1,\nbo,q9,1,\n");
    apply_overrides(r, ok.string());
    const GradedAnswer& a = answer_of(r, "ann", "q1");
    CHECK(a.score == 1.5);
    CHECK(a.status == RowStatus::override_mark);
    CHECK(a.comment == "method right, slip at the end");
    CHECK(r.students[0].total == 1.5);
    REQUIRE(r.problems.size() == 2);
    CHECK(r.problems[0].reason == "override for student \"nobody\", who is not in the report");
    CHECK(r.problems[1].reason == "override for question \"q9\", which is not in \"bo\"'s variant");
    std::ostringstream csv;
    write_report_csv(r, csv);
    CHECK(csv.str().find("ann,Ann A,1,q1,2,1,1,1.5,2,false,override,incorrect,\"method right, slip at the end\"") != std::string::npos);

    GradeReport again = grade_text("student,question,answer\nann,q1,1\n");
    const fs::path high = scratch_file("high.csv", "student,question,score,comment\nann,q1,5,\n");
    CHECK_THROWS_WITH_AS(apply_overrides(again, high.string()), (high.string() + ":2: the score 5 is outside [0, 2] for q1").c_str(), InputError);
    const fs::path twice = scratch_file("twice.csv", "student,question,score,comment\nann,q1,1,\nann,q1,2,\n");
    CHECK_THROWS_WITH_AS(apply_overrides(again, twice.string()), (twice.string() + ":3: a second override for \"ann\" q1").c_str(), InputError);
    const fs::path word = scratch_file("word.csv", "student,question,score,comment\nann,q1,lots,\n");
    CHECK_THROWS_WITH_AS(apply_overrides(again, word.string()), (word.string() + ":2: the score \"lots\" is not a number").c_str(), InputError);
}

TEST_CASE("class: the gradebook has one row per student in roster order, in Moodle's CSV import shape") {
    const GradeReport r = grade_text("student,question,answer\ncy,q2,k\nann,q1,2+13i+8j+13k\n");
    std::ostringstream out;
    write_gradebook_csv(r, out);
    // a header of identifier, name, totals and one column per grade item; numbers only below it
    CHECK(out.str() == "student,name,total,max,q1,q2\r\n"
                       "ann,Ann A,2,3,2,0\r\n"
                       "bo,Bo B,0,3,0,0\r\n"
                       "cy,Cy C,1,3,0,1\r\n");
}

TEST_CASE("class: a roster's emails go from the key into the gradebook, for an LMS that maps by email (issue 24)") {
    ordered_json k = {{"format", "hamilton-key/1"}, {"title", "emails"}, {"seed", 3}};
    k["variants"] = ordered_json::array();
    k["variants"].push_back({{"variant", 1}, {"questions", {product_question("q1", "i", "j", 1)}}});
    k["students"] = {{{"student", "ann"}, {"name", "Ann A"}, {"email", "ann@uni.example"}, {"variant", 1}},
                     {{"student", "bo"}, {"name", "Bo B"}, {"variant", 1}}};
    const AnswerKey key = parse_key(k, "key.json");
    std::istringstream in("student,question,answer\nann,q1,k\n");
    std::ostringstream out;
    write_gradebook_csv(grade_submissions(key, in, "subs.csv"), out);
    CHECK(out.str() == "student,name,email,total,max,q1\r\n"
                       "ann,Ann A,ann@uni.example,1,1,1\r\n"
                       "bo,Bo B,,0,1,0\r\n");
}

TEST_CASE("class: the gradebook keeps ids as they are, for the LMS to map, and neutralises names") {
    GradeReport r;
    StudentReport s;
    s.student = "-s1";  // an id an LMS holds: '-s1 would match nobody
    s.name = "=HYPERLINK(\"x\")";
    s.total = 1;
    s.max = 2;
    GradedAnswer a;
    a.question = "+q1";
    a.score = 1;
    a.max = 2;
    s.answers.push_back(a);
    r.students.push_back(s);
    std::ostringstream out;
    write_gradebook_csv(r, out);
    CHECK(out.str() == "student,name,total,max,+q1\r\n"
                       "-s1,\"'=HYPERLINK(\"\"x\"\")\",1,2,1\r\n");
    CHECK(csv_id_cell("@id") == "@id");
    CHECK(csv_id_cell("a,b") == "\"a,b\"");
}

TEST_CASE("class: the summary counts answers, scores and feedback per question, and the wrong answers typed most") {
    // q1: ann right (2), bo wrong twice over... each student once: bo 1 (wrong), cy 1 (wrong); q2: nobody
    const GradeReport r = grade_text("student,question,answer\nann,q1,2+13i+8j+13k\nbo,q1,1\ncy,q1,1\n");
    const auto s = summarise(r);
    REQUIRE(s.size() == 2);
    CHECK(s[0].question == "q1");
    CHECK(s[0].students == 3);
    CHECK(s[0].answered == 3);
    CHECK(s[0].mean_score == doctest::Approx(2.0 / 3));
    CHECK(s[0].share_correct == doctest::Approx(1.0 / 3));
    REQUIRE(s[0].common_wrong.size() == 1);
    CHECK(s[0].common_wrong[0] == std::pair<std::string, std::size_t>{"1", 2});
    CHECK(s[0].score_bins == std::vector<std::size_t>{2, 0, 0, 0, 1});
    CHECK(s[1].answered == 0);
    std::ostringstream csv;
    write_summary_csv(s, csv);
    CHECK(csv.str().rfind("question,students,answered,mean_score,max,share_correct,", 0) == 0);
    CHECK(csv.str().find("q1,3,3,0.6667,2,0.3333,") != std::string::npos);
    // a student's text reaches the PDF escaped
    const GradeReport hostile = grade_text("student,question,answer\nann,q1,\\input{/etc/passwd}\n");
    const std::string tex = class_summary_latex(summary_json(summarise(hostile), "t"));
    CHECK(tex.find("\\input{/etc") == std::string::npos);
    CHECK(tex.find("\\textbackslash{}input") != std::string::npos);
}
