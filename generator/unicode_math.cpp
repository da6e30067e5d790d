// LaTeX to Unicode for diagram labels: a small recursive reader of the maths the diagrams write.
#include "generator/unicode_math.h"

#include <cctype>
#include <cstring>
#include <map>
#include <utility>

namespace hamilton {

namespace {

using Runs = std::vector<TextRun>;

using Script = TextRun::Script;

void add(Runs& out, const std::string& text, bool italic, Script script = Script::none) {
    if (text.empty()) return;
    if (!out.empty() && out.back().italic == italic && out.back().script == script) out.back().text += text;
    else out.push_back({text, italic, script});
}
void append(Runs& out, const Runs& more) {
    for (const TextRun& r : more) add(out, r.text, r.italic, r.script);
}

/// The UTF-8 characters of s, one string each.
std::vector<std::string> characters(const std::string& s) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < s.size();) {
        const auto c = static_cast<unsigned char>(s[i]);
        const std::size_t n = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
        out.push_back(s.substr(i, n));
        i += n;
    }
    return out;
}

/// `from` and `to` list the same characters, each written in one UTF-8 string.
std::string mapped(const std::string& text, const std::vector<std::string>& from, const std::vector<std::string>& to,
                   bool& ok) {
    std::string out;
    ok = true;
    for (const std::string& ch : characters(text)) {
        std::size_t k = 0;
        while (k < from.size() && from[k] != ch) ++k;
        if (k == from.size()) {
            ok = false;
            return "";
        }
        out += to[k];
    }
    return out;
}

const std::vector<std::string>& sup_from() {
    static const std::vector<std::string> v = characters("0123456789+\u2212=()ni\u2218");
    return v;
}
const std::vector<std::string>& sup_to() {
    static const std::vector<std::string> v =
        characters("\u2070\u00b9\u00b2\u00b3\u2074\u2075\u2076\u2077\u2078\u2079\u207a\u207b\u207c\u207d\u207e\u207f\u2071\u00b0");
    return v;
}
const std::vector<std::string>& sub_from() {
    static const std::vector<std::string> v = characters("0123456789+\u2212=()aeoxhklmnpstijruv");
    return v;
}
const std::vector<std::string>& sub_to() {
    static const std::vector<std::string> v = characters(
        "\u2080\u2081\u2082\u2083\u2084\u2085\u2086\u2087\u2088\u2089\u208a\u208b\u208c\u208d\u208e"
        "\u2090\u2091\u2092\u2093\u2095\u2096\u2097\u2098\u2099\u209a\u209b\u209c\u1d62\u2c7c\u1d63\u1d64\u1d65");
    return v;
}

const std::map<std::string, std::pair<std::string, bool>>& symbols() {
    // name → (text, italic)
    static const std::map<std::string, std::pair<std::string, bool>> m = {
        {"alpha", {"\u03b1", true}},  {"beta", {"\u03b2", true}},   {"gamma", {"\u03b3", true}},
        {"delta", {"\u03b4", true}},  {"theta", {"\u03b8", true}},  {"vartheta", {"\u03d1", true}},
        {"lambda", {"\u03bb", true}}, {"mu", {"\u03bc", true}},     {"phi", {"\u03c6", true}},
        {"varphi", {"\u03c6", true}}, {"psi", {"\u03c8", true}},    {"omega", {"\u03c9", true}},
        {"rho", {"\u03c1", true}},    {"sigma", {"\u03c3", true}},  {"tau", {"\u03c4", true}},
        {"pi", {"\u03c0", false}},    {"circ", {"\u2218", false}},  {"prime", {"\u2032", false}},
        {"mapsto", {" \u21a6 ", false}}, {"to", {" \u2192 ", false}}, {"cdot", {"\u00b7", false}},
        {"times", {"\u00d7", false}}, {"pm", {"\u00b1", false}},    {"le", {"\u2264", false}},
        {"leq", {"\u2264", false}},   {"ge", {"\u2265", false}},    {"geq", {"\u2265", false}},
        {"ne", {"\u2260", false}},    {"approx", {"\u2248", false}}, {"infty", {"\u221e", false}},
        {"ldots", {"\u2026", false}}, {"dots", {"\u2026", false}},  {"cdots", {"\u22ef", false}},
        {"quad", {"\u2003", false}},  {"qquad", {"\u2003\u2003", false}},
    };
    return m;
}

