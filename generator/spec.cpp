// Reading the YAML sheet spec with yaml-cpp; every error names the file, the line and the field.
#include "generator/spec.h"

#include "generator/spec_reader.h"

#include "families/family.h"
#include "families/random.h"
#include "families/steps.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace hamilton {

namespace {

std::string join_message(const std::string& file, int line, std::size_t column, const std::string& field,
                         const std::string& reason) {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    if (line > 0 && column > 0) s += ":" + std::to_string(column);
    s += ": ";
    if (!field.empty()) s += field + ": ";
    return s + reason;
}

}  // namespace

SpecError::SpecError(std::string file, int line, std::string field, std::string reason)
    : SpecError(std::move(file), line, 0, std::move(field), std::move(reason)) {}

SpecError::SpecError(std::string file, int line, std::size_t column, std::string field, std::string reason)
    : Error(join_message(file, line, column, field, reason), Status::usage),
      file_(std::move(file)),
      line_(line),
      column_(column),
      field_(std::move(field)),
      reason_(std::move(reason)) {}

DrawRules ExerciseSpec::draw_rules() const { return family->draw_rules().overridden_by(draw); }

bool ExerciseSpec::fully_fixed() const {
    for (const auto& p : family->params()) {
        if (!p.default_text.empty()) continue;
        const bool given = std::any_of(params.begin(), params.end(), [&](const auto& kv) { return kv.first == p.name; });
        if (!given) return false;
    }
    return true;
}

std::string ExerciseSpec::field(const std::string& sub) const {
    std::string f = "exercises[" + std::to_string(index) + "]";
    if (!sub.empty()) f += "." + sub;
    return f;
}

int ExerciseSpec::line_of_param(const std::string& name) const {
    for (std::size_t i = 0; i < params.size(); ++i)
        if (params[i].first == name && i < param_lines.size()) return param_lines[i];
    return params_line > 0 ? params_line : line;
}

namespace {

using spec_reading::Reader;

bool valid_id(const std::string& id) {
    return !id.empty() && std::all_of(id.begin(), id.end(), [](unsigned char c) {
        return std::isalnum(c) || c == '_' || c == '-';
    });
}

/// A parameter value: a scalar as written, or a list of scalars as a tuple "(1, 2, 3)".
std::string param_text(const Reader& r, const YAML::Node& v, const std::string& field, int line) {
    if (v.IsSequence()) {
        if (v.size() == 0 || v.size() > 9) r.fail(line, field, "a list value must have 1 to 9 entries");
        std::string s = "(";
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (i) s += ", ";
            s += r.scalar(v[i], field, "a number");
        }
        s += ")";
        if (s.size() > SpecLimits::max_text) r.fail(line, field, "is too long");
        return s;
    }
    if (!v.IsDefined() || v.IsNull()) r.fail(line, field, "is empty; give a value or leave the parameter out to draw it");
    const std::string s = r.scalar(v, field, "a value");
    if (s.find_first_not_of(" \t") == std::string::npos)
        r.fail(line, field, "is empty; give a value or leave the parameter out to draw it");
    return s;
}

/// One grading option of an exercise (in `grading:` or beside it), read by the one reader
/// of options (families/grading_options.h).
void set_option(const Reader& r, const YAML::Node& v, ExerciseSpec& ex, const std::string& field, const std::string& name) {
    const std::string sub = field + "." + name;
    if (auto why = set_grading_option(ex.grading, name, r.scalar(v, sub, "a value"))) r.fail(r.value_line(name, v), sub, *why);
}

void read_grading(const Reader& r, const YAML::Node& g, ExerciseSpec& ex, const std::string& field,
                  int& tolerance_line) {
    if (!g.IsMap()) r.fail(g, field, "expected a mapping such as {mode: numeric, tolerance: 0.001}");
    for (const auto& [name, v] : r.entries(g, field, {"mode", "tolerance", "partial", "points", "form"}, "grading option")) {
        set_option(r, v, ex, field, name);
        if (name == "tolerance") tolerance_line = r.value_line(name, v);
    }
}

