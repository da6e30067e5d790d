// `hamilton compare`: one JSON line in, one out; exact decimals unless a mode says otherwise.
#include <doctest/doctest.h>

#include "grader/compare.h"
#include "grader_support.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>

using namespace hamilton;
using nlohmann::json;

namespace {
json run(const std::string& line) { return json::parse(hamilton::compare_line(line)); }
}  // namespace

TEST_CASE("compare: equal and not equal, with the answer as read") {
    json r = run(R"J({"id": 7, "kind": "quaternion", "expected": "2+13i+8j+13k", "answer": "(2+3i+k)(4+2i+3j)"})J");
    CHECK(r["id"] == 7);
    CHECK(r["equal"] == true);
    CHECK(r["parsed"].is_string());
    r = run(R"J({"id": "a", "kind": "quaternion", "expected": "2+13i+8j+13k", "answer": "(4+2i+3j)(2+3i+k)"})J");
    CHECK(r["id"] == "a");
    CHECK(r["equal"] == false);
}

TEST_CASE("compare: for quaternions a/b is a·b⁻¹") {
    // i/j = i·(−j) = −k, while j⁻¹·i = k
    CHECK(run(R"J({"id":1,"kind":"quaternion","expected":"-k","answer":"i/j"})J")["equal"] == true);
    CHECK(run(R"J({"id":2,"kind":"quaternion","expected":"k","answer":"i/j"})J")["equal"] == false);
}

TEST_CASE("compare: decimals are exact fractions unless the line asks for auto or numeric") {
    CHECK(run(R"J({"id":1,"kind":"scalar","expected":"1/3","answer":"0.333"})J")["equal"] == false);
    CHECK(run(R"J({"id":1,"kind":"scalar","expected":"1/2","answer":"0.5"})J")["equal"] == true);
    CHECK(run(R"J({"id":1,"kind":"scalar","expected":"1/3","answer":"0.333","mode":"auto"})J")["equal"] == true);
    CHECK(run(R"J({"id":1,"kind":"scalar","expected":"1/3","answer":"0.33","mode":"auto"})J")["equal"] == false);
    CHECK(run(R"J({"id":1,"kind":"scalar","expected":"1/3","answer":"0.33","mode":"numeric","tolerance":0.01})J")["equal"] == true);
    CHECK(run(R"J({"id":1,"kind":"scalar","expected":"1/3","answer":"0.3","mode":"numeric","tolerance":0.01})J")["equal"] == false);
}

TEST_CASE("compare: kinds adapt as in grading; polar expected forms become complex numbers") {
    CHECK(run(R"J({"id":1,"kind":"point","expected":"(3,1,2)","answer":"3i+j+2k"})J")["equal"] == true);
    CHECK(run(R"J({"id":1,"kind":"complex","expected":"2*sqrt(3)*(cos(5*pi/6) + i*sin(5*pi/6))","answer":"-3 + sqrt(3)*i"})J")["equal"] == true);
    CHECK(run(R"J({"id":1,"kind":"complex","expected":"exp(i*pi/12)","answer":"(sqrt(6)+sqrt(2))/4 + (sqrt(6)-sqrt(2))/4*i"})J")["equal"] == true);
    CHECK(run(R"J({"id":1,"kind":"matrix","expected":"[[0,-1,0],[1,0,0],[0,0,1]]","answer":"[[0,-1,0],[1,0,0],[0,0,1]]"})J")["equal"] == true);
    CHECK(run(R"J({"id":1,"kind":"scalar","expected":"2","answer":"2+i"})J")["equal"] == false);
}

