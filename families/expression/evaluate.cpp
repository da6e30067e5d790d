// Kinds, exact values, steps and mutations of a teacher's expression.
#include "families/expression/evaluate.h"

#include "algebra/angle.h"
#include "algebra/cyclotomic.h"
#include "algebra/exact_zero.h"
#include "algebra/exact.h"
#include "algebra/quaternion.h"
#include "algebra/reader_bounds.h"
#include "algebra/rotation.h"
#include "families/family.h"
#include "families/family_kit.h"
#include "families/operation_steps.h"
#include "families/quaternion_steps.h"

#include <ginac/ginac.h>

#include <algorithm>
#include <tuple>
#include <cmath>

namespace hamilton::expression {

using namespace GiNaC;

namespace {

// --- kinds -----------------------------------------------------------------------------

/// A slot of a function takes this kind; a quaternion slot takes a complex number or a
/// scalar too, a complex slot a scalar.
bool fits(Kind slot, Kind k) {
    if (slot == k) return true;
    if (slot == Kind::quaternion) return k == Kind::scalar || k == Kind::complex;
    if (slot == Kind::complex) return k == Kind::scalar;
    return false;
}

struct Signature {
    std::vector<Kind> takes;
    Kind gives;  ///< Kind::polar here means "the kind of the first argument"
    const char* words;
};

constexpr Kind kSame = Kind::polar;

const std::vector<Signature>& signatures(const std::string& f) {
    using K = Kind;
    static const std::map<std::string, std::vector<Signature>> table{
        {"conj", {{{K::quaternion}, kSame, "a complex number or a quaternion"}}},
        {"inv", {{{K::quaternion}, kSame, "a number, a complex number or a quaternion"}}},
        {"abs", {{{K::quaternion}, K::scalar, "a number, a complex number or a quaternion"}, {{K::point}, K::scalar, "a point"}}},
        {"normalise", {{{K::quaternion}, kSame, "a complex number or a quaternion"}, {{K::point}, K::point, "a point"}}},
        {"re", {{{K::quaternion}, K::scalar, "a complex number or a quaternion"}}},
        {"im", {{{K::complex}, K::scalar, "a complex number"}}},
        {"arg", {{{K::complex}, K::scalar, "a complex number"}}},
        {"polar", {{{K::complex}, K::polar, "a complex number"}}},
        {"rotor", {{{K::point, K::scalar}, K::quaternion, "(axis, angle)"}}},
        {"rotate", {{{K::point, K::quaternion}, K::point, "(point, quaternion)"},
                    {{K::point, K::point, K::scalar}, K::point, "(point, axis, angle)"}}},
        {"matrix", {{{K::quaternion}, K::matrix, "a quaternion"}}},
        {"slerp", {{{K::quaternion, K::quaternion, K::scalar}, K::quaternion, "(quaternion, quaternion, t)"}}},
        {"dot", {{{K::point, K::point}, K::scalar, "(point, point)"},
                 {{K::quaternion, K::quaternion}, K::scalar, "(quaternion, quaternion)"}}},
        {"cross", {{{K::point, K::point}, K::point, "(point, point)"}}},
        {"vec", {{{K::quaternion}, K::point, "a quaternion"}}},
        {"cos", {{{K::scalar}, K::scalar, "a number (an angle)"}}},
        {"sin", {{{K::scalar}, K::scalar, "a number (an angle)"}}},
        {"sqrt", {{{K::scalar}, K::scalar, "a number"}}},
    };
    return table.at(f);
}

std::string kinds_phrase(const std::vector<Kind>& ks) {
    if (ks.size() == 1) return std::string(ks[0] == Kind::scalar ? "a number" : "a ") + (ks[0] == Kind::scalar ? "" : std::string(kind_name(ks[0])));
    std::string s = ks.size() > 1 ? "(" : "";
    for (std::size_t i = 0; i < ks.size(); ++i) s += (i ? ", " : "") + std::string(kind_name(ks[i]));
    return s + (ks.size() > 1 ? ")" : "");
}

int rank(Kind k) { return k == Kind::scalar ? 0 : k == Kind::complex ? 1 : 2; }
Kind of_rank(int r) { return r == 0 ? Kind::scalar : r == 1 ? Kind::complex : Kind::quaternion; }
bool numeric_kind(Kind k) { return k == Kind::scalar || k == Kind::complex || k == Kind::quaternion; }

class KindCheck {
public:
    KindCheck(const Tree& t, const Kinds& kinds) : t_(t), kinds_(kinds) {}

