// The expression language's lexer and recursive-descent parser, and its writer back to notation.
#include "families/expression/syntax.h"

#include "common/text.h"

#include <algorithm>
#include <cctype>

namespace hamilton::expression {

const std::vector<std::string>& function_names() {
    static const std::vector<std::string> names{"conj", "inv", "abs", "normalise", "re", "im", "arg", "polar", "rotor",
                                                "rotate", "matrix", "slerp", "dot", "cross", "vec", "cos", "sin", "sqrt"};
    return names;
}

namespace {

enum class Tok { end, number, ident, plus, minus, times, divide, caret, open, close, open_square, close_square, comma,
                 degree, pi, superscript };

struct Token {
    Tok kind = Tok::end;
    std::string text;
    long value = 0;  ///< superscript exponent
    std::size_t column = 1;
};

bool is_function(std::string_view s) {
    const auto& f = function_names();
    return std::find(f.begin(), f.end(), s) != f.end();
}

/// Unicode superscript digits and minus, as UTF-8.
int superscript_digit(std::string_view s, std::size_t i, std::size_t& length) {
    static const char* digits[10] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    for (int d = 0; d < 10; ++d)
        if (s.compare(i, std::char_traits<char>::length(digits[d]), digits[d]) == 0) {
            length = std::char_traits<char>::length(digits[d]);
            return d;
        }
    if (s.compare(i, 3, "⁻") == 0) {
        length = 3;
        return -1;
    }
    return -2;
}

/// The token of a one-character sign; Tok::end for a character that is none.
Tok punctuation(char c) {
    switch (c) {
        case '+': return Tok::plus;
        case '-': return Tok::minus;
        case '*': return Tok::times;
        case '/': return Tok::divide;
        case '^': return Tok::caret;
        case '(': return Tok::open;
        case ')': return Tok::close;
        case '[': return Tok::open_square;
        case ']': return Tok::close_square;
        case ',': return Tok::comma;
        default: return Tok::end;
    }
}

std::vector<Token> lex(std::string_view s) {
    std::vector<Token> out;
    std::size_t i = 0, column = 1;
    const auto advance = [&](std::size_t bytes) {
        for (std::size_t k = 0; k < bytes; ++k)
            if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) ++column;
        i += bytes;
    };
    while (i < s.size()) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        Token t;
        t.column = column;
        if (c == ' ' || c == '\t') {
            advance(1);
            continue;
        }
        if (std::isdigit(c) || (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
            std::size_t j = i;
            while (j < s.size() && (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '.')) ++j;
            t.kind = Tok::number;
            t.text = std::string(s.substr(i, j - i));
            if (std::count(t.text.begin(), t.text.end(), '.') > 1) throw ExpressionError(column, "\"" + t.text + "\" is not a number");
            if (t.text.size() > 30) throw ExpressionError(column, "a number of more than 30 digits");
            advance(j - i);
        } else if (std::isalpha(c) || c == '_') {
            std::size_t j = i;
            while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
            t.kind = Tok::ident;
            t.text = std::string(s.substr(i, j - i));
            advance(j - i);
        } else if (s.compare(i, 2, "°") == 0) {
            t.kind = Tok::degree;
            advance(2);
        } else if (s.compare(i, 2, "π") == 0) {
            t.kind = Tok::pi;
            advance(2);
        } else if (std::size_t len = 0; superscript_digit(s, i, len) != -2) {
            bool minus = false;
            long v = 0;
            int digits = 0;
            for (int d; i < s.size() && (d = superscript_digit(s, i, len)) != -2;) {
                if (d == -1) {
                    if (minus || digits) throw ExpressionError(column, "a superscript minus must come first");
                    minus = true;
                } else if (++digits > 3) {
                    throw ExpressionError(t.column, "an exponent of more than three digits");
                } else {
                    v = v * 10 + d;
                }
                advance(len);
            }
            if (!digits) throw ExpressionError(t.column, "a superscript minus needs its digits (⁻¹)");
            t.kind = Tok::superscript;
            t.value = minus ? -v : v;
        } else {
            t.kind = punctuation(static_cast<char>(c));
            if (t.kind == Tok::end) {
                std::size_t len = 1;
                while (i + len < s.size() && (static_cast<unsigned char>(s[i + len]) & 0xC0) == 0x80) ++len;
                throw ExpressionError(column, "\"" + std::string(s.substr(i, len)) + "\" has no meaning in an expression");
            }
            advance(1);
        }
        out.push_back(std::move(t));
    }
    Token end;
    end.column = column;
    out.push_back(end);
    return out;
}

std::string describe(const Token& t) {
    switch (t.kind) {
        case Tok::end: return "the end of the expression";
        case Tok::number: case Tok::ident: return "\"" + t.text + "\"";
        case Tok::superscript: return "a superscript";
        default: return "this sign";
    }
}

class Parser {
public:
    Parser(std::vector<Token> tokens, const std::function<bool(std::string_view)>& is_name,
           const std::vector<std::string>& suggestions)
        : t_(std::move(tokens)), is_name_(is_name), suggestions_(suggestions) {}

