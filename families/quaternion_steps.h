// Worked steps for quaternion products, shared by the quaternion and rotation families.
#pragma once

#include "algebra/quaternion.h"
#include "algebra/rotation.h"
#include "families/solution.h"

#include <string>
#include <vector>

namespace hamilton {

/// p q expanded term by term as in the notes — (8 + 4i + 6j) + (12i + 6i² + 9ij) + … —
/// then i² = j² = k² = −1, ij = k, jk = i, ki = j (and their reverses) applied and
/// the components collected. Appends two steps; returns p q.
Quaternion expand_product(const Formula& lhs, const Quaternion& p, const Quaternion& q, std::vector<Step>& steps,
                          const Formula& title = prose("Expand the product term by term"));

/// A one-line product step "lhs = (p)(q) = pq" for products whose expansion was shown before;
/// `note` is the sentence after the title.
Quaternion quick_product(const Formula& title, const Formula& lhs, const Quaternion& p, const Quaternion& q,
                         std::vector<Step>& steps, const Formula& note = {});

/// Normalise the axis and build q = cos(θ/2) + sin(θ/2) n̂ (suffix " 1" names the axis of
/// rotation 1): appends the two steps, returns q.
Quaternion build_rotation(const Vec3& axis, const GiNaC::ex& angle, std::vector<Step>& steps,
                          const std::string& qname = "q", const std::string& suffix = "");

}  // namespace hamilton
