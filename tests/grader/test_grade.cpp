// Grading a class: key.json, the submissions CSV (BOM, CRLF, quotes, bad rows, duplicates), the reports.
#include <doctest/doctest.h>

#include "key/sheet_key.h"
#include "grader/cells.h"
#include "grader/grade.h"
#include "grader_support.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>

using namespace hamilton;
using namespace hamilton::test;
using nlohmann::ordered_json;

namespace {

ordered_json question(const std::string& id, const std::string& family, const std::string& params,
                      ordered_json grading = {{"mode", "auto"}}, double points = 1) {
    const Family* f = find_family(family);
    REQUIRE(f);
    const Params p = params_of(params);
    ordered_json q;
    q["id"] = id;
    q["family"] = family;
    q["params"] = ordered_json::object();
    for (const auto& [n, v] : p) q["params"][n] = v;
    q["points"] = points;
    q["grading"] = std::move(grading);
    add_answers_json(f->solve(p), q);
    return q;
}

/// Two variants: q1 a product, q2 a triangle with parts, q3 a polar form graded exactly (2 points).
ordered_json small_key() {
    ordered_json key;
    key["format"] = "hamilton-key/1";
    key["title"] = "test sheet";
    key["seed"] = 1;
    key["variants"] = ordered_json::array();
    const char* products[] = {"p=2+3i+k;q=4+2i+3j", "p=1+i;q=1+j"};
    const char* polars[] = {"z=1+i", "z=-1-i"};
    for (int v = 0; v < 2; ++v) {
        ordered_json qs = ordered_json::array();
        qs.push_back(question("q1", "quaternion.product", products[v]));
        qs.push_back(question("q2", "rotation.triangle", "a=(1,0,0);b=(0,1,0);c=(0,0,1);axis=(0,0,1);angle=90deg"));
        qs.push_back(question("q3", "complex.polar", polars[v], {{"mode", "exact"}}, 2));
        key["variants"].push_back({{"variant", v + 1}, {"questions", qs}});
    }
    return key;
}

const AnswerKey& the_key() {
    static const AnswerKey key = parse_key(small_key(), "key.json");
    return key;
}

GradeReport run(const std::string& csv) {
    std::istringstream in(csv);
    return grade_submissions(the_key(), in, "subs.csv");
}

const StudentReport* student(const GradeReport& r, const std::string& name, long variant = 1) {
    for (const auto& s : r.students)
        if (s.student == name && s.variant == variant) return &s;
    return nullptr;
}

const GradedAnswer* answer(const StudentReport& s, const std::string& q) {
    for (const auto& a : s.answers)
        if (a.question == q) return &a;
    return nullptr;
}

bool has_problem(const GradeReport& r, std::size_t line, const std::string& fragment) {
    for (const auto& p : r.problems)
        if (p.line == line && p.reason.find(fragment) != std::string::npos) return true;
    return false;
}

const char* kHeader = "student,variant,question,answer\n";

}  // namespace

TEST_CASE("key: parts become id.part questions sharing the exercise's points") {
    const AnswerKey& key = the_key();
    REQUIRE(key.variants.size() == 2);
    const KeyVariant* v = key.find(1);
    REQUIRE(v);
    std::vector<std::string> ids;
    for (const auto& q : v->questions) ids.push_back(q.id);
    CHECK(ids == std::vector<std::string>{"q1", "q2.A", "q2.B", "q2.C", "q2.area", "q3"});
    CHECK(v->questions[1].options.points == doctest::Approx(0.25));
    CHECK(v->questions[5].options.points == 2);
    CHECK(v->questions[5].options.mode == GradingMode::exact);
    CHECK(key.find(3) == nullptr);
}

