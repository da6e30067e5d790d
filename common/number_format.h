// The one way hamilton writes a decimal for people: points and marks on sheets, scores in
// reports and on the command line, Moodle's numerical answers.
#pragma once

#include <string>

namespace hamilton {

/// The decimals format_decimal keeps unless told otherwise: a third of a point is 0.3333.
inline constexpr int kDecimalPlaces = 4;

/// x rounded to at most `places` decimals, in fixed notation with trailing zeros and a bare
/// point trimmed: 2.0 → "2", 0.5 → "0.5", 1/3 → "0.3333", 1e20 → "100000000000000000000"
/// (never an exponent). Whatever rounds to zero is "0", never "-0". The digits are those of
/// the double's exact value, correctly rounded, whatever the locale. Throws
/// std::invalid_argument for NaN or ±infinity (no point value or score can be one, and a
/// number printed in its place would hide the bug) and for places < 0.
std::string format_decimal(double x, int places = kDecimalPlaces);

}  // namespace hamilton
