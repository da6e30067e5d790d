// check_answer: the order of the verdicts, their messages, and the cache of solved questions.
#include "grader/check.h"

#include "algebra/exact.h"
#include "algebra/format.h"
#include "algebra/reader.h"
#include "families/param_set.h"
#include "families/steps.h"

#include <fmt/format.h>
#include <ginac/ginac.h>

#include <cctype>
#include <mutex>
#include <sstream>
#include <unordered_map>

namespace hamilton {

namespace {

constexpr std::size_t kCacheLimit = 20000;

constexpr const char* kTooLargeToDecideMessage =
    "This answer is too large to evaluate exactly, so it could not be decided automatically; it is "
    "flagged for your teacher to review.";

constexpr const char* kUndecidedMessage =
    "This answer could not be decided automatically, right or wrong; it is flagged for your teacher to review.";

std::string cache_key(std::string_view family, const Params& params, const std::string& part) {
    std::string key(family);
    for (const auto& [name, value] : params) {
        key += '\x1f';
        key += name;
        key += '=';
        key += value;
    }
    key += '\x1e';
    key += part;
    return key;
}

std::optional<ArgRange> principal_range(const Params& params) {
    for (const auto& [name, value] : params)
        if (name == "argument") {
            try {
                return arg_range_from_text(value);
            } catch (const std::exception&) {
                break;  // solve() has rejected it already; keep the default
            }
        }
    return ArgRange::zero_to_two_pi;
}

std::string range_text(ArgRange r) { return r == ArgRange::zero_to_two_pi ? "[0, 2π)" : "(−π, π]"; }

std::string kind_phrase(Kind k) {
    switch (k) {
    case Kind::scalar: return "a real number";
    case Kind::complex: return "a complex number x + yi";
    case Kind::polar: return "a polar form r(cos θ + i sin θ)";
    case Kind::quaternion: return "a quaternion w + xi + yj + zk";
    case Kind::point: return "a point (x, y, z)";
    case Kind::matrix: return "a 3×3 matrix [[a, b, c], [d, e, f], [g, h, i]]";
    }
    return "a value";
}

std::string component_name(Kind k, std::size_t i) {
    switch (k) {
    case Kind::scalar: return "value";
    case Kind::complex: return i == 0 ? "real part" : "imaginary part";
    case Kind::polar: return i == 0 ? "modulus r" : "argument θ";
    case Kind::quaternion: {
        static const char* names[] = {"real part w", "i-component", "j-component", "k-component"};
        return names[i];
    }
    case Kind::point: {
        static const char* names[] = {"x-coordinate", "y-coordinate", "z-coordinate"};
        return names[i];
    }
    case Kind::matrix: return fmt::format("entry in row {}, column {}", i / 3 + 1, i % 3 + 1);
    }
    return "component";
}

std::string join_names(const std::vector<std::string>& names) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (i > 0) out += (i + 1 == names.size()) ? " and " : ", ";
        out += names[i];
    }
    return out;
}

bool blank(std::string_view s) {
    for (unsigned char c : s)
        if (!std::isspace(c)) return false;
    return true;
}

Verdict make(const char* code, std::string message, double score = 0) {
    Verdict v;
    v.correct = std::string_view(code) == feedback::correct;
    v.score = score;
    v.feedback = {code};
    v.message = std::move(message);
    return v;
}

bool near_miss(Outcome o) {
    return o == Outcome::not_principal || o == Outcome::too_imprecise || o == Outcome::too_coarse ||
           o == Outcome::decimal_when_exact;
}

Verdict near_miss_verdict(Outcome o, const PreparedQuestion& q) {
    switch (o) {
    case Outcome::not_principal:
        return make(feedback::argument_not_principal,
                    "The angle is right modulo 2π, but the principal argument asked for lies in " +
                        range_text(q.principal().value_or(ArgRange::zero_to_two_pi)) +
                        ": add or subtract a multiple of 2π.");
    case Outcome::too_imprecise:
        return make(feedback::too_imprecise,
                    "This is right as far as your decimals go, but give at least 3 significant figures.");
    case Outcome::too_coarse:
        return make(feedback::too_imprecise,
                    "A decimal here is too coarse to state the answer: half a unit of its last digit is "
                    "more than the answer itself. Give the value with the digits that matter.");
    default:
        return make(feedback::decimal_when_exact,
                    "This is right numerically, but the exercise asks for an exact answer (fractions, "
                    "square roots, π) rather than decimals.");
    }
}

