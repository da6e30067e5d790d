// Hostile input against the real binary (issue 4): every hostile answer is a verdict within
// the time and memory bounds; a killed `grade` or `generate` never leaves a truncated file;
// ids cannot leave --out; report cells cannot become formulas; TeX in a title is escaped.
#include "../binary_runner.h"
#include "../fuzz/harness.h"
#include "../sanitized_build.h"
#include "generator/pdf.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

using namespace hamilton;

namespace {

using test::kSanitized;
using test::kSlowdown;

struct Proc {
    int status = -1;      ///< exit status, or -signal
    std::string out, err;
    double ms = 0;        ///< wall time
    long max_rss_kb = 0;  ///< peak resident set of the child
};

fs::path scratch(const std::string& name) { return test::scratch("hostile", name); }

/// Starts the binary with these arguments (no shell: hostile text is passed as is),
/// stdout and stderr to files.
pid_t spawn(const std::vector<std::string>& args, const fs::path& out, const fs::path& err) {
    std::vector<char*> argv;
    std::string bin = HAMILTON_BINARY;
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    // signals stay blocked across fork until the child has dropped the test runner's
    // handlers: a SIGINT meant for the binary must not reach doctest's handler in the child
    // nothing buffered may be copied into the child, which would write it out again
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    sigset_t all, old;
    sigfillset(&all);
    ::sigprocmask(SIG_BLOCK, &all, &old);
    const pid_t pid = ::fork();
    if (pid == 0) {
        for (int sig = 1; sig < NSIG; ++sig) ::signal(sig, SIG_DFL);
        ::sigprocmask(SIG_SETMASK, &old, nullptr);
        std::freopen(out.c_str(), "w", stdout);
        std::freopen(err.c_str(), "w", stderr);
        ::execv(bin.c_str(), argv.data());
        ::_exit(127);
    }
    ::sigprocmask(SIG_SETMASK, &old, nullptr);
    REQUIRE(pid >= 0);
    return pid;
}

Proc finish(pid_t pid, const fs::path& out, const fs::path& err, std::chrono::steady_clock::time_point start) {
    int raw = 0;
    struct rusage ru {};
    ::wait4(pid, &raw, 0, &ru);
    Proc p;
    p.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    p.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -WTERMSIG(raw);
    p.max_rss_kb = ru.ru_maxrss;
    p.out = test::slurp(out);
    p.err = test::slurp(err);
    return p;
}

Proc run(const std::vector<std::string>& args) {
    static int n = 0;
    const fs::path dir = scratch("run-" + std::to_string(n++));
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = spawn(args, dir / "out", dir / "err");
    Proc p = finish(pid, dir / "out", dir / "err", start);
    fs::remove_all(dir);
    return p;
}

/// The hostile answers of docs/HOSTILE-INPUT.md that fit on a command line.
std::vector<std::pair<std::string, std::string>> hostile_answers() {
    std::vector<std::pair<std::string, std::string>> v = {
        {"huge exponent", "2^99999999999"},
        {"power tower", "10^10^10"},
        {"tower of small powers", "2^2^2^2^2^2^2^2"},
        {"exponent at the bound, huge base", "(10^29)^64"},
        {"growth by repeated powers", "((((2^64)^64)^64)^64)"},
        {"radical swell", "(1+sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7))^64"},
        {"radicals in a divisor", "1/(sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7)+sqrt(11)+sqrt(13))"},
        {"huge radicand", "sqrt(99999999999999999999999)"},
        {"fractional power with a huge denominator", "2^(1/99999999)"},
        {"fractional power with a huge numerator", "8^(99999999/3)"},
        {"huge negative exponent", "i^-99999999999999999999"},
        {"e to a huge power (fuzzer find: CLN overflow in the zero test)", "1e^3e^pi^55e"},
        {"the fuzzer's slow input", "3*sqrt(2)*e^((2+3i+i)(4jii) ^(1)/i*pi/e^ji*pi/2)*e^(2*i/e^jcos(pi/24))"},
        {"nested exponentials", "e^(e^(e^(e^(e^(e^(i))))))"},
        {"nested atan", "atan(atan(atan(atan(atan(2)))))"},
        {"trig of a huge angle", "cos(123456789012345678901234567890 pi/7)"},
        {"long digits", std::string(5000, '9')},
        {"many digits under the bound", "123456789012345678901234567890/987654321098765432109876543210"},
        {"deep brackets", std::string(10000, '(') + "1" + std::string(10000, ')')},
        {"unbalanced brackets", std::string(10000, '(')},
        {"long product", [] {
             std::string s;
             for (int i = 0; i < 300; ++i) s += "(1+i+j+k)";
             return s;
         }()},
        {"long sum", [] {
             std::string s = "1";
             for (int i = 0; i < 30000; ++i) s += "+1";
             return s;
         }()},
        {"100 KB of text", std::string(100000, 'x')},
        {"TeX input", "\\input{/etc/passwd}"},
        {"TeX write18", "\\immediate\\write18{rm -rf ~}"},
        {"TeX catcode", "\\catcode`\\^^5c=12 \\def\\x{1}"},
        {"invalid UTF-8", "\xff\xfe\xc0\xaf 1+i"},
        {"bidi and zero-width", "\u202e1+i\u200b\u2066"},
        {"spreadsheet formula", "=HYPERLINK(\"http://x\",\"1\")"},
        {"scientific notation", "1e999999999"},
        {"many decimals", "0." + std::string(200, '3')},
        // the third session's own tries
        {"nested radicals to the 64th", "(sqrt(2+sqrt(3))+sqrt(2-sqrt(3))+sqrt(5+sqrt(7)))^64"},
        {"a quaternion exponential to the 64th", "(e^(i+j+k))^64"},
        {"de Moivre at an angle without exact values", "(cos(pi/7)+i sin(pi/7))^64"},
        {"an exponential in the exponent's vector", "e^(e^(i+j)*(i+j+k))"},
        {"quotient of eighth powers of radical sums", "(sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7))^8/(sqrt(11)+sqrt(13)+sqrt(17)+sqrt(19))^8"},
        {"nested moduli to the 64th", "abs(abs(abs(abs(1+i+j+k)+i)+j)+k)^64"},
    };
    return v;
}

const std::vector<std::string> kCheck = {"check", "quaternion.product", "p=2+3i+k", "q=4+2i+3j", "--json"};

}  // namespace

