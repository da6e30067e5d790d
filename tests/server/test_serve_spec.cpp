// The spec's serve: block: defaults, each option, each mistake refused with its line and field.
#include "generator/spec.h"

#include <doctest/doctest.h>

#include <string>

using hamilton::parse_spec;
using hamilton::ServeSpec;
using hamilton::SpecError;

namespace {

std::string spec_with(const std::string& serve) {
    return "title: T\nseed: 1\nexercises:\n  - id: q1\n    family: complex.add\n" + serve;
}

}  // namespace

TEST_CASE("serve spec: without a block, assignment with 3 attempts, no penalty, solutions after the attempt") {
    const ServeSpec s = parse_spec(spec_with(""), "s.yaml").serve;
    CHECK(s.mode == ServeSpec::Mode::assignment);
    CHECK(s.attempts == 3);
    CHECK(s.penalty == 0);
    CHECK(s.solutions == ServeSpec::Solutions::after_attempt);
    CHECK_FALSE(s.deadline);
}

TEST_CASE("serve spec: every option read; practice defaults to unlimited attempts") {
    const ServeSpec s = parse_spec(spec_with("serve: {mode: assignment, attempts: 5, penalty: 0.1, solutions: after-deadline, "
                                             "deadline: 2027-01-15T17:00:00Z}\n"),
                                   "s.yaml")
                            .serve;
    CHECK(s.attempts == 5);
    CHECK(s.penalty == doctest::Approx(0.1));
    CHECK(s.solutions == ServeSpec::Solutions::after_deadline);
    REQUIRE(s.deadline);
    CHECK(hamilton::format_utc_time(*s.deadline) == "2027-01-15T17:00:00Z");
    CHECK(*s.deadline == 1800032400);
    const ServeSpec p = parse_spec(spec_with("serve: {mode: practice}\n"), "s.yaml").serve;
    CHECK_FALSE(p.attempts);
    CHECK_FALSE(parse_spec(spec_with("serve: {attempts: unlimited}\n"), "s.yaml").serve.attempts);
}

TEST_CASE("serve spec: mistakes are SpecErrors naming the line and the field") {
    const auto message = [](const std::string& serve) {
        try {
            parse_spec(spec_with(serve), "s.yaml");
        } catch (const SpecError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK(message("serve: {mode: exam}\n") == "s.yaml:6: serve.mode: \"exam\" is not a mode; expected assignment or practice");
    CHECK(message("serve: {attempts: 0}\n").find("s.yaml:6: serve.attempts: must be between 1 and 1000") == 0);
    CHECK(message("serve: {penalty: 1.5}\n").find("s.yaml:6: serve.penalty:") == 0);
    CHECK(message("serve: {solutions: after-deadline}\n").find("serve.solutions: after-deadline needs a deadline") !=
          std::string::npos);
    CHECK(message("serve: {deadline: 2027-02-30T10:00Z}\n").find("serve.deadline:") != std::string::npos);
    CHECK(message("serve: {deadline: \"2027-01-15 17:00\"}\n").find("serve.deadline:") != std::string::npos);
    CHECK(message("serve: {atempts: 2}\n").find("did you mean attempts?") != std::string::npos);
    CHECK(message("serve: 3\n").find("serve: expected a mapping") != std::string::npos);
}

TEST_CASE("serve spec: UTC times read and written back, leap days included") {
    CHECK(hamilton::parse_utc_time("1970-01-01T00:00Z") == 0);
    CHECK(hamilton::parse_utc_time("2024-02-29T12:30:15Z") == 1709209815);
    CHECK_FALSE(hamilton::parse_utc_time("2023-02-29T12:30Z"));
    CHECK_FALSE(hamilton::parse_utc_time("2024-02-29T24:00Z"));
    CHECK_FALSE(hamilton::parse_utc_time("2024-02-29T12:30+01:00"));
    CHECK(hamilton::format_utc_time(1709209815) == "2024-02-29T12:30:15Z");
}
