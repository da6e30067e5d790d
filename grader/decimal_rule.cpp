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
constexpr long kMaxDigits = 2000;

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

namespace {

/// within() at one precision: nullopt when a − b lies within that precision's error of ±width.
std::optional<Truth> within_at(const ex& a, const ex& b, const ex& width, bool angle, long digits) {
    const auto av = real_value(a, digits), bv = real_value(b, digits), wv = real_value(width, digits);
    if (!av || !bv || !wv) return Truth::unknown;
    // the size of the numbers met, at full precision (a 20-digit float here would round
    // every comparison below to 20 digits): each evaluation's error is relative to it
    const numeric scale = largest({*av, *bv, *wv, numeric(angle ? 7 : 0)});
    numeric d = *av - *bv;
    if (angle) {
        const auto two_pi = real_value(2 * Pi, digits);
        if (!two_pi) return Truth::unknown;
        d = d - nearest_integer(d / *two_pi) * *two_pi;
    }
    // the evaluation's error, generously: each value carries `digits` significant digits
    const numeric margin = scale * numeric(10).power(-(digits - 20));
    if (abs(d) < *wv - margin) return Truth::yes;
    if (abs(d) > *wv + margin) return Truth::no;
    return std::nullopt;
}

}  // namespace

Truth within(const ex& a, const ex& b, const ex& width, bool angle) {
    // an angle's whole turns need their own digits too: its size, at a coarse precision
    long turns = 0;
    if (angle) {
        const auto a0 = real_value(a, 20), b0 = real_value(b, 20), w0 = real_value(width, 20);
        if (!a0 || !b0 || !w0) return Truth::unknown;
        turns = decimal_exponent(largest({*a0, *b0, *w0}));
    }
    for (long digits : {kDigits, 4 * kDigits, 16 * kDigits}) {
        if (digits + turns > kMaxDigits) break;
        if (const auto t = within_at(a, b, width, angle, digits + turns)) return *t;
    }
    // on the bound, or too close to it to tell: on it exactly is within (half a unit away
    // still rounds to the literal)
    ex exact_d = a - b;
    if (angle) {
        const auto d = real_value(exact_d, kDigits + turns), two_pi = real_value(2 * Pi, kDigits + turns);
        if (!d || !two_pi) return Truth::unknown;
        exact_d = exact_d - 2 * Pi * nearest_integer(*d / *two_pi);
    }
    if (is_zero_exactly(exact_d - width) == Truth::yes || is_zero_exactly(exact_d + width) == Truth::yes)
        return Truth::yes;
    return Truth::unknown;
}

Truth too_coarse(const ex& key, const ex& width) {
    if (is_zero_exactly(key) != Truth::no) return Truth::no;
    const auto k = real_value(key, kDigits), w = real_value(width, kDigits);
    if (!k || !w) return Truth::unknown;
    return abs(*k) <= *w ? Truth::yes : Truth::no;
}

}  // namespace hamilton
