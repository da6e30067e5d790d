// Term-by-term quaternion products, written the way a lecturer expands them.
#include "families/quaternion_steps.h"

#include "algebra/exact.h"
#include "algebra/exact_zero.h"
#include "algebra/rotation.h"
#include "families/family_kit.h"

#include <ginac/ginac.h>

namespace hamilton {

using namespace GiNaC;

namespace {

const char* kUnits[4] = {"", "i", "j", "k"};

/// uv for units u, v (0 = 1, 1 = i, 2 = j, 3 = k): the sign and the resulting unit.
std::pair<int, int> unit_product(int u, int v) {
    if (u == 0) return {1, v};
    if (v == 0) return {1, u};
    if (u == v) return {-1, 0};
    // ij = k, jk = i, ki = j; reversed order flips the sign
    const int next = u % 3 + 1;  // i→j, j→k, k→i
    if (v == next) return {1, 6 - u - v};
    return {-1, 6 - u - v};
}

Formula unit_pair(int u, int v) {
    if (u == 0) return Formula::same(kUnits[v]);
    if (v == 0) return Formula::same(kUnits[u]);
    if (u == v) return Formula(std::string(kUnits[u]) + "^2", std::string(kUnits[u]) + "^2");
    return Formula::same(std::string(kUnits[u]) + kUnits[v]);
}

}  // namespace

Quaternion expand_product(const Formula& lhs, const Quaternion& p, const Quaternion& q, std::vector<Step>& steps,
                          const Formula& title) {
    // first line: one bracket per term of p
    Formula expanded;
    std::vector<ex> contributions[4];
    for (int u = 0; u < 4; ++u) {
        if (p[u].is_zero()) continue;
        std::vector<std::pair<ex, Formula>> group;
        for (int v = 0; v < 4; ++v) {
            if (q[v].is_zero()) continue;
            const ex c = canonical(p[u] * q[v]);
            group.emplace_back(c, unit_pair(u, v));
            const auto [sign, unit] = unit_product(u, v);
            contributions[unit].push_back(canonical(sign * c));
        }
        const Formula g = paren(show_linear(group));
        expanded = expanded.text.empty() ? g : expanded + Formula::same(" + ") + g;
    }
    if (expanded.text.empty()) expanded = Formula::same("0");
    steps.push_back(make_step(title, {line(lhs, paren(show_full(p)) + paren(show_full(q))), cont(expanded)}));

    // second line: the contributions to each component, before adding up
    const Quaternion pq = p * q;
    Formula collected;
    for (int unit = 0; unit < 4; ++unit) {
        if (contributions[unit].empty()) continue;
        Formula part = contributions[unit].size() > 1 ? paren(raw_sum(contributions[unit])) : raw_sum(contributions[unit]);
        if (contributions[unit].size() == 1 && unit != 0) {
            const ex c = contributions[unit][0];
            part = show_linear({{c, Formula::same(kUnits[unit])}});
            collected = collected.text.empty() ? part
                        : (part.text[0] == '-' ? collected + Formula::same(" - ") + Formula(part.text.substr(1), part.latex.substr(1))
                                               : collected + Formula::same(" + ") + part);
            continue;
        }
        part += Formula::same(kUnits[unit]);
        collected = collected.text.empty() ? part : collected + Formula::same(" + ") + part;
    }
    if (collected.text.empty()) collected = Formula::same("0");
    steps.push_back(make_step(prose("Use ") +
                                  inline_math("i² = j² = k² = −1, ij = −ji = k, jk = −kj = i, ki = −ik = j",
                                              "i^2 = j^2 = k^2 = -1,\\ ij = -ji = k,\\ jk = -kj = i,\\ ki = -ik = j") +
                                  prose(" and collect"),
                              {line(lhs, collected), cont(show(pq))}, pq.to_value()));
    return pq;
}

Quaternion quick_product(const Formula& title, const Formula& lhs, const Quaternion& p, const Quaternion& q,
                         std::vector<Step>& steps, const Formula& note) {
    const Quaternion pq = p * q;
    steps.push_back(make_step(title, {line(lhs, paren(show(p)) + paren(show(q))), cont(show(pq))}, pq.to_value(), note));
    return pq;
}

/// Normalise the axis and build q = cos(θ/2) + sin(θ/2) n̂: the two steps, and q.
Quaternion build_rotation(const Vec3& axis, const ex& angle, std::vector<Step>& steps, const std::string& qname,
                          const std::string& suffix) {
    const ex len = length(axis);
    const Vec3 n = normalise(axis);
    const std::vector<ex> squares = squares_of({axis[0], axis[1], axis[2]});
    // " 1" names rotation 1: n₁ and q₁, subscripts in LaTeX
    const std::string index = suffix.empty() ? "" : suffix.substr(suffix.find_first_not_of(' '));
    const Formula n_name = index.empty() ? sym("n", "\\hat{n}") : sym("n" + index, "\\hat{n}_{" + index + "}");
    const Formula q_name = index.empty() || qname.size() <= index.size() ? sym(qname)
                                                                        : sym(qname, qname.substr(0, qname.size() - index.size()) + "_{" + index + "}");
    const std::string axis_name = index.empty() ? "the axis" : "axis " + index;
    if (canonical(len - 1).is_zero()) {
        steps.push_back(make_step((index.empty() ? "The axis" : "Axis " + index) + " is already a unit vector",
                                  {line(n_name, show_point(n))}, point_value(n)));
    } else {
        steps.push_back(make_step("Normalise " + axis_name,
                                  {line(sym("|v|"), sqrt_of(raw_sum(squares))),
                                   cont(show(len)),
                                   line(n_name, sym("v/|v|", "\\frac{\\vec{v}}{|\\vec{v}|}")),
                                   cont(show_point(n))},
                                  point_value(n)));
    }
    const ex half = canonical(angle / 2);
    const ex c = exact_cos(half), s = exact_sin(half);
    const Quaternion q = rotation_quaternion(axis, angle);
    const Formula nvec = show(Quaternion::pure(n[0], n[1], n[2]));
    std::vector<MathLine> lines{line(sym("theta/2", "\\tfrac{\\theta}{2}"), show(half)),
                                line(q_name, sym("cos(theta/2) + sin(theta/2)(l i + m j + n k)",
                                                 "\\cos\\tfrac{\\theta}{2} + \\sin\\tfrac{\\theta}{2}\\,(l i + m j + n k)"))};
    // the values put in, leaving out a zero cosine ("0 + …") or a zero sine ("… + 0(k)")
    // a negative sine is subtracted: √2/2 − (√2/2)(…), never "+ −√2/2(…)"
    const bool s_negative = approx(s) < 0;
    const ex s_size = s_negative ? canonical(-s) : s;
    if (!c.is_zero() && !s.is_zero())
        lines.push_back(cont(show(c) + sym(s_negative ? " - " : " + ") +
                             (s_size.is_equal(1) ? Formula() : show(s_size) + sym(" ", "\\,")) + paren(nvec)));
    lines.push_back(cont(show(q)));
    const std::string subscript = index == "1" ? "\u2081" : index == "2" ? "\u2082" : index;
    steps.push_back(make_step(prose("Build ") + inline_math(index.empty() ? qname : "q" + subscript, q_name.latex) +
                                  prose(" from the half angle"),
                              lines, q.to_value(), prose("A rotation through ") + inline_math("θ", "\\theta") + prose(" uses ") +
                                  inline_math("cos(θ/2)", "\\cos\\tfrac{\\theta}{2}") + prose(" and ") +
                                  inline_math("sin(θ/2)", "\\sin\\tfrac{\\theta}{2}") + prose(": half the angle, with ") +
                                  inline_math("n̂ = (l, m, n)", "\\hat{n} = (l, m, n)") + prose(" the unit axis.")));
    return q;
}

}  // namespace hamilton