    Kind of(int node, bool top) {
        const Node& n = t_[node];
        std::vector<Kind> a;
        for (int arg : n.args) a.push_back(of(arg, false));
        const auto fail = [&](const std::string& why) -> Kind { throw ExpressionError(n.column, why); };
        const auto name = [&](Kind k) { return std::string(kind_name(k)); };
        switch (n.op) {
            case Op::number: case Op::pi: return Kind::scalar;
            case Op::unit: return n.text == "i" ? Kind::complex : Kind::quaternion;
            case Op::name: return kinds_.at(n.text);
            case Op::degrees:
                if (a[0] != Kind::scalar) fail("degrees are for a number, not a " + name(a[0]));
                return Kind::scalar;
            case Op::tuple: case Op::matrix:
                for (std::size_t i = 0; i < a.size(); ++i)
                    if (a[i] != Kind::scalar) throw ExpressionError(t_[n.args[i]].column, "an entry of a point, quaternion or matrix must be a real number, not a " + name(a[i]));
                return n.op == Op::matrix ? Kind::matrix : a.size() == 3 ? Kind::point : Kind::quaternion;
            case Op::neg:
                if (a[0] == Kind::polar) fail("polar(…) goes around the whole expression");
                return a[0];
            case Op::add: case Op::sub: return sum(n, a[0], a[1]);
            case Op::mul: return product(n, a[0], a[1]);
            case Op::div:
                if (a[1] == Kind::scalar && a[0] != Kind::polar) return a[0];
                if (!numeric_kind(a[1])) fail("cannot divide by a " + name(a[1]));
                if (!numeric_kind(a[0])) fail("cannot divide a " + name(a[0]) + " by a " + name(a[1]));
                return of_rank(std::max(rank(a[0]), rank(a[1])));
            case Op::pow:
                if (!numeric_kind(a[0])) fail("a power is of a number, a complex number or a quaternion, not a " + name(a[0]));
                if (a.size() == 2 && a[1] != Kind::scalar) fail("an exponent must be a whole number, not a " + name(a[1]));
                return a[0];
            case Op::call: return call(n, a, top);
        }
        return Kind::scalar;
    }

private:
    Kind sum(const Node& n, Kind a, Kind b) {
        if (a == b && (a == Kind::point || a == Kind::matrix)) return a;
        if (numeric_kind(a) && numeric_kind(b)) return of_rank(std::max(rank(a), rank(b)));
        throw ExpressionError(n.column, "cannot add a " + std::string(kind_name(a)) + " and a " + std::string(kind_name(b)));
    }
    Kind product(const Node& n, Kind a, Kind b) {
        if (a == Kind::scalar && b != Kind::polar) return b;
        if (b == Kind::scalar && a != Kind::polar) return a;
        if (a == Kind::matrix && b == Kind::matrix) return Kind::matrix;
        if (a == Kind::matrix && b == Kind::point) return Kind::point;
        // a point in a product is the pure quaternion of the notes: q r q⁻¹
        const auto as_q = [](Kind k) { return k == Kind::point ? Kind::quaternion : k; };
        if (numeric_kind(as_q(a)) && numeric_kind(as_q(b))) return of_rank(std::max(rank(as_q(a)), rank(as_q(b))));
        throw ExpressionError(n.column, "cannot multiply a " + std::string(kind_name(a)) + " by a " + std::string(kind_name(b)));
    }
    Kind call(const Node& n, const std::vector<Kind>& a, bool top) {
        const auto& sigs = signatures(n.text);
        for (const Signature& s : sigs) {
            if (s.takes.size() != a.size()) continue;
            bool ok = true;
            for (std::size_t i = 0; i < a.size(); ++i) ok = ok && fits(s.takes[i], a[i]);
            if (!ok) continue;
            if (n.text == "polar" && !top)
                throw ExpressionError(n.column, "polar(…) asks for the answer in polar form, so it goes around the whole expression");
            if (s.gives == kSame && n.text != "polar") return n.text == "normalise" && a[0] == Kind::scalar ? Kind::scalar : a[0];
            return s.gives;
        }
        std::string takes;
        for (std::size_t i = 0; i < sigs.size(); ++i) takes += (i ? " or " : "") + std::string(sigs[i].words);
        throw ExpressionError(n.column, n.text + " takes " + takes + ", not " + kinds_phrase(a));
    }

