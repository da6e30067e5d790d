// Solution helpers: answer lookup, prose and inline math.
#include "families/solution.h"

#include "common/error.h"
#include "families/param_set.h"

#include <algorithm>
#include <stdexcept>

namespace hamilton {

const Value& Solution::answer(const std::string& part) const { return part_answer(part).value; }

const PartAnswer& Solution::part_answer(const std::string& part) const {
    for (const auto& a : answers)
        if (a.part == part) return a;
    throw LookupError("Solution::answer(): no part \"" + part + "\" in " + family);
}

Formula show_answer(const PartAnswer& a) {
    if (a.degrees && a.value.kind == Kind::scalar) return degrees_formula(a.value.components.at(0));
    return show(a.value);
}

std::string display_latex(const Step& step) {
    std::string out;
    for (std::size_t i = 0; i < step.lines.size(); ++i) {
        const MathLine& l = step.lines[i];
        if (i) out += " \\\\ ";
        out += l.lhs.latex + " &" + l.relation + " " + l.rhs.latex;
    }
    return out;
}

std::vector<std::string> display_text(const Step& step) {
    std::size_t width = 0;
    for (const MathLine& l : step.lines) width = std::max(width, l.lhs.text.size());
    std::vector<std::string> out;
    for (const MathLine& l : step.lines)
        out.push_back(l.lhs.text + std::string(width - l.lhs.text.size(), ' ') + " " +
                      (l.relation == "\\ne" ? std::string("!=") : l.relation) + " " + l.rhs.text);
    return out;
}

Formula prose(const std::string& s) { return {s, latex_escape(s)}; }

Formula inline_math(const Formula& f) { return {f.text, "\\(" + f.latex + "\\)"}; }

Formula inline_math(const std::string& text, const std::string& latex) { return inline_math(Formula(text, latex)); }

}  // namespace hamilton
