// Moodle XML export: Cloze questions with NUMERICAL sub-answers, built with pugixml (docs/MOODLE.md).
#include "generator/moodle.h"

#include "algebra/angle.h"
#include "algebra/exact_zero.h"
#include "common/error.h"
#include "common/number_format.h"
#include "common/text.h"
#include "families/family.h"
#include "generator/latex_printer.h"

#include <ginac/ginac.h>
#include <pugixml.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace hamilton {

namespace fs = std::filesystem;

namespace {

/// TeX for inside \( … \) in HTML: only the HTML specials need escaping (MathJax reads
/// the decoded text); a line break would split nothing, but keep it on one line.
std::string tex_html(const std::string& tex) {
    std::string t = markup_escape(tex);
    std::replace(t.begin(), t.end(), '\n', ' ');
    return t;
}

/// HTML without the blanks around it, line ends included.
std::string trim(const std::string& s) { return hamilton::trim(s, " \t\n"); }

/// At s[i] == '{': the group's content, i left after the matching '}'.
std::string brace_group(const std::string& s, std::size_t& i) {
    int depth = 0;
    const std::size_t open = i;
    for (; i < s.size(); ++i) {
        if (s[i] == '\\') { ++i; continue; }
        if (s[i] == '{') ++depth;
        else if (s[i] == '}' && --depth == 0) break;
    }
    const std::string inner = s.substr(open + 1, (i < s.size() ? i : s.size()) - open - 1);
    if (i < s.size()) ++i;
    return inner;
}

/// LaTeX text mode as latex_escape() and the families write it (escaped prose, \( … \)
/// math, \ensuremath{…}) turned into HTML with TeX math.
std::string text_latex_html(const std::string& s) {
    std::string out;
    std::size_t i = 0;
    while (i < s.size()) {
        const char c = s[i];
        if (c == '\\' && i + 1 < s.size()) {
            const char n = s[i + 1];
            if (n == '(') {  // inline math up to "\)"
                const std::size_t end = s.find("\\)", i + 2);
                const std::size_t stop = end == std::string::npos ? s.size() : end;
                out += "\\(" + tex_html(s.substr(i + 2, stop - i - 2)) + "\\)";
                i = end == std::string::npos ? s.size() : end + 2;
                continue;
            }
            if (std::strchr("{}$&#_%", n)) {
                out += markup_escape(std::string(1, n));
                i += 2;
                continue;
            }
            if ((n == '^' || n == '~') && s.compare(i + 2, 2, "{}") == 0) {
                out += n;
                i += 4;
                continue;
            }
            if (std::isalpha(static_cast<unsigned char>(n))) {
                std::size_t j = i + 1;
                while (j < s.size() && std::isalpha(static_cast<unsigned char>(s[j]))) ++j;
                const std::string name = s.substr(i + 1, j - i - 1);
                i = j;
                const bool group = i < s.size() && s[i] == '{';
                const std::string arg = group ? brace_group(s, i) : std::string();
                if (name == "ensuremath") out += "\\(" + tex_html(arg) + "\\)";
                else if (name == "textbackslash") out += "&#92;";
                else if (name == "textbf") out += "<strong>" + text_latex_html(arg) + "</strong>";
                else if (name == "emph" || name == "textit") out += "<em>" + text_latex_html(arg) + "</em>";
                else if (name == "textsuperscript") out += "<sup>" + text_latex_html(arg) + "</sup>";
                else if (name == "textsubscript") out += "<sub>" + text_latex_html(arg) + "</sub>";
                else if (name == "dots" || name == "ldots") out += "\u2026";
                else if (group) out += text_latex_html(arg);  // other commands: their text
                continue;
            }
            out += "&#92;";
            ++i;
            continue;
        }
        if (s.compare(i, 3, "---") == 0) { out += "\u2014"; i += 3; continue; }
        if (s.compare(i, 2, "--") == 0) { out += "\u2013"; i += 2; continue; }
        if (c == '~') { out += "&nbsp;"; ++i; continue; }
        // plain text up to the next character read specially, escaped whole (a code point's
        // bytes stay together)
        const std::size_t next = std::min(s.find_first_of("\\-~", i + 1), s.size());
        out += markup_escape(std::string_view(s).substr(i, next - i));
        i = next;
    }
    return out;
}

/// The component names of a kind, as shown in the feedback's list of decimals.
std::vector<std::string> component_labels(Kind k) {
    switch (k) {
        case Kind::scalar: return {"value"};
        case Kind::complex: return {"re", "im"};
        case Kind::polar: return {"r", "theta"};
        case Kind::quaternion: return {"w", "x", "y", "z"};
        case Kind::point: return {"x", "y", "z"};
        case Kind::matrix: return {"m11", "m12", "m13", "m21", "m22", "m23", "m31", "m32", "m33"};
    }
    return {};
}

std::string label_tex(const std::string& label) {
    if (label == "theta") return "\\theta";
    if (label == "re") return "\\operatorname{Re}";
    if (label == "im") return "\\operatorname{Im}";
    if (label.size() == 3 && label[0] == 'm') return std::string("m_{") + label.substr(1) + "}";
    return label;
}

std::string param_of(const Exercise& e, const std::string& name) {
    for (const auto& [k, v] : e.params)
        if (k == name) return v;
    for (const auto& [k, v] : e.solution.params)
        if (k == name) return v;
    return "";
}

/// How many decimal places a student needs so that rounding stays strictly inside the
/// tolerance: 3 for the default tolerance (never below 0.001), else from the spec's.
int decimal_places_for(const GradingOptions& g) {
    if (!(g.mode == GradingMode::numeric && g.tolerance && *g.tolerance > 0)) return 3;
    const int d = static_cast<int>(std::floor(-std::log10(2 * *g.tolerance) + 1e-9)) + 1;
    return std::clamp(d, 0, 12);
}

/// The Cloze fields of one answer laid out in the answer's own notation.
std::string answer_fields_html(const Value& v, const std::vector<MoodleField>& fields, std::size_t& next,
                               const std::string& argument) {
    auto field = [&] {
        const MoodleField& f = fields.at(next++);
        return cloze_numerical(f.value, f.tolerance);
    };
    std::string out;
    switch (v.kind) {
        case Kind::scalar: out = field(); break;
        case Kind::complex: {
            const std::string re = field();
            out = re + " \\(+\\) " + field() + "\\(\\,i\\)";
            break;
        }
        case Kind::polar: {
            const std::string r = field();
            const ArgRange range = [&] {
                try {
                    return arg_range_from_text(argument.empty() ? "[0,2pi)" : argument);
                } catch (const std::exception&) {
                    return ArgRange::zero_to_two_pi;
                }
            }();
            const std::string range_tex = range == ArgRange::minus_pi_to_pi ? "(-\\pi, \\pi]" : "[0, 2\\pi)";
            out = "\\(r =\\) " + r + ", \\(\\theta =\\) " + field() + " (radians, \\(\\theta \\in " + range_tex + "\\))";
            break;
        }
        case Kind::quaternion: {
            const std::string w = field();
            const std::string x = field();
            const std::string y = field();
            out = w + " \\(+\\) " + x + "\\(\\,i\\) \\(+\\) " + y + "\\(\\,j\\) \\(+\\) " + field() + "\\(\\,k\\)";
            break;
        }
        case Kind::point: {
            const std::string x = field();
            const std::string y = field();
            out = "( " + x + ", " + y + ", " + field() + " )";
            break;
        }
        case Kind::matrix: {
            out = "<table class=\"hamilton-matrix\" style=\"display:inline-table;vertical-align:middle;"
                  "border-left:1px solid;border-right:1px solid;padding:0 4px\">";
            for (int r = 0; r < 3; ++r) {
                out += "<tr>";
                for (int c = 0; c < 3; ++c) out += "<td style=\"padding:2px 4px\">" + field() + "</td>";
                out += "</tr>";
            }
            out += "</table>";
            break;
        }
    }
    return out;
}

std::string fit_name(std::string s) {
    // Moodle's question and category names hold 255 characters
    if (s.size() > 250) {
        s.resize(250);
        while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xc0) == 0x80) s.pop_back();
        if (!s.empty() && static_cast<unsigned char>(s.back()) >= 0xc0) s.pop_back();
    }
    return s;
}

