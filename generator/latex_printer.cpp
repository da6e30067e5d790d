// LaTeX rendering of a worked solution, with long display lines broken across align rows.
#include "generator/latex_printer.h"

#include "common/text.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <map>
#include <set>

namespace hamilton {

namespace {

enum class TokKind { atom, binop, rel, left, right, space };

/// One unit of a maths line. A bracket is a left/right pair; `sized` marks \left…\right,
/// which may be closed with \right. and reopened with \left. on the next row.
struct Token {
    std::string text;
    double width = 0;
    TokKind kind = TokKind::atom;
    bool sized = false;
};

double matrix_width(const std::string& body);

/// How wide \frac is against its wider argument: 1 in display style (the steps), 0.7 in
/// text style (inline maths, where its arguments are set in script size).
thread_local double frac_scale = 1.0;

/// A tokenizer for the LaTeX math the house-style printers produce; estimates widths
/// in digit units (0.5em). Unknown commands count as one letter: a rough guide is enough.
class MathLexer {
public:
    explicit MathLexer(const std::string& s) : s_(s) {}

    std::vector<Token> tokens() {
        std::vector<Token> out;
        while (i_ < s_.size()) {
            const char c = s_[i_];
            if (std::isspace(static_cast<unsigned char>(c))) { ++i_; continue; }
            if ((c == '^' || c == '_') && !out.empty()) {
                const std::size_t start = i_++;
                const double w = argument_width();
                out.back().text += s_.substr(start, i_ - start);
                out.back().width += 0.7 * w;
                continue;
            }
            out.push_back(next());
        }
        return out;
    }

private:
    const std::string& s_;
    std::size_t i_ = 0;

    /// Skips one argument ({group} or a single token) and returns its width.
    double argument_width() {
        while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
        if (i_ >= s_.size()) return 0;
        if (s_[i_] == '{') return group_width();
        if (s_[i_] == '\\') {
            Token t = next();
            return t.width;
        }
        ++i_;
        return 1;
    }

    /// At '{': the width of the group's content; leaves i_ after the matching '}'.
    double group_width() {
        const std::size_t open = i_;
        int depth = 0;
        std::size_t j = i_;
        for (; j < s_.size(); ++j) {
            if (s_[j] == '\\') { ++j; continue; }
            if (s_[j] == '{') ++depth;
            else if (s_[j] == '}' && --depth == 0) break;
        }
        const std::string inner = s_.substr(open + 1, j > open ? j - open - 1 : 0);
        i_ = std::min(j + 1, s_.size());
        return latex_width(inner);
    }

    /// After "\\begin": skips the environment up to its matching \\end{…} and returns its
    /// width, so that a matrix is one unit of the line, never split.
    double environment_width() {
        while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
        const std::size_t name_open = i_;
        argument_width();
        const std::string env = s_.substr(name_open, i_ - name_open);  // "{pmatrix}"
        const std::size_t body = i_;
        int depth = 1;
        std::size_t j = body;
        std::size_t body_end = s_.size();
        while (j < s_.size()) {
            if (s_.compare(j, 6, "\\begin") == 0) {
                ++depth;
                j += 6;
            } else if (s_.compare(j, 4, "\\end") == 0) {
                if (--depth == 0) {
                    body_end = j;
                    j += 4 + env.size();
                    break;
                }
                j += 4;
            } else {
                j += s_[j] == '\\' ? 2 : 1;
            }
        }
        i_ = std::min(j, s_.size());
        return matrix_width(s_.substr(body, body_end - body));
    }

    std::string command_name() {  // at '\\'
        std::size_t j = i_ + 1;
        if (j < s_.size() && !std::isalpha(static_cast<unsigned char>(s_[j]))) return s_.substr(i_ + 1, 1);
        while (j < s_.size() && std::isalpha(static_cast<unsigned char>(s_[j]))) ++j;
        return s_.substr(i_ + 1, j - i_ - 1);
    }

    Token next() {
        const std::size_t start = i_;
        Token t = s_[i_] == '\\' ? command() : s_[i_] == '{' ? group() : symbol();
        t.text = s_.substr(start, i_ - start);
        return t;
    }

