// `hamilton check`, `grade` and `compare` through the real binary: output, exit statuses, files.
#include <doctest/doctest.h>

#include "families/family.h"
#include "key/sheet_key.h"
#include "grader_support.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

struct Run {
    int status = -1;
    std::string out, err;
};

std::string shell_quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

/// A scratch folder for this test run, removed at exit.
fs::path scratch() {
    struct Dir {
        fs::path path = fs::temp_directory_path() / ("hamilton-cli-grade-" + std::to_string(::getpid()));
        Dir() { fs::create_directories(path); }
        ~Dir() {
            std::error_code ec;
            fs::remove_all(path, ec);
        }
    };
    static const Dir dir;
    return dir.path;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

/// Runs hamilton with the arguments (each shell-quoted), stdin from `input`.
Run run_hamilton(const std::vector<std::string>& args, const std::string& input = "") {
    const fs::path in = scratch() / "stdin.txt", err = scratch() / "stderr.txt";
    std::ofstream(in, std::ios::binary) << input;
    std::string cmd = shell_quote(HAMILTON_BINARY);
    for (const auto& a : args) cmd += " " + shell_quote(a);
    cmd += " < " + shell_quote(in.string()) + " 2> " + shell_quote(err.string());
    Run r;
    FILE* p = popen(cmd.c_str(), "r");
    REQUIRE(p);
    char buf[4096];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
    const int st = pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    r.err = slurp(err);
    return r;
}

std::size_t lines(const std::string& s) {
    std::size_t n = 0;
    for (char c : s) n += c == '\n';
    return n;
}

void write_key(const fs::path& path) {
    const hamilton::Family* f = hamilton::find_family("quaternion.product");
    REQUIRE(f);
    json q = {{"id", "q1"}, {"family", "quaternion.product"}, {"params", {{"p", "2+3i+k"}, {"q", "4+2i+3j"}}},
              {"points", 2}, {"grading", {{"mode", "auto"}}}};
    nlohmann::ordered_json answers;
    hamilton::add_answers_json(f->solve({{"p", "2+3i+k"}, {"q", "4+2i+3j"}}), answers);
    q["answer"] = json::parse(answers["answer"].dump());
    json key = {{"format", "hamilton-key/1"}, {"title", "t"}, {"seed", 1},
                {"variants", {{{"variant", 1}, {"questions", {q}}}}}};
    std::ofstream(path) << key.dump(2);
}

}  // namespace

TEST_CASE("cli check: verdict line, message, what was read") {
    const Run r = run_hamilton({"check", "quaternion.product", "p=2+3i+k", "q=4+2i+3j", "--answer", "2 + 13i + 8j + 13k"});
    CHECK(r.status == 0);
    CHECK(r.out == "correct (score 1)\nCorrect.\nread as: 2 + 13*i + 8*j + 13*k\n");
    const Run w = run_hamilton({"check", "quaternion.product", "p=2+3i+k", "q=4+2i+3j", "--answer", "(4+2i+3j)(2+3i+k)"});
    CHECK(w.status == 0);
    CHECK(w.out.rfind("order-reversed (score 0)\n", 0) == 0);
}

TEST_CASE("cli check --json as in CONTRACT.md") {
    const Run r = run_hamilton({"check", "rotation.point", "point=(1,2,3)", "axis=(1,1,1)", "angle=120deg", "--answer",
                            "(3, 1, 2)", "--json"});
    REQUIRE(r.status == 0);
    const json j = json::parse(r.out);
    CHECK(j["correct"] == true);
    CHECK(j["score"] == 1);
    CHECK(j["feedback"] == json::array({"correct"}));
    CHECK(j["message"].is_string());
    CHECK(j["parsed"] == "(3, 1, 2)");
}

