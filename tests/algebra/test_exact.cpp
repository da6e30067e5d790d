// The canonical form of radicals, the exact trig table and the sound zero test.
#include "algebra/exact.h"
#include "algebra/exact_zero.h"
#include "algebra/format.h"

#include "tests/test_support.h"

#include <cmath>

using namespace hamilton;
using namespace GiNaC;
using hamilton::test::ex_of;

TEST_CASE("exact: radicals are reduced, combined and cleared from denominators") {
    CHECK(text(sqrt(ex(18))) == "3*sqrt(2)");
    CHECK(text(sqrt(ex(2)) * sqrt(ex(6))) == "2*sqrt(3)");
    CHECK(text(1 / sqrt(ex(2))) == "sqrt(2)/2");
    CHECK(text(1 / (1 + sqrt(ex(2)))) == "sqrt(2) - 1");
    CHECK(text(sqrt(ex(numeric(9, 4)))) == "3/2");
    CHECK(latex(sqrt(ex(12))) == "2\\sqrt{3}");
    CHECK(canonical(sqrt(ex(18)) - 3 * sqrt(ex(2))).is_zero());
    CHECK(canonical(sqrt(ex(6)) - sqrt(ex(2)) * sqrt(ex(3))).is_zero());
}

TEST_CASE("exact: cos and sin of every multiple of pi/12, as a student writes them") {
    CHECK(text(*exact_cos_pi(numeric(1, 12))) == "(sqrt(6) + sqrt(2))/4");
    CHECK(text(*exact_cos_pi(numeric(5, 12))) == "(sqrt(6) - sqrt(2))/4");
    CHECK(text(*exact_sin_pi(numeric(1, 12))) == "(sqrt(6) - sqrt(2))/4");
    CHECK(text(*exact_cos_pi(numeric(1, 3))) == "1/2");
    CHECK(text(*exact_sin_pi(numeric(1, 3))) == "sqrt(3)/2");
    CHECK(text(*exact_cos_pi(numeric(2, 3))) == "-1/2");
    CHECK(text(*exact_cos_pi(numeric(7, 6))) == "-sqrt(3)/2");
    CHECK(text(*exact_sin_pi(numeric(-1, 2))) == "-1");
    CHECK(text(*exact_cos_pi(numeric(1, 8))) == "sqrt(2 + sqrt(2))/2");
    CHECK(text(*exact_cos_pi(numeric(1, 5))) == "(1 + sqrt(5))/4");
    // every multiple of π/12 agrees with the floating-point value
    for (int n = -24; n <= 24; ++n) {
        CAPTURE(n);
        const auto c = exact_cos_pi(numeric(n, 12)), s = exact_sin_pi(numeric(n, 12));
        REQUIRE(c);
        REQUIRE(s);
        CHECK(approx(*c) == doctest::Approx(std::cos(n * M_PI / 12)).epsilon(1e-12));
        CHECK(approx(*s) == doctest::Approx(std::sin(n * M_PI / 12)).epsilon(1e-12));
        CHECK(equal_exactly(canonical(*c * *c + *s * *s), 1) == Truth::yes);
    }
    CHECK_FALSE(exact_cos_pi(numeric(1, 7)));
}

TEST_CASE("exact: the zero test proves nested-radical identities and rejects near misses") {
    CHECK(equal_exactly(sqrt(2 + sqrt(ex(3))), (sqrt(ex(6)) + sqrt(ex(2))) / 2) == Truth::yes);
    CHECK(equal_exactly(sqrt(2 + sqrt(ex(2))) / 2, *exact_cos_pi(numeric(1, 8))) == Truth::yes);
    CHECK(equal_exactly(sqrt(ex(6)), sqrt(ex(2)) * sqrt(ex(3))) == Truth::yes);
    CHECK(equal_exactly(sqrt(2 + sqrt(ex(3))), (sqrt(ex(6)) + sqrt(ex(2))) / 2 + numeric(1, 1000000000)) == Truth::no);
    CHECK(equal_exactly(ex_of("1/3"), ex_of("333/1000")) == Truth::no);
    CHECK(equal_exactly(2 * Pi / 3, ex_of("2*Pi/3")) == Truth::yes);
    CHECK(equal_exactly(Pi, ex_of("355/113")) == Truth::no);
    CHECK(equal_exactly(exact_cos(atan(ex(2))), sqrt(ex(5)) / 5) == Truth::yes);
}

TEST_CASE("exact: atan terms tied to pi are never split off as independent of pi (regression)") {
    // atan(1/2) + atan(2) = π/2: unknown is allowed, a wrong "no" is not
    CHECK(equal_exactly(atan(ex(numeric(1, 2))) + atan(ex(2)), Pi / 2) != Truth::no);
    CHECK(equal_exactly(atan(ex(2)) + Pi, Pi + atan(ex(2))) == Truth::yes);
    CHECK(equal_exactly(atan(ex(2)), Pi / 3) == Truth::no);
}

TEST_CASE("exact: a value beyond CLN's float range is undecided, not an exception (fuzz regression)") {
    // e^(pi^55) overflows CLN's floats; the zero test must answer, not throw
    const ex huge = exp(pow(Pi, 55));
    CHECK_NOTHROW(is_zero_exactly(huge - 1));
    CHECK(is_zero_exactly(huge - 1) != Truth::yes);
    const double a = approx(huge);
    CHECK((std::isnan(a) || a > 1e300));
}
