// Product-to-sum for cos and sin of rational multiples of π, so keys at any angle stay linear in them.
#include "algebra/trig_products.h"

#include "algebra/exact.h"

#include <ginac/ginac.h>

#include <map>
#include <vector>

namespace hamilton {

using namespace GiNaC;

namespace {

constexpr long kMaxTrigDegree = 64;        // cos(x)^64 is already hostile
constexpr std::size_t kMaxTrigTerms = 512; // distinct angles while multiplying out

/// qπ reduced into [0, π] (cos(2π − x) = cos x, sin(2π − x) = −sin x); returns the sign
/// that the reduction puts in front of sin (always 1 for cos).
int reduce_into_half_turn(bool sine, numeric& q) {
    q = mod_two(q);
    if (q <= 1) return 1;
    q = 2 - q;
    return sine ? -1 : 1;
}

/// A sum of coef·cos(qπ) and coef·sin(qπ), keyed by (sine, q) with q in [0, 1].
using TrigSum = std::map<std::pair<bool, numeric>, numeric>;

/// Adds c·(sin|cos)(qπ) with the angle reduced into [0, 1]·π.
void accumulate(TrigSum& sum, bool sine, numeric q, numeric c) {
    c *= reduce_into_half_turn(sine, q);
    if (sine && (q.is_zero() || q == 1)) return;  // sin 0 = sin π = 0
    auto [it, fresh] = sum.emplace(std::make_pair(sine, q), c);
    if (!fresh) {
        it->second += c;
        if (it->second.is_zero()) sum.erase(it);
    }
}

/// sum · (sin|cos)(bπ), by the product-to-sum rules.
TrigSum times(const TrigSum& sum, bool sine_b, const numeric& b) {
    TrigSum out;
    const numeric half(1, 2);
    for (const auto& [key, c] : sum) {
        const bool sine_a = key.first;
        const numeric& a = key.second;
        if (!sine_a && !sine_b) {         // cos a cos b = ½cos(a−b) + ½cos(a+b)
            accumulate(out, false, a - b, c * half);
            accumulate(out, false, a + b, c * half);
        } else if (sine_a && sine_b) {    // sin a sin b = ½cos(a−b) − ½cos(a+b)
            accumulate(out, false, a - b, c * half);
            accumulate(out, false, a + b, -c * half);
        } else if (sine_a) {              // sin a cos b = ½sin(a+b) + ½sin(a−b)
            accumulate(out, true, a + b, c * half);
            accumulate(out, true, a - b, c * half);
        } else {                          // cos a sin b = ½sin(a+b) − ½sin(a−b)
            accumulate(out, true, a + b, c * half);
            accumulate(out, true, a - b, -c * half);
        }
    }
    return out;
}

/// The term with its trig factors multiplied out; unchanged if it has fewer than two.
ex linearise_term(const ex& term, bool& changed) {
    exvector rest;
    std::vector<std::pair<bool, numeric>> factors;
    long degree = 0;
    for (const ex& f : factors_of(term)) {
        bool sine;
        numeric q;
        long n;
        if (trig_power(f, sine, q, n)) {
            degree += n;
            if (degree > kMaxTrigDegree) return term;
            for (long k = 0; k < n; ++k) factors.emplace_back(sine, q);
        } else {
            rest.push_back(f);
        }
    }
    if (degree < 2) return term;
    TrigSum sum;
    sum.emplace(std::make_pair(false, numeric(0)), numeric(1));
    for (const auto& [sine, q] : factors) {
        sum = times(sum, sine, q);
        if (sum.size() > kMaxTrigTerms) return term;
    }
    ex linear = 0;
    for (const auto& [key, c] : sum) linear += c * trig_of_pi(key.first, key.second);
    changed = true;
    return mul(rest) * linear;
}

}  // namespace

numeric mod_two(const numeric& q) {
    const numeric twice = 2 * q.denom();
    numeric r = irem(q.numer(), twice);
    if (r.is_negative()) r += twice;
    return r / q.denom();
}

ex trig_of_pi(bool sine, const numeric& q) {
    if (auto v = sine ? exact_sin_pi(q) : exact_cos_pi(q)) return *v;
    numeric r = q;
    const int sign = reduce_into_half_turn(sine, r);
    return sine ? sign * sin(r * Pi) : cos(r * Pi);
}

bool trig_power(const ex& f, bool& sine, numeric& q, long& n) {
    ex base = f;
    n = 1;
    if (is_a<power>(f)) {
        const ex& e = f.op(1);
        if (!is_a<numeric>(e) || !ex_to<numeric>(e).is_pos_integer()) return false;
        const numeric& k = ex_to<numeric>(e);
        if (k > numeric(kMaxTrigDegree)) return false;
        n = k.to_long();
        base = f.op(0);
    }
    const bool is_cos = is_ex_the_function(base, cos);
    if (!is_cos && !is_ex_the_function(base, sin)) return false;
    const auto m = rational_multiple_of_pi(base.op(0));
    if (!m) return false;
    sine = !is_cos;
    q = *m;
    return true;
}

ex linearise_trig(const ex& e) {
    bool changed = false;
    exvector terms;
    for (const ex& t : terms_of(e)) terms.push_back(linearise_term(t, changed));
    return changed ? canonical(expand(add(terms))) : e;
}

}  // namespace hamilton