/// One name of a category path, escaped as Moodle's assemble_category_path() does.
std::string category_name(const std::string& name) {
    std::string out;
    for (const char c : name) {
        if (c == '/') out += "//";
        else if (c == '\n' || c == '\r' || c == '\t') out += ' ';
        else out += c;
    }
    if (!out.empty() && out.front() == '/') out = " " + out;
    if (!out.empty() && out.back() == '/') out += " ";
    return out;
}

void add_text(pugi::xml_node parent, const char* element, const std::string& text) {
    parent.append_child(element).append_child("text").text().set(text.c_str());
}

void add_html(pugi::xml_node parent, const char* element, const std::string& html) {
    pugi::xml_node n = parent.append_child(element);
    n.append_attribute("format") = "html";
    n.append_child("text").append_child(pugi::node_cdata).set_value(html.c_str());
}

}  // namespace

double moodle_default_tolerance(double value) { return 0.001 * std::max(1.0, std::fabs(value)); }

std::string moodle_decimal(double x, int significant) {
    if (!std::isfinite(x)) throw InternalError("moodle_decimal(): cannot write a value that is not a finite number");
    if (x == 0) return "0";
    significant = std::clamp(significant, 1, 17);
    const int exponent = static_cast<int>(std::floor(std::log10(std::fabs(x))));
    if (exponent >= significant) {
        // beyond the significant digits: zeros, not the double's noise
        const int zeros = exponent - significant + 1;
        return format_decimal(std::round(x / std::pow(10.0, zeros)), 0) + std::string(static_cast<std::size_t>(zeros), '0');
    }
    return format_decimal(x, significant - 1 - exponent);
}

