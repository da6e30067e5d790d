// The corrected working: each part's value worked again by the family's chain, and its JSON.
#include "grader/working.h"

#include "algebra/reader.h"
#include "families/steps.h"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace hamilton {

using nlohmann::ordered_json;

namespace {

std::string mark_of(const Verdict& v) {
    if (v.correct) return "right";
    if (!v.feedback.empty() && v.feedback.front() == feedback::follow_through) return "follow-through";
    if (std::find(v.feedback.begin(), v.feedback.end(), feedback::undecided) != v.feedback.end()) return "review";
    return "wrong";
}

/// The typed answer's value, shown in house style; nullopt when it cannot be read.
std::optional<Formula> given_of(const std::string& typed) {
    try {
        return show(read_answer(typed).value);
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

ordered_json formula_json(const Formula& f) { return {{"text", f.text}, {"latex", f.latex}}; }

ordered_json step_json(const Step& s) {
    std::string text;
    for (const std::string& l : display_text(s)) text += (text.empty() ? "" : "\n") + l;
    return {{"title", s.title.text}, {"title_latex", s.title.latex}, {"note", s.note.text}, {"note_latex", s.note.latex},
            {"text", text}, {"latex", display_latex(s)}};
}

}  // namespace

Working corrected_working(const std::string& exercise, const std::vector<GradedPart>& parts) {
    Working w;
    w.exercise = exercise;
    // the key's value of each part, for the parts worked from the key
    std::map<std::string, Value> key;
    for (const GradedPart& g : parts) key[g.question->part] = g.question->prepared->expected().value();
    for (const GradedPart& g : parts) {
        const KeyQuestion& kq = *g.question;
        WorkingPart p;
        p.question = kq.id;
        p.part = kq.part;
        p.answer = g.typed;
        p.given = given_of(g.typed);
        p.key = show(key.at(kq.part));
        p.mark = mark_of(g.verdict);
        p.feedback = g.verdict.feedback;
        const Family* family = kq.prepared->family();
        const ChainStep* step = family ? family->steps().find(kq.part) : nullptr;
        if (step) {
            p.symbol = step->symbol;
            p.symbol_latex = step->part.symbol_latex.empty() ? kq.part : step->part.symbol_latex;
        } else {
            p.symbol = p.symbol_latex = kq.part;
        }
        const Params& params = kq.prepared->params();
        try {
            StepBasis basis = step ? step_basis(kq, kq.options, g.earlier) : StepBasis{{}, "this part is not a step of a chain"};
            StepWork work;
            if (basis.why.empty()) {
                std::vector<Value> inputs;
                for (const EarlierValue& e : basis.inputs) inputs.push_back(e.value);
                work = step_work(*family, params, kq.part, inputs);
                if (work.value) {
                    p.from_yours = true;
                    p.used = std::move(basis.inputs);
                } else {
                    basis.why = "your earlier answers give " + p.symbol + " no value";
                }
            }
            if (!p.from_yours && step) {
                if (basis.why != "nothing earlier to follow") p.note = basis.why;
                std::vector<Value> inputs;
                for (const std::string& d : step->depends) {
                    const ChainStep* ds = family->steps().find(d);
                    inputs.push_back(key.at(d));
                    p.used.push_back({d, ds ? ds->symbol : d, key.at(d)});
                }
                work = step_work(*family, params, kq.part, inputs);
            }
            p.expected = show(work.value ? *work.value : key.at(kq.part));
            p.steps = std::move(work.steps);
        } catch (const std::exception&) {
            // never a crash for a student's values: the key's answer, without steps
            p.from_yours = false;
            p.used.clear();
            p.note = "your earlier answers cannot be worked from";
            p.expected = p.key;
            p.steps.clear();
        }
        w.parts.push_back(std::move(p));
    }
    return w;
}

namespace {

/// The follow-through exercises of a variant in the key's order, each with its question indices.
std::vector<std::pair<std::string, std::vector<std::size_t>>> steps_exercises(const KeyVariant& variant, std::size_t answered) {
    std::vector<std::pair<std::string, std::vector<std::size_t>>> out;
    for (std::size_t i = 0; i < variant.questions.size() && i < answered; ++i) {
        const KeyQuestion& kq = variant.questions[i];
        if (!kq.options.follow_through || kq.part.empty()) continue;
        if (out.empty() || out.back().first != kq.exercise) out.push_back({kq.exercise, {}});
        out.back().second.push_back(i);
    }
    return out;
}

Working working_of(const KeyVariant& variant, const std::vector<GradedAnswer>& answers, const std::string& exercise,
                   const std::vector<std::size_t>& questions) {
    StepAnswers read;
    for (std::size_t i : questions) add_step_answer(read, variant.questions[i].part, answers[i].answer);
    std::vector<GradedPart> parts;
    for (std::size_t i : questions) {
        const GradedAnswer& a = answers[i];
        parts.push_back({&variant.questions[i], a.answer, a.verdict ? *a.verdict : Verdict{}, read});
    }
    return corrected_working(exercise, parts);
}

}  // namespace

std::vector<Working> corrected_workings(const KeyVariant& variant, const std::vector<GradedAnswer>& answers) {
    std::vector<Working> out;
    for (const auto& [exercise, questions] : steps_exercises(variant, answers.size()))
        out.push_back(working_of(variant, answers, exercise, questions));
    return out;
}

ordered_json workings_json(const KeyVariant& variant, const std::vector<GradedAnswer>& answers,
                           std::map<std::string, ordered_json>& memo) {
    ordered_json out = ordered_json::array();
    for (const auto& [exercise, questions] : steps_exercises(variant, answers.size())) {
        std::string id = std::to_string(variant.variant) + '\x1f' + exercise;
        for (std::size_t i : questions) id += '\x1e' + answers[i].answer;
        auto it = memo.find(id);
        if (it == memo.end()) it = memo.emplace(std::move(id), working_json(working_of(variant, answers, exercise, questions))).first;
        out.push_back(it->second);
    }
    return out;
}

ordered_json working_json(const Working& w) {
    ordered_json parts = ordered_json::array();
    for (const WorkingPart& p : w.parts) {
        ordered_json used = ordered_json::array();
        for (const EarlierValue& e : p.used) {
            const Formula f = show(e.value);
            used.push_back({{"part", e.part}, {"symbol", e.symbol}, {"text", f.text}, {"latex", f.latex}, {"normalised", e.normalised}});
        }
        ordered_json steps = ordered_json::array();
        for (const Step& s : p.steps) steps.push_back(step_json(s));
        parts.push_back({{"question", p.question},
                         {"part", p.part},
                         {"symbol", p.symbol},
                         {"symbol_latex", p.symbol_latex},
                         {"answer", p.answer},
                         {"given", p.given ? formula_json(*p.given) : ordered_json(nullptr)},
                         {"expected", formula_json(p.expected)},
                         {"from", p.from_yours ? "yours" : "key"},
                         {"used", std::move(used)},
                         {"note", p.note},
                         {"key", formula_json(p.key)},
                         {"mark", p.mark},
                         {"feedback", p.feedback},
                         {"steps", std::move(steps)}});
    }
    return {{"exercise", w.exercise}, {"parts", std::move(parts)}};
}

}  // namespace hamilton
