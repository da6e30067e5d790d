// The sheet spec: a teacher's YAML file read and checked into data, every mistake named by line and field.
#pragma once

#include "common/error.h"

#include "families/draw_rules.h"
#include "families/grading_options.h"
#include "families/solution.h"

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace hamilton {

class Family;

/// A spec that cannot be used. what() is one line: `spec.yaml:7: exercises[2].params.angle:
/// cannot read "12o deg" as an angle` (file, 1-based line, field path, reason); the line
/// and the field are left out when unknown (0 / empty). Indices in the field are 0-based.
class SpecError : public Error {
public:
    SpecError(std::string file, int line, std::string field, std::string reason);
    /// At a column too (1-based): `spec.yaml:7:18: exercises[0].ask: unknown name "x"`.
    SpecError(std::string file, int line, std::size_t column, std::string field, std::string reason);
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    std::size_t column() const { return column_; }
    const std::string& field() const { return field_; }
    const std::string& reason() const { return reason_; }
    bool names_its_place() const override { return true; }

private:
    std::string file_;
    int line_;
    std::size_t column_ = 0;
    std::string field_;
    std::string reason_;
};

/// One exercise of the spec. `params` holds only what the teacher fixed (in the family's
/// parameter order); the rest is drawn per variant.
struct ExerciseSpec {
    std::string id;
    const Family* family = nullptr;
    Params params;
    std::vector<int> param_lines;  ///< 1-based line of each fixed parameter, parallel to params
    GradingOptions grading;
    bool diagram = false;  ///< also draw the diagram on the problem sheet
    bool steps = false;    ///< `ask: steps`: the family's chain of steps as parts (families/steps.h)
    DrawRules draw;        ///< the `draw:` block alone; draw_rules() puts it over the family's defaults
    int draw_line = 0;     ///< line of `draw:` (0: none)
    int line = 0;          ///< 1-based line of the exercise in the spec (for messages)
    int params_line = 0;   ///< line of `params:` (or of the exercise when absent)
    int index = 0;         ///< 0-based position in `exercises`

    /// True when every required parameter is fixed: the exercise is the same in all variants.
    bool fully_fixed() const;
    /// What this exercise's draws keep to: the family's defaults with the `draw:` block over them.
    DrawRules draw_rules() const;
    /// "exercises[2]" / "exercises[2].params.angle": the field path used in messages.
    std::string field(const std::string& sub = "") const;
    /// The line of a fixed parameter, else of `params:`, else of the exercise.
    int line_of_param(const std::string& name) const;
};

/// The `serve:` block: how `hamilton serve` lets students answer (docs/SERVE.md). The
/// other commands read it (so one spec serves both) and ignore it.
struct ServeSpec {
    enum class Mode { assignment, practice };
    enum class Solutions { after_attempt, after_deadline, never };
    Mode mode = Mode::assignment;
    /// Attempts per question; nullopt: unlimited (the default in practice mode, else 3).
    std::optional<int> attempts = 3;
    /// Share of a question's points lost for each earlier attempt, in [0, 1].
    double penalty = 0;
    Solutions solutions = Solutions::after_attempt;
    /// Seconds since 1970-01-01T00:00:00Z; nullopt: no deadline.
    std::optional<std::int64_t> deadline;
    int line = 0;  ///< of the block, 0 when the spec has none
};

/// "assignment"/"practice", "after-attempt"/"after-deadline"/"never": the spec's own words.
const char* serve_mode_name(ServeSpec::Mode m);
const char* solutions_rule_name(ServeSpec::Solutions s);
/// Reads "2027-01-15T17:00:00Z" (UTC, seconds optional: "2027-01-15T17:00Z"); nullopt if not that form.
std::optional<std::int64_t> parse_utc_time(const std::string& text);
/// The inverse: "2027-01-15T17:00:00Z".
std::string format_utc_time(std::int64_t seconds);

struct SheetSpec {
    std::string file;    ///< the path as given, for messages
    std::string title;
    std::string course;  ///< may be empty
    std::uint64_t seed = 0;
    int variants = 1;
    std::vector<ExerciseSpec> exercises;
    ServeSpec serve;
};

/// Bounds that keep a hostile or mistaken spec cheap.
struct SpecLimits {
    static constexpr int max_variants = 500;
    static constexpr std::size_t max_exercises = 100;
    static constexpr std::size_t max_text = 200;        ///< characters of a parameter value, title, course
    static constexpr std::size_t max_id = 40;           ///< characters of an exercise id
    static constexpr std::size_t max_file_bytes = 1 << 20;
    static constexpr int max_attempts = 1000;           ///< serve.attempts
};

/// Overrides from the command line (--seed, --variants); they win over the spec's values.
struct SpecOverrides {
    std::optional<std::uint64_t> seed;
    std::optional<int> variants;
};

/// Reads and checks the spec text; `file` names it in messages. Fixed parameters are
/// checked by solving the exercise once (a ParamError becomes a SpecError on that
/// parameter's field). Throws SpecError, nothing else.
SheetSpec parse_spec(const std::string& text, const std::string& file, const SpecOverrides& overrides = {});

/// The same for a file on disk (unreadable file → SpecError without a line).
SheetSpec read_spec(const std::string& path, const SpecOverrides& overrides = {});

}  // namespace hamilton
