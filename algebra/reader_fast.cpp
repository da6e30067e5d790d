// The fast exact reader (fast_reader.h): the reader's lexer and parser, then an evaluator over
// ℚ(√2, √3, …) in machine integers that mirrors read_answer's (reader.cpp) step by step —
// the same kinds, the same bounds, the same work accounting — and declines whatever it
// cannot read to exactly the same value. Declining is always safe: read_answer decides then.
#include "algebra/fast_reader.h"

#include "algebra/reader_bounds.h"
#include "algebra/reader_syntax.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <utility>

namespace hamilton {

namespace {

using namespace reading;

/// Thrown to decline: read_answer must read this answer.
/// The fast reader's way of saying "not mine": read_answer reads the input instead.
struct Decline : Error {
    Decline() : Error("the fast reader declines", Status::failure) {}
};

[[noreturn]] void decline() { throw Decline{}; }

// The bounds are read_answer's own (reader_bounds.h); only the term count is ours: what a
// Surd holds, so a value read_answer keeps within max_expr_nodes may still decline here.
constexpr std::size_t kMaxTerms = Surd::kCapacity;
static_assert(kMaxTerms < ReaderBounds::max_expr_nodes, "a value the fast reader keeps is within read_answer's bound");

/// A real value during evaluation: a surd s, or a rational multiple of π (angles only).
/// π and the surds are linearly independent over ℚ (π is transcendental), so a sum of
/// both is no field element here: such values decline.
struct Num {
    Surd s;
    Rational pi;  // the value is s + pi·π with s = 0 or pi = 0

    Num() = default;
    Num(const Surd& v) : s(v) {}  // NOLINT
    static Num of_pi(const Rational& q) {
        Num n;
        n.pi = q;
        return n;
    }
    bool is_zero() const { return s.is_zero() && pi.is_zero(); }
    bool is_pi() const { return !pi.is_zero(); }
    bool is_rational() const { return !is_pi() && s.is_rational(); }
    Rational rational() const { return s.rational(); }
    /// term_count() of reader.cpp: the terms of the canonical sum (a number or a monomial: 1).
    std::size_t terms() const { return is_pi() || s.size() == 0 ? 1 : s.size(); }
};

Num operator+(const Num& a, const Num& b) {
    Num r;
    r.s = a.s + b.s;
    r.pi = a.pi + b.pi;
    if (!r.s.is_zero() && !r.pi.is_zero()) decline();  // surd + π: not kept
    if (r.s.size() > kMaxTerms) decline();
    return r;
}
Num operator-(const Num& a) {
    Num r;
    r.s = -a.s;
    r.pi = -a.pi;
    return r;
}
Num operator-(const Num& a, const Num& b) { return a + (-b); }
Num operator*(const Num& a, const Num& b) {
    if (a.is_zero() || b.is_zero()) return Num();
    if (a.is_pi() || b.is_pi()) {
        if (a.is_pi() && b.is_rational()) return Num::of_pi(a.pi * b.rational());
        if (b.is_pi() && a.is_rational()) return Num::of_pi(b.pi * a.rational());
        decline();  // π², π√2: not kept
    }
    Num r(a.s * b.s);
    if (r.s.size() > kMaxTerms) decline();
    return r;
}
Num inverse_of(const Num& a) {
    if (a.is_pi() || a.is_zero()) decline();  // 1/π is not kept; 1/0 is read_answer's error
    return Num(a.s.inverse());
}

using Val = std::array<Num, 4>;

bool is_real(const Val& q) { return q[1].is_zero() && q[2].is_zero() && q[3].is_zero(); }
bool is_zero(const Val& q) { return q[0].is_zero() && is_real(q); }
Val scalar(const Num& v) { return {v, Num(), Num(), Num()}; }

Val operator+(const Val& a, const Val& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]}; }
Val operator-(const Val& a, const Val& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]}; }
Val operator-(const Val& a) { return {-a[0], -a[1], -a[2], -a[3]}; }
Val scaled(const Val& a, const Num& s) { return {s * a[0], s * a[1], s * a[2], s * a[3]}; }

Val hamilton_product(const Val& a, const Val& b) {
    // (w + v)(w' + v') = ww' − v·v' + w v' + w' v + v × v'
    return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
            a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
            a[0] * b[2] + a[2] * b[0] + a[3] * b[1] - a[1] * b[3],
            a[0] * b[3] + a[3] * b[0] + a[1] * b[2] - a[2] * b[1]};
}