TEST_CASE("key: errors name the file and the field") {
    auto fails_with = [](ordered_json k, const std::string& fragment) {
        try {
            parse_key(k, "key.json");
            FAIL_CHECK("accepted a bad key; expected " << fragment);
        } catch (const InputError& e) {
            CHECK_MESSAGE(std::string(e.what()).find(fragment) != std::string::npos, e.what());
            CHECK(std::string(e.what()).rfind("key.json: ", 0) == 0);
        }
    };
    ordered_json k = small_key();
    k["format"] = "hamilton-key/2";
    fails_with(k, "format");
    k = small_key();
    k["variants"][0]["questions"][1]["family"] = "quaternion.nonsense";
    fails_with(k, "variants[0].questions[1].family: unknown family");
    k = small_key();
    k["variants"][1]["questions"][0]["params"]["p"] = "2+3i+";
    fails_with(k, "variants[1].questions[0].params.p");
    k = small_key();
    k["variants"][0]["questions"][0]["grading"]["mode"] = "fuzzy";
    fails_with(k, "variants[0].questions[0].grading.mode");
    k = small_key();
    k["variants"][0]["questions"][0].erase("answer");
    fails_with(k, "variants[0].questions[0]: expected \"answer\" or \"parts\"");
    k = small_key();
    k["variants"][1]["variant"] = 1;
    fails_with(k, "variants[1].variant: variant 1 appears twice");
    // points: the spec's rule, (0, 1000], for a question and for a part (-5 was accepted)
    k = small_key();
    k["variants"][0]["questions"][0]["points"] = -5;
    fails_with(k, "variants[0].questions[0].points: must be a number of points in (0, 1000]");
    k = small_key();
    k["variants"][0]["questions"][0]["points"] = 0;
    fails_with(k, "variants[0].questions[0].points");
    k = small_key();
    k["variants"][0]["questions"][1]["parts"]["A"]["points"] = -5;
    fails_with(k, "variants[0].questions[1].parts.A.points: must be a number of points in (0, 1000]");
    fails_with(ordered_json::array(), "top level");
}

TEST_CASE("key: a question without a family is graded against its answer components") {
    ordered_json k = {{"format", "hamilton-key/1"},
                      {"variants",
                       {{{"variant", 1},
                         {"questions",
                          {{{"id", "x"}, {"answer", {{"kind", "quaternion"}, {"components", {"1/2", "sqrt(3)/2", "0", "0"}}}}}}}}}}};
    const AnswerKey key = parse_key(k, "key.json");
    const KeyQuestion& q = key.variants[0].questions[0];
    CHECK(check_answer(*q.prepared, q.options, "(1 + sqrt(3) i)/2").correct);
    CHECK_FALSE(check_answer(*q.prepared, q.options, "(1 - sqrt(3) i)/2").correct);
}

TEST_CASE("grade: every question of a student's variant is graded; the unsubmitted are missing") {
    const GradeReport r = run(std::string(kHeader) +
                              "ann,1,q1,2+13i+8j+13k\n"
                              "ann,1,q2.A,\"(0,1,0)\"\n"
                              "ann,1,q2.area,sqrt(3)/2\n"
                              "ann,1,q3,sqrt(2) cis(pi/4)\n"
                              "bob,2,q1,1+i+j-k\n");
    CHECK(r.problems.empty());
    REQUIRE(r.students.size() == 2);
    const StudentReport* ann = student(r, "ann");
    REQUIRE(ann);
    CHECK(ann->answers.size() == 6);
    CHECK(ann->total == doctest::Approx(1 + 0.25 + 0.25 + 2));
    CHECK(ann->max == doctest::Approx(4));
    const GradedAnswer* b = answer(*ann, "q2.B");
    REQUIRE(b);
    CHECK(b->verdict->feedback[0] == "missing");
    CHECK(b->line == 0);
    CHECK(answer(*ann, "q2.A")->line == 3);
    const StudentReport* bob = student(r, "bob", 2);
    REQUIRE(bob);
    CHECK(answer(*bob, "q1")->verdict->feedback[0] == "order-reversed");
    CHECK(bob->total == 0);
}