std::string cloze_numerical(double value, double tolerance) {
    return "{1:NUMERICAL:=" + moodle_decimal(value) + ":" + moodle_decimal(tolerance) + "}";
}

namespace {

/// Whether the exercise also accepts −q for this part (a rotation's quaternion): then a
/// number field per component can hold only one of the two, the one the question states.
bool sign_is_free(const Sheet& sheet, const Exercise& e, const PartAnswer& a) {
    if (a.value.kind != Kind::quaternion) return false;
    try {
        for (const Accepted& alt : sheet.spec_of(e).family->also_accepted(e.params, a.part)) {
            bool negated = alt.value.components.size() == a.value.components.size();
            for (std::size_t k = 0; negated && k < a.value.components.size(); ++k)
                negated = is_zero_exactly(alt.value.components[k] + a.value.components[k]) == Truth::yes;
            if (negated) return true;
        }
    } catch (const std::exception&) {
        return false;  // no alternatives known: the key's sign, as before
    }
    return false;
}

/// q or −q, whichever the Moodle question states: w > 0, or w = 0 and the first nonzero of
/// x, y, z positive (kSignConvention).
std::vector<GiNaC::ex> with_stated_sign(const std::vector<GiNaC::ex>& q) {
    for (const GiNaC::ex& c : q) {
        if (is_zero_exactly(c) == Truth::yes) continue;
        if (approx(c) > 0) return q;
        std::vector<GiNaC::ex> out;
        for (const GiNaC::ex& d : q) out.push_back(-d);
        return out;
    }
    return q;
}

const char* const kSignConvention =
    "q and \u2212q are the same rotation: enter the one with w &gt; 0 (when w = 0, the one whose first nonzero "
    "component of x, y, z is positive).";

/// Whether any of the fields is a quaternion entered under kSignConvention.
bool states_sign(const std::vector<MoodleField>& fields) {
    return std::any_of(fields.begin(), fields.end(), [](const MoodleField& f) { return f.stated_sign; });
}

}  // namespace

std::vector<MoodleField> moodle_fields(const Sheet& sheet, const Exercise& e) {
    const GradingOptions& g = sheet.spec_of(e).grading;
    std::vector<MoodleField> out;
    for (const PartAnswer& a : e.solution.answers) {
        // a number field holds one value: a part that a rule makes right in many ways is left out
        if (!a.rule.empty()) continue;
        const std::vector<std::string> labels = component_labels(a.value.kind);
        const bool stated_sign = sign_is_free(sheet, e, a);
        const std::vector<GiNaC::ex> components = stated_sign ? with_stated_sign(a.value.components) : a.value.components;
        for (std::size_t k = 0; k < components.size(); ++k) {
            MoodleField f;
            f.part = a.part;
            f.component = k;
            f.label = k < labels.size() ? labels[k] : std::to_string(k + 1);
            f.stated_sign = stated_sign;
            // an angle asked in degrees is typed in degrees in Moodle too
            const GiNaC::ex c = a.degrees ? components[k] * 180 / GiNaC::Pi : components[k];
            f.value = approx(c);
            // a component that is 0 but not written so (sums of cosines that cancel) is 0, not
            // the double's leftover 1.08e-19
            if (std::fabs(f.value) < 1e-9 && is_zero_exactly(c) == Truth::yes) f.value = 0;
            if (!std::isfinite(f.value))
                throw Error(sheet.spec_of(e).id + ": a component of the answer has no finite value", Error::Status::failure);
            // numeric: its absolute tolerance; auto and exact: the decimal rule's bound for a
            // decimal typed to the places the question asks for
            f.tolerance = g.mode != GradingMode::numeric ? half_unit_of_places(decimal_places_for(g))
                          : g.tolerance                 ? *g.tolerance
                                                        : moodle_default_tolerance(f.value);
            out.push_back(f);
        }
    }
    return out;
}

