// Quaternion algebra against the worked examples of the notes, and its identities.
#include "algebra/quaternion.h"

#include "tests/test_support.h"

#include <random>

using namespace hamilton;
using hamilton::test::ex_of;
using hamilton::test::same;

TEST_CASE("quaternion: the units multiply as Hamilton carved them") {
    const Quaternion i = Quaternion::unit_i(), j = Quaternion::unit_j(), k = Quaternion::unit_k(), minus_one(-1, 0, 0, 0);
    CHECK(i * i == minus_one);
    CHECK(j * j == minus_one);
    CHECK(k * k == minus_one);
    CHECK(i * j * k == minus_one);
    CHECK(i * j == k);
    CHECK(j * i == -k);
    CHECK(j * k == i);
    CHECK(k * j == -i);
    CHECK(k * i == j);
    CHECK(i * k == -j);
}

TEST_CASE("quaternion: sums and scalar multiples of the notes' example") {
    const Quaternion q1(2, 1, 3, 0), q2(-1, 4, -2, 1);
    CHECK(q1 + q2 == Quaternion(1, 5, 1, 1));
    CHECK(q1.scaled(2) - q2.scaled(4) == Quaternion(8, -14, 14, -4));
}

TEST_CASE("quaternion: the notes' products (2+3i+k)(4+2i+3j) and (1-2i+j+3k)(2i-j+4k)") {
    CHECK(Quaternion(2, 3, 0, 1) * Quaternion(4, 2, 3, 0) == Quaternion(2, 13, 8, 13));
    CHECK(Quaternion(1, -2, 1, 3) * Quaternion(0, 2, -1, 4) == Quaternion(-7, 9, 13, 4));
}

TEST_CASE("quaternion: products do not commute") {
    const Quaternion p(2, 3, 0, 1), q(4, 2, 3, 0);
    CHECK(q * p != p * q);
    // by hand, and by pq - qp = 2 (v1 x v2) = (0, -6, 4, 18)
    CHECK(q * p == Quaternion(2, 19, 4, -5));
    CHECK(p * q - q * p == Quaternion(0, -6, 4, 18));
}

TEST_CASE("quaternion: conjugate, modulus and inverse of 2 - 3i + j + 4k") {
    const Quaternion q(2, -3, 1, 4);
    CHECK(q.conjugate() == Quaternion(2, 3, -1, -4));
    CHECK(q.squaredNorm() == GiNaC::ex(30));
    CHECK(same(q.norm(), ex_of("sqrt(30)")));
    CHECK(q.inverse() == Quaternion(GiNaC::numeric(2, 30), GiNaC::numeric(3, 30), GiNaC::numeric(-1, 30), GiNaC::numeric(-4, 30)));
    CHECK(q * q.inverse() == Quaternion(1, 0, 0, 0));
    CHECK(q.inverse() * q == Quaternion(1, 0, 0, 0));
}

TEST_CASE("quaternion: the exercise q1 q2 conj(q1) with q1 = 1 + i - 4j + 6k, q2 = 2 + 4i + 3k") {
    const Quaternion q1(1, 1, -4, 6), q2(2, 4, 0, 3);
    // by hand: q1 q2 = -20 - 6i + 13j + 31k; times conj(q1) = 1 - i + 4j - 6k
    CHECK(q1 * q2 == Quaternion(-20, -6, 13, 31));
    const Quaternion r = q1 * q2 * q1.conjugate();
    CHECK(r == Quaternion(108, -188, -134, 140));
    // cross-check by the moduli: |q1 q2 conj(q1)| = |q1|² |q2| = 54 √29
    CHECK(same(r.norm(), 54 * ex_of("sqrt(29)")));
    CHECK(q1 * q1.inverse() == Quaternion(1, 0, 0, 0));
}

TEST_CASE("quaternion: the zero quaternion has no inverse") {
    CHECK_THROWS_AS(Quaternion().inverse(), DomainError);
}

TEST_CASE("quaternion: random identities |pq| = |p||q|, q q^-1 = 1, conj(pq) = conj(q) conj(p)") {
    std::mt19937_64 rng(hamilton::test::test_seed());
    std::uniform_int_distribution<int> d(-9, 9);
    for (int n = 0; n < 60; ++n) {
        const Quaternion p(d(rng), d(rng), d(rng), d(rng)), q(d(rng), d(rng), d(rng), d(rng));
        CAPTURE(p);
        CAPTURE(q);
        CHECK(same((p * q).squaredNorm(), p.squaredNorm() * q.squaredNorm()));
        CHECK(same((p * q).norm(), p.norm() * q.norm()));
        CHECK((p * q).conjugate() == q.conjugate() * p.conjugate());
        if (!q.is_zero()) {
            CHECK(q * q.inverse() == Quaternion(1, 0, 0, 0));
            CHECK(same(q.normalized().squaredNorm(), 1));
        }
    }
}
