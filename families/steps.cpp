// The chain of steps: solving an exercise part by part, and the guards on earlier values.
#include "families/steps.h"

#include "algebra/exact.h"
#include "algebra/exact_zero.h"
#include "algebra/format.h"
#include "common/error.h"
#include "families/param_set.h"

#include <ginac/ginac.h>

#include <cmath>
#include <map>
#include <stdexcept>

namespace hamilton {

using namespace GiNaC;

const ChainStep* StepChain::find(const std::string& part) const {
    for (const ChainStep& s : steps)
        if (s.part.name == part) return &s;
    return nullptr;
}

namespace {

const StepChain& chain_of(const Family& family) {
    const StepChain& chain = family.steps();
    if (chain.empty()) throw LookupError(std::string(family.name()) + " cannot be asked in steps");
    return chain;
}

const ChainStep& step_of(const Family& family, const std::string& part) {
    const ChainStep* step = chain_of(family).find(part);
    if (!step) throw LookupError(std::string(family.name()) + " has no step \"" + part + "\"");
    return *step;
}

}  // namespace

Solution solve_in_steps(const Family& family, const Params& params) {
    const StepChain& chain = chain_of(family);
    Solution s = family.solve(params);  // checks the parameters; its steps are the worked solution
    const CanonicalMemo memo;
    const ParamSet ps(family, s.params);
    std::map<std::string, Value> known;
    std::vector<PartAnswer> answers;
    for (const ChainStep& step : chain.steps) {
        std::vector<Value> inputs;
        for (const std::string& d : step.depends) inputs.push_back(known.at(d));
        std::vector<Step> scratch;  // the worked solution is the family's own, whole
        const std::optional<Value> v = step.value(ps, inputs, scratch);
        if (!v) throw InternalError(std::string(family.name()) + ": step " + step.part.name + " has no value");
        known[step.part.name] = *v;
        PartAnswer a{step.part.name, *v};
        a.symbol_latex = step.part.symbol_latex.empty() ? "\\text{" + latex_escape(step.part.name) + "}" : step.part.symbol_latex;
        a.label_latex = step.part.label_latex.empty() ? latex_escape(step.part.name) : step.part.label_latex;
        a.depends = step.depends;
        answers.push_back(std::move(a));
    }
    s.answers = std::move(answers);
    s.in_steps = true;
    return s;
}

bool step_only_part(const Family& family, const std::string& part) {
    if (!family.steps().find(part)) return false;
    for (const PartInfo& p : family.parts())
        if (p.name == part) return false;
    return true;
}

std::optional<Value> step_value(const Family& family, const Params& params, const std::string& part,
                                const std::vector<Value>& inputs) {
    return step_work(family, params, part, inputs).value;
}

StepWork step_work(const Family& family, const Params& params, const std::string& part, const std::vector<Value>& inputs) {
    const ChainStep& step = step_of(family, part);
    if (inputs.size() != step.depends.size()) throw InternalError("step_work(): one value per dependency");
    const CanonicalMemo memo;
    StepWork w;
    try {
        w.value = step.value(ParamSet(family, params), inputs, w.steps);
    } catch (const DomainError&) {
        w.value = std::nullopt;  // an earlier value that cannot be used (a zero quaternion to invert)
    } catch (const std::domain_error&) {
        w.value = std::nullopt;  // GiNaC's pole_error: the same, met inside a function
    }
    if (!w.value) w.steps.clear();
    return w;
}

std::optional<Inadmissible> step_inadmissible(const Family& family, const Params& params, const std::string& part,
                                              const Value& value) {
    const ChainStep* step = family.steps().find(part);
    if (!step || !step->admissible) return std::nullopt;
    const CanonicalMemo memo;
    return step->admissible(ParamSet(family, params), value);
}

bool nearly_zero(const ex& e) {
    const ex c = canonical(e);
    if (is_zero_exactly(c) == Truth::yes) return true;
    const double d = approx(c);
    return std::isfinite(d) && std::fabs(d) <= 0.002;
}

std::optional<Inadmissible> rotation_quaternion_guard(const Value& q, const std::string& name) {
    if (q.kind != Kind::quaternion || q.components.size() != 4)
        return Inadmissible{std::nullopt, name + " is not a quaternion"};
    ex n2 = 0;
    for (const ex& c : q.components) n2 += c * c;
    if (!nearly_zero(n2 - 1))
        return Inadmissible{Feedback::not_unit, "This quaternion has |" + name + "|² = " + show(canonical(n2)).text +
                                                    ", not 1: a rotation quaternion is a unit quaternion (normalise the axis, "
                                                    "and use cos and sin of the same half angle)."};
    bool scalar = true;
    for (std::size_t i = 1; i < 4; ++i) scalar = scalar && is_zero_exactly(canonical(q.components[i])) == Truth::yes;
    if (scalar) return Inadmissible{std::nullopt, name + " = ±1 rotates nothing"};
    return std::nullopt;
}

}  // namespace hamilton
