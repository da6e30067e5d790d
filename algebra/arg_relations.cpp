// Arguments of Gaussian integers by factoring them: atan 2 + atan(1/2) = π/2 becomes visible.
#include "algebra/arg_relations.h"

#include "algebra/exact.h"
#include "algebra/exact_zero.h"
#include "common/error.h"

#include <ginac/ginac.h>

#include <cmath>
#include <cstdint>

namespace hamilton {

using namespace GiNaC;

namespace {

constexpr std::int64_t kMaxNorm = 1000000000000LL;  // 10¹²: trial division to 10⁶

struct Gaussian {
    std::int64_t re, im;
};

/// a + bi with a > b > 0 and a² + b² = p, for a prime p ≡ 1 (mod 4).
Gaussian prime_over(std::int64_t p) {
    for (std::int64_t b = 1; 2 * b * b < p; ++b) {
        const std::int64_t a2 = p - b * b;
        const auto a = static_cast<std::int64_t>(std::llround(std::sqrt(static_cast<double>(a2))));
        for (std::int64_t c = a - 1; c <= a + 1; ++c)
            if (c > b && c * c == a2) return {c, b};
    }
    throw InternalError("prime_over(): not a sum of two squares");
}

/// z / d if d divides z in ℤ[i].
bool divide(Gaussian& z, const Gaussian& d) {
    const __int128 n = static_cast<__int128>(d.re) * d.re + static_cast<__int128>(d.im) * d.im;
    const __int128 re = static_cast<__int128>(z.re) * d.re + static_cast<__int128>(z.im) * d.im;
    const __int128 im = static_cast<__int128>(z.im) * d.re - static_cast<__int128>(z.re) * d.im;
    if (re % n != 0 || im % n != 0) return false;
    z = {static_cast<std::int64_t>(re / n), static_cast<std::int64_t>(im / n)};
    return true;
}

/// arg z = r·π + Σ n_p θ_p (mod 2π) for a non-zero Gaussian integer z.
std::optional<ArgDecomposition> factor_argument(Gaussian z) {
    const __int128 norm = static_cast<__int128>(z.re) * z.re + static_cast<__int128>(z.im) * z.im;
    if (norm == 0 || norm > kMaxNorm) return std::nullopt;
    std::int64_t rest = static_cast<std::int64_t>(norm);
    ArgDecomposition out{0, {}};
    auto take = [&](std::int64_t p) {
        if (p == 2) {
            while (divide(z, {1, 1})) out.pi_multiple += numeric(1, 4);  // arg(1 + i) = π/4
        } else if (p % 4 == 3) {
            while (divide(z, {p, 0})) {  // a real prime: argument 0
            }
        } else {
            const Gaussian g = prime_over(p), conj{g.re, -g.im};
            numeric n = 0;
            while (divide(z, g)) n += 1;
            while (divide(z, conj)) n -= 1;
            if (!n.is_zero()) out.primes[p] = n;
        }
    };
    for (std::int64_t p = 2; p * p <= rest; ++p) {
        if (rest % p != 0) continue;
        while (rest % p == 0) rest /= p;
        take(p);
    }
    if (rest > 1) take(rest);
    // what is left is a unit: 1, i, −1, −i
    if (z.re == 0 && z.im == 1) out.pi_multiple += numeric(1, 2);
    else if (z.re == -1) out.pi_multiple += 1;
    else if (z.re == 0 && z.im == -1) out.pi_multiple -= numeric(1, 2);
    else if (!(z.re == 1 && z.im == 0)) return std::nullopt;  // not reached for a true factorisation
    return out;
}

/// The sign of a real exact number that is clearly away from 0 (50 digits, |x| > 10⁻³⁰);
/// 0 when it is not, so that no decomposition rests on a sign a float could get wrong.
int clear_sign(const ex& x) {
    if (is_a<numeric>(x)) return ex_to<numeric>(x).is_zero() ? 0 : ex_to<numeric>(x).is_positive() ? 1 : -1;
    const long saved = Digits;
    Digits = 50;
    ex v;
    try {
        v = x.evalf();
    } catch (...) {
        Digits = saved;
        return 0;
    }
    Digits = saved;
    if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real()) return 0;
    const numeric n = ex_to<numeric>(v);
    if (abs(n) < numeric(1, 1000000000) * numeric(1, 1000000000) * numeric(1, 1000000000000L)) return 0;
    return n.is_positive() ? 1 : -1;
}

double value_of(const ArgDecomposition& d) {
    double v = d.pi_multiple.to_double() * M_PI;
    for (const auto& [p, n] : d.primes) {
        const Gaussian g = prime_over(p);
        v += n.to_double() * std::atan2(static_cast<double>(g.im), static_cast<double>(g.re));
    }
    return v;
}

}  // namespace

std::optional<std::pair<ex, ex>> inverse_trig_point(const ex& atom) {
    if (!is_inverse_trig(atom)) return std::nullopt;
    const ex a = atom.op(0);
    if (!is_exact_real(a)) return std::nullopt;
    if (is_ex_the_function(atom, atan)) return std::make_pair(ex(1), a);
    const ex co = exact_sqrt(canonical(1 - a * a));
    if (is_ex_the_function(atom, acos)) return std::make_pair(a, co);
    return std::make_pair(co, a);  // asin
}

bool is_inverse_trig(const ex& e) {
    return is_ex_the_function(e, atan) || is_ex_the_function(e, acos) || is_ex_the_function(e, asin);
}

std::optional<ArgDecomposition> decompose_inverse_trig(const ex& atom) {
    const auto xy = inverse_trig_point(atom);
    if (!xy) return std::nullopt;
    const ex x = canonical(xy->first), y = canonical(xy->second);
    Gaussian g{0, 0};
    if (x.is_zero()) {
        const int ys = clear_sign(y);
        if (ys == 0) return std::nullopt;
        g = {0, ys};
    } else {
        const ex t = canonical(y / x);
        if (!is_a<numeric>(t) || !ex_to<numeric>(t).is_rational()) return std::nullopt;
        const numeric& r = ex_to<numeric>(t);
        // x + iy = x·(1 + i r): a positive factor |x| away from ±(den + i num)
        const int xs = clear_sign(x);
        if (xs == 0) return std::nullopt;
        if (r.numer().int_length() > 40 || r.denom().int_length() > 40) return std::nullopt;
        const std::int64_t num = r.numer().to_long(), den = r.denom().to_long();
        g = xs > 0 ? Gaussian{den, num} : Gaussian{-den, -num};
    }
    auto d = factor_argument(g);
    if (!d) return std::nullopt;
    // the factorisation gives the angle modulo 2π; the true value fixes the multiple
    const double exact_value = approx(atom);
    if (!std::isfinite(exact_value)) return std::nullopt;
    const double turns = std::round((exact_value - value_of(*d)) / (2 * M_PI));
    d->pi_multiple += numeric(static_cast<long>(turns) * 2);
    return d;
}

}  // namespace hamilton
