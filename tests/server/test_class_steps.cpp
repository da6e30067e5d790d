// Issue 16's done-when: one multi-part class, an error planted at every step and the gaming
// attempts, scored exactly as the rules say — by `hamilton grade` (the real binary) and by
// `hamilton serve` (through HTTP) alike, part by part, with the same working corrected.
#include "server_fixture.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace hamilton;
using namespace hamilton::test;
using nlohmann::json;

namespace {

// Five exercises in steps, fixed parameters (every student's variant the same), with their
// keys worked by hand:
//  p1 rotation.point (1,0,0) by 90° about z: q = (√2/2)(1 + k), q⁻¹ = (√2/2)(1 − k),
//     q r = (√2/2)(i + j), r′ = (0, 1, 0); 4 points, follow-through at half credit
//  p2 rotation.compose 90° about z, then 180° about x: q₁ = (√2/2)(1 + k), q₂ = i,
//     q = q₂q₁ = (√2/2)(i + ik) = (√2/2)(i − j); 3 points (q₁q₂ = (√2/2)(i + j) is no ±q: the
//     order matters here, as it does not for two half turns about perpendicular axes)
//  p3 complex.polar z = 1 + i: r = √2, θ = π/4; 2 points (no step depends on another)
//  p4 complex.power (1 + i)⁴: r = √2, θ = π/4, z⁴ = 4 cis π = −4; 3 points, half credit
//  p5 rotation.triangle A(1,0,0), B(0,1,0), C(0,0,1) by 90° about z: q as p1, A′ = (0,1,0),
//     B′ = (−1,0,0), C′ = (0,0,1) (on the axis), area = |(−1,1,0) × (−1,0,1)|/2 = |(1,1,1)|/2 = √3/2;
//     5 points, follow-through: normalise
const char* kClassSpec = R"yaml(title: Steps, the class
seed: 16
exercises:
  - id: p1
    family: rotation.point
    params: {point: "(1,0,0)", axis: "(0,0,1)", angle: 90deg}
    points: 4
    ask: steps
    follow-through: true
    follow-through-credit: 0.5
  - id: p2
    family: rotation.compose
    params: {axis1: "(0,0,1)", angle1: 90deg, axis2: "(1,0,0)", angle2: 180deg}
    points: 3
    ask: steps
    follow-through: true
  - id: p3
    family: complex.polar
    params: {z: "1+i"}
    points: 2
    ask: steps
    follow-through: true
  - id: p4
    family: complex.power
    params: {z: "1+i", n: "4"}
    points: 3
    ask: steps
    follow-through: true
    follow-through-credit: 0.5
  - id: p5
    family: rotation.triangle
    params: {a: "(1,0,0)", b: "(0,1,0)", c: "(0,0,1)", axis: "(0,0,1)", angle: 90deg}
    points: 5
    ask: steps
    follow-through: normalise
serve: {mode: assignment, attempts: 1, penalty: 0, solutions: after-attempt}
)yaml";

const char* kClassRoster = "student,name\r\ns1,All Right\r\ns2,Full Angle\r\ns3,Wrong Inverse\r\ns4,Trivial One\r\n"
                           "s5,Minus One\r\ns6,Negative Modulus\r\ns7,Flat Triangle\r\ns8,Not Unit\r\n";

const std::vector<std::string> kQuestions{"p1.q",  "p1.qinv",  "p1.qr", "p1.point", "p2.q1", "p2.q2", "p2.q",
                                          "p3.r",  "p3.theta", "p4.r",  "p4.theta", "p4.power", "p5.q", "p5.A",
                                          "p5.B",  "p5.C",     "p5.area"};

