// The decimal rule: each component's tolerance from the literals that move it, and the
// bound decided in high-precision arithmetic with an exact check at the boundary.
#include "grader/decimal_rule.h"

#include <cln/real.h>
#include <ginac/ginac.h>

#include <cmath>

namespace hamilton {

using namespace GiNaC;

namespace {

// Digits for deciding a bound: far more than any literal states (30 digits at most), so a
// value is placed against its bound unless it lies on it, which is then proven exactly.
constexpr long kDigits = 60;
// An angle of 10^1000 rad reduced modulo 2π needs its integer part's digits as well.
constexpr long kMaxDigits = 1500;

/// How many decimal digits the integer part of x ≥ 1 has, about.
long decimal_exponent(const numeric& x) {
    if (x <= 1) return 0;
    return static_cast<long>(std::ceil(log(x).to_double() / std::log(10.0))) + 1;
}

numeric largest(std::initializer_list<numeric> xs) {
    numeric m = 0;
    for (const numeric& x : xs)
        if (abs(x) > m) m = abs(x);
    return m;
}

/// The integer nearest to x.
numeric nearest_integer(const numeric& x) {
    return numeric(cln::cl_N(cln::round1(cln::realpart(x.to_cl_N()))));
}

}  // namespace

std::optional<ComponentTolerance> component_tolerance(const std::vector<LiteralShift>& shifts) {
    std::optional<ComponentTolerance> best;
    numeric best_width;
    for (const LiteralShift& s : shifts) {
        if (!s.known) return ComponentTolerance{ex(0), s.significant};
        if (is_zero_exactly(s.shift) == Truth::yes) continue;  // this literal does not produce it
        ex width = s.shift * s.half_unit / s.delta;
        const std::optional<numeric> w = real_value(width, kDigits);
        if (!w) return ComponentTolerance{ex(0), s.significant};
        numeric wv = *w;
        if (wv < 0) {
            width = -width;
            wv = -wv;
        }
        if (!best || wv < best_width) {
            best = ComponentTolerance{width, s.significant};
            best_width = wv;
        }
    }
    return best;
}

Truth within(const ex& a, const ex& b, const ex& width, bool angle) {
    const auto a0 = real_value(a, 20), b0 = real_value(b, 20), w0 = real_value(width, 20);
    if (!a0 || !b0 || !w0) return Truth::unknown;
    // the size of the numbers met: the error of each evaluation is relative to it
    const numeric scale = largest({*a0, *b0, *w0, numeric(angle ? 7 : 0)});
    const long digits = kDigits + (angle ? decimal_exponent(scale) : 0);
    if (digits > kMaxDigits) return Truth::unknown;
    const auto av = real_value(a, digits), bv = real_value(b, digits), wv = real_value(width, digits);
    if (!av || !bv || !wv) return Truth::unknown;
    numeric d = *av - *bv;
    ex exact_d = a - b;
    if (angle) {
        const auto two_pi = real_value(2 * Pi, digits);
        if (!two_pi) return Truth::unknown;
        const numeric k = nearest_integer(d / *two_pi);
        d = d - k * *two_pi;
        exact_d = exact_d - 2 * Pi * k;
    }
    // the evaluation's error, generously: each value carries `digits` significant digits
    const numeric margin = scale * numeric(10).power(-(digits - 20));
    if (abs(d) < *wv - margin) return Truth::yes;
    if (abs(d) > *wv + margin) return Truth::no;
    if (is_zero_exactly(exact_d - width) == Truth::yes || is_zero_exactly(exact_d + width) == Truth::yes)
        return Truth::yes;  // on the bound: half a unit away still rounds to the literal
    return Truth::unknown;
}

Truth too_coarse(const ex& key, const ex& width) {
    if (is_zero_exactly(key) != Truth::no) return Truth::no;
    const auto k = real_value(key, kDigits), w = real_value(width, kDigits);
    if (!k || !w) return Truth::unknown;
    return abs(*k) <= *w ? Truth::yes : Truth::no;
}

}  // namespace hamilton
