// The quaternion families: sums, products, conjugates, moduli, inverses and p q p̄.
#include "algebra/exact.h"
#include "algebra/exact_zero.h"
#include "families/family_kit.h"
#include "families/param_set.h"
#include "families/quaternion_steps.h"

#include <ginac/ginac.h>

namespace hamilton {

using namespace GiNaC;

namespace {

const ParamInfo kP{"p", ParamType::quaternion, "a quaternion w + xi + yj + zk", ""};
const ParamInfo kQ{"q", ParamType::quaternion, "a quaternion w + xi + yj + zk", ""};

Formula q_is(const std::string& name, const Quaternion& q) {
    return inline_math(sym(name) + sym(" = ") + show(q));
}

/// (a + b) componentwise, shown unevaluated: (w + w') + (x + x')i + …
Formula componentwise(const Quaternion& p, const Quaternion& q, const ex& sign) {
    std::vector<std::pair<ex, Formula>> dummy;
    Formula out;
    const char* units[4] = {"", "i", "j", "k"};
    for (int c = 0; c < 4; ++c) {
        const Formula part = paren(raw_sum({p[c], canonical(sign * q[c])})) + Formula::same(units[c]);
        out = c == 0 ? part : out + Formula::same(" + ") + part;
    }
    return out;
}

Params two(Rng& r) { return {{"p", draw_quaternion(r)}, {"q", draw_quaternion(r)}}; }

FunctionFamily* quaternion_add() {
    return (new FunctionFamily("quaternion.add", "p + q", {kP, kQ}, {{"", Kind::quaternion}}))
        ->draws(two)
        ->solves([](const ParamSet& ps) {
            const Quaternion p = ps.quaternion("p"), q = ps.quaternion("q"), s = p + q;
            return single_answer(prose("Find ") + inline_math(sym("p + q")) + prose(", where ") + q_is("p", p) +
                                   prose(" and ") + q_is("q", q) + prose("."),
                               {make_step("Add component by component",
                                          {line(sym("p + q"), paren(show_full(p)) + sym(" + ") + paren(show_full(q))),
                                           cont(componentwise(p, q, 1)), cont(show(s))},
                                          s.to_value())},
                               s.to_value());
        })
        ->leaves_room("4.5cm");
}

FunctionFamily* quaternion_sub() {
    return (new FunctionFamily("quaternion.sub", "p − q", {kP, kQ}, {{"", Kind::quaternion}}))
        ->draws(two)
        ->solves([](const ParamSet& ps) {
            const Quaternion p = ps.quaternion("p"), q = ps.quaternion("q"), s = p - q;
            return single_answer(prose("Find ") + inline_math(sym("p - q")) + prose(", where ") + q_is("p", p) +
                                   prose(" and ") + q_is("q", q) + prose("."),
                               {make_step("Subtract component by component",
                                          {line(sym("p - q"), paren(show_full(p)) + sym(" - ") + paren(show_full(q))),
                                           cont(componentwise(p, q, -1)), cont(show(s))},
                                          s.to_value())},
                               s.to_value());
        })
        ->misconceptions_from([](const ParamSet& ps, const std::string&) {
            const Quaternion p = ps.quaternion("p"), q = ps.quaternion("q");
            return std::vector<Misconception>{
                {Feedback::order_reversed, (q - p).to_value(), "This is q − p; the exercise asks for p − q."}};
        })
        ->leaves_room("4.5cm");
}

FunctionFamily* quaternion_product() {
    return (new FunctionFamily("quaternion.product", "p q (the Hamilton product)", {kP, kQ}, {{"", Kind::quaternion}}))
        ->draws(two)
        ->solves([](const ParamSet& ps) {
            const Quaternion p = ps.quaternion("p"), q = ps.quaternion("q");
            std::vector<Step> steps;
            const Quaternion pq = expand_product(sym("p q"), p, q, steps);
            return single_answer(prose("Find the product ") + inline_math(sym("p q")) + prose(", where ") + q_is("p", p) +
                                   prose(" and ") + q_is("q", q) + prose("."),
                               steps, pq.to_value());
        })
        ->misconceptions_from([](const ParamSet& ps, const std::string&) {
            const Quaternion p = ps.quaternion("p"), q = ps.quaternion("q");
            std::vector<Misconception> out;
            if (q * p != p * q)
                out.push_back({Feedback::order_reversed, (q * p).to_value(),
                               "Quaternion products don't commute: this is q·p, the exercise asks for p·q."});
            return out;
        })
        ->leaves_room("4.5cm");
}

FunctionFamily* quaternion_combine() {
    return (new FunctionFamily(
        "quaternion.combine", "a p + b q for scalars a, b",
        {{"a", ParamType::scalar, "a real number", ""}, kP, {"b", ParamType::scalar, "a real number", ""}, kQ},
        {{"", Kind::quaternion}}))
        ->draws([](Rng& r) {
            return Params{{"a", std::to_string(r.nonzero(4))}, {"p", draw_quaternion(r)},
                          {"b", std::to_string(r.nonzero(4))}, {"q", draw_quaternion(r)}};
        })
        ->solves([](const ParamSet& ps) {
            const ex a = ps.scalar("a"), b = ps.scalar("b");
            const Quaternion p = ps.quaternion("p"), q = ps.quaternion("q");
            const Quaternion ap = p.scaled(a), bq = q.scaled(b), s = ap + bq;
            const Formula lhs = show(a) + sym("p") + sym(approx(b) < 0 ? " - " : " + ") + show(canonical(GiNaC::abs(b))) + sym("q");
            std::vector<Step> steps;
            steps.push_back(make_step("Multiply each quaternion by its scalar",
                                      {line(show(a) + sym("p"), show(a) + paren(show_full(p))), cont(show_full(ap)),
                                       line(show(b) + sym("q"), show(b) + paren(show_full(q))), cont(show_full(bq))}));
            steps.push_back(make_step("Add component by component",
                                      {line(lhs, paren(show_full(ap)) + sym(" + ") + paren(show_full(bq))),
                                       cont(componentwise(ap, bq, 1)), cont(show(s))},
                                      s.to_value()));
            return single_answer(prose("Find ") + inline_math(lhs) + prose(", where ") + q_is("p", p) + prose(" and ") +
                                   q_is("q", q) + prose("."),
                               steps, s.to_value());
        })
        ->misconceptions_from([](const ParamSet& ps, const std::string&) {
            const ex a = ps.scalar("a"), b = ps.scalar("b");
            const Quaternion p = ps.quaternion("p"), q = ps.quaternion("q");
            std::vector<Misconception> out;
            if (!canonical(a - b).is_zero())
                out.push_back({Feedback::incorrect, (p.scaled(b) + q.scaled(a)).to_value(),
                               "The scalars are swapped: a multiplies p and b multiplies q."});
            return out;
        })
        ->leaves_room("4.5cm");
}

FunctionFamily* quaternion_conjugate() {
    return (new FunctionFamily("quaternion.conjugate", "the conjugate q̄", {kQ}, {{"", Kind::quaternion}}))
        ->draws([](Rng& r) { return Params{{"q", draw_quaternion(r)}}; })
        ->solves([](const ParamSet& ps) {
            const Quaternion q = ps.quaternion("q"), c = q.conjugate();
            return single_answer(prose("Write down the conjugate ") + inline_math(sym("conj(q)", "\\bar{q}")) +
                                   prose(" of ") + q_is("q", q) + prose("."),
                               {make_step("Keep the scalar part and change the sign of the vector part",
                                          {line(sym("conj(q)", "\\bar{q}"), show(c))}, c.to_value())},
                               c.to_value());
        })
        ->misconceptions_from([](const ParamSet& ps, const std::string&) {
            const Quaternion q = ps.quaternion("q");
            std::vector<Misconception> out;
            if (!q.w().is_zero())
                out.push_back({Feedback::sign_error, (-q).to_value(), "The conjugate keeps the scalar part w as it is."});
            return out;
        })
        ->leaves_room("4.5cm");
}

Step modulus_squared_step(const Quaternion& q) {
    const ex n2 = q.squaredNorm();
    const std::vector<ex> squares = squares_of({q.w(), q.x(), q.y(), q.z()});
    return make_step(prose("The squared modulus ") + inline_math("|q|² = w² + x² + y² + z²", "|q|^2 = w^2 + x^2 + y^2 + z^2"), {line(sym("|q|^2"), raw_sum(squares)), cont(show(n2))},
                     Value::scalar(n2));
}

/// |q| = √(|q|²), the root taken.
Step modulus_step(const Quaternion& q) {
    return make_step("Take the square root", {line(sym("|q|"), sqrt_of(show(q.squaredNorm()))), cont(show(q.norm()))},
                     Value::scalar(q.norm()));
}

FunctionFamily* quaternion_modulus() {
    return (new FunctionFamily("quaternion.modulus", "|q|", {kQ}, {{"", Kind::scalar}}))
        ->draws([](Rng& r) { return Params{{"q", draw_quaternion(r)}}; })
        ->solves([](const ParamSet& ps) {
            const Quaternion q = ps.quaternion("q");
            std::vector<Step> steps{modulus_squared_step(q), modulus_step(q)};
            return single_answer(prose("Find the modulus ") + inline_math(sym("|q|")) + prose(" of ") + q_is("q", q) + prose("."),
                               steps, Value::scalar(q.norm()));
        })
        ->misconceptions_from([](const ParamSet& ps, const std::string&) {
            const Quaternion q = ps.quaternion("q");
            std::vector<Misconception> out;
            if (!canonical(q.squaredNorm() - q.norm()).is_zero())
                out.push_back({Feedback::modulus_squared, Value::scalar(q.squaredNorm()), "That is |q|²; take its square root."});
            return out;
        })
        ->leaves_room("4.5cm");
}

/// A quaternion of whole-number modulus, so that q/|q| stays short: (1, 2, 2, 4) has |q| = 5.
std::string draw_whole_modulus(Rng& rng) {
    static const int kQuadruples[][4] = {{1, 1, 1, 1}, {1, 2, 2, 4}, {2, 3, 6, 0}, {1, 4, 8, 0}, {0, 3, 4, 0},
                                         {1, 2, 2, 0}, {2, 4, 4, 0}, {4, 4, 7, 0}, {1, 1, 3, 5}, {2, 4, 5, 6}};
    const auto& pick = kQuadruples[rng.uniform(0, 9)];
    int c[4] = {pick[0], pick[1], pick[2], pick[3]};
    for (int k = 3; k > 0; --k) std::swap(c[k], c[rng.uniform(0, k)]);  // a random order
    for (int& x : c)
        if (rng.uniform(0, 1)) x = -x;
    return show(Quaternion(c[0], c[1], c[2], c[3])).text;
}

FunctionFamily* quaternion_normalise() {
    return (new FunctionFamily(
        "quaternion.normalise", "q/|q|, the unit quaternion in the direction of q", {kQ}, {{"", Kind::quaternion}}))
        ->draws([](Rng& r) { return Params{{"q", draw_whole_modulus(r)}}; })
        ->solves([](const ParamSet& ps) {
            const Quaternion q = ps.nonzero_quaternion("q"), unit = q.normalized();
            std::vector<Step> steps{modulus_squared_step(q), modulus_step(q)};
            steps.push_back(make_step(prose("Divide every component by ") + inline_math(sym("|q|")),
                                      {line(sym("q/|q|", "\\frac{q}{|q|}"), show_factored(unit)), cont(show(unit))},
                                      unit.to_value(),
                                      prose("A unit quaternion has modulus 1: dividing by ") + inline_math("|q|", "|q|") + prose(" keeps its direction.")));
            steps.push_back(make_step("Check: the result has modulus 1",
                                      {line(sym("|q/|q||^2", "\\left|\\tfrac{q}{|q|}\\right|^2"), raw_sum(squares_of(
                                           {unit.w(), unit.x(), unit.y(), unit.z()}))),
                                       cont(show(unit.squaredNorm()))},
                                      Value::scalar(unit.squaredNorm())));
            return single_answer(prose("Normalise ") + q_is("q", q) + prose(": find the unit quaternion ") +
                                     inline_math(sym("q/|q|", "\\frac{q}{|q|}")) + prose("."),
                                 steps, unit.to_value());
        })
        ->misconceptions_from([](const ParamSet& ps, const std::string&) {
            const Quaternion q = ps.nonzero_quaternion("q");
            std::vector<Misconception> out;
            if (!canonical(q.squaredNorm() - q.norm()).is_zero())
                out.push_back({Feedback::modulus_squared, q.scaled(1 / q.squaredNorm()).to_value(),
                               "That divides by |q|²: a unit quaternion is q divided by |q| itself."});
            return out;
        })
        ->leaves_room("4.5cm");
}

/// The |q|² a drawn inverse divides by: of one size in every variant (not 4 in one and 54 in
/// the next), and never 1, where the inverse is just the conjugate.
constexpr NormBand kInverseNorm{10, 60};
/// … so no inverse has a denominator over 60 (the draw's own band, stated as a rule).
const DrawRules kInverseDraws = [] {
    DrawRules rules;
    rules.max_denominator = kInverseNorm.hi;
    return rules;
}();

FunctionFamily* quaternion_inverse() {
    return (new FunctionFamily("quaternion.inverse", "q⁻¹ = q̄ / |q|²", {kQ}, {{"", Kind::quaternion}}))
        ->draws([](Rng& r) { return Params{{"q", draw_quaternion(r, 5, kInverseNorm)}}; })
        ->solves([](const ParamSet& ps) {
            const Quaternion q = ps.nonzero_quaternion("q"), c = q.conjugate(), inv = q.inverse();
            std::vector<Step> steps{modulus_squared_step(q)};
            steps.push_back(make_step("The conjugate", {line(sym("conj(q)", "\\bar{q}"), show(c))}, c.to_value()));
            steps.push_back(make_step(prose("Divide the conjugate by ") + inline_math("|q|²", "|q|^2"),
                                      {line(sym("q^-1", "q^{-1}"), sym("conj(q)/|q|^2", "\\frac{1}{|q|^2}\\bar{q}")),
                                       cont(show_factored(inv))},
                                      inv.to_value()));
            // the check the notes make: q q⁻¹ = (1/|q|²)(q)(q̄) = (1/|q|²)(|q|² + 0i + 0j + 0k) = 1,
            // the product shown; a unit q has no 1/1 in front
            const bool unit = canonical(q.squaredNorm() - 1).is_zero();
            const Formula scale = unit ? Formula()
                                       : sym("1/" + show(q.squaredNorm()).text + " ",
                                             "\\frac{1}{" + show(q.squaredNorm()).latex + "}");
            std::vector<MathLine> check{
                line(sym("q q^-1", "q q^{-1}"),
                     unit ? sym("q conj(q)", "q\\bar{q}") : sym("q conj(q)/|q|^2", "\\frac{1}{|q|^2}\\,q\\bar{q}")),
                cont(scale + paren(show(q)) + paren(show(c)))};
            if (!unit) check.push_back(cont(scale + paren(show_full(q * c))));
            check.push_back(cont(show(q * inv)));  // = 1, not 1 + 0i + 0j + 0k
            steps.push_back(make_step(prose("Check: ") + inline_math("q q⁻¹ = 1", "q\\,q^{-1} = 1"), check, (q * inv).to_value()));
            return single_answer(prose("Find the inverse ") + inline_math(sym("q^-1", "q^{-1}")) + prose(" of ") + q_is("q", q) +
                                   prose(", and check that ") + inline_math(sym("q q^-1 = 1", "q q^{-1} = 1")) + prose("."),
                               steps, inv.to_value());
        })
        ->misconceptions_from([](const ParamSet& ps, const std::string&) {
            const Quaternion q = ps.nonzero_quaternion("q");
            std::vector<Misconception> out;
            if (!canonical(q.squaredNorm() - 1).is_zero()) {
                out.push_back({Feedback::conjugate_not_inverse, q.conjugate().to_value(),
                               "That is the conjugate q̄; the inverse is q̄ divided by |q|²."});
                out.push_back({Feedback::modulus_squared, q.conjugate().scaled(1 / q.norm()).to_value(),
                               "Divide the conjugate by |q|², not by |q|."});
            }
            // q/|q|² is no sign slip in one component: the conjugate is missing altogether
            out.push_back({Feedback::incorrect, q.scaled(1 / q.squaredNorm()).to_value(),
                           "That is q/|q|²: the inverse divides the conjugate q̄ (the i, j and k parts negated) by |q|²."});
            return out;
        })
        ->leaves_room("6cm")
        ->drawn_with(kInverseDraws);
}

FunctionFamily* quaternion_sandwich() {
    return (new FunctionFamily("quaternion.sandwich", "p q p̄", {kP, kQ}, {{"", Kind::quaternion}}))
        ->draws(two)
        ->solves([](const ParamSet& ps) {
            const Quaternion p = ps.quaternion("p"), q = ps.quaternion("q"), pc = p.conjugate();
            std::vector<Step> steps;
            steps.push_back(make_step(prose("The conjugate of ") + inline_math(sym("p")), {line(sym("conj(p)", "\\bar{p}"), show(pc))}, pc.to_value()));
            const Quaternion pq = expand_product(sym("p q"), p, q, steps,
                                                 prose("First the product ") + inline_math("p q", "p\\,q") + prose(", term by term"));
            const Quaternion r = expand_product(sym("(p q) conj(p)", "(p q)\\bar{p}"), pq, pc, steps,
                                                prose("Then multiply ") + inline_math("p q", "p\\,q") + prose(" on the right by ") +
                                                    inline_math("p̄", "\\bar{p}"));
            return single_answer(prose("Find ") + inline_math(sym("p q conj(p)", "p\\,q\\,\\bar{p}")) + prose(", where ") +
                                   q_is("p", p) + prose(" and ") + q_is("q", q) + prose(", and ") +
                                   inline_math(sym("conj(p)", "\\bar{p}")) + prose(" is the conjugate of p."),
                               steps, r.to_value());
        })
        ->misconceptions_from([](const ParamSet& ps, const std::string&) {
            const Quaternion p = ps.quaternion("p"), q = ps.quaternion("q"), pc = p.conjugate();
            std::vector<Misconception> out;
            const Quaternion right = p * q * pc;
            if (pc * q * p != right)
                out.push_back({Feedback::order_reversed, (pc * q * p).to_value(), "This is p̄ q p; the exercise asks for p q p̄."});
            if (p * q * p != right)
                out.push_back({Feedback::incorrect, (p * q * p).to_value(), "The last factor is the conjugate p̄, not p."});
            return out;
        })
        ->leaves_room("6cm");
}

}  // namespace

void register_quaternion_families(std::vector<const Family*>& out) {
    for (FunctionFamily* f : {quaternion_add(), quaternion_sub(), quaternion_product(), quaternion_combine(),
                      quaternion_conjugate(), quaternion_inverse(), quaternion_modulus(), quaternion_sandwich(),
                      quaternion_normalise()})
        out.push_back(declared(f));
}

}  // namespace hamilton