    const Tree& t_;
    const Kinds& kinds_;
};

}  // namespace

Kind check_kinds(const Tree& tree, const Kinds& kinds) { return KindCheck(tree, kinds).of(tree.root, true); }

// --- mutations -------------------------------------------------------------------------

namespace {

/// The factors of a product chain a b c (explicit or implicit products, not by a scalar).
void factors(const Tree& t, int node, std::vector<int>& out) {
    const Node& n = t[node];
    if (n.op == Op::mul) {
        factors(t, n.args[0], out);
        factors(t, n.args[1], out);
    } else {
        out.push_back(node);
    }
}

std::string joined(const Tree& t, const std::vector<int>& nodes) {
    std::string s;
    for (int k : nodes) {
        const Node& n = t[k];
        const bool sum = n.op == Op::add || n.op == Op::sub || n.op == Op::neg;
        s += (s.empty() ? "" : " ") + (sum ? "(" + write(t, k).notes + ")" : write(t, k).notes);
    }
    return s;
}

/// x̄ for a one-letter x, conj(x) otherwise, as the notes write a conjugate.
std::string bar(const std::string& x) { return x.size() == 1 ? x + "\u0304" : "conj(" + x + ")"; }

}  // namespace

std::vector<Mutation> mutations(const Tree& t, const Kinds& kinds) {
    std::vector<Mutation> out;
    KindCheck check(t, kinds);
    for (int node = int(t.nodes.size()) - 1; node >= 0; --node) {
        const Node& n = t[node];
        const std::string here = write(t, node).notes;
        if (n.op == Op::mul) {
            const Kind a = check.of(n.args[0], false), b = check.of(n.args[1], false);
            if (a == Kind::scalar || b == Kind::scalar) continue;
            std::vector<int> fs;
            factors(t, node, fs);
            out.push_back({node, Change::swap_factors, Feedback::order_reversed,
                           "You computed " + joined(t, {n.args[1], n.args[0]}) + "; the exercise asks for " + here +
                               " (products of quaternions don't commute)."});
            if (fs.size() >= 3) {
                const std::vector<int> reversed(fs.rbegin(), fs.rend());
                out.push_back({node, Change::reverse_product, Feedback::order_reversed,
                               "You computed " + joined(t, reversed) + ", the factors in reverse order; the exercise asks for " + here + "."});
            }
            continue;
        }
        if (n.op != Op::call) continue;
        const Written x = write(t, n.args[0]);
        const bool simple = t[n.args[0]].op == Op::name;
        const std::string arg = simple ? x.notes : "(" + x.notes + ")";
        if (n.text == "inv")
            out.push_back({node, Change::inv_as_conj, Feedback::conjugate_not_inverse,
                           "You used the conjugate " + bar(x.notes) + " where the exercise has the inverse " + here + " = " +
                               bar(x.notes) + "/|" + x.notes + "|²."});
        if (n.text == "abs")
            out.push_back({node, Change::abs_squared, Feedback::modulus_squared,
                           "You computed " + here + "² where the exercise has " + here + ": take the square root."});
        if (n.text == "normalise")
            out.push_back({node, Change::abs_squared, Feedback::modulus_squared,
                           "You divided " + arg + " by |" + x.notes + "|²; normalising divides by |" + x.notes + "| itself."});
        if (n.text == "conj")
            out.push_back({node, Change::drop_conj, Feedback::conjugate_dropped,
                           "You left out the conjugation: you used " + x.notes + " where the exercise has " + here + "."});
        if (n.text == "rotor" || (n.text == "rotate" && n.args.size() == 3)) {
            const std::string angle = write(t, n.args.back()).notes, axis = write(t, n.args[n.args.size() - 2]).notes;
            out.push_back({node, Change::full_angle, Feedback::full_angle,
                           "You built the quaternion with the whole angle " + angle + ": a rotation through θ uses cos(θ/2) and sin(θ/2)."});
            out.push_back({node, Change::negated_angle, Feedback::wrong_direction,
                           "You turned through −" + (t[n.args.back()].op == Op::name ? angle : "(" + angle + ")") +
                               ", the other way: the rotation is anticlockwise about " + axis + "."});
            out.push_back({node, Change::raw_axis, Feedback::axis_not_normalised,
                           "You used the axis " + axis + " as it is: normalise it to a unit vector first."});
        }
        if (n.text == "rotate")
            out.push_back({node, Change::inverse_rotate, Feedback::wrong_direction,
                           "You computed q⁻¹ r q, the inverse rotation; the exercise asks for q r q⁻¹."});
    }
    return out;
}

// --- values and steps ------------------------------------------------------------------

namespace {

Quaternion quaternion_of_value(const Value& v) {
    switch (v.kind) {
        case Kind::scalar: return {v.components[0], 0, 0, 0};
        case Kind::complex: return {v.components[0], v.components[1], 0, 0};
        case Kind::quaternion: return Quaternion::of(v);
        case Kind::point: return Quaternion::pure(v.components[0], v.components[1], v.components[2]);
        default: throw InternalError("expression: no quaternion of a " + std::string(kind_name(v.kind)));
    }
}

Value as_kind(const Quaternion& q, Kind k) {
    switch (k) {
        case Kind::scalar: return Value::scalar(q.w());
        case Kind::complex: return Value::complex(q.w(), q.x());
        default: return q.to_value();
    }
}

Vec3 vec_of(const Value& v) { return {v.components[0], v.components[1], v.components[2]}; }

Kind wider(Kind a, Kind b) {
    const auto as_q = [](Kind k) { return k == Kind::point ? Kind::quaternion : k; };
    return of_rank(std::max(rank(as_q(a)), rank(as_q(b))));
}

ex exact_number(const std::string& literal) {
    numeric n = 0, scale = 1;
    bool after_point = false;
    for (char c : literal) {
        if (c == '.') {
            after_point = true;
            continue;
        }
        n = n * 10 + (c - '0');
        if (after_point) scale *= 10;
    }
    return n / scale;
}

Formula formula_of(const Written& w) { return {w.text, w.latex}; }

/// A value as one term of a sum or product: a point or matrix has its own brackets, and a
/// number needs them only when it is negative or a sum (√2/2 stays as it is).
Formula bracketed(const Value& v) {
    const Formula f = show(v);
    if (v.kind == Kind::point || v.kind == Kind::matrix) return f;
    if (v.kind == Kind::scalar && is_a<numeric>(v.components[0]) && !ex_to<numeric>(v.components[0]).is_negative()) return f;
    if (v.kind == Kind::scalar && !is_a<add>(v.components[0]) && !negative(v.components[0])) return f;
    return paren(f);
}

std::array<ex, 9> times(const std::array<ex, 9>& a, const std::array<ex, 9>& b) {
    std::array<ex, 9> out;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out[r * 3 + c] = canonical(a[r * 3] * b[c] + a[r * 3 + 1] * b[3 + c] + a[r * 3 + 2] * b[6 + c]);
    return out;
}

std::array<ex, 9> entries(const Value& v) {
    std::array<ex, 9> out;
    std::copy(v.components.begin(), v.components.end(), out.begin());
    return out;
}

/// The matrix of r ↦ q r q⁻¹: its columns are the images of the unit vectors.
std::array<ex, 9> rotation_matrix_of(const Quaternion& q) {
    std::array<ex, 9> m;
    const Quaternion inv = q.inverse();
    for (int c = 0; c < 3; ++c) {
        const Quaternion e = Quaternion::pure(c == 0, c == 1, c == 2);
        const Quaternion image = q * e * inv;
        m[c] = image.x(), m[3 + c] = image.y(), m[6 + c] = image.z();
    }
    return m;
}

class Evaluator {
public:
    Evaluator(const Tree& t, const Values& values, std::vector<Step>* steps, const Mutation* m, Worked* worked)
        : t_(t), values_(values), steps_(steps), mutation_(m), memo_(worked ? *worked : own_) {}

    Value at(int node) {
        // a subtree of numbers alone ((1, 1, 1), 3i, 120deg) is data, not working
        std::vector<Step>* const saved = steps_;
        if (steps_ && node != t_.root && !mentions_name(node)) steps_ = nullptr;  // the whole exercise is always worked
        Value v = at_node(node);
        steps_ = saved;
        return v;
    }

private:
    bool mentions_name(int node) const {
        const Node& n = t_[node];
        if (n.op == Op::name) return true;
        return std::any_of(n.args.begin(), n.args.end(), [&](int a) { return mentions_name(a); });
    }

    Value at_node(int node) {
        const Node& n = t_[node];
        const bool mutated = mutation_ && mutation_->node == node;
        const Written w = write(t_, node);
        // a subexpression met again is computed once, its steps written once
        if (!mutated && worked(n)) {
            if (auto it = memo_.find(w.text); it != memo_.end()) return it->second;
        }
        Value v = compute(n, w, mutated);
        guard(v, w);
        if (!mutated && worked(n)) memo_.emplace(w.text, v);
        return v;
    }

    /// The bounds of the answer reader on every intermediate value, so that ((q^12)^12)^12 is
    /// refused in microseconds rather than worked for minutes.
    static void guard(const Value& v, const Written& w) {
        for (const ex& c : v.components)
            if (has_more_nodes_than(c, reading::ReaderBounds::max_expr_nodes) || bits_of(c) > kMaxBits)
                throw DomainError(w.text + " grows too large to work with exactly");
    }
    static constexpr long kMaxBits = reading::ReaderBounds::max_magnitude_bits;
    /// The bits of the largest rational number in e (numerator and denominator together).
    static long bits_of(const ex& e) {
        if (is_a<numeric>(e)) {
            const numeric& n = ex_to<numeric>(e);
            if (!n.is_rational()) return 0;
            return n.numer().int_length() + n.denom().int_length();
        }
        long most = 0;
        for (std::size_t i = 0; i < e.nops() && most <= kMaxBits; ++i) most = std::max(most, bits_of(e.op(i)));
        return most;
    }

    static bool worked(const Node& n) { return n.op != Op::number && n.op != Op::unit && n.op != Op::pi && n.op != Op::name; }
    bool writing() const { return steps_ != nullptr; }