/// cos(mπ/12) for any integer m: the table of exact.cpp in ℚ(√2, √3) (cos 15° = (√6+√2)/4).
Surd cos_twelfths(std::int64_t m) {
    m %= 24;
    if (m < 0) m += 24;
    if (m > 12) m = 24 - m;  // cos(2π − x) = cos x
    if (m > 6) return -cos_twelfths(12 - m);  // cos(π − x) = −cos x
    switch (m) {
    case 0: return Surd(1);
    case 1: return Surd::term(Rational::of(1, 4), 6) + Surd::term(Rational::of(1, 4), 2);
    case 2: return Surd::term(Rational::of(1, 2), 3);
    case 3: return Surd::term(Rational::of(1, 2), 2);
    case 4: return Surd(Rational::of(1, 2));
    case 5: return Surd::term(Rational::of(1, 4), 6) + Surd::term(Rational::of(-1, 4), 2);
    default: return Surd();  // m = 6: cos(π/2) = 0
    }
}

/// 12q for an angle qπ (q rational), if it is an integer; declines otherwise.
std::int64_t twelfths(const Num& angle) {
    if (angle.is_zero()) return 0;
    if (!angle.is_pi()) decline();  // cos 1, cos √2: no value in the field
    const Rational t = angle.pi * Rational(12);
    if (!t.is_integer()) decline();  // π/8, π/5: nested radicals or beyond ℚ(√2, √3)
    return t.num;
}

class Evaluator {
public:
    Evaluator(std::string_view text, const Tree& tree, const ReadLimits& limits)
        : s_(text), tree_(tree), limits_(limits) {}

    Val eval(std::int32_t id) {
        const Node& n = tree_[id];
        switch (n.kind) {
        case NodeKind::number:
            if (s_.substr(n.begin, n.end - n.begin).find_first_of("eE") != std::string_view::npos)
                decline();  // 5.1e-2: the full reader
            return scalar(Num(Surd(literal(n))));
        case NodeKind::integer: return scalar(Num(Surd(Rational(n.value))));
        case NodeKind::unit: {
            Val q;
            q[n.aux] = Num(Surd(1));
            return q;
        }
        case NodeKind::pi: return scalar(Num::of_pi(1));
        case NodeKind::euler: decline();  // e: transcendental
        case NodeKind::add: { const Val a = eval(n.a); return a + eval(n.b); }
        case NodeKind::sub: { const Val a = eval(n.a); return a - eval(n.b); }
        case NodeKind::neg: return -eval(n.a);
        case NodeKind::mul: { const Val a = eval(n.a); return multiply(a, eval(n.b)); }
        case NodeKind::div: { const Val a = eval(n.a); return divide(a, eval(n.b)); }
        case NodeKind::pow: return power(n);
        case NodeKind::exp: return exponential(eval(n.a));
        case NodeKind::func: return function(n);
        case NodeKind::root: return root(n);
        case NodeKind::angle: return scalar(angle(n));
        case NodeKind::tuple: return tuple(n);
        }
        decline();
    }

    /// A node that must be real (read_answer reports an error otherwise: decline).
    Num real(std::int32_t id) {
        const Val q = eval(id);
        if (!is_real(q)) decline();
        return q[0];
    }

private:
    std::string_view s_;
    const Tree& tree_;
    const ReadLimits& limits_;
    std::size_t work_ = 0;

    void spend(std::size_t amount) {
        work_ += amount;
        if (work_ > ReaderBounds::max_work) decline();  // read_answer: "products that grow too large"
    }

    // A literal, exactly: 1.366 = 1366/1000 (at most 18 digits here).
    Rational literal(const Node& n) const {
        const std::string_view digits = s_.substr(n.begin, n.end - n.begin);
        std::int64_t v = 0, scale = 1;
        bool in_frac = false;
        int count = 0;
        for (char c : digits) {
            if (c == '.') { in_frac = true; continue; }
            if (++count > 18) decline();
            v = v * 10 + (c - '0');
            if (in_frac) scale *= 10;
        }
        return Rational::of(v, scale);
    }

