#include "generator/fairness.h"

#include "families/draw_rules.h"

#include <algorithm>
#include <set>

namespace hamilton {

Window balance_window(long typical) {
    const long lo = std::max(1L, (typical + 1) / 2);
    return {lo, 3 * lo + 12};
}

long answer_length(const Solution& s) {
    long n = 0;
    for (const PartAnswer& a : s.answers) n += static_cast<long>(characters_of(a));
    return n;
}

long answer_denominator(const Solution& s) {
    long d = 1;
    for (const PartAnswer& a : s.answers) d = std::max(d, largest_denominator(a));
    return d;
}

namespace {

/// The windows' lowest ends worth trying for sizes `v`: each size at the bottom, the middle
/// and the top of a window.
std::vector<long> window_starts(const std::vector<long>& v) {
    std::set<long> out;
    for (long x : v) {
        out.insert(balance_window(2 * x).lo);            // x at the bottom
        out.insert(balance_window(x).lo);                // x in the middle
        out.insert(std::max(1L, (x - 12 + 2) / 3));      // x at (or just below) the top
    }
    return {out.begin(), out.end()};
}

Window window_from(long lo) { return {lo, 3 * lo + 12}; }

std::string range_text(const Window& w) { return std::to_string(w.lo) + " to " + std::to_string(w.hi); }

}  // namespace

std::optional<std::string> Fairness::broken(const Solution& s) const {
    if (length) {
        const long n = answer_length(s);
        if (!length->holds(n))
            return "the answers are " + std::to_string(n) + " characters together, outside the " + range_text(*length) +
                   " of this exercise's fair variants";
    }
    if (denominator) {
        const long d = answer_denominator(s);
        if (!denominator->holds(d))
            return "the answers have the denominator " + std::to_string(d) + ", outside the " + range_text(*denominator) +
                   " of this exercise's fair variants";
    }
    return std::nullopt;
}

std::string Fairness::describe() const {
    std::string out;
    if (length) out = "answers of " + range_text(*length) + " characters";
    if (denominator) out += (out.empty() ? "" : ", ") + std::string("denominators of ") + range_text(*denominator);
    return out;
}

Fairness fairness_from(const std::vector<Solution>& reference, Params shared) {
    Fairness f;
    f.shared = std::move(shared);
    if (reference.empty()) return f;
    std::vector<long> lengths, denominators;
    for (const Solution& s : reference) {
        lengths.push_back(answer_length(s));
        denominators.push_back(answer_denominator(s));
    }
    // the pair of windows that holds the most reference draws: the exercise's most usual work,
    // so most draws are fair ones; on a tie the longer answers (no trivial variant wins)
    std::size_t best = 0;
    for (long len_lo : window_starts(lengths))
        for (long den_lo : window_starts(denominators)) {
            const Window len = window_from(len_lo), den = window_from(den_lo);
            std::size_t held = 0;
            for (std::size_t k = 0; k < reference.size(); ++k) held += len.holds(lengths[k]) && den.holds(denominators[k]);
            if (held >= best) {
                best = held;
                f.length = len;
                f.denominator = den;
            }
        }
    return f;
}

}  // namespace hamilton
