// The answer reader's echo: a syntax tree (reader_parser.cpp) printed back in explicit plain
// syntax and in LaTeX (docs/NOTATION.md, "The echo"). Shared by read_answer (reader.cpp) and
// the fast exact reader (reader_fast.cpp), so both echo an answer byte for byte alike.
#include "algebra/reader_syntax.h"

#include <string>

namespace hamilton::reading {
namespace {

const char* fn_latex(Fn f) {
    switch (f) {
    case Fn::cos: return "\\cos";
    case Fn::sin: return "\\sin";
    case Fn::tan: return "\\tan";
    case Fn::atan: return "\\arctan";
    case Fn::acos: return "\\arccos";
    case Fn::asin: return "\\arcsin";
    case Fn::cis: return "\\operatorname{cis}";
    case Fn::exp: return "\\exp";
    }
    return "?";
}

// ---------------------------------------------------------------------------------------
// Echo printers: the reading in explicit plain syntax (Echo) and in LaTeX (LatexEcho, which
// overrides only what LaTeX writes differently), as SymEngine's LatexPrinter : StrPrinter.

enum Prec { kSum = 1, kNeg = 2, kProduct = 3, kPower = 4, kAtom = 5 };

class Echo {
public:
    Echo(const Tree& tree, std::string_view text) : tree_(tree), s_(text) {}
    virtual ~Echo() = default;

    void print(std::int32_t id, std::string& o) const {
        const Node& n = tree_[id];
        switch (n.kind) {
        case NodeKind::number: o.append(s_.substr(n.begin, n.end - n.begin)); return;
        case NodeKind::integer: o += std::to_string(n.value); return;
        case NodeKind::unit: o += n.aux == 1 ? 'i' : n.aux == 2 ? 'j' : 'k'; return;
        case NodeKind::pi: o += pi(); return;
        case NodeKind::euler: o += "e"; return;
        case NodeKind::add: case NodeKind::sub:
            print(n.a, o);
            o += n.kind == NodeKind::add ? " + " : " - ";
            wrapped(n.b, o, prec(n.b) <= kNeg);
            return;
        case NodeKind::neg: negation(n, o); return;
        case NodeKind::mul: product(n, o); return;
        case NodeKind::div: quotient(n, o); return;
        case NodeKind::pow: power(n, o); return;
        case NodeKind::exp: exponential(n, o); return;
        case NodeKind::func: function(n, o); return;
        case NodeKind::root: root(n, o); return;
        case NodeKind::angle: angle(n, o); return;
        case NodeKind::tuple: tuple(n, o); return;
        }
    }

protected:
    const Tree& tree_;

    int prec(std::int32_t id) const {
        const Node& n = tree_[id];
        switch (n.kind) {
        case NodeKind::add: case NodeKind::sub: return kSum;
        case NodeKind::neg: return kNeg;
        case NodeKind::integer: return n.value < 0 ? kNeg : kAtom;
        case NodeKind::mul: case NodeKind::div: case NodeKind::angle: return kProduct;
        case NodeKind::pow: return kPower;
        case NodeKind::exp: return n.aux == 1 ? kAtom : kPower;
        case NodeKind::root: return n.aux == 2 ? kAtom : kPower;
        default: return kAtom;
        }
    }

    void wrapped(std::int32_t id, std::string& o, bool wrap) const {
        if (wrap) o += open();
        print(id, o);
        if (wrap) o += close();
    }
    /// print(id) between `before` and `after`: f(x), sqrt(x), \frac{a}{b}'s halves.
    void enclosed(const char* before, std::int32_t id, const char* after, std::string& o) const {
        o += before;
        print(id, o);
        o += after;
    }

    virtual const char* open() const { return "("; }
    virtual const char* close() const { return ")"; }
    virtual const char* pi() const { return "pi"; }

