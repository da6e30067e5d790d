// An exercise a teacher writes as expressions (CONTRACT.md, "Exercises a teacher writes"):
// its given names, fixed or drawn, and its answer or named parts, made into a Family that the
// rest of the project uses as any other (draws, solve, steps, misconceptions, the chain of
// parts for follow-through, a diagram where the answer is a rotation).
#pragma once

#include "algebra/value.h"
#include "common/error.h"
#include "families/family.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace hamilton::expression {

/// A given name: a fixed value, or how it is drawn.
struct Given {
    enum class Draw { fixed, quaternion, complex, integer, angle, axis, point };
    std::string name;
    Draw draw = Draw::fixed;
    std::string value;                  ///< fixed: the value as the teacher wrote it
    long from = -4, to = 4;             ///< the range of components (quaternion, complex, point) or of the integer
    std::optional<bool> on_axis;        ///< complex: false = neither part zero
    std::vector<std::string> angles;    ///< angle: the angles to draw from ("30deg"); empty: the usual nice angles
};

/// A named part (or, with an empty id, the single answer of `ask`) and its expression.
struct PartSpec {
    std::string id;
    std::string expression;
};

struct Definition {
    std::vector<Given> given;
    std::vector<PartSpec> parts;
    std::string statement;  ///< LaTeX with {{name}}; empty: written from the expression

    /// The definition as canonical JSON text: the key carries it, and it names the family.
    std::string to_json() const;
    /// The inverse; throws DefinitionError (field "definition") for text that is not one.
    static Definition from_json(const std::string& text);
};

/// One expression asked, with these fixed values (`solve --expr "p q conj(p)" p=… q=…`).
Definition single_ask(const std::string& expression, const Params& values);

/// A definition that cannot be used: `field` names the entry ("given.q", "parts.qinv", "ask",
/// "statement"), `column` the 1-based column in its expression text (0: none).
class DefinitionError : public Error {
public:
    DefinitionError(std::string field, std::size_t column, const std::string& message)
        : Error(message, Status::usage), field_(std::move(field)), column_(column) {}
    const std::string& field() const { return field_; }
    std::size_t column() const { return column_; }

private:
    std::string field_;
    std::size_t column_;
};

/// The family of a definition, checked (names, kinds, bounds, a first draw), made once per
/// definition and kept for the life of the program. Throws DefinitionError.
const Family& expression_family(const Definition& definition);

/// The given names that no expression and not the statement uses, in order: a sheet refuses
/// them as a mistake (a solve --expr does not mind). The definition must make a family.
std::vector<std::string> unused_given(const Definition& definition);

/// The family named by `name` whose definition the key carries. Throws DefinitionError.
const Family& expression_family(const std::string& definition_json);

/// "expression": the start of every such family's name.
inline constexpr const char* kExpressionFamily = "expression";

}  // namespace hamilton::expression
