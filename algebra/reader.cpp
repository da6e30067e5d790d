// The answer reader: lexer (reader_lexer.cpp) → parser (reader_parser.cpp) → this file:
// the evaluator to an exact Value and the polar-form detection (the echo is in reader_echo.cpp).
// docs/NOTATION.md describes the notations, the readings of ambiguous input and the bounds.
#include "algebra/reader.h"

#include "algebra/angle.h"
#include "algebra/exact.h"
#include "algebra/exact_zero.h"
#include "algebra/quaternion.h"
#include "algebra/reader_bounds.h"
#include "algebra/reader_syntax.h"

#include <fmt/format.h>
#include <ginac/ginac.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <algorithm>
#include <array>
#include <new>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace hamilton {

ReadError::ReadError(std::size_t column, const std::string& message, bool resource_bound)
    : Error("at column " + std::to_string(column) + ": " + message, Status::usage),
      column_(column),
      resource_bound_(resource_bound) {}

namespace reading {
namespace {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

// The evaluator's fixed bounds are ReaderBounds (reader_bounds.h), shared with read_fast.
// max_radicand as a GiNaC number, for comparing with CLN's rationals
const numeric kMaxRadicand(static_cast<long>(ReaderBounds::max_radicand));

/// canonical(e), skipping the call for numbers (already canonical).
ex canon(const ex& e) { return is_a<numeric>(e) ? e : canonical(e); }

/// A value during evaluation: w + xi + yj + zk with canonical components. Real scalars stay
/// plain (no Quaternion is built for them); the Hamilton product and the inverse of non-real
/// values are Quaternion's (algebra/quaternion.h).
class Val {
public:
    Val() : c_{ex(0), ex(0), ex(0), ex(0)} {}
    /// Components must already be canonical.
    Val(const ex& w, const ex& x, const ex& y, const ex& z) : c_{w, x, y, z} {}
    explicit Val(const Quaternion& q) : c_(q.components()) {}
    static Val canon_of(const ex& w, const ex& x, const ex& y, const ex& z) {
        return Val(canon(w), canon(x), canon(y), canon(z));
    }

    const ex& w() const { return c_[0]; }
    const ex& x() const { return c_[1]; }
    const ex& y() const { return c_[2]; }
    const ex& z() const { return c_[3]; }
    const ex& operator[](std::size_t i) const { return c_[i]; }
    const std::array<ex, 4>& components() const { return c_; }
    bool is_zero() const { return c_[0].is_zero() && c_[1].is_zero() && c_[2].is_zero() && c_[3].is_zero(); }
    Quaternion quaternion() const { return Quaternion(c_[0], c_[1], c_[2], c_[3]); }

private:
    std::array<ex, 4> c_;
};

Val scalar_q(const ex& v) { return Val(canon(v), 0, 0, 0); }

bool is_real(const Val& q) { return q.x().is_zero() && q.y().is_zero() && q.z().is_zero(); }

/// x^(p/k) with k > 1: √2, ∛3, √(2+√3) — a root, not an integer power.
bool is_root(const ex& e) {
    return is_a<GiNaC::power>(e) && is_a<numeric>(e.op(1)) && !ex_to<numeric>(e.op(1)).is_integer();
}

constexpr const char* kTooLarge = "found an expression that grows too large to evaluate exactly; expected a simpler answer";

// Canonical forms (exact.h) are expanded sums of monomials with rational coefficients, so
// sums, differences and rational multiples of canonical forms are canonical as GiNaC builds
// them; only a product of two non-rationals needs canonical() again.
ex sum_of(const ex& a, const ex& b) {
    if (a.is_zero()) return b;
    if (b.is_zero()) return a;
    return a + b;
}
ex product_of(const ex& a, const ex& b) {
    if (a.is_zero() || b.is_zero()) return 0;
    if (is_a<numeric>(a) || is_a<numeric>(b)) return a * b;
    return canonical(a * b);
}
ex negated(const ex& a) { return -a; }
ex difference_of(const ex& a, const ex& b) {
    if (b.is_zero()) return a;
    return a - b;
}

Val operator+(const Val& a, const Val& b) {
    return Val(sum_of(a.w(), b.w()), sum_of(a.x(), b.x()), sum_of(a.y(), b.y()), sum_of(a.z(), b.z()));
}
Val operator-(const Val& a) { return Val(negated(a.w()), negated(a.x()), negated(a.y()), negated(a.z())); }
Val operator-(const Val& a, const Val& b) {
    return Val(difference_of(a.w(), b.w()), difference_of(a.x(), b.x()), difference_of(a.y(), b.y()),
               difference_of(a.z(), b.z()));
}
Val scaled(const Val& a, const ex& s) {
    return Val(product_of(s, a.w()), product_of(s, a.x()), product_of(s, a.y()), product_of(s, a.z()));
}

std::size_t term_count(const ex& e) { return is_a<GiNaC::add>(e) ? e.nops() : 1; }

// ---------------------------------------------------------------------------------------
// The evaluator: every node to an exact quaternion, every result checked against the bounds.

class Evaluator {
public:
    Evaluator(std::string_view text, const Tree& tree, const ReadLimits& limits)
        : s_(text), tree_(tree), limits_(limits) {}

    std::uint32_t column = 1;  // the node being evaluated, for errors thrown inside GiNaC

    /// Every literal typed as `text` is read as its value + delta (probe_decimals).
    void nudge(std::string_view text, const numeric& delta) {
        nudged_text_ = text;
        nudge_ = delta;
    }