    /// The distinct prime radicals of the components (count_radicals in reader.cpp).
    static std::size_t radicals(const Num* begin, const Num* end) {
        std::array<std::uint64_t, 16> all{};
        std::size_t n = 0;
        for (const Num* c = begin; c != end; ++c) {
            if (c->is_pi() || c->s.is_rational()) continue;
            std::array<std::uint64_t, 16> ps;
            const std::size_t k = c->s.primes(ps);
            for (std::size_t i = 0; i < k; ++i) {
                if (std::find(all.begin(), all.begin() + std::ptrdiff_t(n), ps[i]) != all.begin() + std::ptrdiff_t(n))
                    continue;
                if (n == all.size()) decline();
                all[n++] = ps[i];
            }
        }
        if (n > ReaderBounds::max_divisor_radicals) decline();  // read_answer: "more than 4 different roots"
        return n;
    }

    Val multiply(const Val& a, const Val& b) {
        // scaling by a rational is free, as in read_answer
        if (is_real(a) && a[0].is_rational()) return scaled(b, a[0]);
        if (is_real(b) && b[0].is_rational()) return scaled(a, b[0]);
        std::size_t products = 0;
        for (const Num& x : a) {
            if (x.is_zero()) continue;
            for (const Num& y : b)
                if (!y.is_zero()) products += x.terms() * y.terms();
        }
        spend(products);  // no "heavy" atoms (nested radicals, functions) ever get here
        if (is_real(a)) return scaled(b, a[0]);
        if (is_real(b)) return scaled(a, b[0]);
        return hamilton_product(a, b);
    }

    Val inverse(const Val& b) {
        if (is_zero(b)) decline();
        const std::size_t seen = radicals(b.data(), b.data() + 4);
        std::size_t squares = 0;
        for (const Num& c : b) squares += c.terms() * c.terms();
        spend(squares << seen);
        if (is_real(b)) return scalar(inverse_of(b[0]));
        const Num norm2 = b[0] * b[0] + b[1] * b[1] + b[2] * b[2] + b[3] * b[3];
        const Num r = inverse_of(norm2);
        return {r * b[0], -(r * b[1]), -(r * b[2]), -(r * b[3])};
    }

    Val divide(const Val& a, const Val& b) {
        if (is_zero(b)) decline();
        if (is_real(b)) {
            const std::size_t seen = radicals(b.data(), b.data() + 1);
            spend(b[0].terms() << seen);
            const Num r = inverse_of(b[0]);
            std::size_t at = 0;
            for (const Num& c : a)
                if (!c.is_zero()) at += c.terms();
            spend(at * r.terms());
            return scaled(a, r);
        }
        return multiply(a, inverse(b));
    }

    Val int_power(Val base, long n) {
        if (n == 0) {
            if (is_zero(base)) decline();
            return scalar(Num(Surd(1)));
        }
        if (n < 0) {
            base = inverse(base);
            n = -n;
        }
        Val result = scalar(Num(Surd(1)));
        bool first = true;
        while (n > 0) {
            if (n & 1) {
                result = first ? base : multiply(result, base);
                first = false;
            }
            n >>= 1;
            if (n > 0) base = multiply(base, base);
        }
        return result;
    }

    /// √x of a rational x ≥ 0 under read_answer's radicand bound (numerator × denominator ≤ 10⁸).
    static Num square_root(const Rational& x) {
        if (x.num < 0) decline();
        constexpr std::uint64_t max = ReaderBounds::max_radicand;
        const std::uint64_t num = std::uint64_t(x.num), den = std::uint64_t(x.den);
        if (num > max || den > max || num * den > max) decline();
        return Num(Surd::sqrt(x, max));
    }

    Val power(const Node& n) {
        const Val base = eval(n.a);
        const Val e = eval(n.b);
        if (!is_real(e) || !e[0].is_rational()) decline();  // read_answer: an exponent such as 2, -1 or 1/2
        const Rational q = e[0].rational();
        const std::int64_t p = q.num, k = q.den;
        if (std::llabs(p) > limits_.max_exponent) decline();
        if (k > limits_.max_root_index) decline();
        if (k == 1) return int_power(base, long(p));
        if (!is_real(base) || !base[0].is_rational()) decline();  // i^(1/2); (√2)^(1/2): nested
        const int sgn = base[0].rational().sign();
        if (sgn < 0) decline();
        if (sgn == 0) {
            if (p < 0) decline();
            return scalar(Num());
        }
        if (k != 2) decline();  // cube and fourth roots: atoms in read_answer
        const Val bp = int_power(base, p < 0 ? -p : p);
        Num r = square_root(bp[0].rational());
        if (p < 0) r = inverse_of(r);
        return scalar(r);
    }

