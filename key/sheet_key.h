// The answer key as a typed value: what `generate` writes as key.json and `grade`, `serve`
// and the Moodle export read (CONTRACT.md, "hamilton-key/1"), with its one writer and its
// one reader of the JSON. generate and serve hand it to the grader in memory.
#pragma once

#include "common/error.h"
#include "families/family.h"
#include "families/grading_options.h"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hamilton {

/// The key or the submissions file cannot be used at all: a one-line message naming the file
/// and the field or line ("key.json: variants[0].questions[2].family: unknown family \"x\"").
/// The CLI maps it to exit status 2.
class InputError : public Error {
public:
    explicit InputError(const std::string& message) : Error(message, Status::usage) {}
    /// The key's way of saying it: "key.json: variants[0].questions[2].family: what".
    static InputError in_key(const std::string& file, const std::string& field, const std::string& what) {
        return InputError(file + ": " + field + ": " + what);
    }
};

/// A student of a key made with --roster, and their personal variant.
struct KeyStudent {
    std::string id;
    std::string name;
    std::string email;  ///< the roster's, when it has the column (for an LMS that maps by email)
    long variant = 0;
};

struct SheetKey {
    /// One part of a question (the only one, named "", for a single answer).
    struct Part {
        PartAnswer answer;             ///< its name (answer.part), and its exact value when `known`
        bool known = true;             ///< false: the key gives no value of the part's kind; solve
        std::optional<double> points;  ///< the part's own points; else an equal share of the question's
    };
    struct Question {
        std::string id;
        std::string where;             ///< "variants[0].questions[2]", for messages
        const Family* family = nullptr;  ///< nullptr: graded against its answers alone
        Params params;
        GradingOptions options;        ///< options.points: the whole question's
        bool steps = false;            ///< asked in steps (`ask: steps`): each part lists its depends
        bool single = true;            ///< one `answer`, else `parts`
        std::vector<Part> parts;
    };
    struct Variant {
        long number = 0;
        std::vector<Question> questions;
    };

    std::string title;
    std::optional<std::uint64_t> seed;
    std::vector<Variant> variants;
    std::vector<KeyStudent> students;  ///< the roster, in class order (empty without one)
};

/// key.json's object: the one writer.
nlohmann::ordered_json key_json(const SheetKey& key);

/// A key object read and checked field by field, its grading options by the one reader of
/// options (families/grading_options.h); `file` names it in messages. The one reader.
/// Throws InputError ("file: field: what").
SheetKey read_key(const nlohmann::ordered_json& json, const std::string& file);

/// A JSON value as the text a teacher would write it: a string as it is, a number or a
/// boolean as JSON writes it (0.001, true). Params, components and grading options are
/// read from this text.
std::string json_text(const nlohmann::ordered_json& v);

/// {"kind", "components", "text", "latex"} of one value.
nlohmann::ordered_json value_json(const Value& v);

/// The answers of an exercise as the key and `solve --json` write them: {"answer": …} for a
/// single one, else {"parts": {…}}, each part with its depends when asked in steps; an angle
/// asked in degrees written in degrees and marked "unit": "deg".
void add_answers_json(const std::vector<PartAnswer>& answers, bool single, bool in_steps, nlohmann::ordered_json& into);
/// The same for a solution's answers.
void add_answers_json(const Solution& s, nlohmann::ordered_json& into);

}  // namespace hamilton
