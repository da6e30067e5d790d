// The bodies of the three libFuzzer harnesses, shared with the deterministic corpus replay
// (tests/grader/test_fuzz_corpus.cpp), so that both run exactly the same code.
//
// Each function takes arbitrary bytes and may end only in an allowed outcome: a value or
// ReadError (reader), a spec or SpecError (spec reader), a report or InputError (CSV).
// Any other exception, or a broken invariant (HarnessFailure), escapes: libFuzzer turns it
// into a crash report, the replay test into a failure.
#pragma once

#include "algebra/reader.h"
#include "families/expression/exercise.h"
#include "families/family.h"
#include "generator/sheet.h"
#include "generator/spec.h"
#include "grader/check.h"
#include "grader/equivalence.h"
#include "grader/grade.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace hamilton::fuzz {

/// An invariant the harness checks was broken.
class HarnessFailure : public std::logic_error {
public:
    using std::logic_error::logic_error;
};

inline void require(bool ok, const char* what) {
    if (!ok) throw HarnessFailure(what);
}

enum class Outcome { accepted, rejected };

// ------------------------------------------------------------------ reader + equivalence

struct ReaderFixture {
    struct Question {
        std::shared_ptr<const PreparedQuestion> prepared;
        GradingOptions options;
    };
    std::vector<Question> questions;

    ReaderFixture() {
        struct Spec {
            const char* family;
            Params params;
            const char* part;
            GradingMode mode;
            bool partial;
        };
        const std::vector<Spec> specs = {
            {"quaternion.product", {{"p", "2+3i+k"}, {"q", "4+2i+3j"}}, "", GradingMode::automatic, false},
            {"quaternion.inverse", {{"q", "1+2i+3j+4k"}}, "", GradingMode::exact, true},
            {"complex.polar", {{"z", "3+3i"}}, "", GradingMode::automatic, false},
            {"complex.div", {{"z", "1+2i"}, {"w", "3-i"}}, "", GradingMode::numeric, false},
            {"rotation.point", {{"point", "(1,2,3)"}, {"axis", "(1,1,1)"}, {"angle", "120deg"}}, "",
             GradingMode::automatic, true},
            {"rotation.quaternion", {{"axis", "(0,0,1)"}, {"angle", "90deg"}}, "", GradingMode::automatic, false},
            {"rotation.matrix", {{"axis", "(0,0,1)"}, {"angle", "90deg"}}, "", GradingMode::exact, false},
            {"quaternion.modulus", {{"q", "1+2i+3j+4k"}}, "", GradingMode::automatic, false},
        };
        for (const Spec& s : specs) {
            const Family* f = find_family(s.family);
            if (!f) throw HarnessFailure("fixture family missing");
            GradingOptions o;
            o.mode = s.mode;
            o.partial_components = s.partial;
            questions.push_back({prepare_question(*f, s.params, s.part), o});
        }
    }
    static const ReaderFixture& get() {
        static const ReaderFixture fixture;
        return fixture;
    }
};

/// Any bytes as a student's answer: read_answer (value or ReadError), then check_answer
/// against one fixed question (chosen by the input's length) must give a sane verdict.
inline Outcome reader_one(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    Outcome out = Outcome::rejected;
    try {
        const Reading r = read_answer(text);
        require(r.value.components.size() == component_count(r.value.kind), "components do not fit the kind");
        out = Outcome::accepted;
    } catch (const ReadError& e) {
        require(e.column() >= 1, "ReadError column must be 1-based");
    }
    const auto& fixture = ReaderFixture::get();
    const auto& q = fixture.questions[size % fixture.questions.size()];
    const Verdict v = check_answer(*q.prepared, q.options, text);  // never throws
    require(!v.feedback.empty(), "verdict without a feedback code");
    require(!v.message.empty(), "verdict without a message");
    require(v.score >= 0 && v.score <= 1, "score outside [0,1]");
    require(v.correct == (v.feedback[0] == std::string(feedback::correct)), "correct flag and code disagree");
    return out;
}

// ------------------------------------------------------------------ spec reader

/// Any bytes as a sheet spec: parse_spec (spec or SpecError); a spec that parses is also
/// built (one variant) and its key written, which must not throw.
inline Outcome spec_one(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    SheetSpec spec;
    try {
        spec = parse_spec(text, "fuzz.yaml", SpecOverrides{std::nullopt, 1});
    } catch (const SpecError& e) {
        require(std::string(e.what()).rfind("fuzz.yaml", 0) == 0, "SpecError does not name the file");
        return Outcome::rejected;
    }
    require(!spec.exercises.empty(), "a spec without exercises was accepted");
    try {
        const Sheet sheet = build_sheet(std::move(spec));
        const auto key = key_json(sheet);
        (void)key.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
    } catch (const SpecError&) {
        // a fixed parameter rejected together with a drawn one: allowed
    }
    return Outcome::accepted;
}