    Val eval(std::int32_t id) {
        const Node& n = tree_[id];
        switch (n.kind) {
        case NodeKind::number: column = n.column; return scalar_q(literal(n));
        case NodeKind::integer: return scalar_q(numeric(n.value));
        case NodeKind::unit:
            return n.aux == 1 ? Val(0, 1, 0, 0) : n.aux == 2 ? Val(0, 0, 1, 0) : Val(0, 0, 0, 1);
        case NodeKind::pi: return scalar_q(GiNaC::Pi);
        case NodeKind::euler: return scalar_q(GiNaC::exp(ex(1)));
        case NodeKind::add: {
            const Val a = eval(n.a), b = eval(n.b);
            column = n.column;
            return checked(a + b, n.column);
        }
        case NodeKind::sub: {
            const Val a = eval(n.a), b = eval(n.b);
            column = n.column;
            return checked(a - b, n.column);
        }
        case NodeKind::neg: {
            const Val a = eval(n.a);
            column = n.column;
            return -a;
        }
        case NodeKind::mul: {
            const Val a = eval(n.a), b = eval(n.b);
            return multiply(a, b, n.column);
        }
        case NodeKind::div: {
            const Val a = eval(n.a), b = eval(n.b);
            return divide(a, b, n.column);
        }
        case NodeKind::pow: return power(n);
        case NodeKind::exp: {
            const Val a = eval(n.a);
            column = n.column;
            return exponential(a, n.column);
        }
        case NodeKind::func: return function(n);
        case NodeKind::root: return root(n);
        case NodeKind::angle: return scalar_q(angle(n));
        case NodeKind::tuple: return tuple(n);
        }
        fail(n.column, "found a part of the answer that cannot be evaluated; expected a number");
    }

    /// The value of a node that must be a real number (what = "the argument of cos").
    ex real(std::int32_t id, const std::string& what) {
        const Val q = eval(id);
        if (!is_real(q))
            fail(start_column(id), "found " + what + " with an i, j or k part; expected a real number there");
        return q.w();
    }

    /// The column where the text of a subtree begins (binary nodes carry their operator's).
    std::uint32_t start_column(std::int32_t id) const {
        for (;;) {
            const Node& n = tree_[id];
            switch (n.kind) {
            case NodeKind::add: case NodeKind::sub: case NodeKind::mul: case NodeKind::div: case NodeKind::pow:
                if (n.kind == NodeKind::div && n.aux == 1) return n.column;  // \frac
                id = n.a;
                continue;
            case NodeKind::angle: id = n.a; continue;
            default: return n.column;
            }
        }
    }

    [[noreturn]] static void fail(std::size_t column, const std::string& message) {
        throw ReadError(column, message);
    }
    [[noreturn]] static void fail_too_large(std::size_t column) { fail_bound(column, kTooLarge); }
    /// A bound on the evaluator's work, met by an answer that reads fine: the grader cannot
    /// decide it, which is no fault of the student's (ReadError::resource_bound).
    [[noreturn]] static void fail_bound(std::size_t column, const std::string& message) {
        throw ReadError(column, message, true);
    }

    // 1 / 0 / -1 for an exact real expression.
    int sign_of(const ex& e, std::uint32_t col) const {
        if (e.is_zero()) return 0;
        if (is_a<numeric>(e)) return ex_to<numeric>(e).csgn();
        const ex v = e.evalf();
        if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real())
            fail(col, "found a value whose sign cannot be decided; expected a real number");
        const double d = ex_to<numeric>(v).to_double();
        if (std::fabs(d) > 1e-12) return d > 0 ? 1 : -1;
        const Truth t = is_zero_exactly(e);
        if (t == Truth::yes) return 0;
        if (t == Truth::unknown)
            fail(col, "found a value too close to 0 to decide its sign exactly; expected a clearly positive or negative number");
        return d > 0 ? 1 : -1;
    }

private:
    std::string_view s_;
    const Tree& tree_;
    const ReadLimits& limits_;
    std::size_t work_ = 0;  // term products so far (max_work)
    std::string_view nudged_text_;
    numeric nudge_ = 0;

    void spend(std::size_t amount, std::uint32_t col) {
        work_ += amount;
        if (work_ > ReaderBounds::max_work)
            fail_bound(col, "found products that grow too large to evaluate exactly; expected a simpler answer");
    }

    // A decimal literal, exactly: 1.366 = 1366/1000.
    numeric literal(const Node& n) const {
        const std::string_view digits = s_.substr(n.begin, n.end - n.begin);
        if (!nudged_text_.empty() && digits == nudged_text_) return exact_literal(digits) + nudge_;
        return exact_literal(digits);
    }

    static numeric exact_literal(std::string_view digits) {
        const std::size_t e = digits.find_first_of("eE");  // 5.1e-2: the mantissa times 10^-2
        if (e == std::string_view::npos) return literal_digits(digits);
        return literal_digits(digits.substr(0, e)) * numeric(10).power(ten_exponent(digits));
    }

    static numeric literal_digits(std::string_view digits) {
        numeric value = 0;
        long chunk = 0, chunk_scale = 1;
        int frac = 0;
        bool in_frac = false;
        for (char c : digits) {
            if (c == '.') { in_frac = true; continue; }
            chunk = chunk * 10 + (c - '0');
            chunk_scale *= 10;
            if (in_frac) ++frac;
            if (chunk_scale == 1000000000000000000L) {
                value = value * numeric(chunk_scale) + numeric(chunk);
                chunk = 0;
                chunk_scale = 1;
            }
        }
        value = value * numeric(chunk_scale) + numeric(chunk);
        if (frac > 0) {
            numeric ten = 1;
            for (int i = 0; i < frac; ++i) ten *= 10;
            value = value / ten;
        }
        return value;
    }

