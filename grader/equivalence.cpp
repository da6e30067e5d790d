// Equivalence: kinds adapted, components proven equal exactly, decimals judged by the mode's rule.
#include "grader/equivalence.h"

#include "algebra/exact.h"
#include "algebra/exact_zero.h"
#include "algebra/turns.h"
#include "grader/decimal_rule.h"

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
    if (const Truth turns = is_whole_turns(d); turns != Truth::unknown) return turns;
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

AnswerDecimals AnswerDecimals::of(std::string_view typed, const DecimalUse& use) {
    AnswerDecimals out;
    if (!use.any) return out;
    try {
        for (const DecimalProbe& p : probe_decimals(typed)) {
            Literal l{p.half_unit, p.significant, p.delta, std::nullopt};
            if (p.moved) l.moved = Operand::of(p.nudged);
            out.literals.push_back(std::move(l));
        }
    } catch (const std::exception&) {
        out.literals.clear();
    }
    if (out.literals.empty()) out.literals.push_back(Literal{numeric(0), 0, numeric(1), std::nullopt});
    return out;
}

namespace {

/// How each literal moves component i of the answer g, taken as the expected kind.
std::vector<LiteralShift> shifts_of(const Operand& g, std::size_t i, const std::vector<std::optional<Operand>>& moved,
                                    const AnswerDecimals& decimals) {
    std::vector<LiteralShift> out;
    for (std::size_t l = 0; l < decimals.literals.size(); ++l) {
        const AnswerDecimals::Literal& lit = decimals.literals[l];
        LiteralShift s;
        s.half_unit = lit.half_unit;
        s.significant = lit.significant;
        s.delta = lit.delta;
        if (moved[l] && moved[l]->exact.size() == g.exact.size()) {
            s.known = true;
            s.shift = safe_canonical(moved[l]->exact[i] - g.exact[i]);
        }
        out.push_back(std::move(s));
    }
    return out;
}

/// Component i by the decimal rule: equal or negated within its tolerance, else different;
/// `unknown` set where the bound could not be decided. `tolerance` is what the rule gave.
ComponentMatch decimal_match(const ex& g, const ex& e, const ComponentTolerance& tolerance, bool angle,
                             bool& unknown) {
    const Truth t = within(g, e, tolerance.width, angle);
    if (t == Truth::yes) return ComponentMatch::equal;
    if (t == Truth::unknown) unknown = true;
    if (!e.is_zero() && within(g, -e, tolerance.width, angle) == Truth::yes) return ComponentMatch::negated;
    return ComponentMatch::different;
}

}  // namespace

Comparison compare(const Operand& answer, const AnswerDecimals& decimals, const Operand& expected,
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
    std::vector<bool> unknown_at(n, false);  // neither proven equal nor different
    for (std::size_t i = 0; i < n; ++i) {
        bool u = false;
        c.components[i] = (polar && i == 1)
                              ? angle_match(g.exact[i], g.approx[i], expected.exact[i], expected.approx[i], u)
                              : exact_match(g.exact[i], g.approx[i], expected.exact[i], expected.approx[i], u);
        c.unproven = c.unproven || u;
        if (c.components[i] == ComponentMatch::equal) continue;
        unknown_at[i] = u && c.components[i] == ComponentMatch::different;
        if (unknown_at[i]) any_unknown = true;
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

    if (options.mode == GradingMode::numeric) {
        // an absolute tolerance per component, decimals or not (doubles: NaN and ∞ never match)
        std::vector<ComponentMatch> m = c.components;
        for (std::size_t i = 0; i < n; ++i) {
            if (m[i] == ComponentMatch::equal) continue;
            const double allowance = numeric_tolerance(expected.approx[i], options);
            m[i] = (polar && i == 1) ? approx_angle_match(g.approx[i], expected.approx[i], allowance)
                                     : approx_match(g.approx[i], expected.approx[i], allowance);
        }
        c.components = m;
        if (all_equal(m)) {
            c.unproven = false;
            c.undecided = false;
            c.outcome = principal_ok() ? Outcome::equal : Outcome::not_principal;
            c.by_decimals = true;
            return c;
        }
        if (polar && c.components[0] == ComponentMatch::equal) {
            const double sd = expected.approx[1] + M_PI;
            if (c.components[1] == ComponentMatch::negated ||
                approx_angle_match(g.approx[1], sd, numeric_tolerance(expected.approx[1], options)) == ComponentMatch::equal)
                c.argument_quadrant = true;
        }
        c.outcome = Outcome::different;
        return c;
    }

    // exact and auto: the decimal rule, component by component
    std::vector<ComponentTolerance> tolerance(n);
    std::vector<bool> has_tolerance(n, false);
    bool imprecise = false, coarse = false;
    if (decimals.any()) {
        std::vector<std::optional<Operand>> moved;
        for (const auto& l : decimals.literals)
            moved.push_back(l.moved ? adapt(*l.moved, expected.kind) : std::nullopt);
        std::vector<ComponentMatch> m = c.components;
        bool unknown = false, different = false;
        for (std::size_t i = 0; i < n; ++i) {
            if (m[i] == ComponentMatch::equal) continue;  // exact: its decimals are no approximation
            const auto t = component_tolerance(shifts_of(g, i, moved, decimals));
            if (!t) {  // no literal produces it: judged exactly, as above
                (unknown_at[i] ? unknown : different) = true;
                continue;
            }
            tolerance[i] = *t;
            has_tolerance[i] = true;
            bool u = false;
            m[i] = decimal_match(g.exact[i], expected.exact[i], *t, polar && i == 1, u);
            if (m[i] == ComponentMatch::equal) {
                if (t->significant < 3) imprecise = true;
                continue;
            }
            if (u) unknown = true;
            else if (options.require_figures && too_coarse(expected.exact[i], t->width) == Truth::yes) coarse = true;
            else different = true;
        }
        c.components = m;
        if (all_equal(m)) {
            c.unproven = false;
            c.undecided = false;
            if (!principal_ok()) {
                c.outcome = Outcome::not_principal;
            } else if (options.mode == GradingMode::exact) {
                c.outcome = Outcome::decimal_when_exact;
            } else if (options.require_figures && imprecise) {
                c.outcome = Outcome::too_imprecise;
            } else {
                c.outcome = Outcome::equal;
                c.by_decimals = true;
            }
            return c;
        }
        if (coarse && !different && !unknown && options.mode == GradingMode::automatic) {
            c.outcome = Outcome::too_coarse;
            return c;
        }
        c.undecided = unknown && !different;
        c.unproven = c.unproven || unknown;
    }

    if (polar && c.components[0] == ComponentMatch::equal) {
        if (c.components[1] == ComponentMatch::negated) {
            c.argument_quadrant = true;
        } else {
            const ex shifted = expected.exact[1] + Pi;
            const double sd = expected.approx[1] + M_PI;
            if (maybe_congruent(g.approx[1], sd) && angles_congruent(g.exact[1], shifted) == Truth::yes)
                c.argument_quadrant = true;
            else if (has_tolerance[1] && within(g.exact[1], shifted, tolerance[1].width, true) == Truth::yes)
                c.argument_quadrant = true;
        }
    }
    c.outcome = Outcome::different;
    return c;
}

Comparison compare(std::string_view typed, const Reading& answer, const Value& expected,
                   const EquivalenceOptions& options) {
    return compare(Operand::of(answer.value), AnswerDecimals::of(typed, answer.decimals), Operand::of(expected), options);
}

}  // namespace hamilton
