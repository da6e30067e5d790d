// Plain-text and JSON printers of a worked solution.
#include "generator/printers.h"

#include "key/sheet_key.h"

#include <nlohmann/json.hpp>

#include <sstream>

namespace hamilton {

nlohmann::ordered_json render_json(const Solution& s) {
    nlohmann::ordered_json j;
    j["family"] = s.family;
    nlohmann::ordered_json params = nlohmann::ordered_json::object();
    for (const auto& [name, text] : s.params) params[name] = text;
    j["params"] = params;
    j["statement"] = s.statement.text;
    add_answers_json(s, j);
    nlohmann::ordered_json steps = nlohmann::ordered_json::array();
    for (const Step& step : s.steps) {
        nlohmann::ordered_json st;
        st["title"] = step.title.text;
        if (!step.note.text.empty()) st["note"] = step.note.text;
        st["latex"] = display_latex(step);
        if (step.result) st["result"] = value_json(*step.result);
        steps.push_back(st);
    }
    j["steps"] = steps;
    return j;
}

std::string render_text(const Solution& s) {
    std::ostringstream out;
    out << s.family << ":";
    for (std::size_t i = 0; i < s.params.size(); ++i)
        out << (i ? ", " : " ") << s.params[i].first << " = " << s.params[i].second;
    out << "\n" << s.statement.text << "\n";
    int n = 0;
    for (const Step& step : s.steps) {
        out << "\n" << ++n << ". " << step.title.text << "\n";
        if (!step.note.text.empty()) out << "   " << step.note.text << "\n";
        for (const std::string& l : display_text(step)) out << "   " << l << "\n";
    }
    out << "\n";
    for (const auto& a : s.answers)
        out << "Answer" << (a.part.empty() ? "" : " " + a.part) << ": " << show_answer(a).text << "\n";
    return out.str();
}

}  // namespace hamilton