    virtual void negation(const Node& n, std::string& o) const {
        o += '-';
        wrapped(n.a, o, prec(n.a) < kAtom);
    }
    virtual void product(const Node& n, std::string& o) const {
        wrapped(n.a, o, prec(n.a) == kSum || tree_[n.a].kind == NodeKind::div);
        o += '*';
        wrapped(n.b, o, prec(n.b) <= kProduct);
    }
    /// a^b/c is shown as (a^b)/c: 2^1/2 is often meant as 2^(1/2).
    virtual void quotient(const Node& n, std::string& o) const {
        wrapped(n.a, o, prec(n.a) == kSum || prec(n.a) == kProduct || prec(n.a) == kPower ||
                            (tree_[n.a].kind == NodeKind::neg && prec(tree_[n.a].a) < kAtom));
        o += '/';
        wrapped(n.b, o, prec(n.b) <= kPower);
    }
    virtual void power(const Node& n, std::string& o) const {
        wrapped(n.a, o, prec(n.a) < kAtom);
        o += '^';
        wrapped(n.b, o, prec(n.b) < kAtom);
    }
    virtual void exponential(const Node& n, std::string& o) const {
        if (n.aux == 1) return enclosed("exp(", n.a, ")", o);
        o += "e^";
        wrapped(n.a, o, prec(n.a) < kAtom);
    }
    virtual void function(const Node& n, std::string& o) const {
        o += fn_name(Fn(n.aux));
        enclosed("(", n.a, ")", o);
    }
    virtual void root(const Node& n, std::string& o) const {
        if (n.aux == 2) return enclosed("sqrt(", n.a, ")", o);
        wrapped(n.a, o, prec(n.a) < kAtom);
        o += "^(1/" + std::to_string(int(n.aux)) + ")";
    }
    virtual void angle(const Node& n, std::string& o) const {
        if (n.b >= 0) {
            enclosed("(", n.a, " + ", o);
            print(n.b, o);
            o += "/60";
            if (n.c >= 0) enclosed(" + ", n.c, "/3600", o);
            o += ')';
        } else {
            wrapped(n.a, o, prec(n.a) < kAtom);
        }
        o += "deg";
    }
    virtual void tuple(const Node& n, std::string& o) const {
        const bool square = n.aux == std::uint8_t(Bracket::square);
        o += square ? '[' : '(';
        elements(n.a, ", ", o);
        o += square ? ']' : ')';
    }
    /// The elements of a list from `first` on, `between` each two.
    void elements(std::int32_t first, const char* between, std::string& o) const {
        for (std::int32_t e = first; e >= 0; e = tree_[e].next) {
            print(e, o);
            if (tree_[e].next >= 0) o += between;
        }
    }

private:
    std::string_view s_;
};

class LatexEcho : public Echo {
public:
    using Echo::Echo;

protected:
    const char* open() const override { return "\\left("; }
    const char* close() const override { return "\\right)"; }
    const char* pi() const override { return "\\pi"; }

    void negation(const Node& n, std::string& o) const override {
        o += '-';
        wrapped(n.a, o, prec(n.a) < kPower && tree_[n.a].kind != NodeKind::div);
    }
    /// Juxtaposition where it reads as a product (2i, x y), \cdot before a digit or a sign.
    void product(const Node& n, std::string& o) const override {
        std::string left, right;
        wrapped(n.a, left, prec(n.a) == kSum);
        wrapped(n.b, right, prec(n.b) <= kNeg);
        o += left;
        const char first = right.empty() ? ' ' : right[0];
        const char last = left.empty() ? ' ' : left.back();
        if ((first >= '0' && first <= '9') || first == '-' || first == '.' || n.aux == 0)
            o += " \\cdot ";
        else if ((last >= 'a' && last <= 'z') || (last >= 'A' && last <= 'Z'))
            o += ' ';
        o += right;
    }
    void quotient(const Node& n, std::string& o) const override {
        enclosed("\\frac{", n.a, "}{", o);
        enclosed("", n.b, "}", o);
    }
    void power(const Node& n, std::string& o) const override {
        wrapped(n.a, o, prec(n.a) < kAtom);
        enclosed("^{", n.b, "}", o);
    }
    void exponential(const Node& n, std::string& o) const override { enclosed("e^{", n.a, "}", o); }
    void function(const Node& n, std::string& o) const override {
        o += fn_latex(Fn(n.aux));
        enclosed("\\left(", n.a, "\\right)", o);
    }
    void root(const Node& n, std::string& o) const override {
        o += "\\sqrt";
        if (n.aux != 2) o += "[" + std::to_string(int(n.aux)) + "]";
        enclosed("{", n.a, "}", o);
    }
    void angle(const Node& n, std::string& o) const override {
        wrapped(n.a, o, prec(n.a) < kAtom);
        o += "^\\circ";
        if (n.b < 0) return;
        enclosed(" ", n.b, "'", o);
        if (n.c >= 0) enclosed(" ", n.c, "''", o);
    }
    /// A list of lists is a matrix; a list, a bracketed tuple.
    void tuple(const Node& n, std::string& o) const override {
        if (n.a >= 0 && tree_[n.a].kind == NodeKind::tuple) {
            o += "\\begin{pmatrix} ";
            for (std::int32_t r = n.a; r >= 0; r = tree_[r].next) {
                elements(tree_[r].a, " & ", o);
                if (tree_[r].next >= 0) o += " \\\\ ";
            }
            o += " \\end{pmatrix}";
            return;
        }
        o += "\\left(";
        elements(n.a, ", ", o);
        o += "\\right)";
    }
};

}  // namespace

void echo_plain(const Tree& tree, std::string_view text, std::string& out) { Echo(tree, text).print(tree.root, out); }

void echo_latex(const Tree& tree, std::string_view text, std::string& out) { LatexEcho(tree, text).print(tree.root, out); }

}  // namespace hamilton::reading
