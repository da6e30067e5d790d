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
    // atan(1/2) + atan(2) = π/2: a wrong "no" was the bug; the Gaussian-prime layer proves it
    CHECK(equal_exactly(atan(ex(numeric(1, 2))) + atan(ex(2)), Pi / 2) == Truth::yes);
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

TEST_CASE("exact: products of cos and sin of rational multiples of pi become sums (issue 11)") {
    const ex c = cos(Pi / 18), s = sin(Pi / 18);
    CHECK(canonical(c * c + s * s).is_equal(1));
    CHECK(text(c * c - s * s) == "cos(pi/9)");
    CHECK(text(2 * s * c) == "sin(pi/9)");
    // no trig left squared, none in a denominator: |q|² of a 20° rotation quaternion is 1
    CHECK(canonical(1 / (c * c + s * s)).is_equal(1));
    // angles reduced into [0, π]: cos 200° = cos 160°, sin 200° = −sin 160°
    CHECK(text(cos(Pi * numeric(10, 9))) == "cos(8*pi/9)");
    CHECK(text(sin(Pi * numeric(10, 9))) == "-sin(8*pi/9)");
    // a product of two different angles: cos a cos b = (cos(a−b) + cos(a+b))/2
    CHECK(text(cos(Pi / 9) * cos(Pi / 18)) == "(sqrt(3) + 2*cos(pi/18))/4");
}

TEST_CASE("exact: nested radicals multiply under one root and denest (issue 11)") {
    const ex p = sqrt(8 - 2 * sqrt(ex(6)) - 2 * sqrt(ex(2))) * sqrt(8 + 2 * sqrt(ex(6)) + 2 * sqrt(ex(2))) / 8;
    CHECK(text(p) == "(sqrt(6) - sqrt(2))/4");
    CHECK(text(sqrt(2 + sqrt(ex(3)))) == "(sqrt(6) + sqrt(2))/2");
    CHECK(text(sqrt(3 - 2 * sqrt(ex(2)))) == "sqrt(2) - 1");
    CHECK(text(sqrt(2 + sqrt(ex(2)))) == "sqrt(2 + sqrt(2))");  // 4 − 2 is no square: stays nested
    // the printed form takes a shared coefficient inside: (1+√5)/16·√(10−2√5) = √(10+2√5)/8
    CHECK(text((1 + sqrt(ex(5))) * sqrt(10 - 2 * sqrt(ex(5))) / 16) == "sqrt(10 + 2*sqrt(5))/8");
}

TEST_CASE("exact: the zero test decides cyclotomic identities and relations between arctangents (issue 11)") {
    CHECK(equal_exactly(cos(Pi / 9), cos(2 * Pi / 9) + cos(4 * Pi / 9)) == Truth::yes);
    CHECK(equal_exactly(cos(Pi / 7) - cos(2 * Pi / 7) + cos(3 * Pi / 7), numeric(1, 2)) == Truth::yes);
    CHECK(equal_exactly(cos(Pi / 7) - cos(2 * Pi / 7) + cos(3 * Pi / 7), numeric(1, 2) + numeric(1, 1000000000)) == Truth::no);
    // Gauss: 16 cos(2π/17) as radicals
    const ex r17 = sqrt(ex(17));
    const ex gauss = (-1 + r17 + sqrt(34 - 2 * r17) + 2 * sqrt(17 + 3 * r17 - sqrt(34 - 2 * r17) - 2 * sqrt(34 + 2 * r17))) / 16;
    CHECK(equal_exactly(cos(2 * Pi / 17), gauss) == Truth::yes);
    CHECK(equal_exactly(pow(5 * sqrt(ex(2)) - 7, 7), pow(19601 - 13860 * sqrt(ex(2)), numeric(7, 4))) == Truth::yes);
    CHECK(equal_exactly(Pi / 2 - atan(ex(2)), atan(ex(numeric(1, 2)))) == Truth::yes);
    CHECK(equal_exactly(4 * atan(ex(numeric(1, 5))) - atan(ex(numeric(1, 239))), Pi / 4) == Truth::yes);  // Machin
    CHECK(equal_exactly(acos(ex(numeric(3, 5))), atan(ex(numeric(4, 3)))) == Truth::yes);
    CHECK(equal_exactly(atan(ex(2)), atan(ex(3))) == Truth::no);
    CHECK(equal_exactly(atan(ex(numeric(1, 2))) + atan(ex(numeric(1, 3))), Pi / 4 + numeric(1, 1000000000)) == Truth::no);
    // atan of an irrational: e^{iθ} decides it (algebra/turns.h); a clear difference is still a no
    CHECK(equal_exactly(atan(sqrt(ex(2))) + atan(sqrt(ex(2)) / 2), Pi / 2) == Truth::yes);
    CHECK(equal_exactly(atan(sqrt(ex(2))) + atan(sqrt(ex(2)) / 2) + 1, Pi / 2 + 1) == Truth::yes);
    CHECK(equal_exactly(atan(sqrt(ex(2))), Pi / 2) == Truth::no);
}

