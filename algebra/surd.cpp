// Exact arithmetic in ℚ(√2, √3, √5, …) with machine integers, overflow-checked throughout.
#include "algebra/surd.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hamilton {

namespace {

using i128 = __int128;
using u128 = unsigned __int128;

constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();

[[noreturn]] void give_up() { throw SurdOverflow(); }

u128 gcd128(u128 a, u128 b) {
    // binary gcd: no 128-bit division
    if (a == 0) return b;
    if (b == 0) return a;
    if ((a >> 64) == 0 && (b >> 64) == 0) {
        std::uint64_t x = std::uint64_t(a), y = std::uint64_t(b);
        const int k = __builtin_ctzll(x | y);
        x >>= __builtin_ctzll(x);
        do {
            y >>= __builtin_ctzll(y);
            if (x > y) std::swap(x, y);
            y -= x;
        } while (y != 0);
        return u128(x << k);
    }
    int k = 0;
    while (((a | b) & 1) == 0) {
        a >>= 1;
        b >>= 1;
        ++k;
    }
    while ((a & 1) == 0) a >>= 1;
    do {
        while ((b & 1) == 0) b >>= 1;
        if (a > b) std::swap(a, b);
        b -= a;
    } while (b != 0);
    return a << k;
}

std::uint64_t gcd64(std::uint64_t a, std::uint64_t b) {
    while (b != 0) {
        const std::uint64_t t = a % b;
        a = b;
        b = t;
    }
    return a;
}

u128 abs128(i128 v) { return v < 0 ? u128(-v) : u128(v); }

}  // namespace

// ---------------------------------------------------------------------------------------
// Rational

Rational Rational::of(i128 n, i128 d) {
    if (d == 0) give_up();
    if (d < 0) {
        n = -n;
        d = -d;
    }
    if (n == 0) return Rational(0);
    const u128 an = abs128(n), ad = u128(d);
    if ((an >> 64) == 0 && (ad >> 64) == 0) {  // the common case, in 64 bits
        const std::uint64_t a = std::uint64_t(an), b = std::uint64_t(ad);
        const std::uint64_t g = b == 1 ? 1 : std::uint64_t(gcd128(a, b));
        const std::uint64_t rn = a / g, rd = b / g;
        if (rn > std::uint64_t(kMax) || rd > std::uint64_t(kMax)) give_up();
        Rational r;
        r.num = n < 0 ? -std::int64_t(rn) : std::int64_t(rn);
        r.den = std::int64_t(rd);
        return r;
    }
    u128 g = 1;
    if (ad != 1) g = gcd128(an, ad);
    const u128 rn = an / g, rd = ad / g;
    if (rn > u128(kMax) || rd > u128(kMax)) give_up();
    Rational r;
    r.num = n < 0 ? -std::int64_t(rn) : std::int64_t(rn);
    r.den = std::int64_t(rd);
    return r;
}

bool operator<(const Rational& a, const Rational& b) { return i128(a.num) * b.den < i128(b.num) * a.den; }

Rational operator+(const Rational& a, const Rational& b) {
    if (a.den == 1 && b.den == 1) {
        std::int64_t s;
        if (__builtin_add_overflow(a.num, b.num, &s) || s == std::numeric_limits<std::int64_t>::min()) give_up();
        return Rational(s);
    }
    if (a.den == b.den) return Rational::of(i128(a.num) + b.num, a.den);
    return Rational::of(i128(a.num) * b.den + i128(b.num) * a.den, i128(a.den) * b.den);
}

Rational operator-(const Rational& a, const Rational& b) { return a + (-b); }

Rational Rational::operator-() const {
    Rational r = *this;
    r.num = -num;  // |num| ≤ INT64_MAX: never overflows
    return r;
}

Rational operator*(const Rational& a, const Rational& b) {
    if (a.num == 0 || b.num == 0) return Rational(0);
    if (a.den == 1 && b.den == 1) {
        std::int64_t p;
        if (__builtin_mul_overflow(a.num, b.num, &p) || p == std::numeric_limits<std::int64_t>::min()) give_up();
        return Rational(p);
    }
    return Rational::of(i128(a.num) * b.num, i128(a.den) * b.den);
}

Rational Rational::inverse() const {
    if (num == 0) give_up();
    Rational r;
    r.num = num < 0 ? -den : den;
    r.den = num < 0 ? -num : num;
    return r;
}

Rational operator/(const Rational& a, const Rational& b) { return a * b.inverse(); }

// ---------------------------------------------------------------------------------------
// Surd

Surd::Surd(const Rational& r) {
    if (!r.is_zero()) {
        t_.t[0] = {1, r};
        n_ = 1;
    }
}

Surd Surd::term(const Rational& c, std::uint64_t square_free) {
    Surd s;
    if (!c.is_zero()) {
        s.t_.t[0] = {square_free, c};
        s.n_ = 1;
    }
    return s;
}

