// The answer reader's fixed bounds, one set for the full reader (reader.cpp, reader_lexer.cpp)
// and the fast one (reader_fast.cpp), so that they cannot drift apart (docs/NOTATION.md, "Bounds").
#pragma once

#include <cstddef>
#include <cstdint>

namespace hamilton::reading {

namespace detail {
constexpr std::uint64_t ten_to(int n) { return n == 0 ? 1 : 10 * ten_to(n - 1); }
}  // namespace detail

/// The bounds ReadLimits does not name: fixed, because they are set where the exact arithmetic
/// starts to cost milliseconds, not per caller. read_answer fails past each with a ReadError
/// whose message prints the bound from here; read_fast declines where read_answer would fail,
/// so both give the same answer to the same text.
struct ReaderBounds {
    /// |n| in a number's exponent of ten (1.2345e82, 1.2345*10^82): students stay far below,
    /// and CLN's exact rationals stay small enough this far.
    static constexpr long max_ten_exponent = 400;
    /// Digits of an exponent of ten, checked first so that the exponent cannot overflow a long.
    static constexpr std::size_t max_ten_exponent_digits = 4;
    /// Term × term products over all multiplications and inverses: (1+√2+√3+√5+√7)^64 would
    /// take tens of milliseconds, a rotation written out as q·r·q⁻¹ uses under 200. Scaling by
    /// a rational (21·√6, 0.999999·(…)) expands nothing and costs nothing.
    static constexpr std::size_t max_work = 400;
    /// What one product costs of max_work when nested radicals, cube roots or functions take
    /// part (GiNaC and canonical() pass over them again); the fast reader never meets them.
    static constexpr std::size_t heavy_work_factor = 8;
    /// Distinct radicals in a divisor: rationalising one with n radicals multiplies 2ⁿ conjugates.
    static constexpr std::size_t max_divisor_radicals = 4;
    /// A square root's radicand (numerator × denominator) is at most 10^this: canonical()
    /// factors by trial division to 10⁵, sound below 10¹⁰ (exact_zero.cpp relies on it), and
    /// below 10⁸ under a millisecond.
    static constexpr int max_radicand_ten_power = 8;
    static constexpr std::uint64_t max_radicand = detail::ten_to(max_radicand_ten_power);
    /// GiNaC nodes in one intermediate value: the last safety net for expression swell.
    static constexpr std::size_t max_expr_nodes = 5000;
    /// nodes(f)·nodes(v)·nodes(e^w) in e^(w + v) with nested radicals or functions in v.
    static constexpr std::size_t max_product_nodes = 200000;
    /// Σ nodes(c)² in |v|² of a heavy v (e^v, |v|): a 189-node component took 150 ms.
    static constexpr std::size_t max_square_nodes = 10000;
    /// Roots (√, ∛, ∜, nested) in one term: every product passes over all of them, and 90
    /// cube roots times a quaternion took 0.6 s.
    static constexpr std::size_t max_root_factors = 16;
    /// |Re x| in e^x: e^1000 < 2^1443, and e^(π^55) would overflow CLN's floats.
    static constexpr long max_exp_argument = 1000;
    /// Every component of an answer is below 2^this, so the grader's numeric steps stay in range.
    static constexpr long max_magnitude_bits = 4096;
};

static_assert(detail::ten_to(int(ReaderBounds::max_ten_exponent_digits)) > std::uint64_t(ReaderBounds::max_ten_exponent),
              "an exponent of ten of the largest size allowed must be writable in the digits allowed");

}  // namespace hamilton::reading