TEST_CASE("exact: cos and sin of sums and halves of inverse-trig angles (issue 11, STACK's acos row)") {
    // cos(atan 2 + atan 3) = cos(3π/4)
    CHECK(text(exact_cos(atan(ex(2)) + atan(ex(3)))) == "-sqrt(2)/2");
    // half of acos(61√130/1040) − atan(11/3): cos² = (1 + cos(α − β))/2, by hand (1223 + 33√511)/2080
    const ex alpha = acos(ex(numeric(61, 1040)) * sqrt(ex(130))), beta = atan(ex(numeric(11, 3)));
    const ex c = exact_cos((alpha - beta) / 2);
    CHECK(equal_exactly(c * c, (1223 + 33 * sqrt(ex(511))) / 2080) == Truth::yes);
    CHECK(equal_exactly(pow(sqrt(4 * c * c + 21) - 2 * c, 2), (41 - sqrt(ex(511))) / 2) == Truth::yes);
    // a rational number of radians has no closed form: left as it is
    CHECK(is_ex_the_function(exact_cos(ex(1)), cos));
}

TEST_CASE("exact: Baker's theorem is used only with algebraic coefficients (soundness)") {
    // e·π − e·π cancels structurally; e·(π − 4 atan 1) is 0 through GiNaC's atan 1 = π/4; but a
    // coefficient holding e or cos 1 must not be split as if it were algebraic: the value decides
    const ex e1 = exp(ex(1));
    CHECK(equal_exactly(e1 * Pi + atan(ex(2)), e1 * Pi + atan(ex(2))) == Truth::yes);
    CHECK(equal_exactly(cos(ex(1)) * Pi + atan(ex(2)), cos(ex(1)) * Pi) == Truth::no);  // clearly apart
    CHECK(equal_exactly(cos(ex(1)) * (atan(ex(2)) + atan(ex(numeric(1, 2)))), cos(ex(1)) * Pi / 2) != Truth::no);
}

TEST_CASE("exact: n-th roots in lowest terms (issue 22: 16^(1/8) is √2)") {
    CHECK(exact_root(16, 8).is_equal(sqrt(ex(2))));
    CHECK(exact_root(8, 6).is_equal(sqrt(ex(2))));
    CHECK(exact_root(27, 6).is_equal(sqrt(ex(3))));
    CHECK(exact_root(64, 6) == 2);
    CHECK(exact_root(numeric(1, 16), 8).is_equal(canonical(sqrt(ex(2)) / 2)));
    CHECK(exact_root(2 * sqrt(ex(2)), 3).is_equal(sqrt(ex(2))));  // (2√2)^(1/3) = (8)^(1/6)
    CHECK(exact_root(16, 3).is_equal(canonical(2 * pow(ex(2), numeric(1, 3)))));
    CHECK(exact_root(18, 2).is_equal(canonical(3 * sqrt(ex(2)))));
    CHECK(exact_root(5, 3).is_equal(pow(ex(5), numeric(1, 3))));
    // an independent check: the root to the n is the radicand again
    for (long n = 2; n <= 12; ++n)
        for (long x : {2L, 12L, 16L, 48L, 1000L, 4096L})
            CHECK(canonical(pow(exact_root(x, n), n) - x).is_zero());
}