    void one_line(const Written& w, const Formula& middle, const Value& v, const std::string& title) {
        if (!writing()) return;
        std::vector<MathLine> lines{line(formula_of(w), middle)};
        if (middle.text != show(v).text) lines.push_back(cont(show(v)));
        steps_->push_back(make_step(prose(title + " ") + inline_math(formula_of(w)), lines, v));
    }

    Value compute(const Node& n, const Written& w, bool mutated) {
        switch (n.op) {
            case Op::number: return Value::scalar(exact_number(n.text));
            case Op::pi: return Value::scalar(Pi);
            case Op::unit: return n.text == "i" ? Value::complex(0, 1) : n.text == "j" ? Quaternion(0, 0, 1, 0).to_value() : Quaternion(0, 0, 0, 1).to_value();
            case Op::name: return values_.at(n.text);
            case Op::degrees: return Value::scalar(canonical(at(n.args[0]).components[0] * Pi / 180));
            case Op::tuple: case Op::matrix: {
                std::vector<ex> c;
                for (int a : n.args) c.push_back(canonical(at(a).components[0]));
                if (n.op == Op::matrix) return Value::matrix(c);
                return c.size() == 3 ? Value::point(c[0], c[1], c[2]) : Quaternion(c[0], c[1], c[2], c[3]).to_value();
            }
            case Op::neg: {
                Value v = at(n.args[0]);
                for (ex& c : v.components) c = canonical(-c);
                return v;
            }
            case Op::add: case Op::sub: return sum(n, w);
            case Op::mul: {
                if (mutated) return mutated_product(n);
                const Value a = at(n.args[0]);  // left first: the steps in the order they are written
                const Value b = at(n.args[1]);
                return product(a, b, w);
            }
            case Op::div: return quotient(n, w);
            case Op::pow: return power(n, w);
            case Op::call: return call(n, w, mutated);
        }
        return {};
    }

    Value sum(const Node& n, const Written& w) {
        const Value a = at(n.args[0]), b = at(n.args[1]);
        const int sign = n.op == Op::add ? 1 : -1;
        Value v;
        if (a.kind == Kind::point || a.kind == Kind::matrix) {
            v = a;
            for (std::size_t i = 0; i < v.components.size(); ++i) v.components[i] = canonical(a.components[i] + sign * b.components[i]);
        } else {
            const Quaternion q = quaternion_of_value(a) + quaternion_of_value(b).scaled(sign);
            v = as_kind(q, wider(a.kind, b.kind));
        }
        if (writing())
            one_line(w, bracketed(a) + sym(sign > 0 ? " + " : " - ") + bracketed(b), v,
                     n.op == Op::add ? "Add, component by component:" : "Subtract, component by component:");
        return v;
    }

    /// a b: scaled, a matrix product, or a product of quaternions expanded term by term.
    Value product(const Value& a, const Value& b, const Written& w) {
        if (a.kind == Kind::scalar || b.kind == Kind::scalar) {
            const Value& s = a.kind == Kind::scalar ? a : b;
            Value v = a.kind == Kind::scalar ? b : a;
            for (ex& c : v.components) c = canonical(c * s.components[0]);
            if (writing() && a.kind == Kind::scalar && b.kind == Kind::scalar)
                one_line(w, bracketed(a) + sym(" * ", "\\cdot ") + bracketed(b), v, "Multiply");
            else if (writing())
                one_line(w, bracketed(s) + sym(" ", "\\,") + bracketed(a.kind == Kind::scalar ? b : a), v, "Multiply out");
            return v;
        }
        if (a.kind == Kind::matrix) {
            if (b.kind == Kind::matrix) {
                Value v = Value::matrix(std::vector<ex>(9));
                const auto m = times(entries(a), entries(b));
                v.components.assign(m.begin(), m.end());
                if (writing()) one_line(w, show(a) + show(b), v, "Multiply the matrices, row by column:");
                return v;
            }
            const auto m = entries(a);
            const Value v = Value::point(canonical(m[0] * b.components[0] + m[1] * b.components[1] + m[2] * b.components[2]),
                                         canonical(m[3] * b.components[0] + m[4] * b.components[1] + m[5] * b.components[2]),
                                         canonical(m[6] * b.components[0] + m[7] * b.components[1] + m[8] * b.components[2]));
            if (writing()) one_line(w, show(a) + show(b), v, "Apply the matrix:");
            return v;
        }
        const Quaternion p = quaternion_of_value(a), q = quaternion_of_value(b);
        if (writing() && a.kind == Kind::complex && b.kind == Kind::complex) {
            auto [written, product] = multiply_steps(formula_of(w), {p.w(), p.x()}, {q.w(), q.x()});
            for (Step& st : written) steps_->push_back(std::move(st));
            return Value::complex(product.first, product.second);
        }
        Quaternion r;
        if (!writing()) r = p * q;
        else if (!factored_product(p, q, w, r))
            r = expand_product(formula_of(w), p, q, *steps_, prose("Expand ") + inline_math(formula_of(w)) + prose(" term by term"));
        return as_kind(r, wider(a.kind, b.kind));
    }

    /// q = c q' with q' of whole numbers and c = 1/(the common denominator); nullopt when q has
    /// whole components already, or components that are not all rational.
    static std::optional<std::pair<numeric, Quaternion>> common_denominator(const Quaternion& q) {
        numeric d = 1;
        for (const ex& c : q.components()) {
            if (!is_a<numeric>(c) || !ex_to<numeric>(c).is_rational()) return std::nullopt;
            d = lcm(d, ex_to<numeric>(c).denom());
        }
        if (d == 1) return std::nullopt;
        return std::make_pair(numeric(1) / d, q.scaled(d));
    }

    /// A product with fractions, as a lecturer writes it: the common denominators taken out,
    /// the whole numbers multiplied term by term, then scaled back. False when neither factor
    /// has a common denominator to take out.
    bool factored_product(const Quaternion& p, const Quaternion& q, const Written& w, Quaternion& out) {
        const auto fp = common_denominator(p), fq = common_denominator(q);
        if (!fp && !fq) return false;
        const numeric scale = (fp ? fp->first : numeric(1)) * (fq ? fq->first : numeric(1));
        const Quaternion p_whole = fp ? fp->second : p, q_whole = fq ? fq->second : q;
        const Formula inner = paren(show(p_whole)) + paren(show(q_whole));
        steps_->push_back(make_step("Take out the common denominators", {line(formula_of(w), show(ex(scale)) + sym(" ", "\\,") + inner)}));
        const Quaternion whole = expand_product(inner, p_whole, q_whole, *steps_, prose("Expand the product of whole numbers term by term"));
        out = whole.scaled(scale);
        steps_->push_back(make_step(prose("Multiply by ") + inline_math(show(ex(scale))),
                                    {line(formula_of(w), show(ex(scale)) + sym(" ", "\\,") + paren(show(whole))), cont(show(out))},
                                    out.to_value()));
        return true;
    }

