// The answer reader's recursive-descent parser: tokens into a syntax tree.
//
// Each rule is written in EBNF above its function. Precedence, loosest first:
//   + -   (left to right)
//   * / and implicit products (juxtaposition), all equal, left to right: 1/2i = (1/2)·i
//   unary + -   (-i^2 = -(i^2))
//   ^ and superscripts, right to left: 2^3^2 = 2^(3^2)
//   postfix angle marks: 45°, 22°30′, 45deg
// Recursion is bounded by ReadLimits::max_depth (every bracket, function, root, fraction
// and exponent is one level); sign runs and product chains are loops, not recursion.
#include "algebra/reader_syntax.h"

#include <string>

namespace hamilton::reading {
namespace {

const char* bracket_open(std::uint8_t b) {
    switch (Bracket(b)) {
    case Bracket::paren: return "(";
    case Bracket::square: return "[";
    case Bracket::brace: return "{";
    }
    return "(";
}
const char* bracket_close(std::uint8_t b) {
    switch (Bracket(b)) {
    case Bracket::paren: return ")";
    case Bracket::square: return "]";
    case Bracket::brace: return "}";
    }
    return ")";
}

bool starts_factor(Tok k) {
    switch (k) {
    case Tok::number: case Tok::unit: case Tok::pi: case Tok::euler: case Tok::open:
    case Tok::function: case Tok::sqrt_sign: case Tok::root_sign: case Tok::frac:
    case Tok::vulgar: case Tok::angle_sign:
        return true;
    default:
        return false;
    }
}

class Parser {
public:
    Parser(std::string_view text, std::vector<Token>& tokens, const ReadLimits& limits, Tree& tree)
        : s_(text), toks_(tokens), limits_(limits), tree_(tree) {}

    // answer = expression EOF ;
    void run() {
        tree_.nodes.clear();
        tree_.nodes.reserve(64);
        if (peek().kind == Tok::end)
            fail(peek(), "the answer is empty; expected a number, a bracket or a unit (i, j, k)");
        tree_.root = expression();
        const Token& t = peek();
        if (t.kind == Tok::end) return;
        switch (t.kind) {
        case Tok::close:
            fail(t, "found " + describe(t, s_) + " with no bracket before it to close; expected an operator or the end of the answer");
        case Tok::comma:
            fail(t, "found ',' outside brackets; expected brackets around a list, as in (3, 1, 2), and a point in decimals, as in 1.5");
        case Tok::minute: case Tok::second:
            fail(t, "found " + describe(t, s_) + " without degrees before it; expected minutes after degrees, as in 22°30′");
        default:
            fail(t, "found " + describe(t, s_) + "; expected an operator or the end of the answer");
        }
    }

private:
    std::string_view s_;
    std::vector<Token>& toks_;
    const ReadLimits& limits_;
    Tree& tree_;
    std::size_t pos_ = 0;
    int depth_ = 0;

    struct DepthGuard {
        Parser& p;
        DepthGuard(Parser& parser, const Token& at) : p(parser) {
            if (++p.depth_ > p.limits_.max_depth)
                p.fail(at, "found brackets, functions or powers nested more than " +
                               std::to_string(p.limits_.max_depth) + " deep; expected at most " +
                               std::to_string(p.limits_.max_depth) + " levels");
        }
        ~DepthGuard() { --p.depth_; }
    };

    [[noreturn]] void fail(const Token& t, const std::string& message) const {
        throw ReadError(t.column, message);
    }

    const Token& peek(std::size_t k = 0) const {
        const std::size_t i = pos_ + k;
        return i < toks_.size() ? toks_[i] : toks_.back();
    }
    const Token& take() {
        const Token& t = toks_[pos_];
        if (pos_ + 1 < toks_.size()) ++pos_;
        return t;
    }
    const Token* previous() const { return pos_ > 0 ? &toks_[pos_ - 1] : nullptr; }

    std::int32_t make(NodeKind kind, std::uint32_t column, std::int32_t a = -1, std::int32_t b = -1,
                      std::uint8_t aux = 0) {
        if (tree_.nodes.size() >= limits_.max_nodes)
            throw ReadError(column, "the answer has more than " + std::to_string(limits_.max_nodes) +
                                        " parts (numbers, operators, functions); expected a shorter answer");
        Node n;
        n.kind = kind;
        n.column = column;
        n.a = a;
        n.b = b;
        n.aux = aux;
        if (a >= 0) n.units |= tree_.nodes[std::size_t(a)].units;
        if (b >= 0) n.units |= tree_.nodes[std::size_t(b)].units;
        tree_.nodes.push_back(n);
        return std::int32_t(tree_.nodes.size() - 1);
    }
    Node& node(std::int32_t i) { return tree_.nodes[std::size_t(i)]; }