/// The `serve:` block (docs/SERVE.md): mode, attempts, penalty, solutions, deadline.
ServeSpec read_serve(const Reader& r, const YAML::Node& node, int line) {
    ServeSpec s;
    s.line = line;
    if (!node.IsMap()) r.fail(line, "serve", "expected a mapping such as {mode: assignment, attempts: 3}");
    bool attempts_given = false;
    for (const auto& [name, v] :
         r.entries(node, "serve", {"mode", "attempts", "penalty", "solutions", "deadline"}, "serve option")) {
        const std::string sub = "serve." + name;
        const int at = r.value_line(name, v);
        if (name == "mode") {
            const std::string m = r.scalar(v, sub, "assignment or practice");
            if (m == "assignment") s.mode = ServeSpec::Mode::assignment;
            else if (m == "practice") s.mode = ServeSpec::Mode::practice;
            else r.fail(at, sub, "\"" + m + "\" is not a mode; expected assignment or practice");
        } else if (name == "attempts") {
            attempts_given = true;
            const std::string a = r.scalar(v, sub, "a number of attempts or unlimited");
            if (a == "unlimited") {
                s.attempts.reset();
                continue;
            }
            const std::uint64_t n = r.unsigned_integer(v, sub);
            if (n < 1 || n > static_cast<std::uint64_t>(SpecLimits::max_attempts))
                r.fail(at, sub, "must be between 1 and " + std::to_string(SpecLimits::max_attempts) + ", or unlimited");
            s.attempts = static_cast<int>(n);
        } else if (name == "penalty") {
            const double p = r.number(v, sub);
            if (!(p >= 0 && p <= 1)) r.fail(at, sub, "must be between 0 and 1 (the share of the points lost per attempt)");
            s.penalty = p;
        } else if (name == "solutions") {
            const std::string w = r.scalar(v, sub, "after-attempt, after-deadline or never");
            if (w == "after-attempt") s.solutions = ServeSpec::Solutions::after_attempt;
            else if (w == "after-deadline") s.solutions = ServeSpec::Solutions::after_deadline;
            else if (w == "never") s.solutions = ServeSpec::Solutions::never;
            else r.fail(at, sub, "\"" + w + "\" is not a solutions rule; expected after-attempt, after-deadline or never");
        } else if (name == "deadline") {
            const std::string d = r.scalar(v, sub, "a UTC time such as 2027-01-15T17:00:00Z");
            s.deadline = parse_utc_time(d);
            if (!s.deadline) r.fail(at, sub, "\"" + d + "\" is not a UTC time such as 2027-01-15T17:00:00Z");
        }
    }
    if (!attempts_given && s.mode == ServeSpec::Mode::practice) s.attempts.reset();
    if (s.solutions == ServeSpec::Solutions::after_deadline && !s.deadline)
        r.fail(line, "serve.solutions", "after-deadline needs a deadline (serve.deadline)");
    return s;
}