// ------------------------------------------------------------------ a teacher's expression

/// Any bytes as a teacher's `ask:` over names of every kind: a family or a DefinitionError at a
/// column inside the text; a family then solves (with its steps) to a value of its kind, and
/// its misconceptions are values of that kind too.
inline Outcome expression_one(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const expression::Definition d =
        expression::single_ask(text, {{"p", "2+3i+k"}, {"q", "1-j+2k"}, {"z", "3-4i"}, {"w", "1+i"}, {"r", "(1,2,3)"},
                                      {"u", "(1,1,1)"}, {"t", "120deg"}, {"n", "3"}, {"h", "1/2"},
                                      {"m", "[[0,-1,0],[1,0,0],[0,0,1]]"}});
    const Family* family = nullptr;
    try {
        family = &expression::expression_family(d);
    } catch (const expression::DefinitionError& e) {
        require(e.column() <= text.size() + 1, "an expression's error column lies past its end");
        require(std::string(e.what()).find('\n') == std::string::npos, "an expression's error is not one line");
        return Outcome::rejected;
    }
    const Solution s = family->solve({});
    require(s.answers.size() == 1, "a single ask gave several answers");
    const Value& v = s.answers[0].value;
    require(v.components.size() == component_count(v.kind), "components do not fit the kind");
    require(v.kind == family->parts()[0].kind, "the answer is not of the kind the exercise declares");
    for (const Misconception& m : family->misconceptions({}, ""))
        require(m.value.kind == v.kind, "a misconception of another kind than the answer");
    return Outcome::accepted;
}

// ------------------------------------------------------------------ submissions CSV

inline const AnswerKey& csv_key() {
    static const AnswerKey key = [] {
        const auto j = nlohmann::ordered_json::parse(R"key({"format": "hamilton-key/1", "title": "fuzz", "seed": 1,
          "variants": [
            {"variant": 1, "questions": [
              {"id": "q1", "family": "quaternion.product", "params": {"p": "2+3i+k", "q": "4+2i+3j"}, "points": 1,
               "grading": {"mode": "auto"}, "answer": {}},
              {"id": "q2", "family": "complex.polar", "params": {"z": "3+3i"}, "points": 2, "answer": {}}]},
            {"variant": 2, "questions": [
              {"id": "q1", "family": "quaternion.product", "params": {"p": "1+i", "q": "j"}, "points": 1, "answer": {}},
              {"id": "q4", "family": "rotation.triangle",
               "params": {"a": "(1,0,0)", "b": "(0,1,0)", "c": "(0,0,1)", "axis": "(0,0,1)", "angle": "90deg"},
               "parts": {"A": {}, "B": {}, "C": {}, "area": {}}}]}]})key");
        return parse_key(j, "key.json");
    }();
    return key;
}

/// Any bytes as a submissions CSV against a fixed key: a report or InputError; the report
/// is then written as CSV and JSON, which must not throw, and formula cells must be neutral.
inline Outcome csv_one(const std::uint8_t* data, std::size_t size) {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    const AnswerKey& key = csv_key();  // outside the try: the fixed key must parse
    GradeReport report;
    try {
        report = grade_submissions(key, in, "fuzz.csv");
    } catch (const InputError& e) {
        require(std::string(e.what()).rfind("fuzz.csv", 0) == 0, "InputError does not name the file");
        return Outcome::rejected;
    }
    for (const auto& s : report.students) {
        require(s.total >= 0 && s.total <= s.max + 1e-9, "total outside [0,max]");
        for (const auto& a : s.answers) require(a.verdict != nullptr, "answer without a verdict");
    }
    std::ostringstream csv;
    write_report_csv(report, csv);
    // no report cell may start with a formula character (the first row is the header)
    const std::string out = csv.str();
    bool at_cell_start = true, quoted = false;
    for (std::size_t i = 0; i < out.size(); ++i) {
        const char c = out[i];
        if (at_cell_start) {
            const char first = c == '"' && i + 1 < out.size() ? out[i + 1] : c;
            require(!(first == '=' || first == '+' || first == '-' || first == '@'), "a report cell starts a formula");
            at_cell_start = false;
        }
        if (c == '"') quoted = !quoted;
        else if (!quoted && (c == ',' || c == '\n')) at_cell_start = true;
    }
    (void)report_json(report).dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
    return Outcome::accepted;
}

}  // namespace hamilton::fuzz