std::string wrong_kind_message(const Comparison& c, const Operand& given, const PreparedQuestion& q) {
    const Kind want = q.expected().kind;
    if (want == Kind::polar && c.same_value)
        return "This is the right number, but the exercise asks for it in polar form r(cos θ + i sin θ).";
    if (want == Kind::point && given.kind == Kind::quaternion)
        return "A point (x, y, z) is asked for, but this quaternion has a nonzero real part.";
    if ((want == Kind::complex || want == Kind::scalar) && given.kind == Kind::quaternion)
        return "The exercise asks for " + kind_phrase(want) + ", but this has j or k parts.";
    if (want == Kind::scalar && given.kind == Kind::complex)
        return "The exercise asks for a real number, but this has a nonzero imaginary part.";
    return "The exercise asks for " + kind_phrase(want) + ", but this reads as " + kind_phrase(given.kind) + ".";
}

}  // namespace


PreparedQuestion::PreparedQuestion(const Family* family, Params params, std::string part, const Value& expected)
    : family_(family), params_(std::move(params)), part_(std::move(part)), expected_(Operand::of(expected)) {
    if (expected.kind == Kind::polar) principal_ = principal_range(params_);
    if (family_)
        for (const PartInfo& p : family_->parts())
            if (p.name == part_ && p.degrees) degrees_ = true;
}

void PreparedQuestion::load() const {
    std::call_once(loaded_, [this] {
        if (!family_) return;
        try {
            for (const Accepted& a : family_->also_accepted(params_, part_))
                accepted_.push_back({Operand::of(a.value), a.message});
        } catch (const std::exception&) {
            accepted_.clear();
        }
        try {
            for (const Misconception& m : family_->misconceptions(params_, part_))
                mistakes_.push_back({Operand::of(m.value), std::string(feedback_name(m.code)), m.message});
        } catch (const std::exception&) {
            mistakes_.clear();
        }
    });
}

const std::vector<PreparedQuestion::Alternative>& PreparedQuestion::accepted() const {
    load();
    return accepted_;
}

const std::vector<PreparedQuestion::Mistake>& PreparedQuestion::mistakes() const {
    load();
    return mistakes_;
}

