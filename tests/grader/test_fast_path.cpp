// The fast exact path of `hamilton compare` (algebra/fast_reader.h): wherever it does not
// decline, it must give exactly what the slow path (read_answer + compare) gives — the kind,
// the value, the echo, the decimal use, the verdict and the output line — and wherever
// read_answer reports an error, it must decline.
#include <doctest/doctest.h>

#include "algebra/exact.h"
#include "algebra/exact_zero.h"
#include "algebra/fast_reader.h"
#include "algebra/reader_bounds.h"
#include "grader/compare.h"
#include "grader/equivalence.h"
#include "grader_support.h"

#include <ginac/ginac.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace hamilton;

namespace {

GiNaC::ex to_ex(const Surd& s) {
    GiNaC::ex e = 0;
    for (const Surd::Term& t : s)
        e += GiNaC::numeric(t.coef.num, t.coef.den) * GiNaC::sqrt(GiNaC::ex(GiNaC::numeric(long(t.radicand))));
    return canonical(e);
}

bool same_ex(const GiNaC::ex& a, const GiNaC::ex& b) { return equal_exactly(a, b) == Truth::yes; }

struct Tally {
    std::size_t readings = 0, fast = 0, errors = 0;
    std::size_t pairs = 0, pairs_fast = 0, pairs_equal = 0;
};

/// One string read both ways: if read_fast does not decline, everything must agree; if
/// read_answer throws, read_fast must decline.
void check_reading(const std::string& text, Tally& tally) {
    ++tally.readings;
    std::optional<Reading> slow;
    try {
        slow = read_answer(text);
    } catch (const ReadError&) {
    }
    const auto fast = read_fast(text);
    if (!slow) {
        ++tally.errors;
        CHECK_MESSAGE(!fast, "read_answer fails, read_fast reads: " << text);
        return;
    }
    if (!fast) return;
    ++tally.fast;
    INFO("answer: " << text);
    REQUIRE(fast->kind == slow->value.kind);
    CHECK(fast->plain == slow->plain);
    CHECK(fast->latex == slow->latex);
    CHECK(fast->decimals.any == slow->decimals.any);
    CHECK(fast->decimals.min_significant == slow->decimals.min_significant);
    CHECK(fast->decimals.half_unit == slow->decimals.half_unit);
    std::vector<GiNaC::ex> want = slow->value.components;
    if (slow->value.kind == Kind::polar) {  // fast keeps the complex number r·cis θ
        const auto [c, s] = exact_cos_sin(want[1]);
        want = {canonical(want[0] * c), canonical(want[0] * s)};
    }
    REQUIRE(fast->components.size() == want.size());
    for (std::size_t i = 0; i < want.size(); ++i)
        CHECK_MESSAGE(same_ex(to_ex(fast->components[i]), want[i]),
                      "component " << i << ": " << fast->components[i].str() << " vs " << want[i]);
}

/// compare_line's verdict by the slow path alone: nullopt for an error line.
std::optional<std::pair<bool, std::string>> slow_verdict(const std::string& expected, const std::string& answer,
                                                         Kind kind, GradingMode mode) {
    Reading e, a;
    try {
        e = read_answer(expected);
    } catch (const ReadError&) {
        return std::nullopt;
    }
    const auto target = adapt(Operand::of(e.value), kind);
    if (!target) return std::nullopt;
    try {
        a = read_answer(answer);
    } catch (const ReadError&) {
        return std::nullopt;
    }
    EquivalenceOptions eo;
    eo.mode = mode;
    const Comparison c = compare(Operand::of(a.value), AnswerDecimals::of(answer, a.decimals), *target, eo);
    return std::make_pair(c.outcome == Outcome::equal, a.plain);
}

void check_pair(const std::string& expected, const std::string& answer, Kind kind, GradingMode mode, Tally& tally) {
    ++tally.pairs;
    // the production fast path itself (grader/compare.h), against the GiNaC path
    const auto fast = fast_verdict(expected, answer, kind, mode);
    if (!fast) return;
    ++tally.pairs_fast;
    const auto slow = slow_verdict(expected, answer, kind, mode);
    INFO("kind " << kind_name(kind) << ", expected: " << expected << ", answer: " << answer);
    REQUIRE_MESSAGE(slow, "the slow path reports an error where the fast path decides");
    CHECK(fast->equal == slow->first);
    CHECK(fast->parsed == slow->second);
    if (fast->equal) ++tally.pairs_equal;
}

/// The line compare_line wrote before the fast path, for a well-formed line.
std::string slow_line(const nlohmann::ordered_json& in) {
    nlohmann::ordered_json out;
    out["id"] = in.contains("id") ? in["id"] : nlohmann::ordered_json(nullptr);
    const auto v = slow_verdict(in["expected"].get<std::string>(), in["answer"].get<std::string>(),
                                kind_from_name(in["kind"].get<std::string>()),
                                in.contains("mode") ? grading_mode_from_name(in["mode"].get<std::string>())
                                                    : GradingMode::exact);
    if (!v) return "";
    out["equal"] = v->first;
    out["parsed"] = v->second;
    return out.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

// ---- random expressions ---------------------------------------------------------------

class Gen {
public:
    explicit Gen(unsigned seed) : rng_(seed) {}

    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

    std::string angle() {
        static const char* forms[] = {"pi/12", "pi/6", "pi/4", "pi/3", "pi/2", "2pi/3", "3*pi/4", "5pi/6", "pi",
                                      "7*pi/6", "-pi/4", "5pi/12", "-7pi/12", "11pi/12", "pi/8", "pi/5", "30deg",
                                      "45°", "135deg", "22°30'", "0", "1", "2*pi", "9pi/4", "-pi/3"};
        return forms[pick(int(std::size(forms)))];
    }

    std::string leaf() {
        switch (pick(16)) {
        case 0: return std::to_string(pick(10));
        case 1: return std::to_string(pick(7) + 1) + "/" + std::to_string(pick(6) + 1);
        case 2: { static const char* d[] = {"0.5", "1.25", "2.0", ".75", "0.333", "10.50"}; return d[pick(6)]; }
        case 3: return "sqrt(" + std::to_string(pick(30)) + ")";
        case 4: return "√" + std::to_string(pick(13) + 1);
        case 5: { static const char* u[] = {"i", "j", "k", "-i", "2i", "3k"}; return u[pick(6)]; }
        case 6: return std::string(pick(2) ? "cos(" : "sin(") + angle() + ")";
        case 7: return "tan(" + angle() + ")";
        case 8: return "cis(" + angle() + ")";
        case 9: return "e^(i*" + angle() + ")";
        case 10: { static const char* a[] = {"atan(sqrt(3))", "atan(1)", "atan(2-sqrt(3))", "atan(-1)", "atan(2)", "atan(0)"}; return "cos(" + std::string(a[pick(6)]) + ")"; }
        case 11: { static const char* p[] = {"2^(1/2)", "8^(1/2)", "(1/4)^(1/2)", "27^(-1/2)", "3^(3/2)", "2^(1/3)", "(-2)^(1/2)", "0^(-1/2)"}; return p[pick(8)]; }
        case 12: { static const char* x[] = {"pi", "e", "sqrt(2+sqrt(3))", "sqrt(-1)", "1/0", "0^0", "exp(j*pi/2)", "e^((i+j+k)*pi/(3*sqrt(3)))"}; return x[pick(8)]; }
        case 13: return "(" + std::to_string(pick(5)) + ", " + std::to_string(pick(5)) + ", " + std::to_string(pick(5)) + ")";
        case 14: return "exp(" + std::string(pick(2) ? "k*" : "-i*") + angle() + ")";
        default: return std::to_string(pick(4) + 1) + "*sqrt(" + std::to_string(pick(4) + 2) + ")";
        }
    }

    std::string expr(int depth) {
        if (depth <= 0 || pick(3) == 0) return leaf();
        const std::string a = expr(depth - 1);
        switch (pick(9)) {
        case 0: return a + " + " + expr(depth - 1);
        case 1: return a + " - " + expr(depth - 1);
        case 2: return "(" + a + ")*(" + expr(depth - 1) + ")";
        case 3: return "(" + a + ")/(" + expr(depth - 1) + ")";
        case 4: return "(" + a + ")^" + std::to_string(pick(7) - 2);
        case 5: return "-(" + a + ")";
        case 6: return std::to_string(pick(5) + 1) + "(" + a + ")";
        case 7: return "(" + a + ")(" + expr(depth - 1) + ")";
        default: return "sqrt(" + std::to_string(pick(20)) + ")*(" + a + ")";
        }
    }

    /// A top-level form: plain expressions, tuples, polar forms, matrices.
    std::string answer() {
        switch (pick(8)) {
        case 0: return "(" + expr(1) + ", " + expr(1) + ", " + expr(1) + ")";
        case 1: return "(" + expr(1) + ", " + expr(1) + ", " + expr(1) + ", " + expr(1) + ")";
        case 2: return "(" + expr(1) + ", " + expr(1) + ")";
        case 3: return expr(1) + "*(cos(" + angle() + ") + i*sin(" + angle() + "))";
        case 4: return std::string(pick(2) ? "-" : "") + expr(0) + " cis(" + angle() + ")";
        case 5: return expr(0) + "*e^(i*" + angle() + ")";
        case 6: return "[[" + expr(0) + ", 0, 0], [0, " + expr(0) + ", 0], [0, 0, 1]]";
        default: return expr(3);
        }
    }

    /// Something equal to e, written differently.
    std::string equal_form(const std::string& e) {
        switch (pick(6)) {
        case 0: return "(" + e + ")*1";
        case 1: return "2*(" + e + ")/2";
        case 2: return "(" + e + ") + sqrt(2) - sqrt(2)";
        case 3: return "(" + e + ")*(cos(pi/12)^2 + sin(pi/12)^2)";
        case 4: return "sqrt(6)/(sqrt(2)*sqrt(3))*(" + e + ")";
        default: return "(" + e + ")^1";
        }
    }

private:
    std::mt19937 rng_;
};

const Kind kKinds[] = {Kind::quaternion, Kind::complex, Kind::point, Kind::scalar, Kind::matrix, Kind::polar};

}  // namespace

TEST_CASE("fast path: hand-picked readings agree with read_answer, and errors decline") {
    Tally t;
    for (const char* s : {
             "2 + 13i + 8j + 13k", "(2, 13, 8, 13)", "(3, 1, 2)", "(3, 4)", "3i + j + 2k", "A' = (1.366, 0.366, 0)",
             "1/30 (2+3i-j-4k)", "(2+3i-j-4k)/30", "\\frac{1}{30}(2+3i-j-4k)", "(1+i)(1-i)", "ij", "(1+2i)/(3-j)",
             "3√2(cos(π/4) + i sin(π/4))", "3*sqrt(2)*cis(pi/4)", "3√2 e^(iπ/4)", "e^(i*pi/4)", "-cis(pi/3)",
             "cos(pi/3) + i sin(pi/6)", "1 + cis(pi/2)", "cis(pi/4)/2", "2e^(9iπ/4)", "cos 45° + i sin(π/4)",
             "45°", "22°30′", "sqrt(18)", "√2^3", "2^(1/2)", "8^(2/3)", "i^2", "-i^2", "2^-1", "q⁻¹", "2²",
             "cos(pi/12)", "sin(5pi/12)", "tan(pi/3)", "tan(pi/2)", "atan(sqrt(3))", "cos(atan(2-sqrt(3)))",
             "cos(pi/8)", "sqrt(2+sqrt(3))", "pi", "e", "cos(1)", "atan(2)", "1/0", "0^0", "sqrt(-4)", "(-8)^(1/3)",
             "∛8", "∜16", "e^(jπ/2)", "e^((i+j+k)π/(3√3))", "exp(k*pi/3)", "[[1,0,0],[0,1,0],[0,0,1]]",
             "[[1,2],[3,4]]", "(1,2,3,4,5)", "((1,2),3)", "2(1, 2, 3)", "0.333", "1.366", "10.50", "2.0",
             "123456789012345678901234567890", "0.000000000000000000001", "(1+sqrt(2)+sqrt(3)+sqrt(5))^8",
             "1/(1+sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7))", "1/(1+sqrt(2)+sqrt(3)+sqrt(5))", "(1+i+j+k)^64",
             "(1+i+j+k)^-64", "(1+sqrt(2))^64", "(sqrt(2)+sqrt(3)+sqrt(5)+i+j)^6", "sqrt(100000007)",
             "sqrt(99999989)", "sqrt(99999989)*sqrt(99999971)", "1/(sqrt(99999989)+sqrt(99999971))",
             "(10^9+sqrt(2))^3", "2^64", "2^65", "(1/3)^40", "cos(pi/12)^64", "cis(pi/12)^24", "1/2i", "6/2(1+2)",
             "e^iπ/4", "2^1/2", "--2", "pi/pi", "cos(2pi/3)/cos(pi/3)", "sqrt(1/2)*sqrt(8)", "(sqrt(2)/2)*(1+i)"}) {
        check_reading(s, t);
    }
    MESSAGE(t.fast << " of " << t.readings << " read fast, " << t.errors << " errors");
    // a fast reader that declined everything would agree with everything: most are read fast
    CHECK(t.fast >= 50);
}

TEST_CASE("fast path: the everyday notations are read fast, not passed to the slow reader") {
    for (const char* s : {"2 + 13i + 8j + 13k", "(2, 13, 8, 13)", "(3, 1, 2)", "3i + j + 2k", "1/30 (2+3i-j-4k)",
                          "\\frac{1}{30}(2+3i-j-4k)", "3√2(cos(π/4) + i sin(π/4))", "3*sqrt(2)*cis(pi/4)", "3√2 e^(iπ/4)",
                          "sqrt(18)", "cos(pi/12)", "[[1,0,0],[0,1,0],[0,0,1]]", "0.333", "22.5"})
        CHECK_MESSAGE(read_fast(s).has_value(), "declined: " << std::string(s));
}

TEST_CASE("fast path: every answer of the grading bank reads alike, and pairs judge alike") {
    std::map<std::string, std::vector<std::string>> groups;  // family+params+part → answers
    Tally t;
    for (const test::BankRow& row : test::read_bank()) {
        check_reading(row.answer, t);
        groups[row.family + "|" + row.params + "|" + row.part].push_back(row.answer);
    }
    for (const auto& [key, answers] : groups)
        for (const std::string& e : answers)
            for (const std::string& a : answers)
                for (Kind k : kKinds) {
                    check_pair(e, a, k, GradingMode::exact, t);
                    check_pair(e, a, k, GradingMode::automatic, t);
                }
    MESSAGE(t.fast << " of " << t.readings << " bank answers read fast; " << t.pairs_fast << " of " << t.pairs
                   << " pairs judged fast (" << t.pairs_equal << " equal)");
    // the comparisons above hold only where the fast path decides: it must decide most
    CHECK(t.fast * 10 >= t.readings * 8);
    CHECK(t.pairs_fast * 10 >= t.pairs * 2);
    CHECK(t.pairs_equal > 1000);
}

TEST_CASE("fast path: every line of the baseline corpus gives the slow path's line") {
    // the baseline corpus, carried in tests/ (a copy of shared/bench/corpus.jsonl)
    const std::string path = std::string(HAMILTON_SOURCE_DIR) + "/tests/grader/corpus.jsonl";
    REQUIRE(std::filesystem::exists(path));
    std::ifstream in(path);
    Tally t;
    std::size_t lines = 0, fast_lines = 0;
    for (std::string line; std::getline(in, line);) {
        if (line.empty()) continue;
        ++lines;
        const auto j = nlohmann::ordered_json::parse(line);
        nlohmann::ordered_json q = {{"id", j["id"]}, {"kind", j["kind"]}, {"expected", j["expected"]}, {"answer", j["answer"]}};
        const std::string e = j["expected"], a = j["answer"];
        check_reading(e, t);
        check_reading(a, t);
        const Kind kind = kind_from_name(j["kind"].get<std::string>());
        const std::size_t before = t.pairs_fast;
        check_pair(e, a, kind, GradingMode::exact, t);
        if (t.pairs_fast > before) ++fast_lines;
        check_pair(e, a, kind, GradingMode::automatic, t);
        // and the line itself, byte for byte
        INFO(line);
        CHECK(compare_line(q.dump()) == slow_line(q));
    }
    MESSAGE(fast_lines << " of " << lines << " corpus lines take the fast path");
    CHECK(fast_lines * 10 >= lines * 9);  // the point of the fast path: nearly all lines
}

TEST_CASE("fast path: random expressions, read both ways, judge alike") {
    Gen g(20240601);
    Tally t;
    for (int n = 0; n < 3000; ++n) {
        const std::string e = g.answer();
        check_reading(e, t);
        const std::string same = g.equal_form(e);
        const std::string other = g.answer();
        const Kind k = kKinds[g.pick(int(std::size(kKinds)))];
        check_pair(e, same, k, GradingMode::exact, t);
        check_pair(e, other, k, GradingMode::exact, t);
        check_pair(e, same, Kind::quaternion, GradingMode::automatic, t);
    }
    MESSAGE(t.fast << " of " << t.readings << " random answers read fast (" << t.errors << " errors); "
                   << t.pairs_fast << " of " << t.pairs << " pairs judged fast, " << t.pairs_equal << " equal");
    CHECK(t.pairs_equal > 100);
    CHECK(t.fast * 3 >= t.readings);
    CHECK(t.pairs_fast > 1000);
}

TEST_CASE("fast path: the evaluator's work bound is mirrored: read_answer's errors decline") {
    // powers and quotients on both sides of the 400 term-products bound, and of the
    // 4-radicals-in-a-divisor bound
    Tally t;
    for (int n = -40; n <= 64; ++n) {
        const std::string e = std::to_string(n);
        for (const char* base :
             {"(1+sqrt(2)+sqrt(3))", "(1+i+j+k)", "(1+sqrt(2)+i+j)", "(sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7))",
              "(1+sqrt(2)+sqrt(3)+sqrt(5)+sqrt(6))", "(cos(pi/12)+i*sin(pi/12))", "(1/2+sqrt(3)/2*k)",
              "(2+sqrt(2))", "(1/3+sqrt(5)/7*i)"}) {
            const std::string b = base;
            check_reading(b + "^" + e, t);
            check_reading(b + "^" + e + "*(1+sqrt(2)+sqrt(3)+i)", t);
            check_reading("(1+sqrt(2)+sqrt(3)+i)/" + b + "^" + e, t);
            check_reading(b + "^(" + e + "/2)", t);
        }
    }
    for (int m = 1; m <= 12; ++m) {
        std::string product = "1";
        for (int r = 0; r < m; ++r) product += "*(1+sqrt(" + std::to_string(2 + r) + ")+i+j+k)";
        check_reading(product, t);
        check_reading("1/(" + product + ")", t);
    }
    MESSAGE(t.fast << " of " << t.readings << " read fast, " << t.errors << " errors (all declined)");
    CHECK(t.errors > 50);
    CHECK(t.fast > 1000);  // both sides of each bound: read fast below it, declined above
}

TEST_CASE("fast path: the radicand and divisor bounds of ReaderBounds are one for both readers") {
    using reading::ReaderBounds;
    const std::string inside = std::to_string(ReaderBounds::max_radicand);
    const std::string past = std::to_string(ReaderBounds::max_radicand + 1);
    Tally t;
    for (const std::string& s : std::vector<std::string>{"sqrt(" + inside + ")", "sqrt(" + past + ")",
                                                         "sqrt(1/" + inside + ")", "sqrt(1/" + past + ")",
                                                         "1/(sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7))",
                                                         "1/(sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7)+sqrt(11))"})
        check_reading(s, t);
    CHECK(t.errors == 3);
    // inside the bound the fast reader reads it too, rather than declining
    CHECK(read_fast("sqrt(" + inside + ")"));
    CHECK(read_fast("sqrt(1/" + inside + ")"));
}

TEST_CASE("fast path: compare_line keeps the slow path's lines for modes, kinds and errors") {
    for (const char* line : {
             R"J({"id": 1, "kind": "point", "expected": "(1,2,3)", "answer": "i + 2j + 3k"})J",
             R"J({"id": 2, "kind": "point", "expected": "(1,2,3)", "answer": "1 + i + 2j + 3k"})J",
             R"J({"id": [1, {"a": 2}], "kind": "complex", "expected": "sqrt(3) + i", "answer": "2cis(pi/6)"})J",
             R"J({"id": "x", "kind": "scalar", "expected": "2", "answer": "(1+i)(1-i)"})J",
             R"J({"id": 3.5, "kind": "quaternion", "expected": "0.5", "answer": "1/2", "mode": "auto"})J",
             R"J({"id": null, "kind": "complex", "expected": "1/3", "answer": "0.333", "mode": "auto"})J",
             R"J({"kind": "complex", "expected": "1/2", "answer": "0.5", "mode": "exact"})J",
             R"J({"id": 4, "kind": "polar", "expected": "2cis(pi/3)", "answer": "2cis(7pi/3)"})J",
             R"J({"id": 5, "kind": "matrix", "expected": "[[1,0,0],[0,1,0],[0,0,1]]", "answer": "[[1,0,0],[0,cos(0),0],[0,0,1]]"})J",
             R"J({"id": 6, "kind": "scalar", "expected": "i", "answer": "1"})J",
         }) {
        const auto j = nlohmann::ordered_json::parse(line);
        const std::string slow = slow_line(j);
        const std::string got = compare_line(line);
        INFO(line);
        if (slow.empty()) CHECK(got.find("\"error\"") != std::string::npos);
        else CHECK(got == slow);
    }
}

TEST_CASE("fast path: lines at the edge of the fast JSON reader give the DOM path's line") {
    // each is either read alike by both parsers or left to the DOM path by the fast one
    for (const char* line : {
             R"J({"id": 7, "kind": "complex", "expected": "1+i", "answer": "i+1", "family": "x", "n": [1, {"a": null}]})J",
             R"J({"id": 8, "kind": "complex", "expected": "2", "answer": "1", "answer": "2"})J",
             R"J({"id": 9, "id": "nine", "kind": "scalar", "expected": "2", "answer": "2"})J",
             R"J({"id": "\u0041", "kind": "scalar", "expected": "2", "answer": "\u0032"})J",
             R"J({"id": "tab\tquote\"slash\/", "kind": "scalar", "expected": "2", "answer": "4/2"})J",
             R"J({"id": 10, "kind": "scalar", "expected": "1/3", "answer": "0.3333", "mode": "numeric", "tolerance": 0.001})J",
             R"J({"id": 123456789012345678901234, "kind": "scalar", "expected": "2", "answer": "2"})J",
             R"J({"id": -0, "kind": "scalar", "expected": "2", "answer": "2"})J",
             R"J({"id": 1e2, "kind": "scalar", "expected": "2", "answer": "2"})J",
             R"J({"id": true, "kind": "scalar", "expected": "2", "answer": "2"})J",
             R"J(  {"id": 11, "kind": "scalar", "expected": "sqrt(8)", "answer": "2sqrt(2)"}  )J",
             "{\"id\": 12, \"kind\": \"scalar\", \"expected\": \"2\", \"answer\": \"2\"}\r",
             "\xEF\xBB\xBF{\"id\": 13, \"kind\": \"scalar\", \"expected\": \"2\", \"answer\": \"2\"}",
         }) {
        const auto j = nlohmann::ordered_json::parse(line);
        INFO(line);
        CHECK(compare_line(line) == slow_line(j));
    }
    // not JSON for nlohmann: the DOM path's error line, whatever the fast reader thinks
    for (const char* line : {
             R"J({"id": 14, "kind": "scalar", "expected": "2", "answer": "2"} x)J",
             R"J({"id": 15, "kind": "scalar", "expected": "2", "answer": "2"}})J",
             R"J({"id": 01, "kind": "scalar", "expected": "2", "answer": "2"})J",
             R"J({"id": "\ud800", "kind": "scalar", "expected": "2", "answer": "2"})J",
             "{\"id\": \"a\x01\", \"kind\": \"scalar\", \"expected\": \"2\", \"answer\": \"2\"}",
             "{\"id\": \"\xC3\", \"kind\": \"scalar\", \"expected\": \"2\", \"answer\": \"2\"}",
         }) {
        INFO(line);
        CHECK(compare_line(line).find("\"error\":\"not valid JSON") != std::string::npos);
    }
}