TEST_CASE("compare: errors are per line, with the id when there is one") {
    json r = run("not json");
    CHECK(r["id"].is_null());
    CHECK(r.contains("error"));
    r = run("");
    CHECK(r["error"] == "empty line");
    r = run(R"J([1,2])J");
    CHECK(r.contains("error"));
    r = run(R"J({"id":3,"kind":"octonion","expected":"1","answer":"1"})J");
    CHECK(r["id"] == 3);
    CHECK(r["error"].get<std::string>().find("unknown kind") != std::string::npos);
    r = run(R"J({"id":4,"kind":"scalar","expected":"1","answer":"1+"})J");
    CHECK(r["error"].get<std::string>().rfind("answer: Reading stopped at column", 0) == 0);
    r = run(R"J({"id":5,"kind":"scalar","expected":"(","answer":"1"})J");
    CHECK(r["error"].get<std::string>().rfind("expected:", 0) == 0);
    r = run(R"J({"id":6,"kind":"point","expected":"1+j","answer":"1"})J");
    CHECK(r["error"].get<std::string>().find("not a point") != std::string::npos);
    r = run(R"J({"id":7,"kind":"scalar","expected":"1","answer":2})J");
    CHECK(r.contains("error"));
    r = run(R"J({"id":8,"kind":"scalar","expected":"1","answer":"1","mode":"loose"})J");
    CHECK(r.contains("error"));
}

TEST_CASE("compare: one output line per input line, in order") {
    std::istringstream in("{\"id\":1,\"kind\":\"scalar\",\"expected\":\"1\",\"answer\":\"1\"}\n"
                          "garbage\n"
                          "\n"
                          "{\"id\":4,\"kind\":\"scalar\",\"expected\":\"1\",\"answer\":\"2\"}\n");
    std::ostringstream out;
    CHECK(compare_stream(in, out) == 4);
    std::istringstream lines(out.str());
    std::vector<json> got;
    for (std::string l; std::getline(lines, l);) got.push_back(json::parse(l));
    REQUIRE(got.size() == 4);
    CHECK(got[0]["equal"] == true);
    CHECK(got[1].contains("error"));
    CHECK(got[2].contains("error"));
    CHECK(got[3]["id"] == 4);
    CHECK(got[3]["equal"] == false);
}

TEST_CASE("compare: the shared benchmark corpus is judged right, and nothing wrong is called equal") {
    // the baseline corpus (2000 cases with exact ground truth), carried in tests/: a copy
    // of shared/bench/corpus.jsonl, so the test runs wherever the repository is
    const std::string path = std::string(HAMILTON_SOURCE_DIR) + "/tests/grader/corpus.jsonl";
    REQUIRE(std::filesystem::exists(path));
    std::ifstream in(path);
    std::size_t n = 0, right = 0, false_equal = 0, errors = 0;
    for (std::string line; std::getline(in, line);) {
        const json case_ = json::parse(line);
        const json r = json::parse(compare_line(line));
        ++n;
        if (r.contains("error")) {
            ++errors;
            continue;
        }
        if (r["equal"] == case_["equal"]) ++right;
        else if (r["equal"] == true) {
            ++false_equal;
            FAIL_CHECK("called equal: " << line);
        }
    }
    MESSAGE("corpus: " << right << " of " << n << " right, " << errors << " errors");
    CHECK(false_equal == 0);
    CHECK(errors == 0);
    CHECK(right == n);
}

TEST_CASE("compare: what cannot be decided is null with undecided, never false (issue 11)") {
    json r = run(R"J({"id": 1, "kind": "scalar", "expected": "1", "answer": "cos(sqrt(2))^2 + sin(sqrt(2))^2"})J");
    CHECK(r["equal"].is_null());
    CHECK(r["undecided"] == true);
    r = run(R"J({"id": 2, "kind": "scalar", "expected": "1", "answer": "cos(pi/18)^2 + sin(pi/18)^2"})J");
    CHECK(r["equal"] == true);
    CHECK_FALSE(r.contains("undecided"));
    r = run(R"J({"id": 3, "kind": "scalar", "expected": "atan(1/2)", "answer": "pi/2 - atan(2)"})J");
    CHECK(r["equal"] == true);
    // a decimal in e notation is the number it says, not 5.1·e − 2
    r = run(R"J({"id": 4, "kind": "scalar", "expected": "51/1000", "answer": "5.1e-2"})J");
    CHECK(r["equal"] == true);
    r = run(R"J({"id": 5, "kind": "complex", "expected": "i", "answer": "sqrt(-1)"})J");
    CHECK(r["equal"] == true);
}