    Tree run() {
        tree_.root = sum();
        if (peek().kind != Tok::end) throw ExpressionError(peek().column, "unexpected " + describe(peek()) + " after a whole expression");
        return std::move(tree_);
    }

private:
    const Token& peek() const { return t_[pos_]; }
    const Token& take() { return t_[pos_++]; }
    void expect(Tok kind, const char* what) {
        if (peek().kind != kind) throw ExpressionError(peek().column, std::string("expected ") + what + ", found " + describe(peek()));
        ++pos_;
    }

    int add(Node n) {
        if (tree_.nodes.size() >= Bounds::max_nodes)
            throw ExpressionError(n.column, "the expression is too long (more than " + std::to_string(Bounds::max_nodes) + " parts)");
        tree_.nodes.push_back(std::move(n));
        return int(tree_.nodes.size()) - 1;
    }
    int binary(Op op, int a, int b, std::size_t column, bool implicit = false) {
        Node n;
        n.op = op;
        n.args = {a, b};
        n.column = column;
        n.implicit = implicit;
        return add(std::move(n));
    }

    struct Depth {
        explicit Depth(Parser& p) : p_(p) {
            if (++p_.depth_ > Bounds::max_depth)
                throw ExpressionError(p_.peek().column, "the expression nests deeper than " + std::to_string(Bounds::max_depth) + " levels");
        }
        ~Depth() { --p_.depth_; }
        Parser& p_;
    };

    int sum() {
        Depth d(*this);
        int left = signed_term();
        while (peek().kind == Tok::plus || peek().kind == Tok::minus) {
            const Token& op = take();
            left = binary(op.kind == Tok::plus ? Op::add : Op::sub, left, signed_term(), op.column);
        }
        return left;
    }

    int signed_term() {
        if (peek().kind == Tok::minus || peek().kind == Tok::plus) {
            Depth d(*this);
            const Token& op = take();
            const int inner = signed_term();
            if (op.kind == Tok::plus) return inner;
            Node n;
            n.op = Op::neg;
            n.args = {inner};
            n.column = op.column;
            return add(std::move(n));
        }
        return product();
    }

    bool starts_factor() const {
        const Tok k = peek().kind;
        return k == Tok::number || k == Tok::ident || k == Tok::open || k == Tok::open_square || k == Tok::pi;
    }

    int product() {
        int left = power();
        for (;;) {
            if (peek().kind == Tok::times || peek().kind == Tok::divide) {
                const Token& op = take();
                if (peek().kind == Tok::minus) throw ExpressionError(peek().column, "put a negative factor in brackets: a*(-b)");
                left = binary(op.kind == Tok::times ? Op::mul : Op::div, left, power(), op.column);
            } else if (starts_factor()) {
                const std::size_t column = peek().column;
                left = binary(Op::mul, left, power(), column, true);
            } else {
                return left;
            }
        }
    }

    /// "(3)" or "(-3)" next: an exponent written as a number in brackets.
    bool literal_exponent_ahead() const {
        std::size_t k = pos_ + 1;
        if (t_[k].kind == Tok::minus) ++k;
        return t_[k].kind == Tok::number && t_[k + 1].kind == Tok::close;
    }