TEST_CASE("cli check: parts, modes, tolerance and answers that start with a minus") {
    const std::vector<std::string> tri = {"check", "rotation.triangle", "a=(1,0,0)", "b=(0,1,0)", "c=(0,0,1)",
                                          "axis=(0,0,1)", "angle=90deg"};
    auto with = [&](std::vector<std::string> extra) {
        std::vector<std::string> a = tri;
        a.insert(a.end(), extra.begin(), extra.end());
        return run_hamilton(a);
    };
    CHECK(with({"--part", "area", "--answer", "sqrt(3)/2"}).out.rfind("correct", 0) == 0);
    CHECK(with({"--part", "B", "--answer=-i"}).out.rfind("correct", 0) == 0);
    CHECK(with({"--part", "area", "--answer", "0.866", "--mode", "exact"}).out.rfind("decimal-when-exact", 0) == 0);
    CHECK(with({"--part", "area", "--answer", "0.87", "--tolerance", "0.01"}).out.rfind("correct", 0) == 0);
    CHECK(with({"--part", "area", "--answer", "0.87"}).out.rfind("too-imprecise", 0) == 0);
    const Run no_part = with({"--answer", "1"});
    CHECK(no_part.status == 2);
    CHECK(no_part.err.find("--part") != std::string::npos);
    CHECK(with({"--part", "D", "--answer", "1"}).status == 2);
    CHECK(with({"--part", "area", "--answer", "1", "--mode", "fuzzy"}).status == 2);
    CHECK(with({"--part", "area", "--answer", "1", "--mode", "exact", "--tolerance", "0.1"}).status == 2);
    CHECK(with({"--part", "area", "--answer", "1", "--tolerance", "-1"}).status == 2);
}

TEST_CASE("cli check: --part names a step of a single-answer family (regression: it graded the final answer)") {
    // rotation.point has one answer, and in steps q, q⁻¹, q r and the point; q of 90° about z is (√2 + √2 k)/2
    const std::vector<std::string> point = {"check", "rotation.point", "point=(1,2,3)", "axis=(0,0,1)", "angle=90deg"};
    auto with = [&](std::vector<std::string> extra) {
        std::vector<std::string> a = point;
        a.insert(a.end(), extra.begin(), extra.end());
        return run_hamilton(a);
    };
    CHECK(with({"--part", "q", "--answer", "sqrt(2)/2 + sqrt(2)/2 k"}).out.rfind("correct", 0) == 0);
    CHECK(with({"--part", "point", "--answer", "(-2, 1, 3)"}).out.rfind("correct", 0) == 0);
    CHECK(with({"--answer", "(-2, 1, 3)"}).out.rfind("correct", 0) == 0);
    CHECK(with({"--part", "q", "--answer", "(-2, 1, 3)"}).out.rfind("correct", 0) != 0);
    CHECK(with({"--part", "A", "--answer", "1"}).status == 2);  // no parts, and no such step
}

TEST_CASE("cli check: usage errors are exit 2 with one line; a bad answer is a verdict") {
    const Run unknown = run_hamilton({"check", "quaternion.nonsense", "--answer", "1"});
    CHECK(unknown.status == 2);
    CHECK(lines(unknown.err) == 1);
    CHECK(unknown.out.empty());
    const Run param = run_hamilton({"check", "quaternion.product", "p=1", "x=2", "--answer", "1"});
    CHECK(param.status == 2);
    CHECK(param.err.find("\"x\"") != std::string::npos);
    CHECK(run_hamilton({"check", "quaternion.product", "p=1", "q=2"}).status == 2);                 // no --answer
    CHECK(run_hamilton({"check", "quaternion.product", "p=1+", "q=2", "--answer", "1"}).status == 2);  // bad value
    CHECK(run_hamilton({"check", "quaternion.product", "p", "--answer", "1"}).status == 2);          // not NAME=VALUE
    const Run bad = run_hamilton({"check", "quaternion.product", "p=1", "q=2", "--answer", "2+"});
    CHECK(bad.status == 0);
    CHECK(bad.out.rfind("unreadable (score 0)\nReading stopped at column", 0) == 0);
}

