// `hamilton compare`: JSON lines through the equivalence engine.
#include "grader/compare.h"

#include "algebra/reader.h"
#include "grader/check.h"
#include "grader/equivalence.h"

#include <nlohmann/json.hpp>

#include <cmath>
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

}  // namespace

std::string compare_line(std::string_view line) {
    ordered_json id = nullptr;
    try {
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
        EquivalenceOptions eo;
        eo.mode = GradingMode::exact;
        if (in.contains("mode")) {
            try {
                if (!in["mode"].is_string()) throw std::invalid_argument("mode");
                eo.mode = grading_mode_from_name(in["mode"].get<std::string>());
            } catch (const std::exception&) {
                return error_line(id, "\"mode\" must be \"exact\", \"auto\" or \"numeric\"");
            }
        }
        if (in.contains("tolerance") && !in["tolerance"].is_null()) {
            const auto& t = in["tolerance"];
            if (!t.is_number() || !(t.get<double>() > 0) || !std::isfinite(t.get<double>()))
                return error_line(id, "\"tolerance\" must be a positive number");
            eo.tolerance = t.get<double>();
        }
        Reading expected, answer;
        try {
            expected = read_answer(in["expected"].get<std::string>());
        } catch (const ReadError& e) {
            return error_line(id, read_error("expected", e));
        }
        const auto target = adapt(Operand::of(expected.value), kind);
        if (!target) return error_line(id, "expected: this is not a " + std::string(kind_name(kind)));
        try {
            answer = read_answer(in["answer"].get<std::string>());
        } catch (const ReadError& e) {
            return error_line(id, read_error("answer", e));
        }
        const Comparison c = compare(Operand::of(answer.value), answer.decimals, *target, eo);
        ordered_json out;
        out["id"] = id;
        out["equal"] = c.outcome == Outcome::equal;
        out["parsed"] = answer.plain;
        return dump(out);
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
