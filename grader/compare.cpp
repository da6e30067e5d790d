// `hamilton compare`: JSON lines through the equivalence engine.
#include "grader/compare.h"

#include "algebra/exact.h"
#include "algebra/fast_reader.h"
#include "algebra/reader.h"
#include "grader/cells.h"
#include "key/sheet_key.h"
#include "grader/check.h"
#include "grader/equivalence.h"

#include <nlohmann/json.hpp>
#include <simdjson.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <istream>
#include <ostream>

namespace hamilton {

using nlohmann::ordered_json;

namespace {

std::string dump(const ordered_json& j) { return j.dump(-1, ' ', false, ordered_json::error_handler_t::replace); }

std::string error_line(const ordered_json& id, const std::string& what) {
    ordered_json out;
    out["id"] = id;
    out["error"] = what;
    return dump(out);
}

std::string read_error(const char* field, const ReadError& e) {
    return std::string(field) + ": " + unreadable_message(e.column(), e.what());
}




/// The fields of a compare line as the fast path needs them.
struct LineFields {
    ordered_json id = nullptr;
    std::string kind, expected, answer, mode;
    bool has_mode = false;
};

/// The fields of a compare line, read with simdjson's parser (which validates the whole line,
/// trailing content included). Only the plain case the fast path takes: an object whose keys
/// id, kind, expected, answer and mode come at most once (other keys are not read; a
/// tolerance sends the line to the DOM path); kind, expected, answer and mode strings; id a
/// string, an integer or null; no \u escape and no control character in the line.
/// Anything else, and every syntax error, is left to the nlohmann DOM path, which decides
/// it, and words any error, exactly as before: within these limits both parsers accept the
/// same lines with the same values.
std::optional<LineFields> read_fields(std::string_view line) {
    namespace dom = simdjson::dom;
    if (line.find("\\u") != std::string_view::npos) return std::nullopt;
    if (std::any_of(line.begin(), line.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; }))
        return std::nullopt;
    thread_local std::string buffer;  // simdjson reads a little past the end: padding
    thread_local dom::parser parser;
    buffer.reserve(line.size() + simdjson::SIMDJSON_PADDING);
    buffer.assign(line.data(), line.size());
    dom::object object;
    if (parser.parse(buffer.data(), line.size(), false).get_object().get(object)) return std::nullopt;
    LineFields f;
    enum : unsigned { id = 1, kind = 2, expected = 4, answer = 8, mode = 16 };
    unsigned seen = 0;
    for (const auto [key, value] : object) {
        const unsigned bit = key == "id" ? unsigned(id) : key == "kind" ? unsigned(kind) : key == "expected" ? unsigned(expected)
                           : key == "answer" ? unsigned(answer) : key == "mode" ? unsigned(mode) : 0u;
        if (key == "tolerance" || (seen & bit)) return std::nullopt;  // numeric mode, repeats: the DOM path
        if (bit == 0) continue;                                           // other keys are not read
        seen |= bit;
        if (bit == id && value.is_null()) continue;
        if (bit == id && value.is_int64()) {
            f.id = std::int64_t(value.get_int64());
            continue;
        }
        std::string_view text;
        if (value.get_string().get(text)) return std::nullopt;
        switch (bit) {
        case id: f.id = std::string(text); break;
        case kind: f.kind = text; break;
        case expected: f.expected = text; break;
        case answer: f.answer = text; break;
        default: f.mode = text; f.has_mode = true; break;
        }
    }
    if ((seen & (kind | expected | answer)) != (kind | expected | answer)) return std::nullopt;
    return f;
}

/// s as nlohmann's dump() writes a string, for printable ASCII; false for anything else.
bool append_json_string(std::string& out, const std::string& s) {
    out += '"';
    for (const char ch : s) {
        const unsigned char c = static_cast<unsigned char>(ch);
        if (c < 0x20 || c > 0x7e) return false;
        if (c == '"' || c == '\\') out += '\\';
        out += ch;
    }
    out += '"';
    return true;
}

/// The fast path of compare_line: the line read by SAX and judged by fast_verdict;
/// nullopt to take the DOM path (which then decides everything, errors included).
/// `tried`: fast_verdict was asked, and declined.
std::optional<std::string> fast_line(std::string_view line, bool& tried) {
    const std::optional<LineFields> fields = read_fields(line);
    if (!fields) return std::nullopt;
    const LineFields& f = *fields;
    Kind kind;
    try {
        kind = kind_from_name(f.kind);
    } catch (const LookupError&) {
        return std::nullopt;
    }
    GradingOptions options;
    options.mode = GradingMode::exact;
    if (f.has_mode && set_grading_option(options, "mode", f.mode)) return std::nullopt;  // the DOM path says why
    auto v = fast_verdict(f.expected, f.answer, kind, options.mode);
    tried = !v;
    if (!v) return std::nullopt;
    // {"id":…,"equal":…,"parsed":"…"}, byte for byte as dump() of the ordered object
    std::string out = "{\"id\":";
    out += dump(f.id);
    out += v->equal ? ",\"equal\":true,\"parsed\":" : ",\"equal\":false,\"parsed\":";
    if (!append_json_string(out, v->parsed)) {
        ordered_json o;
        o["id"] = f.id;
        o["equal"] = v->equal;
        o["parsed"] = v->parsed;
        return dump(o);
    }
    out += '}';
    return out;
}

}  // namespace

