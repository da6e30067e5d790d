// An exercise family: its parameters, its random draws, its worked solution, its misconceptions.
#pragma once

#include "algebra/value.h"
#include "common/error.h"
#include "families/feedback.h"
#include "families/draw_rules.h"
#include "families/figure.h"
#include "families/solution.h"

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace hamilton {

class Rng;
struct StepChain;

/// What a parameter holds; decides how its text is read and checked.
enum class ParamType { complex, quaternion, point, axis, angle, scalar, arg_range, matrix };

struct ParamInfo {
    std::string name;
    ParamType type;
    std::string description;
    std::string default_text;  ///< non-empty for an optional parameter
};

struct PartInfo {
    std::string name;  ///< empty for a single-answer exercise
    Kind kind;
    /// How sheets write the part: its symbol in an answer line (A' = …) and its label in the
    /// statement ("the image A' of A"). Empty: the name itself, \text{name} and name.
    std::string symbol_latex = {};
    std::string label_latex = {};
    /// An angle asked in degrees: PartAnswer::degrees of every solution (shown in degrees,
    /// `"unit": "deg"` in the key, a bare number typed for it read in degrees).
    bool degrees = false;
};

/// An answer a typical mistake produces, with the contract's feedback code and a
/// one-sentence message for the student ("this is q·p; the exercise asks for p·q").
/// Kept as data so it can also feed multiple-choice distractors.
struct Misconception {
    Feedback code;
    Value value;
    std::string message;
};

/// A different answer that is also right (−q for a rotation quaternion), with a message.
struct Accepted {
    Value value;
    std::string message;
};

/// A parameter that cannot be used: names it ("angle") and says why.
class ParamError : public Error {
public:
    ParamError(std::string param, const std::string& reason)
        : Error(reason, Status::usage), param_(std::move(param)) {}
    const std::string& param() const { return param_; }

private:
    std::string param_;
};

class Family {
public:
    virtual ~Family() = default;
    virtual std::string_view name() const = 0;
    virtual std::string_view summary() const = 0;
    virtual std::vector<ParamInfo> params() const = 0;
    virtual std::vector<PartInfo> parts() const = 0;
    /// Random parameters from small integers, nice angles and axes whose
    /// normalisation stays exact; never degenerate (no zero divisor or zero to invert).
    virtual Params draw(Rng& rng) const = 0;
    /// The exact answer with every step. Params must name only known parameters;
    /// missing optional ones take their defaults. Throws ParamError.
    virtual Solution solve(const Params& params) const = 0;
    /// The answers typical mistakes give, most telling first. For particular numbers one
    /// may coincide with the right answer (i² taken as +1 when bd = 0): consult them only
    /// for an answer that was not accepted.
    virtual std::vector<Misconception> misconceptions(const Params& params, const std::string& part) const;
    virtual std::vector<Accepted> also_accepted(const Params& params, const std::string& part) const;
    /// For an answer right by a rule rather than equal to one value (any unit axis for the
    /// identity rotation, θ = 0): the message to show. Default: none. Consulted after also_accepted.
    virtual std::optional<std::string> accepts(const Params& params, const std::string& part, const Value& answer) const;
    /// The parts of this exercise: parts() unless they depend on the parameters (the n roots
    /// k0 … k{n−1} of complex.roots, whose parts() lists every part any n can have).
    virtual std::vector<PartInfo> parts_for(const Params& params) const { (void)params; return parts(); }

    /// Its chain of steps for `ask: steps` (families/steps.h): empty, the default, when it has none.
    virtual const StepChain& steps() const;
    /// What its draws keep to, as a sheet's `draw:` block would say it (families/draw_rules.h);
    /// a sheet may narrow them per exercise. Default: no rules.
    virtual DrawRules draw_rules() const { return {}; }

    /// What its diagram shows (Figure::Kind::none: no diagram, the default).
    virtual const Figure& figure() const;
    /// Writing room on the problem sheet for a hand calculation, as a TeX length (per part
    /// for an exercise with parts); default 3.5cm.
    virtual std::string_view answer_space() const { return "3.5cm"; }

    /// A family made from a teacher's definition (families/expression/) gives it here, as the
    /// JSON text the key carries so that a grader can make the same family again; the
    /// registry's families have none (empty).
    virtual std::string definition() const { return {}; }

    /// The kind of a part's answer (a part of parts() or of the chain of steps); throws
    /// std::out_of_range for an unknown part.
    Kind part_kind(const std::string& part) const;
};

/// True if the family declares a diagram (families/figure.h).
bool has_diagram(const Family& family);

/// Every family of CONTRACT.md, in the contract's order.
const std::vector<const Family*>& all_families();
/// The family of that name; nullptr if there is none.
const Family* find_family(std::string_view name);
/// The family a key names: the registry's by its name, or, with a definition, the one made
/// from it (Family::definition). Throws an Error (usage) for a definition that is no family.
const Family* find_family(std::string_view name, const std::string& definition);

}  // namespace hamilton
