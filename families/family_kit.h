// Building blocks shared by the family implementations: a data-driven base class,
// step-writing helpers and the random draws of "nice" parameters.
#pragma once

#include "algebra/format.h"
#include "algebra/quaternion.h"
#include "algebra/rotation.h"
#include "families/family.h"
#include "families/random.h"
#include "families/steps.h"

#include <ginac/ex.h>

#include <limits>
#include <string>
#include <vector>

namespace hamilton {

/// A family whose name, summary, parameters and parts are plain data.
class FamilyBase : public Family {
public:
    FamilyBase(std::string name, std::string summary, std::vector<ParamInfo> params, std::vector<PartInfo> parts)
        : name_(std::move(name)), summary_(std::move(summary)), params_(std::move(params)), parts_(std::move(parts)) {}
    std::string_view name() const override { return name_; }
    std::string_view summary() const override { return summary_; }
    std::vector<ParamInfo> params() const override { return params_; }
    std::vector<PartInfo> parts() const override { return parts_; }

private:
    std::string name_, summary_;
    std::vector<ParamInfo> params_;
    std::vector<PartInfo> parts_;
};

// --- step writing ---------------------------------------------------------

/// A symbol or name written differently in the two notations ("q^-1" / "q^{-1}").
inline Formula sym(const std::string& text, const std::string& latex) { return {text, latex}; }
inline Formula sym(const std::string& both) { return Formula::same(both); }
/// ( f ) with \left( \right) in LaTeX.
Formula paren(const Formula& f);
/// √f written out: sqrt(f) in text, \sqrt{f} in LaTeX.
inline Formula sqrt_of(const Formula& f) { return {"sqrt(" + f.text + ")", "\\sqrt{" + f.latex + "}"}; }
MathLine line(const Formula& lhs, const Formula& rhs);
/// A continuation line "= rhs" under the previous one.
MathLine cont(const Formula& rhs);
/// An unevaluated sum of signed terms, as written before adding up: "8 - 6", "2 + (-3)" is
/// never produced: a negative term is written with a minus sign.
Formula raw_sum(const std::vector<GiNaC::ex>& terms);
/// The squares of the nonzero values, for |q|² = … written as the notes do (zeros left out).
std::vector<GiNaC::ex> squares_of(const std::vector<GiNaC::ex>& values);
/// "a + bi" as typed in a statement.
Formula show_complex(const GiNaC::ex& re, const GiNaC::ex& im);
Formula show_point(const Vec3& v);
/// The solution of a single-answer exercise.
Solution single_answer(Formula statement, std::vector<Step> steps, Value answer);
/// A step with one chain of lines and a result; its title prose with inline math.
Step make_step(Formula title, std::vector<MathLine> lines, std::optional<Value> result = std::nullopt,
               Formula note = {});
/// The same, for a title of words only.
Step make_step(const std::string& title, std::vector<MathLine> lines, std::optional<Value> result = std::nullopt,
               Formula note = {});

// --- draws -------------------------------------------------------------------

/// A Gaussian integer off the axes, both parts nonzero in [-m, m], as text.
std::string draw_complex(Rng& rng, long m = 6);
/// A range of |q|² a draw keeps to, lo ≤ |q|² ≤ hi.
struct NormBand {
    long lo = 0;
    long hi = std::numeric_limits<long>::max();
};
/// Nonzero quaternion with integer components in [-m, m], at least two nonzero, |q|² in the band.
std::string draw_quaternion(Rng& rng, long m = 5, NormBand band = {});
std::string draw_point(Rng& rng, long m = 4);
/// The same draw as a vector.
Vec3 draw_point_vector(Rng& rng, long m = 4);
/// An axis whose normalisation stays exact: a coordinate axis, (1,1,1), (1,2,2), (2,3,6)…
/// with random signs and order.
std::string draw_axis(Rng& rng);
/// The same draw as a vector.
Vec3 draw_axis_vector(Rng& rng);
/// A nice angle in degrees: multiples of 30° and 45° up to 330°, as "120deg".
std::string draw_angle(Rng& rng);
/// A nice angle whose half angle is in the exact table as a multiple of π/12.
std::string draw_rotation_angle(Rng& rng);
/// The angle text of an exact angle (radians): "120deg".
std::string angle_text(const GiNaC::ex& radians);

/// True if e is a real number below 0: proven nonzero first, then its sign read from a double.
bool negative(const GiNaC::ex& e);

class ParamSet;
/// " through θ anticlockwise" with θ as the parameter was given (degrees or radians), and for a
/// negative angle " through |θ| clockwise": never "through −90° anticlockwise".
Formula turn_phrase(const ParamSet& p, const std::string& angle);

/// "two", "three" … "twelve" for a count a sentence states; digits beyond.
std::string count_word(long n);

/// −q accepted for the rotation quaternion q: the same rotation.
std::vector<Accepted> negation_accepted(const Quaternion& q);
/// A rotation's mistake and its negative (the same rotation), unless it is the right rotation.
void add_rotation_mistake(std::vector<Misconception>& out, const Quaternion& right, Feedback code,
                          const Quaternion& wrong, const std::string& message);

/// Value of a quaternion, a complex number and a point.
Value complex_value(const GiNaC::ex& re, const GiNaC::ex& im);
Value point_value(const Vec3& v);

}  // namespace hamilton