    [[noreturn]] void operand_expected() const {
        const Token& t = peek();
        const Token* prev = previous();
        std::string msg = "expected a number, a bracket or a unit (i, j, k)";
        if (prev) msg += " after " + describe(*prev, s_);
        if (t.kind == Tok::end)
            msg = "found the end of the answer; " + msg;
        else
            msg = msg + ", found " + describe(t, s_);
        fail(t, msg);
    }

    [[noreturn]] void number_after_factor(const Token& t) const {
        const Token* prev = previous();
        if (prev && prev->kind == Tok::number)
            fail(t, "found two numbers side by side, " + describe(*prev, s_).substr(11) + " and " +
                        describe(t, s_).substr(11) + "; expected an operator such as '*' between them");
        fail(t, "found " + describe(t, s_) + " right after " + (prev ? describe(*prev, s_) : std::string("a factor")) +
                    "; expected an operator such as '*' before it (a number multiplies implicitly only in front, as in 2i)");
    }

    // expression = term { ( "+" | "-" ) term } ;
    std::int32_t expression() {
        std::int32_t left = term(false);
        while (peek().kind == Tok::plus || peek().kind == Tok::minus) {
            const Token& op = take();
            const std::int32_t right = term(false);
            left = make(op.kind == Tok::plus ? NodeKind::add : NodeKind::sub, op.column, left, right);
        }
        return left;
    }

    // term     = signed { ( "*" | "/" ) signed | factor } ;
    // argument = signed { ( "*" | "/" ) signed | factor } ;   (a function's argument without
    //            brackets: stops before + - , a closing bracket, a function name and i, j, k)
    // A factor that follows with no operator is an implicit product, unless it starts with a
    // number: "2 3" and "(1+i)2" are errors, "2i", "2(1+i)", "(1+i)(1-i)" are products.
    std::int32_t term(bool argument) {
        std::int32_t left = signed_factor();
        std::int32_t last = left;  // the latest factor
        for (;;) {
            const Token& t = peek();
            // sin 36° (i+j): a bare argument ends at its degree sign
            if (argument && ends_in_degrees(last)) break;
            if (t.kind == Tok::vulgar && previous() && previous()->kind == Tok::number)
                fail(t, "found " + describe(t, s_) + " right after a number; expected a sum or a single fraction, as in 3 + 1/2 or 7/2");
            if (t.kind == Tok::times || t.kind == Tok::divide) {
                if (argument && t.kind == Tok::times &&
                    (peek(1).kind == Tok::unit || peek(1).kind == Tok::function))
                    break;
                take();
                const std::int32_t right = signed_factor();
                left = make(t.kind == Tok::times ? NodeKind::mul : NodeKind::div, t.column, left, right);
                last = right;
            } else if (starts_factor(t.kind)) {
                if (argument && (t.kind == Tok::unit || t.kind == Tok::function)) break;
                // i 90°, e^(i45°): an angle in degrees may follow the unit i
                const Token* prev = previous();
                const bool angle_after_i = prev && prev->kind == Tok::unit && prev->aux == 1 &&
                                           peek(1).kind == Tok::degree;
                if (t.kind == Tok::number && !angle_after_i) number_after_factor(t);
                const std::uint32_t column = t.column;
                const std::int32_t right = factor();
                left = make(NodeKind::mul, column, left, right, 1);
                last = right;
            } else {
                break;
            }
        }
        return left;
    }

    /// Is node id an angle in degrees (36°, −36°, 22°30′)?
    bool ends_in_degrees(std::int32_t id) const {
        while (tree_[id].kind == NodeKind::neg) id = tree_[id].a;
        return tree_[id].kind == NodeKind::angle;
    }

    // signed = { "+" | "-" } factor ;
    std::int32_t signed_factor() {
        bool negative = false;
        std::uint32_t column = 0;
        while (peek().kind == Tok::plus || peek().kind == Tok::minus) {
            const Token& t = take();
            if (column == 0) column = t.column;
            if (t.kind == Tok::minus) negative = !negative;
        }
        if (!starts_factor(peek().kind)) operand_expected();
        const std::int32_t f = factor();
        return negative ? make(NodeKind::neg, column, f) : f;
    }

