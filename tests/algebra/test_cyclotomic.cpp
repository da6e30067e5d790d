// The cyclotomic reduction of sums and quotients of cos(qπ), sin(qπ) (algebra/cyclotomic.h).
#include <doctest/doctest.h>

#include "algebra/cyclotomic.h"
#include "algebra/exact.h"

#include <ginac/ginac.h>

using namespace hamilton;
using namespace GiNaC;

TEST_CASE("cyclotomic: quotients of sines lose their denominator, sums combine") {
    // (1 + sin(8π/9)/sin(π/9))/2 = 1, as slerp from 20° to 340° at t = 1/2 wrote it
    CHECK(reduce_cyclotomic((1 + sin(8 * Pi / 9) / sin(Pi / 9)) / 2) == 1);
    // sin(2x)/sin x = 2 cos x
    CHECK(reduce_cyclotomic(sin(2 * Pi / 9) / sin(Pi / 9)).is_equal(canonical(2 * cos(Pi / 9))));
    // cos 25° + cos 35° − cos 95° = 2 cos 25° (cos 35° − cos 95° = 2 sin 65° sin 30°)
    const ex three = cos(5 * Pi / 36) + cos(7 * Pi / 36) - cos(19 * Pi / 36);
    CHECK(reduce_cyclotomic(three).is_equal(canonical(2 * cos(5 * Pi / 36))));
    // with table surds: √3/sin(π/9)·… reduces inside the field of π/36
    const ex withroot = (sqrt(ex(3)) / sin(Pi / 9) + 4 * sin(Pi / 18) - 2 * cos(5 * Pi / 18) / sin(Pi / 9)) / 4;
    CHECK(reduce_cyclotomic(withroot) == numeric(1, 2));
}

TEST_CASE("cyclotomic: what it cannot reduce, or would lengthen, is kept") {
    const ex nested = sqrt(3 + sqrt(ex(2))) / sin(Pi / 9);  // no table cosine: not taken
    CHECK(reduce_cyclotomic(nested).is_equal(nested));
    CHECK(reduce_cyclotomic(cos(Pi / 9)).is_equal(cos(Pi / 9)));
    CHECK(reduce_cyclotomic(ex(numeric(3, 7))) == numeric(3, 7));
    CHECK(reduce_cyclotomic(cos(ex(1)) + 1).is_equal(cos(ex(1)) + 1));  // cos 1 is no root of unity's
}

TEST_CASE("cyclotomic: the table's nested radicals are cosines of the field") {
    const ex s2 = sqrt(ex(2)), s5 = sqrt(ex(5));
    // slerp from 10° to 100° about x at t = 1/2: the half angle 27.5°, so cos(11π/72)
    const ex w = canonical((s2 * sqrt(2 - s2) * cos(Pi / 36) + s2 * sqrt(2 - s2) * cos(5 * Pi / 18)) / 2);
    CHECK(reduce_cyclotomic(w).is_equal(canonical(cos(11 * Pi / 72))));
    // from 36° to 108°: the half angle 36°, cos 36° = (1 + √5)/4, with √(10 − 2√5) once below
    const ex q = canonical((s5 + (s5 - 1) * sqrt(10 + 2 * s5) / sqrt(10 - 2 * s5) - 1) / 4);
    CHECK(reduce_cyclotomic(q).is_equal(canonical((1 + s5) / 4)));
}

TEST_CASE("cyclotomic: zero decided in the field, by identities worked by hand") {
    const ex s2 = sqrt(ex(2)), s5 = sqrt(ex(5));
    // cos 20° + cos 100° + cos 140° = 0 (the real parts of the three cube roots of e^{iπ/3}… sum to 0)
    const ex three = cos(Pi / 9) + cos(5 * Pi / 9) + cos(7 * Pi / 9);
    CHECK(zero_in_cyclotomic_field(three) == Truth::yes);
    // and 10⁻⁴⁰ beside it is not 0, though no double can tell
    CHECK(zero_in_cyclotomic_field(three + pow(ex(10), -40)) == Truth::no);
    // √(2+√2)·√(2−√2) = √2; 2cos 22.5° = √(2+√2); sin 36° = √(10−2√5)/4
    CHECK(zero_in_cyclotomic_field(sqrt(2 + s2) * sqrt(2 - s2) - s2) == Truth::yes);
    CHECK(zero_in_cyclotomic_field(2 * cos(Pi / 8) - sqrt(2 + s2)) == Truth::yes);
    CHECK(zero_in_cyclotomic_field(4 * sin(Pi / 5) - sqrt(10 - 2 * s5)) == Truth::yes);
    CHECK(zero_in_cyclotomic_field(4 * sin(Pi / 5) - sqrt(10 + 2 * s5)) == Truth::no);
    // a quotient: sin(2x)/sin x − 2cos x = 0 at x = π/9
    CHECK(zero_in_cyclotomic_field(sin(2 * Pi / 9) / sin(Pi / 9) - 2 * cos(Pi / 9)) == Truth::yes);
    // outside the fields it knows: √7, cos 1
    CHECK(zero_in_cyclotomic_field(sqrt(ex(7)) - 2) == Truth::unknown);
    CHECK(zero_in_cyclotomic_field(cos(ex(1))) == Truth::unknown);
    // a divisor that is 0 in the field: undefined, so not decided
    CHECK(zero_in_cyclotomic_field(1 / (2 * cos(Pi / 8) - sqrt(2 + s2))) == Truth::unknown);
}
