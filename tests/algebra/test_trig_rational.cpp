// Identities among cos and sin of rational angles, through u = e^{ig} (algebra/trig_rational.h).
#include <doctest/doctest.h>

#include "algebra/trig_rational.h"

#include <ginac/ginac.h>

using namespace hamilton;
using namespace GiNaC;

TEST_CASE("trig of rational angles: double angles and the Pythagorean identity are proven") {
    const ex one = 1, half = numeric(1, 2);
    CHECK(zero_by_exponentials(pow(cos(one), 2) - pow(sin(one), 2) - cos(ex(2))) == Truth::yes);
    CHECK(zero_by_exponentials(2 * sin(one) * cos(one) - sin(ex(2))) == Truth::yes);
    CHECK(zero_by_exponentials(pow(cos(half), 2) + pow(sin(half), 2) - 1) == Truth::yes);
    CHECK(zero_by_exponentials(4 * pow(cos(one), 3) - 3 * cos(one) - cos(ex(3))) == Truth::yes);
    // with algebraic coefficients: √2 cos(1 − 1/2)… as cos 1 cos ½ + sin 1 sin ½
    CHECK(zero_by_exponentials(sqrt(ex(2)) * (cos(one) * cos(half) + sin(one) * sin(half) - cos(half))) == Truth::yes);
    // and is_zero_exactly takes the route
    CHECK(is_zero_exactly(pow(cos(one), 2) + pow(sin(one), 2) - 1) == Truth::yes);
}

TEST_CASE("trig of rational angles: near misses are different, other atoms unknown") {
    const ex one = 1;
    CHECK(zero_by_exponentials(pow(cos(one), 2) - pow(sin(one), 2) - cos(ex(3))) == Truth::no);
    CHECK(zero_by_exponentials(2 * sin(one) * cos(one) - sin(ex(2)) + pow(ex(10), -40)) == Truth::no);
    CHECK(zero_by_exponentials(cos(one) - numeric(54, 100)) == Truth::no);  // cos 1 is transcendental
    CHECK(zero_by_exponentials(pow(cos(sqrt(ex(2))), 2) + pow(sin(sqrt(ex(2))), 2) - 1) == Truth::unknown);
    CHECK(zero_by_exponentials(cos(one) * Pi - Pi * cos(one) + atan(ex(2)) - atan(ex(2))) != Truth::no);
    CHECK(zero_by_exponentials(cos(one) + exp(one)) == Truth::unknown);
}
