// An exercise in steps (`ask: steps`): the chain of parts a family declares once, each part's
// value computed from the parts it depends on by the family's own solve steps.
#pragma once

#include "families/family.h"

#include <ginac/ex.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace hamilton {

class ParamSet;

/// Why a value cannot stand for a part, as an earlier answer that later parts build on:
/// `code` is the feedback the part itself gets for it when it is wrong (not-unit), or
/// nullopt when the value is only unusable for follow-through (q = ±1, no rotation at all).
struct Inadmissible {
    std::optional<Feedback> code;
    std::string message;
};

/// One part of the chain.
struct ChainStep {
    PartInfo part;                     ///< id, kind, and how sheets write it
    std::string symbol;                ///< how a message names it: "q⁻¹", "q r", "r′"
    std::vector<std::string> depends;  ///< the earlier parts its value is computed from, in order
    /// The part's value from the parameters and the values of `depends` (in that order, each
    /// of its part's kind), by the family's own solve steps, which it appends to `steps` (the
    /// working of this part alone); nullopt when these values give no value of the part's kind
    /// (q r q⁻¹ with a nonzero real part, a degenerate triangle).
    std::function<std::optional<Value>(const ParamSet&, const std::vector<Value>&, std::vector<Step>& steps)> value;
    /// Optional: why a value (of the part's kind) is not admissible; nullopt if it is.
    std::function<std::optional<Inadmissible>(const ParamSet&, const Value&)> admissible = nullptr;
    /// Optional: the answers typical mistakes give for this part, and other right answers.
    std::function<std::vector<Misconception>(const ParamSet&)> misconceptions = nullptr;
    std::function<std::vector<Accepted>(const ParamSet&)> accepted = nullptr;
};

/// The chain of an exercise in steps, in the order the parts are asked; empty when the
/// family has none (`ask: steps` is then refused).
struct StepChain {
    std::vector<ChainStep> steps;

    bool empty() const { return steps.empty(); }
    /// The step of that part id; nullptr if there is none.
    const ChainStep* find(const std::string& part) const;
};

/// The exercise asked in steps: the family's solution (statement and worked steps) with the
/// chain's parts as its answers, each computed from the key's earlier values by the chain.
/// Throws ParamError as Family::solve, std::logic_error for a family without a chain.
Solution solve_in_steps(const Family& family, const Params& params);

/// A part of the family's chain that is not one of its plain parts() (rotation.point's q, not
/// rotation.triangle's A): its value needs solve_in_steps, its misconceptions are the chain's.
bool step_only_part(const Family& family, const std::string& part);

/// The value of `part` computed from the given values of its `depends` (in order) by the
/// chain; nullopt when there is none (see ChainStep::value). Throws ParamError.
std::optional<Value> step_value(const Family& family, const Params& params, const std::string& part,
                                const std::vector<Value>& inputs);

/// One part worked out from given values of its `depends`: the value (nullopt as for
/// step_value) and the family's own steps that compute it, as the worked solution writes them.
struct StepWork {
    std::optional<Value> value;
    std::vector<Step> steps;  ///< empty when there is no value
};
/// The same computation as step_value, keeping its steps. Throws ParamError.
StepWork step_work(const Family& family, const Params& params, const std::string& part, const std::vector<Value>& inputs);

/// Why `value` is not admissible for `part`; nullopt when it is (or the part has no guard).
std::optional<Inadmissible> step_inadmissible(const Family& family, const Params& params, const std::string& part,
                                              const Value& value);

// --- guards shared by the families' chains -----------------------------------------

/// e = 0 exactly, or within 0.002 (an earlier answer typed with decimals).
bool nearly_zero(const GiNaC::ex& e);

/// A unit quaternion other than ±1 (q = ±1 rotates nothing: following through from it would
/// reward skipping the work). Decimals count as unit within 0.002 of |q|² = 1.
std::optional<Inadmissible> rotation_quaternion_guard(const Value& q, const std::string& name);

}  // namespace hamilton
