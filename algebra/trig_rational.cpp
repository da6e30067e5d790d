// Laurent polynomials in u = e^{ig} for the trig of rational angles.
#include "algebra/trig_rational.h"

#include <ginac/ginac.h>

#include <map>
#include <vector>

namespace hamilton {

using namespace GiNaC;

namespace {

constexpr long kMaxMultiple = 64;

bool is_rational_trig(const ex& e) {
    if (!is_a<function>(e) || e.nops() != 1) return false;
    if (!is_ex_the_function(e, cos) && !is_ex_the_function(e, sin)) return false;
    return is_a<numeric>(e.op(0)) && ex_to<numeric>(e.op(0)).is_rational() && !e.op(0).is_zero();
}

void collect_atoms(const ex& e, std::vector<ex>& atoms, bool& other) {
    if (is_rational_trig(e)) {
        for (const ex& a : atoms)
            if (a.is_equal(e)) return;
        atoms.push_back(e);
        return;
    }
    if (is_a<function>(e) && !is_algebraic_number(e)) other = true;  // atan 2, e^x, cos √2 …
    if (e.is_equal(Pi)) other = true;
    for (std::size_t i = 0; i < e.nops(); ++i) collect_atoms(e.op(i), atoms, other);
}

/// The greatest common divisor of nonzero rationals.
numeric rational_gcd(const std::vector<numeric>& xs) {
    numeric num = 0, den = 1;
    for (const numeric& x : xs) {
        num = gcd(num, abs(x.numer()));
        den = lcm(den, x.denom());
    }
    return num / den;
}

}  // namespace

Truth zero_by_exponentials(const ex& e) {
    try {
        std::vector<ex> atoms;
        bool other = false;
        collect_atoms(e, atoms, other);
        if (atoms.empty() || other) return Truth::unknown;
        std::vector<numeric> angles;
        for (const ex& a : atoms) angles.push_back(ex_to<numeric>(a.op(0)));
        const numeric g = rational_gcd(angles);
        const symbol u("u");
        exmap to_u;
        for (std::size_t k = 0; k < atoms.size(); ++k) {
            const numeric m = angles[k] / g;
            if (!m.is_integer() || abs(m) > kMaxMultiple) return Truth::unknown;
            const ex up = pow(u, m), down = pow(u, -m);
            to_u[atoms[k]] = is_ex_the_function(atoms[k], cos) ? (up + down) / 2 : (up - down) / (2 * I);
        }
        const ex laurent = expand(e.subs(to_u));
        std::map<int, ex> coefficients;
        for (std::size_t i = 0, n = is_a<add>(laurent) ? laurent.nops() : 1; i < n; ++i) {
            const ex term = is_a<add>(laurent) ? laurent.op(i) : laurent;
            const int d = term.degree(u);
            if (term.ldegree(u) != d) return Truth::unknown;
            coefficients[d] += term.subs(u == 1);
        }
        Truth result = Truth::yes;
        for (const auto& [d, c] : coefficients) {
            const ex re = c.real_part(), im = c.imag_part();
            if (!is_algebraic_number(re) || !is_algebraic_number(im)) return Truth::unknown;
            const Truth r = is_zero_exactly(re), i = is_zero_exactly(im);
            if (r == Truth::no || i == Truth::no) return Truth::no;
            if (r != Truth::yes || i != Truth::yes) result = Truth::unknown;
        }
        return result;
    } catch (const std::exception&) {
        return Truth::unknown;
    }
}

}  // namespace hamilton
