// Step-writing helpers and the random draws of nice parameters.
#include "families/family_kit.h"

#include "algebra/exact.h"
#include "algebra/exact_zero.h"
#include "common/error.h"
#include "families/figure_scene.h"

#include <ginac/ginac.h>

#include <algorithm>
#include <stdexcept>

namespace hamilton {

using namespace GiNaC;

Formula paren(const Formula& f) { return {"(" + f.text + ")", "\\left(" + f.latex + "\\right)"}; }

MathLine line(const Formula& lhs, const Formula& rhs) { return {lhs, rhs, "="}; }

MathLine cont(const Formula& rhs) { return {Formula(), rhs, "="}; }

Formula raw_sum(const std::vector<ex>& terms) {
    Formula out;
    for (const ex& t : terms) {
        const ex c = canonical(t);
        const bool negative = !c.is_zero() && approx(c) < 0;
        Formula mag = show(negative ? canonical(-c) : c);
        if (is_a<add>(c)) mag = paren(show(c));
        if (out.text.empty())
            out = (negative && !is_a<add>(c)) ? Formula::same("-") + mag : mag;
        else
            out += (negative && !is_a<add>(c) ? Formula::same(" - ") : Formula::same(" + ")) + mag;
    }
    if (out.text.empty()) out = Formula::same("0");
    return out;
}

std::vector<ex> squares_of(const std::vector<ex>& values) {
    std::vector<ex> out;
    for (const ex& v : values)
        if (!v.is_zero()) out.push_back(canonical(v * v));
    if (out.empty()) out.push_back(0);
    return out;
}

Value complex_value(const ex& re, const ex& im) { return Value::complex(canonical(re), canonical(im)); }

Value point_value(const Vec3& v) { return Value::point(canonical(v[0]), canonical(v[1]), canonical(v[2])); }

Formula show_complex(const ex& re, const ex& im) { return show(complex_value(re, im)); }

Formula show_point(const Vec3& v) { return show(point_value(v)); }

Solution single_answer(Formula statement, std::vector<Step> steps, Value answer) {
    Solution s;
    s.statement = std::move(statement);
    s.steps = std::move(steps);
    s.answers.push_back({"", std::move(answer)});
    return s;
}

Step make_step(const std::string& title, std::vector<MathLine> lines, std::optional<Value> result, Formula note) {
    return make_step(prose(title), std::move(lines), std::move(result), std::move(note));
}

Step make_step(Formula title, std::vector<MathLine> lines, std::optional<Value> result, Formula note) {
    Step s;
    s.title = std::move(title);
    s.lines = std::move(lines);
    s.result = std::move(result);
    s.note = std::move(note);
    return s;
}

std::vector<Accepted> negation_accepted(const Quaternion& q) {
    return {{(-q).to_value(), "Correct: −q describes the same rotation as q."}};
}

void add_rotation_mistake(std::vector<Misconception>& out, const Quaternion& right, Feedback code,
                          const Quaternion& wrong, const std::string& message) {
    if (wrong == right || wrong == -right) return;
    out.push_back({code, wrong.to_value(), message});
    out.push_back({code, (-wrong).to_value(), message});
}

std::string draw_complex(Rng& rng, long m) {
    // both parts nonzero: a real or purely imaginary number makes a dull exercise
    return show_complex(rng.nonzero(m), rng.nonzero(m)).text;
}

std::string draw_quaternion(Rng& rng, long m, NormBand band) {
    for (;;) {
        long c[4];
        int nonzero = 0;
        long n2 = 0;
        for (long& x : c) {
            x = rng.uniform(-m, m);
            nonzero += x != 0;
            n2 += x * x;
        }
        if (nonzero >= 2 && n2 >= band.lo && n2 <= band.hi) return show(Quaternion(c[0], c[1], c[2], c[3])).text;
    }
}

std::string draw_point(Rng& rng, long m) { return show_point(draw_point_vector(rng, m)).text; }

Vec3 draw_point_vector(Rng& rng, long m) {
    for (;;) {
        const Vec3 v{rng.uniform(-m, m), rng.uniform(-m, m), rng.uniform(-m, m)};
        int nonzero = 0;
        for (const auto& x : v) nonzero += !x.is_zero();
        if (nonzero >= 2) return v;
    }
}

std::string draw_axis(Rng& rng) { return show_point(draw_axis_vector(rng)).text; }

Vec3 draw_axis_vector(Rng& rng) {
    static const std::vector<std::vector<long>> axes = {
        {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1}, {1, 2, 2}, {0, 3, 4}, {2, 3, 6}, {1, 4, 8}, {0, 1, 1}, {1, 1, 0}};
    std::vector<long> a = rng.pick(axes);
    // a random order, then random signs
    for (std::size_t i = a.size() - 1; i > 0; --i) std::swap(a[i], a[static_cast<std::size_t>(rng.uniform(0, static_cast<long>(i)))]);
    for (auto& x : a)
        if (x != 0 && rng.coin()) x = -x;
    return {a[0], a[1], a[2]};
}

std::string draw_angle(Rng& rng) {
    static const std::vector<long> degrees = {30, 45, 60, 90, 120, 135, 150, 180, 210, 225, 240, 270, 300, 315, 330};
    return std::to_string(rng.pick(degrees)) + "deg";
}

std::string draw_rotation_angle(Rng& rng) {
    static const std::vector<long> degrees = {30, 60, 90, 120, 150, 180, 240, 270, 300};
    return std::to_string(rng.pick(degrees)) + "deg";
}

std::string angle_text(const ex& radians) {
    auto q = rational_multiple_of_pi(radians);
    if (!q) throw InternalError("angle_text(): not a rational multiple of pi");
    const numeric deg = *q * 180;
    std::ostringstream os;
    os << deg << "deg";
    return os.str();
}

}  // namespace hamilton