TEST_CASE("cli grade: report file, JSON, problems on stderr, exit statuses") {
    const fs::path dir = scratch() / "grade";
    fs::create_directories(dir);
    write_key(dir / "key.json");
    std::ofstream(dir / "subs.csv") << "student,variant,question,answer\nann,1,q1,2+13i+8j+13k\nbob,1,q1,1\nbob,1,q7,1\n";
    const fs::path report = dir / "report.csv";
    const Run r = run_hamilton({"grade", (dir / "key.json").string(), (dir / "subs.csv").string(), "--out", report.string()});
    CHECK(r.status == 0);
    CHECK(r.out.empty());
    CHECK(r.err.find("subs.csv:4:") != std::string::npos);
    const std::string csv = slurp(report);
    CHECK(csv.find("ann,,1,q1,2,2+13i+8j+13k,2 + 13*i + 8*j + 13*k,2,2,true,graded,correct,Correct.") != std::string::npos);
    // bob's unknown question is a problem row among his rows, before his total (typed: status total)
    const auto problem_at = csv.find("bob,,,q7,4,1,,,,,problem,,\"question \"\"q7\"\" is not in variant 1 of the key\"");
    const auto total_at = csv.find("bob,,1,TOTAL,,,,0,2,,total,,");
    CHECK(problem_at != std::string::npos);
    CHECK(total_at != std::string::npos);
    CHECK(problem_at < total_at);

    const Run j = run_hamilton({"grade", (dir / "key.json").string(), (dir / "subs.csv").string(), "--json"});
    REQUIRE(j.status == 0);
    const json rep = json::parse(j.out);
    CHECK(rep["students"].size() == 2);
    CHECK(rep["students"][0]["total"] == 2);
    CHECK(rep["problems"][0]["line"] == 4);

    const Run to_stdout = run_hamilton({"grade", (dir / "key.json").string(), (dir / "subs.csv").string()});
    CHECK(to_stdout.out.rfind("student,name,variant,question,line,answer,parsed,score,max,correct,status,feedback,message", 0) == 0);

    // an unusable key: exit 2, one line naming the file and the field, no report written
    std::ofstream(dir / "bad.json") << R"({"format": "hamilton-key/9", "variants": []})";
    fs::remove(report);
    const Run bad = run_hamilton({"grade", (dir / "bad.json").string(), (dir / "subs.csv").string(), "--out", report.string()});
    CHECK(bad.status == 2);
    CHECK(lines(bad.err) == 1);
    CHECK(bad.err.find("bad.json: format") != std::string::npos);
    CHECK_FALSE(fs::exists(report));
    std::ofstream(dir / "broken.json") << "{\"format\": ";
    CHECK(run_hamilton({"grade", (dir / "broken.json").string(), (dir / "subs.csv").string()}).status == 2);
    CHECK(run_hamilton({"grade", (dir / "missing.json").string(), (dir / "subs.csv").string()}).status == 2);
    std::ofstream(dir / "header.csv") << "name,answer\n";
    CHECK(run_hamilton({"grade", (dir / "key.json").string(), (dir / "header.csv").string()}).status == 2);
    // missing folders are created, as export moodle does
    CHECK(run_hamilton({"grade", (dir / "key.json").string(), (dir / "subs.csv").string(), "--out",
                        (dir / "new" / "folder" / "r.csv").string()}).status == 0);
    CHECK(fs::is_regular_file(dir / "new" / "folder" / "r.csv"));
    // the report cannot be written (the path is a folder): exit 1, nothing left behind
    const Run nowrite = run_hamilton({"grade", (dir / "key.json").string(), (dir / "subs.csv").string(), "--out",
                                  (dir / "new").string()});
    CHECK(nowrite.status == 1);
    for (const auto& e : fs::recursive_directory_iterator(dir)) CHECK(e.path().filename().string().find(".hamilton-") == std::string::npos);
}

