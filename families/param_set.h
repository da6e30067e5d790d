// A family's parameters read and checked: each text through the answer reader.
#pragma once

#include "algebra/format.h"
#include "algebra/quaternion.h"
#include "algebra/rotation.h"
#include "families/family.h"

#include <ginac/ex.h>

#include <array>
#include <string>
#include <utility>

namespace hamilton {

/// Params of one family, with defaults filled in and unknown names refused.
/// Every accessor throws ParamError naming the parameter, with a reason that says
/// what the text should have been ("cannot read \"12o deg\" as an angle: …").
class ParamSet {
public:
    ParamSet(const Family& family, const Params& given);

    const std::string& text(const std::string& name) const;
    std::pair<GiNaC::ex, GiNaC::ex> complex(const std::string& name) const;   ///< (re, im), any complex
    std::pair<GiNaC::ex, GiNaC::ex> nonzero_complex(const std::string& name) const;
    Quaternion quaternion(const std::string& name) const;
    Quaternion nonzero_quaternion(const std::string& name) const;
    Vec3 point(const std::string& name) const;
    Vec3 axis(const std::string& name) const;        ///< nonzero
    GiNaC::ex angle(const std::string& name) const;  ///< radians, a rational multiple of π
    /// The angle in the unit the teacher gave it: 72° for "72deg" or "72°", 2π/5 for "2pi/5".
    Formula angle_as_given(const std::string& name) const;
    /// True if the teacher wrote the angle in degrees ("72deg", "72°").
    bool in_degrees(const std::string& name) const;
    GiNaC::ex scalar(const std::string& name) const;
    /// A 3×3 matrix [[a, b, c], [d, e, f], [g, h, i]] of exact reals, row by row.
    std::array<GiNaC::ex, 9> matrix(const std::string& name) const;

    /// The params in the family's order with defaults filled in (what a key records).
    const Params& all() const { return params_; }

private:
    Params params_;
};

/// An exact angle (radians) written in degrees: 90°, −45°, 22.5°.
Formula degrees_formula(const GiNaC::ex& radians);

}  // namespace hamilton