/// `n: [3, 6]`: two whole numbers from -12 to 12, the first not above the second.
std::pair<long, long> read_n_range(const Reader& r, const YAML::Node& v, const std::string& field) {
    const std::string expected = "expected a range of two whole numbers such as [3, 6]";
    if (!v.IsSequence() || v.size() != 2) r.fail(v, field, expected);
    long ends[2];
    for (std::size_t k = 0; k < 2; ++k) {
        const std::string s = r.scalar(v[k], field, "a whole number");
        const bool digits = s.size() >= 1 && s.size() <= 3 &&
                            std::all_of(s.begin() + (s[0] == '-' ? 1 : 0), s.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
                            s != "-";
        if (!digits || std::abs(std::stol(s)) > 12) r.fail(v, field, "\"" + s + "\" is not a whole number from -12 to 12");
        ends[k] = std::stol(s);
    }
    if (ends[0] > ends[1]) r.fail(v, field, "the range [" + std::to_string(ends[0]) + ", " + std::to_string(ends[1]) + "] is empty");
    return {ends[0], ends[1]};
}

/// A `draw:` block: {on_axis: false, zero_components: false, max_denominator: 30, max_answer_length: 60}.
DrawRules read_draw_rules(const Reader& r, const YAML::Node& node, const std::string& field) {
    if (!node.IsMap()) r.fail(node, field, "expected a mapping such as {on_axis: false, max_denominator: 30}");
    DrawRules rules;
    const auto bound = [&](const YAML::Node& v, const std::string& sub) {
        const std::string range = "a whole number from 1 to " + std::to_string(kMaxDrawBound);
        const std::uint64_t n = r.unsigned_integer(v, sub, range);
        if (n < 1 || n > static_cast<std::uint64_t>(kMaxDrawBound)) r.fail(v, sub, "must be " + range);
        return static_cast<long>(n);
    };
    for (const auto& [name, v] : r.entries(node, field,
                                           {"on_axis", "zero_components", "max_denominator", "max_answer_length", "balance", "n"},
                                           "draw rule")) {
        const std::string sub = field + "." + name;
        if (name == "on_axis") rules.on_axis = r.boolean(v, sub);
        else if (name == "zero_components") rules.zero_components = r.boolean(v, sub);
        else if (name == "max_denominator") rules.max_denominator = bound(v, sub);
        else if (name == "balance") rules.balance = r.boolean(v, sub);
        else if (name == "n") rules.n_range = read_n_range(r, v, sub);
        else rules.max_answer_length = bound(v, sub);
    }
    return rules;
}

/// `n: [a, b]` needs a family that shares n across variants, an n the sheet leaves to the
/// draw, and ends the family can solve (complex.roots needs n ≥ 2).
void check_n_range(const Reader& r, const ExerciseSpec& ex) {
    const std::string family(ex.family->name()), field = ex.field("draw.n");
    if (!ex.family->draw_rules().shares("n")) r.fail(ex.draw_line, field, family + " draws no n for the whole exercise");
    for (const auto& [k, v] : ex.params)
        if (k == "n") r.fail(ex.draw_line, field, "n is fixed in params; give either params.n or draw.n");
    for (long end : {ex.draw.n_range->first, ex.draw.n_range->second}) {
        Rng rng(0);
        Params ps = ex.family->draw(rng);
        for (auto& [k, v] : ps)
            if (k == "n") v = std::to_string(end);
        try {
            ex.family->solve(ps);
        } catch (const ParamError& e) {
            if (e.param() == "n") r.fail(ex.draw_line, field, e.what());
        }
    }
}

/// A rule that could never reject anything is a mistake in the spec, not a silent no-op.
void check_draw_rules(const Reader& r, const ExerciseSpec& ex) {
    const auto has_param = [&](std::initializer_list<ParamType> types) {
        for (const ParamInfo& p : ex.family->params())
            if (std::find(types.begin(), types.end(), p.type) != types.end()) return true;
        return false;
    };
    const std::string family(ex.family->name());
    if (ex.draw.on_axis && !has_param({ParamType::complex}))
        r.fail(ex.draw_line, ex.field("draw.on_axis"), family + " draws no complex number");
    if (ex.draw.zero_components && !has_param({ParamType::complex, ParamType::quaternion, ParamType::point}))
        r.fail(ex.draw_line, ex.field("draw.zero_components"), family + " draws no complex number, quaternion or point");
    if (ex.draw.n_range) check_n_range(r, ex);
}

/// "rotation.point, rotation.compose, …": the families that can be asked in steps.
std::string families_in_steps() {
    std::string out;
    for (const Family* f : all_families())
        if (!f->steps().empty()) out += (out.empty() ? "" : ", ") + std::string(f->name());
    return out;
}

/// The family of that name, or a failure that suggests the nearest name.
const Family* family_named(const Reader& r, const std::string& family, int line, const std::string& field) {
    if (const Family* f = find_family(family)) return f;
    std::vector<std::string> names;
    for (const Family* f : all_families()) names.emplace_back(f->name());
    std::string reason = "unknown family \"" + family + "\"";
    const std::string near = nearest_name(family, names);
    reason += near.empty() ? " (hamilton families lists them)" : " (did you mean " + near + "?)";
    r.fail(line, field, reason);
}

/// An exercise's fixed parameters, in the family's order, so the key reads the same however
/// the spec was written.
void read_params(const Reader& r, const YAML::Node& params, ExerciseSpec& ex, const std::string& field) {
    if (!params.IsMap()) r.fail(ex.params_line, field, "expected a mapping such as {z: \"3+4i\"}");
    std::vector<std::string> names;
    for (const auto& p : ex.family->params()) names.push_back(p.name);
    const std::vector<std::pair<std::string, YAML::Node>> given =
        r.entries(params, field, names, "parameter of " + std::string(ex.family->name()));
    for (const auto& name : names)
        for (const auto& [n, v] : given) {
            if (n != name) continue;
            const int line = r.value_line(n, v);
            ex.params.emplace_back(n, param_text(r, v, field + "." + n, line));
            ex.param_lines.push_back(line);
        }
}

/// A teacher's exercise: expressions instead of a family (CONTRACT.md, "Exercises a teacher
/// writes"). `family_line`: the line of a family given as well (0: none).
void read_expressions(const Reader& r, const spec_reading::ExpressionFields& expressions, ExerciseSpec& ex, int family_line,
                      int ask_line) {
    const std::string field = ex.field();
    if (family_line && expressions.ask && !expressions.given && !expressions.parts)
        r.fail(ask_line, field + ".ask", "\"" + expressions.ask->Scalar() + "\" is not a way to ask a family; expected steps or answer");
    if (family_line) r.fail(family_line, field + ".family", "an exercise has a family or expressions (given, ask, parts), not both");
    if (ex.params_line) r.fail(ex.params_line, field + ".params", "params are a family's; a teacher's exercise names its values in given");
    if (ex.steps) r.fail(ask_line, field + ".ask", "ask: steps is for a family; a teacher's exercise in steps lists its parts");
    spec_reading::read_expression_exercise(r, expressions, ex);
}

/// The exercise's family, by name.
const Family* named_family(const Reader& r, const ExerciseSpec& ex, const YAML::Node* family_node, int family_line, int ask_line,
                           const spec_reading::ExpressionFields& expressions) {
    const std::string field = ex.field();
    if (expressions.statement)
        r.fail(Reader::line_of(*expressions.statement), field + ".statement",
               "a statement is for a teacher's exercise (given, ask, parts); a family writes its own");
    if (!family_node) r.fail(ex.line, field, "has no family (hamilton families lists them), or ask: \"…\" with given values");
    const std::string family = r.scalar(*family_node, field + ".family", "a family name");
    const Family* f = family_named(r, family, family_line, field + ".family");
    if (ex.steps && f->steps().empty())
        r.fail(ask_line, field + ".ask", family + " has no chain of steps; ask: steps is for " + families_in_steps());
    return f;
}

/// The lines of the options check_asked looks at (0: not given).
struct AskedLines {
    int diagram = 0, follow = 0, credit = 0;
};

/// The options that only some exercises can take: a diagram, follow-through and its credit.
void check_asked(const Reader& r, const ExerciseSpec& ex, bool written, AskedLines at) {
    const std::string field = ex.field();
    // a family without a picture ignores diagram: true (a sheet may ask it of every exercise);
    // a teacher's own exercise says why it has none
    if (written && ex.diagram && !has_diagram(*ex.family))
        r.fail(at.diagram, field + ".diagram",
               "this exercise draws no diagram: one is drawn where given points are turned by rotate(r, u, t), "
               "rotate(r, rotor(u, t)) or rotate(r, q) with q = rotor(u, t) an earlier part");
    if (ex.grading.follow_through && !ex.steps)
        r.fail(at.follow, field + ".follow-through",
               written ? "follow-through needs parts (the parts it follows)" : "follow-through needs ask: steps (the parts it follows)");
    if (at.credit && !ex.grading.follow_through)
        r.fail(at.credit, field + ".follow-through-credit", "a follow-through credit needs follow-through: true");
}

ExerciseSpec read_exercise(const Reader& r, const YAML::Node& node, int index, std::set<std::string>& ids,
                           std::map<std::string, int>& id_lines) {
    ExerciseSpec ex;
    ex.index = index;
    ex.line = Reader::line_of(node);
    const std::string field = ex.field();
    if (!node.IsMap()) r.fail(node, field, "expected a mapping with id, family and optionally params, grading, points");

    YAML::Node id_node, family_node, params_node, grading_node;
    spec_reading::ExpressionFields expressions;
    bool have_id = false, have_family = false;
    int id_line = ex.line, family_line = ex.line;
    int tolerance_line = 0, ask_line = 0, follow_line = 0, credit_line = 0, diagram_line = 0;
    for (const auto& [name, v] : r.entries(node, field,
                                           {"id", "family", "params", "grading", "points", "partial", "diagram", "ask",
                                            "follow-through", "follow-through-credit", "draw", "given", "parts", "statement"},
                                           "exercise field")) {
        const int line = r.value_line(name, v);
        if (name == "id") id_node = v, id_line = line, have_id = true;
        else if (name == "family") family_node = v, family_line = line, have_family = true;
        else if (name == "params") params_node = v, ex.params_line = line;
        else if (name == "grading") grading_node = v;
        else if (name == "points" || name == "partial") {
            set_option(r, v, ex, field, name);
        } else if (name == "draw") {
            ex.draw = read_draw_rules(r, v, field + ".draw");
            ex.draw_line = line;
        } else if (name == "diagram") {
            ex.diagram = r.boolean(v, field + ".diagram");
            diagram_line = line;
        } else if (name == "ask") {
            // steps or answer for a family; any other text is a teacher's expression
            const bool way = v.IsScalar() && (v.Scalar() == "steps" || v.Scalar() == "answer");
            if (way) ex.steps = v.Scalar() == "steps";
            else expressions.ask = v;
            ask_line = line;
        } else if (name == "given") {
            expressions.given = v;
        } else if (name == "parts") {
            expressions.parts = v;
        } else if (name == "statement") {
            expressions.statement = v;
        } else if (name == "follow-through") {
            // true, false, or normalise: follow through from q/|q| for a q that is not unit
            set_option(r, v, ex, field, name);
            follow_line = line;
        } else if (name == "follow-through-credit") {
            set_option(r, v, ex, field, name);
            credit_line = line;
        }
    }

    if (!have_id) r.fail(ex.line, field, "has no id (give each exercise an id such as q1)");
    ex.id = r.scalar(id_node, field + ".id", "an id");
    if (ex.id.size() > SpecLimits::max_id)
        r.fail(id_line, field + ".id", "is longer than " + std::to_string(SpecLimits::max_id) + " characters");
    if (!valid_id(ex.id))
        r.fail(id_line, field + ".id", "\"" + ex.id + "\" is not a valid id; use letters, digits, _ and - only");
    if (!ids.insert(ex.id).second)
        r.fail(id_line, field + ".id",
               "duplicate id \"" + ex.id + "\" (already used at line " + std::to_string(id_lines[ex.id]) + ")");
    id_lines[ex.id] = id_line;

    const bool written = expressions.given || expressions.ask || expressions.parts;
    if (written) read_expressions(r, expressions, ex, have_family ? family_line : 0, ask_line);
    else ex.family = named_family(r, ex, have_family ? &family_node : nullptr, family_line, ask_line, expressions);
    check_asked(r, ex, written, {diagram_line, follow_line, credit_line});

    if (grading_node.IsDefined() && !grading_node.IsNull())
        read_grading(r, grading_node, ex, field + ".grading", tolerance_line);
    if (ex.grading.tolerance && ex.grading.mode != GradingMode::numeric)
        r.fail(tolerance_line, field + ".grading.tolerance", "a tolerance needs mode: numeric");

    if (params_node.IsDefined() && !params_node.IsNull()) read_params(r, params_node, ex, field + ".params");
    if (ex.draw_line) check_draw_rules(r, ex);  // after params: draw.n is refused beside params.n
    return ex;
}

/// Solves a fully fixed exercise once, so a bad value is reported here with its line.
void check_fixed(const Reader& r, const ExerciseSpec& ex) {
    if (!ex.fully_fixed()) return;
    if (ex.draw_line)
        r.fail(ex.draw_line, ex.field("draw"), "every parameter is fixed, so nothing is drawn; leave draw: out");
    try {
        (void)(ex.steps ? solve_in_steps(*ex.family, ex.params) : ex.family->solve(ex.params));
    } catch (const ParamError& e) {
        const bool known = std::any_of(ex.params.begin(), ex.params.end(), [&](const auto& kv) { return kv.first == e.param(); });
        r.fail(ex.line_of_param(e.param()), ex.field(known ? "params." + e.param() : "params"), e.what());
    } catch (const std::exception& e) {
        r.fail(ex.params_line > 0 ? ex.params_line : ex.line, ex.field("params"),
               std::string("cannot solve this exercise: ") + e.what());
    }
}

}  // namespace

