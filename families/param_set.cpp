// Reading a family's parameters with the same reader students' answers go through.
#include "families/param_set.h"

#include "algebra/exact.h"
#include "algebra/reader.h"

#include <fmt/format.h>
#include <ginac/ginac.h>

namespace hamilton {

using GiNaC::ex;

namespace {

constexpr std::size_t kMaxParamLength = 200;
constexpr std::size_t kMaxMatrixLength = 600;  // nine entries such as (sqrt(6)-sqrt(2))/4

Reading read_param(const std::string& name, const std::string& text, const std::string& what,
                   std::size_t max_length = kMaxParamLength) {
    if (text.size() > max_length)
        throw ParamError(name, "the value of " + name + " is longer than " + std::to_string(max_length) + " characters");
    try {
        return read_answer(text);
    } catch (const ReadError& e) {
        throw ParamError(name, "cannot read \"" + text + "\" as " + what + ": " + e.what());
    }
}

bool all_real(const Value& v) {
    for (const ex& c : v.components)
        if (!is_exact_real(c)) return false;
    return true;
}

/// A function of something other than a rational multiple of π (tan 1, e^2, atan 3).
bool has_transcendental_function(const ex& e) {
    if (GiNaC::is_a<GiNaC::function>(e))
        for (std::size_t i = 0; i < e.nops(); ++i)
            if (!rational_multiple_of_pi(e.op(i))) return true;
    for (std::size_t i = 0; i < e.nops(); ++i)
        if (has_transcendental_function(e.op(i))) return true;
    return false;
}

/// A point, axis, complex number or quaternion: read, and made of exact numbers. Solving with
/// steps squares, normalises and rotates these values exactly: tan 1 in an axis made one
/// rotation.point take 9 s (a fuzzer find), and no exercise needs it.
Reading read_exact_param(const std::string& name, const std::string& text, const std::string& what,
                         std::size_t max_length = kMaxParamLength) {
    Reading r = read_param(name, text, what, max_length);
    for (const ex& c : r.value.components)
        if (has_transcendental_function(c))
            throw ParamError(name, "cannot use \"" + text + "\": give exact numbers such as 3/2 or sqrt(2), and functions "
                                   "only of rational multiples of pi such as cos(pi/7)");
    return r;
}

}  // namespace

ParamSet::ParamSet(const Family& family, const Params& given) {
    const auto infos = family.params();
    for (const auto& [name, text] : given) {
        bool known = false;
        for (const auto& p : infos) known = known || p.name == name;
        if (!known) throw ParamError(name, std::string(family.name()) + " has no parameter \"" + name + "\"");
    }
    for (const auto& p : infos) {
        const std::string* found = nullptr;
        for (const auto& [name, text] : given)
            if (name == p.name) found = &text;
        if (found)
            params_.emplace_back(p.name, *found);
        else if (!p.default_text.empty())
            params_.emplace_back(p.name, p.default_text);
        else
            throw ParamError(p.name, std::string(family.name()) + " needs the parameter \"" + p.name + "\"");
    }
}

const std::string& ParamSet::text(const std::string& name) const {
    for (const auto& [n, t] : params_)
        if (n == name) return t;
    throw ParamError(name, "no parameter \"" + name + "\"");
}

namespace {
/// r(cos θ + i sin θ) as x + yi.
std::pair<ex, ex> cartesian(const Value& polar) {
    return {canonical(polar.components[0] * exact_cos(polar.components[1])),
            canonical(polar.components[0] * exact_sin(polar.components[1]))};
}
}  // namespace

std::pair<ex, ex> ParamSet::complex(const std::string& name) const {
    const Reading r = read_exact_param(name, text(name), "a complex number");
    const Value& v = r.value;
    if (v.kind == Kind::scalar && all_real(v)) return {v.components[0], 0};
    if (v.kind == Kind::complex && all_real(v)) return {v.components[0], v.components[1]};
    if (v.kind == Kind::polar && all_real(v)) return cartesian(v);
    throw ParamError(name, "cannot read \"" + text(name) + "\" as a complex number x + yi");
}

std::pair<ex, ex> ParamSet::nonzero_complex(const std::string& name) const {
    auto z = complex(name);
    if (z.first.is_zero() && z.second.is_zero()) throw ParamError(name, name + " must not be 0");
    return z;
}

Quaternion ParamSet::quaternion(const std::string& name) const {
    const Reading r = read_exact_param(name, text(name), "a quaternion");
    const Value& v = r.value;
    if (!all_real(v)) throw ParamError(name, "cannot read \"" + text(name) + "\" as a quaternion with real components");
    switch (v.kind) {
        case Kind::scalar: return {v.components[0], 0, 0, 0};
        case Kind::complex: return {v.components[0], v.components[1], 0, 0};
        // cos θ + i sin θ reads as a polar form: a quaternion in the plane of 1 and i
        case Kind::polar: {
            const auto [x, y] = cartesian(v);
            return {x, y, 0, 0};
        }
        case Kind::quaternion: return Quaternion::of(v);
        default: throw ParamError(name, "cannot read \"" + text(name) + "\" as a quaternion w + xi + yj + zk");
    }
}

Quaternion ParamSet::nonzero_quaternion(const std::string& name) const {
    Quaternion q = quaternion(name);
    if (q.is_zero()) throw ParamError(name, name + " must not be the zero quaternion");
    return q;
}

Vec3 ParamSet::point(const std::string& name) const {
    const Reading r = read_exact_param(name, text(name), "a point");
    const Value& v = r.value;
    if (all_real(v)) {
        if (v.kind == Kind::point) return {v.components[0], v.components[1], v.components[2]};
        if (v.kind == Kind::quaternion && v.components[0].is_zero())
            return {v.components[1], v.components[2], v.components[3]};
    }
    throw ParamError(name, "cannot read \"" + text(name) + "\" as a point (x, y, z)");
}

Vec3 ParamSet::axis(const std::string& name) const {
    Vec3 v = point(name);
    if (v[0].is_zero() && v[1].is_zero() && v[2].is_zero())
        throw ParamError(name, "the axis " + name + " must not be the zero vector");
    return v;
}

ex ParamSet::angle(const std::string& name) const {
    const Reading r = read_param(name, text(name), "an angle");
    if (r.value.kind != Kind::scalar || !rational_multiple_of_pi(r.value.components[0]))
        throw ParamError(name, "cannot read \"" + text(name) +
                                   "\" as an angle: give a rational multiple of pi such as 120deg or 2pi/3");
    return r.value.components[0];
}

bool ParamSet::in_degrees(const std::string& name) const {
    const std::string& t = text(name);
    return t.find("deg") != std::string::npos || t.find("\u00b0") != std::string::npos;
}

Formula ParamSet::angle_as_given(const std::string& name) const {
    const ex radians = angle(name);
    return in_degrees(name) ? degrees_formula(radians) : show(radians);
}

Formula degrees_formula(const ex& radians) {
    const ex degrees_value = canonical(radians * 180 / GiNaC::Pi);
    // 22.5°, as typed, rather than 45/2°
    if (GiNaC::is_a<GiNaC::numeric>(degrees_value) && !GiNaC::ex_to<GiNaC::numeric>(degrees_value).is_integer()) {
        const GiNaC::numeric v = GiNaC::ex_to<GiNaC::numeric>(degrees_value);
        for (int digits = 1; digits <= 3; ++digits) {
            if (!(v * GiNaC::numeric(10).power(digits)).is_integer()) continue;
            // a decimal with at most 3 places: the double prints it exactly at that precision
            const std::string n = fmt::format("{:.{}f}", v.to_double(), digits);
            return {n + "\u00b0", n + "^\\circ"};
        }
    }
    const Formula d = show(degrees_value);
    return {d.text + "\u00b0", d.latex + "^\\circ"};
}

ex ParamSet::scalar(const std::string& name) const {
    const Reading r = read_param(name, text(name), "a number");
    if (r.value.kind != Kind::scalar || !is_exact_real(r.value.components[0]))
        throw ParamError(name, "cannot read \"" + text(name) + "\" as a real number");
    return r.value.components[0];
}

std::array<ex, 9> ParamSet::matrix(const std::string& name) const {
    const Reading r = read_exact_param(name, text(name), "a matrix", kMaxMatrixLength);
    if (r.value.kind != Kind::matrix || !all_real(r.value))
        throw ParamError(name, "cannot read \"" + text(name) + "\" as a 3×3 matrix [[a, b, c], [d, e, f], [g, h, i]]");
    std::array<ex, 9> m;
    for (std::size_t k = 0; k < 9; ++k) m[k] = r.value.components[k];
    return m;
}

}  // namespace hamilton