/// Accents over the last character of their argument, as combining marks.
const std::map<std::string, std::string>& accents() {
    static const std::map<std::string, std::string> m = {
        {"bar", "\u0304"}, {"overline", "\u0304"}, {"hat", "\u0302"}, {"widehat", "\u0302"},
        {"vec", "\u20d7"}, {"tilde", "\u0303"},    {"dot", "\u0307"},
    };
    return m;
}

bool is_function_name(const std::string& n) {
    static const char* const names[] = {"cos", "sin", "tan", "arccos", "arcsin", "arctan", "log", "ln",
                                        "exp", "arg", "det", "cis", "Re", "Im"};
    for (const char* f : names)
        if (n == f) return true;
    return false;
}

/// More than one term: a space, a sign or a slash inside (after a leading sign).
bool compound(const Runs& r) {
    const std::string t = plain_text(r);
    std::size_t start = 0;
    if (t.rfind("\u2212", 0) == 0) start = std::strlen("\u2212");
    for (const char* op : {" ", "+", "\u2212", "/", "\u00b7"})
        if (t.find(op, start) != std::string::npos) return true;
    return false;
}

bool ends_with_space(const Runs& r) { return !r.empty() && !r.back().text.empty() && r.back().text.back() == ' '; }

Runs bracketed(const Runs& r) {
    Runs out;
    add(out, "(", false);
    append(out, r);
    add(out, ")", false);
    return out;
}

class Reader {
public:
    explicit Reader(const std::string& s) : s_(s) {}

    /// The whole text; a '}' without its '{' is dropped.
    Runs all() {
        Runs out;
        while (i_ < s_.size()) {
            if (s_[i_] == '}') ++i_;
            else item(out);
        }
        return out;
    }

    /// sequence := { item } up to the end or the '}' that closes it (consumed)
    Runs sequence() {
        Runs out;
        while (i_ < s_.size()) {
            const char c = s_[i_];
            if (c == '}') {
                ++i_;
                break;
            }
            item(out);
        }
        return out;
    }

private:
    const std::string& s_;
    std::size_t i_ = 0;

    void item(Runs& out) {
        const char c = s_[i_];
        if (c == '{') {
            ++i_;
            append(out, sequence());
        } else if (c == '^' || c == '_') {
            ++i_;
            append(out, script(argument(), c == '^'));
        } else if (c == '\\') {
            Runs cmd = command();
            // " ↦ " after a space: one space either side
            if (!cmd.empty() && !cmd.front().text.empty() && cmd.front().text[0] == ' ' && ends_with_space(out))
                cmd.front().text.erase(0, 1);
            append(out, cmd);
        } else if (c == ' ') {
            ++i_;
            if (!out.empty() && !ends_with_space(out)) add(out, " ", false);
        } else {
            append(out, character());
        }
    }

    Runs character() {
        const auto c = static_cast<unsigned char>(s_[i_]);
        const std::size_t n = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
        const std::string ch = s_.substr(i_, n);
        i_ += n;
        Runs out;
        if (std::isalpha(c)) add(out, ch, true);
        else if (ch == "-") add(out, "\u2212", false);
        else if (ch == "'") add(out, "\u2032", false, Script::super);
        else if (ch == "~") add(out, " ", false);
        else add(out, ch, false);
        return out;
    }

    /// argument := '{' sequence | command | character
    Runs argument() {
        while (i_ < s_.size() && s_[i_] == ' ') ++i_;
        if (i_ >= s_.size()) return {};
        if (s_[i_] == '{') {
            ++i_;
            return sequence();
        }
        if (s_[i_] == '\\') return command();
        return character();
    }