    // e^(w + v) = e^w (cos|v| + v/|v| sin|v|), for w = 0 and |v| a rational multiple of π.
    Val exponential(const Val& q) {
        if (!q[0].is_zero()) decline();  // e^w: transcendental
        if (is_real(q)) return scalar(Num(Surd(1)));
        Rational len;  // |v| = len·π
        int nonzero = 0;
        Rational sum;
        for (int i = 1; i <= 3; ++i) {
            const Num& c = q[std::size_t(i)];
            if (c.is_zero()) continue;
            if (!c.is_pi()) decline();  // cos of a surd: not in the field
            ++nonzero;
            len = c.pi.sign() < 0 ? -c.pi : c.pi;
            sum = sum + c.pi * c.pi;
        }
        if (nonzero > 1) {
            const Num root = square_root(sum);
            if (!root.is_rational()) decline();  // π√2: no rational multiple of π
            len = root.rational();
        }
        const std::int64_t m = twelfths(Num::of_pi(len));
        const Surd c = cos_twelfths(m), s = cos_twelfths(6 - m);
        const Rational inv = len.inverse();
        Val out;
        out[0] = Num(c);
        for (int i = 1; i <= 3; ++i) {
            const Num& v = q[std::size_t(i)];
            if (!v.is_zero()) out[std::size_t(i)] = Num(s.scaled(v.pi * inv));
        }
        return out;
    }

    Num arctan(const Num& x) {
        if (x.is_pi()) decline();
        if (x.is_zero()) return Num();
        const Surd& v = x.s;
        if (v.is_rational()) {  // GiNaC knows atan(±1) = ±π/4 only
            const Rational r = v.rational();
            if (r == Rational(1)) return Num::of_pi(Rational::of(1, 4));
            if (r == Rational(-1)) return Num::of_pi(Rational::of(-1, 4));
            decline();
        }
        // the table of reader.cpp: tangents of the multiples of π/12 and π/8
        struct Entry {
            Surd t;
            Rational q;
        };
        static const std::array<Entry, 6> table = {{
            {Surd(2) - Surd::term(1, 3), Rational::of(1, 12)},
            {Surd::term(Rational::of(1, 3), 3), Rational::of(1, 6)},
            {Surd::term(1, 3), Rational::of(1, 3)},
            {Surd(2) + Surd::term(1, 3), Rational::of(5, 12)},
            {Surd::term(1, 2) - Surd(1), Rational::of(1, 8)},
            {Surd::term(1, 2) + Surd(1), Rational::of(3, 8)},
        }};
        for (const Entry& e : table) {
            if (v == e.t) return Num::of_pi(e.q);
            if (v == -e.t) return Num::of_pi(-e.q);
        }
        decline();
    }

    Val function(const Node& n) {
        const Fn fn = Fn(n.aux);
        const Num x = real(n.a);
        switch (fn) {
        case Fn::cos: return scalar(Num(cos_twelfths(twelfths(x))));
        case Fn::sin: return scalar(Num(cos_twelfths(6 - twelfths(x))));
        case Fn::tan: {
            const std::int64_t m = twelfths(x);
            const Surd c = cos_twelfths(m);
            if (c.is_zero()) decline();  // read_answer: tan undefined
            return scalar(Num(cos_twelfths(6 - m) / c));
        }
        case Fn::atan: return scalar(arctan(x));
        case Fn::cis: {
            const std::int64_t m = twelfths(x);
            return {Num(cos_twelfths(m)), Num(cos_twelfths(6 - m)), Num(), Num()};
        }
        case Fn::exp: return exponential(scalar(x));
        case Fn::acos:
        case Fn::asin: decline();  // inverse trig: the full reader
        }
        decline();
    }

    Val root(const Node& n) {
        if (n.aux != 2) decline();  // cube and fourth roots: atoms in read_answer
        const Num x = real(n.a);
        if (!x.is_rational()) decline();  // √π, √(2+√3): not in the field
        const Rational r = x.rational();
        if (r.sign() < 0) decline();
        if (r.sign() == 0) return scalar(Num());
        return scalar(square_root(r));
    }