Surd Surd::sqrt(const Rational& x, std::uint64_t max_radicand) {
    if (x.num < 0) give_up();
    if (x.num == 0) return Surd();
    // √(p/q) = √(pq)/q
    std::uint64_t pq;
    if (__builtin_mul_overflow(std::uint64_t(x.num), std::uint64_t(x.den), &pq) || pq > max_radicand) give_up();
    std::uint64_t rest = pq, outside = 1, inside = 1;
    auto take = [&](std::uint64_t p) {
        while (rest % p == 0) {
            rest /= p;
            if (rest % p == 0) {
                rest /= p;
                outside *= p;
            } else {
                inside *= p;
            }
        }
    };
    take(2);
    take(3);
    for (std::uint64_t p = 5; p * p <= rest; p += 6) {
        take(p);
        take(p + 2);
    }
    if (rest > 1) inside *= rest;  // rest is 1 or a prime here
    return term(Rational::of(i128(outside), i128(x.den)), inside);
}

void Surd::accumulate(std::uint64_t r, const Rational& c) {
    if (c.is_zero()) return;
    std::size_t i = 0;
    while (i < n_ && t_.t[i].radicand < r) ++i;
    if (i < n_ && t_.t[i].radicand == r) {
        const Rational s = t_.t[i].coef + c;
        if (s.is_zero()) {
            for (std::size_t j = i + 1; j < n_; ++j) t_.t[j - 1] = t_.t[j];
            --n_;
        } else {
            t_.t[i].coef = s;
        }
        return;
    }
    if (n_ == kCapacity) give_up();
    for (std::size_t j = n_; j > i; --j) t_.t[j] = t_.t[j - 1];
    t_.t[i] = {r, c};
    ++n_;
}

bool operator==(const Surd& a, const Surd& b) {
    if (a.n_ != b.n_) return false;
    for (std::size_t i = 0; i < a.n_; ++i)
        if (a.t_.t[i].radicand != b.t_.t[i].radicand || a.t_.t[i].coef != b.t_.t[i].coef) return false;
    return true;
}

Surd operator+(const Surd& a, const Surd& b) {
    if (b.n_ == 0) return a;
    if (a.n_ == 0) return b;
    Surd r;
    std::size_t i = 0, j = 0;
    auto push = [&](const Surd::Term& t) {
        if (r.n_ == Surd::kCapacity) give_up();
        r.t_.t[r.n_++] = t;
    };
    while (i < a.n_ || j < b.n_) {
        if (j == b.n_ || (i < a.n_ && a.t_.t[i].radicand < b.t_.t[j].radicand)) {
            push(a.t_.t[i++]);
        } else if (i == a.n_ || b.t_.t[j].radicand < a.t_.t[i].radicand) {
            push(b.t_.t[j++]);
        } else {
            const Rational s = a.t_.t[i].coef + b.t_.t[j].coef;
            if (!s.is_zero()) push({a.t_.t[i].radicand, s});
            ++i;
            ++j;
        }
    }
    return r;
}

Surd Surd::operator-() const {
    Surd r = *this;
    for (std::size_t i = 0; i < n_; ++i) r.t_.t[i].coef = -r.t_.t[i].coef;
    return r;
}

Surd operator-(const Surd& a, const Surd& b) { return a + (-b); }

Surd Surd::scaled(const Rational& c) const {
    if (c.is_zero()) return Surd();
    Surd r = *this;
    for (std::size_t i = 0; i < n_; ++i) r.t_.t[i].coef = r.t_.t[i].coef * c;
    return r;
}

Surd operator*(const Surd& a, const Surd& b) {
    if (a.n_ == 0 || b.n_ == 0) return Surd();
    if (a.is_rational()) return b.scaled(a.t_.t[0].coef);
    if (b.is_rational()) return a.scaled(b.t_.t[0].coef);
    Surd r;
    for (std::size_t i = 0; i < a.n_; ++i) {
        for (std::size_t j = 0; j < b.n_; ++j) {
            // √x·√y = g·√((x/g)(y/g)), g = gcd(x, y): square-free again
            const std::uint64_t x = a.t_.t[i].radicand, y = b.t_.t[j].radicand;
            const std::uint64_t g = (x == 1 || y == 1) ? 1 : gcd64(x, y);
            std::uint64_t rad;
            if (__builtin_mul_overflow(x / g, y / g, &rad)) give_up();
            if (g > std::uint64_t(kMax)) give_up();
            r.accumulate(rad, a.t_.t[i].coef * b.t_.t[j].coef * Rational(std::int64_t(g)));
        }
    }
    return r;
}

Surd Surd::conjugate(std::uint64_t prime) const {
    Surd r = *this;
    for (std::size_t i = 0; i < n_; ++i)
        if (r.t_.t[i].radicand % prime == 0) r.t_.t[i].coef = -r.t_.t[i].coef;
    return r;
}

