// Follow-through in exercises in steps: the hand-checked bank (tests/grader/steps_bank.tsv), the
// rules it must keep, and the CSV grading of a key with `ask: steps`.
#include <doctest/doctest.h>

#include "families/steps.h"
#include "generator/printers.h"
#include "grader/follow_through.h"
#include "grader/grade.h"
#include "grader_support.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <unistd.h>

using namespace hamilton;
using namespace hamilton::test;
using nlohmann::ordered_json;

namespace {

std::string trimmed(const std::string& s) {
    const auto b = s.find_first_not_of(' ');
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(' ') - b + 1);
}

/// "q=k | qinv=-k" → {q: "k", qinv: "-k"} (a value may hold '=': the first one splits).
std::map<std::string, std::string> cells_of(const std::string& text) {
    std::map<std::string, std::string> out;
    std::size_t start = 0;
    for (;;) {
        const std::size_t bar = text.find(" | ", start);
        const std::string item = text.substr(start, bar == std::string::npos ? std::string::npos : bar - start);
        const std::size_t eq = item.find('=');
        REQUIRE_MESSAGE(eq != std::string::npos, "no part= in " << item);
        out[trimmed(item.substr(0, eq))] = trimmed(item.substr(eq + 1));
        if (bar == std::string::npos) break;
        start = bar + 3;
    }
    return out;
}

/// One exercise in steps as the grader's key holds it: a question per part of the chain.
KeyVariant steps_variant(const Family& f, const Params& params, const GradingOptions& options) {
    KeyVariant kv;
    kv.variant = 1;
    for (const ChainStep& s : f.steps().steps) {
        KeyQuestion kq;
        kq.id = "q1." + s.part.name;
        kq.exercise = "q1";
        kq.part = s.part.name;
        kq.prepared = prepare_question(f, params, s.part.name);
        kq.options = options;
        kv.index.emplace(kq.id, kv.questions.size());
        kv.questions.push_back(std::move(kq));
    }
    return kv;
}

/// Every part graded on its own, then follow-through over the student's answers: (index, answer).
std::vector<std::pair<std::size_t, GradedAnswer>> grade_in_steps(const KeyVariant& kv,
                                                                 const std::map<std::string, std::string>& typed) {
    std::vector<std::pair<std::size_t, GradedAnswer>> out;
    for (std::size_t i = 0; i < kv.questions.size(); ++i) {
        const KeyQuestion& kq = kv.questions[i];
        const auto it = typed.find(kq.part);
        REQUIRE_MESSAGE(it != typed.end(), "no answer for part " << kq.part);
        GradedAnswer a;
        a.question = kq.id;
        a.answer = it->second;
        a.max = kq.options.points;
        a.verdict = std::make_shared<const Verdict>(check_answer(*kq.prepared, kq.options, a.answer));
        a.score = a.verdict->score * a.max;
        out.emplace_back(i, std::move(a));
    }
    follow_through_answers(kv, out);
    return out;
}

GradingOptions follow(double credit) {
    GradingOptions o;
    o.follow_through = true;
    o.follow_through_credit = credit;
    return o;
}

struct StepsRow {
    std::size_t line;
    std::string family, params;
    double credit;
    std::string answers, expected, note;
};

std::vector<StepsRow> read_steps_bank() {
    std::vector<StepsRow> rows;
    for (const auto& [n, c] : read_tsv("tests/grader/steps_bank.tsv", 6)) rows.push_back({n, c[0], c[1], std::stod(c[2]), c[3], c[4], c[5]});
    return rows;
}

}  // namespace

TEST_CASE("steps bank: every multi-part case gets its hand-checked codes and scores") {
    const auto rows = read_steps_bank();
    CHECK(rows.size() >= 60);
    std::set<std::string> families, codes;
    for (const StepsRow& r : rows) {
        const Family* f = find_family(r.family);
        REQUIRE_MESSAGE(f, "steps_bank.tsv:" << r.line << ": no family " << r.family);
        families.insert(r.family);
        const KeyVariant kv = steps_variant(*f, params_of(r.params), follow(r.credit));
        const auto graded = grade_in_steps(kv, cells_of(r.answers));
        const auto expected = cells_of(r.expected);
        REQUIRE(expected.size() == graded.size());
        for (const auto& [qi, a] : graded) {
            const std::string& part = kv.questions[qi].part;
            const std::string want = expected.at(part);
            const std::string code = want.substr(0, want.find(':'));
            const double score = std::stod(want.substr(want.find(':') + 1));
            codes.insert(code);
            CHECK_MESSAGE(first_code(*a.verdict) == code, "steps_bank.tsv:" << r.line << " (" << r.note << ") part " << part
                                                                          << " '" << a.answer << "': expected " << code << ", got "
                                                                          << first_code(*a.verdict) << " — " << a.verdict->message);
            CHECK_MESSAGE(a.score == doctest::Approx(score), "steps_bank.tsv:" << r.line << " part " << part << ": score " << a.score);
        }
    }
    for (const char* fam : {"rotation.point", "rotation.compose", "complex.polar", "complex.power", "rotation.triangle"})
        CHECK_MESSAGE(families.count(fam), "no steps case for " << fam);
    for (const char* c : {"follow-through", "not-unit", "correct", "incorrect", "missing", "full-angle"})
        CHECK_MESSAGE(codes.count(c), "no steps case with " << c);
}