std::optional<FastVerdict> fast_verdict(const std::string& expected_text, const std::string& answer_text,
                                        Kind kind, GradingMode mode) {
    if (mode == GradingMode::numeric) return std::nullopt;
    if (kind == Kind::polar) return std::nullopt;
    const auto expected = read_fast(expected_text, {}, FastEcho::none);
    if (!expected) return std::nullopt;
    auto answer = read_fast(answer_text, {}, FastEcho::plain);
    if (!answer) return std::nullopt;
    if (mode != GradingMode::exact && answer->decimals.any) return std::nullopt;  // auto: decimal rules
    const auto equal = fast_equal(*expected, *answer, kind);
    if (!equal) return std::nullopt;
    return FastVerdict{*equal, std::move(answer->plain)};
}

namespace {

/// The line's verdict by the exact path: both sides read, the expected side taken as `kind`,
/// compared; equal, not equal, or undecided (null) when neither is proven.
std::string exact_line(const ordered_json& id, const std::string& expected_text, const std::string& answer_text, Kind kind,
                       const EquivalenceOptions& eo) {
    Reading expected, answer;
    try {
        expected = read_answer(expected_text);
    } catch (const ReadError& e) {
        return error_line(id, read_error("expected", e));
    }
    const auto target = adapt(Operand::of(expected.value), kind);
    if (!target) return error_line(id, "expected: this is not a " + std::string(kind_name(kind)));
    ordered_json out;
    out["id"] = id;
    try {
        answer = read_answer(answer_text);
    } catch (const ReadError& e) {
        if (!e.resource_bound()) return error_line(id, read_error("answer", e));
        // it reads, but is too large to evaluate exactly: not decided, as in check
        out["equal"] = nullptr;
        out["undecided"] = true;
        out["parsed"] = "";
        return dump(out);
    }
    const Comparison c = compare(Operand::of(answer.value), AnswerDecimals::of(answer_text, answer.decimals), *target, eo);
    if (c.outcome != Outcome::equal && c.undecided) {
        out["equal"] = nullptr;  // neither proven: a lecturer decides
        out["undecided"] = true;
    } else {
        out["equal"] = c.outcome == Outcome::equal;
    }
    out["parsed"] = answer.plain;
    return dump(out);
}

}  // namespace

std::string compare_line(std::string_view line) {
    ordered_json id = nullptr;
    try {
        bool tried = false;
        if (auto fast = fast_line(line, tried)) return *std::move(fast);
        const CanonicalMemo memo;  // both sides and their difference share subexpressions
        std::size_t b = 0;
        while (b < line.size() && (line[b] == ' ' || line[b] == '\t' || line[b] == '\r')) ++b;
        if (b == line.size()) return error_line(id, "empty line");
        ordered_json in;
        try {
            in = ordered_json::parse(line.begin(), line.end());
        } catch (const nlohmann::json::parse_error& e) {
            return error_line(id, "not valid JSON (byte " + std::to_string(e.byte) + ")");
        }
        if (!in.is_object()) return error_line(id, "expected a JSON object");
        if (in.contains("id")) id = in["id"];
        for (const char* f : {"kind", "expected", "answer"})
            if (!in.contains(f) || !in[f].is_string()) return error_line(id, std::string("\"") + f + "\" must be a string");
        Kind kind;
        try {
            kind = kind_from_name(in["kind"].get<std::string>());
        } catch (const std::exception&) {
            return error_line(id, "unknown kind \"" + in["kind"].get<std::string>() +
                                      "\" (quaternion, complex, point, scalar, matrix, polar)");
        }
        // the line's options, by the one reader of grading options; compare's default is exact
        GradingOptions options;
        options.mode = GradingMode::exact;
        for (const char* name : {"mode", "tolerance"})
            if (in.contains(name) && !in[name].is_null())
                if (auto why = set_grading_option(options, name, json_text(in[name])))
                    return error_line(id, "\"" + std::string(name) + "\": " + *why);
        EquivalenceOptions eo;
        eo.mode = options.mode;
        eo.tolerance = options.tolerance;
        if (auto fast = tried ? std::nullopt
                              : fast_verdict(in["expected"].get_ref<const std::string&>(),
                                             in["answer"].get_ref<const std::string&>(), kind, eo.mode)) {
            ordered_json out;
            out["id"] = id;
            out["equal"] = fast->equal;
            out["parsed"] = std::move(fast->parsed);
            return dump(out);
        }
        return exact_line(id, in["expected"].get_ref<const std::string&>(), in["answer"].get_ref<const std::string&>(), kind, eo);
    } catch (const std::exception& e) {
        return error_line(id, std::string("internal error: ") + e.what());
    }
}

std::size_t compare_stream(std::istream& in, std::ostream& out) {
    std::string line;
    std::size_t n = 0;
    while (std::getline(in, line)) {
        ++n;
        out << compare_line(line) << '\n';
        out.flush();
    }
    return n;
}

}  // namespace hamilton
