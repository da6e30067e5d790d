// Solution helpers: answer lookup, prose and inline math.
#include "families/solution.h"

#include <stdexcept>

namespace hamilton {

const Value& Solution::answer(const std::string& part) const {
    for (const auto& a : answers)
        if (a.part == part) return a.value;
    throw std::out_of_range("Solution::answer(): no part \"" + part + "\" in " + family);
}

Formula prose(const std::string& s) { return {s, latex_escape(s)}; }

Formula inline_math(const Formula& f) { return {f.text, "\\(" + f.latex + "\\)"}; }

Formula inline_math(const std::string& text, const std::string& latex) { return inline_math(Formula(text, latex)); }

}  // namespace hamilton