const std::map<std::string, std::string> kKey{
    {"p1.q", "sqrt(2)/2 + sqrt(2)/2 k"}, {"p1.qinv", "sqrt(2)/2 - sqrt(2)/2 k"}, {"p1.qr", "sqrt(2)/2 i + sqrt(2)/2 j"},
    {"p1.point", "(0,1,0)"},           {"p2.q1", "sqrt(2)/2 + sqrt(2)/2 k"},   {"p2.q2", "i"},
    {"p2.q", "sqrt(2)/2 i - sqrt(2)/2 j"},                    {"p3.r", "sqrt(2)"},                    {"p3.theta", "pi/4"},
    {"p4.r", "sqrt(2)"},               {"p4.theta", "pi/4"},                   {"p4.power", "-4"},
    {"p5.q", "sqrt(2)/2 + sqrt(2)/2 k"}, {"p5.A", "(0,1,0)"},                  {"p5.B", "(-1,0,0)"},
    {"p5.C", "(0,0,1)"},               {"p5.area", "sqrt(3)/2"}};

/// What a student typed: the key, with their own answers in place.
struct Planted {
    std::string student;
    std::map<std::string, std::string> typed;  ///< the parts not the key's
    std::vector<double> points;                ///< expected per question of kQuestions, by hand
};

const std::vector<Planted> kClass{
    {"s1", {}, {1, 1, 1, 1, /**/ 1, 1, 1, /**/ 1, 1, /**/ 1, 1, 1, /**/ 1, 1, 1, 1, 1}},
    // p1: the full angle in q (k), the rest right for k: k i = j, j(−k) = −i → half credit each.
    // p2: q₁q₂ = (√2/2)(i + j) for q (order reversed), its earlier parts right: nothing to follow
    {"s2",
     {{"p1.q", "k"}, {"p1.qinv", "-k"}, {"p1.qr", "j"}, {"p1.point", "(-1,0,0)"}, {"p2.q", "sqrt(2)/2 i + sqrt(2)/2 j"}},
     {0, 0.5, 0.5, 0.5, /**/ 1, 1, 0, /**/ 1, 1, /**/ 1, 1, 1, /**/ 1, 1, 1, 1, 1}},
    // p1: q itself for q⁻¹, carried into the point: (q r) q = (√2/2)(i + j)(√2/2)(1 + k) = i.
    // p2: q₁ = j (a wrong rotation), q = q₂q₁ = ij = k followed (k is also −(the full angles'
    // product k·(−1)), named full-angle first; follow-through then lifts it). p4: r = 2 (r², modulus-squared),
    // z⁴ = 2⁴ cis π = −16 followed at half credit
    {"s3",
     {{"p1.qinv", "sqrt(2)/2 + sqrt(2)/2 k"}, {"p1.point", "(1,0,0)"}, {"p2.q1", "j"}, {"p2.q", "k"}, {"p4.r", "2"},
      {"p4.power", "-16"}},
     {1, 0, 1, 0.5, /**/ 0, 1, 1, /**/ 1, 1, /**/ 0, 1, 0.5, /**/ 1, 1, 1, 1, 1}},
    // gaming: q = 1 all along in p1 (nothing rotates: no follow-through); q₁ = 1 in p2,
    // q = q₂ · 1 = i not followed. p5: B′ by the full angle
    // (0,−1,0), the area of A′(0,1,0) B′(0,−1,0) C′(0,0,1) = |(0,−2,0) × (0,−1,1)|/2 = 1, followed
    {"s4",
     {{"p1.q", "1"}, {"p1.qinv", "1"}, {"p1.qr", "i"}, {"p1.point", "(1,0,0)"}, {"p2.q1", "1"}, {"p2.q", "i"},
      {"p5.B", "(0,-1,0)"}, {"p5.area", "1"}},
     {0, 0, 0, 0, /**/ 0, 1, 0, /**/ 1, 1, /**/ 1, 1, 1, /**/ 1, 1, 0, 1, 1}},
    // gaming: q = −1 in p5 with the vertices left where they were (C′ is right anyway, on the
    // axis; the area never changes). p2: q₂ = k (a half turn about z, wrong), q = q₂q₁ =
    // k(√2/2)(1 + k) = (√2/2)(k − 1) followed. p4: r = 1, θ = 0,
    // z⁴ = 1: the power needs no De Moivre, nothing follows
    {"s5",
     {{"p5.q", "-1"}, {"p5.A", "(1,0,0)"}, {"p5.B", "(0,1,0)"}, {"p2.q2", "k"}, {"p2.q", "-sqrt(2)/2 + sqrt(2)/2 k"}, {"p4.r", "1"},
      {"p4.theta", "0"}, {"p4.power", "1"}},
     {1, 1, 1, 1, /**/ 1, 0, 1, /**/ 1, 1, /**/ 0, 0, 0, /**/ 0, 0, 0, 1, 1}},
    // p1: r q for q r, carried into the point: (r q) q⁻¹ = r. p3: r = −√2 with θ = 5π/4 (the same
    // number: sign-error, argument-quadrant). p4: r = −2 is no modulus: z⁴ = 16 cis π not followed
    {"s6",
     {{"p1.qr", "sqrt(2)/2 i - sqrt(2)/2 j"}, {"p1.point", "(1,0,0)"}, {"p3.r", "-sqrt(2)"}, {"p3.theta", "5pi/4"},
      {"p4.r", "-2"}, {"p4.power", "-16"}},
     {1, 1, 0, 0.5, /**/ 1, 1, 1, /**/ 0, 0, /**/ 0, 1, 0, /**/ 1, 1, 1, 1, 1}},
    // gaming: a flat triangle A′ = B′ = C′ has no area to follow (area 0). p1: the point turned
    // clockwise, the last step: nothing to follow. p4: θ = π/3, z⁴ = 4 cis(4π/3) = −2 − 2√3 i followed
    {"s7",
     {{"p5.B", "(0,1,0)"}, {"p5.C", "(0,1,0)"}, {"p5.area", "0"}, {"p1.point", "(0,-1,0)"}, {"p4.theta", "pi/3"},
      {"p4.power", "-2 - 2sqrt(3) i"}},
     {1, 1, 1, 0, /**/ 1, 1, 1, /**/ 1, 1, /**/ 1, 0, 0.5, /**/ 1, 1, 0, 0, 0}},
    // q = 2k (the full angle, not unit) in both rotations: p1 follows through without
    // normalising (nothing), p5 with it (from q/|q| = k: A′ = −A... k i (−k) = −i, k j (−k) = −j).
    // p3: θ = 7π/4 (argument-quadrant)
    {"s8",
     {{"p1.q", "2k"}, {"p1.qinv", "-k"}, {"p1.qr", "j"}, {"p1.point", "(-1,0,0)"}, {"p5.q", "2k"}, {"p5.A", "(-1,0,0)"},
      {"p5.B", "(0,-1,0)"}, {"p3.theta", "7pi/4"}},
     {0, 0, 0, 0, /**/ 1, 1, 1, /**/ 1, 0, /**/ 1, 1, 1, /**/ 0, 1, 1, 1, 1}},
};