SheetSpec parse_spec(const std::string& text, const std::string& file, const SpecOverrides& overrides) {
    Reader r(file);
    if (text.size() > SpecLimits::max_file_bytes) r.fail(0, "", "the spec is larger than 1 MiB");
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        // e.msg is yaml-cpp's sentence without its "yaml-cpp: error at line…" prefix
        r.fail(e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "YAML syntax error: " + e.msg);
    }

    SheetSpec spec;
    spec.file = file;
    try {
        if (!root.IsDefined() || root.IsNull()) r.fail(0, "", "the spec is empty; it needs title, seed and exercises");
        if (!root.IsMap()) r.fail(root, "", "the spec must be a mapping with title, seed, variants and exercises");

        YAML::Node exercises;
        bool have_title = false, have_seed = false;
        int exercises_line = 0;
        for (const auto& [name, v] :
             r.entries(root, "", {"title", "course", "seed", "variants", "exercises", "serve"}, "field")) {
            const int line = r.value_line(name, v);
            if (name == "title") {
                spec.title = r.scalar(v, "title");
                have_title = true;
            } else if (name == "course") {
                if (!v.IsNull()) spec.course = r.scalar(v, "course");
            } else if (name == "seed") {
                spec.seed = r.unsigned_integer(v, "seed");
                have_seed = true;
            } else if (name == "variants") {
                const std::uint64_t n = r.unsigned_integer(v, "variants");
                if (n < 1 || n > static_cast<std::uint64_t>(SpecLimits::max_variants))
                    r.fail(line, "variants", "must be between 1 and " + std::to_string(SpecLimits::max_variants));
                spec.variants = static_cast<int>(n);
            } else if (name == "exercises") {
                exercises = v;
                exercises_line = line;
            } else if (name == "serve") {
                if (!v.IsNull()) spec.serve = read_serve(r, v, line);
            }
        }
        if (!have_title) r.fail(0, "title", "missing; give the sheet a title");
        if (!have_seed && !overrides.seed) r.fail(0, "seed", "missing; give seed: N in the spec or --seed N");
        if (overrides.seed) spec.seed = *overrides.seed;
        if (overrides.variants) {
            if (*overrides.variants < 1 || *overrides.variants > SpecLimits::max_variants)
                throw SpecError(file, 0, "--variants", "must be between 1 and " + std::to_string(SpecLimits::max_variants));
            spec.variants = *overrides.variants;
        }
        if (!exercises.IsDefined() || exercises.IsNull()) r.fail(exercises_line, "exercises", "missing; list at least one exercise");
        if (!exercises.IsSequence()) r.fail(exercises_line, "exercises", "expected a list of exercises (each starting with \"- id: …\")");
        if (exercises.size() == 0) r.fail(exercises_line, "exercises", "is empty; list at least one exercise");
        if (exercises.size() > SpecLimits::max_exercises)
            r.fail(exercises_line, "exercises",
                   "has " + std::to_string(exercises.size()) + " entries; at most " +
                       std::to_string(SpecLimits::max_exercises) + " are allowed");

        std::set<std::string> ids;
        std::map<std::string, int> id_lines;
        for (std::size_t i = 0; i < exercises.size(); ++i) {
            ExerciseSpec ex = read_exercise(r, exercises[i], static_cast<int>(i), ids, id_lines);
            if (ex.line == 0) ex.line = exercises_line;
            check_fixed(r, ex);
            spec.exercises.push_back(std::move(ex));
        }
    } catch (const YAML::Exception& e) {
        // a conversion yaml-cpp refused (should not happen: we read scalars as text)
        r.fail(e.mark.line >= 0 ? e.mark.line + 1 : 0, "", e.msg);
    }
    return spec;
}

