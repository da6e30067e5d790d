// A sheet as a Moodle XML quiz: one Cloze question per exercise and variant, in a category per exercise.
#pragma once

#include "common/atomic_file.h"

#include "generator/sheet.h"

#include <filesystem>
#include <string>
#include <vector>

namespace hamilton {

/// Significant digits of the decimals written into the NUMERICAL sub-answers.
constexpr int kMoodleDigits = 10;

/// The tolerance used when the spec does not give one (auto, exact, or numeric without
/// `tolerance:`): 0.001·max(1, |value|), absolute, as CONTRACT.md's numeric default.
double moodle_default_tolerance(double value);

/// One numeric field of a Cloze question: one component of one answer.
struct MoodleField {
    std::string part;            ///< "" for a single-answer exercise, else "A", "area", …
    std::size_t component = 0;   ///< index into the answer's Value::components
    std::string label;           ///< "w", "x", "re", "r", "theta", "m11", …
    double value = 0;            ///< the exact component, evaluated
    double tolerance = 0;        ///< absolute
    bool stated_sign = false;    ///< a rotation's quaternion, entered as the ±q the question states (w > 0)
};

/// The fields of one exercise in the order they appear in the question: parts in the
/// solution's order, components in the kind's order (CONTRACT.md: quaternion w x y z,
/// complex re im, polar r theta, point x y z, matrix row by row).
std::vector<MoodleField> moodle_fields(const Sheet& sheet, const Exercise& e);

/// A plain decimal with `significant` significant digits, no exponent, no trailing
/// zeros, no "+": what Moodle's NUMERICAL accepts ("-0.5", "1.366025404", "12", "0").
/// Throws std::runtime_error for a value that is not finite.
std::string moodle_decimal(double x, int significant = kMoodleDigits);

/// One Cloze sub-answer: "{1:NUMERICAL:=2.5:0.0025}" (weight 1).
std::string cloze_numerical(double value, double tolerance);

/// The category of an exercise: "$course$/<title>/<exercise id>", each name with "/"
/// escaped as "//" (Moodle's category path syntax).
std::string moodle_category(const Sheet& sheet, const ExerciseSpec& ex);

/// The question's name: "c1 (complex.add), variant 2".
std::string moodle_question_name(const Sheet& sheet, const Exercise& e, int variant);

/// The question text (HTML with \( … \) TeX and the Cloze sub-answers).
std::string moodle_question_html(const Sheet& sheet, const Exercise& e);

/// The worked solution as HTML with TeX (\( … \) inline, \[ \begin{aligned} … \] display),
/// followed by the decimals the quiz marks against.
std::string moodle_feedback_html(const Sheet& sheet, const Exercise& e);

/// Prose with inline math (a Solution's statement or a step's note) as HTML: pure prose
/// keeps its Unicode, escaped for HTML; LaTeX text-mode escapes are undone and math
/// stays TeX inside \( … \).
std::string formula_html(const Formula& f);

/// The whole quiz: <quiz>, then for each exercise of the spec a category question and
/// one Cloze question per variant. Throws std::runtime_error if a value cannot be
/// evaluated to a finite decimal.
std::string moodle_quiz_xml(const Sheet& sheet);

/// Writes the file completely to a temporary file in the same directory (created if
/// missing), then renames it over `path`: no partial file, an old file stays intact on
/// failure. Throws std::runtime_error naming the file.


}  // namespace hamilton