#include <functional>

namespace hamilton {

class ParamSet;

/// A family defined by functions over its checked parameters (see families_*.cpp), declared
/// in one place by named hooks, each returning the family so they chain, as GiNaC registers a
/// function (`REGISTER_FUNCTION(f, eval_func(…).latex_name(…))`):
///
///     (new FunctionFamily("complex.add", "z + w", {kZ, kW}, {{"", Kind::complex}}))
///         ->draws(…)->solves(…)->misconceptions_from(…)->pictured(Figure::binary("z + w"));
///
/// draws and solves are required (all_families() refuses a family without them); every other
/// hook is optional and has the default its comment gives.
class FunctionFamily : public FamilyBase {
public:
    using DrawFn = std::function<Params(Rng&)>;
    using SolveFn = std::function<Solution(const ParamSet&)>;
    using MisconceptionsFn = std::function<std::vector<Misconception>(const ParamSet&, const std::string&)>;
    using AcceptedFn = std::function<std::vector<Accepted>(const ParamSet&, const std::string&)>;
    using AcceptsFn = std::function<std::optional<std::string>(const ParamSet&, const std::string&, const Value&)>;
    using PartsFn = std::function<std::vector<PartInfo>(const ParamSet&)>;

    FunctionFamily(std::string name, std::string summary, std::vector<ParamInfo> params, std::vector<PartInfo> parts)
        : FamilyBase(std::move(name), std::move(summary), std::move(params), std::move(parts)) {}

    /// Random parameters (Family::draw).
    FunctionFamily* draws(DrawFn f) { return set(draw_, std::move(f)); }
    /// The exact answer with its steps (Family::solve).
    FunctionFamily* solves(SolveFn f) { return set(solve_, std::move(f)); }
    /// The answers typical mistakes give (Family::misconceptions); default none.
    FunctionFamily* misconceptions_from(MisconceptionsFn f) { return set(misconceptions_, std::move(f)); }
    /// Other right answers (Family::also_accepted, −q for q); default none.
    FunctionFamily* also_accepts(AcceptedFn f) { return set(accepted_, std::move(f)); }
    /// An answer right by a rule (Family::accepts, any axis of the identity); default none.
    FunctionFamily* accepts_by_rule(AcceptsFn f) { return set(accepts_, std::move(f)); }
    /// Parts that depend on the parameters (Family::parts_for); default parts().
    FunctionFamily* parts_from(PartsFn f) { return set(parts_for_, std::move(f)); }
    /// What its diagram shows (Family::figure); default no diagram.
    FunctionFamily* pictured(Figure f) { return set(figure_, std::move(f)); }
    /// The room for the working on a problem sheet (Family::answer_space); default 3.5cm.
    FunctionFamily* leaves_room(std::string tex_length) { return set(answer_space_, std::move(tex_length)); }
    /// Its chain of steps for `ask: steps` (families/steps.h); default none.
    FunctionFamily* in_steps(StepChain chain) { return set(chain_, std::move(chain)); }
    /// What its draws keep to, the `draw:` defaults (families/draw_rules.h); default no rules.
    FunctionFamily* drawn_with(DrawRules rules) { return set(rules_, std::move(rules)); }

    /// True once draws and solves are declared.
    bool complete() const { return draw_ && solve_; }

    const Figure& figure() const override { return figure_; }
    std::string_view answer_space() const override { return answer_space_; }
    Params draw(Rng& rng) const override { return draw_(rng); }
    Solution solve(const Params& params) const override;
    std::vector<Misconception> misconceptions(const Params& params, const std::string& part) const override;
    std::vector<Accepted> also_accepted(const Params& params, const std::string& part) const override;
    std::optional<std::string> accepts(const Params& params, const std::string& part, const Value& answer) const override;
    std::vector<PartInfo> parts_for(const Params& params) const override;
    const StepChain& steps() const override { return chain_; }
    DrawRules draw_rules() const override { return rules_; }

private:
    template <class T, class U>
    FunctionFamily* set(T& slot, U&& value) {
        slot = std::forward<U>(value);
        return this;
    }

    DrawFn draw_;
    SolveFn solve_;
    MisconceptionsFn misconceptions_;
    AcceptedFn accepted_;
    AcceptsFn accepts_;
    PartsFn parts_for_;
    Figure figure_;
    std::string answer_space_ = "3.5cm";
    DrawRules rules_;
    StepChain chain_;
};

/// f, checked to be complete: a family declared without draws or solves is an InternalError
/// when the registry is first built, never a crash when a sheet first asks for it.
const Family* declared(const FunctionFamily* f);

}  // namespace hamilton
