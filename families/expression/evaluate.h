// A teacher's expression worked out: its kinds checked before any value is known, its exact
// value with the steps a lecturer writes (innermost operation first), and the single changes a
// student typically makes to it (CONTRACT.md, "Misconceptions by mutation").
#pragma once

#include "algebra/value.h"
#include "families/feedback.h"
#include "families/expression/syntax.h"
#include "families/solution.h"

#include <map>
#include <string>
#include <vector>

namespace hamilton::expression {

using Kinds = std::map<std::string, Kind>;
using Values = std::map<std::string, Value>;

/// The kind of the expression's value (polar for polar(z), which only the whole expression
/// may be). Throws ExpressionError at the node that takes a kind it cannot: "rotate takes
/// (point, quaternion) or (point, axis, angle), not (complex, quaternion)".
Kind check_kinds(const Tree& tree, const Kinds& kinds);

/// One change to one node of the expression.
enum class Change : std::uint8_t {
    swap_factors,     ///< a b → b a
    reverse_product,  ///< a b c → c b a
    inv_as_conj,      ///< inv(q) → conj(q)
    abs_squared,      ///< abs(x) → abs(x)²; normalise(x) → x/|x|²
    full_angle,       ///< rotor(u, t) with t not halved
    negated_angle,    ///< rotor(u, t) → rotor(u, −t)
    raw_axis,         ///< rotor(u, t) with u not normalised
    inverse_rotate,   ///< rotate(r, q) → q⁻¹ r q
    drop_conj,        ///< conj(x) → x
};

struct Mutation {
    int node = -1;
    Change change = Change::swap_factors;
    Feedback code = Feedback::incorrect;
    std::string message;  ///< "You computed q̄ p; the exercise asks for p q̄."
};

/// Every single change the contract lists that applies to a node of the tree, outermost first.
std::vector<Mutation> mutations(const Tree& tree, const Kinds& kinds);

/// The exact value of the tree for these values of its names, under `mutation` when given.
/// Appends the worked steps to `steps` when it is not null; a subexpression met again is
/// not worked again. Throws DomainError (a zero divisor, a zero axis), ParamError (a slerp
/// that cannot stay exact) and ExpressionError (an exponent past the bounds).
/// `worked`: the subexpressions worked out before (by their text) in the same solution, which
/// the parts of one exercise share so that q⁻¹ found in one part is not found again in the next.
using Worked = std::map<std::string, Value>;
Value evaluate(const Tree& tree, const Values& values, std::vector<Step>* steps = nullptr,
               const Mutation* mutation = nullptr, Worked* worked = nullptr);

/// True if two values are equal exactly (components canonical, compared structurally).
bool same_value(const Value& a, const Value& b);

}  // namespace hamilton::expression