TEST_CASE("grade: BOM, CRLF, quoted commas and quotes are read as RFC 4180 says") {
    const GradeReport r = run("\xEF\xBB\xBFstudent,variant,question,answer\r\n"
                              "\"Smith, Ann\",1,q2.A,\"(0, 1, 0)\"\r\n"
                              "\"O\"\"Neil\",1,q1,\"2 + 13i + 8j + 13k\"\r\n");
    CHECK(r.problems.empty());
    REQUIRE(r.students.size() == 2);
    CHECK(r.students[0].student == "Smith, Ann");
    CHECK(answer(r.students[0], "q2.A")->verdict->correct);
    CHECK(answer(r.students[0], "q2.A")->line == 2);
    CHECK(r.students[1].student == "O\"Neil");
    CHECK(answer(r.students[1], "q1")->verdict->correct);
    CHECK(answer(r.students[1], "q1")->line == 3);
}

TEST_CASE("grade: line numbers count embedded newlines and blank lines") {
    const GradeReport r = run(std::string(kHeader) +
                              "ann,1,q1,\"2 + 13i\n+ 8j + 13k\"\n"
                              "\n"
                              "ann,1,q9,1\n");
    CHECK(answer(*student(r, "ann"), "q1")->verdict->correct);
    CHECK(answer(*student(r, "ann"), "q1")->line == 2);
    CHECK(has_problem(r, 5, "question \"q9\" is not in variant 1"));
}

TEST_CASE("grade: bad rows are problems with their line, never dropped silently") {
    const GradeReport r = run(std::string(kHeader) +
                              "ann,1,q1\n"                      // 2: three cells
                              "ann,1,q1,1,extra\n"              // 3: five cells
                              "ann,7,q1,1\n"                    // 4: unknown variant
                              "ann,x,q1,1\n"                    // 5: not a number
                              "ann,1,q42,1\n"                   // 6: unknown question
                              ",1,q1,1\n"                       // 7: no student
                              "ann,1,q1,\"2+13i\xff\"\n"        // 8: invalid UTF-8
                              "ann,1,Q1,2+13i+8j+13k\n");       // 9: fine (ids match case-insensitively)
    CHECK(has_problem(r, 2, "expected 4 cells"));
    CHECK(has_problem(r, 3, "found 5"));
    CHECK(has_problem(r, 4, "variant 7 is not in the key"));
    CHECK(has_problem(r, 5, "not a variant number"));
    CHECK(has_problem(r, 6, "q42"));
    CHECK(has_problem(r, 7, "no student"));
    CHECK(has_problem(r, 8, "UTF-8"));
    CHECK(r.problems.size() == 7);
    REQUIRE(r.students.size() == 1);
    CHECK(answer(r.students[0], "q1")->verdict->correct);
}

TEST_CASE("grade: for duplicate rows the first answer counts and the later ones are problems") {
    const GradeReport r = run(std::string(kHeader) +
                              "ann,1,q1,2+13i+8j+13k\n"
                              "ann,1,q1,2\n"
                              "ann,1,q1,1\n");
    CHECK(has_problem(r, 3, "on line 2: the first answer counts"));
    CHECK(has_problem(r, 4, "on line 2: the first answer counts"));
    CHECK(r.problems.size() == 2);
    const GradedAnswer* a = answer(*student(r, "ann"), "q1");
    CHECK(a->verdict->correct);
    CHECK(a->line == 2);
    // the same name in another variant is another student
    const GradeReport s = run(std::string(kHeader) + "ann,1,q1,1\nann,2,q1,1\n");
    CHECK(s.problems.empty());
    CHECK(s.students.size() == 2);
}

TEST_CASE("grade: the header must be student,variant,question,answer") {
    CHECK_THROWS_AS(run("name,variant,question,answer\nann,1,q1,1\n"), InputError);
    CHECK_THROWS_AS(run(""), InputError);
    CHECK_THROWS_AS(run("student,variant,question\n"), InputError);
    CHECK_NOTHROW(run("Student, Variant ,QUESTION,answer\r\n"));
    try {
        run("name,variant,question,answer\n");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()).rfind("subs.csv: line 1: the header", 0) == 0);
    }
    // an unterminated quote is no silent swallow of the rest of the file: it is a problem row
    const GradeReport u = run(std::string(kHeader) + "ann,1,q1,\"2+13i\n");
    CHECK(has_problem(u, 2, "never closed"));
}

