// Follow-through in exercises in steps: the hand-checked bank (tests/grader/steps_bank.tsv), the
// rules it must keep, and the CSV grading of a key with `ask: steps`.
#include <doctest/doctest.h>

#include "algebra/format.h"
#include "families/steps.h"
#include "key/sheet_key.h"
#include "grader/follow_through.h"
#include "grader/grade.h"
#include "grader/working.h"
#include "grader_support.h"

#include <ginac/ginac.h>
#include <nlohmann/json.hpp>

#include <algorithm>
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
    bool normalise;  ///< the credit column says "normalise" too: follow-through: normalise
    std::string answers, expected, note;

    GradingOptions options() const {
        GradingOptions o = follow(credit);
        o.follow_through_normalise = normalise;
        return o;
    }
};

std::vector<StepsRow> read_steps_bank() {
    std::vector<StepsRow> rows;
    for (const auto& [n, c] : read_tsv("tests/grader/steps_bank.tsv", 6))
        rows.push_back({n, c[0], c[1], std::stod(c[2]), c[2].find("normalise") != std::string::npos, c[3], c[4], c[5]});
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
        const KeyVariant kv = steps_variant(*f, params_of(r.params), r.options());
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
    CHECK(std::count_if(rows.begin(), rows.end(), [](const StepsRow& r) { return r.normalise; }) >= 8);
}