    // factor   = postfix [ "^" exponent | superscript ] ;
    // exponent = signed ;             (so 2^3^2 = 2^(3^2) and 2^-1 is read)
    // e^x is the exponential function of x.
    std::int32_t factor() {
        const std::int32_t base = postfix();
        if (peek().kind == Tok::caret) {
            const Token& op = take();
            DepthGuard guard(*this, op);
            const std::int32_t e = signed_factor();
            if (node(base).kind == NodeKind::euler) return make(NodeKind::exp, node(base).column, e);
            return make(NodeKind::pow, op.column, base, e);
        }
        if (peek().kind == Tok::superscript) {
            const Token& t = take();
            const std::int32_t e = make(NodeKind::integer, t.column);
            node(e).value = t.value;
            if (node(base).kind == NodeKind::euler) return make(NodeKind::exp, node(base).column, e);
            return make(NodeKind::pow, t.column, base, e);
        }
        return base;
    }

    // postfix = primary [ degree [ number minute [ number second ] ] | radian ] ;
    std::int32_t postfix() {
        std::int32_t p = primary();
        if (peek().kind == Tok::degree) {
            take();
            const std::int32_t angle = make(NodeKind::angle, node(p).column, p);
            if (peek().kind == Tok::number && peek(1).kind == Tok::minute) {
                const std::int32_t m = number_node(take());
                take();
                node(angle).b = m;
                if (peek().kind == Tok::number && peek(1).kind == Tok::second) {
                    const std::int32_t sec = number_node(take());
                    take();
                    node(angle).c = sec;
                }
            }
            p = angle;
        } else if (peek().kind == Tok::radian) {
            take();
        }
        if (peek().kind == Tok::minute || peek().kind == Tok::second)
            fail(peek(), "found " + describe(peek(), s_) +
                             " without degrees before it; expected minutes after degrees, as in 22°30′");
        return p;
    }

    std::int32_t number_node(const Token& t) {
        const std::int32_t n = make(NodeKind::number, t.column);
        node(n).begin = t.begin;
        node(n).end = t.end;
        return n;
    }

    // primary = number | unit | "pi" | "e" | group | function | root | fraction ;
    std::int32_t primary() {
        const Token& t = peek();
        switch (t.kind) {
        case Tok::number:
            take();
            return number_node(t);
        case Tok::unit: {
            take();
            const std::int32_t n = make(NodeKind::unit, t.column, -1, -1, t.aux);
            node(n).units = t.aux == 1 ? kHasI : kHasJK;
            return n;
        }
        case Tok::pi: take(); return make(NodeKind::pi, t.column);
        case Tok::euler: take(); return make(NodeKind::euler, t.column);
        case Tok::open: return group(true, nullptr);
        case Tok::function: return function();
        case Tok::sqrt_sign: case Tok::root_sign: return root();
        case Tok::frac: return fraction();
        case Tok::vulgar: {
            take();
            const std::int32_t num = make(NodeKind::integer, t.column), den = make(NodeKind::integer, t.column);
            node(num).value = t.aux;
            node(den).value = t.value;
            return make(NodeKind::div, t.column, num, den);
        }
        case Tok::angle_sign: {
            // r∠θ = r cis θ: the angle is one signed factor (5∠−53.13°, 2∠(π/4))
            take();
            DepthGuard guard(*this, t);
            const std::int32_t theta = signed_factor();
            const std::int32_t call = make(NodeKind::func, t.column, theta, -1, std::uint8_t(Fn::cis));
            node(call).units |= kHasI;
            return call;
        }
        default: operand_expected();
        }
    }

    // group = open expression { "," expression } close ;   (the same kind of bracket)
    // One entry is grouping; two or more are a tuple (a list of components).
    std::int32_t group(bool allow_tuple, const Token* owner) {
        const Token open = take();
        DepthGuard guard(*this, open);
        const std::int32_t first = expression();
        std::int32_t last = first;
        std::int32_t count = 1;
        while (peek().kind == Tok::comma) {
            take();
            const std::int32_t e = expression();
            node(last).next = e;
            last = e;
            ++count;
        }
        const Token& close = peek();
        if (close.kind != Tok::close || close.aux != open.aux) {
            std::string msg = std::string("expected '") + bracket_close(open.aux) + "' to close the '" +
                              bracket_open(open.aux) + "' at column " + std::to_string(open.column) +
                              ", found " + describe(close, s_);
            if (close.kind != Tok::close && close.kind != Tok::end && close.kind != Tok::comma)
                msg = "found " + describe(close, s_) + "; expected an operator, or '" +
                      bracket_close(open.aux) + "' to close the '" + bracket_open(open.aux) +
                      "' at column " + std::to_string(open.column);
            fail(close, msg);
        }
        take();
        if (count == 1) return first;
        if (!allow_tuple)
            fail(open, "found a list of " + std::to_string(count) + " entries after " +
                           (owner ? describe(*owner, s_) : std::string("a function")) +
                           "; expected one argument");
        const std::int32_t t = make(NodeKind::tuple, open.column, first, -1, open.aux);
        node(t).value = count;
        std::uint8_t units = count == 2 ? kHasI : kHasJK;
        for (std::int32_t e = first; e >= 0; e = node(e).next) units |= node(e).units;
        node(t).units = units;
        return t;
    }

