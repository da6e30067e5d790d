// The fast exact reader: the common answers read into ℚ(√2, √3, √5, …) without GiNaC.
//
// read_fast lexes and parses exactly as read_answer does (the same lexer, parser and echo),
// then evaluates the tree with Surd arithmetic (algebra/surd.h). It declines (nullopt)
// whenever it cannot be sure to give exactly what read_answer gives: anything outside the
// field (π or e as a value, cos 1, atan 2, nested radicals √(2+√3), cube roots, cos(π/8)),
// any error read_answer would report (division by zero, √−1, bounds of docs/NOTATION.md,
// including the evaluator's work bound, mirrored term for term), and any overflow of the
// machine integers.
//
// A polar form at the top (Answer::polar_value's rules, mirrored) has kind `polar`, but its
// components are the complex number it denotes, r·cos θ and r·sin θ, not (r, θ): what
// adapt() makes of a polar answer for any kind but `polar`. Comparing polar with polar
// (θ modulo 2π, principal ranges) is left to the slow path.
//
// When it does not decline, the kind, the decimal use and the echo strings are exactly
// read_answer's, and the components are the same numbers (a Surd is canonical, so equal
// numbers have equal Surds).
#pragma once

#include "algebra/reader.h"
#include "algebra/surd.h"
#include "algebra/value.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hamilton {

struct FastReading {
    Kind kind = Kind::scalar;
    std::vector<Surd> components;  ///< the contract's layout for the kind; polar: (r cos θ, r sin θ)
    DecimalUse decimals;
    std::string plain;   ///< as Reading::plain
    std::string latex;   ///< as Reading::latex (empty unless asked for)
};

/// Which echo strings read_fast fills (plain is what `compare` writes; latex costs as much again).
enum class FastEcho { none, plain, both };

/// The answer read fast, or nullopt when read_answer must decide (see above). Never throws.
std::optional<FastReading> read_fast(std::string_view text, const ReadLimits& limits = {},
                                     FastEcho echo = FastEcho::both);

/// The answer as a value of kind `want` (the rules of adapt() in grader/equivalence.h:
/// scalars and complex numbers into quaternions, a pure quaternion or an imaginary number
/// as a point, a polar form as its complex number, …); nullopt where adapt() gives nullopt,
/// and always for want = polar (the caller must then decline). Zero parts are exact here.
std::optional<std::vector<Surd>> adapt_fast(Kind given, const std::vector<Surd>& components, Kind want);

/// Whether `answer`, adapted to `want`, equals `expected` adapted to `want` (compare()'s
/// verdict "equal" where only exact equality counts); false when the answer does not adapt
/// (wrong kind); nullopt when the expected value does not (or want is polar): decline.
std::optional<bool> fast_equal(const FastReading& expected, const FastReading& answer, Kind want);

}  // namespace hamilton