    void scan(const ex& e, std::size_t& nodes, std::uint32_t col) const {
        if (++nodes > ReaderBounds::max_expr_nodes)
            fail_too_large(col);
        if (is_a<numeric>(e)) {
            const numeric& v = ex_to<numeric>(e);
            if (!v.is_rational())
                fail(col, "found a value that could not be kept exact; expected exact numbers");
            const std::size_t bits = std::size_t(v.numer().int_length()) + std::size_t(v.denom().int_length());
            if (bits > limits_.max_number_bits)
                fail_bound(col, "found a number of more than " + std::to_string(limits_.max_number_bits) +
                              " bits while evaluating; expected smaller numbers");
            return;
        }
        if (is_a<GiNaC::mul>(e)) {
            // every product with a term of many roots costs GiNaC and canonical() a pass over
            // all of them: 100 cube roots times a quaternion took 0.6 s. The fast reader's terms
            // (one square-free radicand below 2^64) never hold more than 15 prime roots.
            std::size_t roots = 0;
            for (std::size_t i = 0; i < e.nops(); ++i)
                if (is_root(e.op(i))) ++roots;
            if (roots > ReaderBounds::max_root_factors)
                fail_bound(col, "found a product of more than " + std::to_string(ReaderBounds::max_root_factors) +
                              " roots in one term; expected a simpler answer");
        }
        for (std::size_t i = 0; i < e.nops(); ++i) scan(e.op(i), nodes, col);
    }

    static void count_nodes(const ex& e, std::size_t& nodes, std::uint32_t col) {
        if (++nodes > ReaderBounds::max_expr_nodes)
            fail_too_large(col);
        for (std::size_t i = 0; i < e.nops(); ++i) count_nodes(e.op(i), nodes, col);
    }
    static std::size_t bound_nodes(const ex& e, std::uint32_t col) {
        std::size_t nodes = 0;
        count_nodes(e, nodes, col);
        return nodes;
    }

    // In e^(w + v) each component is f·v·e^w, expanded by canonical(): with functions or
    // nested radicals inside (the fast reader takes none of these) the cost grows with the
    // product of the three sizes, each already within max_expr_nodes: bound the product.
    static void bound_exponential_products(const Val& q, const ex& ew, std::size_t f_nodes, std::uint32_t col) {
        if (!has_heavy_atoms(ew) && !has_heavy_atoms(q.x()) && !has_heavy_atoms(q.y()) && !has_heavy_atoms(q.z())) return;
        const std::size_t v = bound_nodes(q.x(), col) + bound_nodes(q.y(), col) + bound_nodes(q.z(), col);
        if (f_nodes * v * bound_nodes(ew, col) > ReaderBounds::max_product_nodes)
            fail_too_large(col);
    }

    const Val& checked(const Val& q, std::uint32_t col) const {
        std::size_t nodes = 0;
        for (const ex& c : q.components()) scan(c, nodes, col);
        return q;
    }
    Val checked(Val&& q, std::uint32_t col) const {
        std::size_t nodes = 0;
        for (const ex& c : q.components()) scan(c, nodes, col);
        return std::move(q);
    }

    static numeric coefficient(const ex& term) {
        if (is_a<numeric>(term)) return ex_to<numeric>(term);
        numeric c = 1;
        if (is_a<GiNaC::mul>(term))
            for (std::size_t i = 0; i < term.nops(); ++i)
                if (is_a<numeric>(term.op(i))) c *= ex_to<numeric>(term.op(i));
        return c;
    }

    // x may go under a square root: its rational part must be small enough to factor.
    static void check_radicand(const ex& x, std::uint32_t col) {
        numeric num = 0, den = 1;
        const std::size_t terms = is_a<GiNaC::add>(x) ? x.nops() : 1;
        for (std::size_t i = 0; i < terms; ++i) {
            const numeric c = coefficient(terms == 1 ? x : x.op(i));
            if (!c.is_rational()) continue;
            den = GiNaC::lcm(den, c.denom());
            num = GiNaC::gcd(num, c.numer());
            if (den > kMaxRadicand) break;
        }
        if (GiNaC::abs(num) * den > kMaxRadicand)
            fail(col, "found a root of a number too large to simplify exactly (numerator times denominator beyond 10^" +
                          std::to_string(ReaderBounds::max_radicand_ten_power) + "); expected a smaller number under the root");
    }

    // Every square root inside e must have a radicand check_radicand accepts.
    static void check_radicals(const ex& e, std::uint32_t col, std::size_t& visits) {
        // a walk of the tree, shared subexpressions once per occurrence: bounded like a value
        if (++visits > ReaderBounds::max_expr_nodes)
            fail_too_large(col);
        if (is_root(e)) check_radicand(e.op(0), col);
        for (std::size_t i = 0; i < e.nops(); ++i) check_radicals(e.op(i), col, visits);
    }
    static void check_radicals(const ex& e, std::uint32_t col) {
        std::size_t visits = 0;
        check_radicals(e, col, visits);
    }

    // GiNaC rewrites cos(atan x) as 1/√(1+x²): check what it would make before canonical() factors it.
    static void check_trig_argument(const ex& x, std::uint32_t col) {
        if (rational_multiple_of_pi(x)) return;
        check_radicals(GiNaC::cos(x), col);
        check_radicals(GiNaC::sin(x), col);
    }