    static bool is_integer_literal(const Node& n, std::string_view s, std::int32_t want) {
        if (n.kind == NodeKind::integer) return n.value == want;
        if (n.kind != NodeKind::number) return false;
        return s.substr(n.begin, n.end - n.begin) == std::to_string(want);
    }

    // function = name [ "^" exponent | superscript ] ( group | argument ) ;
    // name     = "cos" | "sin" | "tan" | "atan" | "arctan" | "cis" | "exp" | \cos … ;
    // cos^2 x = (cos x)^2; tan^-1 x = atan x.
    std::int32_t function() {
        const Token f = take();
        DepthGuard guard(*this, f);
        Fn fn = Fn(f.aux);
        std::int32_t power = -1;
        if (peek().kind == Tok::caret) {
            const Token& op = take();
            DepthGuard inner(*this, op);
            power = signed_factor();
        } else if (peek().kind == Tok::superscript) {
            const Token& t = take();
            power = make(NodeKind::integer, t.column);
            node(power).value = t.value;
        }
        if (power >= 0) {
            const Node& p = node(power);
            const bool minus_one = (p.kind == NodeKind::integer && p.value == -1) ||
                                   (p.kind == NodeKind::neg && is_integer_literal(node(p.a), s_, 1));
            if (minus_one) {
                if (fn != Fn::tan)
                    fail(f, std::string("found ") + fn_name(fn) + "^-1, an inverse function, which is not read; expected a power of " +
                                fn_name(fn) + " such as " + fn_name(fn) + "^2, or atan");
                fn = Fn::atan;
                power = -1;
            }
        }
        std::int32_t arg;
        if (peek().kind == Tok::open) {
            arg = group(false, &f);
        } else if (starts_factor(peek().kind) || peek().kind == Tok::plus || peek().kind == Tok::minus) {
            arg = term(true);
        } else {
            fail(peek(), "found " + describe(peek(), s_) + "; expected the argument of " + fn_name(fn) +
                             " after " + describe(f, s_) + ", as in " + fn_name(fn) + "(pi/3)");
        }
        std::int32_t call;
        if (fn == Fn::exp) {
            call = make(NodeKind::exp, f.column, arg, -1, 1);
        } else {
            call = make(NodeKind::func, f.column, arg, -1, std::uint8_t(fn));
            if (fn == Fn::cis) node(call).units |= kHasI;
        }
        if (power >= 0) call = make(NodeKind::pow, f.column, call, power);
        return call;
    }

    // root = ( "√" | "sqrt" ) ( group | postfix )
    //      | "\sqrt" [ "[" integer "]" ] latex-arg
    //      | ( "∛" | "∜" ) ( group | postfix ) ;
    std::int32_t root() {
        const Token r = take();
        DepthGuard guard(*this, r);
        int index = r.kind == Tok::root_sign ? r.aux : 2;
        if (r.latex && peek().kind == Tok::open && peek().aux == std::uint8_t(Bracket::square)) {
            take();
            const Token& n = peek();
            if (n.kind != Tok::number)
                fail(n, "found " + describe(n, s_) + "; expected the index of the root, as in \\sqrt[3]{8}");
            const std::string_view digits = s_.substr(n.begin, n.end - n.begin);
            int v = 0;
            for (char c : digits) {
                if (c < '0' || c > '9')
                    fail(n, "found " + describe(n, s_) + "; expected a whole number as the index of the root");
                v = v * 10 + (c - '0');
                if (v > 1000000) break;
            }
            if (v < 2 || v > limits_.max_root_index)
                fail(n, "found the root index " + std::string(digits) + "; expected an index from 2 to " +
                            std::to_string(limits_.max_root_index));
            index = v;
            take();
            if (peek().kind != Tok::close || peek().aux != std::uint8_t(Bracket::square))
                fail(peek(), "found " + describe(peek(), s_) + "; expected ']' after the index of the root");
            take();
        }
        bool negative = false;
        std::uint32_t sign_column = 0;
        if (peek().kind == Tok::minus) {
            if (index % 2 == 0 && index != 2)
                fail(peek(), "found '-' right after " + describe(r, s_) +
                                 "; expected a number or a bracket (an even root of a negative number is not real)");
            sign_column = take().column;  // ∛-8 = -2
            negative = true;
        }
        std::int32_t arg;
        if (peek().kind == Tok::open)
            arg = group(false, &r);
        else if (!starts_factor(peek().kind))
            fail(peek(), "found " + describe(peek(), s_) + "; expected a number or a bracket after " + describe(r, s_));
        else if (r.latex)
            arg = latex_arg();
        else
            arg = postfix();
        if (negative) arg = make(NodeKind::neg, sign_column, arg);
        const std::int32_t root = make(NodeKind::root, r.column, arg, -1, std::uint8_t(index));
        // √−1, √(−4): the square root of a written negative is imaginary (i, 2i); the kind
        // of the answer is decided by its form, so the node says it mentions i
        if (index == 2 && node(arg).kind == NodeKind::neg && !node(arg).units) node(root).units |= kHasI;
        return root;
    }

