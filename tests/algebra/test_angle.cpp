// Principal arguments found by quadrant reasoning, in both ranges.
#include "algebra/angle.h"

#include "tests/test_support.h"

using namespace hamilton;
using namespace GiNaC;
using hamilton::test::ex_of;
using hamilton::test::same;

TEST_CASE("angle: the notes' polar-form exercise, 3+3i, 2+2sqrt(3)i, -sqrt(6)-sqrt(2)i") {
    CHECK(same(principal_argument(3, 3, ArgRange::zero_to_two_pi).theta, Pi / 4));
    CHECK(same(principal_argument(2, 2 * sqrt(ex(3)), ArgRange::zero_to_two_pi).theta, Pi / 3));
    const Argument third = principal_argument(-sqrt(ex(6)), -sqrt(ex(2)), ArgRange::zero_to_two_pi);
    CHECK(third.placement == Placement::third);
    CHECK(same(third.reference, Pi / 6));
    CHECK(same(third.theta, 7 * Pi / 6));
    CHECK(same(principal_argument(-sqrt(ex(6)), -sqrt(ex(2)), ArgRange::minus_pi_to_pi).theta, -5 * Pi / 6));
}

TEST_CASE("angle: axes and quadrants in [0, 2pi) and (-pi, pi]") {
    CHECK(same(principal_argument(-1, 0, ArgRange::minus_pi_to_pi).theta, Pi));
    CHECK(same(principal_argument(0, -2, ArgRange::zero_to_two_pi).theta, 3 * Pi / 2));
    CHECK(same(principal_argument(0, -2, ArgRange::minus_pi_to_pi).theta, -Pi / 2));
    CHECK(same(principal_argument(-1, 1, ArgRange::zero_to_two_pi).theta, 3 * Pi / 4));
    CHECK(same(principal_argument(1, -1, ArgRange::zero_to_two_pi).theta, 7 * Pi / 4));
    CHECK(same(principal_argument(1, -1, ArgRange::minus_pi_to_pi).theta, -Pi / 4));
    CHECK(same(principal_argument(2 + sqrt(ex(3)), 1, ArgRange::zero_to_two_pi).theta, Pi / 12));
    CHECK_THROWS_AS(principal_argument(0, 0, ArgRange::zero_to_two_pi), DomainError);
}

TEST_CASE("angle: an argument off the table is atan of the exact ratio, placed by quadrant") {
    // z = 3 + 6i has θ = atan(2) (CONTRACT.md)
    CHECK(text(principal_argument(3, 6, ArgRange::zero_to_two_pi).theta) == "atan(2)");
    CHECK(text(principal_argument(-3, 6, ArgRange::zero_to_two_pi).theta) == "pi - atan(2)");
    CHECK(same(principal_argument(-3, -6, ArgRange::minus_pi_to_pi).theta, atan(ex(2)) - Pi));
}

TEST_CASE("angle: reduction into the principal range") {
    CHECK(same(reduce_angle(9 * Pi / 4, ArgRange::zero_to_two_pi), Pi / 4));
    CHECK(same(reduce_angle(-Pi / 4, ArgRange::zero_to_two_pi), 7 * Pi / 4));
    CHECK(same(reduce_angle(3 * Pi / 2, ArgRange::minus_pi_to_pi), -Pi / 2));
    CHECK(same(reduce_angle(Pi, ArgRange::minus_pi_to_pi), Pi));
    CHECK(in_range(0, ArgRange::zero_to_two_pi));
    CHECK_FALSE(in_range(2 * Pi, ArgRange::zero_to_two_pi));
    CHECK_FALSE(in_range(-Pi, ArgRange::minus_pi_to_pi));
}
