// The teacher's expression language (CONTRACT.md, "Exercises a teacher writes"): text into a
// syntax tree of names, numbers, operations and function calls, every node at its column.
#pragma once

#include "common/error.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace hamilton::expression {

/// The contract's bounds on an expression: they keep a spec's exercise cheap to solve.
struct Bounds {
    static constexpr std::size_t max_bytes = 2048;
    static constexpr int max_depth = 32;
    static constexpr long max_exponent = 12;
    static constexpr std::size_t max_names = 16;
    static constexpr std::size_t max_nodes = 600;
};

/// An expression that cannot be used: what() is one sentence, column() 1-based in code points
/// of the expression's own text (the spec adds where the text starts in the file).
class ExpressionError : public Error {
public:
    ExpressionError(std::size_t column, const std::string& message) : Error(message, Status::usage), column_(column) {}
    std::size_t column() const { return column_; }

private:
    std::size_t column_;
};

enum class Op : std::uint8_t {
    number,   ///< text: the literal ("12", "0.5")
    unit,     ///< text: "i", "j" or "k"
    pi,
    name,     ///< text: a given name or an earlier part
    call,     ///< text: the function; args
    neg,      ///< args[0]
    add, sub, mul, div,  ///< args[0], args[1]; mul.implicit for a product written by juxtaposition
    pow,      ///< args[0] ^ exponent, or ^ args[1] (n, −n, (n − 1): a whole number once solved) when there are two
    degrees,  ///< args[0] degrees, in radians
    tuple,    ///< (a, b, c) or (w, x, y, z); args
    matrix,   ///< [[a, b, c], [d, e, f], [g, h, i]]: nine args, row by row
};

struct Node {
    Op op = Op::number;
    std::string text;
    std::vector<int> args;
    long exponent = 0;
    bool implicit = false;
    std::size_t column = 1;
};

struct Tree {
    std::vector<Node> nodes;
    int root = -1;
    const Node& operator[](int i) const { return nodes[std::size_t(i)]; }
};

/// The functions of the language, as the contract lists them.
const std::vector<std::string>& function_names();

/// Parses `text`; `is_name` says which identifiers are the exercise's names (given values and
/// earlier parts). An identifier that is no name, function or unit but splits into one-letter
/// names and units reads as their product ("qr" is q r when q and r are names). Throws
/// ExpressionError.
Tree parse(std::string_view text, const std::function<bool(std::string_view)>& is_name,
           const std::vector<std::string>& names_for_suggestions = {});

/// The expression written back: text in the language itself ("p q conj(p)"), LaTeX
/// ("p\,q\,\bar{p}"), and Unicode as the notes write it ("p q p̄"), for messages.
struct Written {
    std::string text, latex, notes;
};
Written write(const Tree& tree, int node);

/// The names the expression mentions, in order of first use.
std::vector<std::string> names_used(const Tree& tree);

}  // namespace hamilton::expression
