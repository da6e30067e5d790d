// The grading bank (tests/grader/bank.tsv): typed answers with the verdict each must get.
#include <doctest/doctest.h>

#include "grader_support.h"

#include <map>
#include <set>

using namespace hamilton;
using namespace hamilton::test;

namespace {


}  // namespace

TEST_CASE("bank: every typed answer gets its verdict, and no wrong answer is accepted") {
    const auto rows = read_bank();
    CHECK(rows.size() >= 200);
    std::size_t mismatches = 0, false_accepts = 0;
    std::set<std::string> families, codes;
    for (const auto& r : rows) {
        families.insert(r.family);
        codes.insert(r.code);
        const Verdict v = grade(r.family, r.params, r.answer, r.mode, r.part);
        // not-simplest is right at full score (under the default form: evaluated)
        const bool should_accept = r.code == "correct" || r.code == "not-simplest";
        if (v.correct && !should_accept) {
            ++false_accepts;
            FAIL_CHECK("bank.tsv:" << r.line << ": ACCEPTED a wrong answer: " << r.family << " [" << r.params << "] "
                                   << r.part << " '" << r.answer << "' (expected " << r.code << ")");
        }
        if (first_code(v) != r.code) {
            ++mismatches;
            FAIL_CHECK("bank.tsv:" << r.line << ": " << r.family << " [" << r.params << "] " << r.part << " " << r.mode
                                   << " '" << r.answer << "': expected " << r.code << ", got " << first_code(v)
                                   << " — " << v.message << " (read as " << v.parsed << ")");
        }
        CHECK(v.score >= 0);
        CHECK(v.score <= 1);
        CHECK(v.correct == (v.score == 1 && (first_code(v) == "correct" || first_code(v) == "not-simplest")));
        CHECK(!v.message.empty());
    }
    MESSAGE(rows.size() << " bank cases, " << mismatches << " mismatches, " << false_accepts << " false accepts");
    CHECK(false_accepts == 0);
    // every family of the contract appears in the bank
    for (const Family* f : all_families()) CHECK_MESSAGE(families.count(std::string(f->name())), "no bank case for " << f->name());
    // and every feedback code of the contract (follow-through and not-unit belong to exercises
    // in steps, which come with their own bank), and no code the contract lacks
    for (const char* c : {"correct", "unreadable", "missing", "wrong-kind", "order-reversed", "conjugate-not-inverse",
                          "modulus-squared", "full-angle", "wrong-direction", "axis-not-normalised", "argument-quadrant",
                          "argument-not-principal", "sign-error", "decimal-when-exact", "too-imprecise", "partly-correct",
                          "incorrect", "not-evaluated", "not-simplest", "undecided", "degrees-as-radians",
                          "radians-as-degrees"})
        CHECK_MESSAGE(codes.count(c), "no bank case for the code " << c);
    for (const std::string& c : codes) CHECK_MESSAGE(feedback_from_name(c), "bank code " << c << " is no contract code");
}
