// Zero testing that is sound: structure first, then numbers backed by a separation bound.
#include "algebra/exact_zero.h"

#include "algebra/cyclotomic.h"
#include "algebra/trig_rational.h"
#include "algebra/turns.h"

#include "algebra/arg_relations.h"
#include "algebra/exact.h"
#include "algebra/trig_products.h"

#include <ginac/ginac.h>

#include <algorithm>
#include <map>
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

/// cos(qπ) or sin(qπ) for a rational q: an algebraic number (half an algebraic integer).
bool is_trig_atom(const ex& e) {
    bool sine;
    numeric q;
    long n;
    return is_a<function>(e) && trig_power(e, sine, q, n);
}

/// True if e is built from rationals, cos and sin of rational multiples of π, +, ×, and
/// integer or rational powers only: an algebraic number.
bool is_radical_expression(const ex& e) {
    if (is_trig_atom(e)) return true;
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

/// The degree bound of the trig atoms: all of them lie in ℚ(ζ_K), of degree φ(K).
struct Cyclotomic {
    numeric conductor = 1;

    void add(const ex& atom) {
        bool sine;
        numeric q;
        long n;
        trig_power(atom, sine, q, n);
        // cos(aπ/N) = Re ζ_{2N}^a; sin(aπ/N) = cos((N − 2a)π/2N) lies in ℚ(ζ_{4N})
        conductor = lcm(conductor, (sine ? 4 : 2) * q.denom());
    }
    /// log₂ φ(K), or nullopt when K is too large to factor cheaply.
    std::optional<double> log2_degree() const {
        if (conductor > numeric(1000000000L)) return std::nullopt;
        long k = conductor.to_long(), phi = k;
        for (long p = 2; p * p <= k; ++p) {
            if (k % p) continue;
            while (k % p == 0) k /= p;
            phi -= phi / p;
        }
        if (k > 1) phi -= phi / k;
        return std::log2(static_cast<double>(phi));
    }
};

Bound bfmss(const ex& e, std::set<ex, ex_is_less>& radicals, double& degree_log2, Cyclotomic& field) {
    if (is_trig_atom(e)) {
        // 2cos(qπ) and 2sin(qπ) are algebraic integers with every conjugate at most 2
        field.add(e);
        return {1, 1};
    }
    if (is_a<numeric>(e)) {
        const numeric& n = ex_to<numeric>(e);
        return {log2_abs(n.numer()), log2_abs(n.denom())};
    }
    if (is_a<add>(e)) {
        Bound acc = bfmss(e.op(0), radicals, degree_log2, field);
        for (std::size_t i = 1; i < e.nops(); ++i) {
            const Bound b = bfmss(e.op(i), radicals, degree_log2, field);
            acc = {log2_sum(acc.log_u + b.log_l, acc.log_l + b.log_u), acc.log_l + b.log_l};
        }
        return acc;
    }
    if (is_a<mul>(e)) {
        Bound acc;
        for (std::size_t i = 0; i < e.nops(); ++i) {
            const Bound b = bfmss(e.op(i), radicals, degree_log2, field);
            acc = {acc.log_u + b.log_u, acc.log_l + b.log_l};
        }
        return acc;
    }
    // power: base^(p/k) = (k-th root of base)^p
    const numeric x = ex_to<numeric>(e.op(1));
    Bound b = bfmss(e.op(0), radicals, degree_log2, field);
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

/// e evaluated with `digits` decimal digits (Digits restored however it ends).
ex evalf_at(const ex& e, long digits) {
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
    return v;
}

numeric evaluate(const ex& e, long digits) {
    const ex v = evalf_at(e, digits);
    return is_a<numeric>(v) ? ex_to<numeric>(v) : numeric(1);  // not numeric: not zero-testable
}

Truth radical_is_zero(const ex& c) {
    if (c.is_zero()) return Truth::yes;
    if (in_prime_radical_field(c)) return Truth::no;
    if (!is_radical_expression(c)) {
        // cos 1, sin(1/2): polynomial identities among them are decided through e^{ig}
        if (const Truth t = zero_by_exponentials(c); t != Truth::unknown) return t;
        // other atoms (atan, cos of a non-table angle): a clear nonzero value is still a no
        const numeric quick = evaluate(c, 40);
        if (!quick.is_real() || abs(quick) > numeric(1, 1000000000000000L)) return Truth::no;
        return Truth::unknown;
    }
    std::set<ex, ex_is_less> radicals;
    double degree_log2 = 0;
    Cyclotomic field;
    const Bound b = bfmss(c, radicals, degree_log2, field);
    const auto field_degree = field.log2_degree();
    if (!field_degree) return Truth::unknown;
    degree_log2 += *field_degree;
    // fast reject at modest precision; the error is relative to the terms' size (2^log_u)
    const numeric quick = evaluate(c, 30 + static_cast<long>(std::max(0.0, b.log_u) * 0.30103));
    if (!quick.is_real()) return Truth::no;
    if (abs(quick) > numeric(1, 1000000000000000L)) return Truth::no;
    // past the root bound's reach (many radicals beside a cosine of no closed form, a value
    // within 10⁻¹⁵ of 0): the cyclotomic field decides it when e lives in one
    if (degree_log2 > 20) return zero_in_cyclotomic_field(c);
    const double degree = std::exp2(degree_log2);
    // E ≠ 0 ⇒ |E| ≥ 2^-(bits)
    const double bits = (degree - 1) * b.log_u + b.log_l + 2;
    if (bits > kMaxBoundBits) return zero_in_cyclotomic_field(c);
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

/// A value clearly away from 0 at 40 digits is proven non-zero; otherwise nothing is known.
Truth numeric_only(const ex& c) {
    const numeric v = evaluate(c, 40);
    if (!v.is_real() || abs(v) > numeric(1, 1000000000000000L)) return Truth::no;
    return Truth::unknown;
}

/// The transcendental atoms of a canonical expression replaced by symbols: π, and atan,
/// acos, asin through their decompositions r·π + Σ n_p θ_p (arg_relations.h). The algebraic
/// atoms cos(qπ), sin(qπ) are hidden behind symbols of their own first, so that the π
/// inside them is not taken for the transcendental one.
class Transcendentals : public map_function {
public:
    ex operator()(const ex& e) override {
        if (is_trig_atom(e)) return hide(e);
        if (e.is_equal(Pi)) return pi_;
        if (is_inverse_trig(e)) {
            const auto d = decompose_inverse_trig(e);
            if (!d) {
                undecomposed_ = true;
                return hide(e);
            }
            ex v = d->pi_multiple * pi_;
            for (const auto& [p, n] : d->primes) v += n * theta(p);
            return v;
        }
        if (is_a<function>(e) && e.has(Pi)) {
            other_ = true;
            return hide(e);
        }
        return e.map(*this);
    }

    bool has_thetas() const { return !thetas_.empty(); }
    bool undecomposed() const { return undecomposed_; }
    bool other() const { return other_; }
    bool is_transcendental(const ex& s) const {
        if (s.is_equal(pi_)) return true;
        for (const auto& [p, t] : thetas_)
            if (s.is_equal(t)) return true;
        return false;
    }
    ex unhide(const ex& e) const { return e.subs(hidden_); }

private:
    ex hide(const ex& e) {
        for (const auto& [s, v] : hidden_)
            if (v.is_equal(e)) return s;
        const symbol s;
        hidden_[s] = e;
        return s;
    }
    const symbol& theta(long p) {
        auto it = thetas_.find(p);
        if (it == thetas_.end()) it = thetas_.emplace(p, symbol()).first;
        return it->second;
    }

    symbol pi_;
    std::map<long, symbol> thetas_;
    exmap hidden_;
    bool undecomposed_ = false, other_ = false;
};

Truth decide_zero(const ex& e) {
    ex c;
    try {
        c = canonical(e);
    } catch (const std::exception&) {
        return Truth::unknown;
    }
    if (c.is_zero()) return Truth::yes;
    if (!c.has(Pi) && !c.has(atan(wild())) && !c.has(acos(wild())) && !c.has(asin(wild()))) return radical_is_zero(c);
    Transcendentals t;
    const ex masked = expand(t(c));
    if (t.other() || t.undecomposed()) {
        // acos and asin of numbers off the Gaussian rationals: through e^{iθ}, where it applies
        const Truth turns = zero_by_turns(c);
        return turns != Truth::unknown ? turns : numeric_only(c);
    }
    // collect the monomials in π and the θ_p, each with its algebraic coefficient
    std::map<ex, ex, ex_is_less> monomials;
    for (const ex& term : terms_of(masked)) {
        ex mono = 1, coeff = 1;
        for (const ex& f : factors_of(term)) {
            const ex base = is_a<power>(f) ? f.op(0) : f;
            if (t.is_transcendental(base)) {
                if (is_a<power>(f) && !(is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_pos_integer()))
                    return numeric_only(c);  // 1/π: no polynomial
                mono *= f;
            } else {
                coeff *= f;
            }
        }
        monomials[mono] += coeff;
    }
    // π is transcendental: a polynomial in π vanishes iff every coefficient does. With θ_p,
    // Baker's theorem decides linear forms only: a product with one stays unknown. Both need
    // algebraic coefficients: e or cos 1 among them, and only the value itself can say no.
    for (const auto& [mono, coeff] : monomials)
        if (!is_radical_expression(t.unhide(coeff))) return numeric_only(c);
    Truth result = Truth::yes;
    for (const auto& [mono, coeff] : monomials) {
        const Truth z = radical_is_zero(t.unhide(coeff));
        const bool linear = mono.is_equal(1) || t.is_transcendental(mono);
        if (z == Truth::no && !linear && t.has_thetas()) return numeric_only(c);
        if (z == Truth::no) return Truth::no;
        if (z == Truth::unknown) result = Truth::unknown;
    }
    return result;
}

}  // namespace

Truth equal_exactly(const ex& a, const ex& b) { return is_zero_exactly(a - b); }

bool is_algebraic_number(const ex& e) { return is_radical_expression(e); }

std::optional<numeric> real_value(const ex& e, long digits) {
    if (is_a<numeric>(e) && ex_to<numeric>(e).is_rational()) return ex_to<numeric>(e);
    try {
        const ex v = evalf_at(e, digits);
        if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real()) return std::nullopt;
        return ex_to<numeric>(v);
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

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
