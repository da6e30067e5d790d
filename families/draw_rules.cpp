#include "families/draw_rules.h"

#include "algebra/exact.h"
#include "common/text.h"
#include "families/family.h"
#include "families/param_set.h"

#include <ginac/ginac.h>

#include <algorithm>

namespace hamilton {

DrawRules DrawRules::overridden_by(const DrawRules& over) const {
    DrawRules out = *this;
    if (over.on_axis) out.on_axis = over.on_axis;
    if (over.zero_components) out.zero_components = over.zero_components;
    if (over.max_denominator) out.max_denominator = over.max_denominator;
    if (over.max_answer_length) out.max_answer_length = over.max_answer_length;
    if (over.balance) out.balance = over.balance;
    if (over.n_range) out.n_range = over.n_range;
    return out;
}

bool DrawRules::empty() const {
    return !on_axis && !zero_components && !max_denominator && !max_answer_length && !balance && !n_range &&
           same_in_every_variant.empty();
}

bool DrawRules::shares(const std::string& name) const {
    if (name == "n" && n_range) return false;
    return std::find(same_in_every_variant.begin(), same_in_every_variant.end(), name) != same_in_every_variant.end();
}

std::string DrawRules::describe() const {
    std::string out;
    const auto add = [&](const std::string& item) { out += (out.empty() ? "" : ", ") + item; };
    const auto flag = [](bool b) { return std::string(b ? "true" : "false"); };
    if (on_axis) add("on_axis: " + flag(*on_axis));
    if (zero_components) add("zero_components: " + flag(*zero_components));
    if (max_denominator) add("max_denominator: " + std::to_string(*max_denominator));
    if (max_answer_length) add("max_answer_length: " + std::to_string(*max_answer_length));
    if (balance) add("balance: " + flag(*balance));
    if (n_range) add("n: [" + std::to_string(n_range->first) + ", " + std::to_string(n_range->second) + "]");
    return "{" + out + "}";
}

namespace {

long denominator_of(const GiNaC::numeric& n) {
    long out = 1;
    for (const GiNaC::numeric& part : {n.real(), n.imag()}) {
        if (!part.is_rational()) continue;
        const GiNaC::numeric d = part.denom();
        // a denominator past a long is past every bound a spec can set
        out = std::max(out, d.is_pos_integer() && d < GiNaC::numeric(kMaxDrawBound) * 1000 ? d.to_long()
                                                                                             : kMaxDrawBound * 1000);
    }
    return out;
}

/// The zeros among a parameter's components, read as the family reads it.
bool has_zero_component(const ParamSet& ps, const ParamInfo& p) {
    std::vector<GiNaC::ex> parts;
    switch (p.type) {
    case ParamType::complex: {
        const auto [re, im] = ps.complex(p.name);
        parts = {re, im};
        break;
    }
    case ParamType::quaternion: {
        const Quaternion q = ps.quaternion(p.name);
        parts = {q.w(), q.x(), q.y(), q.z()};
        break;
    }
    case ParamType::point: {
        const Vec3 v = ps.point(p.name);
        parts = {v[0], v[1], v[2]};
        break;
    }
    default:
        return false;
    }
    return std::any_of(parts.begin(), parts.end(), [](const GiNaC::ex& c) { return canonical(c).is_zero(); });
}

bool is_drawn(const Params& drawn, const std::string& name) {
    return std::any_of(drawn.begin(), drawn.end(), [&](const auto& kv) { return kv.first == name; });
}

}  // namespace

long largest_denominator(const GiNaC::ex& e) {
    if (GiNaC::is_a<GiNaC::numeric>(e)) return denominator_of(GiNaC::ex_to<GiNaC::numeric>(e));
    if (GiNaC::is_a<GiNaC::power>(e)) return largest_denominator(e.op(0));  // √2 is no fraction
    long out = 1;
    for (std::size_t i = 0; i < e.nops(); ++i) out = std::max(out, largest_denominator(e.op(i)));
    return out;
}

long largest_denominator(const PartAnswer& a) {
    long d = 1;
    for (const GiNaC::ex& c : a.value.components) d = std::max(d, largest_denominator(canonical(c)));
    return d;
}

std::size_t characters_of(const PartAnswer& a) { return code_points(show_answer(a).text); }

std::optional<std::string> broken_draw_rule(const DrawRules& rules, const Family& family, const Params& drawn,
                                            const Solution& solution) {
    if (rules.on_axis.value_or(true) == false || rules.zero_components.value_or(true) == false) {
        const ParamSet ps(family, solution.params);
        for (const ParamInfo& p : family.params()) {
            if (!is_drawn(drawn, p.name)) continue;
            const bool axis_rule = rules.on_axis == false && p.type == ParamType::complex;
            const bool zero_rule = rules.zero_components == false;
            if ((axis_rule || zero_rule) && has_zero_component(ps, p))
                return p.name + " = " + ps.text(p.name) + (axis_rule ? " lies on an axis" : " has a zero component");
        }
    }
    for (const PartAnswer& a : solution.answers) {
        const std::string which = a.part.empty() ? "the answer" : "the answer " + a.part;
        if (rules.max_denominator) {
            const long d = largest_denominator(a);
            if (d > *rules.max_denominator)
                return which + " has the denominator " + std::to_string(d) + ", more than " +
                       std::to_string(*rules.max_denominator);
        }
        if (rules.max_answer_length) {
            const std::size_t n = characters_of(a);
            if (n > static_cast<std::size_t>(*rules.max_answer_length))
                return which + " is " + std::to_string(n) + " characters long, more than " +
                       std::to_string(*rules.max_answer_length);
        }
    }
    return std::nullopt;
}

}  // namespace hamilton