    // Atoms that cost canonical() far more per term than √p: functions, powers of sums
    // (nested radicals), and cube and fourth roots, whose radicands it factors anew each time.
    static bool has_heavy_atoms(const ex& e) {
        if (is_a<GiNaC::numeric>(e)) return false;
        if (is_a<GiNaC::function>(e)) return true;
        if (is_a<GiNaC::power>(e) && !is_a<numeric>(e.op(0))) return true;
        if (is_root(e) && ex_to<numeric>(e.op(1)).denom() != 2) return true;
        for (std::size_t i = 0; i < e.nops(); ++i)
            if (has_heavy_atoms(e.op(i))) return true;
        return false;
    }

    static bool is_rational_scalar(const Val& v) {
        return is_real(v) && is_a<numeric>(v.w()) && ex_to<numeric>(v.w()).is_rational();
    }

    Val multiply(const Val& a, const Val& b, std::uint32_t col) {
        column = col;
        std::size_t products = 0;
        // scaling by a rational (21·√6, 0.999999·(…)) multiplies coefficients and expands nothing
        if (is_rational_scalar(a) || is_rational_scalar(b)) return checked(is_real(a) ? scaled(b, a.w()) : scaled(a, b.w()), col);
        for (const ex& x : a.components()) {
            if (x.is_zero()) continue;
            for (const ex& y : b.components())
                if (!y.is_zero()) products += term_count(x) * term_count(y);
        }
        // nested radicals and functions (√(2+√3), cos 1) cost canonical() far more per term
        const bool heavy = std::any_of(a.components().begin(), a.components().end(), has_heavy_atoms) ||
                           std::any_of(b.components().begin(), b.components().end(), has_heavy_atoms);
        spend((heavy ? ReaderBounds::heavy_work_factor : 1) * products, col);
        if (is_real(a)) return checked(scaled(b, a.w()), col);
        if (is_real(b)) return checked(scaled(a, b.w()), col);
        return checked(Val(a.quaternion() * b.quaternion()), col);
    }

    static void collect_square_roots(const ex& e, std::vector<ex>& out, std::size_t& visits, std::uint32_t col) {
        if (++visits > ReaderBounds::max_expr_nodes)
            fail_too_large(col);
        if (is_a<GiNaC::power>(e) && e.op(1).is_equal(numeric(1, 2)) && is_a<numeric>(e.op(0))) {
            if (std::none_of(out.begin(), out.end(), [&](const ex& r) { return r.is_equal(e); })) out.push_back(e);
            return;
        }
        for (std::size_t i = 0; i < e.nops(); ++i) collect_square_roots(e.op(i), out, visits, col);
    }

    // canonical() clears the square roots of a divisor one prime at a time: 2^k products
    // for k primes (counted here wherever they sit, so an upper bound). A divisor with none
    // (π/12, a rational) costs nothing here, as the fast reader assumes.
    void spend_on_reciprocal(const ex& b, std::uint32_t col) {
        std::vector<ex> roots;
        std::size_t visits = 0;
        collect_square_roots(b, roots, visits, col);
        if (roots.empty()) return;
        spend((has_heavy_atoms(b) ? ReaderBounds::heavy_work_factor : 1) * (term_count(b) << std::min<std::size_t>(roots.size(), 16)), col);
    }

    void count_radicals(const ex& e, std::vector<ex>& seen, std::uint32_t col) const {
        if (is_root(e)) {
            for (const ex& s : seen)
                if (s.is_equal(e.op(0))) return;
            seen.push_back(e.op(0));
            if (seen.size() > ReaderBounds::max_divisor_radicals)
                fail(col, "found a division by an expression with more than " + std::to_string(ReaderBounds::max_divisor_radicals) +
                              " different roots; expected a simpler divisor");
            return;
        }
        for (std::size_t i = 0; i < e.nops(); ++i) count_radicals(e.op(i), seen, col);
    }

    Val inverse(const Val& b, std::uint32_t col) {
        column = col;
        if (b.is_zero()) fail(col, "found a division by zero; expected a non-zero divisor");
        std::vector<ex> seen;
        std::size_t squares = 0;  // |b|² = Σ c², then 1/|b|² clears one radical at a time
        for (const ex& c : b.components()) {
            count_radicals(c, seen, col);
            squares += term_count(c) * term_count(c);
        }
        // as in multiply(): functions and nested radicals make every term costlier
        const bool heavy = std::any_of(b.components().begin(), b.components().end(), has_heavy_atoms);
        spend((heavy ? ReaderBounds::heavy_work_factor : 1) * (squares << seen.size()), col);
        if (is_real(b)) return checked(scalar_q(canonical(ex(1) / b.w())), col);
        return checked(Val(b.quaternion().inverse()), col);
    }

    Val divide(const Val& a, const Val& b, std::uint32_t col) {
        column = col;
        if (b.is_zero()) fail(col, "found a division by zero; expected a non-zero divisor");
        if (is_real(b)) {
            std::vector<ex> seen;
            count_radicals(b.w(), seen, col);
            const std::size_t terms = term_count(b.w());
            spend((has_heavy_atoms(b.w()) ? ReaderBounds::heavy_work_factor : 1) * (terms << seen.size()), col);
            const ex r = is_a<numeric>(b.w()) ? ex(ex_to<numeric>(b.w()).inverse()) : canonical(ex(1) / b.w());
            std::size_t at = 0;
            for (const ex& c : a.components())
                if (!c.is_zero()) at += term_count(c);
            spend(at * term_count(r), col);
            return checked(scaled(a, r), col);
        }
        return multiply(a, inverse(b, col), col);
    }

