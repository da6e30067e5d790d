// The answer reader's syntax tree and parser (internal to algebra/reader.cpp).
#pragma once

#include "algebra/reader_lexer.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hamilton::reading {

enum class NodeKind : std::uint8_t {
    number,     ///< a literal: text[begin, end)
    integer,    ///< a small integer met as a superscript (²) or a root index: value
    unit,       ///< aux 1 = i, 2 = j, 3 = k
    pi, euler,
    add, sub, neg, mul, div,  ///< mul: aux 1 = implicit (juxtaposition)
    pow,        ///< a ^ b
    exp,        ///< e^a (aux 0) or exp(a) (aux 1)
    func,       ///< aux: Fn (never Fn::exp), argument a
    root,       ///< aux: index (2 = square root), radicand a
    angle,      ///< a degrees [+ b minutes [+ c seconds]], in radians
    tuple,      ///< entries a, a.next, …; count; aux: Bracket
};

/// Which units the subtree mentions (decides the kind of the answer by its form).
enum : std::uint8_t { kHasI = 1, kHasJK = 2 };

struct Node {
    NodeKind kind = NodeKind::number;
    std::uint8_t aux = 0;
    std::uint8_t units = 0;
    std::uint32_t column = 0;
    std::int32_t a = -1, b = -1, c = -1;
    std::int32_t next = -1;          ///< next entry of a tuple
    std::uint32_t begin = 0, end = 0;
    std::int32_t value = 0;          ///< integer nodes; tuple: entry count
};

struct Tree {
    std::vector<Node> nodes;
    std::int32_t root = -1;
    const Node& operator[](std::int32_t i) const { return nodes[std::size_t(i)]; }
};

/// Parses the tokens of `text` into `tree`. Throws ReadError.
void parse(std::string_view text, std::vector<Token>& tokens, const ReadLimits& limits, Tree& tree);

/// A top-level polar form found from the tree's shape alone — −?r·P or −?P with r free of
/// units, P = cis θ, e^(x) with x mentioning i but not j or k, or cos θ + i sin φ (either
/// order) — naming the nodes each reader evaluates (and checks: x = iθ, θ = φ) in its own way.
struct PolarShape {
    enum class Core { cis, exp, cos_sin };
    Core core = Core::cis;
    bool negative = false;
    std::int32_t modulus = -1;  ///< r, or -1 for r = 1
    std::int32_t angle = -1;    ///< θ (cis, cos_sin), or the exponent x (exp)
    std::int32_t sin_angle = -1;  ///< φ (cos_sin)
};
std::optional<PolarShape> polar_shape(const Tree& tree);

/// The arithmetic an answer leaves undone, as a phrase for the student ("a product of
/// non-real numbers is left to multiply out"), or empty: a product, quotient or power of
/// non-real values, arithmetic under a root (√(3²+4²)), like terms left in a sum
/// (2(2+i) − 4(1+i), 1/2 + 1/3). algebra/reader_form.cpp.
std::string undone_work(const Tree& tree);
/// Why an evaluated answer is not in simplest form (√8, 2/4, a root in a denominator,
/// a trig function squared), or empty.
std::string unsimplified(const Tree& tree, std::string_view text);

/// The echo of a parsed answer (docs/NOTATION.md, "The echo"), appended to `out`: explicit
/// plain syntax, and LaTeX. algebra/reader_echo.cpp; the same for every reader of the tree.
void echo_plain(const Tree& tree, std::string_view text, std::string& out);
void echo_latex(const Tree& tree, std::string_view text, std::string& out);

}  // namespace hamilton::reading
