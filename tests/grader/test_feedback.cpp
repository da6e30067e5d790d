// One test per feedback code of the contract, with the message the student reads.
#include <doctest/doctest.h>

#include "grader_support.h"

using namespace hamilton;
using namespace hamilton::test;

namespace {
const char* kProduct = "p=2+3i+k;q=4+2i+3j";
}

TEST_CASE("feedback: correct, with score 1 and the answer as read") {
    const Verdict v = grade("quaternion.product", kProduct, "2+13i+8j+13k");
    CHECK(v.correct);
    CHECK(v.score == 1);
    CHECK(v.feedback == std::vector<std::string>{"correct"});
    CHECK(v.message == "Correct.");
    CHECK(v.parsed == "2 + 13*i + 8*j + 13*k");
    CHECK_FALSE(v.parsed_latex.empty());
}

TEST_CASE("feedback: correct for an accepted alternative, with its message (−q for a rotation)") {
    const Verdict v = grade("rotation.quaternion", "axis=(1,1,1);angle=120deg", "-(1+i+j+k)/2");
    CHECK(v.correct);
    CHECK(v.score == 1);
    CHECK(v.message.find("same rotation") != std::string::npos);
}

TEST_CASE("feedback: unreadable points at the column") {
    const Verdict v = grade("quaternion.product", kProduct, "2 + 13i + 8j + 13q");
    CHECK_FALSE(v.correct);
    CHECK(v.score == 0);
    CHECK(first_code(v) == "unreadable");
    CHECK(v.message.rfind("Reading stopped at column ", 0) == 0);
    CHECK(v.message.find("at column 18") != std::string::npos);
    CHECK(v.parsed.empty());
}

TEST_CASE("feedback: missing for empty and blank answers") {
    for (const char* typed : {"", " ", "\t \t"}) {
        const Verdict v = grade("quaternion.product", kProduct, typed);
        CHECK(first_code(v) == "missing");
        CHECK(v.score == 0);
    }
}

TEST_CASE("feedback: wrong-kind names what was asked") {
    const Verdict v = grade("quaternion.product", kProduct, "(2,13,8)");
    CHECK(first_code(v) == "wrong-kind");
    CHECK(v.message.find("quaternion") != std::string::npos);
    const Verdict polar = grade("complex.polar", "z=1+i", "1+i");
    CHECK(first_code(polar) == "wrong-kind");
    CHECK(polar.message.find("right number") != std::string::npos);
}

TEST_CASE("feedback: order-reversed") {
    CHECK(first_code(grade("quaternion.product", kProduct, "(4+2i+3j)(2+3i+k)")) == "order-reversed");
    CHECK(first_code(grade("rotation.compose", "axis1=(1,0,0);angle1=90deg;axis2=(0,1,0);angle2=90deg", "(1+i+j+k)/2")) ==
          "order-reversed");
}

TEST_CASE("feedback: conjugate-not-inverse") {
    CHECK(first_code(grade("quaternion.inverse", "q=1+2i-3j+4k", "1-2i+3j-4k")) == "conjugate-not-inverse");
    CHECK(first_code(grade("complex.reciprocal", "z=3+4i", "3-4i")) == "conjugate-not-inverse");
}

TEST_CASE("feedback: modulus-squared") {
    CHECK(first_code(grade("quaternion.modulus", "q=1+2i-3j+4k", "30")) == "modulus-squared");
    CHECK(first_code(grade("complex.modulus", "z=3+4i", "25")) == "modulus-squared");
}

TEST_CASE("feedback: full-angle") {
    CHECK(first_code(grade("rotation.quaternion", "axis=(0,0,1);angle=90deg", "k")) == "full-angle");
    CHECK(first_code(grade("rotation.point", "point=(1,0,0);axis=(0,0,1);angle=30deg", "(1/2, sqrt(3)/2, 0)")) ==
          "full-angle");
}

TEST_CASE("feedback: wrong-direction") {
    CHECK(first_code(grade("rotation.quaternion", "axis=(0,0,1);angle=90deg", "sqrt(2)/2 - sqrt(2)/2 k")) ==
          "wrong-direction");
    CHECK(first_code(grade("complex.rotate", "z=2+i;angle=90deg", "1-2i")) == "wrong-direction");
}