    Val int_power(Val base, long n, std::uint32_t col) {
        if (n == 0) {
            if (base.is_zero()) fail(col, "found 0 to the power 0, which is undefined; expected a non-zero base");
            return scalar_q(1);
        }
        if (n < 0) {
            base = inverse(base, col);
            n = -n;
        }
        Val result = scalar_q(1);
        bool first = true;
        while (n > 0) {
            if (n & 1) {
                result = first ? base : multiply(result, base, col);
                first = false;
            }
            n >>= 1;
            if (n > 0) base = multiply(base, base, col);
        }
        return result;
    }

    // x^(1/k) of a non-negative real x.
    ex kth_root(const ex& x, int k, std::uint32_t col) {
        column = col;
        switch (k) {
        case 1: return x;
        case 2: check_radicand(x, col); return exact_sqrt(x);
        case 4: check_radicand(x, col); return exact_sqrt(exact_sqrt(x));
        default: return canonical(GiNaC::pow(x, ex(numeric(1, k))));
        }
    }

    Val power(const Node& n) {
        const Val base = eval(n.a);
        const Val e = eval(n.b);
        column = n.column;
        const std::uint32_t ecol = start_column(n.b);
        if (!is_real(e) || !is_a<numeric>(e.w()) || !ex_to<numeric>(e.w()).is_rational())
            fail(ecol, "found an exponent that is not a whole number or a fraction; expected an exponent such as 2, -1 or 1/2");
        const numeric q = ex_to<numeric>(e.w());
        const numeric p = q.numer(), k = q.denom();
        // 1.2345*10^82: a power of ten may go as far as scientific notation does
        const bool power_of_ten = is_real(base) && base.w().is_equal(10);
        const long max_exponent = power_of_ten ? ReaderBounds::max_ten_exponent : limits_.max_exponent;
        if (GiNaC::abs(p) > numeric(max_exponent))
            fail(ecol, "found the exponent " + text_of(q) + "; expected an exponent of at most " +
                           std::to_string(max_exponent) + " in size");
        if (k > numeric(limits_.max_root_index))
            fail(ecol, "found the exponent " + text_of(q) + "; expected a fraction with a denominator of at most " +
                           std::to_string(limits_.max_root_index));
        const long pi = p.to_long();
        const int ki = k.to_int();
        if (ki == 1) return int_power(base, pi, n.column);
        if (!is_real(base)) return complex_root(base, pi, ki, n.column);
        const int sgn = sign_of(base.w(), n.column);
        if (sgn < 0)
            fail(n.column, "found a fractional power of a negative number; expected a positive base");
        if (sgn == 0) {
            if (pi < 0) fail(n.column, "found a division by zero; expected a non-zero base");
            return scalar_q(0);
        }
        const Val bp = int_power(base, pi < 0 ? -pi : pi, n.column);
        ex r = kth_root(bp.w(), ki, n.column);
        if (pi < 0) r = canonical(ex(1) / r);
        return checked(scalar_q(r), n.column);
    }

    // z^(p/k) for a complex z by its principal value |z|^(p/k) cis(p·Arg z/k), Arg z in
    // (−π, π]: (4 + 4√3 i)^(1/5) = 8^(1/5) cis(π/15). Only where Arg z is a rational multiple
    // of π, so the result stays in cos and sin of rational multiples of π.
    Val complex_root(const Val& base, long p, int k, std::uint32_t col) {
        if (!base.y().is_zero() || !base.z().is_zero())
            fail(col, "found a fractional power of a quaternion with a j or k part; expected a fractional power of a real or complex number");
        const Argument arg = principal_argument(base.w(), base.x(), ArgRange::minus_pi_to_pi);
        if (!rational_multiple_of_pi(arg.theta))
            fail(col, "found a fractional power of a complex number whose argument is no rational multiple of pi; "
                      "expected a base such as 1 + i or 4 + 4*sqrt(3)*i");
        const ex modulus = kth_root(canonical(base.w() * base.w() + base.x() * base.x()), 2, col);
        ex rho = kth_root(modulus, k, col);
        const long m = p < 0 ? -p : p;
        rho = canonical(GiNaC::pow(rho, numeric(m)));
        if (p < 0) rho = canonical(ex(1) / rho);
        const ex phi = canonical(arg.theta * numeric(p) / numeric(k));
        return checked(Val::canon_of(canonical(rho * exact_cos(phi)), canonical(rho * exact_sin(phi)), 0, 0), col);
    }

    static std::string text_of(const numeric& q) {
        std::ostringstream os;
        os << q;
        std::string s = os.str();
        if (s.size() > 24) s = s.substr(0, 20) + "…";
        return s;
    }

