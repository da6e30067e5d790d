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
// Echo printers: the reading in explicit plain syntax and in LaTeX.

enum Prec { kSum = 1, kNeg = 2, kProduct = 3, kPower = 4, kAtom = 5 };

class Printer {
public:
    Printer(const Tree& tree, std::string_view text) : tree_(tree), s_(text) {}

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

    // ---- plain ----
    void plain(std::int32_t id, std::string& o) const {
        const Node& n = tree_[id];
        switch (n.kind) {
        case NodeKind::number: o.append(s_.substr(n.begin, n.end - n.begin)); return;
        case NodeKind::integer: o += std::to_string(n.value); return;
        case NodeKind::unit: o += n.aux == 1 ? 'i' : n.aux == 2 ? 'j' : 'k'; return;
        case NodeKind::pi: o += "pi"; return;
        case NodeKind::euler: o += "e"; return;
        case NodeKind::add: case NodeKind::sub:
            plain(n.a, o);
            o += n.kind == NodeKind::add ? " + " : " - ";
            plain_wrapped(n.b, o, prec(n.b) <= kNeg);
            return;
        case NodeKind::neg:
            o += '-';
            plain_wrapped(n.a, o, prec(n.a) < kAtom);
            return;
        case NodeKind::mul:
            plain_wrapped(n.a, o, prec(n.a) == kSum || tree_[n.a].kind == NodeKind::div);
            o += '*';
            plain_wrapped(n.b, o, prec(n.b) <= kProduct);
            return;
        case NodeKind::div:  // a^b/c is shown as (a^b)/c: 2^1/2 is often meant as 2^(1/2)
            plain_wrapped(n.a, o, prec(n.a) == kSum || prec(n.a) == kProduct || prec(n.a) == kPower ||
                                      (tree_[n.a].kind == NodeKind::neg && prec(tree_[n.a].a) < kAtom));
            o += '/';
            plain_wrapped(n.b, o, prec(n.b) <= kPower);
            return;
        case NodeKind::pow:
            plain_wrapped(n.a, o, prec(n.a) < kAtom);
            o += '^';
            plain_wrapped(n.b, o, prec(n.b) < kAtom);
            return;
        case NodeKind::exp:
            if (n.aux == 1) {
                o += "exp(";
                plain(n.a, o);
                o += ')';
            } else {
                o += "e^";
                plain_wrapped(n.a, o, prec(n.a) < kAtom);
            }
            return;
        case NodeKind::func:
            o += fn_name(Fn(n.aux));
            o += '(';
            plain(n.a, o);
            o += ')';
            return;
        case NodeKind::root:
            if (n.aux == 2) {
                o += "sqrt(";
                plain(n.a, o);
                o += ')';
            } else {
                plain_wrapped(n.a, o, prec(n.a) < kAtom);
                o += "^(1/" + std::to_string(int(n.aux)) + ")";
            }
            return;
        case NodeKind::angle:
            if (n.b >= 0) {
                o += '(';
                plain(n.a, o);
                o += " + ";
                plain(n.b, o);
                o += "/60";
                if (n.c >= 0) {
                    o += " + ";
                    plain(n.c, o);
                    o += "/3600";
                }
                o += ')';
            } else {
                plain_wrapped(n.a, o, prec(n.a) < kAtom);
            }
            o += "deg";
            return;
        case NodeKind::tuple: {
            const bool square = n.aux == std::uint8_t(Bracket::square);
            o += square ? '[' : '(';
            for (std::int32_t e = n.a; e >= 0; e = tree_[e].next) {
                plain(e, o);
                if (tree_[e].next >= 0) o += ", ";
            }
            o += square ? ']' : ')';
            return;
        }
        }
    }

