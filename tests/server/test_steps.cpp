// Exercises in steps in `hamilton serve`: follow-through from the stored earlier answers, the
// working corrected on the solution, and one class scored alike by `grade` and by serve.
#include "server_fixture.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

using namespace hamilton;
using namespace hamilton::test;
using nlohmann::json;

namespace {

const char* kPointSpec = R"yaml(title: Steps served
seed: 11
exercises:
  - id: p1
    family: rotation.point
    params: {point: "(1,0,0)", axis: "(0,0,1)", angle: 90deg}
    points: 4
    ask: steps
    follow-through: true
    follow-through-credit: 0.5
serve: {mode: assignment, attempts: 3, penalty: 0, solutions: after-attempt}
)yaml";

const char* kKeyQ = "sqrt(2)/2 + sqrt(2)/2 k";

/// The part of a question in /api/exercises.
json part_of(const json& exercises, const std::string& question) {
    for (const json& e : exercises.at("exercises"))
        for (const json& p : e.at("parts"))
            if (p.at("id") == question) return p;
    FAIL("no part " << question);
    return {};
}

}  // namespace

TEST_CASE("serve: follow-through from the stored earlier answers, as they stand when each attempt is made") {
    ServedCourse c("steps-order", {}, kPointSpec);
    Browser b(c.port);
    b.login(c.student_path(0));
    // q r before any q: nothing to follow yet
    const json early = json_of(b.answer("p1.qr", "j"));
    CHECK(early.at("feedback") == json::array({"incorrect"}));
    CHECK(early.at("score") == 0);
    CHECK(json_of(b.answer("p1.q", "k")).at("feedback") == json::array({"full-angle"}));
    // now q = k stands: q r = k i = j is right for it
    const json later = json_of(b.answer("p1.qr", "j"));
    CHECK(later.at("feedback") == json::array({"follow-through"}));
    CHECK(later.at("correct") == false);
    CHECK(later.at("score") == 0.5);
    CHECK(later.at("message") == "Not the key's answer, but right for your q = k: follow-through (50% of the marks).");
    CHECK(later.at("attempts_left") == 1);
    // q put right afterwards: the follow-through attempt keeps its verdict, and a q⁻¹ of −k now
    // follows nothing (the standing q is the key's)
    CHECK(json_of(b.answer("p1.q", kKeyQ)).at("correct") == true);
    const json inv = json_of(b.answer("p1.qinv", "-k"));
    CHECK(inv.at("feedback") == json::array({"incorrect"}));
    const json ex = json_of(b.get("/api/exercises"));
    CHECK(part_of(ex, "p1.q").at("score") == 1);
    CHECK(part_of(ex, "p1.qr").at("score") == 0.5);  // the best attempt counts
    CHECK(part_of(ex, "p1.qinv").at("score") == 0);
    std::vector<std::string> qr_codes;
    const json attempts = json_of(b.get("/api/attempts"));
    for (const json& a : attempts.at("attempts"))
        if (a.at("question") == "p1.qr") qr_codes.push_back(a.at("feedback").at(0).get<std::string>());
    CHECK(qr_codes == std::vector<std::string>{"incorrect", "follow-through"});
    // the point from the standing q r = j and q⁻¹ = −k: j(−k) = −i
    const json point = json_of(b.answer("p1.point", "(-1,0,0)"));
    CHECK(point.at("feedback") == json::array({"follow-through"}));
    CHECK(point.at("message").get<std::string>().find("your q r = j, q⁻¹ = -k") != std::string::npos);

    // the page after a reload names it so, not "Not correct"
    const std::string page = b.get("/")->body;
    CHECK(page.find("<strong>Right by follow-through</strong> — Not the key&#39;s answer, but right for your q r = j") != std::string::npos);

    // the student's solution is not open yet (q⁻¹ has attempts left); the teacher sees the working
    CHECK(b.get("/api/solution/p1")->status == 403);
    Browser t(c.port);
    t.login(c.teacher_path());
    const json sol = json_of(t.get("/api/solution/p1?student=s1"));
    REQUIRE(sol.contains("working"));
    const json& parts = sol.at("working").at("parts");
    REQUIRE(parts.size() == 4);
    CHECK(parts[0].at("mark") == "right");  // q: its best attempt, the key's
    CHECK(parts[1].at("mark") == "wrong");
    CHECK(parts[1].at("from") == "yours");  // from the key's q, which the student gave
    CHECK(parts[1].at("expected") == parts[1].at("key"));
    // q r: the attempt that counts, worked from q = k as it stood then
    CHECK(parts[2].at("mark") == "follow-through");
    CHECK(parts[2].at("answer") == "j");
    CHECK(parts[2].at("used").at(0).at("text") == "k");
    CHECK(parts[2].at("expected").at("text") == "j");
    CHECK(parts[3].at("mark") == "follow-through");
    CHECK(parts[3].at("expected").at("text") == "(-1, 0, 0)");
    CHECK(!parts[3].at("steps").empty());
    CHECK(sol.at("steps").size() > 0);  // the worked solution itself is unchanged beside it
    // a new attempt shows in the working at once (it is remembered only until then)
    CHECK(json_of(b.answer("p1.qinv", "sqrt(2)/2 - sqrt(2)/2 k")).at("correct") == true);
    const json again = json_of(t.get("/api/solution/p1?student=s1"));
    CHECK(again.at("working").at("parts").at(1).at("mark") == "right");
    CHECK(again.at("working").at("parts").at(1).at("answer") == "sqrt(2)/2 - sqrt(2)/2 k");
    CHECK(again.at("working").at("parts").at(2) == parts[2]);
}

