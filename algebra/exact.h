// Exact arithmetic helpers: the canonical form of radicals, exact trig of rational multiples of π.
#pragma once

#include "common/error.h"

#include <ginac/ex.h>
#include <ginac/numeric.h>

#include <cstddef>
#include <optional>
#include <stdexcept>

namespace hamilton {

/// The canonical form used everywhere: expanded, every square root of a rational
/// written as (rational) × √p₁ × √p₂ … over distinct primes, and denominators that
/// contain such square roots among their terms rationalised (the radicals inside a nested
/// radical or a function argument of a divisor are left alone: conjugating them clears
/// nothing). Two expressions in ℚ(√2, √3, √5, …) are
/// equal exactly when their canonical forms are structurally equal. Nested radicals
/// (√(2+√2)) and other functions are kept as atoms with canonical insides.
GiNaC::ex canonical(const GiNaC::ex& e);

/// canonical(e) as it is printed: terms sharing a nested radical √N written as one
/// ±√(C²N) where that is smaller ((1+√5)/16·√(10−2√5) = √(10+2√5)/8, sin 72°/2).
/// Not part of canonical(): the merged radicand is a new atom that other terms no longer
/// share, so sums of such forms would stop cancelling structurally.
GiNaC::ex display_form(const GiNaC::ex& e);

/// True if f is √B for a radicand B that is a sum: a nested radical (√(2+√2)).
bool is_nested_root(const GiNaC::ex& f);

/// The terms of a sum, or e alone when it is no sum; the factors of a product, or e alone.
GiNaC::exvector terms_of(const GiNaC::ex& e);
GiNaC::exvector factors_of(const GiNaC::ex& e);

/// True if some term of the expanded e multiplies two trig functions or two nested square
/// roots (or raises one to a power): what an expanded product of canonical values needs
/// canonical() again for (cos²x + sin²x, √a·√b). Cube roots and other atoms multiply by
/// GiNaC's own rules.
bool has_atom_products(const GiNaC::ex& e);

/// True if e is an element of ℚ(√2, √3, …) written the canonical way (a sum of rationals
/// times distinct small prime radicals): sums and expanded products of such stay canonical,
/// while products of nested radicals or trig functions need canonical() again.
bool is_flat_canonical(const GiNaC::ex& e);

/// Thrown by canonical() instead of expanding a product of more than 20,000 terms (sums
/// multiplied out, a divisor rationalised by conjugates): only hostile input gets there,
/// and the expansion would take seconds and gigabytes.
class CanonicalTooLarge : public Error {
public:
    explicit CanonicalTooLarge(const std::string& message) : Error(message, Status::usage, 422) {}
};

/// While one is alive, canonical() remembers its results for expressions it had to rebuild
/// (nested radicals, functions, sums not yet in canonical form). One check compares a
/// student's component with the key's and with every misconception's, one solution shows
/// each value several times: the same subexpressions come back. Scopes nest (the outermost
/// owns the table); nothing is remembered between them, so a check or a solve costs the same
/// whatever ran before it. Single-threaded, like GiNaC.
class CanonicalMemo {
public:
    CanonicalMemo();
    ~CanonicalMemo();
    CanonicalMemo(const CanonicalMemo&) = delete;
    CanonicalMemo& operator=(const CanonicalMemo&) = delete;
};

/// GiNaC's structural hash, for unordered maps keyed by expressions (with GiNaC::ex_is_equal).
struct ExHash {
    std::size_t operator()(const GiNaC::ex& e) const { return e.gethash(); }
};

/// Does e have more than `limit` nodes? Stops counting there (a bound costs at most limit).
bool has_more_nodes_than(const GiNaC::ex& e, std::size_t limit);

/// √e in canonical form (√18 → 3√2).
GiNaC::ex exact_sqrt(const GiNaC::ex& e);

/// e^(1/n) for e > 0 in lowest terms, as a lecturer writes it: 16^(1/8) = √2, 8^(1/6) = √2,
/// 27^(1/6) = √3, 16^(1/3) = 2·2^(1/3), (2√2)^(1/3) = √2. A radicand other than a positive
/// rational or the square root of one is left as canonical(e^(1/n)).
GiNaC::ex exact_root(const GiNaC::ex& e, long n);

/// cos(qπ) and sin(qπ) for rational q, exactly in radicals, or nullopt if q's
/// denominator is not covered. Covered: every multiple of π/12 and π/10 from the
/// table (cos 15° = (√6+√2)/4, as a student writes it), and their halves, quarters, …
/// by the half-angle formula (cos 22.5° = √(2+√2)/2).
std::optional<GiNaC::ex> exact_cos_pi(const GiNaC::numeric& q);
std::optional<GiNaC::ex> exact_sin_pi(const GiNaC::numeric& q);

/// If e is (rational)·π, that rational; nullopt otherwise.
std::optional<GiNaC::numeric> rational_multiple_of_pi(const GiNaC::ex& e);

/// cos e and sin e exactly: through the table for rational multiples of π, through
/// GiNaC's own rules otherwise (cos(atan 2) = √5/5), canonicalised.
GiNaC::ex exact_cos(const GiNaC::ex& e);
GiNaC::ex exact_sin(const GiNaC::ex& e);

/// True if e contains no symbol, no decimal float, and evaluates to a real number.
bool is_exact_real(const GiNaC::ex& e);

}  // namespace hamilton
