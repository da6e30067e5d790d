// The LaTeX of diagram labels and captions as Unicode text, for pictures drawn without TeX (SVG).
#pragma once

#include <string>
#include <vector>

namespace hamilton {

/// A piece of text in one style: italic for a variable (z, θ), upright for the rest; set
/// as a subscript or superscript (w₀, z⁵, the prime of P′) or on the line.
struct TextRun {
    enum class Script : unsigned char { none, sub, super };
    std::string text;
    bool italic = false;
    Script script = Script::none;
};

/// LaTeX maths as the diagrams write it, in Unicode: "\frac{5\pi}{6}" → "5π/6",
/// "3\sqrt{2}" → "3√2", "w_{0}" → "w" and a subscript "0", "z^{5}" → "z" and a superscript
/// "5", "120^\circ" → "120" and a superscript "∘" (plain: "120°"), "\vec n" → "n⃗", "z'" → "z" and a superscript "′", "-" → "−";
/// Latin and Greek letters italic (π upright), numbers and operators upright. A fraction followed by a factor is bracketed ("(√3/2)i"), and so is
/// a numerator, denominator or radicand of more than one term. Unknown commands print
/// their names; braces and \left, \right vanish. Never throws.
std::vector<TextRun> unicode_math(const std::string& latex);

/// Prose with \( … \) maths, as captions are written: the prose upright, the maths as
/// unicode_math.
std::vector<TextRun> unicode_prose(const std::string& prose);

/// The runs' text joined, styles dropped, scripts written with Unicode's sub- and
/// superscript characters where it has them all ("w₀", "z¹²", "P′"), else "z^(ab)".
std::string plain_text(const std::vector<TextRun>& runs);

}  // namespace hamilton