TEST_CASE("follow-through never raises a score above the points, never touches a right answer, only lifts") {
    for (const StepsRow& r : read_steps_bank()) {
        const Family* f = find_family(r.family);
        REQUIRE(f);
        const KeyVariant kv = steps_variant(*f, params_of(r.params), r.options());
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

namespace {

/// Key question q1: the notes' (1,0,0) turned 90° about z, asked in steps, graded by `grading`.
ordered_json point_in_steps_question(const ordered_json& grading) {
    const Family* f = find_family("rotation.point");
    REQUIRE(f);
    const Params params = params_of("point=(1,0,0);axis=(0,0,1);angle=90deg");
    ordered_json q;
    q["id"] = "q1";
    q["family"] = "rotation.point";
    q["params"] = ordered_json::object();
    for (const auto& [n, v] : params) q["params"][n] = v;
    q["points"] = 4;
    q["grading"] = grading;
    q["ask"] = "steps";
    add_answers_json(solve_in_steps(*f, params), q);
    return q;
}

}  // namespace

TEST_CASE("grade: a key with ask: steps and follow-through, graded from the CSV in any row order") {
    const ordered_json q = point_in_steps_question({{"mode", "auto"}, {"follow-through", true}, {"follow-through-credit", 0.5}});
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

namespace {

GradingOptions normalising(double credit) {
    GradingOptions o = follow(credit);
    o.follow_through_normalise = true;
    return o;
}

std::vector<std::string> codes_of(const std::vector<std::pair<std::size_t, GradedAnswer>>& graded) {
    std::vector<std::string> out;
    for (const auto& [qi, a] : graded) out.push_back(first_code(*a.verdict));
    return out;
}

std::vector<double> scores_of(const std::vector<std::pair<std::size_t, GradedAnswer>>& graded) {
    std::vector<double> out;
    for (const auto& [qi, a] : graded) out.push_back(a.score);
    return out;
}

}  // namespace

TEST_CASE("follow-through: normalise follows a q that is not unit as q/|q|; without it nothing follows") {
    const Family* f = find_family("rotation.point");
    REQUIRE(f);
    const Params params = params_of("point=(1,0,0);axis=(0,0,1);angle=90deg");
    // q = 2k: the full-angle k, not normalised. From q/|q| = k: q⁻¹ = −k, q r = k i = j,
    // (q r) q⁻¹ = j(−k) = −i, so r′ = (−1, 0, 0)
    const std::map<std::string, std::string> typed{{"q", "2k"}, {"qinv", "-k"}, {"qr", "j"}, {"point", "(-1,0,0)"}};
    const auto plain = grade_in_steps(steps_variant(*f, params, follow(1)), typed);
    CHECK(codes_of(plain) == std::vector<std::string>{"not-unit", "incorrect", "incorrect", "full-angle"});
    CHECK(scores_of(plain) == std::vector<double>{0, 0, 0, 0});
    const auto normal = grade_in_steps(steps_variant(*f, params, normalising(0.5)), typed);
    CHECK(codes_of(normal) == std::vector<std::string>{"not-unit", "follow-through", "follow-through", "follow-through"});
    CHECK(scores_of(normal) == std::vector<double>{0, 0.5, 0.5, 0.5});
    CHECK(normal[1].second.verdict->message.find("right for your q normalised, q/|q| = k") != std::string::npos);

    // a multiple of the key's own q: q/|q| = ±q, whose later values are the key's (−q accepted),
    // so they are correct with or without normalise; q itself stays not-unit
    for (const GradingOptions& o : {follow(1), normalising(1)}) {
        const auto graded = grade_in_steps(steps_variant(*f, params, o),
                                           {{"q", "-1-k"}, {"qinv", "-sqrt(2)/2 + sqrt(2)/2 k"},
                                            {"qr", "-sqrt(2)/2 i - sqrt(2)/2 j"}, {"point", "(0,1,0)"}});
        CHECK(codes_of(graded) == std::vector<std::string>{"not-unit", "correct", "correct", "correct"});
    }
    // raw work with that q (q⁻¹ = (1 − k)/2, q r = i + j) is not the work with q/|q|: nothing, either way
    for (const GradingOptions& o : {follow(1), normalising(1)}) {
        const auto graded =
            grade_in_steps(steps_variant(*f, params, o), {{"q", "1+k"}, {"qinv", "(1-k)/2"}, {"qr", "i+j"}, {"point", "(0,2,0)"}});
        CHECK(scores_of(graded) == std::vector<double>{0, 0, 0, 0});
    }
    // q = 2 normalises to 1, which rotates nothing; q = 0 has no direction
    for (const char* q : {"2", "0", "-3"}) {
        CAPTURE(q);
        const auto graded =
            grade_in_steps(steps_variant(*f, params, normalising(1)), {{"q", q}, {"qinv", "1"}, {"qr", "i"}, {"point", "(1,0,0)"}});
        CHECK(scores_of(graded) == std::vector<double>{0, 0, 0, 0});
    }
}

TEST_CASE("follow-through: normalise in rotation.triangle and rotation.compose") {
    // triangle: q = 2k (full angle, not unit) → from k: A′ = (−1, 0, 0), B′ = (0, −1, 0), C′ = (0, 0, 1)
    // (C on the axis: the key's too), area √3/2 (the key's: the area never changes)
    const Family* t = find_family("rotation.triangle");
    REQUIRE(t);
    const Params tp = params_of("a=(1,0,0);b=(0,1,0);c=(0,0,1);axis=(0,0,1);angle=90deg");
    const std::map<std::string, std::string> typed{
        {"q", "2k"}, {"A", "(-1,0,0)"}, {"B", "(0,-1,0)"}, {"C", "(0,0,1)"}, {"area", "sqrt(3)/2"}};
    CHECK(scores_of(grade_in_steps(steps_variant(*t, tp, follow(1)), typed)) == std::vector<double>{0, 0, 0, 1, 1});
    const auto normal = grade_in_steps(steps_variant(*t, tp, normalising(1)), typed);
    CHECK(codes_of(normal) == std::vector<std::string>{"not-unit", "follow-through", "follow-through", "correct", "correct"});
    // compose: q₁ = k (180° about z), q₂ = i (180° about x), q = q₂ q₁ = ik = −j. A q₁ of 3j
    // (the wrong axis, not unit) is followed as j: q = i j = k
    const Family* c = find_family("rotation.compose");
    REQUIRE(c);
    const Params cp = params_of("axis1=(0,0,1);angle1=180deg;axis2=(1,0,0);angle2=180deg");
    const std::map<std::string, std::string> ct{{"q1", "3j"}, {"q2", "i"}, {"q", "k"}};
    CHECK(scores_of(grade_in_steps(steps_variant(*c, cp, follow(1)), ct)) == std::vector<double>{0, 1, 0});
    CHECK(codes_of(grade_in_steps(steps_variant(*c, cp, normalising(1)), ct)) ==
          std::vector<std::string>{"not-unit", "correct", "follow-through"});
}

TEST_CASE("working: each part as given, as it should be from the earlier answers, and its mark") {
    const Family* f = find_family("rotation.point");
    REQUIRE(f);
    const KeyVariant kv = steps_variant(*f, params_of("point=(1,0,0);axis=(0,0,1);angle=90deg"), follow(0.5));
    const auto work = [&](const std::map<std::string, std::string>& typed) {
        const auto graded = grade_in_steps(kv, typed);
        std::vector<GradedAnswer> answers;
        for (const auto& [qi, a] : graded) answers.push_back(a);
        const std::vector<Working> w = corrected_workings(kv, answers);
        REQUIRE(w.size() == 1);
        return working_json(w[0]);
    };
    // the full angle in q: k, then −k, j and (−1, 0, 0), each right for k
    const ordered_json w = work({{"q", "k"}, {"qinv", "-k"}, {"qr", "j"}, {"point", "(-1,0,0)"}});
    CHECK(w["exercise"] == "q1");
    REQUIRE(w["parts"].size() == 4);
    const ordered_json& q = w["parts"][0];
    CHECK(q["question"] == "q1.q");
    CHECK(q["given"]["text"] == "k");
    CHECK(q["mark"] == "wrong");
    CHECK(q["feedback"] == ordered_json::array({"full-angle"}));
    CHECK(q["from"] == "key");
    CHECK(q["note"] == "");
    CHECK(q["expected"] == q["key"]);
    CHECK(q["expected"]["text"] == show(Value{Kind::quaternion, {sqrt(GiNaC::ex(2)) / 2, 0, 0, sqrt(GiNaC::ex(2)) / 2}}).text);
    CHECK(!q["steps"].empty());
    const ordered_json& inv = w["parts"][1];
    CHECK(inv["symbol"] == "q⁻¹");
    CHECK(inv["symbol_latex"] == "q^{-1}");
    CHECK(inv["mark"] == "follow-through");
    CHECK(inv["from"] == "yours");
    CHECK(inv["used"] == ordered_json::array({{{"part", "q"}, {"symbol", "q"}, {"text", "k"}, {"latex", "k"}, {"normalised", false}}}));
    CHECK(inv["expected"]["text"] == "-k");
    CHECK(inv["key"]["text"] != inv["expected"]["text"]);
    REQUIRE(inv["steps"].size() == 1);  // q⁻¹ = q̄ for a unit q, with |q|² worked out
    CHECK(inv["steps"][0]["latex"].get<std::string>().find("q^{-1}") != std::string::npos);
    CHECK(inv["steps"][0]["text"].get<std::string>().find("|q|^2") == 0);
    CHECK(w["parts"][2]["expected"]["text"] == "j");
    CHECK(w["parts"][2]["mark"] == "follow-through");
    const ordered_json& point = w["parts"][3];
    CHECK(point["expected"]["text"] == "(-1, 0, 0)");
    CHECK(point["given"]["text"] == "(-1, 0, 0)");
    CHECK(point["used"][0]["part"] == "qr");
    CHECK(point["used"][1]["part"] == "qinv");
    CHECK(point["mark"] == "follow-through");

    // the trivial q = 1: nothing follows, each later part is worked from the key's values and says why
    const ordered_json t = work({{"q", "1"}, {"qinv", "1"}, {"qr", "i"}, {"point", "(1,0,0)"}});
    for (std::size_t i = 1; i < 4; ++i) {
        CAPTURE(i);
        const ordered_json& p = t["parts"][i];
        CHECK(p["from"] == "key");
        CHECK(p["mark"] == "wrong");
        CHECK(p["expected"] == p["key"]);
        CHECK(p["note"].get<std::string>().find("your q = 1 cannot be followed: q = ±1 rotates nothing") == 0);
    }
    CHECK(t["parts"][3]["expected"]["text"] == "(0, 1, 0)");
    // a part not answered, and an unreadable one: no given value, still worked
    const ordered_json m = work({{"q", "sqrt(2)/2 + sqrt(2)/2 k"}, {"qinv", ""}, {"qr", "sqrt(2)/2 i +"}, {"point", "(0,1,0)"}});
    CHECK(m["parts"][0]["mark"] == "right");
    CHECK(m["parts"][1]["given"].is_null());
    CHECK(m["parts"][1]["answer"] == "");
    CHECK(m["parts"][2]["given"].is_null());
    CHECK(m["parts"][2]["answer"] == "sqrt(2)/2 i +");
    CHECK(m["parts"][2]["from"] == "yours");  // q r follows q, which is there
    CHECK(m["parts"][3]["from"] == "key");
    CHECK(m["parts"][3]["note"].get<std::string>().find("you gave no q r to follow") == 0);
    CHECK(m["parts"][3]["mark"] == "right");
}

TEST_CASE("working: a degenerate triangle and the normalised q say where the values came from") {
    const Family* t = find_family("rotation.triangle");
    REQUIRE(t);
    const Params tp = params_of("a=(1,0,0);b=(0,1,0);c=(0,0,1);axis=(0,0,1);angle=90deg");
    const KeyVariant kv = steps_variant(*t, tp, normalising(1));
    const auto work = [&](const std::map<std::string, std::string>& typed) {
        std::vector<GradedAnswer> answers;
        for (const auto& [qi, a] : grade_in_steps(kv, typed)) answers.push_back(a);
        return working_json(corrected_workings(kv, answers).at(0));
    };
    const ordered_json d =
        work({{"q", "sqrt(2)/2 + sqrt(2)/2 k"}, {"A", "(0,1,0)"}, {"B", "(0,1,0)"}, {"C", "(0,1,0)"}, {"area", "0"}});
    const ordered_json& area = d["parts"][4];
    CHECK(area["from"] == "key");
    CHECK(area["note"] == "your earlier answers give area no value");
    CHECK(area["expected"]["text"] == show(Value::scalar(sqrt(GiNaC::ex(3)) / 2)).text);
    CHECK(area["mark"] == "wrong");
    const ordered_json n = work({{"q", "2k"}, {"A", "(-1,0,0)"}, {"B", "(0,-1,0)"}, {"C", "(0,0,1)"}, {"area", "sqrt(3)/2"}});
    CHECK(n["parts"][0]["feedback"] == ordered_json::array({"not-unit"}));
    CHECK(n["parts"][1]["used"][0]["normalised"] == true);
    CHECK(n["parts"][1]["used"][0]["text"] == "k");
    CHECK(n["parts"][1]["expected"]["text"] == "(-1, 0, 0)");
    CHECK(n["parts"][1]["mark"] == "follow-through");
    CHECK(n["parts"][3]["mark"] == "right");
    // the area from A′, B′, C′ by the cross product, as the worked solution does it
    REQUIRE(n["parts"][4]["steps"].size() == 1);
    CHECK(n["parts"][4]["steps"][0]["title"] == "The area of A'B'C' from the cross product");
}

TEST_CASE("grade --json: the report carries each student's working for the follow-through exercises only") {
    const ordered_json q = point_in_steps_question(
        {{"mode", "auto"}, {"follow-through", true}, {"follow-through-credit", 1}, {"follow-through-normalise", true}});
    ordered_json plain = {{"id", "q2"}, {"family", "quaternion.product"}, {"params", {{"p", "i"}, {"q", "j"}}},
                          {"answer", {{"kind", "quaternion"}, {"components", {"0", "0", "0", "1"}}}}};
    ordered_json key = {{"format", "hamilton-key/1"}, {"title", "steps"}, {"variants", ordered_json::array()}};
    key["variants"].push_back({{"variant", 1}, {"questions", ordered_json::array({q, plain})}});
    key["variants"].push_back({{"variant", 2}, {"questions", ordered_json::array({plain})}});
    const AnswerKey k = parse_key(key, "key.json");
    CHECK(k.variants[0].questions[0].options.follow_through_normalise);
    std::istringstream csv("student,variant,question,answer\n"
                           "ann,1,q1.q,2k\nann,1,q1.qinv,-k\nann,1,q1.qr,j\nann,1,q1.point,\"(-1,0,0)\"\nann,1,q2,k\n"
                           "bob,2,q2,k\n");
    const GradeReport report = grade_submissions(k, csv, "subs.csv");
    CHECK(report.students[0].total == 4);  // q not unit, the rest followed from q/|q| = k; q2 right
    const ordered_json j = report_json(report, &k);
    const ordered_json& ann = j["students"][0];
    REQUIRE(ann["working"].size() == 1);
    CHECK(ann["working"][0]["exercise"] == "q1");
    std::vector<std::string> marks;
    for (const auto& p : ann["working"][0]["parts"]) marks.push_back(p["mark"]);
    CHECK(marks == std::vector<std::string>{"wrong", "follow-through", "follow-through", "follow-through"});
    CHECK(!j["students"][1].contains("working"));  // variant 2 has no exercise in steps
    CHECK(!report_json(report).at("students").at(0).contains("working"));  // without the key: the contract's report
}