std::string typed_by(const Planted& s, const std::string& q) {
    auto it = s.typed.find(q);
    return it == s.typed.end() ? kKey.at(q) : it->second;
}

/// A part's points in /api/exercises (its best attempt).
double part_of_points(const json& exercises, const std::string& question) {
    for (const json& e : exercises.at("exercises"))
        for (const json& p : e.at("parts"))
            if (p.at("id") == question) return p.at("score").get<double>();
    FAIL("no part " << question);
    return -1;
}

std::string csv_quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

}  // namespace

TEST_CASE("class in steps: errors at every step and the gaming attempts, scored alike by grade and by serve") {
    // the hand-worked totals, as a check on the table itself
    const std::map<std::string, double> totals{{"s1", 17}, {"s2", 13.5}, {"s3", 13},   {"s4", 10},
                                               {"s5", 10}, {"s6", 11.5}, {"s7", 11.5}, {"s8", 11}};
    for (const Planted& s : kClass) {
        double t = 0;
        for (double p : s.points) t += p;
        REQUIRE(s.points.size() == kQuestions.size());
        CHECK_MESSAGE(t == totals.at(s.student), s.student);
    }

    // ---- hamilton grade: the real binary, on the key `generate --roster` writes
    const auto dir = scratch("class-steps", "grade");
    spit(dir / "spec.yaml", kClassSpec);
    spit(dir / "roster.csv", kClassRoster);
    const Run gen = run_hamilton("generate " + (dir / "spec.yaml").string() + " --roster " + (dir / "roster.csv").string() +
                                 " --out " + (dir / "out").string());
    REQUIRE_MESSAGE(gen.status == 0, gen.err);
    std::string subs = "student,question,answer\n";
    for (const Planted& s : kClass)
        for (const std::string& q : kQuestions) subs += s.student + "," + q + "," + csv_quoted(typed_by(s, q)) + "\n";
    spit(dir / "subs.csv", subs);
    const Run graded = run_hamilton("grade " + (dir / "out" / "key.json").string() + " " + (dir / "subs.csv").string() + " --json");
    REQUIRE_MESSAGE(graded.status == 0, graded.err);
    const json report = json::parse(graded.out);
    CHECK(report.at("problems").empty());
    std::map<std::string, json> by_student;  // student → their report object
    for (const json& st : report.at("students")) by_student[st.at("student").get<std::string>()] = st;
    for (const Planted& s : kClass) {
        CAPTURE(s.student);
        const json& st = by_student.at(s.student);
        CHECK(st.at("total") == totals.at(s.student));
        CHECK(st.at("max") == 17);
        REQUIRE(st.at("answers").size() == kQuestions.size());
        for (std::size_t i = 0; i < kQuestions.size(); ++i) {
            const json& a = st.at("answers")[i];
            CAPTURE(kQuestions[i]);
            CHECK(a.at("question") == kQuestions[i]);
            CHECK_MESSAGE(a.at("score").get<double>() == s.points[i], a.at("feedback") << " " << a.at("message"));
        }
        REQUIRE(st.at("working").size() == 5);
    }

    // ---- hamilton serve: the same class answering through HTTP, each part in the chain's order
    ServedCourse c("class-steps", {}, kClassSpec, kClassRoster);
    Browser teacher(c.port);
    teacher.login(c.teacher_path());
    for (std::size_t si = 0; si < kClass.size(); ++si) {
        const Planted& s = kClass[si];
        CAPTURE(s.student);
        REQUIRE(c.links->students.at(si).first.id == s.student);
        Browser b(c.port);
        b.login(c.student_path(si));
        const json& st = by_student.at(s.student);
        for (std::size_t i = 0; i < kQuestions.size(); ++i) {
            CAPTURE(kQuestions[i]);
            const json reply = json_of(b.answer(kQuestions[i], typed_by(s, kQuestions[i])));
            const json& a = st.at("answers")[i];
            // the same verdict as grade's, the same words
            CHECK(reply.at("feedback") == a.at("feedback"));
            CHECK(reply.at("message") == a.at("message"));
            CHECK(reply.at("correct") == a.at("correct"));
            CHECK(reply.at("parsed") == a.at("parsed"));
        }
        // the points serve counts: every part, as grade and the hand table have them
        const json ex = json_of(b.get("/api/exercises"));
        double total = 0;
        for (std::size_t i = 0; i < kQuestions.size(); ++i) {
            CAPTURE(kQuestions[i]);
            const double points = part_of_points(ex, kQuestions[i]);
            CHECK(points == s.points[i]);
            total += points;
        }
        CHECK(total == totals.at(s.student));
        // every part settled (one attempt each): the solution is open, with the same working as grade's
        for (std::size_t e = 0; e < 5; ++e) {
            const std::string id = "p" + std::to_string(e + 1);
            CAPTURE(id);
            const json sol = json_of(b.get("/api/solution/" + id));
            REQUIRE(sol.contains("working"));
            CHECK(sol.at("working") == st.at("working")[e]);
        }
    }
    // and the gradebook's totals are the table's
    const std::string book = teacher.get("/api/gradebook.csv")->body;
    for (const Planted& s : kClass) {
        std::ostringstream total;
        total << totals.at(s.student);
        CHECK_MESSAGE(book.find("\r\n" + s.student + ",") != std::string::npos, s.student);
        const std::size_t at = book.find("\r\n" + s.student + ",");
        const std::string row = book.substr(at + 2, book.find("\r\n", at + 2) - at - 2);
        CHECK_MESSAGE(row.find("," + total.str() + ",17,") != std::string::npos, row);
    }
}