TEST_CASE("grade: a file without a final newline keeps its last row") {
    const GradeReport r = run(std::string(kHeader) + "ann,1,q1,2+13i+8j+13k");
    CHECK(answer(*student(r, "ann"), "q1")->verdict->correct);
    CHECK(answer(*student(r, "ann"), "q1")->line == 2);
}

TEST_CASE("report: CSV cells are quoted and neutralised; totals follow each student") {
    const GradeReport r = run(std::string(kHeader) + "\"=cmd|' /C calc'!A0\",1,q1,-2+13i+8j+13k\n");
    std::ostringstream out;
    write_report_csv(r, out);
    const std::string csv = out.str();
    CHECK(csv.rfind("student,name,variant,question,line,answer,parsed,score,max,correct,status,feedback,message\r\n", 0) == 0);
    CHECK(csv.find("'=cmd|' /C calc'!A0,,1,q1,2,'-2+13i+8j+13k,'-2 + 13*i + 8*j + 13*k,0,1,false,graded,sign-error,") != std::string::npos);
    CHECK(csv.find("'=cmd|' /C calc'!A0,,1,TOTAL,,,,0,4,,total,,\r\n") != std::string::npos);
    CHECK(csv.find(",q2.B,,,,0,0.25,false,graded,missing,No answer was given.\r\n") != std::string::npos);
    CHECK(csv_cell("a,b") == "\"a,b\"");
    CHECK(csv_cell("say \"hi\"") == "\"say \"\"hi\"\"\"");
    CHECK(csv_cell("+1") == "'+1");
    CHECK(csv_cell("@x") == "'@x");
    CHECK(csv_cell("plain") == "plain");
}

