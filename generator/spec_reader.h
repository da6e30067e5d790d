// The spec reader's state and its checks of YAML nodes, shared by generator/spec.cpp and the
// reader of a teacher's expressions (generator/spec_expression.cpp). Internal to the spec.
#pragma once

#include "common/text.h"
#include "generator/spec.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace hamilton::spec_reading {

/// Parsing state: the file name for messages.
class Reader {
public:
    explicit Reader(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(int line, const std::string& field, const std::string& reason) const {
        throw SpecError(file_, line, field, reason);
    }
    /// The same at a column of the line (1-based): where an expression goes wrong.
    [[noreturn]] void fail_at(int line, std::size_t column, const std::string& field, const std::string& reason) const {
        throw SpecError(file_, line, column, field, reason);
    }
    [[noreturn]] void fail(const YAML::Node& at, const std::string& field, const std::string& reason) const {
        fail(line_of(at), field, reason);
    }

    static int line_of(const YAML::Node& n) {
        const YAML::Mark m = n.Mark();
        return m.line >= 0 ? m.line + 1 : 0;
    }

    /// A scalar's text; anything else is an error.
    std::string scalar(const YAML::Node& n, const std::string& field, const char* what = "a text") const {
        if (!n.IsDefined() || n.IsNull()) fail(n, field, std::string("is empty; expected ") + what);
        if (!n.IsScalar()) fail(n, field, std::string("expected ") + what + ", not a " + (n.IsMap() ? "mapping" : "list"));
        const std::string& s = n.Scalar();
        if (s.size() > SpecLimits::max_text)
            fail(n, field, "is " + std::to_string(s.size()) + " characters long; at most " +
                               std::to_string(SpecLimits::max_text) + " are allowed");
        for (unsigned char c : s)
            if (c < 0x20 || c == 0x7f) fail(n, field, "contains a control character (a line break?)");
        return s;
    }

    /// `what` names the range the caller wants, for the message of anything else.
    std::uint64_t unsigned_integer(const YAML::Node& n, const std::string& field,
                                   const std::string& what = "a whole number ≥ 0") const {
        const std::string s = scalar(n, field, "a whole number");
        if (s.empty() || s.size() > 20 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
            fail(n, field, "\"" + s + "\" is not " + what);
        errno = 0;
        char* end = nullptr;
        const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
        if (errno == ERANGE || *end != '\0') fail(n, field, "\"" + s + "\" is too large (at most 18446744073709551615)");
        return static_cast<std::uint64_t>(v);
    }

    double number(const YAML::Node& n, const std::string& field) const {
        const std::string s = scalar(n, field, "a number");
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v) ||
            s.find_first_of("xXnN") != std::string::npos)  // no hex, nan, inf
            fail(n, field, "\"" + s + "\" is not a number");
        return v;
    }

    bool boolean(const YAML::Node& n, const std::string& field) const {
        const std::string s = scalar(n, field, "true or false");
        std::string l = s;
        std::transform(l.begin(), l.end(), l.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (l == "true" || l == "yes" || l == "on") return true;
        if (l == "false" || l == "no" || l == "off") return false;
        fail(n, field, "\"" + s + "\" is neither true nor false");
    }

    /// The keys of a mapping, in order, checked against the allowed names and for repeats.
    std::vector<std::pair<std::string, YAML::Node>> entries(const YAML::Node& map, const std::string& field,
                                                            const std::vector<std::string>& allowed,
                                                            const std::string& what) const {
        std::vector<std::pair<std::string, YAML::Node>> out;
        std::set<std::string> seen;
        for (auto it = map.begin(); it != map.end(); ++it) {
            const YAML::Node key = it->first;
            const std::string prefix = field.empty() ? "" : field + ".";
            if (!key.IsScalar()) fail(key, field, "a key must be a plain name");
            const std::string name = key.Scalar();
            const std::string sub = prefix + name;
            if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
                std::string list;
                for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
                std::string reason = "unknown " + what;
                const std::string near = nearest_name(name, allowed);
                if (!near.empty()) reason += " (did you mean " + near + "?)";
                reason += "; expected one of: " + list;
                fail(key, sub, reason);
            }
            if (!seen.insert(name).second) fail(key, sub, "given twice");
            out.emplace_back(name, it->second);
            // a null value has no mark of its own: remember the key's line
            if (line_of(it->second) == 0) null_lines_[name] = line_of(key);
        }
        return out;
    }

    int value_line(const std::string& name, const YAML::Node& value) const {
        const int l = line_of(value);
        if (l > 0) return l;
        auto it = null_lines_.find(name);
        return it == null_lines_.end() ? 0 : it->second;
    }

    const std::string& file() const { return file_; }

private:
    std::string file_;
    mutable std::map<std::string, int> null_lines_;
};

}  // namespace hamilton::spec_reading

namespace hamilton::spec_reading {

/// The fields of an exercise a teacher writes as expressions (CONTRACT.md, "Exercises a teacher
/// writes"); nullopt for a field the exercise leaves out.
struct ExpressionFields {
    std::optional<YAML::Node> given, ask, parts, statement;
};

/// Makes ex.family the family of the exercise's expressions (families/expression/exercise.h),
/// and ex.steps true for an exercise in parts. Every mistake is a SpecError at its line, and in
/// an expression at its column: `spec.yaml:9:14: exercises[0].ask: unknown name "x"`.
void read_expression_exercise(const Reader& r, const ExpressionFields& fields, ExerciseSpec& ex);

}  // namespace hamilton::spec_reading