const char* serve_mode_name(ServeSpec::Mode m) { return m == ServeSpec::Mode::practice ? "practice" : "assignment"; }

const char* solutions_rule_name(ServeSpec::Solutions s) {
    switch (s) {
        case ServeSpec::Solutions::after_deadline: return "after-deadline";
        case ServeSpec::Solutions::never: return "never";
        default: return "after-attempt";
    }
}

namespace {

/// Days from 1970-01-01 to y-m-d in the proleptic Gregorian calendar (H. Hinnant's days_from_civil).
std::int64_t days_from_civil(std::int64_t y, unsigned m, unsigned d) {
    y -= m <= 2;
    const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
    const unsigned yoe = static_cast<unsigned>(y - era * 400);
    const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
    const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

bool leap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

}  // namespace

std::optional<std::int64_t> parse_utc_time(const std::string& t) {
    int y = 0, mo = 0, d = 0, h = 0, mi = 0, sec = 0;
    const auto digits = [&](std::size_t at, std::size_t n, int& out) {
        if (at + n > t.size()) return false;
        out = 0;
        for (std::size_t i = at; i < at + n; ++i) {
            if (!std::isdigit(static_cast<unsigned char>(t[i]))) return false;
            out = out * 10 + (t[i] - '0');
        }
        return true;
    };
    // YYYY-MM-DDTHH:MM[:SS]Z
    if (!(digits(0, 4, y) && t.size() > 4 && t[4] == '-' && digits(5, 2, mo) && t.size() > 7 && t[7] == '-' &&
          digits(8, 2, d) && t.size() > 10 && (t[10] == 'T' || t[10] == 't') && digits(11, 2, h) && t.size() > 13 &&
          t[13] == ':' && digits(14, 2, mi)))
        return std::nullopt;
    std::size_t at = 16;
    if (at < t.size() && t[at] == ':') {
        if (!digits(at + 1, 2, sec)) return std::nullopt;
        at += 3;
    }
    if (at + 1 != t.size() || (t[at] != 'Z' && t[at] != 'z')) return std::nullopt;
    static constexpr int month_days[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    if (mo < 1 || mo > 12 || d < 1 || d > month_days[mo - 1] + (mo == 2 && leap(y) ? 1 : 0) || h > 23 || mi > 59 || sec > 59)
        return std::nullopt;
    return days_from_civil(y, static_cast<unsigned>(mo), static_cast<unsigned>(d)) * 86400 + h * 3600 + mi * 60 + sec;
}

std::string format_utc_time(std::int64_t seconds) {
    std::int64_t days = seconds >= 0 ? seconds / 86400 : -((-seconds + 86399) / 86400);
    const std::int64_t rem = seconds - days * 86400;
    // civil_from_days (H. Hinnant)
    days += 719468;
    const std::int64_t era = (days >= 0 ? days : days - 146096) / 146097;
    const unsigned doe = static_cast<unsigned>(days - era * 146097);
    const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    const unsigned mp = (5 * doy + 2) / 153;
    const unsigned d = doy - (153 * mp + 2) / 5 + 1;
    const unsigned m = mp < 10 ? mp + 3 : mp - 9;
    const std::int64_t y = static_cast<std::int64_t>(yoe) + era * 400 + (m <= 2);
    char buf[96];  // room for any int64 year, so the format cannot be cut short
    std::snprintf(buf, sizeof buf, "%04lld-%02u-%02uT%02lld:%02lld:%02lldZ", static_cast<long long>(y), m, d,
                  static_cast<long long>(rem / 3600), static_cast<long long>(rem / 60 % 60), static_cast<long long>(rem % 60));
    return buf;
}

SheetSpec read_spec(const std::string& path, const SpecOverrides& overrides) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SpecError(path, 0, "", std::string("cannot open the spec: ") + std::strerror(errno));
    std::string text;
    char buf[65536];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        text.append(buf, static_cast<std::size_t>(in.gcount()));
        if (text.size() > SpecLimits::max_file_bytes) throw SpecError(path, 0, "", "the spec is larger than 1 MiB");
    }
    if (in.bad()) throw SpecError(path, 0, "", "cannot read the spec");
    return parse_spec(text, path, overrides);
}

}  // namespace hamilton
