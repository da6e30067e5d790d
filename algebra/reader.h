// The answer reader: what a student (or a teacher, in a spec) types, read into an exact Value.
#pragma once

#include "algebra/value.h"
#include "common/error.h"

#include <ginac/numeric.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace hamilton {

/// Bounds that keep hostile input cheap, set per caller (docs/NOTATION.md lists them with their
/// reasons); the fixed ones, shared with the fast reader, are reading::ReaderBounds (reader_bounds.h).
struct ReadLimits {
    std::size_t max_length = 1000;   ///< characters (UTF-8 code points) of input
    int max_depth = 40;              ///< nesting of brackets, functions and powers
    int max_digits = 30;             ///< digits in one number literal
    int max_exponent = 64;           ///< |n| for an integer exponent (a power of ten: max_ten_exponent)
    int max_root_index = 12;         ///< k in x^(p/k) and nth roots
    std::size_t max_number_bits = 2048;  ///< size of any exact rational met while evaluating
    std::size_t max_nodes = 400;     ///< syntax-tree nodes
};

/// What the decimals of an answer say about its precision (the contract's `auto` rule).
struct DecimalUse {
    bool any = false;               ///< at least one decimal literal (1.366, .5, 2.0)
    int min_significant = 1000;     ///< fewest significant figures among them
    GiNaC::numeric half_unit = 0;   ///< largest half unit of the last stated digit (0.0005 for 1.366)
};

/// An answer as read: its exact value, and how it was read, to echo back.
struct Reading {
    Value value;
    DecimalUse decimals;
    std::string plain;   ///< the reading in explicit plain syntax, every product and bracket shown
    std::string latex;   ///< the same in LaTeX
    std::string undone;        ///< arithmetic left undone, as a phrase (empty: evaluated)
    std::string unsimplified;  ///< why it is not in simplest form (empty: it is)
};

/// One decimal literal of an answer (every literal of the same text counts as one: they move
/// together), with the answer read again with that literal moved by `delta`: what the grader's
/// decimal rule needs to see how much, and which, components the literal produces
/// (grader/decimal_rule.h). A literal multiplied by an exact 0 moves nothing.
struct DecimalProbe {
    std::string text;              ///< the literal as typed: "1.366", "1.00e400"
    GiNaC::numeric half_unit;      ///< half a unit of its last stated digit: 0.0005, 0.005·10^400
    int significant = 0;           ///< its significant figures, trailing zeros included
    GiNaC::numeric delta;          ///< how far it was moved (half_unit / 10^12, or minus that)
    bool moved = false;            ///< false: the answer could not be read with it moved
    Value nudged;                  ///< the answer with the literal at its value + delta
};

/// Reading failed at a column (1-based, in code points); what() is one sentence that
/// says what was found there and what was expected.
class ReadError : public Error {
public:
    ReadError(std::size_t column, const std::string& message, bool resource_bound = false);
    std::size_t column() const { return column_; }
    /// The answer reads fine, but evaluating it exactly met a bound on work or size: the
    /// grader cannot decide it (`undecided`, for review), rather than `unreadable`.
    bool resource_bound() const { return resource_bound_; }

private:
    std::size_t column_;
    bool resource_bound_ = false;
};

/// Reads one answer in any notation of CONTRACT.md. The kind comes from the form:
/// a 3-tuple (or a label "A' = (…)") is a point, a 4-tuple or any j, k a quaternion,
/// [[…],[…],[…]] a matrix, r(cos θ + i sin θ) / r cis θ / r e^(iθ) at the top a polar
/// form, any other i a complex number, anything else a scalar (angles are scalars in
/// radians: 120deg reads as 2π/3). Arithmetic is exact quaternion arithmetic
/// (a/b = a·b⁻¹); decimals are read as the exact decimal fractions they are.
/// Throws ReadError; never anything else for any input.
Reading read_answer(std::string_view text, const ReadLimits& limits = {});

/// The one-sentence message of a reading failure: "Reading stopped at column 7: …".
std::string unreadable_message(std::size_t column, const std::string& what);

/// The decimal literals of an answer that read_answer reads, each with the answer read again
/// with it moved (in the order they first occur); empty when it has none. Past 16 distinct
/// literals one more, unmoved, stands for the rest. Throws ReadError only where read_answer
/// would.
std::vector<DecimalProbe> probe_decimals(std::string_view text, const ReadLimits& limits = {});

}  // namespace hamilton
