// Equivalence: kinds adapted, components proven equal exactly, decimals judged by the mode's rule.
#include "grader/equivalence.h"

#include "algebra/exact.h"
#include "algebra/exact_zero.h"

#include <ginac/ginac.h>

#include <algorithm>
#include <cmath>

namespace hamilton {

using namespace GiNaC;

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
// The fast reject: values further apart than this (relative) are surely different.
// Only a rejection is ever taken from doubles; equality is always proven exactly.
constexpr double kRejectRelative = 1e-7;

double safe_approx(const ex& e) {
    try {
        return approx(e);
    } catch (const std::exception&) {
        return std::nan("");
    }
}

ex safe_canonical(const ex& e) {
    try {
        return canonical(e);
    } catch (const std::exception&) {
        return e;
    }
}

Operand make(Kind kind, std::vector<ex> exact, std::vector<double> approx) {
    Operand o;
    o.kind = kind;
    o.exact = std::move(exact);
    o.approx = std::move(approx);
    if (kind == Kind::polar) {
        o.magnitude = std::fabs(o.approx[0]);
    } else {
        double s = 0;
        for (double d : o.approx) s += d * d;
        o.magnitude = std::sqrt(s);
    }
    if (!std::isfinite(o.magnitude)) o.magnitude = 0;
    return o;
}

/// Could a and b be equal? False only when the doubles prove they are not.
bool maybe_equal(double a, double b) {
    if (std::isnan(a) || std::isnan(b)) return true;
    const double scale = std::max({1.0, std::fabs(a), std::fabs(b)});
    return std::fabs(a - b) <= kRejectRelative * scale;
}

/// The distance of a − b from the nearest multiple of 2π.
double angle_distance(double a, double b) {
    double d = a - b;
    d -= kTwoPi * std::nearbyint(d / kTwoPi);
    return std::fabs(d);
}

bool maybe_congruent(double a, double b) {
    if (std::isnan(a) || std::isnan(b)) return true;
    const double scale = std::max({1.0, std::fabs(a), std::fabs(b)});
    return angle_distance(a, b) <= kRejectRelative * scale;
}

/// Proven zero (the double may only reject).
bool proven_zero(const Operand& o, std::size_t i) {
    if (!std::isnan(o.approx[i]) && std::fabs(o.approx[i]) > 1e-9) return false;
    return is_zero_exactly(o.exact[i]) == Truth::yes;
}

ComponentMatch exact_match(const ex& g, double gd, const ex& e, double ed, bool& unproven) {
    if (maybe_equal(gd, ed)) {
        const Truth t = equal_exactly(g, e);
        if (t == Truth::yes) return ComponentMatch::equal;
        if (t == Truth::unknown) unproven = true;
    }
    if (ed != 0 && maybe_equal(gd, -ed) && equal_exactly(g, -e) == Truth::yes) return ComponentMatch::negated;
    return ComponentMatch::different;
}

ComponentMatch angle_match(const ex& g, double gd, const ex& e, double ed, bool& unproven) {
    if (maybe_congruent(gd, ed)) {
        const Truth t = angles_congruent(g, e);
        if (t == Truth::yes) return ComponentMatch::equal;
        if (t == Truth::unknown) unproven = true;
    }
    if (maybe_congruent(gd, -ed) && angles_congruent(g, -e) == Truth::yes) return ComponentMatch::negated;
    return ComponentMatch::different;
}

ComponentMatch approx_match(double gd, double ed, double allowance) {
    if (std::isnan(gd) || std::isnan(ed)) return ComponentMatch::different;
    if (std::fabs(gd - ed) <= allowance) return ComponentMatch::equal;
    if (std::fabs(ed) > allowance && std::fabs(gd + ed) <= allowance) return ComponentMatch::negated;
    return ComponentMatch::different;
}

ComponentMatch approx_angle_match(double gd, double ed, double allowance) {
    if (std::isnan(gd) || std::isnan(ed)) return ComponentMatch::different;
    if (angle_distance(gd, ed) <= allowance) return ComponentMatch::equal;
    if (angle_distance(gd, -ed) <= allowance) return ComponentMatch::negated;
    return ComponentMatch::different;
}

/// What a component's own value says about the decimal it was typed as: a rational with
/// a terminating expansion has a shortest decimal, whose significant figures and half unit
/// bound what the student stated (trailing zeros lost can only make the half unit larger).
struct DecimalShape {
    int significant = 0;
    double half_unit = 0;
};

std::optional<DecimalShape> decimal_shape(const ex& c) {
    if (!is_a<numeric>(c) || !ex_to<numeric>(c).is_rational()) return std::nullopt;
    const numeric v = abs(ex_to<numeric>(c));
    numeric den = v.denom();
    int twos = 0, fives = 0;
    while (irem(den, 2).is_zero()) den = iquo(den, 2), ++twos;
    while (irem(den, 5).is_zero()) den = iquo(den, 5), ++fives;
    if (den != 1) return std::nullopt;  // 1/3: not a decimal
    const int places = std::max(twos, fives);
    if (places > 40) return std::nullopt;
    numeric n = v * numeric(10).power(places);  // an integer
    if (n.is_zero()) return std::nullopt;
    int trailing = 0;
    if (places == 0)
        while (irem(n, 10).is_zero()) n = iquo(n, 10), ++trailing;
    int digits = 0;
    for (numeric m = n; m > 0; m = iquo(m, 10)) ++digits;
    DecimalShape d;
    d.significant = digits;
    d.half_unit = 0.5 * std::pow(10.0, trailing - places);
    return d;
}

bool all_equal(const std::vector<ComponentMatch>& m) {
    return std::all_of(m.begin(), m.end(), [](ComponentMatch c) { return c == ComponentMatch::equal; });
}

bool angle_in_range(const ex& theta, ArgRange range) {
    try {
        return in_range(theta, range);
    } catch (const std::exception&) {
        return true;  // cannot be placed: the range is not held against the student
    }
}

/// The polar form as the complex number it denotes.
Operand polar_to_complex(const Operand& p) {
    const auto [c, s] = exact_cos_sin(p.exact[1]);
    std::vector<ex> exact = {safe_canonical(p.exact[0] * c), safe_canonical(p.exact[0] * s)};
    std::vector<double> d = {safe_approx(exact[0]), safe_approx(exact[1])};
    return make(Kind::complex, std::move(exact), std::move(d));
}

}  // namespace