TEST_CASE("hostile: every hostile answer is graded in-process within 100 ms, as a verdict") {
    const Family* f = find_family("quaternion.product");
    REQUIRE(f);
    auto q = prepare_question(*f, {{"p", "2+3i+k"}, {"q", "4+2i+3j"}}, "");
    auto answers = hostile_answers();
    answers.emplace_back("1 MB of digits", std::string(1 << 20, '7'));
    answers.emplace_back("NUL bytes", std::string("1+i\0\0\0+j", 9));
    for (const auto& [what, text] : answers) {
        INFO(what);
        const auto start = std::chrono::steady_clock::now();
        const Verdict v = check_answer(*q, GradingOptions{}, text);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        CHECK(ms < 1000 * kSlowdown);  // a hang guard; the 100 ms budget is measured by bench/
        REQUIRE(!v.feedback.empty());
        CHECK(!v.correct);
        CHECK(!v.message.empty());
        const std::string code = v.feedback[0];
        // a bound on work met by input that reads is `undecided`, for the teacher (issue 22)
        CHECK((code == "unreadable" || code == "incorrect" || code == "wrong-kind" || code == "undecided"));
    }
}

TEST_CASE("hostile: check --json on the real binary: a verdict, exit 0, bounded time and memory") {
    std::vector<std::string> args = kCheck;
    args.push_back("--answer=2+13i+8j+13k");
    // the start-up of the process (GiNaC's tables) is the baseline; an answer may add 100 ms and 64 MiB
    Proc base = run(args);
    REQUIRE(base.status == 0);
    for (int i = 0; i < 2; ++i) {
        const Proc again = run(args);
        base.ms = std::min(base.ms, again.ms);
    }
    double worst_ms = 0;
    long worst_rss_kb = 0;
    std::string worst_ms_what;
    for (const auto& [what, text] : hostile_answers()) {
        INFO(what);
        std::vector<std::string> a = kCheck;
        a.push_back("--answer=" + text);
        Proc p = run(a);
        // wall time is noisy on a loaded machine: a slow run is tried once more
        if (p.ms >= base.ms + 100) {
            const Proc again = run(a);
            if (again.ms < p.ms) p = again;
        }
        CHECK(p.status == 0);
        CHECK(p.err.empty());
        nlohmann::json j;
        REQUIRE_NOTHROW(j = nlohmann::json::parse(p.out));
        CHECK(j["correct"] == false);
        CHECK(j["score"] == 0);
        CHECK(!j["message"].get<std::string>().empty());
        const std::string code = j["feedback"][0];
        CHECK((code == "unreadable" || code == "incorrect" || code == "wrong-kind" || code == "undecided"));
        // under the sanitizers the start-up alone takes about a second and varies by more
        // than the bound: time and memory are checked in ordinary builds only (the
        // in-process test above checks the time under the sanitizers too)
        // a hang guard (a tenfold margin over the 100 ms budget, which bench/ measures side by
        // side): a busy machine must not fail it, a regression to seconds must
        if (!kSanitized) {
            CHECK(p.ms < base.ms + 1000);
            CHECK(p.max_rss_kb < base.max_rss_kb + 64 * 1024);
        }
        if (p.ms - base.ms > worst_ms) worst_ms = p.ms - base.ms, worst_ms_what = what;
        worst_rss_kb = std::max(worst_rss_kb, p.max_rss_kb - base.max_rss_kb);
    }
    MESSAGE("baseline " << base.ms << " ms, " << base.max_rss_kb << " KB; worst extra time " << worst_ms << " ms ("
                        << worst_ms_what << "), worst extra RSS " << worst_rss_kb << " KB");
}