    long exponent() {
        const std::size_t column = peek().column;
        bool bracket = false, minus = false;
        if (peek().kind == Tok::open) bracket = true, ++pos_;
        if (peek().kind == Tok::minus) minus = true, ++pos_;
        if (peek().kind != Tok::number || peek().text.find('.') != std::string::npos)
            throw ExpressionError(peek().column, "an exponent must be a whole number from -12 to 12");
        const std::string digits = take().text;
        if (bracket) expect(Tok::close, "\")\" closing the exponent");
        const long v = digits.size() > 3 ? 1000 : std::stol(digits);
        if (v > Bounds::max_exponent) throw ExpressionError(column, "an exponent must be a whole number from -12 to 12");
        return minus ? -v : v;
    }

    int power() {
        int base = postfix();
        if (peek().kind == Tok::caret || peek().kind == Tok::superscript) {
            const Token& op = take();
            Node n;
            n.op = Op::pow;
            n.args = {base};
            n.column = op.column;
            if (op.kind == Tok::superscript) {
                if (op.value > Bounds::max_exponent || op.value < -Bounds::max_exponent)
                    throw ExpressionError(op.column, "an exponent must be a whole number from -12 to 12");
                n.exponent = op.value;
            } else if (peek().kind == Tok::open && !literal_exponent_ahead()) {
                // z^(n - 1), z^(2n): a whole number worked out when the exercise is solved
                ++pos_;
                n.args.push_back(sum());
                expect(Tok::close, "\")\" closing the exponent");
            } else if (const bool minus = peek().kind == Tok::minus && t_[pos_ + 1].kind == Tok::ident;
                       (peek().kind == Tok::ident || minus) && is_name_(t_[pos_ + (minus ? 1 : 0)].text)) {
                // z^n with n a given integer: its value is checked when the exercise is solved
                if (minus) ++pos_;
                const Token& name = take();
                int e = leaf(Op::name, name.text, name.column);
                if (minus) {
                    Node negated;
                    negated.op = Op::neg;
                    negated.args = {e};
                    negated.column = name.column;
                    e = add(std::move(negated));
                }
                n.args.push_back(e);
            } else {
                n.exponent = exponent();
            }
            base = add(std::move(n));
            if (peek().kind == Tok::caret || peek().kind == Tok::superscript)
                throw ExpressionError(peek().column, "a power of a power needs brackets: (a^2)^3");
        }
        return base;
    }

    int postfix() {
        int inner = primary();
        if (peek().kind == Tok::degree || (peek().kind == Tok::ident && peek().text == "deg")) {
            Node n;
            n.op = Op::degrees;
            n.args = {inner};
            n.column = take().column;
            return add(std::move(n));
        }
        return inner;
    }

    int leaf(Op op, std::string text, std::size_t column) {
        Node n;
        n.op = op;
        n.text = std::move(text);
        n.column = column;
        return add(std::move(n));
    }

    int identifier(const Token& t) {
        if (is_name_(t.text)) return leaf(Op::name, t.text, t.column);
        if (is_function(t.text)) {
            if (peek().kind != Tok::open) throw ExpressionError(t.column, t.text + " takes its arguments in brackets: " + t.text + "(…)");
            return call(t);
        }
        if (t.text == "i" || t.text == "j" || t.text == "k") return leaf(Op::unit, t.text, t.column);
        if (t.text == "pi") return leaf(Op::pi, "", t.column);
        // qr as q r, 2ij as 2 i j: one-letter names and units written together
        const bool splits = t.text.size() > 1 && std::all_of(t.text.begin(), t.text.end(), [&](char c) {
            const std::string one(1, c);
            return is_name_(one) || one == "i" || one == "j" || one == "k";
        });
        if (splits) {
            int product = -1;
            for (std::size_t k = 0; k < t.text.size(); ++k) {
                const std::string one(1, t.text[k]);
                const int factor = leaf(is_name_(one) ? Op::name : Op::unit, one, t.column + k);
                product = product < 0 ? factor : binary(Op::mul, product, factor, t.column + k, true);
            }
            return product;
        }
        const bool called = peek().kind == Tok::open;
        std::string message = std::string(called ? "unknown function \"" : "unknown name \"") + t.text + "\"";
        std::vector<std::string> candidates = called ? function_names() : suggestions_;
        if (!called) candidates.insert(candidates.end(), function_names().begin(), function_names().end());
        if (const std::string best = nearest_name(t.text, candidates); !best.empty()) message += " (did you mean " + best + "?)";
        else if (called) message += "; the functions are " + join(function_names(), ", ");
        else if (!suggestions_.empty()) message += "; the names are " + join(suggestions_, ", ");
        throw ExpressionError(t.column, message);
    }