    // |(x, y, z)| exactly, keeping π outside the root: |(π/4)i| = π/4.
    ex vector_length(const Val& q, std::uint32_t col) {
        int nonzero = 0;
        ex only;
        for (int i = 1; i <= 3; ++i)
            if (!q[std::size_t(i)].is_zero()) { ++nonzero; only = q[std::size_t(i)]; }
        if (nonzero == 1) return sign_of(only, col) < 0 ? canonical(-only) : only;
        numeric sum = 0;
        bool all_pi = true;
        for (int i = 1; i <= 3 && all_pi; ++i) {
            const auto m = rational_multiple_of_pi(q[std::size_t(i)]);
            if (q[std::size_t(i)].is_zero()) continue;
            if (!m) all_pi = false;
            else sum += *m * *m;
        }
        if (all_pi) {
            check_radicand(ex(sum), col);
            return canonical(GiNaC::Pi * exact_sqrt(ex(sum)));
        }
        // |v|² = Σ c² expanded by canonical(): charged as in inverse(), before the work; with
        // functions or nested radicals inside, each square costs about nodes(c)² (a 189-node
        // component took 150 ms), so their sizes are bounded too
        std::size_t products = 0, square_nodes = 0;
        for (int i = 1; i <= 3; ++i) products += term_count(q[std::size_t(i)]) * term_count(q[std::size_t(i)]);
        const bool heavy = has_heavy_atoms(q.x()) || has_heavy_atoms(q.y()) || has_heavy_atoms(q.z());
        spend((heavy ? ReaderBounds::heavy_work_factor : 1) * products, col);
        if (heavy) {
            for (int i = 1; i <= 3; ++i) {
                const std::size_t n = bound_nodes(q[std::size_t(i)], col);
                square_nodes += n * n;
            }
            if (square_nodes > ReaderBounds::max_square_nodes)
                fail_too_large(col);
        }
        const ex squares = canonical(q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
        check_radicand(squares, col);
        return exact_sqrt(squares);
    }

    // e^w with a huge real w is too large for any arithmetic that follows (CLN's floats
    // overflow at e^(10^19) or so, and the grader's zero test evaluates numerically).
    static void check_exp_argument(const ex& w, std::uint32_t col) {
        if (w.is_zero()) return;
        bool ok = false;
        try {
            const ex v = w.evalf();
            ok = is_a<numeric>(v) && GiNaC::abs(ex_to<numeric>(v)) <= numeric(ReaderBounds::max_exp_argument);
        } catch (const std::exception&) {
        }
        if (!ok)
            fail(col, "found e to a power beyond ±" + std::to_string(ReaderBounds::max_exp_argument) +
                          ", a number too large to work with; expected a smaller exponent");
    }

    // e^(w + v) = e^w (cos|v| + v/|v| sin|v|).
    Val exponential(const Val& q, std::uint32_t col) {
        check_exp_argument(q.w(), col);
        const ex ew = q.w().is_zero() ? ex(1) : GiNaC::exp(q.w());
        if (is_real(q)) return checked(scalar_q(ew), col);
        const ex len = vector_length(q, col);
        check_trig_argument(len, col);
        std::vector<ex> seen;
        count_radicals(len, seen, col);
        const ex c = exact_cos(len), s = exact_sin(len);
        spend_on_reciprocal(len, col);
        const ex f = canonical(s / len);
        // sin|v|/|v| of a nested |v| can be far larger than |v|: bound it before the products
        bound_exponential_products(q, ew, bound_nodes(f, col), col);
        return checked(Val::canon_of(c * ew, f * q.x() * ew, f * q.y() * ew, f * q.z() * ew), col);
    }

    struct TanEntry {
        double approx;
        ex value;
        numeric q;
    };

    // Exact atan for the tangents of the multiples of π/12 and π/8 (GiNaC knows only atan 1).
    static const std::vector<TanEntry>& tan_table() {
        static const std::vector<TanEntry> table = [] {
            std::vector<TanEntry> t;
            const ex r2 = GiNaC::sqrt(ex(2)), r3 = GiNaC::sqrt(ex(3));
            auto add = [&](const ex& v, numeric q) {
                const ex c = canonical(v);
                const double d = ex_to<numeric>(c.evalf()).to_double();
                t.push_back({d, c, q});
                t.push_back({-d, canonical(-c), -q});
            };
            add(2 - r3, numeric(1, 12));
            add(r3 / 3, numeric(1, 6));
            add(r3, numeric(1, 3));
            add(2 + r3, numeric(5, 12));
            add(r2 - 1, numeric(1, 8));
            add(r2 + 1, numeric(3, 8));
            return t;
        }();
        return table;
    }

    ex arctan(const ex& x) {
        if (!is_a<numeric>(x)) {
            const ex v = x.evalf();
            if (is_a<numeric>(v) && ex_to<numeric>(v).is_real()) {
                const double d = ex_to<numeric>(v).to_double();
                for (const TanEntry& e : tan_table())
                    if (std::fabs(d - e.approx) < 1e-9 && canonical(x - e.value).is_zero())
                        return GiNaC::Pi * e.q;
            }
        }
        return GiNaC::atan(x);
    }

    Val function(const Node& n) {
        const Fn fn = Fn(n.aux);
        const ex x = real(n.a, std::string("the argument of ") + fn_name(fn));
        column = n.column;
        if (fn != Fn::atan && fn != Fn::acos && fn != Fn::asin) check_trig_argument(x, n.column);
        switch (fn) {
        case Fn::cos: return checked(scalar_q(exact_cos(x)), n.column);
        case Fn::sin: return checked(scalar_q(exact_sin(x)), n.column);
        case Fn::tan: {
            const ex c = exact_cos(x);
            if (canonical(c).is_zero())
                fail(n.column, "found tan of an angle where cos is 0, so tan is undefined; expected an angle where tan is defined");
            return checked(scalar_q(canonical(exact_sin(x) / c)), n.column);
        }
        case Fn::atan: return checked(scalar_q(arctan(x)), n.column);
        case Fn::acos:
        case Fn::asin: {
            if (sign_of(canonical(1 - x * x), n.column) < 0)
                fail(n.column, std::string("found ") + fn_name(fn) +
                                   " of a number outside [-1, 1]; expected an argument from -1 to 1");
            return checked(scalar_q(canonical(fn == Fn::acos ? GiNaC::acos(x) : GiNaC::asin(x))), n.column);
        }
        case Fn::cis: return checked(Val::canon_of(exact_cos(x), exact_sin(x), 0, 0), n.column);
        case Fn::exp: return exponential(scalar_q(x), n.column);
        }
        fail(n.column, "found an unknown function; expected cos, sin, tan, atan, acos, asin, cis or exp");
    }

    Val root(const Node& n) {
        const int k = n.aux;
        const ex x = real(n.a, k == 2 ? "the argument of a square root" : "the argument of a root");
        column = n.column;
        const int sgn = sign_of(x, n.column);
        if (sgn < 0 && k == 2 && (n.units & kHasI))  // √−4 = 2i, the principal root
            return checked(Val::canon_of(0, kth_root(canonical(-x), 2, n.column), 0, 0), n.column);
        if (sgn < 0 && k % 2 == 0)
            fail(n.column, "found the square root of a negative number, which is not real; expected a number of at least 0 under the root");
        if (sgn == 0) return scalar_q(0);
        if (sgn < 0) return checked(scalar_q(canonical(-kth_root(canonical(-x), k, n.column))), n.column);
        return checked(scalar_q(kth_root(x, k, n.column)), n.column);
    }

    ex angle(const Node& n) {
        ex d = real(n.a, "an angle in degrees");
        if (n.b >= 0) d = d + real(n.b, "the minutes") / 60;
        if (n.c >= 0) d = d + real(n.c, "the seconds") / 3600;
        column = n.column;
        const ex r = canonical(d * GiNaC::Pi / 180);
        std::size_t nodes = 0;
        scan(r, nodes, n.column);
        return r;
    }

    Val tuple(const Node& n) {
        std::vector<ex> v;
        for (std::int32_t e = n.a; e >= 0; e = tree_[e].next) {
            if (tree_[e].kind == NodeKind::tuple)
                fail(tree_[e].column, "found a list inside a list; expected a matrix [[a, b, c], [d, e, f], [g, h, i]] only as the whole answer");
            v.push_back(real(e, "an entry of a list"));
        }
        switch (v.size()) {
        case 2: return Val(v[0], v[1], 0, 0);
        case 3: return Val(0, v[0], v[1], v[2]);
        case 4: return Val(v[0], v[1], v[2], v[3]);
        default:
            fail(n.column, "found a list of " + std::to_string(v.size()) +
                               " entries; expected 2 (a complex number), 3 (a point) or 4 (a quaternion)");
        }
    }
};

// ---------------------------------------------------------------------------------------
// The whole answer: matrices, tuples, polar forms, and the kind by form.

class Answer {
public:
    Answer(const Tree& tree, Evaluator& ev, std::string_view text) : tree_(tree), ev_(ev), s_(text) {}