namespace {

const char* kKey = R"key({"format": "hamilton-key/1", "title": "big", "seed": 1, "variants": [
  {"variant": 1, "questions": [
    {"id": "q1", "family": "quaternion.product", "params": {"p": "2+3i+k", "q": "4+2i+3j"}, "answer": {}},
    {"id": "q2", "family": "quaternion.inverse", "params": {"q": "2-3i+j+4k"}, "answer": {}},
    {"id": "q3", "family": "rotation.point", "params": {"point": "(1,2,3)", "axis": "(1,1,1)", "angle": "120deg"}, "answer": {}}]}]})key";

/// A class of `students` with three distinct answers each (distinct, so none is memoised).
std::string big_csv(int students, int salt) {
    std::string s = "student,variant,question,answer\n";
    for (int n = 0; n < students; ++n) {
        const std::string id = "s" + std::to_string(n);
        s += id + ",1,q1,\"2 + 13i + 8j + " + std::to_string(n % 97 + salt) + "k\"\n";
        s += id + ",1,q2,\"1/15 (" + std::to_string(n + salt) + " - i)\"\n";
        s += id + ",1,q3,\"(" + std::to_string(n) + ", 1, 2)\"\n";
    }
    return s;
}

}  // namespace

TEST_CASE("hostile: grade killed with SIGKILL or SIGINT at any moment leaves the old report or the new, never a torn one") {
    const fs::path d = scratch("kill-grade");
    test::spit(d / "key.json", kKey);
    test::spit(d / "old.csv", big_csv(50, 0));
    const int big = kSanitized ? 3000 : 20000;
    test::spit(d / "new.csv", big_csv(big, 1));
    const fs::path report = d / "report.csv";

    // the old complete report, and the complete report of the new submissions
    REQUIRE(run({"grade", (d / "key.json").string(), (d / "new.csv").string(), "--out", report.string()}).status == 0);
    const std::string fresh = test::slurp(report);
    REQUIRE(fresh.size() > 100000);
    REQUIRE(run({"grade", (d / "key.json").string(), (d / "new.csv").string(), "--out", report.string()}).status == 0);
    CHECK(test::slurp(report) == fresh);  // re-running gives identical output
    REQUIRE(run({"grade", (d / "key.json").string(), (d / "old.csv").string(), "--out", report.string()}).status == 0);
    const std::string old = test::slurp(report);

    int killed = 0;
    for (int delay_ms : {5, 20, 50, 100, 200, 400, 700, 1000, 1500}) {
        for (int sig : {SIGKILL, SIGINT}) {
            INFO("signal " << sig << " after " << delay_ms << " ms");
            const auto start = std::chrono::steady_clock::now();
            const pid_t pid = spawn({"grade", (d / "key.json").string(), (d / "new.csv").string(), "--out", report.string()},
                                    d / "o", d / "e");
            std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
            ::kill(pid, sig);
            const Proc p = finish(pid, d / "o", d / "e", start);
            if (p.status < 0) ++killed;
            const std::string now = test::slurp(report);
            CHECK((now == old || now == fresh));
            // SIGINT (not SIGKILL, which nothing can catch) leaves no temporary report beside it
            if (sig == SIGINT)
                for (const auto& e : fs::directory_iterator(d))
                    CHECK_MESSAGE(e.path().filename().string().rfind(".report.csv.hamilton-", 0) != 0, "left behind: " << e.path());
            for (const auto& e : fs::directory_iterator(d))
                if (e.path().filename().string().rfind(".report.csv.hamilton-", 0) == 0) fs::remove(e.path());
            // put the old report back for the next round
            if (now != old)
                REQUIRE(run({"grade", (d / "key.json").string(), (d / "old.csv").string(), "--out", report.string()}).status == 0);
        }
    }
    CHECK(killed > 0);  // the run lasted long enough for some kills to land mid-run
    MESSAGE("grade runs killed mid-run: " << killed << " of 18");

    // none before: a killed first run leaves no report at all
    fs::remove(report);
    const pid_t pid = spawn({"grade", (d / "key.json").string(), (d / "new.csv").string(), "--out", report.string()},
                            d / "o", d / "e");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ::kill(pid, SIGKILL);
    const Proc p = finish(pid, d / "o", d / "e", std::chrono::steady_clock::now());
    if (p.status < 0) CHECK(!fs::exists(report));
    else CHECK(test::slurp(report) == fresh);
    // and a re-run after any kill gives the identical complete report
    REQUIRE(run({"grade", (d / "key.json").string(), (d / "new.csv").string(), "--out", report.string()}).status == 0);
    CHECK(test::slurp(report) == fresh);
}