    std::string name() {
        std::string n;
        while (i_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[i_]))) n += s_[i_++];
        return n;
    }

    Runs command() {
        ++i_;  // the backslash
        Runs out;
        if (i_ >= s_.size()) return out;
        const std::string n = name();
        if (n.empty()) {
            const char c = s_[i_++];
            if (c == ',') add(out, "\u2009", false);
            else if (c == ' ' || c == ';' || c == ':' || c == '\\') add(out, " ", false);
            else if (c != '!' && c != '(' && c != ')') add(out, std::string(1, c), false);
            return out;
        }
        if (n == "frac" || n == "dfrac" || n == "tfrac") {
            const Runs num = argument(), den = argument();
            Runs f = compound(num) ? bracketed(num) : num;
            add(f, "/", false);
            append(f, compound(den) ? bracketed(den) : den);
            return factor_follows() ? bracketed(f) : f;
        }
        if (n == "sqrt") {
            std::string index;
            if (i_ < s_.size() && s_[i_] == '[') {
                const std::size_t end = s_.find(']', i_);
                index = s_.substr(i_ + 1, end == std::string::npos ? std::string::npos : end - i_ - 1);
                i_ = end == std::string::npos ? s_.size() : end + 1;
            }
            const Runs arg = argument();
            bool ok = false;
            const std::string sup = mapped(index, sup_from(), sup_to(), ok);
            add(out, index.empty() ? "\u221a" : index == "3" ? "\u221b" : index == "4" ? "\u221c" : (ok ? sup : index) + "\u221a",
                false);
            append(out, compound(arg) ? bracketed(arg) : arg);
            return out;
        }
        if (n == "left" || n == "right" || n == "big" || n == "Big" || n == "bigl" || n == "bigr") {
            if (i_ < s_.size() && s_[i_] == '.') ++i_;
            return out;
        }
        if (auto a = accents().find(n); a != accents().end()) {
            Runs arg = argument();
            if (!arg.empty()) arg.back().text += a->second;
            return arg;
        }
        if (n == "operatorname" || n == "mathrm" || n == "text" || n == "textrm" || n == "mathbf" || n == "mathit") {
            Runs arg = argument();
            for (TextRun& r : arg) r.italic = n == "mathit";
            Runs merged;
            append(merged, arg);
            return merged;
        }
        if (auto sym = symbols().find(n); sym != symbols().end()) {
            add(out, sym->second.first, sym->second.second);  // a spaced relation (" ↦ ") loses the space before it in item()
            return out;
        }
        add(out, n, false);  // a function's name (cos, arctan) or one this reader does not know
        if (is_function_name(n) && i_ < s_.size() && s_[i_] != ' ' && s_[i_] != '(' && s_[i_] != '\\') add(out, " ", false);
        return out;
    }

    /// True if the next thing is a factor an implicit product would join: a letter, a root, π.
    bool factor_follows() const {
        if (i_ >= s_.size()) return false;
        if (std::isalpha(static_cast<unsigned char>(s_[i_]))) return true;
        if (s_[i_] != '\\') return false;
        std::size_t j = i_ + 1;
        std::string n;
        while (j < s_.size() && std::isalpha(static_cast<unsigned char>(s_[j]))) n += s_[j++];
        if (n == "sqrt") return true;
        auto sym = symbols().find(n);
        return sym != symbols().end() && (sym->second.second || n == "pi");
    }

    /// The argument set as a script (a degree is a raised ∘, as TeX sets ^\circ).
    static Runs script(const Runs& arg, bool up) {
        Runs out;
        for (const TextRun& r : arg) add(out, r.text, r.italic, up ? Script::super : Script::sub);
        return out;
    }
};

}  // namespace

std::vector<TextRun> unicode_math(const std::string& latex) {
    return Reader(latex).all();
}

std::vector<TextRun> unicode_prose(const std::string& prose) {
    Runs out;
    std::size_t i = 0;
    while (i < prose.size()) {
        const std::size_t a = prose.find("\\(", i);
        if (a == std::string::npos) {
            add(out, prose.substr(i), false);
            break;
        }
        add(out, prose.substr(i, a - i), false);
        std::size_t b = prose.find("\\)", a + 2);
        if (b == std::string::npos) b = prose.size();
        append(out, unicode_math(prose.substr(a + 2, b - a - 2)));
        i = b + 2;
    }
    return out;
}

std::string plain_text(const std::vector<TextRun>& runs) {
    std::string out;
    for (std::size_t k = 0; k < runs.size(); ++k) {
        if (runs[k].script == Script::none) {
            out += runs[k].text;
            continue;
        }
        // the script's runs together (italic and upright parts of one subscript)
        const Script sc = runs[k].script;
        std::string t;
        while (k < runs.size() && runs[k].script == sc) t += runs[k++].text;
        --k;
        bool ok = false;
        const std::string m = sc == Script::super ? mapped(t, sup_from(), sup_to(), ok) : mapped(t, sub_from(), sub_to(), ok);
        if (ok) out += m;
        else if (sc == Script::super && t.find_first_not_of("\u2032") == std::string::npos) out += t;  // primes
        else out += std::string(sc == Script::super ? "^" : "_") + (characters(t).size() > 1 ? "(" + t + ")" : t);
    }
    return out;
}

}  // namespace hamilton