#include "families/param_set.h"

namespace hamilton {

namespace {

/// Equal up to spacing in either notation: "pi - atan(2)" and "pi - atan(2)" built two ways.
bool same_formula(const Formula& a, const Formula& b) {
    auto squeeze = [](std::string s) {
        s.erase(std::remove(s.begin(), s.end(), ' '), s.end());
        return s;
    };
    return squeeze(a.text) == squeeze(b.text) || squeeze(a.latex) == squeeze(b.latex);
}

/// A chain never ends "= X = X": a continuation that repeats the line above says nothing,
/// however the step built it (a value shown again after its own working).
void drop_repeated_lines(std::vector<Step>& steps) {
    for (Step& step : steps) {
        std::vector<MathLine> kept;
        for (MathLine& l : step.lines) {
            const bool continues = l.lhs.text.empty() && l.lhs.latex.empty() && l.relation == "=";
            if (continues && !kept.empty() && same_formula(kept.back().rhs, l.rhs)) continue;
            kept.push_back(std::move(l));
        }
        step.lines = std::move(kept);
    }
}

}  // namespace

bool negative(const ex& e) { return !canonical(e).is_zero() && approx(e) < 0; }

Formula turn_phrase(const ParamSet& p, const std::string& angle) {
    const ex theta = p.angle(angle);
    const bool clockwise = negative(theta);
    const ex size = clockwise ? canonical(-theta) : theta;
    const Formula shown = p.in_degrees(angle) ? degrees_formula(size) : show(size);
    return prose(" through ") + inline_math(shown) + prose(clockwise ? " clockwise" : " anticlockwise");
}

std::string count_word(long n) {
    static const char* const words[] = {"zero", "one", "two", "three", "four", "five", "six",
                                        "seven", "eight", "nine", "ten", "eleven", "twelve"};
    return n >= 0 && n <= 12 ? words[n] : std::to_string(n);
}

const Family* declared(const FunctionFamily* f) {
    if (!f->complete()) throw InternalError(std::string(f->name()) + " is declared without draws or solves");
    return f;
}

Solution FunctionFamily::solve(const Params& params) const {
    const CanonicalMemo memo;  // the steps show each value more than once
    const ParamSet ps(*this, params);
    try {
        Solution s = solve_(ps);
        s.family = std::string(name());
        s.params = ps.all();
        drop_repeated_lines(s.steps);
        // the parts as the family declares them to be written (defaults: the name)
        for (PartAnswer& a : s.answers)
            for (const PartInfo& p : parts()) {
                if (p.name != a.part) continue;
                a.degrees = p.degrees;
                if (a.part.empty()) continue;
                a.symbol_latex = p.symbol_latex.empty() ? "\\text{" + latex_escape(p.name) + "}" : p.symbol_latex;
                a.label_latex = p.label_latex.empty() ? latex_escape(p.name) : p.label_latex;
            }
        s.figure = figure_of(figure_, ps, s);
        return s;
    } catch (const DomainError& e) {
        // a degenerate value (division by zero, zero axis) names no single parameter
        throw ParamError(ps.all().empty() ? "" : ps.all().front().first, e.what());
    } catch (const std::domain_error& e) {
        // GiNaC's pole_error (a function evaluated at a pole): the same
        throw ParamError(ps.all().empty() ? "" : ps.all().front().first, e.what());
    }
}

std::vector<Misconception> FunctionFamily::misconceptions(const Params& params, const std::string& part) const {
    // For particular numbers a mistake can give the right answer (i² taken as +1 when
    // bd = 0); the grader consults misconceptions only after the answer was not accepted.
    // A part of the chain of steps has its own; a part that is also a plain part (the
    // triangle's A) keeps the family's unless the chain names others.
    if (const ChainStep* step = chain_.find(part); step && (step->misconceptions || step_only_part(*this, part))) {
        if (!step->misconceptions) return {};
        const CanonicalMemo memo;
        return step->misconceptions(ParamSet(*this, params));
    }
    if (!misconceptions_) return {};
    const CanonicalMemo memo;
    return misconceptions_(ParamSet(*this, params), part);
}

std::vector<Accepted> FunctionFamily::also_accepted(const Params& params, const std::string& part) const {
    if (const ChainStep* step = chain_.find(part); step && (step->accepted || step_only_part(*this, part))) {
        if (!step->accepted) return {};
        return step->accepted(ParamSet(*this, params));
    }
    if (!accepted_) return {};
    return accepted_(ParamSet(*this, params), part);
}

std::optional<std::string> FunctionFamily::accepts(const Params& params, const std::string& part, const Value& answer) const {
    if (!accepts_) return std::nullopt;
    const CanonicalMemo memo;
    return accepts_(ParamSet(*this, params), part, answer);
}

std::vector<PartInfo> FunctionFamily::parts_for(const Params& params) const {
    if (!parts_for_) return parts();
    return parts_for_(ParamSet(*this, params));
}

}  // namespace hamilton
