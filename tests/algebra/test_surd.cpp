// Surd (algebra/surd.h): exact arithmetic in ℚ(√2, √3, …) in machine integers.
#include <doctest/doctest.h>

#include "algebra/surd.h"

#include <cstdint>
#include <limits>
#include <random>

using hamilton::Rational;
using hamilton::Surd;
using hamilton::SurdOverflow;

namespace {

Rational q(std::int64_t n, std::int64_t d = 1) { return Rational::of(n, d); }
Surd r(std::int64_t n, std::int64_t d = 1) { return Surd(q(n, d)); }
Surd root(std::int64_t n, std::int64_t d = 1) { return Surd::sqrt(q(n, d)); }

/// A random element of ℚ(√2, √3, √5) with small coefficients.
Surd random_surd(std::mt19937& rng) {
    std::uniform_int_distribution<int> c(-6, 6), d(1, 5), pick(0, 3);
    const std::uint64_t basis[] = {1, 2, 3, 5, 6, 10, 15, 30};
    Surd s;
    for (std::uint64_t b : basis)
        if (pick(rng) == 0) s = s + Surd::term(q(c(rng), d(rng)), b);
    return s;
}

}  // namespace

TEST_CASE("rationals are kept in lowest terms, and overflow is refused") {
    CHECK(q(6, -4) == q(-3, 2));
    CHECK(q(0, 7) == Rational(0));
    CHECK(q(1, 3) + q(1, 6) == q(1, 2));
    CHECK(q(2, 3) * q(9, 4) == q(3, 2));
    CHECK(q(2, 3) / q(4, 9) == q(3, 2));
    CHECK(q(-1, 3) < q(1, 4));
    const std::int64_t big = std::numeric_limits<std::int64_t>::max();
    CHECK_THROWS_AS(Rational(big) + Rational(1), SurdOverflow);
    CHECK_THROWS_AS(Rational(big) * Rational(2), SurdOverflow);
    CHECK_THROWS_AS(q(1, big) * q(1, 3), SurdOverflow);
    CHECK_THROWS_AS(Rational(0).inverse(), SurdOverflow);
    CHECK_THROWS_AS(q(1, 0), SurdOverflow);
    CHECK(Rational(big) * q(1, big) == Rational(1));  // large intermediates, exact result
}

TEST_CASE("square roots are split into square-free radicands") {
    CHECK(root(18) == Surd::term(3, 2));            // √18 = 3√2
    CHECK(root(1, 2) == Surd::term(q(1, 2), 2));    // √(1/2) = √2/2
    CHECK(root(12, 25) == Surd::term(q(2, 5), 3));  // √(12/25) = 2√3/5
    CHECK(root(49) == r(7));
    CHECK(root(0).is_zero());
    CHECK(root(99991) == Surd::term(1, 99991));      // a prime
    CHECK(root(2 * 2 * 3 * 3 * 3 * 5) == Surd::term(6, 15));
    CHECK_THROWS_AS(root(-2), SurdOverflow);
    CHECK_THROWS_AS(Surd::sqrt(q(100000001)), SurdOverflow);  // beyond the radicand bound
}

TEST_CASE("products of radicals combine: √2·√6 = 2√3, √6·√10·√15 = 30") {
    CHECK(root(2) * root(6) == Surd::term(2, 3));
    CHECK(root(6) * root(10) * root(15) == r(30));
    CHECK(root(2) * root(2) == r(2));
    CHECK(root(2) * root(3) == root(6));
    CHECK((r(1) + root(2)) * (r(1) - root(2)) == r(-1));
    CHECK((root(2) + root(3)) * (root(2) + root(3)) == r(5) + Surd::term(2, 6));
}

TEST_CASE("cos π/12 = (√6+√2)/4 and the half-angle identity") {
    const Surd c = (root(6) + root(2)).scaled(q(1, 4));
    // cos²(π/12) = (1 + cos(π/6))/2 = (2 + √3)/4
    CHECK(c * c == (r(2) + root(3)).scaled(q(1, 4)));
    // sin(π/12) = (√6−√2)/4, sin² + cos² = 1
    const Surd s = (root(6) - root(2)).scaled(q(1, 4));
    CHECK(c * c + s * s == r(1));
    CHECK(c * s == r(1, 4));  // sin(π/6)/2
    CHECK(c.sign() == 1);
    CHECK(std::abs(c.approx() - 0.9659258262890683) < 1e-15);
}