    Num angle(const Node& n) {
        Num d = real(n.a);
        if (n.b >= 0) d = d + real(n.b) * Num(Surd(Rational::of(1, 60)));
        if (n.c >= 0) d = d + real(n.c) * Num(Surd(Rational::of(1, 3600)));
        if (!d.is_rational()) decline();  // √2°, π°
        return Num::of_pi(d.rational() * Rational::of(1, 180));
    }

    Val tuple(const Node& n) {
        std::array<Num, 4> v;
        std::size_t count = 0;
        for (std::int32_t e = n.a; e >= 0; e = tree_[e].next) {
            if (tree_[e].kind == NodeKind::tuple) decline();
            if (count == 4) decline();
            v[count++] = real(e);
        }
        switch (count) {
        case 2: return {v[0], v[1], Num(), Num()};
        case 3: return {Num(), v[0], v[1], v[2]};
        case 4: return v;
        default: decline();
        }
    }
};

/// The whole answer, as Answer::value in reader.cpp: matrices, tuples, the kind by form;
/// a polar form at the top declines.
class Answer {
public:
    Answer(const Tree& tree, Evaluator& ev) : tree_(tree), ev_(ev) {}

    void read(FastReading& out) {
        const Node& top = tree_[tree_.root];
        std::array<Num, 9> c;
        std::size_t count = 0;
        if (top.kind == NodeKind::tuple) {
            if (tree_[top.a].kind == NodeKind::tuple) {
                int rows = 0;
                for (std::int32_t r = top.a; r >= 0; r = tree_[r].next) {
                    const Node& row = tree_[r];
                    ++rows;
                    if (row.kind != NodeKind::tuple || row.value != 3 || rows > 3) decline();
                    for (std::int32_t e = row.a; e >= 0; e = tree_[e].next) {
                        if (tree_[e].kind == NodeKind::tuple || count == 9) decline();
                        c[count++] = ev_.real(e);
                    }
                }
                if (rows != 3 || count != 9) decline();
                out.kind = Kind::matrix;
            } else {
                const Val q = ev_.eval(tree_.root);
                switch (top.value) {
                case 2: out.kind = Kind::complex; c = {q[0], q[1]}; count = 2; break;
                case 3: out.kind = Kind::point; c = {q[1], q[2], q[3]}; count = 3; break;
                default: out.kind = Kind::quaternion; c = {q[0], q[1], q[2], q[3]}; count = 4; break;
                }
            }
        } else if (auto p = polar_value()) {
            // kind polar, kept as the complex number it denotes: r·cos θ, r·sin θ
            const std::int64_t m = twelfths(p->second);
            out.kind = Kind::polar;
            c = {p->first * Num(cos_twelfths(m)), p->first * Num(cos_twelfths(6 - m))};
            count = 2;
        } else {
            const Val q = ev_.eval(tree_.root);
            if (top.units & kHasJK) { out.kind = Kind::quaternion; c = {q[0], q[1], q[2], q[3]}; count = 4; }
            else if (top.units & kHasI) { out.kind = Kind::complex; c = {q[0], q[1]}; count = 2; }
            else { out.kind = Kind::scalar; c = {q[0]}; count = 1; }
        }
        out.components.clear();
        out.components.reserve(count);
        for (std::size_t i = 0; i < count; ++i) {
            if (c[i].is_pi()) decline();  // π as a value: read_answer compares it
            out.components.push_back(c[i].s);
        }
    }

private:
    const Tree& tree_;
    Evaluator& ev_;

    // r·(cos θ + i sin θ), r·cis θ, r·e^(iθ) as the whole answer: (r, θ), evaluated in the
    // slow reader's order (θ, then r) on the shape polar_shape() finds.
    std::optional<std::pair<Num, Num>> polar_value() {
        const auto shape = polar_shape(tree_);
        if (!shape) return std::nullopt;
        Num theta;
        switch (shape->core) {
        case PolarShape::Core::cis: theta = ev_.real(shape->angle); break;
        case PolarShape::Core::exp: {
            const Val v = ev_.eval(shape->angle);
            if (!v[0].is_zero() || !v[2].is_zero() || !v[3].is_zero()) return std::nullopt;
            theta = v[1];
            break;
        }
        case PolarShape::Core::cos_sin: {
            theta = ev_.real(shape->angle);
            const Num b = ev_.real(shape->sin_angle);
            if (!(theta - b).is_zero()) return std::nullopt;  // exact: Nums are canonical
            break;
        }
        }
        Num rv = shape->modulus >= 0 ? ev_.real(shape->modulus) : Num(Surd(1));
        if (shape->negative) rv = -rv;
        return std::make_pair(rv, theta);
    }
};

}  // namespace