    Value mutated_product(const Node& n) {
        if (mutation_->change == Change::swap_factors) {
            const Value a = at(n.args[0]);
            const Value b = at(n.args[1]);
            return product(b, a, {});
        }
        std::vector<int> fs;
        factors(t_, t_.root == -1 ? 0 : int(&n - &t_.nodes[0]), fs);
        Value v = at(fs.back());
        for (auto it = fs.rbegin() + 1; it != fs.rend(); ++it) v = product(v, at(*it), {});
        return v;
    }

    Value inverse(const Value& a, const Written& of, const Written& w) {
        if (a.kind == Kind::scalar) {
            if (canonical(a.components[0]).is_zero()) throw DomainError(of.text + " is 0, which has no inverse");
            const Value v = Value::scalar(canonical(1 / a.components[0]));
            one_line(w, sym("1/" + paren(show(a)).text, "\\frac{1}{" + show(a).latex + "}"), v, "The reciprocal");
            return v;
        }
        const Quaternion q = quaternion_of_value(a);
        if (q.is_zero()) throw DomainError(of.text + " is 0, which has no inverse");
        const Quaternion inv = q.inverse();
        const Value v = as_kind(inv, a.kind);
        if (writing()) {
            const Formula name = formula_of(of);
            steps_->push_back(make_step(
                prose("The inverse ") + inline_math(formula_of(w)) + prose(": the conjugate divided by the squared modulus"),
                {line(sym("|" + of.text + "|^2", "\\left|" + of.latex + "\\right|^2"), raw_sum(squares_of(std::vector<ex>(q.components().begin(), q.components().end())))),
                 cont(show(q.squaredNorm())),
                 line(formula_of(w), sym("conj(" + of.text + ")/|" + of.text + "|^2", "\\frac{\\overline{" + of.latex + "}}{\\left|" + of.latex + "\\right|^2}")),
                 cont(show_factored(inv)), cont(show(v))},
                v));
            (void)name;
        }
        return v;
    }

    Value quotient(const Node& n, const Written& w) {
        const Value a = at(n.args[0]), b = at(n.args[1]);
        if (b.kind == Kind::scalar) {
            if (canonical(b.components[0]).is_zero()) throw DomainError(write(t_, n.args[1]).text + " is 0: a division by zero");
            Value v = a;
            for (ex& c : v.components) c = canonical(c / b.components[0]);
            one_line(w, bracketed(a) + sym("/" + bracketed(b).text, "\\,/\\," + bracketed(b).latex), v, "Divide");
            return v;
        }
        if (b.kind == Kind::complex && a.kind != Kind::quaternion && a.kind != Kind::point) return complex_quotient(a, b, n, w);
        const Written bw = write(t_, n.args[1]);
        const bool simple = t_[n.args[1]].op == Op::name || t_[n.args[1]].op == Op::call;
        const Written inv_w{(simple ? bw.text : "(" + bw.text + ")") + "^-1", (simple ? bw.latex : "\\left(" + bw.latex + "\\right)") + "^{-1}",
                            (simple ? bw.notes : "(" + bw.notes + ")") + "⁻¹"};
        const Value binv = inverse(b, bw, inv_w);
        return product(a, binv, w);
    }

    /// The exponent: written, or a given whole number from −12 to 12.
    long exponent_of(const Node& n) {
        if (n.args.size() < 2) return n.exponent;
        const ex e = at(n.args[1]).components[0];
        if (!is_a<numeric>(e) || !ex_to<numeric>(e).is_integer() || abs(ex_to<numeric>(e)) > Bounds::max_exponent) {
            int named = n.args[1];
            if (t_[named].op == Op::neg) named = t_[named].args[0];
            const std::string why = "the exponent " + write(t_, n.args[1]).text + " = " + show(e).text + " is not a whole number from -12 to 12";
            if (t_[named].op == Op::name) throw ParamError(t_[named].text, why);  // the given it is about
            throw DomainError(why);
        }
        return ex_to<numeric>(e).to_long();
    }

    /// z/w as complex.div and the notes divide: top and bottom times w̄, so the bottom is |w|².
    Value complex_quotient(const Value& a, const Value& b, const Node& n, const Written& w) {
        const Quaternion z = quaternion_of_value(a), d = quaternion_of_value(b);
        if (d.is_zero()) throw DomainError(write(t_, n.args[1]).text + " is 0: a division by zero");
        const ex n2 = canonical(d.w() * d.w() + d.x() * d.x());
        const Value v = Value::complex(canonical((z.w() * d.w() + z.x() * d.x()) / n2), canonical((z.x() * d.w() - z.w() * d.x()) / n2));
        if (!writing()) return v;
        const Formula top = paren(show(a)), bottom = paren(show(b)), conj = paren(show_complex(d.w(), canonical(-d.x())));
        steps_->push_back(make_step(prose("Multiply top and bottom by the conjugate of the bottom"),
                                    {line(formula_of(w), Formula{top.text + conj.text + "/(" + bottom.text + conj.text + ")",
                                                                 "\\frac{" + top.latex + conj.latex + "}{" + bottom.latex + conj.latex + "}"})}));
        auto [product, numerator] = multiply_steps(top + conj, {z.w(), z.x()}, {d.w(), canonical(-d.x())});
        for (Step& st : product) steps_->push_back(std::move(st));
        const Formula num = show_complex(numerator.first, numerator.second);
        steps_->push_back(make_step(prose("The bottom is ") + inline_math("|w|² = x² + y²", "|w|^2 = x^2 + y^2") + prose(": divide by it"),
                                    {line(bottom + conj, raw_sum(squares_of({d.w(), d.x()}))), cont(show(n2)),
                                     line(formula_of(w), Formula{"(" + num.text + ")/" + show(n2).text, "\\frac{" + num.latex + "}{" + show(n2).latex + "}"}),
                                     cont(show(v))},
                                    v));
        return v;
    }

