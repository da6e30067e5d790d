// Exact numbers in ℚ(√2, √3, √5, …) in machine integers: the fast exact path's arithmetic.
//
// A Surd is a sum c₀ + c₁√r₁ + … + cₙ√rₙ with square-free radicands 1 = r₀ < r₁ < … (sorted,
// each at most once) and non-zero rational coefficients in lowest terms (int64 numerator and
// denominator, denominator > 0). The square roots of distinct square-free integers are
// linearly independent over ℚ, so this form is canonical: two Surds are equal as numbers
// exactly when they are equal term by term. Equality is a proof.
//
// Every operation checks for overflow (through __int128 intermediates) and throws
// SurdOverflow rather than ever return a wrong value; so do results with more than
// Surd::kCapacity terms and radicands that cannot be factored cheaply. Callers that only
// want proven answers catch it and fall back to a slower exact route.
#pragma once

#include "algebra/reader_bounds.h"
#include "common/error.h"

#include <array>
#include <cstdint>
#include <string>

namespace hamilton {

/// Thrown when a Surd operation cannot be carried out exactly in machine integers.
/// Callers catch it and go the exact way instead; it never reaches a user.
class SurdOverflow : public Error {
public:
    SurdOverflow() : Error("surd arithmetic out of range", Status::failure) {}
};

/// A rational number num/den in lowest terms, den > 0, |num| and den at most INT64_MAX.
struct Rational {
    std::int64_t num = 0;
    std::int64_t den = 1;

    constexpr Rational() = default;
    constexpr Rational(std::int64_t n) : num(n), den(1) {}  // NOLINT: integers are rationals
    /// n/d reduced; throws SurdOverflow for d = 0 or values out of range.
    static Rational of(__int128 n, __int128 d);

    bool is_zero() const { return num == 0; }
    bool is_integer() const { return den == 1; }
    int sign() const { return num > 0 ? 1 : num < 0 ? -1 : 0; }
    double to_double() const { return double(num) / double(den); }

    friend bool operator==(const Rational& a, const Rational& b) { return a.num == b.num && a.den == b.den; }
    friend bool operator!=(const Rational& a, const Rational& b) { return !(a == b); }
    friend bool operator<(const Rational& a, const Rational& b);
    friend Rational operator+(const Rational& a, const Rational& b);
    friend Rational operator-(const Rational& a, const Rational& b);
    friend Rational operator*(const Rational& a, const Rational& b);
    friend Rational operator/(const Rational& a, const Rational& b);  ///< throws on b = 0
    Rational operator-() const;
    Rational inverse() const;  ///< throws on 0
};

class Surd {
public:
    static constexpr std::size_t kCapacity = 16;  ///< ℚ(√p₁, …, √p₄) has 16 basis elements

    struct Term {
        std::uint64_t radicand;  ///< square-free, 1 for the rational part
        Rational coef;           ///< non-zero
    };

    Surd() {}  // NOLINT: the term slots beyond size() stay uninitialised (cheap to make)
    Surd(const Rational& r);  // NOLINT: rationals are surds
    Surd(std::int64_t n) : Surd(Rational(n)) {}  // NOLINT
    Surd(const Surd& o) : n_(o.n_) { copy_terms(o); }
    Surd& operator=(const Surd& o) {
        n_ = o.n_;
        copy_terms(o);
        return *this;
    }

    /// c·√r for a square-free r (not checked: use sqrt() for arbitrary rationals).
    static Surd term(const Rational& c, std::uint64_t square_free);
    /// √x for a rational x ≥ 0: √(p/q) = √(pq)/q, pq split into s²·m by trial division.
    /// Throws SurdOverflow when pq exceeds max_radicand (by default the answer reader's) or x < 0.
    static Surd sqrt(const Rational& x, std::uint64_t max_radicand = reading::ReaderBounds::max_radicand);

    std::size_t size() const { return n_; }      ///< number of terms (0 for zero)
    const Term& operator[](std::size_t i) const { return t_.t[i]; }
    const Term* begin() const { return t_.t; }
    const Term* end() const { return t_.t + n_; }

    bool is_zero() const { return n_ == 0; }
    bool is_rational() const { return n_ == 0 || (n_ == 1 && t_.t[0].radicand == 1); }
    Rational rational() const { return n_ == 0 ? Rational(0) : t_.t[0].radicand == 1 ? t_.t[0].coef : Rational(0); }

    friend bool operator==(const Surd& a, const Surd& b);
    friend bool operator!=(const Surd& a, const Surd& b) { return !(a == b); }
    friend Surd operator+(const Surd& a, const Surd& b);
    friend Surd operator-(const Surd& a, const Surd& b);
    friend Surd operator*(const Surd& a, const Surd& b);
    friend Surd operator/(const Surd& a, const Surd& b);  ///< a · b⁻¹
    Surd operator-() const;
    Surd scaled(const Rational& r) const;

    /// 1/x, rationalised by conjugates one prime radical at a time. Throws on 0.
    Surd inverse() const;
    /// xⁿ for any integer n (n < 0 through inverse(); 0⁰ throws).
    Surd pow(long n) const;

    /// The image under √p ↦ −√p (p prime): the terms whose radicand p divides change sign.
    Surd conjugate(std::uint64_t prime) const;

    /// The distinct primes dividing the radicands, ascending (count ≤ out.size();
    /// throws SurdOverflow if a radicand cannot be factored by trial division to 10⁴).
    std::size_t primes(std::array<std::uint64_t, 16>& out) const;

    /// The sign, decided exactly (a double estimate, confirmed by squaring when close).
    int sign() const;
    double approx() const;

    /// "3/2 + 2*sqrt(6)" (for tests and messages).
    std::string str() const;

private:
    // Terms are trivially copyable; only the first n_ slots are ever read.
    union Slots {
        Term t[kCapacity];
        Slots() {}  // NOLINT: no initialisation
    };
    Slots t_;
    std::uint8_t n_ = 0;

    void copy_terms(const Surd& o) {
        for (std::size_t i = 0; i < n_; ++i) t_.t[i] = o.t_.t[i];
    }
    /// Adds c·√r (r square-free) keeping the terms sorted; drops zeros.
    void accumulate(std::uint64_t r, const Rational& c);
};

}  // namespace hamilton
