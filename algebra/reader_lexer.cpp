// The answer reader's lexer. One pass validates the UTF-8 (and the length and the control
// characters), a second turns code points into tokens. No regex, no allocation beyond the
// token vector.
#include "algebra/reader_lexer.h"

#include "algebra/reader_bounds.h"

#include <ginac/numeric.h>
#include <ginac/operators.h>

#include <cstring>
#include <optional>
#include <utility>

namespace hamilton::reading {
namespace {

constexpr char32_t kInvalid = 0xFFFFFFFF;

/// Decodes one code point at s[p]; len receives its byte length. kInvalid for malformed
/// UTF-8 (overlong forms, surrogates, > U+10FFFF, truncated sequences).
char32_t decode(std::string_view s, std::size_t p, int& len) {
    const auto b0 = static_cast<unsigned char>(s[p]);
    if (b0 < 0x80) { len = 1; return b0; }
    auto cont = [&](std::size_t q) -> int {
        if (q >= s.size()) return -1;
        const auto b = static_cast<unsigned char>(s[q]);
        return (b & 0xC0) == 0x80 ? (b & 0x3F) : -1;
    };
    if (b0 >= 0xC2 && b0 <= 0xDF) {
        const int c1 = cont(p + 1);
        if (c1 < 0) return kInvalid;
        len = 2;
        return (char32_t(b0 & 0x1F) << 6) | char32_t(c1);
    }
    if (b0 >= 0xE0 && b0 <= 0xEF) {
        const int c1 = cont(p + 1), c2 = cont(p + 2);
        if (c1 < 0 || c2 < 0) return kInvalid;
        const char32_t cp = (char32_t(b0 & 0x0F) << 12) | (char32_t(c1) << 6) | char32_t(c2);
        if (cp < 0x800 || (cp >= 0xD800 && cp <= 0xDFFF)) return kInvalid;
        len = 3;
        return cp;
    }
    if (b0 >= 0xF0 && b0 <= 0xF4) {
        const int c1 = cont(p + 1), c2 = cont(p + 2), c3 = cont(p + 3);
        if (c1 < 0 || c2 < 0 || c3 < 0) return kInvalid;
        const char32_t cp = (char32_t(b0 & 0x07) << 18) | (char32_t(c1) << 12) |
                            (char32_t(c2) << 6) | char32_t(c3);
        if (cp < 0x10000 || cp > 0x10FFFF) return kInvalid;
        len = 4;
        return cp;
    }
    return kInvalid;
}

std::string hex_code(char32_t cp) {
    static const char digits[] = "0123456789ABCDEF";
    std::string s = "U+";
    int width = cp > 0xFFFF ? 6 : 4;
    for (int i = width - 1; i >= 0; --i) s += digits[(cp >> (4 * i)) & 0xF];
    return s;
}

bool is_space(char32_t c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == 0x00A0 ||
           (c >= 0x2000 && c <= 0x200B) || c == 0x202F || c == 0x205F || c == 0x3000 ||
           c == 0xFEFF;
}

bool is_control(char32_t c) {
    return (c < 0x20 && c != '\t' && c != '\n' && c != '\r') || (c >= 0x7F && c <= 0x9F) ||
           c == 0x2028 || c == 0x2029 || (c >= 0x202A && c <= 0x202E) ||
           (c >= 0x2066 && c <= 0x2069);
}

bool is_ascii_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
char lower(char c) { return (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c; }

int superscript_digit(char32_t c) {
    switch (c) {
    case 0x2070: return 0;
    case 0x00B9: return 1;
    case 0x00B2: return 2;
    case 0x00B3: return 3;
    default: break;
    }
    if (c >= 0x2074 && c <= 0x2079) return int(c - 0x2070);
    return -1;
}

struct Word {
    std::string_view text;
    Tok kind;
    std::uint8_t aux;
};

// Longest first: a run of letters is split greedily into these words ("ij" = i j).
constexpr Word kWords[] = {
    {"radians", Tok::radian, 0}, {"degrees", Tok::degree, 0},
    {"arctan", Tok::function, std::uint8_t(Fn::atan)}, {"degree", Tok::degree, 0},
    {"acos", Tok::function, std::uint8_t(Fn::acos)}, {"asin", Tok::function, std::uint8_t(Fn::asin)},
    {"arccos", Tok::function, std::uint8_t(Fn::acos)}, {"arcsin", Tok::function, std::uint8_t(Fn::asin)},
    {"sqrt", Tok::sqrt_sign, 0}, {"atan", Tok::function, std::uint8_t(Fn::atan)},
    {"cos", Tok::function, std::uint8_t(Fn::cos)}, {"sin", Tok::function, std::uint8_t(Fn::sin)},
    {"tan", Tok::function, std::uint8_t(Fn::tan)}, {"cis", Tok::function, std::uint8_t(Fn::cis)},
    {"exp", Tok::function, std::uint8_t(Fn::exp)}, {"deg", Tok::degree, 0},
    {"rad", Tok::radian, 0}, {"pi", Tok::pi, 0}, {"e", Tok::euler, 0},
    {"i", Tok::unit, 1}, {"j", Tok::unit, 2}, {"k", Tok::unit, 3},
};

struct LatexCommand {
    const char* name;
    Tok kind;
    std::uint8_t aux;
};

constexpr LatexCommand kLatex[] = {
    {"frac", Tok::frac, 0}, {"dfrac", Tok::frac, 0}, {"tfrac", Tok::frac, 0},
    {"sqrt", Tok::sqrt_sign, 0},
    {"cos", Tok::function, std::uint8_t(Fn::cos)}, {"sin", Tok::function, std::uint8_t(Fn::sin)},
    {"tan", Tok::function, std::uint8_t(Fn::tan)}, {"arctan", Tok::function, std::uint8_t(Fn::atan)},
    {"exp", Tok::function, std::uint8_t(Fn::exp)}, {"cis", Tok::function, std::uint8_t(Fn::cis)},
    {"pi", Tok::pi, 0},
    {"cdot", Tok::times, 0}, {"times", Tok::times, 0}, {"ast", Tok::times, 0},
    {"div", Tok::divide, 0},
    {"degree", Tok::degree, 0}, {"circ", Tok::degree, 0}, {"deg", Tok::degree, 0},
    {"prime", Tok::minute, 0},
};

// Commands that only size or space things: read as nothing.
constexpr const char* kLatexIgnored[] = {
    "left", "right", "big", "Big", "bigg", "Bigg", "bigl", "bigr", "Bigl", "Bigr",
    "biggl", "biggr", "Biggl", "Biggr", "quad", "qquad", "displaystyle", "textstyle",
};

// Commands whose braced argument is a word: \mathrm{cis}, \operatorname{cis}, \mathbf{i}.
constexpr const char* kLatexWordWrappers[] = {
    "mathrm", "operatorname", "text", "textrm", "mathbf", "mathit", "boldsymbol", "mathsf",
    "textit", "textbf", "rm",
};

bool equal(std::string_view a, const char* b) { return a == std::string_view(b); }

class Lexer {
public:
    Lexer(std::string_view text, const ReadLimits& limits, std::vector<Token>& out, DecimalUse& dec)
        : s_(text), limits_(limits), out_(out), dec_(dec) {}

    void run() {
        validate();
        std::size_t p = skip_label();
        while (p < s_.size()) p = step(p);
        Token t;
        t.kind = Tok::end;
        t.begin = t.end = std::uint32_t(s_.size());
        t.column = std::uint32_t(col_);
        out_.push_back(t);
    }

private:
    std::string_view s_;
    const ReadLimits& limits_;
    std::vector<Token>& out_;
    DecimalUse& dec_;
    std::size_t col_ = 1;  // column of the code point at the current position

    [[noreturn]] void fail(std::size_t column, const std::string& message) const {
        throw ReadError(column, message);
    }

    // Pass 1: length, UTF-8 validity, control characters.
    void validate() {
        const std::size_t max_len = limits_.max_length;
        if (s_.size() > 4 * max_len)
            fail(max_len + 1, "the answer is longer than " + std::to_string(max_len) +
                                  " characters, the most that is read");
        std::size_t column = 1;
        for (std::size_t p = 0; p < s_.size(); ++column) {
            if (column > max_len)
                fail(column, "the answer is longer than " + std::to_string(max_len) +
                                 " characters, the most that is read");
            int len = 1;
            const char32_t c = decode(s_, p, len);
            if (c == kInvalid) {
                static const char digits[] = "0123456789ABCDEF";
                const auto b = static_cast<unsigned char>(s_[p]);
                std::string hx = "0x";
                hx += digits[b >> 4];
                hx += digits[b & 0xF];
                fail(column, "found the byte " + hx +
                                 ", which is not valid UTF-8; expected text in UTF-8");
            }
            if (is_control(c))
                fail(column, "found the control character " + hex_code(c) +
                                 "; expected printable text");
            p += std::size_t(len);
        }
    }

    // A label "A' =", "r′=", "z =", "q_1 =" before the answer is skipped.
    std::size_t skip_label() {
        const std::size_t eq = s_.find('=');
        if (eq == std::string_view::npos) return 0;
        std::size_t p = 0, column = 1;
        bool first = true;
        while (p < eq) {
            int len = 1;
            const char32_t c = decode(s_, p, len);
            if (is_space(c)) { p += std::size_t(len); ++column; continue; }
            const bool letter = (c < 0x80 && is_ascii_letter(char(c))) ||
                                (c >= 0x0391 && c <= 0x03C9 && c != 0x03C0);
            if (first) {
                if (!(letter || c == '\\' || c == '|')) return 0;
                first = false;
            } else {
                const bool ok = letter || (c < 0x80 && (is_digit(char(c)) || std::strchr("_^{}()|'\\-", int(c)))) ||
                                c == 0x2032 || c == 0x2033;
                if (!ok) return 0;
            }
            p += std::size_t(len);
            ++column;
            if (column > 41) return 0;
        }
        if (first) return 0;
        col_ = column + 1;  // the '=' itself
        return eq + 1;
    }

    void push(Tok kind, std::size_t begin, std::size_t end, std::size_t column, std::uint8_t aux = 0,
              bool latex = false) {
        Token t;
        t.kind = kind;
        t.aux = aux;
        t.latex = latex;
        t.begin = std::uint32_t(begin);
        t.end = std::uint32_t(end);
        t.column = std::uint32_t(column);
        out_.push_back(t);
    }

    std::size_t step(std::size_t p) {
        const char ch = s_[p];
        const std::size_t column = col_;
        if (static_cast<unsigned char>(ch) < 0x80) {
            if (is_digit(ch) || (ch == '.' && p + 1 < s_.size() && is_digit(s_[p + 1])))
                return number(p);
            if (is_ascii_letter(ch)) return word(p);
            ++col_;
            switch (ch) {
            case ' ': case '\t': case '\n': case '\r': case '~': case '$':
                return p + 1;
            case '+': push(Tok::plus, p, p + 1, column); return p + 1;
            case '-': push(Tok::minus, p, p + 1, column); return p + 1;
            case '*': push(Tok::times, p, p + 1, column); return p + 1;
            case '/': push(Tok::divide, p, p + 1, column); return p + 1;
            case ',': push(Tok::comma, p, p + 1, column); return p + 1;
            case '(': push(Tok::open, p, p + 1, column, std::uint8_t(Bracket::paren)); return p + 1;
            case ')': push(Tok::close, p, p + 1, column, std::uint8_t(Bracket::paren)); return p + 1;
            case '[': push(Tok::open, p, p + 1, column, std::uint8_t(Bracket::square)); return p + 1;
            case ']': push(Tok::close, p, p + 1, column, std::uint8_t(Bracket::square)); return p + 1;
            case '{': push(Tok::open, p, p + 1, column, std::uint8_t(Bracket::brace)); return p + 1;
            case '}': push(Tok::close, p, p + 1, column, std::uint8_t(Bracket::brace)); return p + 1;
            case '"': push(Tok::second, p, p + 1, column); return p + 1;
            case '\'':
                if (p + 1 < s_.size() && s_[p + 1] == '\'') {
                    ++col_;
                    push(Tok::second, p, p + 2, column);
                    return p + 2;
                }
                push(Tok::minute, p, p + 1, column);
                return p + 1;
            case '^': return caret(p, column);
            case '\\': return latex(p, column);
            case '.':
                fail(column, "found a '.' with no digit after it; expected a number such as 0.5");
            case '=':
                fail(column, "found '='; expected '=' only after a label at the start, as in A' = (1, 2, 3)");
            case '|':
                fail(column, "found '|'; absolute value bars are not read, expected the value itself");
            default:
                fail(column, "found the character '" + std::string(1, ch) +
                                 "'; expected a number, an operator, a bracket, i, j, k or a function");
            }
        }
        int len = 1;
        const char32_t c = decode(s_, p, len);
        const std::size_t next = p + std::size_t(len);
        ++col_;
        if (is_space(c)) return next;
        switch (c) {
        case 0x2212: case 0x2010: case 0x2011: case 0x2012: case 0x2013: case 0xFE63: case 0xFF0D:
            push(Tok::minus, p, next, column); return next;
        case 0x00B7: case 0x22C5: case 0x00D7: case 0x2219: case 0x2217:
            push(Tok::times, p, next, column); return next;
        case 0x00F7: case 0x2215:
            push(Tok::divide, p, next, column); return next;
        case 0x221A: push(Tok::sqrt_sign, p, next, column); return next;
        case 0x221B: push(Tok::root_sign, p, next, column, 3); return next;
        case 0x221C: push(Tok::root_sign, p, next, column, 4); return next;
        case 0x03C0: push(Tok::pi, p, next, column); return next;
        case 0x00B0: case 0x02DA: case 0x00BA: push(Tok::degree, p, next, column); return next;
        case 0x2220: push(Tok::angle_sign, p, next, column); return next;
        case 0x2032: push(Tok::minute, p, next, column); return next;
        case 0x2033: push(Tok::second, p, next, column); return next;
        default: break;
        }
        if (superscript_digit(c) >= 0 || c == 0x207A || c == 0x207B) return superscript(p, column);
        if (const auto f = vulgar_fraction(c)) {
            push(Tok::vulgar, p, next, column, f->first);
            out_.back().value = f->second;
            return next;
        }
        fail(column, "found the character '" + std::string(s_.substr(p, std::size_t(len))) +
                         "' (" + hex_code(c) + "); expected a number, an operator, a bracket, i, j, k or a function");
    }

    /// ½ ⅓ ⅔ ¼ ¾ ⅕ … ⅞: the numerator and denominator of a vulgar fraction character.
    static std::optional<std::pair<std::uint8_t, std::int32_t>> vulgar_fraction(char32_t c) {
        switch (c) {
        case 0x00BD: return std::make_pair(1, 2);
        case 0x00BC: return std::make_pair(1, 4);
        case 0x00BE: return std::make_pair(3, 4);
        default: break;
        }
        // U+2153 … U+215E: ⅓ ⅔ ⅕ ⅖ ⅗ ⅘ ⅙ ⅚ ⅛ ⅜ ⅝ ⅞
        static constexpr std::uint8_t num[] = {1, 2, 1, 2, 3, 4, 1, 5, 1, 3, 5, 7};
        static constexpr std::int32_t den[] = {3, 3, 5, 5, 5, 5, 6, 6, 8, 8, 8, 8};
        if (c >= 0x2153 && c <= 0x215E) return std::make_pair(num[c - 0x2153], den[c - 0x2153]);
        return std::nullopt;
    }

    std::size_t number(std::size_t p) {
        const std::size_t begin = p, column = col_;
        std::size_t digits = 0;
        auto take = [&] {
            while (p < s_.size() && is_digit(s_[p])) {
                ++digits;
                if (digits > std::size_t(limits_.max_digits))
                    fail(column, "found a number with more than " + std::to_string(limits_.max_digits) +
                                     " digits; expected at most " + std::to_string(limits_.max_digits) +
                                     " digits in one number");
                ++p;
            }
        };
        take();
        bool decimal = false;
        if (p < s_.size() && s_[p] == '.') {
            if (p + 1 >= s_.size() || !is_digit(s_[p + 1]))
                fail(col_ + (p - begin), "found a decimal point with no digit after it; expected a digit, as in 2.0");
            decimal = true;
            ++p;
            take();
            if (p < s_.size() && s_[p] == '.')
                fail(col_ + (p - begin), "found a second decimal point in one number; expected one at most");
        }
        // scientific notation, 5.1e-2 or 1.2345E82: digits right after e or E (or a sign
        // and digits) make an exponent of ten; 2e and 2e^(iπ) keep Euler's e
        long exponent = 0;
        if (p + 1 < s_.size() && (s_[p] == 'e' || s_[p] == 'E')) {
            std::size_t q = p + 1;
            if ((s_[q] == '-' || s_[q] == '+') && q + 1 < s_.size()) ++q;
            if (is_digit(s_[q])) {
                constexpr std::size_t max_digits = ReaderBounds::max_ten_exponent_digits;
                for (std::size_t n = 1; q < s_.size() && is_digit(s_[q]); ++n, ++q)
                    if (n > max_digits)
                        fail(col_ + (q - begin), "found an exponent of ten with more than " + std::to_string(max_digits) +
                                                     " digits; expected at most " + std::to_string(max_digits));
                exponent = ten_exponent(s_.substr(p, q - p));  // the evaluator reads it the same way
                if (exponent > ReaderBounds::max_ten_exponent || -exponent > ReaderBounds::max_ten_exponent)
                    fail(col_ + (p - begin), "found an exponent of ten above " + std::to_string(ReaderBounds::max_ten_exponent) +
                                                 "; expected a smaller one");
                decimal = true;
                p = q;
            }
        }
        col_ += p - begin;  // all ASCII
        push(Tok::number, begin, p, column);
        if (decimal) {
            dec_.any = true;
            const auto [half, sig] = literal_precision(s_.substr(begin, p - begin));
            if (sig < dec_.min_significant) dec_.min_significant = sig;
            if (half > dec_.half_unit) dec_.half_unit = half;
        }
        return p;
    }

    // Splits a run of letters [p, end) into known words; `column` is the run's first column.
    void split_words(std::size_t p, std::size_t end, std::size_t column, bool latex_arg) {
        const std::size_t run = p, run_column = column;
        while (p < end) {
            if (s_[p] == ' ') { ++p; ++column; continue; }
            const Word* found = nullptr;
            const char first = lower(s_[p]);
            for (const Word& w : kWords) {
                const std::size_t n = w.text.size();
                if (w.text[0] != first || p + n > end) continue;
                bool match = true;
                for (std::size_t q = 1; q < n && match; ++q) match = lower(s_[p + q]) == w.text[q];
                if (match) { found = &w; break; }
            }
            if (!found) {
                // the whole word it stops in: "idk", not the "dk" left after reading i
                std::size_t b = p, q = p;
                while (b > run && is_ascii_letter(s_[b - 1])) --b;
                while (q < end && is_ascii_letter(s_[q])) ++q;
                fail(run_column + (b - run), "found the unknown name '" + std::string(s_.substr(b, q - b)) +
                                 "'; expected a number, i, j, k, pi, e or a function (sqrt, cos, sin, tan, atan, cis, exp)");
            }
            const std::size_t n = found->text.size();
            push(found->kind, p, p + n, column, found->aux, latex_arg && found->kind == Tok::sqrt_sign);
            p += n;
            column += n;
        }
    }

    std::size_t word(std::size_t p) {
        std::size_t q = p;
        while (q < s_.size() && is_ascii_letter(s_[q])) ++q;
        split_words(p, q, col_, false);
        col_ += q - p;
        return q;
    }

    std::size_t superscript(std::size_t p, std::size_t column) {
        // col_ already counts the first code point
        const std::size_t begin = p;
        int sign = 1, digits = 0;
        long value = 0;
        bool first = true;
        while (p < s_.size()) {
            int len = 1;
            const char32_t c = decode(s_, p, len);
            const int d = superscript_digit(c);
            if (first && (c == 0x207A || c == 0x207B)) {
                sign = c == 0x207B ? -1 : 1;
            } else if (d >= 0) {
                if (++digits > 9) fail(column, "found a superscript exponent with too many digits; expected a small integer");
                value = value * 10 + d;
            } else {
                break;
            }
            if (!first) ++col_;
            first = false;
            p += std::size_t(len);
        }
        if (digits == 0) fail(column, "found a superscript sign with no superscript digit after it; expected a digit such as ¹");
        Token t;
        t.kind = Tok::superscript;
        t.begin = std::uint32_t(begin);
        t.end = std::uint32_t(p);
        t.column = std::uint32_t(column);
        t.value = std::int32_t(sign * value);
        out_.push_back(t);
        return p;
    }

    std::size_t skip_ascii_spaces(std::size_t p, std::size_t& column) const {
        while (p < s_.size() && (s_[p] == ' ' || s_[p] == '\t' || s_[p] == '\n' || s_[p] == '\r')) {
            ++p;
            ++column;
        }
        return p;
    }

    // "\circ" / "\prime" at p (followed by a non-letter): the mark's token kind, or end.
    Tok latex_mark(std::size_t p, std::size_t& after) const {
        auto cmd = [&](const char* name) {
            const std::size_t n = std::strlen(name);
            if (p + 1 + n > s_.size() || s_[p] != '\\' || s_.compare(p + 1, n, name) != 0) return false;
            if (p + 1 + n < s_.size() && is_ascii_letter(s_[p + 1 + n])) return false;
            after = p + 1 + n;
            return true;
        };
        if (cmd("circ")) return Tok::degree;
        if (cmd("prime")) return Tok::minute;
        return Tok::end;
    }

    // '^' — or a degree / minute mark written ^\circ, ^{\circ}, ^\prime, ^{\prime}.
    std::size_t caret(std::size_t p, std::size_t column) {
        std::size_t c2 = col_;
        std::size_t q = skip_ascii_spaces(p + 1, c2);
        std::size_t after = 0;
        Tok mark = latex_mark(q, after);
        if (mark != Tok::end) {
            col_ = c2 + (after - q);
            push(mark, p, after, column);
            return after;
        }
        if (q < s_.size() && s_[q] == '{') {
            std::size_t c3 = c2 + 1;
            std::size_t r = skip_ascii_spaces(q + 1, c3);
            mark = latex_mark(r, after);
            if (mark != Tok::end) {
                std::size_t c4 = c3 + (after - r);
                Tok kind = mark;
                std::size_t after2 = 0;
                std::size_t r2 = skip_ascii_spaces(after, c4);
                if (mark == Tok::minute && latex_mark(r2, after2) == Tok::minute) {
                    kind = Tok::second;
                    c4 += after2 - r2;
                    r2 = skip_ascii_spaces(after2, c4);
                }
                if (r2 < s_.size() && s_[r2] == '}') {
                    col_ = c4 + 1;
                    push(kind, p, r2 + 1, column);
                    return r2 + 1;
                }
            }
        }
        push(Tok::caret, p, p + 1, column);
        return p + 1;
    }

    std::size_t latex(std::size_t p, std::size_t column) {
        // col_ already counts the backslash
        if (p + 1 >= s_.size())
            fail(column, "found a lone '\\' at the end; expected a LaTeX command such as \\frac");
        const char c = s_[p + 1];
        if (!is_ascii_letter(c)) {
            ++col_;
            switch (c) {
            case ',': case ';': case ':': case '!': case ' ': case '>':
                return p + 2;
            case '{': push(Tok::open, p, p + 2, column, std::uint8_t(Bracket::brace)); return p + 2;
            case '}': push(Tok::close, p, p + 2, column, std::uint8_t(Bracket::brace)); return p + 2;
            default:
                fail(column, "found the LaTeX command '\\" + std::string(1, c) +
                                 "', which is not read; expected \\frac, \\sqrt, \\cdot, \\pi or another command of docs/NOTATION.md");
            }
        }
        std::size_t q = p + 1;
        while (q < s_.size() && is_ascii_letter(s_[q])) ++q;
        const std::string_view name = s_.substr(p + 1, q - p - 1);
        col_ += q - p - 1;
        for (const LatexCommand& cmd : kLatex) {
            if (equal(name, cmd.name)) {
                push(cmd.kind, p, q, column, cmd.aux, true);
                return q;
            }
        }
        for (const char* ign : kLatexIgnored) {
            if (equal(name, ign)) {
                std::size_t c2 = col_;
                const std::size_t r = skip_ascii_spaces(q, c2);
                if ((equal(name, "left") || equal(name, "right")) && r < s_.size() && s_[r] == '.')
                    fail(column, "found '\\" + std::string(name) + ".', an invisible delimiter, which is not read; expected a bracket after it");
                return q;
            }
        }
        for (const char* wrap : kLatexWordWrappers) {
            if (equal(name, wrap)) return latex_word(q, name);
        }
        fail(column, "found the LaTeX command '\\" + std::string(name) +
                         "', which is not read; expected \\frac, \\sqrt, \\cos, \\cdot, \\pi or another command of docs/NOTATION.md");
    }

    // \mathrm{cis}: the braced letters are read as words.
    std::size_t latex_word(std::size_t q, std::string_view name) {
        std::size_t c2 = col_;
        std::size_t r = skip_ascii_spaces(q, c2);
        const std::string expected = "expected letters in braces after '\\" + std::string(name) + "', as in \\" +
                                     std::string(name) + "{cis}";
        if (r >= s_.size() || s_[r] != '{') fail(c2, "found " + found_at(r) + "; " + expected);
        const std::size_t open = r;
        ++r;
        ++c2;
        const std::size_t start = r, start_col = c2;
        while (r < s_.size() && (is_ascii_letter(s_[r]) || s_[r] == ' ')) { ++r; ++c2; }
        if (r >= s_.size() || s_[r] != '}') fail(c2, "found " + found_at(r) + "; " + expected);
        if (r == start) fail(c2, "found empty braces; " + expected);
        (void)open;
        split_words(start, r, start_col, true);
        col_ = c2 + 1;
        return r + 1;
    }

    std::string found_at(std::size_t r) const {
        if (r >= s_.size()) return "the end of the answer";
        int len = 1;
        decode(s_, r, len);
        return "'" + std::string(s_.substr(r, std::size_t(len))) + "'";
    }
};

}  // namespace

long ten_exponent(std::string_view literal) {
    const std::size_t e = literal.find_first_of("eE");
    if (e == std::string_view::npos) return 0;
    long v = 0;
    bool negative = false;
    for (std::size_t i = e + 1; i < literal.size(); ++i) {
        if (literal[i] == '-') negative = true;
        else if (literal[i] >= '0' && literal[i] <= '9') v = v * 10 + (literal[i] - '0');
    }
    return negative ? -v : v;
}

void lex(std::string_view text, const ReadLimits& limits, std::vector<Token>& out, DecimalUse& decimals) {
    out.clear();
    Lexer(text, limits, out, decimals).run();
}

std::string describe(const Token& t, std::string_view text) {
    if (t.kind == Tok::end) return "the end of the answer";
    std::string_view slice = text.substr(t.begin, t.end - t.begin);
    if (t.kind == Tok::number) return "the number '" + std::string(slice) + "'";
    return "'" + std::string(slice) + "'";
}

std::pair<GiNaC::numeric, int> literal_precision(std::string_view literal) {
    const std::size_t e = literal.find_first_of("eE");
    const std::string_view mantissa = literal.substr(0, e);
    const std::size_t point = mantissa.find('.');
    const std::size_t places = point == std::string_view::npos ? 0 : mantissa.size() - point - 1;
    GiNaC::numeric half = GiNaC::numeric(1, 2) / GiNaC::numeric(10).power(static_cast<long>(places));
    if (e != std::string_view::npos) half *= GiNaC::numeric(10).power(ten_exponent(literal));
    int digits = 0;  // from the first nonzero digit on, trailing zeros included
    bool started = false;
    for (char c : mantissa) {
        if (c < '0' || c > '9') continue;
        if (c != '0') started = true;
        if (started) ++digits;
    }
    return {half, std::max(digits, 1)};
}

const char* fn_name(Fn f) {
    switch (f) {
    case Fn::cos: return "cos";
    case Fn::sin: return "sin";
    case Fn::tan: return "tan";
    case Fn::atan: return "atan";
    case Fn::acos: return "acos";
    case Fn::asin: return "asin";
    case Fn::cis: return "cis";
    case Fn::exp: return "exp";
    }
    return "?";
}

}  // namespace hamilton::reading