std::string moodle_category(const Sheet& sheet, const ExerciseSpec& ex) {
    return "$course$/" + category_name(sheet.spec.title) + "/" + category_name(ex.id);
}

std::string moodle_question_name(const Sheet& sheet, const Exercise& e, int variant) {
    const ExerciseSpec& ex = sheet.spec_of(e);
    return fit_name(ex.id + " (" + std::string(ex.family->name()) + "), variant " + std::to_string(variant));
}

std::string formula_html(const Formula& f) {
    if (f.latex == latex_escape(f.text)) return markup_escape(f.text);  // plain prose: keep its Unicode
    return text_latex_html(f.latex);
}

std::string moodle_question_html(const Sheet& sheet, const Exercise& e) {
    const std::vector<MoodleField> fields = moodle_fields(sheet, e);
    const std::string argument = param_of(e, "argument");
    std::string out = "<p>" + trim(formula_html(e.solution.statement)) + "</p>\n";
    std::size_t next = 0;
    if (!e.solution.has_parts()) {
        const Value& v = e.solution.answers.at(0).value;
        const std::string& rule = e.solution.answers.at(0).rule;
        // a table may not stand inside <p>
        if (!rule.empty())
            out += "<p>" + markup_escape(rule) + ": not marked here</p>\n";
        else if (v.kind == Kind::matrix)
            out += "<div>\\(R =\\) " + answer_fields_html(v, fields, next, argument) + "</div>\n";
        else
            out += "<p>" + answer_fields_html(v, fields, next, argument) + "</p>\n";
    } else {
        static const char* letters = "abcdefghijklmnopqrstuvwxyz";
        for (std::size_t k = 0; k < e.solution.answers.size(); ++k) {
            const PartAnswer& a = e.solution.answers[k];
            const char* tag = a.value.kind == Kind::matrix ? "div" : "p";
            out += std::string("<") + tag + ">";
            if (k < 26) out += std::string("(") + letters[k] + ") ";
            out += "\\(" + tex_html(part_symbol_latex(a)) + " =\\) ";
            if (!a.rule.empty()) out += markup_escape(a.rule) + ": not marked here</" + tag + ">\n";
            else out += answer_fields_html(a.value, fields, next, argument) + "</" + tag + ">\n";
        }
    }
    const int places = decimal_places_for(sheet.spec_of(e).grading);
    out += "<p><small>Enter each number as a decimal";
    if (places > 0) out += ", to at least " + std::to_string(places) + (places == 1 ? " decimal place" : " decimal places");
    out += " (a negative number with its minus sign).</small></p>\n";
    if (states_sign(fields)) out += std::string("<p><small>") + kSignConvention + "</small></p>\n";
    return out;
}