Operand Operand::of(const Value& v) {
    std::vector<ex> exact;
    std::vector<double> d;
    exact.reserve(v.components.size());
    d.reserve(v.components.size());
    for (const ex& c : v.components) {
        exact.push_back(safe_canonical(c));
        d.push_back(safe_approx(exact.back()));
    }
    return make(v.kind, std::move(exact), std::move(d));
}

std::pair<ex, ex> exact_cos_sin(const ex& theta) {
    const ex t = safe_canonical(theta);
    if (t.has(Pi)) {
        const symbol s;
        const ex p = expand(t.subs(Pi == s));
        if (p.is_polynomial(s) && p.degree(s) == 1 && p.ldegree(s) >= 0) {
            const ex q = p.coeff(s, 1), rest = p.coeff(s, 0);
            if (is_a<numeric>(q) && ex_to<numeric>(q).is_rational() && !rest.has(s)) {
                const numeric qn = ex_to<numeric>(q);
                const auto cq = exact_cos_pi(qn), sq = exact_sin_pi(qn);
                if (cq && sq) {
                    if (rest.is_zero()) return {*cq, *sq};
                    const ex cr = exact_cos(rest), sr = exact_sin(rest);
                    return {safe_canonical(*cq * cr - *sq * sr), safe_canonical(*sq * cr + *cq * sr)};
                }
            }
        }
    }
    return {exact_cos(t), exact_sin(t)};
}