TEST_CASE("hostile: generate killed mid-run leaves the previous complete output (or none); a re-run is identical") {
    const fs::path d = scratch("kill-generate");
    const std::string spec =
        "title: Kill me\nseed: 5\nvariants: 200\nexercises:\n"
        "  - id: a\n    family: rotation.triangle\n  - id: b\n    family: quaternion.inverse\n"
        "  - id: c\n    family: rotation.compose\n  - id: d\n    family: complex.polar\n";
    test::spit(d / "spec.yaml", spec);
    const fs::path out = d / "out";
    REQUIRE(run({"generate", (d / "spec.yaml").string(), "--out", out.string(), "--variants", "3"}).status == 0);
    const std::string old_key = test::slurp(out / "key.json");
    REQUIRE(run({"generate", (d / "spec.yaml").string(), "--out", (d / "full").string()}).status == 0);
    const std::string full_key = test::slurp(d / "full" / "key.json");

    for (int delay_ms : {20, 100, 300, 600, 1000}) {
        INFO("SIGKILL after " << delay_ms << " ms");
        const pid_t pid = spawn({"generate", (d / "spec.yaml").string(), "--out", out.string()}, d / "o", d / "e");
        std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
        ::kill(pid, SIGKILL);
        finish(pid, d / "o", d / "e", std::chrono::steady_clock::now());
        const std::string key = test::slurp(out / "key.json");
        CHECK((key == old_key || key == full_key));
        // every sheet present is complete: it ends as a LaTeX document ends
        for (const auto& e : fs::directory_iterator(out)) {
            if (e.path().extension() != ".tex") continue;
            const std::string t = test::slurp(e.path());
            CHECK(t.find("\\end{document}") != std::string::npos);
        }
    }
    // a re-run gives the identical output
    REQUIRE(run({"generate", (d / "spec.yaml").string(), "--out", out.string()}).status == 0);
    CHECK(test::slurp(out / "key.json") == full_key);
    CHECK(test::slurp(out / "sheet-001.tex") == test::slurp(d / "full" / "sheet-001.tex"));
}

