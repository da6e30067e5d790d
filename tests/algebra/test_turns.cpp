// Angles in π and inverse trig decided through e^{iθ} (algebra/turns.h), and through it the
// zero test of such sums (issue 22: answers a student can reach, left undecided before).
#include <doctest/doctest.h>

#include "algebra/exact_zero.h"
#include "algebra/turns.h"

#include <ginac/ginac.h>

using namespace hamilton;
using namespace GiNaC;

namespace {
const ex fifth = numeric(1, 5);
}

TEST_CASE("turns: identities of inverse trig of rationals and surds are proven") {
    // 2 acos(1/5) = π − 2 asin(1/5): e^{i·acos} e^{i·asin} = i, squared −1, times e^{−iπ}
    CHECK(is_zero_exactly(2 * acos(fifth) - (Pi - 2 * asin(fifth))) == Truth::yes);
    CHECK(is_zero_exactly(asin(fifth) + acos(fifth) - Pi / 2) == Truth::yes);
    CHECK(is_zero_exactly(atan(sqrt(ex(2))) + atan(sqrt(ex(2)) / 2) - Pi / 2) == Truth::yes);
    // cos(2 acos(1/5)) = 2/25 − 1 = −23/25, and 2 acos(1/5) lies in [0, π]
    CHECK(is_zero_exactly(acos(ex(numeric(-23, 25))) - 2 * acos(fifth)) == Truth::yes);
    CHECK(is_zero_exactly(atan(ex(numeric(4, 3))) - 2 * atan(ex(numeric(1, 2)))) == Truth::yes);
    // halves: acos(1/5)/2 + asin(1/5)/2 = π/4
    CHECK(is_zero_exactly(acos(fifth) / 2 + asin(fifth) / 2 - Pi / 4) == Truth::yes);
}

TEST_CASE("turns: near misses are proven different, never equal") {
    CHECK(is_zero_exactly(atan(sqrt(ex(2))) + atan(sqrt(ex(2)) / 3) - Pi / 2) == Truth::no);
    CHECK(is_zero_exactly(asin(fifth) + acos(ex(numeric(1, 6))) - Pi / 2) == Truth::no);
    CHECK(is_zero_exactly(acos(ex(numeric(-23, 25))) - 2 * acos(ex(numeric(1, 5))) - 2 * Pi) == Truth::no);
    // a whole turn apart: e^{iθ} agrees, the size does not
    CHECK(zero_by_turns(asin(fifth) + acos(fifth) - Pi / 2 + 2 * Pi) == Truth::no);
}

TEST_CASE("turns: congruence modulo 2π") {
    CHECK(is_whole_turns(atan(ex(numeric(4, 3))) - 2 * atan(ex(numeric(1, 2))) + 4 * Pi) == Truth::yes);
    CHECK(is_whole_turns(atan(ex(numeric(4, 3))) - 2 * atan(ex(numeric(1, 2))) + Pi) == Truth::no);
    CHECK(is_whole_turns(Pi / 2) == Truth::no);
    CHECK(is_whole_turns(4 * Pi) == Truth::yes);
    // π is transcendental: qπ + α with α algebraic and nonzero is never a whole number of turns
    CHECK(is_whole_turns(7 * Pi / 4 + pow(ex(10), -28)) == Truth::no);
    CHECK(is_whole_turns(2 * Pi + sqrt(ex(2)) - sqrt(ex(2))) == Truth::yes);
    CHECK(is_whole_turns(atan(ex(2)) + 1) == Truth::unknown);  // a rational constant: e^{i} is transcendental
    CHECK(is_whole_turns(atan(ex(2)) / 2) == Truth::unknown);  // not an integer multiple
}
