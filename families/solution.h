// A worked solution as data: the statement, the steps a lecturer writes, and the answers.
#pragma once

#include "algebra/format.h"
#include "algebra/value.h"
#include "families/scene.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hamilton {

/// Parameter name → value text, in the family's order, in the answer notations
/// (so a key can be re-solved from its parameters alone).
using Params = std::vector<std::pair<std::string, std::string>>;

/// One line of display mathematics: `lhs = rhs`; an empty lhs continues the chain
/// of the line above (printed aligned under its "=").
struct MathLine {
    Formula lhs;
    Formula rhs;
    std::string relation = "=";  ///< "=", "\\ne", … (LaTeX; printed as is in text, "\\ne" as "!=")
};

/// One step: a title ("Build q from the half angle", prose with inline math like a
/// statement), optional prose, display lines, and the named quantity it produces (the JSON `result`).
struct Step {
    Formula title;
    Formula note;                 ///< a sentence of reasoning (prose with inline math), may be empty
    std::vector<MathLine> lines;
    std::optional<Value> result;
};

/// The answer to the exercise, or to one of its parts ("A", "B", "C", "area").
struct PartAnswer {
    std::string part;  ///< empty for a single-answer exercise
    Value value;
    std::string symbol_latex = {};  ///< from the family's PartInfo (solve fills it in)
    std::string label_latex = {};
    /// Asked in steps (families/steps.h): the earlier parts this one is computed from.
    std::vector<std::string> depends = {};
    /// An angle asked in degrees (CONTRACT.md, "Angles asked in degrees"): shown in degrees
    /// everywhere (show_answer), marked `"unit": "deg"` in the key, and a bare number typed
    /// for it is read in degrees. The value stays in radians.
    bool degrees = false;
    /// When a rule makes other answers right too, the rule in a few words ("any unit axis", for
    /// the identity rotation's axis): the answer table says it beside the value shown, and the
    /// Moodle export, whose number fields hold one value, leaves the part's fields out.
    std::string rule = {};
};

/// How an answer is shown: its value, or for an angle asked in degrees the angle in degrees (170°).
Formula show_answer(const PartAnswer& a);

struct Solution {
    std::string family;
    Params params;
    Formula statement;               ///< prose with inline math: "Find \(pq\) where …"
    std::vector<Step> steps;
    std::vector<PartAnswer> answers;
    bool in_steps = false;           ///< asked as the family's chain of steps (`ask: steps`)
    /// Its diagram's geometry (families/scene.h), from the family's Figure; empty for none.
    SolutionFigure figure;

    /// The answer of a part ("" for the only one); throws std::out_of_range.
    const Value& answer(const std::string& part = "") const;
    /// The part itself (its unit and depends too); throws std::out_of_range as answer() does.
    const PartAnswer& part_answer(const std::string& part = "") const;
    bool has_parts() const { return !(answers.size() == 1 && answers[0].part.empty()); }
};

/// A step's display lines as the body of an align* environment: `lhs &= rhs \\ …`.
std::string display_latex(const Step& step);
/// A step's display lines in plain text, the relations aligned under each other
/// ("|q|^2 = …", "      = …"); "\ne" is written "!=".
std::vector<std::string> display_text(const Step& step);

/// Prose for a statement or note: escaped for LaTeX, kept as is for text.
Formula prose(const std::string& s);
/// Inline math inside prose: \( … \) in LaTeX.
Formula inline_math(const Formula& f);
/// Inline math written out twice: `text` as the plain renderings show it, in Unicode
/// ("|q|² = w² + x² + y² + z²"), and `latex` typeset in \( … \).
Formula inline_math(const std::string& text, const std::string& latex);

}  // namespace hamilton