    Value value() {
        const Node& top = tree_[tree_.root];
        if (top.kind == NodeKind::tuple) return tuple_value(top);
        if (auto polar = polar_value()) return *polar;
        const Val q = ev_.eval(tree_.root);
        if (top.units & kHasJK) return Value{Kind::quaternion, {q.w(), q.x(), q.y(), q.z()}};
        if (top.units & kHasI) return Value{Kind::complex, {q.w(), q.x()}};
        return Value{Kind::scalar, {q.w()}};
    }

private:
    const Tree& tree_;
    Evaluator& ev_;
    std::string_view s_;

    Value tuple_value(const Node& top) {
        if (tree_[top.a].kind == NodeKind::tuple) {
            std::vector<ex> entries;
            int rows = 0;
            for (std::int32_t r = top.a; r >= 0; r = tree_[r].next) {
                const Node& row = tree_[r];
                ++rows;
                if (row.kind != NodeKind::tuple || row.value != 3 || rows > 3)
                    Evaluator::fail(row.column, "found a matrix row that is not a list of 3 entries, or a 4th row; expected a 3×3 matrix [[a, b, c], [d, e, f], [g, h, i]]");
                for (std::int32_t e = row.a; e >= 0; e = tree_[e].next) {
                    if (tree_[e].kind == NodeKind::tuple)
                        Evaluator::fail(tree_[e].column, "found a list nested three deep; expected a 3×3 matrix [[a, b, c], [d, e, f], [g, h, i]]");
                    entries.push_back(ev_.real(e, "a matrix entry"));
                }
            }
            if (rows != 3)
                Evaluator::fail(top.column, "found a matrix of " + std::to_string(rows) +
                                                " rows; expected a 3×3 matrix [[a, b, c], [d, e, f], [g, h, i]]");
            return Value{Kind::matrix, std::move(entries)};
        }
        const Val q = ev_.eval(tree_.root);
        switch (top.value) {
        case 2: return Value{Kind::complex, {q.w(), q.x()}};
        case 3: return Value{Kind::point, {q.x(), q.y(), q.z()}};
        default: return Value{Kind::quaternion, {q.w(), q.x(), q.y(), q.z()}};
        }
    }

    // r·(cos θ + i sin θ), r·cis θ, r·e^(iθ) as the whole answer (r real, in front, or absent):
    // the shape from polar_shape(), then θ evaluated (and checked) before r.
    std::optional<Value> polar_value() {
        const auto shape = polar_shape(tree_);
        if (!shape) return std::nullopt;
        ex theta;
        switch (shape->core) {
        case PolarShape::Core::cis: theta = ev_.real(shape->angle, "the argument of cis"); break;
        case PolarShape::Core::exp: {
            const Val v = ev_.eval(shape->angle);
            if (!v.w().is_zero() || !v.y().is_zero() || !v.z().is_zero()) return std::nullopt;
            theta = v.x();
            break;
        }
        case PolarShape::Core::cos_sin: {
            theta = ev_.real(shape->angle, "the argument of cos");
            const ex b = ev_.real(shape->sin_angle, "the argument of sin");
            if (!canonical(theta - b).is_zero()) return std::nullopt;
            break;
        }
        }
        ex rv = shape->modulus >= 0 ? ev_.real(shape->modulus, "the modulus") : ex(1);
        if (shape->negative) rv = -rv;
        return Value{Kind::polar, {canonical(rv), canonical(theta)}};
    }
};

// The echo printers are in reader_echo.cpp (echo_plain, echo_latex in reader_syntax.h).

}  // namespace
}  // namespace reading