TEST_CASE("the inverse rationalises by conjugates: x · x⁻¹ = 1") {
    CHECK(root(2).inverse() == Surd::term(q(1, 2), 2));
    CHECK((r(1) + root(2)).inverse() == root(2) - r(1));
    CHECK((r(2) - root(3)).inverse() == r(2) + root(3));
    const Surd x = r(1) + root(2) + root(3) + root(5);
    CHECK(x * x.inverse() == r(1));
    CHECK(r(1) / x == x.inverse());
    CHECK_THROWS_AS(Surd().inverse(), SurdOverflow);
    std::mt19937 rng(20240601);
    int refused = 0, done = 0;
    for (int n = 0; n < 500; ++n) {
        const Surd a = random_surd(rng);
        if (a.is_zero()) continue;
        try {
            const Surd inv = a.inverse();
            const Surd one = a * inv, back = inv.inverse();
            CHECK(one == r(1));
            CHECK(back == a);
            ++done;
        } catch (const SurdOverflow&) {
            ++refused;  // the norm of a degree-8 element outgrew 64 bits: refused, never wrong
        }
    }
    MESSAGE(done << " inverses checked, " << refused << " refused for size");
    CHECK(done > 300);
}

TEST_CASE("field identities on random elements") {
    std::mt19937 rng(7);
    for (int n = 0; n < 500; ++n) {
        const Surd a = random_surd(rng), b = random_surd(rng), c = random_surd(rng);
        CHECK(a + b == b + a);
        CHECK(a * b == b * a);
        CHECK((a + b) + c == a + (b + c));
        CHECK((a * b) * c == a * (b * c));
        CHECK(a * (b + c) == a * b + a * c);
        CHECK((a - a).is_zero());
        CHECK(a - b == -(b - a));
        CHECK(a.pow(3) == a * a * a);
        if (!a.is_zero()) {
            try {
                const Surd one = a.pow(-2) * a * a;
                CHECK(one == r(1));
            } catch (const SurdOverflow&) {
            }
        }
        // the sign agrees with the value, and equality with the difference being 0
        const double d = (a - b).approx();
        if (std::abs(d) > 1e-9) CHECK((a - b).sign() == (d > 0 ? 1 : -1));
        CHECK((a == b) == (a - b).is_zero());
    }
}

TEST_CASE("the sign is exact even where the value is tiny") {
    // (√2 + √3)^8 = 4801 + 1960√6 = 9601.99989…; the signs of the differences are exact
    const Surd x = (root(2) + root(3)).pow(8);
    CHECK(x == r(4801) + Surd::term(1960, 6));
    CHECK((x - r(9601)).sign() == 1);
    CHECK((x - r(9602)).sign() == -1);
    // (√3 − √2)^16 = 46099201 − 18819920√6 ≈ 1.1·10⁻⁸ against terms of 9·10⁷: beyond
    // the double estimate, decided by the norm 46099201² − 6·18819920² = 1
    const Surd tiny = r(46099201) - Surd::term(18819920, 6);
    CHECK(tiny == (root(3) - root(2)).pow(16));
    CHECK(tiny.sign() == 1);
    CHECK((-tiny).sign() == -1);
    CHECK((root(2) + root(3) - root(10)).sign() == -1);  // 3.146… − 3.162…
    CHECK(Surd().sign() == 0);
}

TEST_CASE("overflow and oversized results are refused, never wrong") {
    const Surd x = r(1000000007) + root(2);
    CHECK_THROWS_AS(x.pow(12), SurdOverflow);
    CHECK_THROWS_AS(Surd(0).pow(0), SurdOverflow);
    // ℚ(√2, √3, √5, √7, √11) has 32 basis elements: beyond the 16 terms kept
    const Surd big = r(1) + root(2) + root(3) + root(5) + root(7) + root(11);
    CHECK_THROWS_AS(big.pow(5), SurdOverflow);
    CHECK_THROWS_AS(Surd::term(1, 100000007ULL * 100000037ULL).inverse(), SurdOverflow);  // not factored
}

TEST_CASE("str() writes the canonical form") {
    CHECK(((root(6) + root(2)).scaled(q(1, 4))).str() == "1/4*sqrt(2) + 1/4*sqrt(6)");
    CHECK((r(-3, 2) - root(3)).str() == "-3/2 - sqrt(3)");
    CHECK(Surd().str() == "0");
}
