// format_decimal: the one rule for points, marks and scores (whole numbers bare, else up to
// 4 decimals trimmed, never "-0", never an exponent, non-finite values refused).
#include "common/error.h"
#include "common/number_format.h"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

using hamilton::format_decimal;
using hamilton::InternalError;

TEST_CASE("format_decimal: whole numbers without a point") {
    CHECK(format_decimal(2.0) == "2");
    CHECK(format_decimal(0) == "0");
    CHECK(format_decimal(1000) == "1000");
    CHECK(format_decimal(-3) == "-3");
    CHECK(format_decimal(2.00004) == "2");   // rounds to 2.0000
    CHECK(format_decimal(9.99996) == "10");  // and the carry reaches the units
}

TEST_CASE("format_decimal: fractions to at most 4 decimals, trailing zeros trimmed") {
    CHECK(format_decimal(0.5) == "0.5");
    CHECK(format_decimal(0.25) == "0.25");
    CHECK(format_decimal(-2.5) == "-2.5");
    CHECK(format_decimal(1.0 / 3) == "0.3333");
    CHECK(format_decimal(2.0 / 3) == "0.6667");
    CHECK(format_decimal(0.1 + 0.2) == "0.3");  // 0.30000000000000004: the noise is rounded off
    CHECK(format_decimal(1.0 / 8) == "0.125");
}

TEST_CASE("format_decimal: what rounds to zero is 0, never -0") {
    CHECK(format_decimal(-0.0) == "0");
    CHECK(format_decimal(-0.00001) == "0");  // the report's old format_score wrote "-0"
    CHECK(format_decimal(-0.00004) == "0");
    CHECK(format_decimal(1e-12) == "0");
    CHECK(format_decimal(-1e-12) == "0");
    CHECK(format_decimal(1e-300) == "0");
    CHECK(format_decimal(-0.00005) == "-0.0001");  // -5.0000000000000002e-05 is beyond the half
}

TEST_CASE("format_decimal: large values in full, never in exponent notation") {
    CHECK(format_decimal(1e6) == "1000000");  // a stream's default writes 1e+06
    CHECK(format_decimal(123456789.125) == "123456789.125");
    CHECK(format_decimal(1e20) == "100000000000000000000");  // the old format_score cast this to long long
    CHECK(format_decimal(-1e20) == "-100000000000000000000");
}

TEST_CASE("format_decimal: the number of places is the caller's") {
    CHECK(format_decimal(1.0 / 3, 0) == "0");
    CHECK(format_decimal(1.0 / 3, 6) == "0.333333");
    CHECK(format_decimal(2.5, 1) == "2.5");
    CHECK(format_decimal(0.001366025404, 12) == "0.001366025404");
    CHECK(format_decimal(120, 0) == "120");  // no point, so the zeros are digits, not trimmed
    CHECK_THROWS_AS(format_decimal(1, -1), InternalError);
}

TEST_CASE("format_decimal: NaN and infinity are refused, not printed as a number") {
    CHECK_THROWS_AS(format_decimal(std::nan("")), InternalError);
    CHECK_THROWS_AS(format_decimal(std::numeric_limits<double>::infinity()), InternalError);
    CHECK_THROWS_AS(format_decimal(-std::numeric_limits<double>::infinity()), InternalError);
}