TEST_CASE("follow-through never raises a score above the points, never touches a right answer, only lifts") {
    for (const StepsRow& r : read_steps_bank()) {
        const Family* f = find_family(r.family);
        REQUIRE(f);
        const KeyVariant kv = steps_variant(*f, params_of(r.params), follow(r.credit));
        const auto typed = cells_of(r.answers);
        const auto graded = grade_in_steps(kv, typed);
        for (const auto& [qi, a] : graded) {
            const KeyQuestion& kq = kv.questions[qi];
            const Verdict alone = check_answer(*kq.prepared, kq.options, a.answer);
            CHECK(a.score <= a.max);
            CHECK(a.score >= alone.score * a.max);
            if (alone.correct) {
                CHECK(a.verdict->correct);
                CHECK(a.verdict->feedback == alone.feedback);
            }
            if (first_code(*a.verdict) == "follow-through") {
                CHECK(!a.verdict->correct);
                CHECK(a.score == doctest::Approx(r.credit * a.max));
            }
        }
    }
}

TEST_CASE("follow-through: the message names the earlier answers used") {
    const Family* f = find_family("rotation.point");
    REQUIRE(f);
    const KeyVariant kv = steps_variant(*f, params_of("point=(1,0,0);axis=(0,0,1);angle=90deg"), follow(0.5));
    const auto graded = grade_in_steps(kv, {{"q", "k"}, {"qinv", "-k"}, {"qr", "j"}, {"point", "(-1,0,0)"}});
    CHECK(graded[1].second.verdict->message.find("right for your q = k") != std::string::npos);
    CHECK(graded[1].second.verdict->message.find("50% of the marks") != std::string::npos);
    CHECK(graded[3].second.verdict->message.find("your q r = j, q⁻¹ = -k") != std::string::npos);
    CHECK(graded[3].second.verdict->parsed == "(-1, 0, 0)");
}

TEST_CASE("follow-through: an error at each position of the chain is followed from there on") {
    const Family* f = find_family("rotation.point");
    REQUIRE(f);
    const Params params = params_of("point=(1,0,0);axis=(0,0,1);angle=90deg");
    const KeyVariant kv = steps_variant(*f, params, follow(1));
    // the key's chain, and a wrong value at each position with the later parts computed from it
    const std::map<std::string, std::string> key{{"q", "sqrt(2)/2 + sqrt(2)/2 k"}, {"qinv", "sqrt(2)/2 - sqrt(2)/2 k"},
                                                 {"qr", "sqrt(2)/2 i + sqrt(2)/2 j"}, {"point", "(0,1,0)"}};
    const std::vector<std::map<std::string, std::string>> planted{
        {{"q", "k"}, {"qinv", "-k"}, {"qr", "j"}, {"point", "(-1,0,0)"}},
        {{"qinv", "sqrt(2)/2 + sqrt(2)/2 k"}, {"point", "(1,0,0)"}},
        {{"qr", "sqrt(2)/2 i - sqrt(2)/2 j"}, {"point", "(1,0,0)"}},
        {{"point", "(0,0,1)"}}};
    const std::vector<std::string> order{"q", "qinv", "qr", "point"};
    for (std::size_t at = 0; at < planted.size(); ++at) {
        CAPTURE(at);
        std::map<std::string, std::string> typed = key;
        for (const auto& [part, text] : planted[at]) typed[part] = text;
        const auto graded = grade_in_steps(kv, typed);
        for (std::size_t i = 0; i < order.size(); ++i) {
            CAPTURE(order[i]);
            const Verdict& v = *graded[i].second.verdict;
            if (!planted[at].count(order[i])) CHECK(v.correct);                      // untouched: right
            else if (order[i] == order[at]) CHECK(graded[i].second.score == 0);        // the slip itself
            else if (at < 3) CHECK(first_code(v) == "follow-through");                 // built on the slip
        }
        if (at == 3) CHECK(first_code(*graded[3].second.verdict) == "incorrect");     // the last step: nothing to follow
    }
}