TEST_CASE("hostile: ids like ../../x never write outside --out") {
    const fs::path d = scratch("traversal");
    const fs::path deep = d / "a" / "b";
    fs::create_directories(deep);
    test::spit(deep / "spec.yaml",
          "title: x\nseed: 1\nexercises:\n  - id: ../../x\n    family: complex.add\n"
          "  - id: /etc/passwd\n    family: complex.sub\n");
    const Proc p = run({"generate", (deep / "spec.yaml").string(), "--out", (deep / "out").string()});
    CHECK((p.status == 0 || p.status == 2));
    // nothing appeared anywhere but in out/
    std::vector<std::string> found;
    for (const auto& e : fs::recursive_directory_iterator(d)) {
        const std::string rel = fs::relative(e.path(), d).string();
        if (rel.rfind("a/b/out", 0) == 0 || rel == "a" || rel == "a/b" || rel == "a/b/spec.yaml") continue;
        found.push_back(rel);
    }
    CHECK(found.empty());
    if (p.status == 2) {
        CHECK(p.err.find("spec.yaml:4:") != std::string::npos);
        CHECK(!fs::exists(deep / "out"));
    }
}

TEST_CASE("hostile: report cells that a spreadsheet would run as formulas are neutralised") {
    const fs::path d = scratch("formula");
    test::spit(d / "key.json", kKey);
    test::spit(d / "subs.csv",
          "student,variant,question,answer\n"
          "=cmd|' /C calc'!A0,1,q1,=1+1\n"
          "+alice,1,q2,@SUM(A1:A9)\n"
          "-bob,1,q3,\"-2+3i\"\n"
          "\"\tcarol\",1,q1,\"=HYPERLINK(\"\"http://evil\"\",\"\"x\"\")\"\n");
    const fs::path report = d / "r.csv";
    const Proc p = run({"grade", (d / "key.json").string(), (d / "subs.csv").string(), "--out", report.string()});
    REQUIRE(p.status == 0);
    const std::string r = test::slurp(report);
    // every cell: after a separator (or a line start, or an opening quote) no formula character follows
    std::istringstream lines(r);
    std::string line;
    int rows = 0;
    while (std::getline(lines, line)) {
        ++rows;
        bool start = true, quoted = false;
        for (std::size_t i = 0; i < line.size(); ++i) {
            const char c = line[i];
            if (start) {
                const char first = c == '"' && i + 1 < line.size() ? line[i + 1] : c;
                INFO("row: " << line);
                CHECK(std::string("=+-@\t").find(first) == std::string::npos);
                start = false;
            }
            if (c == '"') quoted = !quoted;
            else if (c == ',' && !quoted) start = true;
        }
    }
    CHECK(rows > 4);
    CHECK(r.find("'=cmd") != std::string::npos);
    CHECK(r.find("'=1+1") != std::string::npos);
    CHECK(r.find("'@SUM") != std::string::npos);
}