TEST_CASE("cli compare: JSON lines from stdin or a file, one line out per line in") {
    const std::string input = "{\"id\":1,\"kind\":\"quaternion\",\"expected\":\"-k\",\"answer\":\"i/j\"}\n"
                              "nonsense\n"
                              "{\"id\":3,\"kind\":\"scalar\",\"expected\":\"1/3\",\"answer\":\"0.333\"}\n"
                              "{\"id\":4,\"kind\":\"scalar\",\"expected\":\"1/3\",\"answer\":\"0.333\",\"mode\":\"auto\"}\n";
    const Run r = run_hamilton({"compare"}, input);
    CHECK(r.status == 0);
    std::vector<json> out;
    std::istringstream in(r.out);
    for (std::string l; std::getline(in, l);) out.push_back(json::parse(l));
    REQUIRE(out.size() == 4);
    CHECK(out[0]["equal"] == true);
    CHECK(out[1].contains("error"));
    CHECK(out[2]["equal"] == false);
    CHECK(out[3]["equal"] == true);
    std::ofstream(scratch() / "in.jsonl") << input;
    CHECK(run_hamilton({"compare", (scratch() / "in.jsonl").string()}).out == r.out);
    CHECK(run_hamilton({"compare", (scratch() / "none.jsonl").string()}).status == 2);
}

TEST_CASE("cli grade: a roster key's class, overrides, gradebook and summary files; a bad header prints no report") {
    const fs::path dir = scratch() / "class";
    fs::create_directories(dir);
    write_key(dir / "key.json");
    {
        // the same key with a roster: ann and bo both on variant 1
        std::ifstream in(dir / "key.json");
        json key = json::parse(in);
        key["students"] = {{{"student", "ann"}, {"name", "Ann"}, {"variant", 1}}, {{"student", "bo"}, {"name", "Bo"}, {"variant", 1}}};
        std::ofstream(dir / "key.json") << key.dump(2);
    }
    std::ofstream(dir / "subs.csv") << "student,question,answer\nann,q1,2+13i+8j+13k\nbo,q1,(4+2i+3j)(2+3i+k)\n";
    std::ofstream(dir / "ov.csv") << "student,question,score,comment\nbo,q1,1,fair attempt\n";
    const fs::path out = dir / "new" / "folder";
    const Run r = run_hamilton({"grade", (dir / "key.json").string(), (dir / "subs.csv").string(), "--out", (out / "r.csv").string(),
                                "--gradebook", (out / "g.csv").string(), "--overrides", (dir / "ov.csv").string(), "--summary",
                                (out / "summary").string()});
    CHECK(r.status == 0);
    CHECK(r.err.empty());
    CHECK(slurp(out / "g.csv") == "student,name,total,max,q1\r\nann,Ann,2,2,2\r\nbo,Bo,1,2,1\r\n");
    CHECK(slurp(out / "r.csv").find("bo,Bo,1,q1,3,(4+2i+3j)(2+3i+k),") != std::string::npos);
    CHECK(slurp(out / "r.csv").find(",override,order-reversed,fair attempt") != std::string::npos);
    CHECK(slurp(out / "summary" / "summary.csv").find("q1,2,2,1.5,2,0.5,") != std::string::npos);
    CHECK(slurp(out / "summary" / "summary.pdf").rfind("%PDF", 0) == 0);

    std::ofstream(dir / "bad.csv") << "name,question,answer\nann,q1,1\n";
    const Run bad = run_hamilton({"grade", (dir / "key.json").string(), (dir / "bad.csv").string()});
    CHECK(bad.status == 2);
    CHECK(bad.out.empty());  // no report header before the error (regression)
    CHECK(lines(bad.err) == 1);
}

TEST_CASE("cli check: --part matches case-insensitively, as question ids do") {
    const Run r = run_hamilton({"check", "rotation.triangle", "a=(1,0,0)", "b=(0,1,0)", "c=(0,0,1)", "axis=(0,0,1)", "angle=90deg",
                                "--part", "Area", "--answer", "sqrt(3)/2"});
    CHECK(r.status == 0);
    CHECK(r.out.rfind("correct (score 1)", 0) == 0);
}