Truth angles_congruent(const ex& a, const ex& b) {
    ex d;
    try {
        d = canonical(a - b);
    } catch (const std::exception&) {
        return Truth::unknown;
    }
    if (auto q = rational_multiple_of_pi(d)) return (*q / 2).is_integer() ? Truth::yes : Truth::no;
    const auto [ca, sa] = exact_cos_sin(a);
    const auto [cb, sb] = exact_cos_sin(b);
    const Truth c = equal_exactly(ca, cb);
    if (c == Truth::no) return Truth::no;
    const Truth s = equal_exactly(sa, sb);
    if (s == Truth::no) return Truth::no;
    return (c == Truth::yes && s == Truth::yes) ? Truth::yes : Truth::unknown;
}

std::optional<Operand> adapt(const Operand& g, Kind want) {
    if (g.kind == want) return g;
    const auto pick = [&](Kind kind, std::initializer_list<int> idx) {
        std::vector<ex> exact;
        std::vector<double> d;
        for (int i : idx) {
            exact.push_back(i < 0 ? ex(0) : g.exact[static_cast<std::size_t>(i)]);
            d.push_back(i < 0 ? 0.0 : g.approx[static_cast<std::size_t>(i)]);
        }
        return make(kind, std::move(exact), std::move(d));
    };
    switch (want) {
    case Kind::quaternion:
        if (g.kind == Kind::complex) return pick(Kind::quaternion, {0, 1, -1, -1});
        if (g.kind == Kind::scalar) return pick(Kind::quaternion, {0, -1, -1, -1});
        if (g.kind == Kind::polar) return adapt(polar_to_complex(g), want);
        return std::nullopt;
    case Kind::complex:
        if (g.kind == Kind::scalar) return pick(Kind::complex, {0, -1});
        if (g.kind == Kind::polar) return polar_to_complex(g);
        if (g.kind == Kind::quaternion && proven_zero(g, 2) && proven_zero(g, 3))
            return pick(Kind::complex, {0, 1});
        return std::nullopt;
    case Kind::scalar:
        if (g.kind == Kind::complex && proven_zero(g, 1)) return pick(Kind::scalar, {0});
        if (g.kind == Kind::quaternion && proven_zero(g, 1) && proven_zero(g, 2) && proven_zero(g, 3))
            return pick(Kind::scalar, {0});
        if (g.kind == Kind::polar) return adapt(polar_to_complex(g), want);
        return std::nullopt;
    case Kind::point:
        if (g.kind == Kind::quaternion && proven_zero(g, 0)) return pick(Kind::point, {1, 2, 3});
        if (g.kind == Kind::complex && proven_zero(g, 0)) return pick(Kind::point, {1, -1, -1});
        if (g.kind == Kind::scalar && proven_zero(g, 0)) return pick(Kind::point, {-1, -1, -1});
        return std::nullopt;
    case Kind::polar:
    case Kind::matrix:
        return std::nullopt;
    }
    return std::nullopt;
}

double numeric_tolerance(double expected_component, const EquivalenceOptions& options) {
    if (options.tolerance) return *options.tolerance;
    return 0.001 * std::max(1.0, std::isnan(expected_component) ? 1.0 : std::fabs(expected_component));
}