    // ---- LaTeX ----
    void latex(std::int32_t id, std::string& o) const {
        const Node& n = tree_[id];
        switch (n.kind) {
        case NodeKind::number: o.append(s_.substr(n.begin, n.end - n.begin)); return;
        case NodeKind::integer: o += std::to_string(n.value); return;
        case NodeKind::unit: o += n.aux == 1 ? 'i' : n.aux == 2 ? 'j' : 'k'; return;
        case NodeKind::pi: o += "\\pi"; return;
        case NodeKind::euler: o += "e"; return;
        case NodeKind::add: case NodeKind::sub:
            latex(n.a, o);
            o += n.kind == NodeKind::add ? " + " : " - ";
            latex_wrapped(n.b, o, prec(n.b) <= kNeg);
            return;
        case NodeKind::neg:
            o += '-';
            latex_wrapped(n.a, o, prec(n.a) < kPower && tree_[n.a].kind != NodeKind::div);
            return;
        case NodeKind::mul: {
            std::string left, right;
            latex_wrapped(n.a, left, prec(n.a) == kSum);
            latex_wrapped(n.b, right, prec(n.b) <= kNeg);
            o += left;
            const char first = right.empty() ? ' ' : right[0];
            const char last = left.empty() ? ' ' : left.back();
            if ((first >= '0' && first <= '9') || first == '-' || first == '.' || n.aux == 0)
                o += " \\cdot ";
            else if ((last >= 'a' && last <= 'z') || (last >= 'A' && last <= 'Z'))
                o += ' ';
            o += right;
            return;
        }
        case NodeKind::div:
            o += "\\frac{";
            latex(n.a, o);
            o += "}{";
            latex(n.b, o);
            o += '}';
            return;
        case NodeKind::pow:
            latex_wrapped(n.a, o, prec(n.a) < kAtom);
            o += "^{";
            latex(n.b, o);
            o += '}';
            return;
        case NodeKind::exp:
            o += "e^{";
            latex(n.a, o);
            o += '}';
            return;
        case NodeKind::func:
            o += fn_latex(Fn(n.aux));
            o += "\\left(";
            latex(n.a, o);
            o += "\\right)";
            return;
        case NodeKind::root:
            o += "\\sqrt";
            if (n.aux != 2) o += "[" + std::to_string(int(n.aux)) + "]";
            o += '{';
            latex(n.a, o);
            o += '}';
            return;
        case NodeKind::angle:
            latex_wrapped(n.a, o, prec(n.a) < kAtom);
            o += "^\\circ";
            if (n.b >= 0) {
                o += ' ';
                latex(n.b, o);
                o += "'";
                if (n.c >= 0) {
                    o += ' ';
                    latex(n.c, o);
                    o += "''";
                }
            }
            return;
        case NodeKind::tuple:
            if (n.a >= 0 && tree_[n.a].kind == NodeKind::tuple) {
                o += "\\begin{pmatrix} ";
                for (std::int32_t r = n.a; r >= 0; r = tree_[r].next) {
                    for (std::int32_t e = tree_[r].a; e >= 0; e = tree_[e].next) {
                        latex(e, o);
                        if (tree_[e].next >= 0) o += " & ";
                    }
                    if (tree_[r].next >= 0) o += " \\\\ ";
                }
                o += " \\end{pmatrix}";
                return;
            }
            o += "\\left(";
            for (std::int32_t e = n.a; e >= 0; e = tree_[e].next) {
                latex(e, o);
                if (tree_[e].next >= 0) o += ", ";
            }
            o += "\\right)";
            return;
        }
    }

private:
    const Tree& tree_;
    std::string_view s_;

    void plain_wrapped(std::int32_t id, std::string& o, bool wrap) const {
        if (wrap) o += '(';
        plain(id, o);
        if (wrap) o += ')';
    }
    void latex_wrapped(std::int32_t id, std::string& o, bool wrap) const {
        if (wrap) o += "\\left(";
        latex(id, o);
        if (wrap) o += "\\right)";
    }
};

}  // namespace

void echo_plain(const Tree& tree, std::string_view text, std::string& out) {
    Printer(tree, text).plain(tree.root, out);
}

void echo_latex(const Tree& tree, std::string_view text, std::string& out) {
    Printer(tree, text).latex(tree.root, out);
}

}  // namespace hamilton::reading