TEST_CASE("feedback: axis-not-normalised") {
    CHECK(first_code(grade("rotation.quaternion", "axis=(1,1,1);angle=120deg", "1/2 + sqrt(3)/2 (i+j+k)")) ==
          "axis-not-normalised");
}

TEST_CASE("feedback: argument-quadrant") {
    CHECK(first_code(grade("complex.polar", "z=-1-i", "sqrt(2) cis(pi/4)")) == "argument-quadrant");
    CHECK(first_code(grade("complex.polar", "z=1+i", "sqrt(2) cis(-pi/4)")) == "argument-quadrant");
}

TEST_CASE("feedback: argument-not-principal names the range") {
    const Verdict v = grade("complex.polar", "z=1+i", "sqrt(2) cis(9pi/4)");
    CHECK(first_code(v) == "argument-not-principal");
    CHECK(v.message.find("[0, 2π)") != std::string::npos);
    const Verdict w = grade("complex.polar", "z=-1-i;argument=(-pi,pi]", "sqrt(2) cis(5pi/4)");
    CHECK(first_code(w) == "argument-not-principal");
    CHECK(w.message.find("(−π, π]") != std::string::npos);
}

TEST_CASE("feedback: sign-error names the component") {
    const Verdict v = grade("quaternion.product", kProduct, "2+13i+8j-13k");
    CHECK(first_code(v) == "sign-error");
    CHECK(v.score == 0);
    CHECK(v.message.find("k-component") != std::string::npos);
    // with partial credit the share of right components is scored too
    const Verdict p = grade("quaternion.product", kProduct, "2+13i+8j-13k", "auto,partial");
    CHECK(p.feedback == std::vector<std::string>{"sign-error", "partly-correct"});
    CHECK(p.score == doctest::Approx(0.75));
}

TEST_CASE("feedback: decimal-when-exact") {
    const Verdict v = grade("complex.modulus", "z=1+i", "1.4142", "exact");
    CHECK(first_code(v) == "decimal-when-exact");
    CHECK(v.score == 0);
    CHECK_FALSE(v.correct);
}

TEST_CASE("feedback: too-imprecise") {
    const Verdict v = grade("complex.modulus", "z=1+i", "1.4");
    CHECK(first_code(v) == "too-imprecise");
    CHECK(v.message.find("3 significant figures") != std::string::npos);
}

TEST_CASE("feedback: partly-correct scores the share of right components") {
    const Verdict v = grade("quaternion.product", kProduct, "2+13i+0j+0k", "auto,partial");
    CHECK(first_code(v) == "partly-correct");
    CHECK(v.score == doctest::Approx(0.5));
    CHECK(v.message.find("2 of 4") != std::string::npos);
    CHECK(first_code(grade("quaternion.product", kProduct, "2+13i+0j+0k")) == "incorrect");
}

TEST_CASE("feedback: incorrect") {
    const Verdict v = grade("quaternion.product", kProduct, "1+i+j+k");
    CHECK(first_code(v) == "incorrect");
    CHECK(v.score == 0);
    CHECK_FALSE(v.correct);
}

TEST_CASE("check: hostile input is a verdict, never an exception") {
    const std::string long_answer(5000, '1');
    for (const std::string& typed : {long_answer, std::string("((((((((((((((((((((((((((((((((((((((((((((((1"),
                                     std::string("10^10^10"), std::string("\xff\xfe"), std::string("1/0"),
                                     std::string("sqrt(-1)"), std::string("2^(1/2)^(1/2)^(1/2)")}) {
        Verdict v;
        CHECK_NOTHROW(v = grade("quaternion.product", kProduct, typed));
        CHECK_FALSE(v.correct);
    }
}

TEST_CASE("check: solved questions are cached") {
    const Family* f = find_family("quaternion.inverse");
    REQUIRE(f);
    const auto a = prepare_question(*f, params_of("q=1+2i-3j+4k"), "");
    const auto b = prepare_question(*f, params_of("q=1+2i-3j+4k"), "");
    CHECK(a.get() == b.get());
    CHECK(prepare_question(*f, params_of("q=1+i"), "").get() != a.get());
}
