// Is an answer evaluated, and in simplest form? Decided on the parsed tree, not on the text's shape.
#include "algebra/reader_syntax.h"

#include <optional>
#include <string>
#include <vector>

namespace hamilton::reading {

namespace {

bool is_plain_number(const Tree& t, std::int32_t n) {
    if (n < 0) return false;
    const Node& x = t[n];
    if (x.kind == NodeKind::number || x.kind == NodeKind::integer) return true;
    if (x.kind == NodeKind::neg) return is_plain_number(t, x.a);
    if (x.kind == NodeKind::div) return is_plain_number(t, x.a) && is_plain_number(t, x.b);
    return false;
}

bool contains(const Tree& t, std::int32_t n, NodeKind kind) {
    if (n < 0) return false;
    const Node& x = t[n];
    if (x.kind == kind) return true;
    for (std::int32_t e = x.kind == NodeKind::tuple ? x.a : -1; e >= 0; e = t[e].next)
        if (contains(t, e, kind)) return true;
    if (x.kind == NodeKind::tuple) return false;
    return contains(t, x.a, kind) || contains(t, x.b, kind) || contains(t, x.c, kind);
}

bool is_sum(const Node& x) { return x.kind == NodeKind::add || x.kind == NodeKind::sub; }

/// The node under a leading minus and factors free of units: 2(2+i) → (2+i).
std::int32_t strip_scalars(const Tree& t, std::int32_t n) {
    for (;;) {
        const Node& x = t[n];
        if (x.kind == NodeKind::neg) n = x.a;
        else if (x.kind == NodeKind::mul && !t[x.a].units) n = x.b;
        else if (x.kind == NodeKind::mul && !t[x.b].units) n = x.a;
        else if (x.kind == NodeKind::div && !t[x.b].units) n = x.a;
        else return n;
    }
}

/// The terms of a sum; a sum met as the right operand was bracketed, so it is one term.
void top_terms(const Tree& t, std::int32_t n, std::vector<std::int32_t>& out) {
    const Node& x = t[n];
    if (is_sum(x)) {
        top_terms(t, x.a, out);
        if (is_sum(t[x.b])) out.push_back(x.b);  // a + (b + c): a bracketed sum
        else top_terms(t, x.b, out);
        return;
    }
    out.push_back(n);
}

/// Like terms left in a sum: two rational numbers, or a bracketed non-real sum beside
/// another non-real term (2(2+i) − 4(1+i), (2+3i) + (1−i)).
bool like_terms_left(const Tree& t, std::int32_t n) {
    std::vector<std::int32_t> terms;
    top_terms(t, n, terms);
    int rational = 0, non_real = 0;
    bool bracketed = false;
    for (std::int32_t term : terms) {
        if (is_plain_number(t, term)) ++rational;
        if (t[term].units) {
            ++non_real;
            if (is_sum(t[strip_scalars(t, term)])) bracketed = true;
        }
    }
    return rational >= 2 || (bracketed && non_real >= 2);
}

/// The first reason `why(node, top_of_sum)` gives on a walk of the tree from n, parents before
/// children: a node is the top of a sum unless its parent is a sum; a tuple's entries are
/// tops of their own.
template <class Why>
std::string first_reason(const Tree& t, std::int32_t n, bool top_of_sum, const Why& why) {
    if (n < 0) return {};
    const Node& x = t[n];
    if (x.kind == NodeKind::tuple) {
        for (std::int32_t e = x.a; e >= 0; e = t[e].next)
            if (auto r = first_reason(t, e, true, why); !r.empty()) return r;
        return {};
    }
    if (auto r = why(x, n, top_of_sum); !r.empty()) return r;
    for (std::int32_t child : {x.a, x.b, x.c})
        if (auto r = first_reason(t, child, !is_sum(x), why); !r.empty()) return r;
    return {};
}

/// What arithmetic this node leaves undone, if any.
std::string undone_at(const Tree& t, const Node& x, std::int32_t n, bool top_of_sum) {
    switch (x.kind) {
    case NodeKind::mul:
        if (t[x.a].units && t[x.b].units) return "a product of non-real numbers is left to multiply out";
        break;
    case NodeKind::div:
        if (t[x.b].units) return "a division by a non-real number is left to carry out";
        break;
    case NodeKind::pow:
        if (t[x.a].units) return "a power of a non-real number is left to work out";
        break;
    case NodeKind::root:
        if (contains(t, x.a, NodeKind::pow) ||
            (is_sum(t[x.a]) && is_plain_number(t, t[x.a].a) && is_plain_number(t, t[x.a].b)))
            return "the arithmetic under the root is left to work out";
        break;
    case NodeKind::add:
    case NodeKind::sub:
        if (top_of_sum && like_terms_left(t, n)) return "like terms are left to collect";
        break;
    default:
        break;
    }
    return {};
}

/// The integer a number literal stands for, if it is a small one.
std::optional<long> literal_integer(const Tree& t, std::int32_t n, std::string_view text) {
    const Node& x = t[n];
    if (x.kind == NodeKind::integer) return x.value;
    if (x.kind != NodeKind::number || x.end - x.begin > 9) return std::nullopt;
    long v = 0;
    for (std::uint32_t i = x.begin; i < x.end; ++i) {
        if (text[i] < '0' || text[i] > '9') return std::nullopt;
        v = v * 10 + (text[i] - '0');
    }
    return v;
}

bool has_square_factor(long v) {
    for (long p = 2; p * p <= v; ++p)
        if (v % (p * p) == 0) return true;
    return false;
}

long gcd(long a, long b) {
    while (b) {
        const long r = a % b;
        a = b;
        b = r;
    }
    return a;
}

/// Why this node is not in simplest form, if it is not.
std::string unsimplified_at(const Tree& t, const Node& x, std::string_view text) {
    switch (x.kind) {
    case NodeKind::root:
        if (x.aux == 2)
            if (auto v = literal_integer(t, x.a, text); v && *v > 1 && has_square_factor(*v))
                return "a square factor is left under a root";
        break;
    case NodeKind::div: {
        const auto p = literal_integer(t, x.a, text), q = literal_integer(t, x.b, text);
        if (p && q && *q != 0 && gcd(*p, *q) > 1) return "a fraction is not in lowest terms";
        if (contains(t, x.b, NodeKind::root)) return "a root is left in a denominator";
        break;
    }
    case NodeKind::pow:
        if (t[x.a].kind == NodeKind::func) return "a trig function is left squared";
        break;
    default:
        break;
    }
    return {};
}

}  // namespace

std::string undone_work(const Tree& tree) {
    return first_reason(tree, tree.root, true, [&](const Node& x, std::int32_t n, bool top) {
        return undone_at(tree, x, n, top);
    });
}

std::string unsimplified(const Tree& tree, std::string_view text) {
    return first_reason(tree, tree.root, true, [&](const Node& x, std::int32_t, bool) {
        return unsimplified_at(tree, x, text);
    });
}

}  // namespace hamilton::reading