    Value power(const Node& n, const Written& w) {
        const Value base = at(n.args[0]);
        const long exponent = exponent_of(n);
        const Written bw = write(t_, n.args[0]);
        Value b = base;
        if (exponent < 0) b = inverse(base, bw, exponent == -1 ? w : Written{bw.text + "^-1", bw.latex + "^{-1}", bw.notes + "⁻¹"});
        if (exponent == -1) return b;
        const long e = std::labs(exponent);
        if (e == 0) return as_kind(Quaternion(1, 0, 0, 0), base.kind);
        const Quaternion q = quaternion_of_value(b);
        Quaternion r = q;
        std::vector<MathLine> lines;
        for (long k = 2; k <= e; ++k) {
            r = r * q;
            const std::string ks = std::to_string(exponent < 0 ? -k : k);
            lines.push_back(line(sym(bw.text + "^" + ks, "{" + bw.latex + "}^{" + ks + "}"), show(as_kind(r, base.kind))));
        }
        const Value v = as_kind(r, base.kind);
        if (writing() && !lines.empty())
            steps_->push_back(make_step(prose("The powers of ") + inline_math(formula_of(bw)) + prose(", one factor at a time, up to ") +
                                            inline_math(formula_of(w)), lines, v));
        return v;
    }

    Quaternion rotor_of(const Node& n, const Value& axis, const Value& angle, std::vector<Step>* steps) {
        Vec3 u = vec_of(axis);
        if (canonical(u[0]).is_zero() && canonical(u[1]).is_zero() && canonical(u[2]).is_zero())
            throw DomainError("the axis " + write(t_, n.args[n.args.size() - 2]).text + " is the zero vector");
        ex theta = angle.components[0];
        // as the rotation families: an angle in degrees or a multiple of π, so the key is in closed form
        if (!rational_multiple_of_pi(theta))
            throw DomainError("the angle " + write(t_, n.args.back()).text + " = " + show(theta).text +
                              " is not a rational multiple of pi: give it in degrees (120deg) or as a multiple of pi (2pi/3)");
        const bool mutated = mutation_ && mutation_->node == int(&n - &t_.nodes[0]);
        if (mutated && mutation_->change == Change::full_angle) theta = canonical(2 * theta);
        if (mutated && mutation_->change == Change::negated_angle) theta = canonical(-theta);
        if (mutated && mutation_->change == Change::raw_axis) {
            const ex half = canonical(theta / 2), s = exact_sin(half);
            return Quaternion(exact_cos(half), canonical(s * u[0]), canonical(s * u[1]), canonical(s * u[2]));
        }
        if (steps) return build_rotation(u, theta, *steps);
        return rotation_quaternion(u, theta);
    }

    Value rotated(const Node& n, const std::vector<Value>& a, bool mutated) {
        const Vec3 r = vec_of(a[0]);
        Quaternion q;
        Vec3 axis{0, 0, 0};
        ex angle = 0;
        const std::string q_text = a.size() == 3 ? "rotor(" + write(t_, n.args[1]).text + ", " + write(t_, n.args[2]).text + ")"
                                                 : write(t_, n.args[1]).text;
        const auto found = [&](const std::string& text) { return mutated ? memo_.end() : memo_.find(text); };
        if (a.size() == 3) {
            const auto it = found(q_text);  // the rotor of an earlier part
            q = it != memo_.end() ? Quaternion::of(it->second) : rotor_of(n, a[1], a[2], steps_);
            axis = vec_of(a[1]), angle = a[2].components[0];
        } else {
            q = quaternion_of_value(a[1]);
        }
        if (q.is_zero()) throw DomainError("rotate: " + write(t_, n.args[1]).text + " is 0, which turns nothing");
        if (mutated && mutation_->change == Change::inverse_rotate) {
            const Quaternion image = q.inverse() * Quaternion::pure(r[0], r[1], r[2]) * q;
            return Value::point(image.x(), image.y(), image.z());
        }
        if (mutated && mutation_->change == Change::raw_axis) {  // q r q̄ with q built from the raw axis
            const Quaternion image = q * Quaternion::pure(r[0], r[1], r[2]) * q.conjugate();
            return Value::point(image.x(), image.y(), image.z());
        }
        if (!writing()) return point_value(rotate(q, r));
        const bool unit = canonical(q.squaredNorm() - 1).is_zero();
        const auto earlier = found("inv(" + q_text + ")");  // q⁻¹ found in an earlier part
        const Quaternion inv = earlier != memo_.end() ? Quaternion::of(earlier->second)
                               : unit ? unit_inverse(q, *steps_)
                                      : Quaternion::of(inverse(q.to_value(), {"q", "q", "q"}, {"q^-1", "q^{-1}", "q⁻¹"}));
        // the next part that turns by the same q finds both worked out
        memo_.emplace(q_text, q.to_value());
        memo_.emplace("inv(" + q_text + ")", inv.to_value());
        return point_value(rotate_steps(q, inv, r, "r", *steps_, axis, angle));
    }