    /// A command that takes no argument: its kind and width (em-ish units); else nullptr.
    static const std::pair<TokKind, double>* plain_command(const std::string& name) {
        static const std::map<std::string, std::pair<TokKind, double>> widths = {
            {"cdot", {TokKind::binop, 1.9}}, {"times", {TokKind::binop, 1.9}},
            {"ne", {TokKind::rel, 2.6}}, {"neq", {TokKind::rel, 2.6}}, {"le", {TokKind::rel, 2.6}}, {"ge", {TokKind::rel, 2.6}},
            {"leq", {TokKind::rel, 2.6}}, {"geq", {TokKind::rel, 2.6}}, {"approx", {TokKind::rel, 2.6}},
            {"equiv", {TokKind::rel, 2.6}}, {"Leftrightarrow", {TokKind::rel, 2.6}}, {"Rightarrow", {TokKind::rel, 2.6}},
            {"mapsto", {TokKind::rel, 2.6}}, {"to", {TokKind::rel, 2.6}},
            {"quad", {TokKind::atom, 2}}, {"qquad", {TokKind::atom, 4}},
            {",", {TokKind::atom, 0.35}}, {":", {TokKind::atom, 0.35}}, {">", {TokKind::atom, 0.35}},
            {";", {TokKind::atom, 0.55}}, {"!", {TokKind::atom, -0.3}}, {" ", {TokKind::atom, 0.7}},
            {"cos", {TokKind::atom, 2.8}}, {"sin", {TokKind::atom, 2.8}}, {"tan", {TokKind::atom, 2.8}},
            {"cis", {TokKind::atom, 2.8}}, {"exp", {TokKind::atom, 2.8}}, {"arctan", {TokKind::atom, 5}}, {"atan", {TokKind::atom, 5}},
            {"ldots", {TokKind::atom, 2.6}}, {"cdots", {TokKind::atom, 2.6}}, {"dots", {TokKind::atom, 2.6}},
            {"{", {TokKind::atom, 1}}, {"}", {TokKind::atom, 1}}, {"|", {TokKind::atom, 1}},
        };
        const auto it = widths.find(name);
        return it == widths.end() ? nullptr : &it->second;
    }

    /// At '\\': a command, with the arguments whose width it takes.
    Token command() {
        static const std::set<std::string> sizers = {"left", "right", "bigl", "bigr", "Bigl", "Bigr", "big", "Big"};
        static const std::set<std::string> as_wide_as_argument = {
            "text", "mathrm", "textbf", "mathbf", "operatorname", "mathit", "textit", "bar",
            "overline", "overrightarrow", "vec", "hat", "tilde", "mathbb"};
        Token t;
        const std::string name = command_name();
        i_ += 1 + name.size();
        if (sizers.count(name)) {
            while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
            if (i_ < s_.size() && s_[i_] == '\\') i_ += 1 + command_name().size();
            else if (i_ < s_.size()) ++i_;
            t.kind = name == "left" ? TokKind::left : name == "right" ? TokKind::right : TokKind::atom;
            t.sized = true;
            t.width = 1.1;
        } else if (name == "frac" || name == "dfrac" || name == "tfrac") {
            const double a = argument_width();
            const double b = argument_width();
            t.width = std::max(a, b) * (name == "tfrac" ? 0.7 : name == "dfrac" ? 1.0 : frac_scale) + 0.4;
        } else if (name == "sqrt") {
            double idx = 0;
            if (i_ < s_.size() && s_[i_] == '[') {
                const std::size_t close = s_.find(']', i_);
                idx = 0.5;
                i_ = close == std::string::npos ? s_.size() : close + 1;
            }
            t.width = argument_width() + 1.8 + idx;
        } else if (as_wide_as_argument.count(name)) {
            t.width = argument_width();
        } else if (name == "displaystyle") {
            t.width = 0;
        } else if (name == "boxed") {
            t.width = argument_width() + 2;
        } else if (const auto* fixed = plain_command(name)) {
            t.kind = fixed->first;
            t.width = fixed->second;
        } else if (name == "begin") {
            t.width = environment_width();
        } else if (name == "end") {
            argument_width();
            t.width = 0;
        } else {
            t.width = 1.1;  // \pi, \theta, \alpha…
        }
        return t;
    }

    Token group() {
        Token t;
        t.width = group_width();
        return t;
    }