    int call(const Token& fn) {
        Depth d(*this);
        expect(Tok::open, "\"(\"");
        Node n;
        n.op = Op::call;
        n.text = fn.text;
        n.column = fn.column;
        n.args.push_back(sum());
        while (peek().kind == Tok::comma) {
            ++pos_;
            n.args.push_back(sum());
        }
        expect(Tok::close, ("\")\" closing " + fn.text + "(").c_str());
        return add(std::move(n));
    }

    int bracket(const Token& open) {
        Depth d(*this);
        std::vector<int> entries{sum()};
        while (peek().kind == Tok::comma) {
            ++pos_;
            entries.push_back(sum());
        }
        expect(Tok::close, "\")\"");
        if (entries.size() == 1) return entries[0];
        if (entries.size() != 3 && entries.size() != 4)
            throw ExpressionError(open.column, "a bracket of " + std::to_string(entries.size()) +
                                                   " entries: a point has 3, (x, y, z), and a quaternion 4, (w, x, y, z)");
        Node n;
        n.op = Op::tuple;
        n.args = entries;
        n.column = open.column;
        return add(std::move(n));
    }

    int matrix(const Token& open) {
        Depth d(*this);
        Node n;
        n.op = Op::matrix;
        n.column = open.column;
        for (int row = 0; row < 3; ++row) {
            if (row) expect(Tok::comma, "\",\" between the rows of a matrix");
            expect(Tok::open_square, "a row [a, b, c] of a 3×3 matrix");
            for (int col = 0; col < 3; ++col) {
                if (col) expect(Tok::comma, "\",\" between the entries of a row");
                n.args.push_back(sum());
            }
            expect(Tok::close_square, "\"]\" closing a row of three entries");
        }
        expect(Tok::close_square, "\"]\" closing a 3×3 matrix");
        return add(std::move(n));
    }

    int primary() {
        const Token& t = take();
        switch (t.kind) {
            case Tok::number: return leaf(Op::number, t.text, t.column);
            case Tok::pi: return leaf(Op::pi, "", t.column);
            case Tok::ident: return identifier(t);
            case Tok::open: return bracket(t);
            case Tok::open_square: return matrix(t);
            default: throw ExpressionError(t.column, "expected a value, found " + describe(t));
        }
    }

    std::vector<Token> t_;
    std::size_t pos_ = 0;
    int depth_ = 0;
    Tree tree_;
    const std::function<bool(std::string_view)>& is_name_;
    const std::vector<std::string>& suggestions_;
};

}  // namespace

Tree parse(std::string_view text, const std::function<bool(std::string_view)>& is_name,
           const std::vector<std::string>& names_for_suggestions) {
    if (text.size() > Bounds::max_bytes)
        throw ExpressionError(1, "the expression is longer than " + std::to_string(Bounds::max_bytes) + " bytes");
    if (std::all_of(text.begin(), text.end(), [](char c) { return c == ' ' || c == '\t'; }))
        throw ExpressionError(1, "the expression is empty");
    return Parser(lex(text), is_name, names_for_suggestions).run();
}

