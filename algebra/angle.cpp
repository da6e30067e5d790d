// The principal argument by quadrant reasoning, exactly.
#include "algebra/angle.h"

#include "algebra/exact.h"
#include "algebra/exact_zero.h"
#include "common/error.h"

#include <ginac/ginac.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace hamilton {

using namespace GiNaC;

ArgRange arg_range_from_text(const std::string& text) {
    std::string t;
    for (char c : text)
        if (c != ' ') t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (t == "[0,2pi)" || t == "[0,2*pi)" || t == "[0,2π)") return ArgRange::zero_to_two_pi;
    if (t == "(-pi,pi]" || t == "(−pi,pi]" || t == "(-π,π]") return ArgRange::minus_pi_to_pi;
    throw LookupError("argument range must be [0,2pi) or (-pi,pi], not \"" + text + "\"");
}

std::string arg_range_text(ArgRange r) {
    return r == ArgRange::zero_to_two_pi ? "[0,2pi)" : "(-pi,pi]";
}

namespace {

/// The sign of an exact real: exact zero test, then the numeric sign is reliable.
int sign_of(const ex& e) {
    if (is_zero_exactly(e) == Truth::yes) return 0;
    const double v = approx(e);
    return v > 0 ? 1 : -1;
}

/// tan(qπ) for the table's acute angles, exactly.
const std::vector<std::pair<numeric, ex>>& acute_tangents() {
    static const std::vector<std::pair<numeric, ex>> table = [] {
        std::vector<std::pair<numeric, ex>> t;
        for (const numeric& q : {numeric(1, 12), numeric(1, 10), numeric(1, 8), numeric(1, 6),
                                 numeric(1, 5), numeric(1, 4), numeric(3, 10), numeric(1, 3),
                                 numeric(3, 8), numeric(2, 5), numeric(5, 12)})
            t.emplace_back(q, canonical(*exact_sin_pi(q) / *exact_cos_pi(q)));
        return t;
    }();
    return table;
}

/// α with tan α = t > 0, exact: a rational multiple of π from the table, else atan(t).
ex reference_angle(const ex& t) {
    const double tv = approx(t);
    for (const auto& [q, tq] : acute_tangents())
        if (std::fabs(approx(tq) - tv) < 1e-9 * std::max(1.0, tv) && equal_exactly(tq, t) == Truth::yes)
            return q * Pi;
    return atan(t);
}

}  // namespace

Argument principal_argument(const ex& x_in, const ex& y_in, ArgRange range) {
    const ex x = canonical(x_in), y = canonical(y_in);
    const int sx = sign_of(x), sy = sign_of(y);
    const bool full = range == ArgRange::zero_to_two_pi;
    if (sx == 0 && sy == 0) throw DomainError("principal_argument(): 0 has no argument");
    if (sy == 0)
        return sx > 0 ? Argument{0, 0, Placement::positive_real}
                      : Argument{Pi, 0, Placement::negative_real};
    if (sx == 0)
        return sy > 0 ? Argument{Pi / 2, Pi / 2, Placement::positive_imaginary}
                      : Argument{full ? ex(3 * Pi / 2) : ex(-Pi / 2), Pi / 2, Placement::negative_imaginary};
    const ex alpha = reference_angle(canonical((sy * y) / (sx * x)));
    if (sx > 0 && sy > 0) return {alpha, alpha, Placement::first};
    if (sx < 0 && sy > 0) return {Pi - alpha, alpha, Placement::second};
    if (sx < 0) return {full ? Pi + alpha : -Pi + alpha, alpha, Placement::third};
    return {full ? 2 * Pi - alpha : -alpha, alpha, Placement::fourth};
}

ex reduce_angle(const ex& theta, ArgRange range) {
    const bool full = range == ArgRange::zero_to_two_pi;
    if (auto q = rational_multiple_of_pi(theta)) {
        numeric r = *q;
        // r mod 2 into [0, 2)
        numeric n = iquo(r.numer(), 2 * r.denom());
        r -= 2 * n;
        if (r.is_negative()) r += 2;
        if (!full && r > 1) r -= 2;
        return r * Pi;
    }
    const double v = approx(theta);
    const double turns = full ? std::floor(v / (2 * M_PI)) : std::ceil((v - M_PI) / (2 * M_PI));
    return canonical(theta - static_cast<long>(turns) * 2 * Pi);
}

bool in_range(const ex& theta, ArgRange range) {
    return is_zero_exactly(reduce_angle(theta, range) - theta) == Truth::yes;
}

std::optional<ex> table_acos(const ex& c) {
    if (!is_exact_real(c)) return std::nullopt;
    const double x = approx(c);
    if (!(std::fabs(x) <= 1 + 1e-12)) return std::nullopt;
    const double turns = std::acos(std::clamp(x, -1.0, 1.0)) / M_PI;
    // denominators to 72: the table's radicals, and cos(π/9)-style values written with cos, down
    // to the half angles of whole multiples of 5° (cos(π/72) for a rotation by 5°)
    for (long den = 1; den <= 72; ++den) {
        const double num = std::round(turns * static_cast<double>(den));
        if (std::fabs(turns * static_cast<double>(den) - num) > 1e-9) continue;
        const numeric q(static_cast<long>(num), den);
        if (equal_exactly(exact_cos(q * Pi), c) == Truth::yes) return ex(q * Pi);
    }
    return std::nullopt;
}

}  // namespace hamilton