TEST_CASE("report: written through a temporary file, nothing left behind") {
    const GradeReport r = run(std::string(kHeader) + "ann,1,q1,2+13i+8j+13k\n");
    const auto dir = std::filesystem::temp_directory_path() / "hamilton-grader-test";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "report.csv").string();
    write_report_file(r, path);
    std::size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        ++files;
        CHECK(e.path().filename() == "report.csv");
    }
    CHECK(files == 1);
    write_report_file(r, (dir / "new-dir" / "report.csv").string());  // folders on the way are made
    CHECK(std::filesystem::is_regular_file(dir / "new-dir" / "report.csv"));
    CHECK_THROWS(write_report_file(r, (dir / "new-dir").string()));  // a folder is no report file
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
        CHECK(e.path().filename().string().find(".hamilton-") == std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("report: JSON as in CONTRACT.md") {
    const GradeReport r = run(std::string(kHeader) + "ann,1,q1,2+13i+8j+13k\nann,9,q1,1\n");
    const ordered_json j = report_json(r);
    REQUIRE(j["students"].size() == 1);
    const auto& s = j["students"][0];
    CHECK(s["student"] == "ann");
    CHECK(s["variant"] == 1);
    CHECK(s["total"] == 1);
    CHECK(s["max"] == 4);
    CHECK(s["answers"][0]["question"] == "q1");
    CHECK(s["answers"][0]["correct"] == true);
    CHECK(s["answers"][0]["feedback"] == ordered_json::array({"correct"}));
    CHECK(s["answers"][1]["score"] == 0);
    CHECK(j["problems"][0]["line"] == 3);
    CHECK(j["problems"][0]["reason"].get<std::string>().find("variant 9") != std::string::npos);
}

TEST_CASE("report: JSON scores are integers when whole, else rounded to 6 decimals") {
    CHECK(score_json(2).is_number_integer());
    CHECK(score_json(2) == 2);
    CHECK(score_json(3 - 1e-12).is_number_integer());  // float noise in a sum of shares
    CHECK(score_json(1.0 / 3) == 0.333333);
    CHECK(score_json(0.25) == 0.25);
}

TEST_CASE("grade: a class of 300 students × 20 answers is graded in full, with no problem rows") {
    // speed is a benchmark (docs/PERFORMANCE.md), not an assertion: the time is only reported
    // a 20-question key over 3 variants, answered with a realistic spread of typed forms
    ordered_json key = {{"format", "hamilton-key/1"}, {"variants", ordered_json::array()}};
    const std::vector<std::pair<std::string, std::string>> exercises = {
        {"quaternion.product", "p=2+3i+k;q=4+2i+3j"}, {"quaternion.inverse", "q=1+2i-3j+4k"},
        {"rotation.point", "point=(1,2,3);axis=(1,1,1);angle=120deg"}, {"complex.polar", "z=-3+6i"},
        {"rotation.quaternion", "axis=(0,0,1);angle=90deg"}};
    const std::vector<std::vector<std::string>> typed = {
        {"2+13i+8j+13k", "(4+2i+3j)(2+3i+k)", "2+13i+8j-13k", "(2,13,8,13)", ""},
        {"(1-2i+3j-4k)/30", "1-2i+3j-4k", "0.0333-0.0667i+0.1j-0.133k", "1/30(1-2i+3j-4k)", "oops("},
        {"(3,1,2)", "(2,3,1)", "3i+j+2k", "(3.000,1.000,2.000)", "(1,2,3)"},
        {"3sqrt(5) cis(pi-atan(2))", "6.708 cis(2.034)", "-3+6i", "3sqrt(5) cis(atan(2))", "45 cis(2)"},
        {"sqrt(2)/2+sqrt(2)/2 k", "(1+k)/sqrt(2)", "k", "0.7071+0.7071k", "-sqrt(2)/2-sqrt(2)/2 k"}};
    for (int v = 1; v <= 3; ++v) {
        ordered_json qs = ordered_json::array();
        for (int n = 0; n < 20; ++n) {
            const auto& [family, params] = exercises[static_cast<std::size_t>(n % 5)];
            qs.push_back(question("q" + std::to_string(n + 1), family, params));
        }
        key["variants"].push_back({{"variant", v}, {"questions", qs}});
    }
    const AnswerKey k = parse_key(key, "key.json");
    std::string csv = kHeader;
    for (int s = 0; s < 300; ++s)
        for (int n = 0; n < 20; ++n) {
            const std::string& t = typed[static_cast<std::size_t>(n % 5)][static_cast<std::size_t>((s * 7 + n) % 5)];
            csv += "student" + std::to_string(s) + "," + std::to_string(s % 3 + 1) + ",q" + std::to_string(n + 1) + ",\"" + t + "\"\n";
        }
    const auto t0 = std::chrono::steady_clock::now();
    std::istringstream in(csv);
    const GradeReport r = grade_submissions(k, in, "subs.csv");
    std::ostringstream out;
    write_report_csv(r, out);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    MESSAGE("graded 6000 answers in " << seconds << " s");
    CHECK(r.students.size() == 300);
    CHECK(r.problems.empty());
    std::size_t answers = 0;
    for (const auto& st : r.students) answers += st.answers.size();
    CHECK(answers == 6000);
}

TEST_CASE("grade: an unbalanced quote costs its row only; the rows after it are graded") {
    const GradeReport r = run(std::string(kHeader) +
                              "ann,1,q1,2+13i+8j+13k\n"      // 2: fine
                              "bob,1,q1,\"(2, 13, 8\n"        // 3: the quote is never closed
                              "cy,1,q1,2+13i+8j+13k\n");      // 4: graded all the same
    CHECK(has_problem(r, 3, "never closed"));
    CHECK(r.problems.size() == 1);
    REQUIRE(student(r, "cy") != nullptr);
    CHECK(answer(*student(r, "cy"), "q1")->verdict->correct);
    CHECK(answer(*student(r, "ann"), "q1")->verdict->correct);
    CHECK(student(r, "bob") == nullptr);
}
