// Follow-through: admissibility back along the chain, the recomputed value, the verdict.
#include "grader/follow_through.h"

#include "algebra/exact.h"
#include "algebra/format.h"
#include "algebra/reader.h"
#include "common/number_format.h"
#include "families/steps.h"
#include "grader/equivalence.h"

#include <fmt/format.h>
#include <ginac/ginac.h>

#include <functional>
#include <memory>

namespace hamilton {

namespace {

/// The student's value of a part as a value of the part's kind (1 for q is the quaternion 1).
std::optional<Value> as_kind(const StepAnswers& answers, const std::string& part, Kind kind) {
    const auto it = answers.find(part);
    if (it == answers.end()) return std::nullopt;
    const std::optional<Operand> o = adapt(Operand::of(it->second), kind);
    if (!o) return std::nullopt;
    return o->value();
}

/// q/|q|, exactly; nullopt for q = 0.
std::optional<Value> normalised(const Value& q) {
    GiNaC::ex n2 = 0;
    for (const GiNaC::ex& c : q.components) n2 += c * c;
    n2 = canonical(n2);
    if (n2.is_zero()) return std::nullopt;
    const GiNaC::ex n = GiNaC::sqrt(n2);
    Value out{q.kind, {}};
    for (const GiNaC::ex& c : q.components) out.components.push_back(canonical(c / n));
    return out;
}

/// How a message names an earlier value: "q = k", or "q/|q| = k" when normalised.
std::string named(const EarlierValue& e) {
    const std::string v = show(e.value).text;
    return e.normalised ? e.symbol + " normalised, " + e.symbol + "/|" + e.symbol + "| = " + v : e.symbol + " = " + v;
}

}  // namespace

void add_step_answer(StepAnswers& answers, const std::string& part, std::string_view typed) {
    try {
        answers[part] = read_answer(typed).value;
    } catch (const std::exception&) {
        // blank or unreadable: nothing to follow from
    }
}

StepBasis step_basis(const KeyQuestion& question, const GradingOptions& options, const StepAnswers& answers) {
    const Family* family = question.prepared ? question.prepared->family() : nullptr;
    const ChainStep* step = family ? family->steps().find(question.part) : nullptr;
    if (!step) return {{}, "this part is not a step of a chain"};
    if (step->depends.empty()) return {{}, "nothing earlier to follow"};
    const StepChain& chain = family->steps();
    const Params& params = question.prepared->params();
    struct Resolved {
        std::optional<EarlierValue> value;
        std::string why;
    };
    std::map<std::string, Resolved> memo;
    std::function<Resolved(const std::string&)> resolve = [&](const std::string& part) -> Resolved {
        if (auto it = memo.find(part); it != memo.end()) return it->second;
        memo[part] = {std::nullopt, "the chain of steps has a cycle"};  // the chain is ordered; only a guard
        const ChainStep* s = chain.find(part);
        Resolved r;
        if (!s) {
            r.why = "no step " + part;
            return memo[part] = r;
        }
        const std::optional<Value> v = as_kind(answers, part, s->part.kind);
        if (!v) {
            r.why = answers.count(part) ? "your " + s->symbol + " is not of the kind asked" : "you gave no " + s->symbol + " to follow";
            return memo[part] = r;
        }
        EarlierValue e{part, s->symbol, *v};
        std::optional<Inadmissible> bad = step_inadmissible(*family, params, part, *v);
        if (bad && bad->code == Feedback::not_unit && options.follow_through_normalise) {
            if (std::optional<Value> n = normalised(*v)) {
                e.value = *n;
                e.normalised = true;
                bad = step_inadmissible(*family, params, part, *n);
            }
        }
        if (bad) {
            const std::string reason = bad->code == Feedback::not_unit ? "it is not a unit quaternion" : bad->message;
            r.why = "your " + s->symbol + " = " + show(*v).text + " cannot be followed: " + reason;
            return memo[part] = r;
        }
        for (const std::string& d : s->depends) {
            Resolved before = resolve(d);
            if (!before.value) return memo[part] = before;
        }
        r.value = std::move(e);
        return memo[part] = r;
    };
    StepBasis basis;
    try {
        for (const std::string& d : step->depends) {
            Resolved r = resolve(d);
            if (!r.value) return {{}, r.why};
            basis.inputs.push_back(std::move(*r.value));
        }
    } catch (const std::exception&) {
        return {{}, "your earlier answers cannot be used"};  // a value the chain's guards cannot take
    }
    return basis;
}

std::optional<Verdict> follow_through(const KeyQuestion& question, const GradingOptions& options,
                                      const StepAnswers& answers, std::string_view typed, const Verdict& current) {
    if (!options.follow_through || current.correct || current.score >= options.follow_through_credit) return std::nullopt;
    const Family* family = question.prepared ? question.prepared->family() : nullptr;
    if (!family) return std::nullopt;
    try {
        const StepBasis basis = step_basis(question, options, answers);
        if (!basis.why.empty()) return std::nullopt;
        std::vector<Value> inputs;
        std::string names;
        for (const EarlierValue& e : basis.inputs) {
            inputs.push_back(e.value);
            names += (names.empty() ? "" : ", ") + named(e);
        }
        const std::optional<Value> theirs = step_value(*family, question.prepared->params(), question.part, inputs);
        if (!theirs) return std::nullopt;
        GradingOptions again = options;
        again.partial_components = false;
        const Verdict v = check_answer(*prepare_value(*theirs), again, typed);
        if (!v.correct) return std::nullopt;
        Verdict out = current;
        out.correct = false;
        out.score = options.follow_through_credit;
        out.feedback = {feedback::follow_through};
        out.message = fmt::format("Not the key's answer, but right for your {}: follow-through ({}).", names,
                                  options.follow_through_credit == 1
                                      ? std::string("full marks")
                                      : format_decimal(options.follow_through_credit * 100) + "% of the marks");
        return out;
    } catch (const std::exception&) {
        return std::nullopt;  // a student's values that the chain cannot use earn no follow-through
    }
}

void follow_through_answers(const KeyVariant& variant, std::vector<std::pair<std::size_t, GradedAnswer>>& answers) {
    std::map<std::string, StepAnswers> read;  // exercise → part → value
    for (const auto& [qi, a] : answers) {
        const KeyQuestion& kq = variant.questions.at(qi);
        add_step_answer(read[kq.exercise], kq.part, a.answer);
    }
    for (auto& [qi, a] : answers) {
        const KeyQuestion& kq = variant.questions.at(qi);
        if (!a.verdict) continue;
        if (auto v = follow_through(kq, kq.options, read[kq.exercise], a.answer, *a.verdict)) {
            a.verdict = std::make_shared<const Verdict>(std::move(*v));
            a.score = a.verdict->score * a.max;
        }
    }
}

}  // namespace hamilton