namespace {

/// The last safety net on size: every component must evaluate numerically (CLN's float
/// exponent range is finite) to less than 2^max_magnitude_bits, so that what the grader does
/// with the value next (numeric approximations, the zero test) cannot overflow.
void check_magnitude(const Value& v) {
    using namespace reading;
    static const numeric limit = numeric(2).power(ReaderBounds::max_magnitude_bits);
    for (const ex& c : v.components) {
        if (is_a<numeric>(c)) continue;  // rationals: bounded by max_number_bits already
        bool ok = false;
        try {
            const ex a = c.evalf();
            ok = is_a<numeric>(a) && GiNaC::abs(ex_to<numeric>(a)) < limit;
        } catch (const std::exception&) {
        }
        if (!ok)
            throw ReadError(1, "found a value too large to work with (beyond 2^" + std::to_string(ReaderBounds::max_magnitude_bits) +
                                   "); expected smaller numbers");
    }
}

}  // namespace

Reading read_answer(std::string_view text, const ReadLimits& limits) {
    using namespace reading;
    const CanonicalMemo memo;  // an answer's pieces are canonicalised again as they combine
    Reading out;
    std::vector<Token> tokens;
    tokens.reserve(std::min<std::size_t>(text.size() + 1, 64));
    Tree tree;
    std::uint32_t column = 1;
    try {
        lex(text, limits, tokens, out.decimals);
        parse(text, tokens, limits, tree);
        Evaluator ev(text, tree, limits);
        try {
            Answer answer(tree, ev, text);
            out.value = answer.value();
            check_magnitude(out.value);
        } catch (const ReadError&) {
            throw;
        } catch (...) {
            column = ev.column;
            throw;
        }
        out.plain.reserve(text.size() + 16);
        echo_plain(tree, text, out.plain);
        echo_latex(tree, text, out.latex);
        out.undone = undone_work(tree);
        out.unsimplified = unsimplified(tree, text);
    } catch (const ReadError&) {
        throw;
    } catch (const CanonicalTooLarge&) {
        throw ReadError(column, kTooLarge, true);
    } catch (const std::bad_alloc&) {
        throw ReadError(column, "found an answer too large to read; expected a shorter answer", true);
    } catch (const std::exception& e) {
        std::string what = e.what();
        if (what.size() > 120) what = what.substr(0, 120);
        throw ReadError(column, "found an expression that cannot be evaluated exactly (" + what +
                                    "); expected an answer with a finite exact value");
    } catch (...) {
        throw ReadError(column, "found an expression that cannot be evaluated exactly; expected an answer with a finite exact value");
    }
    return out;
}

namespace {

// A 3×3 matrix or a triangle in decimals has 9 distinct literals; hostile input may have hundreds.
constexpr std::size_t kMaxProbedDecimals = 16;

bool is_decimal_literal(std::string_view t) { return t.find_first_of(".eE") != std::string_view::npos; }

}  // namespace

std::vector<DecimalProbe> probe_decimals(std::string_view text, const ReadLimits& limits) {
    using namespace reading;
    const CanonicalMemo memo;
    std::vector<Token> tokens;
    DecimalUse decimals;
    Tree tree;
    lex(text, limits, tokens, decimals);
    std::vector<DecimalProbe> probes;
    if (!decimals.any) return probes;
    parse(text, tokens, limits, tree);
    for (const Node& n : tree.nodes) {
        if (n.kind != NodeKind::number) continue;
        const std::string_view t = text.substr(n.begin, n.end - n.begin);
        if (!is_decimal_literal(t)) continue;
        if (std::any_of(probes.begin(), probes.end(), [&](const DecimalProbe& p) { return p.text == t; })) continue;
        DecimalProbe p;
        p.text = std::string(t);
        std::tie(p.half_unit, p.significant) = literal_precision(t);
        if (probes.size() >= kMaxProbedDecimals) {
            // each probe reads the answer again: past the bound one unmoved literal stands for
            // the rest, so that no component is accepted by tolerance (judged exactly)
            probes.push_back(std::move(p));
            break;
        }
        const GiNaC::numeric step = p.half_unit / GiNaC::numeric(10).power(12);
        for (const GiNaC::numeric& delta : {step, -step}) {
            try {
                Evaluator ev(text, tree, limits);
                ev.nudge(t, delta);
                Answer answer(tree, ev, text);
                p.nudged = answer.value();
                p.delta = delta;
                p.moved = true;
                break;
            } catch (...) {
                // acos(1.0) moved up leaves the domain: try the other way
            }
        }
        probes.push_back(std::move(p));
    }
    return probes;
}

std::string unreadable_message(std::size_t column, const std::string& what) {
    std::string w = what;
    // ReadError::what() starts "at column N: "; the sentence names the column itself
    const std::string prefix = "at column " + std::to_string(column) + ": ";
    if (w.compare(0, prefix.size(), prefix) == 0) w.erase(0, prefix.size());
    while (!w.empty() && (w.back() == '.' || w.back() == ' ')) w.pop_back();
    if (w.size() >= 2 && std::isupper(static_cast<unsigned char>(w[0])) &&
        std::islower(static_cast<unsigned char>(w[1])))
        w[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(w[0])));
    if (w.empty()) w = "the answer could not be read";
    return fmt::format("Reading stopped at column {}: {}.", column, w);
}

}  // namespace hamilton
