// Term-by-term quaternion products, written the way a lecturer expands them.
#include "families/quaternion_steps.h"

#include "algebra/exact.h"
#include "families/family_kit.h"

#include <ginac/ginac.h>

namespace hamilton {

using GiNaC::ex;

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
                          const std::string& title) {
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
    steps.push_back(make_step("Use i² = j² = k² = −1, ij = −ji = k, jk = −kj = i, ki = −ik = j and collect",
                              {line(lhs, collected), cont(show(pq))}, pq.to_value()));
    return pq;
}

Quaternion quick_product(const std::string& title, const Formula& lhs, const Quaternion& p, const Quaternion& q,
                         std::vector<Step>& steps) {
    const Quaternion pq = p * q;
    steps.push_back(make_step(title, {line(lhs, paren(show(p)) + paren(show(q))), cont(show(pq))}, pq.to_value()));
    return pq;
}

}  // namespace hamilton