    Value call(const Node& n, const Written& w, bool mutated) {
        std::vector<Value> a;
        if (n.text == "rotor" || n.text == "rotate") {
            for (int arg : n.args) a.push_back(at(arg));
            if (n.text == "rotate") return rotated(n, a, mutated);
            return rotor_of(n, a[0], a[1], steps_).to_value();
        }
        for (int arg : n.args) a.push_back(at(arg));
        const Written x = write(t_, n.args[0]);
        const std::string& f = n.text;
        const change_t change = mutated ? mutation_->change : Change(255);
        if (f == "conj") {
            if (change == Change::drop_conj) return a[0];
            if (a[0].kind == Kind::scalar) return a[0];
            const Value v = as_kind(quaternion_of_value(a[0]).conjugate(), a[0].kind);
            one_line(w, show(v), v, "The conjugate");
            return v;
        }
        if (f == "inv") {
            if (change == Change::inv_as_conj) return as_kind(quaternion_of_value(a[0]).conjugate(), a[0].kind);
            return inverse(a[0], x, w);
        }
        if (f == "abs" || f == "normalise") return modulus(f, a[0], x, w, change == Change::abs_squared);
        if (f == "re" || f == "im") {
            const Quaternion q = quaternion_of_value(a[0]);  // a number is a complex number is a quaternion
            const Value v = Value::scalar(f == "re" ? q.w() : q.x());
            one_line(w, show(v), v, f == "re" ? "The real part" : "The imaginary part");
            return v;
        }
        if (f == "arg" || f == "polar") return argument(f, a[0], x, w);
        if (f == "matrix") {
            const Quaternion q = quaternion_of_value(a[0]);
            if (q.is_zero()) throw DomainError("matrix: " + x.text + " is 0, which turns nothing");
            const auto m = rotation_matrix_of(q);
            const Value v = Value::matrix(std::vector<ex>(m.begin(), m.end()));
            if (writing())
                steps_->push_back(make_step(prose("The matrix of ") + inline_math("r ↦ q r q⁻¹", "r \\mapsto q\\,r\\,q^{-1}") +
                                                prose(": its columns are the images of i, j and k"),
                                            {line(formula_of(w), show(v))}, v));
            return v;
        }
        if (f == "slerp") return interpolated(a, w);
        if (f == "dot") {  // of points, or of quaternions as 4-vectors (q₁·q₂ = cos Ω)
            const bool points = a[0].kind == Kind::point;
            const Value v = Value::scalar(points ? dot(vec_of(a[0]), vec_of(a[1])) : dot4(quaternion_of_value(a[0]), quaternion_of_value(a[1])));
            one_line(w, sym(show(a[0]).text + " . " + show(a[1]).text, show(a[0]).latex + "\\cdot" + show(a[1]).latex), v, "The dot product");
            return v;
        }
        if (f == "cross") {
            const Value v = point_value(cross(vec_of(a[0]), vec_of(a[1])));
            one_line(w, sym(show(a[0]).text + " x " + show(a[1]).text, show(a[0]).latex + "\\times" + show(a[1]).latex), v, "The cross product");
            return v;
        }
        if (f == "vec") {
            const Quaternion q = quaternion_of_value(a[0]);
            const Value v = point_value({q.x(), q.y(), q.z()});
            one_line(w, show(v), v, "The vector part");
            return v;
        }
        const ex arg = a[0].components[0];
        if (f == "sqrt") {
            if (is_a<numeric>(arg) && ex_to<numeric>(arg).is_negative()) throw DomainError("sqrt of the negative number " + show(arg).text);
            const Value v = Value::scalar(exact_sqrt(arg));
            one_line(w, show(v), v, "The square root");
            return v;
        }
        const Value v = Value::scalar(f == "cos" ? exact_cos(arg) : exact_sin(arg));
        one_line(w, show(v), v, f == "cos" ? "The cosine" : "The sine");
        return v;
    }
    using change_t = Change;

    Value modulus(const std::string& f, const Value& a, const Written& x, const Written& w, bool squared) {
        const ex n2 = a.kind == Kind::point ? dot(vec_of(a), vec_of(a)) : quaternion_of_value(a).squaredNorm();
        const ex size = squared ? n2 : exact_sqrt(n2);
        if (f == "abs") {
            const Value v = Value::scalar(size);
            if (writing())
                steps_->push_back(make_step(prose("The modulus ") + inline_math(formula_of(w)),
                                            {line(formula_of(w), sqrt_of(raw_sum(squares_of(a.components)))), cont(show(v))}, v));
            return v;
        }
        if (canonical(n2).is_zero()) throw DomainError(x.text + " is 0, which has no direction");
        Value v = a;
        for (ex& c : v.components) c = canonical(c / size);
        if (writing())
            steps_->push_back(make_step(prose("Normalise ") + inline_math(formula_of(x)) + prose(": divide by its modulus"),
                                        {line(sym("|" + x.text + "|", "\\left|" + x.latex + "\\right|"), sqrt_of(raw_sum(squares_of(a.components)))),
                                         cont(show(size)), line(formula_of(w), show(v))},
                                        v));
        return v;
    }

    /// The argument of x + iy as pπ/q when it is one, proven: (cos θ + i sin θ)⁴ at θ = 20° has
    /// components in cos(2π/9), and atan of their ratio is exactly 4π/9. Candidates come from a
    /// double, q ≤ 360; one is kept only when y cos θ − x sin θ = 0 is decided exactly and
    /// x cos θ + y sin θ > 0. nullopt when x and y are plain numbers (the table has those).
    static std::optional<ex> table_argument(const ex& x, const ex& y) {
        if (is_a<numeric>(x) && is_a<numeric>(y)) return std::nullopt;
        const double a = std::atan2(approx(y), approx(x));
        if (!std::isfinite(a)) return std::nullopt;
        for (long q = 1; q <= 360; ++q) {
            const double p = std::round(a * q / M_PI);
            if (std::fabs(a - p * M_PI / q) > 1e-9) continue;
            ex theta = canonical(numeric(long(p), q) * Pi);
            if (approx(theta) < 0) theta = canonical(theta + 2 * Pi);
            const ex c = exact_cos(theta), sn = exact_sin(theta);
            const ex off = canonical(y * c - x * sn);
            const bool on_line = is_zero_exactly(off) == Truth::yes || zero_in_cyclotomic_field(off) == Truth::yes;
            if (on_line && approx(x * c + y * sn) > 0) return theta;
            return std::nullopt;  // the first candidate close enough is the only one a double can tell
        }
        return std::nullopt;
    }

    Value argument(const std::string& f, const Value& z, const Written& x, const Written& w) {
        const ex re = z.components[0], im = z.kind == Kind::complex ? z.components[1] : ex(0);
        if (canonical(re).is_zero() && canonical(im).is_zero()) throw DomainError(x.text + " is 0, which has no argument");
        const Argument arg = principal_argument(re, im, ArgRange::zero_to_two_pi);
        const ex theta = table_argument(re, im).value_or(arg.theta);
        const ex r = exact_sqrt(reduce_cyclotomic(canonical(re * re + im * im)));
        const Value v = f == "arg" ? Value::scalar(theta) : Value::polar(r, theta);
        if (writing()) {
            std::vector<MathLine> lines;
            if (f == "polar") lines.push_back(line(sym("r"), sqrt_of(raw_sum(squares_of({re, im})))));
            if (f == "polar") lines.push_back(cont(show(r)));
            lines.push_back(line(sym("theta", "\\theta"), show(theta)));
            steps_->push_back(make_step(prose(f == "arg" ? "The argument of " : "The polar form of ") + inline_math(formula_of(x)) +
                                            prose(f == "arg" ? ", in [0, 2π), from the quadrant" : ": the modulus, and the argument in [0, 2π) from the quadrant"),
                                        lines, v));
        }
        (void)w;
        return v;
    }

