// Zero testing that is sound: structure first, then numbers backed by a separation bound.
#include "algebra/exact_zero.h"

#include "algebra/exact.h"

#include <ginac/ginac.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>
#include <vector>

namespace hamilton {

using namespace GiNaC;

namespace {

// Radicands below this are fully factored by canonical() (trial division to 10⁵).
const numeric kFactoredBelow = numeric(10000000000L);
constexpr double kMaxBoundBits = 40000;  // beyond this, a proof costs too much: unknown

/// True if every atom of e is a rational or √p for a prime p (so e ∈ ℚ(√p₁,…)).
bool in_prime_radical_field(const ex& e) {
    if (is_a<numeric>(e)) return ex_to<numeric>(e).is_rational();
    if (is_a<power>(e)) {
        if (is_a<numeric>(e.op(0)) && e.op(1).is_equal(numeric(1, 2))) {
            const numeric& b = ex_to<numeric>(e.op(0));
            return b.is_pos_integer() && b < kFactoredBelow;
        }
        return false;
    }
    if (is_a<add>(e) || is_a<mul>(e)) {
        for (std::size_t i = 0; i < e.nops(); ++i)
            if (!in_prime_radical_field(e.op(i))) return false;
        return true;
    }
    return false;
}

/// True if e is built from rationals, +, ×, and integer or rational powers only.
bool is_radical_expression(const ex& e) {
    if (is_a<numeric>(e)) return ex_to<numeric>(e).is_rational();
    if (is_a<power>(e))
        return is_radical_expression(e.op(0)) && is_a<numeric>(e.op(1)) &&
               ex_to<numeric>(e.op(1)).is_rational();
    if (is_a<add>(e) || is_a<mul>(e)) {
        for (std::size_t i = 0; i < e.nops(); ++i)
            if (!is_radical_expression(e.op(i))) return false;
        return true;
    }
    return false;
}

/// log₂ of the BFMSS quantities u(E), l(E), and the distinct radicals met.
struct Bound {
    double log_u = 0, log_l = 0;
};

double log2_abs(const numeric& n) {
    if (n.is_zero()) return 0;
    const numeric a = abs(n);
    const long bits = a.int_length();
    if (bits < 1000) return std::log2(a.to_double());
    return static_cast<double>(bits);
}

double log2_sum(double a, double b) {  // log₂(2^a + 2^b)
    const double hi = std::max(a, b), lo = std::min(a, b);
    return hi + std::log2(1 + std::exp2(lo - hi));
}

Bound bfmss(const ex& e, std::set<ex, ex_is_less>& radicals, double& degree_log2) {
    if (is_a<numeric>(e)) {
        const numeric& n = ex_to<numeric>(e);
        return {log2_abs(n.numer()), log2_abs(n.denom())};
    }
    if (is_a<add>(e)) {
        Bound acc = bfmss(e.op(0), radicals, degree_log2);
        for (std::size_t i = 1; i < e.nops(); ++i) {
            const Bound b = bfmss(e.op(i), radicals, degree_log2);
            acc = {log2_sum(acc.log_u + b.log_l, acc.log_l + b.log_u), acc.log_l + b.log_l};
        }
        return acc;
    }
    if (is_a<mul>(e)) {
        Bound acc;
        for (std::size_t i = 0; i < e.nops(); ++i) {
            const Bound b = bfmss(e.op(i), radicals, degree_log2);
            acc = {acc.log_u + b.log_u, acc.log_l + b.log_l};
        }
        return acc;
    }
    // power: base^(p/k) = (k-th root of base)^p
    const numeric x = ex_to<numeric>(e.op(1));
    Bound b = bfmss(e.op(0), radicals, degree_log2);
    const numeric k = x.denom();
    if (k > 1) {
        const double kd = k.to_double();
        const ex root = pow(e.op(0), numeric(1) / k);
        if (radicals.insert(root).second) degree_log2 += std::log2(kd);
        if (b.log_u >= b.log_l)
            b = {(b.log_u + (kd - 1) * b.log_l) / kd + 1e-9, b.log_l};
        else
            b = {b.log_u, ((kd - 1) * b.log_u + b.log_l) / kd + 1e-9};
    }
    const double p = std::fabs(x.numer().to_double());
    b = {b.log_u * p, b.log_l * p};
    if (x.is_negative()) std::swap(b.log_u, b.log_l);
    return b;
}

/// evalf that evaluates each distinct subexpression once: GiNaC's own evalf visits every
/// occurrence, and a student's e^(…) or cos(√2) can occur hundreds of times in a difference.
class SharedEvalf : public map_function {
public:
    ex operator()(const ex& e) override {
        if (e.nops() == 0) return e.evalf();  // numbers, π
        const auto it = seen_.find(e);
        if (it != seen_.end()) return it->second;
        ex v = e.map(*this).evalf();  // the children as numbers, then this node
        seen_.emplace(e, v);
        return v;
    }

private:
    std::unordered_map<ex, ex, ExHash, ex_is_equal> seen_;
};

/// e evaluated with `digits` decimal digits.
numeric evaluate(const ex& e, long digits) {
    const long saved = Digits;
    Digits = digits;
    ex v;
    try {
        if (has_more_nodes_than(e, 64)) {
            SharedEvalf shared;
            v = shared(e);
        } else {
            v = e.evalf();  // small: nothing much is shared, and GiNaC's own walk is cheaper
        }
    } catch (...) {
        Digits = saved;
        throw;
    }
    Digits = saved;
    return is_a<numeric>(v) ? ex_to<numeric>(v) : numeric(1);  // not numeric: not zero-testable
}

Truth radical_is_zero(const ex& c) {
    if (c.is_zero()) return Truth::yes;
    if (in_prime_radical_field(c)) return Truth::no;
    if (!is_radical_expression(c)) {
        // other atoms (atan, cos of a non-table angle): a clear nonzero value is still a no
        const numeric quick = evaluate(c, 40);
        if (!quick.is_real() || abs(quick) > numeric(1, 1000000000000000L)) return Truth::no;
        return Truth::unknown;
    }
    std::set<ex, ex_is_less> radicals;
    double degree_log2 = 0;
    const Bound b = bfmss(c, radicals, degree_log2);
    // fast reject at modest precision; the error is relative to the terms' size (2^log_u)
    const numeric quick = evaluate(c, 30 + static_cast<long>(std::max(0.0, b.log_u) * 0.30103));
    if (!quick.is_real()) return Truth::no;
    if (abs(quick) > numeric(1, 1000000000000000L)) return Truth::no;
    if (degree_log2 > 20) return Truth::unknown;
    const double degree = std::exp2(degree_log2);
    // E ≠ 0 ⇒ |E| ≥ 2^-(bits)
    const double bits = (degree - 1) * b.log_u + b.log_l + 2;
    if (bits > kMaxBoundBits) return Truth::unknown;
    // evaluation error is relative to the terms' size, at most 2^log_u: add those digits
    const long digits = static_cast<long>((bits + std::max(0.0, b.log_u)) * 0.30103) + 20;
    const numeric precise = evaluate(c, digits);
    if (!precise.is_real()) return Truth::no;
    const numeric threshold = numeric(2).power(numeric(-static_cast<long>(bits)));
    return abs(precise) < threshold ? Truth::yes : Truth::no;
}

Truth decide_zero(const ex& e);

}  // namespace

Truth is_zero_exactly(const ex& e) {
    // an overflow in CLN's floats (a value near 10^(10^27)) decides nothing: unknown
    try {
        return decide_zero(e);
    } catch (...) {
        return Truth::unknown;
    }
}

namespace {

Truth decide_zero(const ex& e) {
    ex c;
    try {
        c = canonical(e);
    } catch (const std::exception&) {
        return Truth::unknown;
    }
    if (c.is_zero()) return Truth::yes;
    if (!c.has(Pi)) return radical_is_zero(c);
    // splitting by powers of π is sound only when nothing else is transcendental:
    // atan(1/2) + atan(2) = π/2 ties atan to π
    if (!is_radical_expression(c.subs(Pi == 1))) {
        const numeric v = evaluate(c, 40);
        if (!v.is_real() || abs(v) > numeric(1, 1000000000000000L)) return Truth::no;
        return Truth::unknown;
    }
    // π is transcendental: a polynomial in π vanishes iff every coefficient does
    const symbol s;
    const ex p = c.subs(Pi == s).expand();
    if (!p.is_polynomial(s)) return Truth::unknown;
    Truth result = Truth::yes;
    for (int n = p.ldegree(s); n <= p.degree(s); ++n) {
        const ex coeff = p.coeff(s, n);
        if (coeff.has(s)) return Truth::unknown;
        const Truth t = radical_is_zero(coeff);
        if (t == Truth::no) return Truth::no;
        if (t == Truth::unknown) result = Truth::unknown;
    }
    return result;
}

}  // namespace

Truth equal_exactly(const ex& a, const ex& b) { return is_zero_exactly(a - b); }

double approx(const ex& e) {
    try {
        const ex v = e.evalf();
        if (is_a<numeric>(v)) return ex_to<numeric>(v).real().to_double();
    } catch (...) {
        // beyond CLN's float range
    }
    return std::nan("");
}

}  // namespace hamilton