std::optional<std::string> PreparedQuestion::accepted_by_rule(const Value& answer) const {
    if (!family_) return std::nullopt;
    try {
        return family_->accepts(params_, part_, answer);
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

std::optional<std::pair<std::string, std::string>> PreparedQuestion::inadmissible(const Value& answer) const {
    if (!family_ || !family_->steps().find(part_)) return std::nullopt;
    try {
        const std::optional<Operand> as_part = adapt(Operand::of(answer), expected_.kind);
        if (!as_part) return std::nullopt;
        const std::optional<Inadmissible> why = step_inadmissible(*family_, params_, part_, as_part->value());
        if (!why || !why->code) return std::nullopt;
        return std::make_pair(std::string(feedback_name(*why->code)), why->message);
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

namespace {

std::mutex cache_mutex;
std::unordered_map<std::string, std::shared_ptr<const PreparedQuestion>> question_cache;
std::unordered_map<std::string, std::shared_ptr<const Solution>> solution_cache;

std::shared_ptr<const PreparedQuestion> cached(const std::string& key) {
    std::lock_guard<std::mutex> lock(cache_mutex);
    auto it = question_cache.find(key);
    return it == question_cache.end() ? nullptr : it->second;
}

std::shared_ptr<const PreparedQuestion> remember(const std::string& key, std::shared_ptr<const PreparedQuestion> q) {
    std::lock_guard<std::mutex> lock(cache_mutex);
    if (question_cache.size() >= kCacheLimit) question_cache.clear();
    return question_cache.emplace(key, std::move(q)).first->second;
}

}  // namespace

std::shared_ptr<const PreparedQuestion> prepare_question(const Family& family, const Params& params,
                                                        const std::string& part) {
    const std::string key = cache_key(family.name(), params, part);
    if (auto q = cached(key)) return q;
    // one solve serves every part of an exercise (a triangle's A, B, C and area)
    const bool in_steps = step_only_part(family, part);
    const std::string exercise_key = cache_key(family.name(), params, in_steps ? "\x1c" : "");
    std::shared_ptr<const Solution> solved;
    {
        std::lock_guard<std::mutex> lock(cache_mutex);
        auto it = solution_cache.find(exercise_key);
        if (it != solution_cache.end()) solved = it->second;
    }
    if (!solved) {
        solved = std::make_shared<const Solution>(in_steps ? solve_in_steps(family, params) : family.solve(params));
        std::lock_guard<std::mutex> lock(cache_mutex);
        if (solution_cache.size() >= kCacheLimit) solution_cache.clear();
        solution_cache.emplace(exercise_key, solved);
    }
    return remember(key, std::make_shared<const PreparedQuestion>(&family, params, part, solved->answer(part)));
}

std::shared_ptr<const PreparedQuestion> prepare_question(const Family& family, const Params& params,
                                                        const std::string& part, const Value& expected) {
    // keyed by the expected value too: a key's answer is authoritative for its question
    std::string key = cache_key(family.name(), params, part) + '\x1d' + std::string(kind_name(expected.kind));
    for (const auto& c : expected.components) {
        std::ostringstream os;
        os << c;
        key += '\x1d' + os.str();
    }
    if (auto q = cached(key)) return q;
    return remember(key, std::make_shared<const PreparedQuestion>(&family, params, part, expected));
}

std::shared_ptr<const PreparedQuestion> prepare_value(const Value& expected) {
    return std::make_shared<const PreparedQuestion>(nullptr, Params{}, std::string(), expected);
}

namespace {
Verdict check_read_answer(const PreparedQuestion& q, const GradingOptions& options, std::string_view typed);
const char* const kMissingMessage = "No answer was given.";
}  // namespace

AnswerEcho echo_answer(std::string_view typed) {
    AnswerEcho e;
    if (blank(typed)) {
        e.message = kMissingMessage;
        return e;
    }
    try {
        const Reading reading = read_answer(typed);
        e.readable = true;
        e.parsed = reading.plain;
        e.parsed_latex = reading.latex;
    } catch (const ReadError& err) {
        e.message = unreadable_message(err.column(), err.what());
    } catch (const std::exception& err) {
        e.message = unreadable_message(1, err.what());
    }
    return e;
}

Verdict check_answer(const PreparedQuestion& q, const GradingOptions& options, std::string_view typed) {
    // one student's answer must never stop a class's grading: whatever escapes the
    // comparison (an overflow deep in CLN) becomes a verdict
    const CanonicalMemo memo;  // the answer meets the key and each misconception
    try {
        return check_read_answer(q, options, typed);
    } catch (const std::exception&) {
        // never a silent 0: the teacher sees it flagged
        return make(feedback::undecided, kUndecidedMessage);
    }
}

namespace {

/// One read answer against one prepared question, in the order a marker goes: right (or
/// right another way, or nearly right), a known mistake, a slip of units, and last what is
/// wrong about it component by component.
class AnswerCheck {
public:
    AnswerCheck(const PreparedQuestion& q, const GradingOptions& options, std::string_view typed, Reading reading)
        : q_(q), options_(options), reading_(std::move(reading)), as_typed_(reading_.value),
          // an angle asked in degrees: a bare number (170, 170.0) is read in degrees
          bare_degrees_(q.degrees() && reading_.value.kind == Kind::scalar &&
                        GiNaC::is_a<GiNaC::numeric>(reading_.value.components[0])),
          typed_decimals_(AnswerDecimals::of(typed, reading_.decimals)) {
        if (bare_degrees_) {
            reading_.value = to_radians(reading_.value);
            // shown back as read: 170°, (340/2)°
            const bool single = reading_.plain.find_first_not_of("-0123456789.") == std::string::npos;
            reading_.plain = single ? reading_.plain + "°" : "(" + reading_.plain + ")°";
            reading_.latex = single ? reading_.latex + "^\\circ" : "\\left(" + reading_.latex + "\\right)^\\circ";
        }
        answer_ = Operand::of(reading_.value);
        decimals_ = bare_degrees_ ? typed_decimals_.mapped(to_radians) : typed_decimals_;
        eo_.mode = options.mode;
        eo_.tolerance = options.tolerance;
        eo_.principal = q.principal();
    }

    Verdict verdict() {
        const Comparison main = compare(*answer_, decimals_, q_.expected(), eo_);
        if (std::optional<Verdict> v = right(main)) return finish(std::move(*v));
        if (std::optional<Verdict> v = misconception()) return finish(std::move(*v));
        if (std::optional<Verdict> v = unit_slip()) return finish(std::move(*v));
        return finish(diagnosis(main));
    }

private:
    static Value to_radians(const Value& v) { return Value::scalar(v.components[0] * GiNaC::Pi / 180); }

    Verdict finish(Verdict v) const {
        v.parsed = reading_.plain;
        v.parsed_latex = reading_.latex;
        return v;
    }

    /// An equal answer still has to be worked out, and be exact where exact is asked.
    Verdict equal_verdict(const Comparison& c, std::string message) const {
        if (options_.form != AnswerForm::any && !reading_.undone.empty())
            return make(feedback::not_evaluated,
                        "This has the right value, but " + reading_.undone + ": the exercise asks you to do that work.");
        if (options_.mode == GradingMode::exact && reading_.decimals.any)
            return near_miss_verdict(Outcome::decimal_when_exact, q_);
        if (options_.form != AnswerForm::any && !reading_.unsimplified.empty()) {
            Verdict v = make(feedback::not_simplest,
                             "Right, but not in simplest form (" + reading_.unsimplified + "); simplest is " +
                                 (q_.degrees() ? degrees_formula(q_.expected().exact[0]) : show(q_.expected().value())).text + ".",
                             options_.form == AnswerForm::simplest ? 0 : 1);
            v.correct = options_.form != AnswerForm::simplest;
            return v;
        }
        if (c.by_decimals) message = "Correct to the precision you gave.";
        return make(feedback::correct, std::move(message), 1);
    }

    /// The key, another right answer (−q), a rule (any axis of the identity), or nearly so.
    std::optional<Verdict> right(const Comparison& main) const {
        if (main.outcome == Outcome::equal) return equal_verdict(main, "Correct.");
        std::optional<Outcome> near;
        if (near_miss(main.outcome)) near = main.outcome;
        for (const auto& alt : q_.accepted()) {
            const Comparison c = compare(*answer_, decimals_, alt.value, eo_);
            if (c.outcome == Outcome::equal) return equal_verdict(c, alt.message);
            if (!near && near_miss(c.outcome)) near = c.outcome;
        }
        if (auto message = q_.accepted_by_rule(reading_.value)) return equal_verdict(main, *message);
        if (near) return near_miss_verdict(*near, q_);
        return std::nullopt;
    }

    /// A misconception: the same equivalence, decimals allowed at their stated precision.
    std::optional<Verdict> misconception() const {
        EquivalenceOptions mo;
        mo.mode = options_.mode == GradingMode::numeric ? GradingMode::numeric : GradingMode::automatic;
        if (options_.mode == GradingMode::numeric) mo.tolerance = options_.tolerance;
        mo.require_figures = false;
        for (const auto& m : q_.mistakes()) {
            const Comparison c = compare(*answer_, decimals_, m.value, mo);
            if (c.outcome == Outcome::equal || c.outcome == Outcome::not_principal) {
                Verdict v;
                v.feedback = {m.code};
                v.message = m.message;
                return v;
            }
        }
        return std::nullopt;
    }

    /// An angle right in the other unit: typed in radians where a bare number is read in
    /// degrees (2.967 for 170°), or in degrees where it is read in radians (3 cis 180).
    std::optional<Verdict> unit_slip() const {
        if (bare_degrees_) {
            const Comparison c = compare(Operand::of(as_typed_), typed_decimals_, q_.expected(), eo_);
            if (c.outcome == Outcome::equal || c.outcome == Outcome::not_principal)
                return make(feedback::radians_as_degrees,
                            "That angle is right in radians, but a bare number is read in degrees here: write it "
                            "in degrees (" + degrees_formula(q_.expected().exact[0]).text + ") or with π.");
        }
        const Value& v = reading_.value;
        if (v.kind == Kind::polar && GiNaC::is_a<GiNaC::numeric>(v.components[1]) && !v.components[1].is_zero()) {
            const auto as_degrees = [](const Value& p) { return Value::polar(p.components[0], p.components[1] * GiNaC::Pi / 180); };
            const Comparison c = compare(Operand::of(as_degrees(v)), decimals_.mapped(as_degrees), q_.expected(), eo_);
            if (c.outcome == Outcome::equal || c.outcome == Outcome::not_principal)
                return make(feedback::degrees_as_radians,
                            "That angle is right in degrees, but a bare number is read in radians: write " +
                                text(v.components[1]) + "° (or the angle in radians, with π).");
        }
        return std::nullopt;
    }

    /// What is wrong, said as precisely as the comparison allows: the kind, the quadrant, one
    /// sign, some components; undecided where neither was proven; else not the answer.
    Verdict diagnosis(const Comparison& main) const {
        if (main.outcome == Outcome::wrong_kind) return make(feedback::wrong_kind, wrong_kind_message(main, *answer_, q_));
        if (main.argument_quadrant)
            return make(feedback::argument_quadrant,
                        "The modulus is right but the angle is in the wrong quadrant: look again at the "
                        "signs of the real and imaginary parts.");
        const std::size_t n = main.components.size();
        std::size_t equal = 0, negated = 0, negated_at = 0;
        std::vector<std::string> wrong;
        for (std::size_t i = 0; i < n; ++i) {
            if (main.components[i] == ComponentMatch::equal) {
                ++equal;
                continue;
            }
            wrong.push_back(component_name(q_.expected().kind, i));
            if (main.components[i] == ComponentMatch::negated) {
                ++negated;
                negated_at = i;
            }
        }
        const bool partial = options_.partial_components && n > 1 && equal > 0;
        const double share = n ? static_cast<double>(equal) / static_cast<double>(n) : 0.0;
        if (negated == 1 && equal + 1 == n) {
            Verdict v = make(feedback::sign_error,
                             n == 1 ? std::string("The sign is wrong.")
                                    : "One component has the wrong sign: check the " +
                                          component_name(q_.expected().kind, negated_at) + ".");
            if (partial) {
                v.feedback.push_back(feedback::partly_correct);
                v.score = share;
            }
            return v;
        }
        if (partial)
            return make(feedback::partly_correct,
                        fmt::format("{} of {} components are right; check the {}.", equal, n, join_names(wrong)), share);
        if (main.undecided) return make(feedback::undecided, kUndecidedMessage);
        if (auto why = q_.inadmissible(reading_.value)) return make(why->first.c_str(), why->second);
        return make(feedback::incorrect, "This is not the expected answer.");
    }

    const PreparedQuestion& q_;
    const GradingOptions& options_;
    Reading reading_;
    const Value as_typed_;
    const bool bare_degrees_;
    const AnswerDecimals typed_decimals_;
    std::optional<Operand> answer_;
    AnswerDecimals decimals_;
    EquivalenceOptions eo_;
};

Verdict check_read_answer(const PreparedQuestion& q, const GradingOptions& options, std::string_view typed) {
    if (blank(typed)) return make(feedback::missing, kMissingMessage);
    Reading reading;
    try {
        reading = read_answer(typed);
    } catch (const ReadError& e) {
        if (e.resource_bound()) return make(feedback::undecided, kTooLargeToDecideMessage);
        return make(feedback::unreadable, unreadable_message(e.column(), e.what()));
    } catch (const std::exception& e) {
        return make(feedback::unreadable, unreadable_message(1, e.what()));
    }
    return AnswerCheck(q, options, typed, std::move(reading)).verdict();
}

}  // namespace

Verdict check_answer(const Family& family, const Params& params, const std::string& part,
                     const GradingOptions& options, std::string_view typed) {
    return check_answer(*prepare_question(family, params, part), options, typed);
}

}  // namespace hamilton