std::size_t Surd::primes(std::array<std::uint64_t, 16>& out) const {
    std::size_t count = 0;
    auto add = [&](std::uint64_t p) {
        for (std::size_t i = 0; i < count; ++i)
            if (out[i] == p) return;
        if (count == out.size()) give_up();
        out[count++] = p;
    };
    for (std::size_t i = 0; i < n_; ++i) {
        std::uint64_t rest = t_.t[i].radicand;
        for (std::uint64_t p = 2; p * p <= rest; p += (p == 2 ? 1 : 2)) {
            if (p > 10000) give_up();  // a cofactor ≥ 10⁸ may not be prime: not factored here
            if (rest % p == 0) {
                add(p);
                rest /= p;  // square-free: p divides once
            }
        }
        if (rest > 1) add(rest);
    }
    std::sort(out.begin(), out.begin() + std::ptrdiff_t(count));
    return count;
}

Surd Surd::inverse() const {
    if (n_ == 0) give_up();
    if (is_rational()) return Surd(t_.t[0].coef.inverse());
    std::array<std::uint64_t, 16> ps;
    const std::size_t np = primes(ps);
    Surd num(1), den = *this;
    for (std::size_t k = 0; k < np; ++k) {
        const Surd c = den.conjugate(ps[k]);
        num = num * c;
        den = den * c;
    }
    if (!den.is_rational() || den.is_zero()) give_up();  // cannot happen for a non-zero value
    return num.scaled(den.t_.t[0].coef.inverse());
}

Surd operator/(const Surd& a, const Surd& b) {
    if (b.is_rational()) {
        if (b.is_zero()) give_up();
        return a.scaled(b.t_.t[0].coef.inverse());
    }
    return a * b.inverse();
}

Surd Surd::pow(long n) const {
    if (n == 0) {
        if (is_zero()) give_up();
        return Surd(1);
    }
    Surd base = n < 0 ? inverse() : *this;
    unsigned long e = n < 0 ? 0UL - static_cast<unsigned long>(n) : static_cast<unsigned long>(n);
    Surd result(1);
    while (e > 0) {
        if (e & 1) result = result * base;
        e >>= 1;
        if (e > 0) base = base * base;
    }
    return result;
}

namespace {

// sign(A + B√p) with A, B free of √p: the signs, then A² against pB² when they disagree.
int sign_rec(const Surd& x) {
    if (x.is_zero()) return 0;
    if (x.is_rational()) return x.rational().sign();
    std::array<std::uint64_t, 16> ps;
    const std::size_t np = x.primes(ps);
    const std::uint64_t p = ps[np - 1];
    Surd a, b;  // x = a + b√p
    for (const Surd::Term& t : x) {
        if (t.radicand % p == 0) b = b + Surd::term(t.coef, t.radicand / p);
        else a = a + Surd::term(t.coef, t.radicand);
    }
    const int sa = sign_rec(a), sb = sign_rec(b);
    if (sb == 0) return sa;
    if (sa == 0 || sa == sb) return sb;
    // sa ≠ sb: the sign is sa when a² > p b², sb when smaller
    if (p > std::uint64_t(kMax)) throw SurdOverflow();
    const int d = sign_rec(a * a - (b * b).scaled(Rational(std::int64_t(p))));
    return d > 0 ? sa : d < 0 ? sb : 0;
}

}  // namespace

int Surd::sign() const {
    const double d = approx();
    // a double estimate decides when it is far from 0 relative to the terms' sizes
    double scale = 0;
    for (const Term& t : *this) scale += std::fabs(t.coef.to_double()) * std::sqrt(double(t.radicand));
    if (std::isfinite(d) && std::fabs(d) > 1e-9 * scale) return d > 0 ? 1 : -1;
    return sign_rec(*this);
}

double Surd::approx() const {
    double s = 0;
    for (const Term& t : *this) s += t.coef.to_double() * std::sqrt(double(t.radicand));
    return s;
}

std::string Surd::str() const {
    if (n_ == 0) return "0";
    std::string o;
    for (std::size_t i = 0; i < n_; ++i) {
        const Rational& c = t_.t[i].coef;
        if (i > 0) o += c.num < 0 ? " - " : " + ";
        else if (c.num < 0) o += "-";
        const std::int64_t an = c.num < 0 ? -c.num : c.num;
        const bool unit = an == 1 && c.den == 1 && t_.t[i].radicand != 1;
        if (!unit) {
            o += std::to_string(an);
            if (c.den != 1) o += "/" + std::to_string(c.den);
        }
        if (t_.t[i].radicand != 1) {
            if (!unit) o += "*";
            o += "sqrt(" + std::to_string(t_.t[i].radicand) + ")";
        }
    }
    return o;
}

}  // namespace hamilton
