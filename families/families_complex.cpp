// The complex-number families: arithmetic, reciprocal, conjugate, modulus, polar form, rotation.
#include "algebra/angle.h"
#include "algebra/exact.h"
#include "algebra/exact_zero.h"
#include "families/family_kit.h"
#include "families/operation_steps.h"
#include "families/param_set.h"

#include <ginac/ginac.h>

#include <cmath>

namespace hamilton {

using namespace GiNaC;

namespace {

/// What the n roots are the corners of, as a sentence names it: "the ends of a diameter",
/// "an equilateral triangle", "a square", "a regular pentagon" … "a regular 12-gon".
std::string polygon_of(long n) {
    switch (n) {
        case 2: return "the two ends of a diameter";
        case 3: return "the corners of an equilateral triangle";
        case 4: return "the corners of a square";
        case 5: return "the corners of a regular pentagon";
        case 6: return "the corners of a regular hexagon";
        case 8: return "the corners of a regular octagon";
        default: return "the corners of a regular " + std::to_string(n) + "-gon";
    }
}

using C = std::pair<ex, ex>;

const ParamInfo kZ{"z", ParamType::complex, "a complex number x + yi", ""};
const ParamInfo kW{"w", ParamType::complex, "a complex number u + vi", ""};

/// Drawn complex numbers lie off both axes: 4, −3 or 4i are trivial next to 3 − 2i.
const DrawRules kOffTheAxes = [] {
    DrawRules rules;
    rules.on_axis = false;
    return rules;
}();
/// The roots of 8 or of −16i are as much work as those of 2 + 2√3 i: complex.roots draws
/// on the axes on purpose, and says so.
const DrawRules kRootsOnTheAxes = [] {
    DrawRules rules;
    rules.on_axis = true;
    rules.same_in_every_variant = {"n"};  // six roots in one variant and three in another is not one exercise
    return rules;
}();
/// De Moivre's power: z off the axes, and one exponent for every variant.
const DrawRules kOnePower = [] {
    DrawRules rules = kOffTheAxes;
    rules.same_in_every_variant = {"n"};
    return rules;
}();

Formula z_is(const std::string& name, const C& z) {
    return inline_math(sym(name) + sym(" = ") + show_complex(z.first, z.second));
}

}  // namespace

/// (a + bi)(c + di) expanded term by term, then i² = −1 applied: the two steps and the product.
std::pair<std::vector<Step>, C> multiply_steps(const Formula& lhs, const C& z, const C& w) {
    const ex a = z.first, b = z.second, c = w.first, d = w.second;
    const ex re = canonical(a * c - b * d), im = canonical(a * d + b * c);
    // the four products, as a lecturer writes them before using i² = −1
    const Formula expanded = show_linear({{canonical(a * c), Formula()}, {canonical(a * d), sym("i")},
                                          {canonical(b * c), sym("i")}, {canonical(b * d), sym("i^2")}});
    std::vector<Step> steps;
    steps.push_back(make_step("Expand the product term by term",
                              {line(lhs, paren(show_complex(a, b)) + paren(show_complex(c, d))), cont(expanded)}));
    steps.push_back(make_step(prose("Use ") + inline_math("i² = −1", "i^2 = -1") + prose(" and collect the real and imaginary parts"),
                              {line(lhs, paren(raw_sum({a * c, -b * d})) + sym(" + ") + paren(raw_sum({a * d, b * c})) + sym("i")),
                               cont(show_complex(re, im))},
                              complex_value(re, im)));
    return {steps, {re, im}};
}

namespace {

FunctionFamily* complex_add() {
    return (new FunctionFamily("complex.add", "z + w", {kZ, kW}, {{"", Kind::complex}}))
        ->draws([](Rng& r) { return Params{{"z", draw_complex(r)}, {"w", draw_complex(r)}}; })
        ->solves([](const ParamSet& p) {
            const C z = p.complex("z"), w = p.complex("w");
            const ex re = canonical(z.first + w.first), im = canonical(z.second + w.second);
            return single_answer(prose("Find ") + inline_math(sym("z + w")) + prose(", where ") + z_is("z", z) +
                                   prose(" and ") + z_is("w", w) + prose("."),
                               {make_step("Add the real parts and the imaginary parts",
                                          {line(sym("z + w"), paren(show_complex(z.first, z.second)) + sym(" + ") +
                                                                  paren(show_complex(w.first, w.second))),
                                           cont(paren(raw_sum({z.first, w.first})) + sym(" + ") +
                                                paren(raw_sum({z.second, w.second})) + sym("i")),
                                           cont(show_complex(re, im))},
                                          complex_value(re, im))},
                               complex_value(re, im));
        })
        ->pictured(Figure::binary("z + w").with(&Figure::parallelogram))
        ->drawn_with(kOffTheAxes);
}

FunctionFamily* complex_sub() {
    return (new FunctionFamily("complex.sub", "z − w", {kZ, kW}, {{"", Kind::complex}}))
        ->draws([](Rng& r) { return Params{{"z", draw_complex(r)}, {"w", draw_complex(r)}}; })
        ->solves([](const ParamSet& p) {
            const C z = p.complex("z"), w = p.complex("w");
            const ex re = canonical(z.first - w.first), im = canonical(z.second - w.second);
            return single_answer(prose("Find ") + inline_math(sym("z - w")) + prose(", where ") + z_is("z", z) +
                                   prose(" and ") + z_is("w", w) + prose("."),
                               {make_step("Subtract the real parts and the imaginary parts",
                                          {line(sym("z - w"), paren(show_complex(z.first, z.second)) + sym(" - ") +
                                                                  paren(show_complex(w.first, w.second))),
                                           cont(paren(raw_sum({z.first, -w.first})) + sym(" + ") +
                                                paren(raw_sum({z.second, -w.second})) + sym("i")),
                                           cont(show_complex(re, im))},
                                          complex_value(re, im))},
                               complex_value(re, im));
        })
        ->misconceptions_from([](const ParamSet& p, const std::string&) {
            const C z = p.complex("z"), w = p.complex("w");
            return std::vector<Misconception>{
                {Feedback::order_reversed, complex_value(w.first - z.first, w.second - z.second),
                 "This is w − z; the exercise asks for z − w."}};
        })
        ->pictured(Figure::binary("z - w").with(&Figure::difference))
        ->drawn_with(kOffTheAxes);
}

FunctionFamily* complex_mul() {
    return (new FunctionFamily("complex.mul", "z w", {kZ, kW}, {{"", Kind::complex}}))
        ->draws([](Rng& r) { return Params{{"z", draw_complex(r)}, {"w", draw_complex(r)}}; })
        ->solves([](const ParamSet& p) {
            const C z = p.complex("z"), w = p.complex("w");
            auto [steps, zw] = multiply_steps(sym("z w"), z, w);
            return single_answer(prose("Find the product ") + inline_math(sym("z w")) + prose(", where ") +
                                   z_is("z", z) + prose(" and ") + z_is("w", w) + prose("."),
                               steps, complex_value(zw.first, zw.second));
        })
        ->misconceptions_from([](const ParamSet& p, const std::string&) {
            const C z = p.complex("z"), w = p.complex("w");
            // i² taken as +1
            return std::vector<Misconception>{
                {Feedback::sign_error, complex_value(z.first * w.first + z.second * w.second, z.first * w.second + z.second * w.first),
                 "The real part has the wrong sign of bd: remember i² = −1."}};
        })
        ->pictured(Figure::binary("zw"))
        ->drawn_with(kOffTheAxes);
}

/// z/w through the conjugate of w: the steps and the quotient.
std::pair<std::vector<Step>, C> divide_steps(const Formula& lhs, const std::string& zname, const C& z,
                                             const std::string& wname, const C& w) {
    const ex c = w.first, d = w.second;
    const ex n2 = canonical(c * c + d * d);
    if (n2.is_zero()) throw DomainError(wname + " must not be 0: division by zero");
    auto [num_steps, num] = multiply_steps(sym(zname + " conj(" + wname + ")", zname + "\\bar{" + wname + "}"), z, {c, -d});
    std::vector<Step> steps;
    steps.push_back(make_step("Multiply numerator and denominator by the conjugate of the denominator",
                              {line(lhs, sym("(" + zname + " conj(" + wname + "))/(" + wname + " conj(" + wname + "))",
                                             "\\frac{" + zname + "\\bar{" + wname + "}}{" + wname + "\\bar{" + wname + "}}")),
                               line(sym("conj(" + wname + ")", "\\bar{" + wname + "}"), show_complex(c, -d))},
                              complex_value(c, -d)));
    for (auto& s : num_steps) steps.push_back(std::move(s));
    steps.push_back(make_step(prose("The denominator is real: ") +
                                  inline_math(wname + " conj(" + wname + ") = u² + v²", wname + "\\bar{" + wname + "} = u^2 + v^2") +
                                  prose(" for ") + inline_math(wname + " = u + vi", wname + " = u + vi"),
                              {line(sym(wname + " conj(" + wname + ")", wname + "\\bar{" + wname + "}"),
                                    raw_sum({c * c, d * d})),
                               cont(show(n2))},
                              Value::scalar(n2)));
    const ex re = canonical(num.first / n2), im = canonical(num.second / n2);
    steps.push_back(make_step("Divide both parts by the real denominator",
                              {line(lhs, sym("(" + show_complex(num.first, num.second).text + ")/" + show(n2).text,
                                             "\\frac{" + show_complex(num.first, num.second).latex + "}{" + show(n2).latex + "}")),
                               cont(show_complex(re, im))},
                              complex_value(re, im)));
    return {steps, {re, im}};
}

FunctionFamily* complex_div() {
    return (new FunctionFamily("complex.div", "z / w", {kZ, kW}, {{"", Kind::complex}}))
        ->draws([](Rng& r) { return Params{{"z", draw_complex(r)}, {"w", draw_complex(r)}}; })
        ->solves([](const ParamSet& p) {
            const C z = p.complex("z"), w = p.nonzero_complex("w");
            auto [steps, q] = divide_steps(sym("z/w", "\\frac{z}{w}"), "z", z, "w", w);
            return single_answer(prose("Find the quotient ") + inline_math(sym("z/w", "\\dfrac{z}{w}")) +
                                   prose(", where ") + z_is("z", z) + prose(" and ") + z_is("w", w) + prose("."),
                               steps, complex_value(q.first, q.second));
        })
        ->misconceptions_from([](const ParamSet& p, const std::string&) {
            const C z = p.complex("z"), w = p.nonzero_complex("w");
            std::vector<Misconception> out;
            if (!(z.first.is_zero() && z.second.is_zero())) {
                const ex n2 = canonical(z.first * z.first + z.second * z.second);
                out.push_back({Feedback::order_reversed,
                               complex_value((w.first * z.first + w.second * z.second) / n2,
                                             (w.second * z.first - w.first * z.second) / n2),
                               "This is w/z; the exercise asks for z/w."});
            }
            return out;
        })
        ->pictured(Figure::binary("z/w"))
        ->drawn_with(kOffTheAxes);
}

FunctionFamily* complex_reciprocal() {
    return (new FunctionFamily("complex.reciprocal", "1/z", {kZ}, {{"", Kind::complex}}))
        ->draws([](Rng& r) { return Params{{"z", draw_complex(r)}}; })
        ->solves([](const ParamSet& p) {
            const C z = p.nonzero_complex("z");
            const ex n2 = canonical(z.first * z.first + z.second * z.second);
            const ex re = canonical(z.first / n2), im = canonical(-z.second / n2);
            std::vector<Step> steps;
            steps.push_back(make_step("The conjugate and the squared modulus",
                                      {line(sym("conj(z)", "\\bar{z}"), show_complex(z.first, -z.second)),
                                       line(sym("|z|^2"), raw_sum({z.first * z.first, z.second * z.second})),
                                       cont(show(n2))},
                                      Value::scalar(n2)));
            steps.push_back(make_step("Divide the conjugate by the squared modulus",
                                      {line(sym("1/z", "z^{-1}"), sym("conj(z)/|z|^2", "\\frac{\\bar{z}}{|z|^2}")),
                                       cont(show_complex(re, im))},
                                      complex_value(re, im)));
            steps.push_back(make_step(prose("Check: ") + inline_math(sym("z")) + prose(" times its reciprocal is 1"),
                                      {line(sym("z z^-1", "z z^{-1}"), show_complex(canonical(z.first * re - z.second * im),
                                                                                   canonical(z.first * im + z.second * re)))}));
            return single_answer(prose("Find the reciprocal ") + inline_math(sym("1/z", "z^{-1}")) + prose(" of ") +
                                   z_is("z", z) + prose("."),
                               steps, complex_value(re, im));
        })
        ->misconceptions_from([](const ParamSet& p, const std::string&) {
            const C z = p.nonzero_complex("z");
            const ex n2 = canonical(z.first * z.first + z.second * z.second);
            std::vector<Misconception> out;
            if (!canonical(n2 - 1).is_zero())
                out.push_back({Feedback::conjugate_not_inverse, complex_value(z.first, -z.second),
                               "That is the conjugate; the reciprocal is the conjugate divided by |z|²."});
            if (!z.second.is_zero())
                out.push_back({Feedback::incorrect, complex_value(canonical(z.first / n2), canonical(z.second / n2)),
                               "That is z/|z|²: the reciprocal divides the conjugate z̄ (the imaginary part negated) by |z|²."});
            return out;
        })
        ->pictured(Figure::unary("1/z").with(&Figure::unit_circle))
        ->drawn_with(kOffTheAxes);
}

FunctionFamily* complex_conjugate() {
    return (new FunctionFamily("complex.conjugate", "the conjugate z̄", {kZ}, {{"", Kind::complex}}))
        ->draws([](Rng& r) { return Params{{"z", draw_complex(r)}}; })
        ->solves([](const ParamSet& p) {
            const C z = p.complex("z");
            return single_answer(prose("Write down the conjugate ") + inline_math(sym("conj(z)", "\\bar{z}")) +
                                   prose(" of ") + z_is("z", z) + prose("."),
                               {make_step("Change the sign of the imaginary part",
                                          {line(sym("conj(z)", "\\bar{z}"), show_complex(z.first, -z.second))},
                                          complex_value(z.first, -z.second))},
                               complex_value(z.first, -z.second));
        })
        ->misconceptions_from([](const ParamSet& p, const std::string&) {
            const C z = p.complex("z");
            std::vector<Misconception> out;
            if (!z.first.is_zero() && !z.second.is_zero())
                out.push_back({Feedback::sign_error, complex_value(-z.first, z.second),
                               "The conjugate keeps the real part and changes the sign of the imaginary part."});
            return out;
        })
        ->pictured(Figure::unary("\\bar z").with(&Figure::mirror))
        ->drawn_with(kOffTheAxes);
}

FunctionFamily* complex_modulus() {
    return (new FunctionFamily("complex.modulus", "|z|", {kZ}, {{"", Kind::scalar}}))
        ->draws([](Rng& r) { return Params{{"z", draw_complex(r)}}; })
        ->solves([](const ParamSet& p) {
            const C z = p.complex("z");
            const ex n2 = canonical(z.first * z.first + z.second * z.second), r = exact_sqrt(n2);
            return single_answer(prose("Find the modulus ") + inline_math(sym("|z|")) + prose(" of ") + z_is("z", z) + prose("."),
                               {make_step(prose("The distance from the origin: ") + inline_math("|z| = √(x² + y²)", "|z| = \\sqrt{x^2 + y^2}"),
                                          {line(sym("|z|"), sqrt_of(raw_sum({z.first * z.first, z.second * z.second}))),
                                           cont(sqrt_of(show(n2))),
                                           cont(show(r))},
                                          Value::scalar(r))},
                               Value::scalar(r));
        })
        ->misconceptions_from([](const ParamSet& p, const std::string&) {
            const C z = p.complex("z");
            const ex n2 = canonical(z.first * z.first + z.second * z.second);
            std::vector<Misconception> out;
            if (!canonical(n2 - 1).is_zero() && !n2.is_zero())
                out.push_back({Feedback::modulus_squared, Value::scalar(n2), "That is |z|²; take its square root."});
            return out;
        })
        ->pictured(Figure::length("|z|"))
        ->drawn_with(kOffTheAxes);
}

Formula placement_sentence(Placement pl, const C& z) {
    auto x = [&](const char* rel) { return inline_math(sym("x = ") + show(z.first) + sym(rel)); };
    auto y = [&](const char* rel) { return inline_math(sym("y = ") + show(z.second) + sym(rel)); };
    switch (pl) {
        case Placement::first: return x(" > 0") + prose(" and ") + y(" > 0") + prose(": ") + inline_math("z", "z") + prose(" lies in the first quadrant, so ") + inline_math("θ = α", "\\theta = \\alpha") + prose(".");
        case Placement::second: return x(" < 0") + prose(" and ") + y(" > 0") + prose(": ") + inline_math("z", "z") + prose(" lies in the second quadrant, so ") + inline_math("θ = π − α", "\\theta = \\pi - \\alpha") + prose(".");
        case Placement::third: return x(" < 0") + prose(" and ") + y(" < 0") + prose(": ") + inline_math("z", "z") + prose(" lies in the third quadrant.");
        case Placement::fourth: return x(" > 0") + prose(" and ") + y(" < 0") + prose(": ") + inline_math("z", "z") + prose(" lies in the fourth quadrant.");
        case Placement::positive_real: return inline_math("z", "z") + prose(" lies on the positive real axis.");
        case Placement::negative_real: return inline_math("z", "z") + prose(" lies on the negative real axis.");
        case Placement::positive_imaginary: return inline_math("z", "z") + prose(" lies on the positive imaginary axis.");
        case Placement::negative_imaginary: return inline_math("z", "z") + prose(" lies on the negative imaginary axis.");
        case Placement::origin: break;
    }
    return {};
}

/// The spec's principal range (the `argument` parameter).
ArgRange polar_range(const ParamSet& p) {
    try {
        return arg_range_from_text(p.text("argument"));
    } catch (const LookupError& e) {
        throw ParamError("argument", e.what());
    }
}

/// r = √(x² + y²): one step, r.
ex modulus_step(const C& z, std::vector<Step>& steps) {
    const ex n2 = canonical(z.first * z.first + z.second * z.second), r = exact_sqrt(n2);
    steps.push_back(make_step(prose("The modulus ") + inline_math("r = √(x² + y²)", "r = \\sqrt{x^2 + y^2}"),
                              {line(sym("r"), sqrt_of(raw_sum({z.first * z.first, z.second * z.second}))),
                               cont(show(r))},
                              Value::scalar(r)));
    return r;
}

/// The reference angle (off the axes) and the quadrant's θ in the range: one or two steps, θ.
Argument argument_steps(const C& z, ArgRange range, std::vector<Step>& steps) {
    const Argument arg = principal_argument(z.first, z.second, range);
    const bool on_axis = arg.placement != Placement::first && arg.placement != Placement::second &&
                         arg.placement != Placement::third && arg.placement != Placement::fourth;
    if (!on_axis) {
        // |y|/|x| reduced, as a lecturer writes it: tan⁻¹ √3, not tan⁻¹(√3/1)
        const Formula ratio = show(canonical(abs(z.second) / abs(z.first)));
        steps.push_back(make_step(prose("The reference angle ") + inline_math("α", "\\alpha") + prose(" from ") +
                                      inline_math("tan α = |y|/|x|", "\\tan\\alpha = |y|/|x|"),
                                  {line(sym("alpha", "\\alpha"),
                                        sym("atan(" + ratio.text + ")", "\\tan^{-1}\\left(" + ratio.latex + "\\right)")),
                                   cont(show(arg.reference))},
                                  Value::scalar(arg.reference)));
    }
    Step quadrant = make_step(prose("The quadrant decides ") + inline_math("θ", "\\theta") + prose(" in ") +
                                  (range == ArgRange::zero_to_two_pi ? inline_math("[0, 2π)", "[0, 2\\pi)")
                                                                     : inline_math("(−π, π]", "(-\\pi, \\pi]")),
                              {line(sym("theta", "\\theta"), show(arg.theta))}, Value::scalar(arg.theta),
                              placement_sentence(arg.placement, z));
    if (!on_axis && !arg.theta.is_equal(arg.reference)) {
        ex form;
        switch (arg.placement) {
            case Placement::second: form = Pi - arg.reference; break;
            case Placement::third: form = range == ArgRange::zero_to_two_pi ? Pi + arg.reference : -Pi + arg.reference; break;
            default: form = range == ArgRange::zero_to_two_pi ? 2 * Pi - arg.reference : -arg.reference; break;
        }
        std::string t_text, t_latex;
        const std::string a_text = show(arg.reference).text, a_latex = show(arg.reference).latex;
        switch (arg.placement) {
            case Placement::second: t_text = "pi - " + a_text; t_latex = "\\pi - " + a_latex; break;
            case Placement::third:
                t_text = range == ArgRange::zero_to_two_pi ? "pi + " + a_text : "-pi + " + a_text;
                t_latex = range == ArgRange::zero_to_two_pi ? "\\pi + " + a_latex : "-\\pi + " + a_latex;
                break;
            default:
                t_text = range == ArgRange::zero_to_two_pi ? "2pi - " + a_text : "-" + a_text;
                t_latex = range == ArgRange::zero_to_two_pi ? "2\\pi - " + a_latex : "-" + a_latex;
        }
        quadrant.lines = {line(sym("theta", "\\theta"), sym(t_text, t_latex)), cont(show(arg.theta))};
    }
    steps.push_back(quadrant);
    return arg;
}

/// True when θ₁ ≡ θ₂ (mod 2π), exactly.
bool same_angle(const ex& a, const ex& b) {
    const ex k = canonical((a - b) / (2 * Pi));
    return is_a<numeric>(k) && ex_to<numeric>(k).is_integer();
}

/// The chain's modulus r = |z| (complex.polar and complex.power): as the worked solution's step.
ChainStep modulus_part() {
    ChainStep r{{"r", Kind::scalar, "r", "the modulus \\(r = |z|\\)"}, "r", {},
                [](const ParamSet& p, const std::vector<Value>&, std::vector<Step>& steps) -> std::optional<Value> {
                    return Value::scalar(modulus_step(p.nonzero_complex("z"), steps));
                }};
    // r > 0; r = 1 would make rⁿ free, so it is admissible only where it is right
    r.admissible = [](const ParamSet& p, const Value& v) -> std::optional<Inadmissible> {
        const ex given = canonical(v.components.at(0));
        const double d = approx(given);
        if (!(d > 0)) return Inadmissible{std::nullopt, "a modulus r is positive"};
        const C z = p.nonzero_complex("z");
        const ex right = exact_sqrt(canonical(z.first * z.first + z.second * z.second));
        if (nearly_zero(given - 1) && !nearly_zero(right - 1)) return Inadmissible{std::nullopt, "r = 1 leaves nothing to raise"};
        return std::nullopt;
    };
    r.misconceptions = [](const ParamSet& p) {
        const C z = p.nonzero_complex("z");
        const ex n2 = canonical(z.first * z.first + z.second * z.second), right = exact_sqrt(n2);
        std::vector<Misconception> out;
        if (!canonical(n2 - right).is_zero())
            out.push_back({Feedback::modulus_squared, Value::scalar(n2), "That is r² = x² + y²; take its square root."});
        return out;
    };
    return r;
}

/// The chain's argument θ in the asked range: the reference angle and the quadrant, as the worked solution.
ChainStep argument_part(std::function<ArgRange(const ParamSet&)> range_of) {
    ChainStep theta{{"theta", Kind::scalar, "\\theta", "the argument \\(\\theta\\)"}, "θ", {},
                    [range_of](const ParamSet& p, const std::vector<Value>&, std::vector<Step>& steps) -> std::optional<Value> {
                        return Value::scalar(argument_steps(p.nonzero_complex("z"), range_of(p), steps).theta);
                    }};
    // an angle on an axis makes the power need no De Moivre: admissible only where it is right
    theta.admissible = [range_of](const ParamSet& p, const Value& v) -> std::optional<Inadmissible> {
        const ex given = canonical(v.components.at(0));
        const ex quarters = canonical(2 * given / Pi);
        const bool on_axis = is_a<numeric>(quarters) && ex_to<numeric>(quarters).is_integer();
        const C z = p.nonzero_complex("z");
        if (on_axis && !same_angle(given, principal_argument(z.first, z.second, range_of(p)).theta))
            return Inadmissible{std::nullopt, "θ = " + show(given).text + " puts z on an axis, where no De Moivre is needed"};
        return std::nullopt;
    };
    theta.misconceptions = [range_of](const ParamSet& p) {
        const C z = p.nonzero_complex("z");
        const ArgRange range = range_of(p);
        const ex right = principal_argument(z.first, z.second, range).theta;
        std::vector<Misconception> out;
        // a bare angle is compared exactly, so each wrong angle is listed in both ranges (−π/4 and 7π/4)
        const ArgRange other = range == ArgRange::zero_to_two_pi ? ArgRange::minus_pi_to_pi : ArgRange::zero_to_two_pi;
        auto quadrant = [&](const ex& t, const std::string& why) {
            if (same_angle(t, right)) return;
            for (ArgRange in : {range, other}) out.push_back({Feedback::argument_quadrant, Value::scalar(reduce_angle(canonical(t), in)), why});
        };
        quadrant(right + Pi, "The argument is off by π: check which quadrant z lies in.");
        quadrant(-right, "The argument has the wrong sign: check which quadrant z lies in.");
        const std::string why = "The angle is right modulo 2π, but the principal argument lies in " +
                                std::string(range == ArgRange::zero_to_two_pi ? "[0, 2π)" : "(−π, π]") + ".";
        for (const ex& t : {canonical(right + 2 * Pi), canonical(right - 2 * Pi), reduce_angle(right, other)})
            if (!canonical(t - right).is_zero()) out.push_back({Feedback::argument_not_principal, Value::scalar(t), why});
        return out;
    };
    return theta;
}

FunctionFamily* complex_polar() {
    return (new FunctionFamily(
        "complex.polar", "r(cos θ + i sin θ) with θ the principal argument",
        {kZ, {"argument", ParamType::arg_range, "the principal range: [0,2pi) or (-pi,pi]", "[0,2pi)"}},
        {{"", Kind::polar}}))
        ->draws([](Rng& r) {
            // points whose argument is a table angle: integer multiples of nice directions, off
            // the axes (4 or −3i would need no reference angle and no quadrant: trivial beside the rest)
            const ex s3 = sqrt(ex(3));
            const std::vector<std::pair<ex, ex>> dirs = {{1, 1}, {1, s3}, {s3, 1}};
            const auto& d = r.pick(dirs);
            const long k = r.uniform(1, 4);
            const long sx = r.coin() ? 1 : -1, sy = r.coin() ? 1 : -1;
            Params p{{"z", show_complex(canonical(sx * k * d.first), canonical(sy * k * d.second)).text}};
            if (r.uniform(0, 3) == 0) p.emplace_back("argument", "(-pi,pi]");
            return p;
        })
        ->solves([](const ParamSet& p) {
            const C z = p.nonzero_complex("z");
            const ArgRange range = polar_range(p);
            std::vector<Step> steps;
            const ex r = modulus_step(z, steps);
            const Argument arg = argument_steps(z, range, steps);
            const Value answer = Value::polar(r, arg.theta);
            steps.push_back(make_step(prose("Write ") + inline_math(sym("z")) + prose(" in polar form"), {line(sym("z"), show(answer))}, answer));
            return single_answer(prose("Write ") + z_is("z", z) + prose(" in polar form ") +
                                   inline_math(sym("r(cos(theta) + i sin(theta))", "r(\\cos\\theta + i\\sin\\theta)")) +
                                   prose(", with ") + inline_math(sym("theta", "\\theta")) + prose(" the principal argument in ") +
                                   inline_math(range == ArgRange::zero_to_two_pi ? sym("[0, 2pi)", "[0, 2\\pi)") : sym("(-pi, pi]", "(-\\pi, \\pi]")) +
                                   prose("."),
                               steps, answer);
        })
        ->misconceptions_from([](const ParamSet& p, const std::string&) {
            const C z = p.nonzero_complex("z");
            ArgRange range = ArgRange::zero_to_two_pi;
            try { range = arg_range_from_text(p.text("argument")); } catch (...) {}
            const ex r = exact_sqrt(canonical(z.first * z.first + z.second * z.second));
            const Argument arg = principal_argument(z.first, z.second, range);
            std::vector<Misconception> out;
            auto quadrant = [&](const ex& theta, const std::string& why) {
                const ex t = reduce_angle(canonical(theta), range);
                if (!canonical(t - arg.theta).is_zero()) out.push_back({Feedback::argument_quadrant, Value::polar(r, t), why});
            };
            quadrant(arg.theta + Pi, "The argument is off by π: check which quadrant z lies in.");
            quadrant(-arg.theta, "The argument has the wrong sign: check which quadrant z lies in.");
            const ex n2 = canonical(r * r);
            if (!canonical(n2 - r).is_zero())
                out.push_back({Feedback::modulus_squared, Value::polar(n2, arg.theta), "The modulus is √(x² + y²), not x² + y²."});
            return out;
        })
        ->pictured(Figure::length("r").with(&Figure::argument))
        ->in_steps({{modulus_part(), argument_part(polar_range)}})
        ->drawn_with(kOffTheAxes);
}

/// z as r and θ in one step, with the quadrant said (De Moivre's powers and roots start here).
Step polar_form_step(const C& z, const ex& r, const Argument& arg) {
    return make_step(prose("The polar form of ") + inline_math(sym("z")),
                     {line(sym("r"), sqrt_of(raw_sum({z.first * z.first, z.second * z.second}))), cont(show(r)),
                      line(sym("theta", "\\theta"), show(arg.theta))},
                     Value::polar(r, arg.theta), placement_sentence(arg.placement, z));
}

/// n read as a whole number from −12 to 12 (De Moivre's powers stay short).
long power_exponent(const ParamSet& p) {
    const ex n = p.scalar("n");
    if (!is_a<numeric>(n) || !ex_to<numeric>(n).is_integer() || abs(ex_to<numeric>(n)) > 12)
        throw ParamError("n", "cannot use \"" + p.text("n") + "\" as the power: give a whole number from -12 to 12");
    return ex_to<numeric>(n).to_long();
}

/// r(cos θ + i sin θ) written out, and for r = 1 without the 1: cos θ + i sin θ.
Formula polar_written(const ex& r, const Formula& angle) {
    const Formula turn = sym("cos(", "\\cos ") + angle + sym(") + i sin(", " + i\\sin ") + angle + sym(")", "");
    if (canonical(r - 1).is_zero()) return turn;
    return show(r) + sym(" (", "\\left(") + turn + sym(")", "\\right)");
}

/// The pieces of De Moivre's zⁿ = rⁿ(cos nθ + i sin nθ), θ in [0, 2π).
struct DeMoivre {
    ex r, rn, ntheta;
    Argument arg;
    DeMoivre(const C& z, long n)
        : r(exact_sqrt(canonical(z.first * z.first + z.second * z.second))),
          rn(canonical(pow(r, n))),
          arg(principal_argument(z.first, z.second, ArgRange::zero_to_two_pi)) {
        ntheta = canonical(n * arg.theta);
    }
};

/// zⁿ = rⁿ(cos nθ + i sin nθ) from r and θ, then back to x + yi: two steps, (x, y).
C de_moivre_steps(const ex& r, const ex& theta, long n, std::vector<Step>& steps) {
    const ex rn = canonical(pow(r, n)), ntheta = canonical(n * theta);
    const ex re = canonical(rn * exact_cos(ntheta)), im = canonical(rn * exact_sin(ntheta));
    const std::string ns = std::to_string(n);
    const Formula zn = sym("z^" + ns, "z^{" + ns + "}");
    steps.push_back(make_step(prose("De Moivre: raise ") + inline_math(sym("r")) + prose(" to the power ") + inline_math(sym("n")) +
                                  prose(" and multiply the angle by ") + inline_math(sym("n")),
                              {line(zn, sym("r^n (cos(n theta) + i sin(n theta))", "r^n(\\cos n\\theta + i\\sin n\\theta)")),
                               line(sym("r^" + ns, "r^{" + ns + "}"), show(rn)),
                               line(sym(ns + " theta", ns + "\\theta"), show(ntheta))},
                              Value::polar(rn, ntheta)));
    steps.push_back(make_step(prose("Back to ") + inline_math(sym("x + yi")),
                              {line(zn, polar_written(rn, show(ntheta))),
                               cont(show_complex(re, im))},
                              complex_value(re, im)));
    return {re, im};
}

/// The typical mistakes of De Moivre's zⁿ: the angle not multiplied, the modulus not raised.
std::vector<Misconception> power_mistakes(const ParamSet& p) {
    const DeMoivre d(p.nonzero_complex("z"), power_exponent(p));
    const ex &r = d.r, &rn = d.rn, &ntheta = d.ntheta;
    const Argument& arg = d.arg;
    return std::vector<Misconception>{
        {Feedback::angle_not_multiplied, complex_value(canonical(rn * exact_cos(arg.theta)), canonical(rn * exact_sin(arg.theta))),
         "The modulus is raised to the power n, but the angle must be multiplied by n too: rⁿ(cos nθ + i sin nθ)."},
        {Feedback::incorrect, complex_value(canonical(r * exact_cos(ntheta)), canonical(r * exact_sin(ntheta))),
         "The angle is multiplied by n, but the modulus must be raised to the power n: rⁿ, not r."}};
}

/// complex.power's last step: zⁿ from r and θ by De Moivre, as in the worked solution.
ChainStep power_part() {
    ChainStep power{{"power", Kind::complex, "z^n", "the power \\(z^n = x + yi\\)"}, "zⁿ", {"r", "theta"},
                    [](const ParamSet& p, const std::vector<Value>& in, std::vector<Step>& steps) -> std::optional<Value> {
                        const C z = de_moivre_steps(in[0].components[0], in[1].components[0], power_exponent(p), steps);
                        return complex_value(z.first, z.second);
                    }};
    power.misconceptions = power_mistakes;
    return power;
}

FunctionFamily* complex_power() {
    return (new FunctionFamily(
        "complex.power", "zⁿ by De Moivre: the polar form, then back to x + yi",
        {kZ, {"n", ParamType::scalar, "the power, a whole number from -12 to 12", ""}}, {{"", Kind::complex}}))
        ->draws([](Rng& r) {
            // a table direction, so nθ stays a table angle: 1 + i, 1 + √3 i, √3 + i and multiples
            const ex s3 = sqrt(ex(3));
            const std::vector<std::pair<ex, ex>> dirs = {{1, 1}, {1, s3}, {s3, 1}};
            const auto& d = r.pick(dirs);
            const long k = r.uniform(1, 2);
            const long sx = r.coin() ? 1 : -1, sy = r.coin() ? 1 : -1;
            return Params{{"z", show_complex(canonical(sx * k * d.first), canonical(sy * k * d.second)).text},
                          {"n", std::to_string(r.uniform(2, 6))}};
        })
        ->solves([](const ParamSet& p) {
            const C z = p.nonzero_complex("z");
            const long n = power_exponent(p);
            const DeMoivre d(z, n);
            const ex& r = d.r;
            const Argument& arg = d.arg;
            const std::string ns = std::to_string(n);
            const Formula zn = sym("z^" + ns, "z^{" + ns + "}");
            std::vector<Step> steps;
            steps.push_back(polar_form_step(z, r, arg));
            const C power = de_moivre_steps(r, arg.theta, n, steps);
            return single_answer(prose("Use De Moivre's theorem to find ") +
                                     inline_math(zn) + prose(", where ") +
                                     z_is("z", z) + prose(", and write it as ") + inline_math(sym("x + yi")) + prose("."),
                                 steps, complex_value(power.first, power.second));
        })
        ->misconceptions_from([](const ParamSet& p, const std::string&) { return power_mistakes(p); })
        ->pictured(Figure::powers())
        ->leaves_room("4.5cm")
        ->in_steps({{modulus_part(), argument_part([](const ParamSet&) { return ArgRange::zero_to_two_pi; }),
                     power_part()}})
        ->drawn_with(kOnePower);
}

/// n for the roots: a whole number from 2 to 12.
long root_count(const ParamSet& p) {
    const ex n = p.scalar("n");
    if (!is_a<numeric>(n) || !ex_to<numeric>(n).is_integer() || ex_to<numeric>(n) < 2 || ex_to<numeric>(n) > 12)
        throw ParamError("n", "cannot use \"" + p.text("n") + "\" as the number of roots: give a whole number from 2 to 12");
    return ex_to<numeric>(n).to_long();
}

constexpr long kMostRoots = 12;

std::string root_part(long k) { return "k" + std::to_string(k); }

/// The parts k0 … k{count−1}, written w₀ … in the sheets.
std::vector<PartInfo> root_parts(long count) {
    std::vector<PartInfo> parts;
    for (long k = 0; k < count; ++k) {
        const std::string ks = std::to_string(k);
        parts.push_back({root_part(k), Kind::complex, "w_{" + ks + "}", "the root \\(w_{" + ks + "}\\) (\\(k = " + ks + "\\))"});
    }
    return parts;
}

/// The n-th roots of z: modulus r^(1/n), arguments (θ + 2πk)/n with θ = arg z in [0, 2π).
struct Roots {
    ex r, root_r;
    Argument arg;
    std::vector<ex> angles;
    std::vector<C> values;
    Roots(const C& z, long n)
        : r(exact_sqrt(canonical(z.first * z.first + z.second * z.second))),
          root_r(exact_root(r, n)),
          arg(principal_argument(z.first, z.second, ArgRange::zero_to_two_pi)) {
        for (long k = 0; k < n; ++k) {
            angles.push_back(canonical((arg.theta + 2 * Pi * k) / n));
            values.push_back({canonical(root_r * exact_cos(angles.back())), canonical(root_r * exact_sin(angles.back()))});
        }
    }
};

/// The worked solution of complex.roots, with every step.
Solution roots_solution(const ParamSet& p) {
    const C z = p.nonzero_complex("z");
    const long n = root_count(p);
    const Roots roots(z, n);
    const std::string ns = std::to_string(n);
    std::vector<Step> steps;
    steps.push_back(polar_form_step(z, roots.r, roots.arg));
    steps.push_back(make_step(prose("Every root has modulus ") + inline_math("r^(1/n)", "r^{1/n}"),
                              {line(sym("r^(1/" + ns + ")", "r^{1/" + ns + "}"), show(roots.root_r))},
                              Value::scalar(roots.root_r),
                              prose("If ") + inline_math("w = ρ(cos φ + i sin φ)", "w = \\rho(\\cos\\varphi + i\\sin\\varphi)") + prose(" and ") +
                                  inline_math("wⁿ = z", "w^n = z") + prose(", then ") + inline_math("ρⁿ = r", "\\rho^n = r") + prose(" and ") +
                                  inline_math("nφ = θ + 2πk", "n\\varphi = \\theta + 2\\pi k") + prose(" for a whole number ") + inline_math("k", "k") + prose(".")));
    std::vector<MathLine> angle_lines{line(sym("phi_k", "\\varphi_k"), sym("(theta + 2 pi k)/" + ns, "\\frac{\\theta + 2\\pi k}{" + ns + "}"))};
    for (long k = 0; k < n; ++k)
        angle_lines.push_back(line(sym("phi_" + std::to_string(k), "\\varphi_{" + std::to_string(k) + "}"), show(roots.angles[static_cast<std::size_t>(k)])));
    steps.push_back(make_step(prose("The arguments, ") + inline_math("k = 0, …, n − 1", "k = 0, \\dots, n - 1"), angle_lines, std::nullopt,
                              inline_math("k = n", "k = n") + prose(" gives the argument of ") + inline_math("k = 0", "k = 0") + prose(" again plus ") +
                                  inline_math("2π", "2\\pi") + prose(": there are exactly ") + inline_math("n", "n") + prose(" roots, ") +
                                  inline_math("2π/n", "\\tfrac{2\\pi}{n}") + prose(" apart.")));
    std::vector<MathLine> root_lines;
    Solution s;
    for (long k = 0; k < n; ++k) {
        const auto i = static_cast<std::size_t>(k);
        const std::string ks = std::to_string(k);
        const Formula a = show(roots.angles[i]);
        root_lines.push_back(line(sym("w_" + ks, "w_{" + ks + "}"), polar_written(roots.root_r, a)));
        root_lines.push_back(cont(show_complex(roots.values[i].first, roots.values[i].second)));
        s.answers.push_back({root_part(k), complex_value(roots.values[i].first, roots.values[i].second)});
    }
    steps.push_back(make_step(prose("The roots in the form ") + inline_math(sym("x + yi")), root_lines, std::nullopt,
                              prose("They are " + polygon_of(n) + " on the circle of radius ") +
                                  inline_math("r^(1/n)", "r^{1/n}") + prose(".")));
    s.statement = prose("Find the " + count_word(n) + " complex numbers ") + inline_math(sym("w")) + prose(" with ") +
                  inline_math(sym("w^" + ns + " = z", "w^{" + ns + "} = z")) + prose(", where ") + z_is("z", z) +
                  prose(": root ") + inline_math(sym("w_k")) + prose(" has argument ") +
                  inline_math(sym("(theta + 2 pi k)/" + ns, "(\\theta + 2\\pi k)/" + ns)) + prose(" with ") +
                  inline_math(sym("theta = arg z", "\\theta = \\arg z")) + prose(" in ") + inline_math(sym("[0, 2pi)", "[0, 2\\pi)")) +
                  prose(". Write each as ") + inline_math(sym("x + yi")) + prose(".");
    s.steps = std::move(steps);
    return s;
}

FunctionFamily* complex_roots() {
    return (new FunctionFamily(
        "complex.roots", "the n n-th roots of z: modulus r^(1/n), arguments (θ + 2πk)/n",
        {kZ, {"n", ParamType::scalar, "how many roots, a whole number from 2 to 12", ""}}, root_parts(kMostRoots)))
        ->draws([](Rng& r) {
            // z = mⁿ cis(nφ) for a table angle φ: the roots m cis(φ + 2πk/n) have whole moduli
            // and table arguments; z on an axis (φ = 0, π/n, …) or off it (2 + 2√3 i, 4√2 + 4√2 i)
            for (;;) {
                const long n = r.pick(std::vector<long>{2, 3, 4, 6, 3, 4, 5, 2, 3});
                const long m = n >= 5 ? 1 : r.uniform(1, 2);
                const long mn = static_cast<long>(std::pow(m, n));
                const long twelfths = r.uniform(0, 23);  // φ = twelfths·π/12, z's argument nφ
                const ex arg = canonical(n * twelfths * Pi / 12);
                const C z{canonical(mn * exact_cos(arg)), canonical(mn * exact_sin(arg))};
                if (!is_exact_real(z.first) || z.first.has(cos(wild())) || z.second.has(sin(wild())) ||
                    has_more_nodes_than(z.first, 8) || has_more_nodes_than(z.second, 8))
                    continue;
                const Roots roots(z, n);
                bool short_enough = true;
                for (const C& w : roots.values)
                    short_enough = short_enough && !has_more_nodes_than(w.first, 14) && !has_more_nodes_than(w.second, 14);
                if (short_enough) return Params{{"z", show_complex(z.first, z.second).text}, {"n", std::to_string(n)}};
            }
        })
        ->solves(roots_solution)
        ->misconceptions_from([](const ParamSet& p, const std::string& part) {
            const long n = root_count(p);
            const Roots roots(p.nonzero_complex("z"), n);
            const long asked = std::stol(part.substr(1));
            std::vector<Misconception> out;
            for (long k = 0; k < n; ++k)
                if (k != asked)
                    out.push_back({Feedback::missing_branch, complex_value(roots.values[static_cast<std::size_t>(k)].first, roots.values[static_cast<std::size_t>(k)].second),
                                   "That is the root with k = " + std::to_string(k) + ": root k = " + std::to_string(asked) +
                                       " has argument (θ + 2π·" + std::to_string(asked) + ")/n."});
            const ex a = roots.angles[static_cast<std::size_t>(asked)];
            if (!canonical(roots.root_r - roots.r).is_zero())
                out.push_back({Feedback::incorrect, complex_value(canonical(roots.r * exact_cos(a)), canonical(roots.r * exact_sin(a))),
                               "The argument is right, but the modulus of a root is r^(1/n), not r."});
            return out;
        })
        ->parts_from([](const ParamSet& p) { return root_parts(root_count(p)); })
        ->pictured(Figure::roots())
        ->leaves_room("5cm")
        ->drawn_with(kRootsOnTheAxes);
}

FunctionFamily* complex_rotate() {
    return (new FunctionFamily(
        "complex.rotate", "z turned anticlockwise about 0 by the angle",
        {kZ, {"angle", ParamType::angle, "the angle, anticlockwise (120deg, 2pi/3)", ""}}, {{"", Kind::complex}}))
        ->draws([](Rng& r) { return Params{{"z", draw_complex(r, 4)}, {"angle", draw_angle(r)}}; })
        ->solves([](const ParamSet& p) {
            const C z = p.complex("z");
            const ex phi = p.angle("angle");
            const ex c = exact_cos(phi), s = exact_sin(phi);
            std::vector<Step> steps;
            steps.push_back(make_step("The unit complex number of the angle",
                                      {line(sym("u"), sym("cos(" + show(phi).text + ") + i sin(" + show(phi).text + ")",
                                                          "\\cos" + show(phi).latex + " + i\\sin" + show(phi).latex)),
                                       cont(show_complex(c, s))},
                                      complex_value(c, s), prose("Multiplying by a complex number of modulus 1 turns z about 0 by its argument.")));
            auto [mul, zu] = multiply_steps(sym("z u"), z, {c, s});
            for (auto& st : mul) steps.push_back(std::move(st));
            return single_answer(prose("Turn ") + z_is("z", z) + prose(" about 0") + turn_phrase(p, "angle") +
                                   prose(" by multiplying it by a complex number of modulus 1."),
                               steps, complex_value(zu.first, zu.second));
        })
        ->misconceptions_from([](const ParamSet& p, const std::string&) {
            const C z = p.complex("z");
            const ex phi = p.angle("angle");
            const ex c = exact_cos(phi), s = exact_sin(phi);
            std::vector<Misconception> out;
            out.push_back({Feedback::wrong_direction, complex_value(z.first * c + z.second * s, z.second * c - z.first * s),
                           "That turns z clockwise: use cos θ + i sin θ, not cos θ − i sin θ."});
            return out;
        })
        ->pictured(Figure::turn("z'"))
        ->drawn_with(kOffTheAxes);
}

}  // namespace

void register_complex_families(std::vector<const Family*>& out) {
    for (FunctionFamily* f : {complex_add(), complex_sub(), complex_mul(), complex_div(), complex_reciprocal(),
                      complex_conjugate(), complex_modulus(), complex_polar(), complex_rotate(), complex_power(), complex_roots()})
        out.push_back(declared(f));
}

}  // namespace hamilton
