// Equivalence of a typed answer with an expected value: kind adaptation, exact components, decimal rules.
#pragma once

#include "algebra/angle.h"
#include "algebra/exact_zero.h"
#include "algebra/reader.h"
#include "algebra/value.h"
#include "families/grading_options.h"

#include <ginac/ex.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hamilton {

/// A value prepared for many comparisons: canonical components and their double
/// approximations (the fast reject), computed once. Built for expected answers,
/// misconceptions and for the typed answer alike.
struct Operand {
    Kind kind = Kind::scalar;
    std::vector<GiNaC::ex> exact;   ///< canonical components, the contract's layout
    std::vector<double> approx;     ///< approx(exact[i]); NaN where no double exists
    double magnitude = 0;           ///< Euclidean norm of the components (r for polar)

    /// Throws nothing: a component that canonical() rejects is kept as read.
    static Operand of(const Value& v);
    Value value() const { return {kind, exact}; }
};

/// An answer's decimal literals, prepared for compare(): each literal's precision and the
/// answer read with that literal moved (probe_decimals), so that the decimal rule
/// (grader/decimal_rule.h) sees which components each literal produces and by how much.
/// Empty: the answer has no decimals and is judged exactly.
struct AnswerDecimals {
    struct Literal {
        GiNaC::numeric half_unit;
        int significant = 0;
        GiNaC::numeric delta;
        std::optional<Operand> moved;  ///< nullopt: it could not be moved, so it bounds nothing
    };
    std::vector<Literal> literals;

    bool any() const { return !literals.empty(); }
    /// The probes of the answer's text; a text whose literals cannot be probed at all gets one
    /// literal of unknown influence (nothing is then accepted by tolerance).
    static AnswerDecimals of(std::string_view typed, const DecimalUse& use);
    /// The same literals for the answer as transformed by f (3 cis 180 read in degrees).
    template <class F>
    AnswerDecimals mapped(F&& f) const {
        AnswerDecimals out = *this;
        for (Literal& l : out.literals)
            if (l.moved) l.moved = Operand::of(f(l.moved->value()));
        return out;
    }
};

/// How one component of an answer relates to the expected one (after adaptation).
/// For the argument of a polar form `negated` means θ ≡ −θₑ (mod 2π).
enum class ComponentMatch : std::uint8_t { equal, negated, different };

enum class Outcome : std::uint8_t {
    equal,               ///< proven equal, or (decimals) accepted by the mode's rule
    not_principal,       ///< polar: right modulo 2π, but θ outside the asked range
    too_imprecise,       ///< auto: right at the stated precision, fewer than 3 significant figures
    too_coarse,          ///< auto: a literal whose last digit is worth more than the key (1.00e400 for ½)
    decimal_when_exact,  ///< exact: decimals that are right at their stated precision
    wrong_kind,          ///< the answer cannot be read as a value of the expected kind
    different,
};

struct Comparison {
    Outcome outcome = Outcome::different;
    bool by_decimals = false;     ///< accepted numerically, not by exact equality
    bool unproven = false;        ///< some component was neither proven equal nor different
    bool undecided = false;       ///< different, but only through components neither proven equal nor different
    bool same_value = false;      ///< wrong_kind, yet the same number (Cartesian for polar)
    bool argument_quadrant = false;  ///< polar: r right, θ ≡ θₑ + π or θ ≡ −θₑ
    std::vector<ComponentMatch> components;  ///< empty for wrong_kind
};

struct EquivalenceOptions {
    GradingMode mode = GradingMode::exact;
    std::optional<double> tolerance;       ///< numeric: absolute; default 0.001·max(1,|value|)
    std::optional<ArgRange> principal;     ///< polar: the range θ must lie in
    bool require_figures = true;           ///< auto: at least 3 significant figures
};

/// The answer as a value of kind `want`, if it is one: a point accepts a pure
/// quaternion (3i + j + 2k) or a complex number with zero real part (3i is the point
/// (3, 0, 0)); a quaternion accepts complex numbers, polar forms and reals (embedded);
/// a complex number accepts reals, polar forms and quaternions with zero j and k parts;
/// a real accepts a complex number or quaternion whose other parts are exactly zero;
/// a polar form and a matrix accept only their own kind. Zero parts must be proven zero.
std::optional<Operand> adapt(const Operand& given, Kind want);

/// θ₁ ≡ θ₂ (mod 2π), proven: through a rational multiple of π when the difference is
/// one, else through exact cos and sin of both angles. Never yes on a guess.
Truth angles_congruent(const GiNaC::ex& a, const GiNaC::ex& b);

/// (cos θ, sin θ) exactly, splitting θ = qπ + rest so that π − atan 2 works too.
std::pair<GiNaC::ex, GiNaC::ex> exact_cos_sin(const GiNaC::ex& theta);

/// Compares an answer (as read, with its decimal literals) with an expected value:
///  * exact equality component by component (equal_exactly; Truth::unknown is never equal);
///  * polar: r equal, θ ≡ θₑ (mod 2π), then θ in the principal range when one is asked;
///  * an answer with decimals that is not exactly equal: `auto` accepts it when every
///    component lies within the tolerance the decimal rule gives it (decimal_rule.h: the
///    literals that produce it, each by its own last digit; none: exactly), and
///    `too_imprecise` when a literal that sets a tolerance has fewer than 3 significant
///    figures or is too coarse to state the key's size; `exact` says `decimal_when_exact`
///    where `auto` would accept. `numeric` accepts any answer, decimals or not, within its
///    absolute tolerance per component.
Comparison compare(const Operand& answer, const AnswerDecimals& decimals, const Operand& expected,
                   const EquivalenceOptions& options);
/// The same for an answer read from `typed`.
Comparison compare(std::string_view typed, const Reading& answer, const Value& expected,
                   const EquivalenceOptions& options);

/// The tolerance numeric mode allows one component: the option's, else 0.001·max(1, |c|) of
/// the expected component c. Per component, as Moodle's Cloze fields check it, so `grade` and
/// the LMS agree (100 + 1.09i is not 100 + i within 0.001 in either).
double numeric_tolerance(double expected_component, const EquivalenceOptions& options);

}  // namespace hamilton