TEST_CASE("hostile: TeX in a title or course reaches the .tex escaped, never as a command") {
    const fs::path d = scratch("tex");
    test::spit(d / "spec.yaml",
          "title: '\\input{/etc/passwd} \\write18{touch /tmp/pwned} \\catcode`\\@=11 ^^5cinput $x$ # & % ~ _'\n"
          "course: '\\immediate\\write18{id} \\def\\x{y} }{ \\end{document}'\n"
          "seed: 1\nexercises:\n  - id: q1\n    family: complex.add\n");
    const Proc p = run({"generate", (d / "spec.yaml").string(), "--out", (d / "out").string()});
    REQUIRE(p.status == 0);
    for (const char* f : {"sheet-01.tex", "solutions-01.tex"}) {
        INFO(f);
        const std::string t = test::slurp(d / "out" / f);
        REQUIRE(!t.empty());
        CHECK(t.find("\\input{/etc") == std::string::npos);
        CHECK(t.find("\\write18") == std::string::npos);
        CHECK(t.find("\\catcode") == std::string::npos);
        CHECK(t.find("\\immediate") == std::string::npos);
        CHECK(t.find("\\def\\x") == std::string::npos);
        CHECK(t.find("^^5c") == std::string::npos);
        // one \end{document}: the course's did not end the document early
        CHECK(t.find("\\end{document}") == t.rfind("\\end{document}"));
    }
}

namespace {

/// Processes whose working folder lies under `dir` (a pdflatex left running there).
int processes_working_in(const fs::path& dir) {
    int n = 0;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator("/proc", ec)) {
        const std::string pid = e.path().filename().string();
        if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
        const fs::path cwd = fs::read_symlink(e.path() / "cwd", ec);
        if (!ec && cwd.string().rfind(dir.string(), 0) == 0) ++n;
    }
    return n;
}

}  // namespace

TEST_CASE("hostile: generate --pdf stopped by SIGINT or SIGTERM at any moment leaves the output as it was, no staging folder and no pdflatex") {
    REQUIRE_MESSAGE(!find_pdflatex().empty(), "pdflatex is not on PATH: run scripts/setup.sh");
    const fs::path d = scratch("stop-generate");
    const std::string spec = (fs::path(HAMILTON_SOURCE_DIR) / "examples" / "sheet.yaml").string();
    const fs::path out = d / "out";
    // the output of a finished run, which a stopped one must leave as it is
    REQUIRE(run({"generate", spec, "--variants", "2", "--out", out.string(), "--pdf"}).status == 0);
    const std::string key = test::slurp(out / "key.json");
    auto pdf_time = fs::last_write_time(out / "solutions-02.pdf");
    int stopped = 0;
    // while the sheet is solved (and the format made beside it), while pdflatex runs
    for (int delay_ms : {50, 400, 1500}) {
        for (int sig : {SIGINT, SIGTERM}) {
            INFO("signal " << sig << " after " << delay_ms << " ms");
            const pid_t pid = spawn({"generate", spec, "--variants", "3", "--seed", "77", "--out", out.string(), "--pdf"},
                                    d / "o", d / "e");
            std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
            ::kill(pid, sig);
            const Proc p = finish(pid, d / "o", d / "e", std::chrono::steady_clock::now());
            std::this_thread::sleep_for(std::chrono::milliseconds(100));  // a child that outlived it would still be there
            CHECK(processes_working_in(d) == 0);
            for (const auto& e : fs::directory_iterator(d))
                CHECK_MESSAGE(e.path().filename().string().rfind(".out.hamilton-", 0) != 0, "left behind: " << e.path());
            if (p.status == 128 + sig) {
                ++stopped;
                CHECK(p.err.find("stopped by") != std::string::npos);
                CHECK(test::slurp(out / "key.json") == key);  // the output as it was, whole
                CHECK(fs::last_write_time(out / "solutions-02.pdf") == pdf_time);
            } else if (p.status == -sig) {
                // on a loaded machine the signal can land before the handler is installed, while
                // the binary is still loading: it dies of it, having written nothing
                CHECK(delay_ms == 50);
                CHECK(test::slurp(out / "key.json") == key);
                CHECK(fs::last_write_time(out / "solutions-02.pdf") == pdf_time);
            } else {
                // it finished first: the new output in place, whole; then the old one back
                REQUIRE(p.status == 0);
                CHECK(fs::exists(out / "solutions-03.pdf"));
                REQUIRE(run({"generate", spec, "--variants", "2", "--out", out.string(), "--pdf"}).status == 0);
                REQUIRE(test::slurp(out / "key.json") == key);
                pdf_time = fs::last_write_time(out / "solutions-02.pdf");
            }
        }
    }
    CHECK(stopped >= 3);  // most signals landed mid-run
}