Comparison compare(const Operand& answer, const DecimalUse& decimals, const Operand& expected,
                   const EquivalenceOptions& options) {
    Comparison c;
    const std::optional<Operand> adapted = adapt(answer, expected.kind);
    if (!adapted || adapted->exact.size() != expected.exact.size()) {
        c.outcome = Outcome::wrong_kind;
        if (expected.kind == Kind::polar) {
            // a Cartesian answer of the right value: say so
            const auto as_complex = adapt(answer, Kind::complex);
            if (as_complex) {
                const Operand e = polar_to_complex(expected);
                bool unproven = false;
                c.same_value = true;
                for (std::size_t i = 0; i < 2; ++i)
                    if (exact_match(as_complex->exact[i], as_complex->approx[i], e.exact[i], e.approx[i],
                                    unproven) != ComponentMatch::equal)
                        c.same_value = false;
            }
        }
        return c;
    }
    const Operand& g = *adapted;
    const std::size_t n = expected.exact.size();
    const bool polar = expected.kind == Kind::polar;
    c.components.resize(n);
    bool any_unknown = false, proven_different = false;
    for (std::size_t i = 0; i < n; ++i) {
        bool u = false;
        c.components[i] = (polar && i == 1)
                              ? angle_match(g.exact[i], g.approx[i], expected.exact[i], expected.approx[i], u)
                              : exact_match(g.exact[i], g.approx[i], expected.exact[i], expected.approx[i], u);
        c.unproven = c.unproven || u;
        if (c.components[i] == ComponentMatch::equal) continue;
        if (u && c.components[i] == ComponentMatch::different) any_unknown = true;
        else proven_different = true;
    }
    // undecided: nothing proven different, something not proven equal
    c.undecided = any_unknown && !proven_different;
    const auto principal_ok = [&] { return !(polar && options.principal) || angle_in_range(g.exact[1], *options.principal); };
    if (all_equal(c.components)) {
        c.unproven = false;
        c.undecided = false;
        c.outcome = principal_ok() ? Outcome::equal : Outcome::not_principal;
        return c;
    }

    const bool numeric = options.mode == GradingMode::numeric;
    if (decimals.any || numeric) {
        const double half = decimals.any ? decimals.half_unit.to_double() : 0.0;
        std::vector<ComponentMatch> m = c.components;
        bool imprecise = false;  // an approximate component typed with fewer than 3 significant figures
        for (std::size_t i = 0; i < n; ++i) {
            if (m[i] == ComponentMatch::equal) continue;  // exact: its decimals are no approximation
            const double ed = expected.approx[i];
            const double slack = 1e-12 * std::max(1.0, std::isnan(ed) ? 1.0 : std::fabs(ed));
            double allowance = numeric_tolerance(ed, options);  // per component, as Moodle's Cloze fields
            if (!numeric) {
                double h = half;
                const auto shape = decimal_shape(g.exact[i]);
                if (shape) h = std::min(h, shape->half_unit);
                if (shape ? shape->significant < 3 : decimals.min_significant < 3) imprecise = true;
                allowance = h * (1 + 1e-9) + slack;
            }
            m[i] = (polar && i == 1) ? approx_angle_match(g.approx[i], ed, allowance)
                                     : approx_match(g.approx[i], ed, allowance);
        }
        c.components = m;
        if (all_equal(m)) {
            c.unproven = false;
            c.undecided = false;
            if (!principal_ok()) {
                c.outcome = Outcome::not_principal;
            } else if (options.mode == GradingMode::exact) {
                c.outcome = Outcome::decimal_when_exact;
            } else if (!numeric && options.require_figures && decimals.any && decimals.min_significant < 3 && imprecise) {
                c.outcome = Outcome::too_imprecise;
            } else {
                c.outcome = Outcome::equal;
                c.by_decimals = true;
            }
            return c;
        }
    }

    if (polar && c.components[0] == ComponentMatch::equal) {
        if (c.components[1] == ComponentMatch::negated) {
            c.argument_quadrant = true;
        } else {
            const ex shifted = expected.exact[1] + Pi;
            const double sd = expected.approx[1] + M_PI;
            if (maybe_congruent(g.approx[1], sd) && angles_congruent(g.exact[1], shifted) == Truth::yes)
                c.argument_quadrant = true;
            else if ((decimals.any || numeric) &&
                     approx_angle_match(g.approx[1], sd,
                                        numeric ? numeric_tolerance(expected.approx[1], options)
                                                : decimals.half_unit.to_double() * (1 + 1e-9) + 1e-12) ==
                         ComponentMatch::equal)
                c.argument_quadrant = true;
        }
    }
    c.outcome = Outcome::different;
    return c;
}

Comparison compare(const Reading& answer, const Value& expected, const EquivalenceOptions& options) {
    return compare(Operand::of(answer.value), answer.decimals, Operand::of(expected), options);
}

}  // namespace hamilton