TEST_CASE("follow-through: the trivial q = ±1 attempt earns nothing, however consistent") {
    const Family* f = find_family("rotation.point");
    REQUIRE(f);
    const KeyVariant kv = steps_variant(*f, params_of("point=(1,2,3);axis=(1,1,1);angle=120deg"), follow(1));
    for (const char* one : {"1", "-1", "1 + 0i", "(1,0,0,0)"}) {
        CAPTURE(one);
        const std::string minus = std::string(one) == "-1" ? "-1" : "1";
        const auto graded = grade_in_steps(kv, {{"q", one}, {"qinv", minus}, {"qr", std::string(minus == "1" ? "" : "-") + "(i+2j+3k)"},
                                                {"point", "(1,2,3)"}});
        double total = 0;
        for (const auto& [qi, a] : graded) {
            total += a.score;
            CHECK(first_code(*a.verdict) != "follow-through");
        }
        CHECK(total == 0);
    }
}

TEST_CASE("follow-through off: the same chain keeps its plain verdicts") {
    const Family* f = find_family("rotation.point");
    REQUIRE(f);
    const KeyVariant kv = steps_variant(*f, params_of("point=(1,0,0);axis=(0,0,1);angle=90deg"), GradingOptions{});
    const auto graded = grade_in_steps(kv, {{"q", "k"}, {"qinv", "-k"}, {"qr", "j"}, {"point", "(-1,0,0)"}});
    CHECK(first_code(*graded[0].second.verdict) == "full-angle");
    CHECK(first_code(*graded[1].second.verdict) == "incorrect");
    CHECK(first_code(*graded[3].second.verdict) == "full-angle");
    for (const auto& [qi, a] : graded) CHECK(a.score == 0);
}

TEST_CASE("grade: a key with ask: steps and follow-through, graded from the CSV in any row order") {
    const Family* f = find_family("rotation.point");
    REQUIRE(f);
    const Params params = params_of("point=(1,0,0);axis=(0,0,1);angle=90deg");
    ordered_json q;
    q["id"] = "q1";
    q["family"] = "rotation.point";
    q["params"] = ordered_json::object();
    for (const auto& [n, v] : params) q["params"][n] = v;
    q["points"] = 4;
    q["grading"] = {{"mode", "auto"}, {"follow-through", true}, {"follow-through-credit", 0.5}};
    q["ask"] = "steps";
    add_answers_json(solve_in_steps(*f, params), q);
    CHECK(q["parts"]["point"]["depends"] == ordered_json::array({"qr", "qinv"}));
    ordered_json key = {{"format", "hamilton-key/1"}, {"title", "steps"}, {"variants", ordered_json::array()}};
    key["variants"].push_back({{"variant", 1}, {"questions", ordered_json::array({q})}});
    const AnswerKey k = parse_key(key, "key.json");
    REQUIRE(k.variants.at(0).questions.size() == 4);
    CHECK(k.variants[0].questions[0].options.follow_through);
    CHECK(k.variants[0].questions[0].options.follow_through_credit == 0.5);
    // the point first: follow-through must wait for the student's other answers
    std::istringstream csv("student,variant,question,answer\n"
                           "ann,1,q1.point,\"(-1,0,0)\"\n"
                           "ann,1,q1.q,k\n"
                           "ann,1,q1.qinv,-k\n"
                           "ann,1,q1.qr,j\n"
                           "bob,1,q1.q,1\n"
                           "bob,1,q1.qinv,1\n"
                           "bob,1,q1.qr,i\n"
                           "bob,1,q1.point,\"(1,0,0)\"\n");
    const GradeReport report = grade_submissions(k, csv, "subs.csv");
    REQUIRE(report.students.size() == 2);
    const StudentReport& ann = report.students[0];
    CHECK(ann.total == doctest::Approx(1.5));  // 3 parts of 1 point at half credit
    CHECK(ann.max == 4);
    CHECK(first_code(*ann.answers[0].verdict) == "full-angle");
    for (std::size_t i = 1; i < 4; ++i) CHECK(first_code(*ann.answers[i].verdict) == "follow-through");
    CHECK(report.students[1].total == 0);
    CHECK(report.problems.empty());
    // the report CSV writes the held-back answer in its place, with its follow-through
    std::ostringstream out;
    write_report_csv(report, out);
    CHECK(out.str().find("ann,,1,q1.point,2,\"(-1,0,0)\",\"(-1, 0, 0)\",0.5,1,false,graded,follow-through,") != std::string::npos);
    CHECK(out.str().find("ann,,1,TOTAL,,,,1.5,4,,total,,") != std::string::npos);
    CHECK(out.str().find("bob,,1,TOTAL,,,,0,4,,total,,") != std::string::npos);
}