    /// A sign, a relation, an alignment mark, or one UTF-8 character.
    Token symbol() {
        Token t;
        const char c = s_[i_];
        if (c == '+' || c == '-') {
            ++i_;
            t.kind = TokKind::binop;
            t.width = 2.4;
        } else if (c == '=' || c == '<' || c == '>') {
            ++i_;
            t.kind = TokKind::rel;
            t.width = 2.7;
        } else if (c == '&') {
            ++i_;
            t.width = 0;
        } else {
            std::size_t len = 1;
            const unsigned char u = static_cast<unsigned char>(c);
            if (u >= 0xf0) len = 4;
            else if (u >= 0xe0) len = 3;
            else if (u >= 0xc0) len = 2;
            i_ += len;
            if (c == '(' || c == '[') t.kind = TokKind::left;
            if (c == ')' || c == ']') t.kind = TokKind::right;
            t.width = (c == '(' || c == ')' || c == '[' || c == ']') ? 0.8
                      : (c == ',' || c == '.' || c == ';' || c == '\'' || c == '|') ? 0.6
                      : 1.0;
            if (c == ',') t.width = 1.0;  // a comma in a tuple is followed by thin space
        }
        return t;
    }
};

/// The width of an array-like environment's body: its widest cell per column, side by side,
/// with the column gaps and the delimiters (rows split at "\\\\", cells at "&", outside braces).
double matrix_width(const std::string& body) {
    std::vector<double> columns;
    std::size_t column = 0;
    std::size_t cell_start = 0;
    int depth = 0;
    auto close_cell = [&](std::size_t end) {
        if (columns.size() <= column) columns.resize(column + 1, 0);
        columns[column] = std::max(columns[column], latex_width(body.substr(cell_start, end - cell_start)));
    };
    for (std::size_t j = 0; j < body.size(); ++j) {
        const char c = body[j];
        if (c == '{') ++depth;
        else if (c == '}') --depth;
        else if (depth == 0 && c == '&') {
            close_cell(j);
            ++column;
            cell_start = j + 1;
        } else if (c == '\\' && j + 1 < body.size()) {
            if (depth == 0 && body[j + 1] == '\\') {
                close_cell(j);
                column = 0;
                cell_start = j + 2;
            }
            ++j;
        }
    }
    close_cell(body.size());
    double w = 2;  // the delimiters
    for (double c : columns) w += c;
    return w + 2 * static_cast<double>(columns.size() - 1);
}

bool is_operand(const Token& t) { return t.kind == TokKind::atom || t.kind == TokKind::right; }

/// A row of tokens, closing the `open_out` sized brackets it leaves open with \right.
/// and reopening the `open_in` ones it continues with \left..
std::string row_text(const std::vector<Token>& toks, std::size_t from, std::size_t to, int open_in, int open_out) {
    std::string s;
    for (int d = 0; d < open_in; ++d) s += "\\left. ";
    for (std::size_t k = from; k < to; ++k) {
        if (k > from) {
            // a space keeps "\pi" from running into a following letter
            s += ' ';
        }
        s += toks[k].text;
    }
    for (int d = 0; d < open_out; ++d) s += " \\right.";
    return s;
}

/// Where a maths line may break, and how many brackets are open there. A line breaks
/// before a relation or a sum sign (not a leading sign), or between the two \left…\right
/// brackets of a product (…)(…), at the top level; inside a
/// \left…\right bracket only when that bracket alone is wider than a row; never inside
/// plain parentheses, a group, a fraction or a matrix (those are single tokens or
/// brackets that cannot be reopened).
struct BreakPoints {
    std::vector<bool> allowed;  // before token k
    std::vector<int> open;      // brackets open before token k
};

BreakPoints break_points(const std::vector<Token>& toks, double row_room) {
    const std::size_t n = toks.size();
    // the matching close of each opening bracket (n when unmatched)
    std::vector<std::size_t> close(n, n);
    std::vector<std::size_t> stack;
    for (std::size_t k = 0; k < n; ++k) {
        if (toks[k].kind == TokKind::left) stack.push_back(k);
        else if (toks[k].kind == TokKind::right && !stack.empty()) {
            close[stack.back()] = k;
            stack.pop_back();
        }
    }
    BreakPoints bp{std::vector<bool>(n, false), std::vector<int>(n, 0)};
    std::vector<bool> sealed;    // per bracket open at token k: may it not be broken inside?
    int sealed_around = 0;       // how many of them are sealed
    for (std::size_t k = 0; k < n; ++k) {
        if (toks[k].kind == TokKind::right && !sealed.empty()) {
            if (sealed.back()) --sealed_around;
            sealed.pop_back();
        }
        bp.open[k] = static_cast<int>(sealed.size());
        const bool sign = toks[k].kind == TokKind::binop || toks[k].kind == TokKind::rel;
        // a product of two brackets, (…)(…), may break between them like a sum
        const bool between_factors = k > 0 && toks[k].kind == TokKind::left && toks[k].sized &&
                                     toks[k - 1].kind == TokKind::right && toks[k - 1].sized;
        bp.allowed[k] = k > 0 && (sign ? is_operand(toks[k - 1]) : between_factors) && sealed_around == 0;
        if (toks[k].kind == TokKind::left) {
            double w = 0;
            for (std::size_t j = k; j < std::min(close[k] + 1, n); ++j) w += toks[j].width;
            const bool seal = !toks[k].sized || w <= row_room;
            sealed.push_back(seal);
            if (seal) ++sealed_around;
        }
    }
    return bp;
}

/// TeX without the blanks around it, line ends included.
std::string trim(const std::string& s) { return hamilton::trim(s, " \t\n"); }

/// A step with more align rows than this may not fit on a page, so it is not kept in
/// one block (rows of fractions are about 1cm; the text block is about 25cm).
constexpr std::size_t kMaxRowsKeptTogether = 18;

}  // namespace

double latex_width(const std::string& math) {
    double w = 0;
    for (const Token& t : MathLexer(math).tokens()) w += t.width;
    return w;
}

double widest_unbreakable_width(const std::string& math) {
    // inline maths breaks only after a relation or a sum sign at its top level, never
    // inside a bracket: every bracket sealed (an infinite row), the widest run between breaks
    // in text style unless the maths says \displaystyle first, as TeX sets it
    struct TextStyle {
        explicit TextStyle(bool on) { frac_scale = on ? 0.7 : 1.0; }
        ~TextStyle() { frac_scale = 1.0; }
    } text_style(math.rfind("\\displaystyle", 0) != 0);
    const std::vector<Token> toks = MathLexer(math).tokens();
    const BreakPoints bp = break_points(toks, 1e300);
    double widest = 0, run = 0;
    for (std::size_t k = 0; k < toks.size(); ++k) {
        if (bp.allowed[k] && toks[k].kind != TokKind::left) {
            widest = std::max(widest, run);
            run = 0;
        }
        run += toks[k].width;
    }
    return std::max(widest, run);
}

std::string column_if_wider(const std::string& written, double room) {
    // a tuple "(a, b, c)", or \left( … \right) round fractions: its first bracket closes
    // at its end, with commas at its top level
    const std::string open = "\\left(", close = "\\right)";
    const bool grown = written.size() > open.size() + close.size() && written.compare(0, open.size(), open) == 0 &&
                       written.compare(written.size() - close.size(), close.size(), close) == 0;
    const std::string math =
        grown ? "(" + written.substr(open.size(), written.size() - open.size() - close.size()) + ")" : written;
    if (math.size() < 2 || math.front() != '(' || math.back() != ')' || latex_width(math) <= room) return written;
    std::vector<std::string> items;
    int parens = 0, braces = 0;
    std::size_t from = 1;
    for (std::size_t k = 0; k < math.size(); ++k) {
        const char c = math[k];
        if (c == '\\') {
            // \{ and \} bracket like ( and ); \, and other symbols are not structure
            if (k + 1 < math.size() && math[k + 1] == '{') ++parens;
            else if (k + 1 < math.size() && math[k + 1] == '}') --parens;
            ++k;
            continue;
        }
        if (c == '{') ++braces;
        else if (c == '}') --braces;
        else if (c == '(') ++parens;
        else if (c == ')' && --parens == 0 && k + 1 != math.size()) return written;  // "(a)(b)": not one tuple
        else if (c == ',' && parens == 1 && braces == 0) {
            items.push_back(trim(math.substr(from, k - from)));
            from = k + 1;
        }
    }
    if (items.empty() || parens != 0 || braces != 0) return written;
    items.push_back(trim(math.substr(from, math.size() - 1 - from)));
    // each entry at display size, as the line it came from, and with room for its fractions
    std::string out = "\\begin{pmatrix} ";
    for (std::size_t k = 0; k < items.size(); ++k) out += (k ? " \\\\[12pt] " : "") + std::string("\\displaystyle ") + items[k];
    return out + " \\end{pmatrix}";
}

std::string display_matrix_if_fits(const std::string& math, double room) {
    const std::string begin = "\\begin{pmatrix}", end = "\\end{pmatrix}";
    // a column made by column_if_wider is at display size already
    if (math.compare(0, begin.size(), begin) != 0 || math.find(begin, 1) != std::string::npos ||
        math.find("\\displaystyle") != std::string::npos)
        return math;
    std::string out;
    int braces = 0, grown = 0;  // grown: depth of \left … \right
    bool changed = false;
    for (std::size_t k = 0; k < math.size();) {
        const auto at = [&](const char* word) { return math.compare(k, std::strlen(word), word) == 0; };
        if (at("\\left")) ++grown;
        else if (at("\\right")) --grown;
        if (braces == 0 && grown == 0 && at("\\frac")) {
            out += "\\dfrac";
            k += 5;
            changed = true;
            continue;
        }
        if (braces == 0 && at(" \\\\ ")) {
            out += " \\\\[8pt] ";
            k += 4;
            continue;
        }
        if (math[k] == '\\' && k + 1 < math.size()) {  // \{ and the like are no structure
            out += math.substr(k, 2);
            k += 2;
            continue;
        }
        if (math[k] == '{') ++braces;
        else if (math[k] == '}') --braces;
        out += math[k++];
    }
    // "{pmatrix}" is itself a brace group at depth 0: the entries sit between, at depth 0
    if (!changed || math.compare(math.size() - end.size(), end.size(), end) != 0) return math;
    return latex_width(out) <= room ? out : math;
}

std::vector<std::string> align_rows(const MathLine& line, double lhs_units, const LatexLayout& layout) {
    const std::string rel = line.relation.empty() ? "=" : line.relation;
    const std::string head = trim(line.lhs.latex) + " &" + rel + " ";
    const double rel_units = 2.6;
    const double first_room = layout.line_units - lhs_units - rel_units;
    // a point too wide for its row is written as a column, which no break could shorten
    const std::string rhs = display_matrix_if_fits(column_if_wider(trim(line.rhs.latex), first_room), first_room);
    if (latex_width(rhs) <= first_room) return {head + rhs};

    const std::vector<Token> toks = MathLexer(rhs).tokens();
    const double row_room = layout.line_units - lhs_units - rel_units - 2;  // continuation rows start with \quad
    const BreakPoints bp = break_points(toks, row_room);

    std::vector<std::string> rows;
    std::size_t from = 0;
    double used = 0;
    double room = first_room;
    std::size_t last_break = 0;  // candidate break position within the current row (0 = none)
    double width_at_break = 0;
    for (std::size_t k = 0; k < toks.size(); ++k) {
        if (k > from && bp.allowed[k]) {
            last_break = k;
            width_at_break = used;
        }
        used += toks[k].width;
        if (used > room && last_break > from) {
            rows.push_back(row_text(toks, from, last_break, from == 0 ? 0 : bp.open[from], bp.open[last_break]));
            from = last_break;
            used -= width_at_break;
            last_break = 0;
            room = row_room;
        }
    }
    rows.push_back(row_text(toks, from, toks.size(), from == 0 ? 0 : bp.open[from], 0));

    std::vector<std::string> out;
    for (std::size_t r = 0; r < rows.size(); ++r)
        out.push_back(r == 0 ? head + rows[r] : "&\\quad " + rows[r]);
    return out;
}

std::string render_statement_latex(const Solution& s) { return trim(prose_formula_latex(s.statement)) + "\n"; }

std::string render_steps_latex(const Solution& s, const LatexLayout& layout) {
    std::string out;
    for (const Step& step : s.steps) {
        std::string head;
        if (!step.title.text.empty()) {
            // its maths set in bold too (\boldmath), as the words around it are
            std::string title = trim(prose_formula_latex(step.title));
            if (!title.empty() && std::strchr(".:?!", title.back()) == nullptr) title += ".";
            head += "{\\bfseries\\boldmath " + title + "}";
        }
        const std::string note = trim(prose_formula_latex(step.note));
        if (!note.empty()) head += (head.empty() ? "" : " ") + note;
        if (step.lines.empty()) {
            out += "\\par\\medskip\\noindent" + head + "\n";
            continue;
        }
        double lhs_units = 0;
        for (const MathLine& l : step.lines) lhs_units = std::max(lhs_units, latex_width(l.lhs.latex));
        std::vector<std::string> rows;
        for (const MathLine& l : step.lines)
            for (std::string& r : align_rows(l, lhs_units, layout)) rows.push_back(std::move(r));
        std::string display = "\\begin{align*}\n";
        for (std::size_t r = 0; r < rows.size(); ++r)
            display += "  " + rows[r] + (r + 1 < rows.size() ? " \\\\\n" : "\n");
        display += "\\end{align*}\n";
        // A step is one unbreakable block, so that no page break falls between its title and
        // its lines or between two of its rows; only one too tall for a page may break.
        if (rows.size() <= kMaxRowsKeptTogether)
            out += "\\par\\medskip\\noindent\\begin{minipage}{\\linewidth}" + head + "\n" + display + "\\end{minipage}\n";
        else
            out += "\\par\\medskip\\noindent" + head + "\n" + display;
    }
    return out;
}

std::string part_symbol_latex(const PartAnswer& a) { return a.symbol_latex; }

std::string part_symbol_latex(const Solution& s, const std::string& part) {
    for (const PartAnswer& a : s.answers)
        if (a.part == part) return a.symbol_latex;
    return "\\text{" + latex_escape(part) + "}";
}

std::string part_label_latex(const PartAnswer& a) { return a.label_latex; }

namespace {

/// An answer's value for the framed line: a point too wide for the line as a column.
std::string answer_math(const PartAnswer& a) {
    const std::string math = trim(show_answer(a).latex);
    if (widest_unbreakable_width(math) > LatexLayout{}.line_units - 12) return column_if_wider(math, 0);
    return display_matrix_if_fits(math, LatexLayout{}.line_units - 12);
}

}  // namespace

std::string render_answer_latex(const Solution& s) {
    // inline maths, so that a long answer breaks like prose, with fractions at display size
    // as in the steps above it (inline \frac is script size)
    std::string body;
    if (!s.has_parts()) {
        body = "\\textbf{Answer:} \\(\\displaystyle " + answer_math(s.answers.at(0)) + "\\)";
    } else {
        body = "\\textbf{Answers:}";
        bool fraction_above = false;
        for (std::size_t k = 0; k < s.answers.size(); ++k) {
            const PartAnswer& a = s.answers[k];
            const std::string math = answer_math(a);
            const bool fraction = math.find("\\frac") != std::string::npos;
            // display fractions one line under another need room between them
            body += (k == 0 ? " " : std::string(fraction || fraction_above ? "\\\\[4pt]\n" : "\\\\\n") + "\\phantom{\\textbf{Answers:}} ");
            body += "\\(\\displaystyle " + part_symbol_latex(a) + " = " + math + "\\)";
            fraction_above = fraction;
        }
    }
    // ragged right: an answer too long to share the line with "Answer:" leaves it alone on
    // its line, which justified would be an underfull box
    return "\\par\\medskip\\noindent\\fbox{\\parbox{\\dimexpr\\linewidth-2\\fboxsep-2\\fboxrule\\relax}{\\raggedright " + body +
           "}}\n";
}

std::string render_latex(const Solution& s, const LatexLayout& layout) {
    std::string out = "\\noindent " + render_statement_latex(s);
    out += render_steps_latex(s, layout);
    out += render_answer_latex(s);
    return out;
}

}  // namespace hamilton