std::string moodle_feedback_html(const Sheet& sheet, const Exercise& e) {
    const Solution& s = e.solution;
    const LatexLayout layout{60};
    std::string out;
    for (const Step& step : s.steps) {
        out += "<p>";
        if (!step.title.text.empty()) {
            std::string title = trim(formula_html(step.title));
            if (std::strchr(".:?!", title.back()) == nullptr) title += ".";
            out += "<strong>" + title + "</strong>";
        }
        const std::string note = trim(formula_html(step.note));
        if (!note.empty()) out += (step.title.text.empty() ? "" : " ") + note;
        out += "</p>\n";
        if (step.lines.empty()) continue;
        double lhs_units = 0;
        for (const MathLine& l : step.lines) lhs_units = std::max(lhs_units, latex_width(l.lhs.latex));
        std::vector<std::string> rows;
        for (const MathLine& l : step.lines)
            for (std::string& r : align_rows(l, lhs_units, layout)) rows.push_back(std::move(r));
        out += "<p>\\[\\begin{aligned}";
        for (std::size_t r = 0; r < rows.size(); ++r) out += tex_html(rows[r]) + (r + 1 < rows.size() ? " \\\\ " : "");
        out += "\\end{aligned}\\]</p>\n";
    }
    if (!s.has_parts()) {
        out += "<p><strong>Answer:</strong> \\(" + tex_html(trim(show_answer(s.answers.at(0)).latex)) + "\\)</p>\n";
    } else {
        out += "<p><strong>Answers:</strong></p>\n<ul>\n";
        for (const PartAnswer& a : s.answers)
            out += "<li>\\(" + tex_html(part_symbol_latex(a)) + " = " + tex_html(trim(show_answer(a).latex)) +
                   "\\)</li>\n";
        out += "</ul>\n";
    }
    const std::vector<MoodleField> fields = moodle_fields(sheet, e);
    out += "<p><small>Marked against the decimals ";
    for (std::size_t k = 0; k < fields.size(); ++k) {
        const MoodleField& f = fields[k];
        if (k > 0) out += ", ";
        std::string name = label_tex(f.label);
        if (!f.part.empty()) name = part_symbol_latex(e.solution, f.part) + "\\colon " + name;
        out += "\\(" + tex_html(name) + "\\) " + moodle_decimal(f.value);
    }
    const bool same_tol = std::all_of(fields.begin(), fields.end(),
                                      [&](const MoodleField& f) { return f.tolerance == fields.front().tolerance; });
    if (same_tol && !fields.empty())
        out += ", each within \\(\\pm\\) " + moodle_decimal(fields.front().tolerance);
    else
        out += ", each within \\(\\pm 0.001 \\cdot \\max(1, |\\text{value}|)\\)";
    out += ".";
    if (states_sign(fields)) out += std::string(" ") + kSignConvention;
    out += "</small></p>\n";
    return out;
}

std::string moodle_quiz_xml(const Sheet& sheet) {
    pugi::xml_document doc;
    pugi::xml_node decl = doc.append_child(pugi::node_declaration);
    decl.append_attribute("version") = "1.0";
    decl.append_attribute("encoding") = "UTF-8";
    doc.append_child(pugi::node_comment)
        .set_value((" hamilton export moodle: " + std::to_string(sheet.spec.exercises.size()) + " exercises x " +
                    std::to_string(sheet.variants.size()) + " variants, seed " + std::to_string(sheet.spec.seed) +
                    "; the exact answers are in key.json from `hamilton generate` with the same spec and seed ")
                       .c_str());
    pugi::xml_node quiz = doc.append_child("quiz");

    for (std::size_t x = 0; x < sheet.spec.exercises.size(); ++x) {
        const ExerciseSpec& ex = sheet.spec.exercises[x];
        pugi::xml_node cat = quiz.append_child("question");
        cat.append_attribute("type") = "category";
        add_text(cat, "category", moodle_category(sheet, ex));
        add_html(cat, "info",
                 "<p>" + markup_escape(sheet.spec.title) + ": exercise " + markup_escape(ex.id) + " (" +
                     markup_escape(std::string(ex.family->name())) + "), " + std::to_string(sheet.variants.size()) +
                     (sheet.variants.size() == 1 ? " variant" : " variants") +
                     ". Draw one question at random from this category.</p>");

        for (const Variant& v : sheet.variants) {
            const auto it = std::find_if(v.exercises.begin(), v.exercises.end(),
                                         [&](const Exercise& e) { return e.spec_index == x; });
            if (it == v.exercises.end()) continue;
            const Exercise& e = *it;
            pugi::xml_node q = quiz.append_child("question");
            q.append_attribute("type") = "cloze";
            add_text(q, "name", moodle_question_name(sheet, e, v.number));
            add_html(q, "questiontext", moodle_question_html(sheet, e));
            add_html(q, "generalfeedback", moodle_feedback_html(sheet, e));
            q.append_child("penalty").text().set("0.3333333");
            q.append_child("hidden").text().set("0");
        }
    }
    std::ostringstream os;
    doc.save(os, "  ", pugi::format_indent, pugi::encoding_utf8);
    return os.str();
}

}  // namespace hamilton