    /// Two rotors about one axis n̂, q = cos α + sin α n̂, in the closed form rotation.slerp uses.
    static std::optional<Quaternion> about_one_axis(const Quaternion& q1, const Quaternion& q2, const Slerp& s) {
        const Vec3 v1{q1.x(), q1.y(), q1.z()}, v2{q2.x(), q2.y(), q2.z()};
        const Vec3 c = cross(v1, v2);
        if (canonical(dot(v1, v1)).is_zero() || !canonical(dot(c, c)).is_zero()) return std::nullopt;
        const auto alpha = table_acos(q1.w()), beta = table_acos(q2.w());  // sin α = |v₁| ≥ 0
        if (!alpha || !beta) return std::nullopt;
        // n̂ = v₁ / sin α: the square root of sin²α would not simplify back to sin α
        const ex sin_alpha = exact_sin(*alpha);
        const Vec3 n{canonical(v1[0] / sin_alpha), canonical(v1[1] / sin_alpha), canonical(v1[2] / sin_alpha)};
        const ex b = negative(dot(v2, n)) ? -*beta : *beta;
        return slerp_about_one_axis(n, canonical(2 * *alpha), n, canonical(2 * b), s);
    }

    /// slerp where Ω is off the table, so slerp_of refuses it: rotors about one axis (20° to
    /// 100° is 60° halfway) and the halfway point (q₁ + q₂)/|q₁ + q₂| stay exact.
    enum class Route { weights, one_axis, halfway };  ///< how slerp was worked out
    static std::optional<std::pair<Quaternion, Route>> closed_form(const Quaternion& q1, const Quaternion& q2, const ex& t, Slerp& s) {
        s.q1 = q1, s.q2 = q2, s.t = t, s.flipped = negative(dot4(q1, q2));
        s.end = s.flipped ? -q2 : q2;
        s.dot = canonical(s.flipped ? -dot4(q1, q2) : dot4(q1, q2));
        if (const auto one_axis = about_one_axis(q1, q2, s)) return std::make_pair(*one_axis, Route::one_axis);
        if (t.is_equal(numeric(1, 2))) return std::make_pair((q1 + s.end).normalized(), Route::halfway);
        return std::nullopt;
    }

    Value interpolated(const std::vector<Value>& a, const Written& w) {
        const Quaternion q1 = quaternion_of_value(a[0]), q2 = quaternion_of_value(a[1]);
        const ex t = a[2].components[0];
        for (const Quaternion* q : {&q1, &q2})
            if (!canonical(q->squaredNorm() - 1).is_zero()) throw DomainError("slerp: " + show(*q).text + " is not a unit quaternion");
        Slerp s;
        Route route = Route::weights;
        try {
            s = slerp_of(q1, q2, t, false, false);
            if (!s.same) {
                const auto one_axis = about_one_axis(q1, q2, s);
                s.result = one_axis ? *one_axis : reduced(s.result);
            }
        } catch (const ParamError& e) {
            const auto exact = closed_form(q1, q2, t, s);
            if (!exact) throw DomainError(std::string("slerp: ") + e.what());
            std::tie(s.result, route) = *exact;
        }
        for (const ex& c : s.result.components())
            if (irrational_denominator(c)) throw DomainError("slerp's weights leave trig below a fraction bar; choose quaternions that meet at a table angle");
        const Value v = s.result.to_value();
        if (!writing()) return v;
        std::vector<MathLine> lines{line(sym("q1.q2", "q_1 \\cdot q_2"), show(dot4(q1, q2)))};
        if (s.flipped)  // the shorter arc: −q₂ is the same orientation, and meets q₁ at less than 90°
            lines.push_back(line(sym("q1.(-q2)", "q_1 \\cdot (-q_2)"), show(s.dot)));
        if (route == Route::weights) lines.push_back(line(sym("Omega", "\\Omega"), show(s.omega)));
        steps_->push_back(make_step(prose("The angle between the two: ") + inline_math("cos Ω = q₁·q₂", "\\cos\\Omega = q_1\\cdot q_2") +
                                        (s.flipped ? prose(", negative, so q₂ is replaced by −q₂ for the shorter arc") : prose("")),
                                    lines));
        if (route != Route::weights)
            steps_->push_back(make_step(route == Route::halfway
                                            ? prose("Halfway, slerp is the sum normalised: ") + inline_math("(q₁ + q₂)/|q₁ + q₂|", "\\frac{q_1 + q_2}{|q_1 + q_2|}")
                                            : prose("Both turn about one axis n̂: slerp turns through the angle in between, ") +
                                                  inline_math("(1 − t)α + tβ", "(1 - t)\\alpha + t\\beta"),
                                        {line(formula_of(w), show(v))}, v));
        else
            steps_->push_back(make_step(prose("Weigh the two by ") + inline_math("sin((1−t)Ω)/sin Ω", "\\frac{\\sin((1-t)\\Omega)}{\\sin\\Omega}") +
                                            prose(" and ") + inline_math("sin(tΩ)/sin Ω", "\\frac{\\sin(t\\Omega)}{\\sin\\Omega}"),
                                        {line(formula_of(w), show(s.a) + sym(" ", "\\,") + paren(show(s.q1)) + sym(" + ") + show(s.b) +
                                                                 sym(" ", "\\,") + paren(show(s.end))),
                                         cont(show(v))},
                                        v));
        return v;
    }

    const Tree& t_;
    const Values& values_;
    std::vector<Step>* steps_;
    const Mutation* mutation_;
    Worked own_;
    Worked& memo_;
};

}  // namespace

Value evaluate(const Tree& tree, const Values& values, std::vector<Step>* steps, const Mutation* mutation, Worked* worked) {
    return Evaluator(tree, values, steps, mutation, worked).at(tree.root);
}

bool same_value(const Value& a, const Value& b) {
    if (a.kind != b.kind || a.components.size() != b.components.size()) return false;
    for (std::size_t i = 0; i < a.components.size(); ++i)
        if (!canonical(a.components[i] - b.components[i]).is_zero()) return false;
    return true;
}

}  // namespace hamilton::expression