    // latex-arg = "{" expression "}" | digit | primary ;    (\frac12 = 1/2, \sqrt2)
    std::int32_t latex_arg() {
        Token& t = toks_[pos_];
        if (t.kind == Tok::open) return group(false, nullptr);
        if (t.kind == Tok::number && t.end - t.begin > 1 && s_[t.begin] >= '0' && s_[t.begin] <= '9') {
            const std::int32_t n = make(NodeKind::number, t.column);
            node(n).begin = t.begin;
            node(n).end = t.begin + 1;
            t.begin += 1;
            t.column += 1;
            return n;
        }
        if (!starts_factor(t.kind)) operand_expected();
        return primary();
    }

    // fraction = "\frac" latex-arg latex-arg ;
    std::int32_t fraction() {
        const Token f = take();
        DepthGuard guard(*this, f);
        if (!starts_factor(peek().kind))
            fail(peek(), "found " + describe(peek(), s_) + "; expected the numerator of " + describe(f, s_) +
                             " in braces, as in \\frac{1}{2}");
        const std::int32_t num = latex_arg();
        if (!starts_factor(peek().kind))
            fail(peek(), "found " + describe(peek(), s_) + "; expected the denominator of " + describe(f, s_) +
                             " in braces, as in \\frac{1}{2}");
        const std::int32_t den = latex_arg();
        return make(NodeKind::div, f.column, num, den, 1);
    }
};

}  // namespace

void parse(std::string_view text, std::vector<Token>& tokens, const ReadLimits& limits, Tree& tree) {
    Parser(text, tokens, limits, tree).run();
}

std::optional<PolarShape> polar_shape(const Tree& tree) {
    const auto is_fn = [&](std::int32_t id, Fn fn) { return tree[id].kind == NodeKind::func && Fn(tree[id].aux) == fn; };
    const auto is_i = [&](std::int32_t id) { return tree[id].kind == NodeKind::unit && tree[id].aux == 1; };
    PolarShape shape;
    std::int32_t id = tree.root;
    if (tree[id].kind == NodeKind::neg) {
        shape.negative = true;
        id = tree[id].a;
    }
    std::int32_t core = id;
    if (tree[id].kind == NodeKind::mul) {
        shape.modulus = tree[id].a;
        core = tree[id].b;
        if (tree[shape.modulus].units) return std::nullopt;
    }
    const Node& n = tree[core];
    if (is_fn(core, Fn::cis)) {
        shape.core = PolarShape::Core::cis;
        shape.angle = n.a;
        return shape;
    }
    if (n.kind == NodeKind::exp) {
        const Node& x = tree[n.a];
        if (!(x.units & kHasI) || (x.units & kHasJK)) return std::nullopt;
        shape.core = PolarShape::Core::exp;
        shape.angle = n.a;
        return shape;
    }
    if (n.kind != NodeKind::add) return std::nullopt;
    std::int32_t cos_node = -1, sin_term = -1;
    if (is_fn(n.a, Fn::cos)) { cos_node = n.a; sin_term = n.b; }
    else if (is_fn(n.b, Fn::cos)) { cos_node = n.b; sin_term = n.a; }
    else return std::nullopt;
    const Node& st = tree[sin_term];
    if (st.kind != NodeKind::mul) return std::nullopt;
    std::int32_t sin_node = -1;
    if (is_i(st.a) && is_fn(st.b, Fn::sin)) sin_node = st.b;
    else if (is_i(st.b) && is_fn(st.a, Fn::sin)) sin_node = st.a;
    else return std::nullopt;
    shape.core = PolarShape::Core::cos_sin;
    shape.angle = tree[cos_node].a;
    shape.sin_angle = tree[sin_node].a;
    return shape;
}

}  // namespace hamilton::reading
