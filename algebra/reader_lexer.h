// The answer reader's lexer: UTF-8 text (plain, Unicode or LaTeX notation) into tokens.
// Internal to the reader (algebra/reader.cpp); see docs/NOTATION.md for what it reads.
#pragma once

#include "algebra/reader.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hamilton::reading {

enum class Tok : std::uint8_t {
    end,          ///< the end of the answer
    number,       ///< 12, 1.366, .5 (byte range in begin/end)
    plus, minus, times, divide, caret,
    open, close,  ///< aux: Bracket
    comma,
    unit,         ///< aux: 1 = i, 2 = j, 3 = k
    pi, euler,
    function,     ///< aux: Fn
    sqrt_sign,    ///< √, sqrt, \sqrt (latex = true: may take [n] and one-token arguments)
    root_sign,    ///< ∛, ∜: aux = the index
    frac,         ///< \frac, \dfrac, \tfrac
    degree,       ///< °, deg, ^\circ, \degree
    minute,       ///< ′, ', ^\prime
    second,       ///< ″, ''
    radian,       ///< rad, radians (read and ignored: angles are radians anyway)
    superscript,  ///< ², ³, ⁻¹ …: the integer in value
    vulgar,       ///< ½, ⅔, ⅞ …: aux = the numerator, value = the denominator
    angle_sign,   ///< ∠: r∠θ is the polar form r cis θ
};

enum class Fn : std::uint8_t { cos, sin, tan, atan, cis, exp, acos, asin };

/// The exponent of ten of a number literal's text ("5.1e-2" → -2), 0 if it has none.
long ten_exponent(std::string_view literal);
/// A decimal literal's half unit of its last stated digit (1.366 → 0.0005, 1.00e400 →
/// 0.005·10^400) and its significant figures (leading zeros don't count, trailing ones do).
std::pair<GiNaC::numeric, int> literal_precision(std::string_view literal);
/// The plain name of a function ("atan"), for messages and the echo.
const char* fn_name(Fn f);
enum class Bracket : std::uint8_t { paren, square, brace };

struct Token {
    Tok kind = Tok::end;
    std::uint8_t aux = 0;
    bool latex = false;
    std::uint32_t column = 0;            ///< 1-based, in code points
    std::uint32_t begin = 0, end = 0;    ///< byte range in the text
    std::int32_t value = 0;              ///< superscript exponent
};

/// Tokens of text, ending with a Tok::end token; records the decimals met in `decimals`.
/// Strips a label prefix ("A' = ", "r′=", "z = "). Throws ReadError.
void lex(std::string_view text, const ReadLimits& limits, std::vector<Token>& out, DecimalUse& decimals);

/// "the number '12'", "')'", "the end of the answer": a token as an error message names it.
std::string describe(const Token& t, std::string_view text);

}  // namespace hamilton::reading
