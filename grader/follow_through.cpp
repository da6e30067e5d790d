// Follow-through: admissibility back along the chain, the recomputed value, the verdict.
#include "grader/follow_through.h"

#include "algebra/format.h"
#include "algebra/reader.h"
#include "common/number_format.h"
#include "families/steps.h"
#include "grader/equivalence.h"

#include <fmt/format.h>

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

}  // namespace

std::optional<Verdict> follow_through(const KeyQuestion& question, const GradingOptions& options,
                                      const StepAnswers& answers, std::string_view typed, const Verdict& current) {
    if (!options.follow_through || current.correct || current.score >= options.follow_through_credit) return std::nullopt;
    const Family* family = question.prepared ? question.prepared->family() : nullptr;
    if (!family) return std::nullopt;
    const StepChain& chain = family->steps();
    const ChainStep* step = chain.find(question.part);
    if (!step || step->depends.empty()) return std::nullopt;
    const Params& params = question.prepared->params();
    try {
        // an earlier answer is usable when it is admissible for its step and so is every
        // answer it was built on: q = 1 cannot be laundered through a consistent q⁻¹
        std::map<std::string, bool> usable;
        std::function<bool(const std::string&)> admissible = [&](const std::string& part) {
            if (auto it = usable.find(part); it != usable.end()) return it->second;
            usable[part] = false;  // the chain is ordered; this only guards against a cycle
            const ChainStep* s = chain.find(part);
            std::optional<Value> v = s ? as_kind(answers, part, s->part.kind) : std::nullopt;
            bool ok = v && !step_inadmissible(*family, params, part, *v);
            for (const std::string& d : s ? s->depends : std::vector<std::string>{}) ok = ok && admissible(d);
            return usable[part] = ok;
        };
        std::vector<Value> inputs;
        std::string named;
        for (const std::string& d : step->depends) {
            if (!admissible(d)) return std::nullopt;
            const ChainStep* s = chain.find(d);
            inputs.push_back(*as_kind(answers, d, s->part.kind));
            named += (named.empty() ? "" : ", ") + s->symbol + " = " + show(inputs.back()).text;
        }
        const std::optional<Value> theirs = step_value(*family, params, question.part, inputs);
        if (!theirs) return std::nullopt;
        GradingOptions again = options;
        again.partial_components = false;
        const Verdict v = check_answer(*prepare_value(*theirs), again, typed);
        if (!v.correct) return std::nullopt;
        Verdict out = current;
        out.correct = false;
        out.score = options.follow_through_credit;
        out.feedback = {feedback::follow_through};
        out.message = fmt::format("Not the key's answer, but right for your {}: follow-through ({}).", named,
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
        try {
            read[kq.exercise][kq.part] = read_answer(a.answer).value;
        } catch (const std::exception&) {
            // unreadable: the part is simply not there to follow from
        }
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