namespace {

/// How tightly a node binds, for brackets when it is written inside another.
int precedence(const Node& n) {
    switch (n.op) {
        case Op::add: case Op::sub: return 1;
        case Op::neg: return 2;
        case Op::mul: case Op::div: return 3;
        case Op::pow: return 4;
        default: return 5;
    }
}

std::string latex_name(const std::string& name) {
    if (name.size() == 1) return name;
    // a Greek letter spelt out is that letter, with a subscript if it has digits: theta1 → θ₁
    static const std::vector<std::string> greek{"alpha", "beta", "gamma", "delta", "theta", "phi", "psi", "omega", "lambda", "mu"};
    for (const std::string& g : greek)
        if (name.rfind(g, 0) == 0 && std::all_of(name.begin() + long(g.size()), name.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
            return "\\" + g + (name.size() > g.size() ? "_{" + name.substr(g.size()) + "}" : "");
    std::size_t digits = name.size();
    while (digits > 0 && std::isdigit(static_cast<unsigned char>(name[digits - 1]))) --digits;
    if (digits == 1 && digits < name.size()) return name.substr(0, 1) + "_{" + name.substr(1) + "}";
    std::string escaped;
    for (char c : name) escaped += c == '_' ? std::string("\\_") : std::string(1, c);
    return "\\mathit{" + escaped + "}";
}

Written bracketed(const Written& w) { return {"(" + w.text + ")", "\\left(" + w.latex + "\\right)", "(" + w.notes + ")"}; }

Written operand(const Tree& t, int node, int at_least) {
    const Written w = write(t, node);
    return precedence(t[node]) < at_least ? bracketed(w) : w;
}

/// "²", "⁻¹": an integer exponent as superscript characters.
std::string superscript(long n) {
    static const char* digits[10] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    std::string out = n < 0 ? "⁻" : "";
    for (char c : std::to_string(std::labs(n))) out += digits[c - '0'];
    return out;
}

/// A one-letter name with a combining mark over it (p̄, n̂); otherwise the mark's long form.
std::string marked(const Written& a, bool atomic, const char* combining, const std::string& otherwise) {
    const bool one_letter = atomic && a.notes.size() == 1;
    return one_letter ? a.notes + combining : otherwise;
}

std::string joined(const std::vector<Written>& a, std::string Written::*field, const char* separator) {
    std::string s;
    for (std::size_t k = 0; k < a.size(); ++k) s += (k ? separator : "") + a[k].*field;
    return s;
}

Written call_written(const Tree& t, const Node& n) {
    std::vector<Written> a;
    for (int arg : n.args) a.push_back(write(t, arg));
    const auto atomic = [&](std::size_t k) { return precedence(t[n.args[k]]) >= 5 && t[n.args[k]].op != Op::call; };
    const std::string text = n.text + "(" + joined(a, &Written::text, ", ") + ")";
    const std::string notes = n.text + "(" + joined(a, &Written::notes, ", ") + ")";
    const std::string& f = n.text;
    const auto b = [&](std::size_t k) { return atomic(k) ? a[k] : bracketed(a[k]); };
    if (f == "conj")
        return {text, atomic(0) ? "\\bar{" + a[0].latex + "}" : "\\overline{" + a[0].latex + "}", marked(a[0], atomic(0), "\u0304", notes)};
    if (f == "inv") return {text, b(0).latex + "^{-1}", b(0).notes + "⁻¹"};
    if (f == "abs") return {text, "\\left|" + a[0].latex + "\\right|", "|" + a[0].notes + "|"};
    if (f == "normalise")
        return {text, atomic(0) ? "\\hat{" + a[0].latex + "}" : "\\frac{" + a[0].latex + "}{\\left|" + a[0].latex + "\\right|}",
                marked(a[0], atomic(0), "\u0302", b(0).notes + "/|" + a[0].notes + "|")};
    if (f == "sqrt") return {text, "\\sqrt{" + a[0].latex + "}", "√" + b(0).notes};
    if (f == "re") return {text, "\\operatorname{Re}" + bracketed(a[0]).latex, "Re" + bracketed(a[0]).notes};
    if (f == "im") return {text, "\\operatorname{Im}" + bracketed(a[0]).latex, "Im" + bracketed(a[0]).notes};
    if (f == "arg") return {text, "\\arg" + bracketed(a[0]).latex, "arg" + bracketed(a[0]).notes};
    if (f == "cos" || f == "sin") return {text, "\\" + f + bracketed(a[0]).latex, f + bracketed(a[0]).notes};
    if (f == "polar") return a[0];
    if (f == "dot" || f == "cross") {
        const Written x = operand(t, n.args[0], 4), y = operand(t, n.args[1], 4);
        return {text, x.latex + (f == "dot" ? "\\cdot " : "\\times ") + y.latex, x.notes + (f == "dot" ? " · " : " × ") + y.notes};
    }
    if (f == "matrix") return {text, "R" + bracketed(a[0]).latex, "R" + bracketed(a[0]).notes};
    if (f == "rotor" && t[n.args[0]].op == Op::name && atomic(1))
        return {text, "\\cos\\tfrac{" + a[1].latex + "}{2} + \\sin\\tfrac{" + a[1].latex + "}{2}\\,\\hat{" + a[0].latex + "}",
                "cos(" + a[1].notes + "/2) + sin(" + a[1].notes + "/2) " + marked(a[0], true, "\u0302", a[0].notes + "/|" + a[0].notes + "|")};
    if (f == "rotate" && a.size() == 2)
        return {text, b(1).latex + "\\," + b(0).latex + "\\," + b(1).latex + "^{-1}", b(1).notes + " " + b(0).notes + " " + b(1).notes + "⁻¹"};
    return {text, "\\operatorname{" + f + "}\\left(" + joined(a, &Written::latex, ",\\ ") + "\\right)", notes};
}

}  // namespace

Written write(const Tree& t, int node) {
    const Node& n = t[node];
    switch (n.op) {
        case Op::number: return {n.text, n.text, n.text};
        case Op::unit: return {n.text, n.text, n.text};
        case Op::pi: return {"pi", "\\pi", "π"};
        case Op::name: return {n.text, latex_name(n.text), n.text};
        case Op::call: return call_written(t, n);
        case Op::neg: {
            const Written a = operand(t, n.args[0], 3);
            return {"-" + a.text, "-" + a.latex, "−" + a.notes};
        }
        case Op::add: case Op::sub: {
            const Written a = operand(t, n.args[0], 1), b = operand(t, n.args[1], 2);
            const char* sign = n.op == Op::add ? " + " : " - ";
            return {a.text + sign + b.text, a.latex + sign + b.latex, a.notes + (n.op == Op::add ? " + " : " − ") + b.notes};
        }
        case Op::mul: {
            const Written a = operand(t, n.args[0], 3), b = operand(t, n.args[1], 4);
            const bool digits_meet = !b.text.empty() && std::isdigit(static_cast<unsigned char>(b.text[0]));
            return {a.text + (n.implicit ? " " : " * ") + b.text, a.latex + (digits_meet ? "\\cdot " : "\\,") + b.latex,
                    a.notes + (digits_meet ? " · " : " ") + b.notes};
        }
        case Op::div: {
            const Written a = operand(t, n.args[0], 3), b = operand(t, n.args[1], 4);
            return {a.text + "/" + b.text, "\\frac{" + write(t, n.args[0]).latex + "}{" + write(t, n.args[1]).latex + "}",
                    a.notes + "/" + b.notes};
        }
        case Op::pow: {
            const Written a = operand(t, n.args[0], 5);
            if (n.args.size() == 2) {  // an exponent worked out: n, −n, (n − 1)
                const Written e = operand(t, n.args[1], 5);
                return {a.text + "^" + e.text, a.latex + "^{" + write(t, n.args[1]).latex + "}", a.notes + "^" + e.notes};
            }
            const std::string e = std::to_string(n.exponent);
            return {a.text + "^" + (n.exponent < 0 ? "(" + e + ")" : e), a.latex + "^{" + e + "}", a.notes + superscript(n.exponent)};
        }
        case Op::degrees: {
            const Written a = operand(t, n.args[0], 5);
            return {a.text + "deg", a.latex + "^\\circ", a.notes + "°"};
        }
        case Op::tuple: case Op::matrix: {
            const bool tuple = n.op == Op::tuple;
            Written out{tuple ? "(" : "[", tuple ? "\\left(" : "\\begin{pmatrix}", tuple ? "(" : "["};
            for (std::size_t k = 0; k < n.args.size(); ++k) {
                const Written a = write(t, n.args[k]);
                const std::string sep = tuple ? (k ? ", " : "") : (k % 3 == 0 ? std::string(k ? "], [" : "[") : std::string(", "));
                out.text += sep + a.text;
                out.notes += sep + a.notes;
                out.latex += (tuple ? (k ? ",\\ " : "") : (k == 0 ? "" : k % 3 == 0 ? " \\\\ " : " & ")) + a.latex;
            }
            out.text += tuple ? ")" : "]]";
            out.notes += tuple ? ")" : "]]";
            out.latex += tuple ? "\\right)" : "\\end{pmatrix}";
            return out;
        }
    }
    return {};
}

std::vector<std::string> names_used(const Tree& tree) {
    std::vector<std::string> out;
    for (const Node& n : tree.nodes)
        if (n.op == Op::name && std::find(out.begin(), out.end(), n.text) == out.end()) out.push_back(n.text);
    return out;
}

}  // namespace hamilton::expression
