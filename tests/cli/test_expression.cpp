// A teacher's exercise end to end: generate a key from expressions, grade a class against it
// with the misconceptions found by mutation and follow-through from the names of its parts.
#include "tests/binary_runner.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace fs = std::filesystem;

using hamilton::test::Run;
using hamilton::test::run_hamilton;

namespace {

const char* kSpec = R"yaml(title: Teacher's own
seed: 3
exercises:
  - id: c1
    given: {p: "2+3i+k", q: "1-j"}
    ask: "p q conj(p)"
  - id: c2
    given: {r: "(1,2,3)", u: "(1,1,1)", t: 120deg}
    parts:
      q: "rotor(u, t)"
      qinv: "inv(q)"
      image: "rotate(r, q)"
    follow-through: true
)yaml";

nlohmann::json answer_of(const nlohmann::json& report, const std::string& student, const std::string& question) {
    for (const auto& s : report["students"])
        if (s["student"] == student)
            for (const auto& a : s["answers"])
                if (a["question"] == question) return a;
    FAIL("no answer of " << student << " to " << question);
    return nullptr;
}

}  // namespace

TEST_CASE("cli: a teacher's exercise: exact key, misconceptions named by mutation, follow-through from the part names") {
    const fs::path d = hamilton::test::scratch("cli", "expression");
    hamilton::test::spit(d / "spec.yaml", kSpec);
    REQUIRE(run_hamilton("generate " + (d / "spec.yaml").string() + " --out " + (d / "out").string()).status == 0);
    const auto key = nlohmann::json::parse(hamilton::test::slurp(d / "out" / "key.json"));
    const auto& c1 = key["variants"][0]["questions"][0];
    // by hand: p q = (2 + 3i + k)(1 − j) = 2 + 4i − 2j − 2k; then (p q)(2 − 3i − k) = 14 + 4i + 6j − 12k
    CHECK(c1["answer"]["components"] == nlohmann::json::array({"14", "4", "6", "-12"}));
    const auto& c2 = key["variants"][0]["questions"][1];
    CHECK(c2["ask"] == "steps");
    CHECK(c2["parts"]["image"]["components"] == nlohmann::json::array({"3", "1", "2"}));
    CHECK(c2["parts"]["qinv"]["depends"] == nlohmann::json::array({"q"}));
    CHECK(c2["parts"]["image"]["depends"] == nlohmann::json::array({"q"}));

    std::string csv = "student,variant,question,answer\n";
    csv += "ada,1,c1,14 + 4i + 6j - 12k\n";
    csv += "bob,1,c1,14 - 14j\n";               // q p p̄ = |p|² q: the factors in another order
    csv += "cy,1,c1,-6 + 12i - 14j + 4k\n";     // p q p, the conjugation dropped
    // cy's q uses the whole 120° (cos 120° + sin 120° n̂); its inverse and image follow from it:
    // the 240° turn about (1, 1, 1) takes (1, 2, 3) to (2, 3, 1)
    csv += "cy,1,c2.q,\"-1/2 + (i+j+k)/2\"\n";
    csv += "cy,1,c2.qinv,\"-1/2 - (i+j+k)/2\"\n";
    csv += "cy,1,c2.image,\"(2,3,1)\"\n";
    csv += "dee,1,c2.q,\"(1+i+j+k)/2\"\n";
    csv += "dee,1,c2.image,\"(2,3,1)\"\n";      // q⁻¹ r q: the inverse rotation
    hamilton::test::spit(d / "subs.csv", csv);
    const Run g = run_hamilton("grade " + (d / "out" / "key.json").string() + " " + (d / "subs.csv").string() + " --json");
    REQUIRE(g.status == 0);
    const auto report = nlohmann::json::parse(g.out);
    CHECK(answer_of(report, "ada", "c1")["correct"] == true);
    CHECK(answer_of(report, "bob", "c1")["feedback"] == nlohmann::json::array({"order-reversed"}));
    CHECK(answer_of(report, "cy", "c1")["feedback"] == nlohmann::json::array({"conjugate-dropped"}));
    CHECK(answer_of(report, "cy", "c1")["message"].get<std::string>().find("p̄") != std::string::npos);
    CHECK(answer_of(report, "cy", "c2.q")["feedback"] == nlohmann::json::array({"full-angle"}));
    CHECK(answer_of(report, "cy", "c2.qinv")["feedback"] == nlohmann::json::array({"follow-through"}));
    CHECK(answer_of(report, "cy", "c2.image")["feedback"] == nlohmann::json::array({"follow-through"}));
    CHECK(answer_of(report, "cy", "c2.image")["score"].get<double>() > 0.33);
    CHECK(answer_of(report, "dee", "c2.image")["feedback"] == nlohmann::json::array({"wrong-direction"}));
    CHECK(answer_of(report, "dee", "c2.image")["score"].get<double>() == 0);
}

TEST_CASE("cli: solve --expr and check --expr work on an expression as on a family; its mistakes are one line") {
    const Run s = run_hamilton("solve --expr 'p q conj(p)' p=2+3i+k q=1-j --json");
    REQUIRE(s.status == 0);
    CHECK(nlohmann::json::parse(s.out)["answer"]["components"] == nlohmann::json::array({"14", "4", "6", "-12"}));
    const Run c = run_hamilton("check --expr 'inv(q)' q=1+2i+2j+4k --answer '1-2i-2j-4k'");
    CHECK(c.status == 0);
    CHECK(c.out.find("conjugate-not-inverse") == 0);
    const Run unknown = run_hamilton("solve --expr 'p x' p=1");
    CHECK(unknown.status == 2);
    CHECK(unknown.err == "hamilton solve: --expr:3: unknown name \"x\" (did you mean p?)\n");
    const Run kinds = run_hamilton("solve --expr 'rotate(z, q)' z=1+i q=1+j");
    CHECK(kinds.status == 2);
    CHECK(kinds.err.find("rotate takes (point, quaternion) or (point, axis, angle), not (complex, quaternion)") != std::string::npos);
}