namespace hamilton {

namespace {

/// One UTF-8 code point at s[i]; advances i. Invalid bytes read as U+FFFD.
char32_t next_code_point(const std::string& s, std::size_t& i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    int len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    if (len == 0 || i + static_cast<std::size_t>(len) > s.size()) {
        ++i;
        return 0xfffd;
    }
    char32_t cp = len == 1 ? c : len == 2 ? (c & 0x1f) : len == 3 ? (c & 0x0f) : (c & 0x07);
    for (int k = 1; k < len; ++k) {
        const unsigned char cc = static_cast<unsigned char>(s[i + k]);
        if ((cc >> 6) != 0x2) {
            ++i;
            return 0xfffd;
        }
        cp = (cp << 6) | (cc & 0x3f);
    }
    i += static_cast<std::size_t>(len);
    return cp;
}

const char* unicode_latex(char32_t cp) {
    switch (cp) {
        case U'²': return "\\textsuperscript{2}";
        case U'³': return "\\textsuperscript{3}";
        case U'¹': return "\\textsuperscript{1}";
        case U'⁻': return "\\textsuperscript{\\(-\\)}";
        case U'₁': return "\\textsubscript{1}";
        case U'₂': return "\\textsubscript{2}";
        case U'₃': return "\\textsubscript{3}";
        case U'−': return "\\(-\\)";
        case U'·': return "\\(\\cdot\\)";
        case U'×': return "\\(\\times\\)";
        case U'√': return "\\(\\surd\\)";
        case U'π': return "\\(\\pi\\)";
        case U'θ': return "\\(\\theta\\)";
        case U'α': return "\\(\\alpha\\)";
        case U'β': return "\\(\\beta\\)";
        case U'φ': return "\\(\\varphi\\)";
        case U'ψ': return "\\(\\psi\\)";
        case U'ρ': return "\\(\\rho\\)";
        case U'Ω': return "\\(\\Omega\\)";
        case U'±': return "\\(\\pm\\)";
        case U'ⁿ': return "\\textsuperscript{\\(n\\)}";
        case U'ᵀ': return "\\textsuperscript{T}";
        case U'₀': return "\\textsubscript{0}";
        case U'″': return "''";
        case U'λ': return "\\(\\lambda\\)";
        case U'μ': return "\\(\\mu\\)";
        case U'→': return "\\(\\to\\)";
        case U'↦': return "\\(\\mapsto\\)";
        case U'≠': return "\\(\\ne\\)";
        case U'≤': return "\\(\\le\\)";
        case U'≥': return "\\(\\ge\\)";
        case U'≈': return "\\(\\approx\\)";
        case U'∈': return "\\(\\in\\)";
        case U'∞': return "\\(\\infty\\)";
        case U'°': return "\\(^\\circ\\)";
        case U'′': return "'";
        case U'‘': return "`";
        case U'’': return "'";
        case U'“': return "``";
        case U'”': return "''";
        case U'–': return "--";
        case U'—': return "---";
        case U'…': return "\\dots{}";
        case U'ℂ': return "\\(\\mathbb{C}\\)";
        case U'ℍ': return "\\(\\mathbb{H}\\)";
        case U'ℝ': return "\\(\\mathbb{R}\\)";
        case U'\u00a0': return "~";
        default: return nullptr;
    }
}

}  // namespace

std::string prose_latex(const std::string& text) {
    std::string out;
    std::size_t i = 0;
    while (i < text.size()) {
        const std::size_t start = i;
        const char32_t cp = next_code_point(text, i);
        // a letter with a combining macron or hat (q̄, n̂) or a superscript minus one (q⁻¹)
        std::size_t j = i;
        const char32_t after = j < text.size() ? next_code_point(text, j) : 0;
        if (cp < 0x80 && std::isalpha(static_cast<int>(cp)) && (after == 0x0304 || after == 0x0302)) {
            out += std::string(after == 0x0304 ? "\\(\\bar{" : "\\(\\hat{") + static_cast<char>(cp) + "}\\)";
            i = j;
            continue;
        }
        if (cp == U'⁻' && after == U'¹') {
            out += "\\textsuperscript{\\(-\\)1}";
            i = j;
            continue;
        }
        if (cp == 0x0304 || cp == 0x0302) continue;  // a stray combining macron or hat
        if (const char* l = unicode_latex(cp)) {
            out += l;
            continue;
        }
        out += latex_escape(text.substr(start, i - start));
    }
    return out;
}

std::string prose_formula_latex(const Formula& f) {
    if (f.latex == latex_escape(f.text)) return prose_latex(f.text);
    return f.latex;
}

}  // namespace hamilton