TEST_CASE("serve: an exercise without follow-through has no working; hostile answers to a step get a verdict") {
    ServedCourse c("steps-plain");
    Browser b(c.port);
    b.login(c.student_path(0));
    for (const char* q : {"q1", "q2.A", "q2.B", "q2.C", "q2.area"}) {
        REQUIRE(b.answer(q, "0")->status == 200);
        REQUIRE(b.answer(q, "1")->status == 200);
    }
    const json sol = json_of(b.get("/api/solution/q2"));
    CHECK(!sol.contains("working"));
    ServedCourse s("steps-hostile", {}, kPointSpec);
    Browser h(s.port);
    h.login(s.student_path(1));
    const std::vector<std::vector<const char*>> hostile{
        {"(", "1e999999", "0"}, {"sqrt(-1)^(1/3)", "k/0", "((((((((((i))))))))))"}, {"2k", "-", "1/(1-1)"}, {"(0,0,0)", "i^i^i", "\x01"}};
    const char* parts[] = {"p1.q", "p1.qinv", "p1.qr", "p1.point"};
    for (std::size_t i = 0; i < 4; ++i)
        for (const char* typed : hostile[i]) {
            CAPTURE(parts[i]);
            CAPTURE(typed);
            const auto r = h.answer(parts[i], typed);
            REQUIRE(r);
            CHECK(r->status == 200);
            CHECK(json_of(r).at("feedback").is_array());
        }
    Browser t(s.port);
    t.login(s.teacher_path());
    const auto sol2 = t.get("/api/solution/p1?student=s2");
    REQUIRE(sol2);
    CHECK(sol2->status == 200);
    CHECK(json_of(sol2).at("working").at("parts").size() == 4);
}

TEST_CASE("serve: answers to two steps at once are each graded with the attempts stored before them") {
    std::string spec = kPointSpec;
    spec.replace(spec.find("attempts: 3"), std::string("attempts: 3").size(), "attempts: unlimited");
    ServedCourse c("steps-race", {}, spec);
    Browser a(c.port), b(c.port);
    a.login(c.student_path(0));
    b.login(c.student_path(0));  // the same student in a second session
    constexpr int kRounds = 24;
    for (int round = 0; round < kRounds; ++round) {
        // q alternates between k (for which q r = k i = j) and i (for which it is i i = −1)
        std::thread qa([&] { REQUIRE(a.answer("p1.q", round % 2 ? "i" : "k")->status == 200); });
        std::thread qb([&] { REQUIRE(b.answer("p1.qr", "j")->status == 200); });
        qa.join();
        qb.join();
    }
    // replay in the order stored: each q r attempt is follow-through exactly when the q
    // stored just before it is k
    const json attempts = json_of(a.get("/api/attempts"));
    std::string standing;
    int followed = 0, checked = 0;
    for (const json& at : attempts.at("attempts")) {
        if (at.at("question") == "p1.q") standing = at.at("answer").get<std::string>();
        if (at.at("question") != "p1.qr") continue;
        ++checked;
        const bool follows = at.at("feedback").at(0) == "follow-through";
        CHECK_MESSAGE(follows == (standing == "k"), "q r attempt " << at.at("attempt") << " after q = " << standing);
        followed += follows ? 1 : 0;
    }
    CHECK(checked == kRounds);
    CHECK(followed > 0);
}