std::optional<FastReading> read_fast(std::string_view text, const ReadLimits& limits, FastEcho echo) {
    // read_answer bounds every rational met by max_number_bits; ours stay below 2·63 bits
    if (limits.max_number_bits < 126) return std::nullopt;
    try {
        FastReading out;
        thread_local std::vector<Token> tokens;
        thread_local Tree tree;
        tokens.clear();
        tokens.reserve(std::min<std::size_t>(text.size() + 1, 64));
        lex(text, limits, tokens, out.decimals);
        parse(text, tokens, limits, tree);
        Evaluator ev(text, tree, limits);
        Answer(tree, ev).read(out);
        if (echo != FastEcho::none) {
            out.plain.reserve(text.size() + 16);
            echo_plain(tree, text, out.plain);
        }
        if (echo == FastEcho::both) echo_latex(tree, text, out.latex);
        return out;
    } catch (...) {  // Decline, SurdOverflow, ReadError (read_answer words it), bad_alloc
        return std::nullopt;
    }
}

namespace {

/// adapt() as an index map: slot i of the adapted value is component idx[i], or 0 for −1.
struct AdaptMap {
    std::size_t n = 0;
    std::array<int, 9> idx{};
};

std::optional<AdaptMap> adapt_map(Kind given, const std::vector<Surd>& c, Kind want) {
    const auto map = [](std::initializer_list<int> l) {
        AdaptMap m;
        for (int i : l) m.idx[m.n++] = i;
        return m;
    };
    if (want == Kind::polar) return std::nullopt;  // angles mod 2π: not decided here
    if (given == Kind::polar) {  // adapt() goes through polar_to_complex: (r cos θ, r sin θ)
        if (want == Kind::point || want == Kind::matrix) return std::nullopt;
        given = Kind::complex;
    }
    if (given == want) {
        AdaptMap m;
        for (std::size_t i = 0; i < c.size(); ++i) m.idx[m.n++] = int(i);
        return m;
    }
    switch (want) {
    case Kind::quaternion:
        if (given == Kind::complex) return map({0, 1, -1, -1});
        if (given == Kind::scalar) return map({0, -1, -1, -1});
        return std::nullopt;
    case Kind::complex:
        if (given == Kind::scalar) return map({0, -1});
        if (given == Kind::quaternion && c[2].is_zero() && c[3].is_zero()) return map({0, 1});
        return std::nullopt;
    case Kind::scalar:
        if (given == Kind::complex && c[1].is_zero()) return map({0});
        if (given == Kind::quaternion && c[1].is_zero() && c[2].is_zero() && c[3].is_zero()) return map({0});
        return std::nullopt;
    case Kind::point:
        if (given == Kind::quaternion && c[0].is_zero()) return map({1, 2, 3});
        if (given == Kind::complex && c[0].is_zero()) return map({1, -1, -1});
        if (given == Kind::scalar && c[0].is_zero()) return map({-1, -1, -1});
        return std::nullopt;
    case Kind::polar:
    case Kind::matrix:
        return std::nullopt;
    }
    return std::nullopt;
}

}  // namespace

std::optional<std::vector<Surd>> adapt_fast(Kind given, const std::vector<Surd>& c, Kind want) {
    const auto m = adapt_map(given, c, want);
    if (!m) return std::nullopt;
    std::vector<Surd> out;
    out.reserve(m->n);
    for (std::size_t i = 0; i < m->n; ++i) out.push_back(m->idx[i] < 0 ? Surd() : c[std::size_t(m->idx[i])]);
    return out;
}

std::optional<bool> fast_equal(const FastReading& expected, const FastReading& answer, Kind want) {
    const auto e = adapt_map(expected.kind, expected.components, want);
    if (!e) return std::nullopt;
    const auto a = adapt_map(answer.kind, answer.components, want);
    if (!a || a->n != e->n) return false;
    const Surd zero;
    for (std::size_t i = 0; i < e->n; ++i) {
        const Surd& x = a->idx[i] < 0 ? zero : answer.components[std::size_t(a->idx[i])];
        const Surd& y = e->idx[i] < 0 ? zero : expected.components[std::size_t(e->idx[i])];
        if (x != y) return false;
    }
    return true;
}

}  // namespace hamilton
