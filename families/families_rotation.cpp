// The rotation families: the rotation quaternion, rotating points and triangles by q r q⁻¹,
// composing rotations, and the rotation matrix.
#include "algebra/exact.h"
#include "families/family_kit.h"
#include "families/operation_steps.h"
#include "families/param_set.h"
#include "families/quaternion_steps.h"

#include <ginac/ginac.h>

namespace hamilton {

using namespace GiNaC;

namespace {

const ParamInfo kAxis{"axis", ParamType::axis, "the axis (l, m, n), any length", ""};
const ParamInfo kAngle{"angle", ParamType::angle, "the angle, anticlockwise about the axis (120deg, 2pi/3)", ""};

Formula vec_sym(const std::string& name) { return sym(name, "\\vec{" + name + "}"); }

/// The vector from one point to another, AB: \vec's arrow is one letter wide, so it would
/// stand over B alone; \overrightarrow spans both.
std::string segment_latex(const std::string& from, const std::string& to) {
    return "\\overrightarrow{" + from + to + "}";
}

}  // namespace

/// q⁻¹ = q̄ for a unit quaternion, with |q|² = 1 shown.
Quaternion unit_inverse(const Quaternion& q, std::vector<Step>& steps) {
    const std::vector<ex> squares = squares_of({q.w(), q.x(), q.y(), q.z()});
    const Quaternion inv = q.inverse();
    steps.push_back(make_step(inline_math(sym("q")) + prose(" is a unit quaternion, so its inverse is its conjugate"),
                              {line(sym("|q|^2"), raw_sum(squares)), cont(show(q.squaredNorm())),
                               line(sym("q^-1", "q^{-1}"), sym("conj(q)/|q|^2", "\\frac{\\bar{q}}{|q|^2}")),
                               cont(show(inv))},
                              inv.to_value()));
    return inv;
}

/// When cos(θ/2) has no closed form (20°, 40°, π/7), the product (q r) q⁻¹ is quadratic in
/// c = cos(θ/2), s = sin(θ/2), and the key speaks of cos θ, sin θ: this step shows that
/// reduction — each coordinate as A c² + B s² + C cs, then with c² = (1 + cos θ)/2,
/// s² = (1 − cos θ)/2, cs = (sin θ)/2. Nothing is added at table angles, whose values are
/// numbers a student multiplies directly.
void half_angle_reduction(const Vec3& axis, const ex& angle, const Vec3& point, const std::string& name,
                          std::vector<Step>& steps) {
    const ex half = canonical(angle / 2);
    if (!is_ex_the_function(exact_cos(half), cos)) return;
    const symbol c("c"), s("s");
    const Vec3 n = normalise(axis);
    const Quaternion qs{c, s * n[0], s * n[1], s * n[2]}, conj{c, -s * n[0], -s * n[1], -s * n[2]};
    const Quaternion image = qs * Quaternion::pure(point[0], point[1], point[2]) * conj;
    const ex cos_full = exact_cos(angle), sin_full = exact_sin(angle);
    const Formula cos_name = sym("cos(theta)", "\\cos\\theta"), sin_name = sym("sin(theta)", "\\sin\\theta");
    std::vector<MathLine> lines;
    Vec3 reduced;
    const char* coord[3] = {"x", "y", "z"};
    const std::array<ex, 3> parts{image.x(), image.y(), image.z()};
    for (int i = 0; i < 3; ++i) {
        const ex p = expand(parts[i]);
        const ex a = p.coeff(c, 2).coeff(s, 0), b = p.coeff(s, 2).coeff(c, 0), ab = p.coeff(c, 1).coeff(s, 1);
        // c² + s² = 1 turns A c² + B s² into (A + B)/2 + (A − B)/2 cos θ; 2cs = sin θ
        const ex constant = canonical((a + b) / 2), along_cos = canonical((a - b) / 2), along_sin = canonical(ab / 2);
        reduced[i] = canonical(constant + along_cos * cos_full + along_sin * sin_full);
        lines.push_back(line(sym(name + "'_" + coord[i], name + "'_" + coord[i]),
                             show_linear({{a, sym("c^2", "c^2")}, {b, sym("s^2", "s^2")}, {ab, sym("c s", "cs")}})));
        lines.push_back(cont(show_linear({{constant, Formula()}, {along_cos, cos_name}, {along_sin, sin_name}})));
    }
    lines.push_back(line(sym(name + "'"), show_point(reduced)));
    steps.push_back(make_step("Simplify with the double-angle formulas", lines, std::nullopt,
                              prose("With ") + inline_math("c = cos(θ/2)", "c = \\cos\\tfrac{\\theta}{2}") + prose(" and ") +
                                  inline_math("s = sin(θ/2)", "s = \\sin\\tfrac{\\theta}{2}") + prose(": ") +
                                  inline_math("c² + s² = 1", "c^2 + s^2 = 1") + prose(", ") +
                                  inline_math("c² − s² = cos θ", "c^2 - s^2 = \\cos\\theta") + prose(" and ") +
                                  inline_math("2cs = sin θ", "2cs = \\sin\\theta") +
                                  prose(", so every product of the half angles is a cosine or sine of ") + inline_math("θ", "\\theta") +
                                  prose(" itself.")));
}

/// q r, the point as a pure quaternion multiplied by q: one step.
Quaternion times_point(const Quaternion& q, const Vec3& point, const std::string& name, std::vector<Step>& steps) {
    const Quaternion r = Quaternion::pure(point[0], point[1], point[2]);
    return quick_product(prose("Compute ") + inline_math("q " + name, "q\\," + name), sym("q " + name), q, r, steps,
                         prose("With ") + inline_math(sym(name + " = ") + show(r)) + prose(" as a pure quaternion."));
}

/// (q r) q⁻¹: one step.
Quaternion times_inverse(const Quaternion& qr, const Quaternion& inv, const std::string& name, std::vector<Step>& steps) {
    return quick_product(prose("Then ") + inline_math("(q " + name + ") q⁻¹", "(q\\," + name + ")\\,q^{-1}"),
                         sym("(q " + name + ") q^-1", "(q\\," + name + ")\\,q^{-1}"), qr, inv, steps);
}

/// q r, then (q r) q⁻¹, then the point read off: three steps, the image.
Vec3 rotate_steps(const Quaternion& q, const Quaternion& inv, const Vec3& point, const std::string& name,
                  std::vector<Step>& steps, const Vec3& axis, const ex& angle) {
    const Quaternion qr = times_point(q, point, name, steps);
    const Quaternion image = times_inverse(qr, inv, name, steps);
    const Vec3 out{image.x(), image.y(), image.z()};
    half_angle_reduction(axis, angle, point, name, steps);
    steps.push_back(make_step("Read off the rotated point: the scalar part is 0, as it must be",
                              {line(sym(name + "'"), show_point(out))}, point_value(out)));
    return out;
}

namespace {

Vec3 rotate_by(const Vec3& axis, const ex& angle, const Vec3& point) {
    return rotate(rotation_quaternion(axis, angle), point);
}

Formula rotation_phrase(const ParamSet& p) {
    return turn_phrase(p, "angle") + prose(" about the axis ") + inline_math(vec_sym("v") + sym(" = ") + show_point(p.axis("axis")));
}

/// The misconceptions of a rotated point: double angle, clockwise, raw axis.
std::vector<Misconception> point_mistakes(const Vec3& axis, const ex& angle, const Vec3& point) {
    std::vector<Misconception> out;
    const Vec3 right = rotate_by(axis, angle, point);
    auto add = [&](Feedback code, const Vec3& v, const std::string& msg) {
        Value val = point_value(v), ok = point_value(right);
        bool same = true;
        for (int i = 0; i < 3; ++i) same = same && canonical(val.components[i] - ok.components[i]).is_zero();
        if (!same) out.push_back({code, val, msg});
    };
    add(Feedback::full_angle, rotate_by(axis, 2 * angle, point),
        "q was built with the full angle θ: use cos(θ/2) + sin(θ/2) n̂, which rotates by θ.");
    add(Feedback::wrong_direction, rotate_by(axis, -angle, point),
        "That is the clockwise rotation: anticlockwise about the axis means q = cos(θ/2) + sin(θ/2) n̂ with θ positive.");
    if (!canonical(length(axis) - 1).is_zero()) {
        const ex c = exact_cos(angle / 2), s = exact_sin(angle / 2);
        const Quaternion raw(c, s * axis[0], s * axis[1], s * axis[2]);
        const Quaternion r = Quaternion::pure(point[0], point[1], point[2]);
        const Quaternion with_conj = raw * r * raw.conjugate(), with_inv = raw * r * raw.inverse();
        add(Feedback::axis_not_normalised, {with_conj.x(), with_conj.y(), with_conj.z()},
            "The axis must be a unit vector: divide it by its length before building q.");
        add(Feedback::axis_not_normalised, {with_inv.x(), with_inv.y(), with_inv.z()},
            "The axis must be a unit vector: divide it by its length before building q.");
    }
    return out;
}

/// The rotation quaternion's typical mistakes: full angle, clockwise, raw axis (each also negated).
std::vector<Misconception> rotation_quaternion_mistakes(const Vec3& axis, const ex& angle) {
    const Quaternion q = rotation_quaternion(axis, angle);
    // each mistake as typed first, then its negative (the same rotation): where two
    // coincide (θ = 120°: −q̄ is the full-angle quaternion) the one typed as such is named
    std::vector<Misconception> primary, negated;
    auto add = [&](Feedback code, const Quaternion& m, const std::string& msg) {
        if (m != q && m != -q) {
            primary.push_back({code, m.to_value(), msg});
            negated.push_back({code, (-m).to_value(), msg});
        }
    };
    const Vec3 n = normalise(axis);
    add(Feedback::full_angle, Quaternion(exact_cos(angle), exact_sin(angle) * n[0], exact_sin(angle) * n[1], exact_sin(angle) * n[2]),
        "Use the half angle: q = cos(θ/2) + sin(θ/2) n̂.");
    add(Feedback::wrong_direction, q.conjugate(), "That quaternion rotates clockwise: the sine term keeps the axis's direction.");
    const ex c = exact_cos(angle / 2), s = exact_sin(angle / 2);
    if (!canonical(length(axis) - 1).is_zero())
        add(Feedback::axis_not_normalised, Quaternion(c, s * axis[0], s * axis[1], s * axis[2]),
            "Normalise the axis first: n̂ = v/|v| makes q a unit quaternion.");
    std::vector<Misconception> out = std::move(primary);
    for (auto& m : negated) out.push_back(std::move(m));
    return out;
}

FunctionFamily* rotation_quaternion_family() {
    return (new FunctionFamily(
        "rotation.quaternion", "the unit quaternion of a rotation", {kAxis, kAngle}, {{"", Kind::quaternion}}))
        ->draws([](Rng& r) { return Params{{"axis", draw_axis(r)}, {"angle", draw_rotation_angle(r)}}; })
        ->solves([](const ParamSet& p) {
            std::vector<Step> steps;
            const Quaternion q = build_rotation(p.axis("axis"), p.angle("angle"), steps);
            return single_answer(prose("Find the unit quaternion q of the rotation") + rotation_phrase(p) + prose("."), steps,
                          q.to_value());
        })
        ->misconceptions_from([](const ParamSet& p, const std::string&) { return rotation_quaternion_mistakes(p.axis("axis"), p.angle("angle")); })
        ->also_accepts([](const ParamSet& p, const std::string&) {
            return negation_accepted(rotation_quaternion(p.axis("axis"), p.angle("angle")));
        })
        ->pictured(Figure::rotation_axes({{"axis", "angle"}}))
        ->leaves_room("7cm");
}

Quaternion quaternion_of(const Value& v) { return {v.components[0], v.components[1], v.components[2], v.components[3]}; }

/// The chain's first step, q, as rotation.quaternion asks it (kAxis, kAngle named axis, angle).
ChainStep q_step(const std::string& axis_name, const std::string& angle_name, const std::string& id,
                 const std::string& symbol, const std::string& symbol_latex, const std::string& label) {
    ChainStep q{{id, Kind::quaternion, symbol_latex, label}, symbol, {},
                [=](const ParamSet& p, const std::vector<Value>&, std::vector<Step>& steps) -> std::optional<Value> {
                    // named as the worked solution names it: q, or q₁ of rotation 1
                    const std::string suffix = id == "q" ? "" : " " + id.substr(1);
                    return build_rotation(p.axis(axis_name), p.angle(angle_name), steps, id, suffix).to_value();
                }};
    q.admissible = [symbol](const ParamSet&, const Value& v) { return rotation_quaternion_guard(v, symbol); };
    q.misconceptions = [=](const ParamSet& p) { return rotation_quaternion_mistakes(p.axis(axis_name), p.angle(angle_name)); };
    q.accepted = [=](const ParamSet& p) {
        const Quaternion right = rotation_quaternion(p.axis(axis_name), p.angle(angle_name));
        return std::vector<Accepted>{{(-right).to_value(), "Correct: −" + symbol + " describes the same rotation as " + symbol + "."}};
    };
    return q;
}

/// rotation.point in steps: q, q⁻¹ (from q), q r (from q), r′ = (q r) q⁻¹ (from q r and q⁻¹),
/// each by the same functions as the worked solution.
StepChain point_chain() {
    ChainStep q = q_step("axis", "angle", "q", "q", "q", "the unit quaternion \\(q\\) of the rotation");
    ChainStep inv{{"qinv", Kind::quaternion, "q^{-1}", "its inverse \\(q^{-1}\\)"}, "q⁻¹", {"q"},
                  [](const ParamSet&, const std::vector<Value>& in, std::vector<Step>& steps) -> std::optional<Value> {
                      return unit_inverse(quaternion_of(in[0]), steps).to_value();
                  }};
    inv.admissible = [](const ParamSet&, const Value& v) { return rotation_quaternion_guard(v, "q⁻¹"); };
    inv.misconceptions = [](const ParamSet& p) {
        const Quaternion right = rotation_quaternion(p.axis("axis"), p.angle("angle"));
        return std::vector<Misconception>{
            {Feedback::incorrect, right.to_value(), "That is q itself: its inverse has the signs of i, j and k changed."}};
    };
    inv.accepted = [](const ParamSet& p) {
        const Quaternion right = rotation_quaternion(p.axis("axis"), p.angle("angle")).inverse();
        return std::vector<Accepted>{{(-right).to_value(), "Correct for −q, which describes the same rotation as q."}};
    };
    ChainStep qr{{"qr", Kind::quaternion, "q\\,r", "the product \\(q\\,r\\)"}, "q r", {"q"},
                 [](const ParamSet& p, const std::vector<Value>& in, std::vector<Step>& steps) -> std::optional<Value> {
                     return times_point(quaternion_of(in[0]), p.point("point"), "r", steps).to_value();
                 }};
    // |q r| = |q| |r| = |r|: a product of another length was made with no unit quaternion
    qr.admissible = [](const ParamSet& p, const Value& v) -> std::optional<Inadmissible> {
        const Vec3 r = p.point("point");
        const Quaternion given = quaternion_of(v);
        if (nearly_zero(given.squaredNorm() - dot(r, r))) return std::nullopt;
        return Inadmissible{std::nullopt, "|q r| is not |r|, so q r was not made with a unit quaternion"};
    };
    qr.misconceptions = [](const ParamSet& p) {
        const Quaternion q = rotation_quaternion(p.axis("axis"), p.angle("angle"));
        const Vec3 v = p.point("point");
        const Quaternion r = Quaternion::pure(v[0], v[1], v[2]);
        std::vector<Misconception> out;
        if (r * q != q * r) out.push_back({Feedback::order_reversed, (r * q).to_value(), "That is r q: the exercise asks for q r (quaternion products don't commute)."});
        return out;
    };
    qr.accepted = [](const ParamSet& p) {
        const Vec3 v = p.point("point");
        const Quaternion right = rotation_quaternion(p.axis("axis"), p.angle("angle")) * Quaternion::pure(v[0], v[1], v[2]);
        return std::vector<Accepted>{{(-right).to_value(), "Correct for −q, which describes the same rotation as q."}};
    };
    ChainStep image{{"point", Kind::point, "r'", "the rotated point \\(r' = (q\\,r)\\,q^{-1}\\)"}, "r′", {"qr", "qinv"},
                    [](const ParamSet&, const std::vector<Value>& in, std::vector<Step>& steps) -> std::optional<Value> {
                        const Quaternion out = times_inverse(quaternion_of(in[0]), quaternion_of(in[1]), "r", steps);
                        // a rotated point is pure: a real part left means q r and q⁻¹ do not belong together
                        if (!nearly_zero(out.w())) return std::nullopt;
                        return point_value({out.x(), out.y(), out.z()});
                    }};
    image.misconceptions = [](const ParamSet& p) { return point_mistakes(p.axis("axis"), p.angle("angle"), p.point("point")); };
    return {{q, inv, qr, image}};
}

FunctionFamily* rotation_point() {
    return (new FunctionFamily(
        "rotation.point", "the rotated point, via q r q⁻¹",
        {{"point", ParamType::point, "the point (x, y, z)", ""}, kAxis, kAngle}, {{"", Kind::point}}))
        ->draws([](Rng& r) {
            Vec3 point = draw_point_vector(r);
            const Vec3 axis = draw_axis_vector(r);
            // a point on the axis does not move: r′ = r is no exercise
            const auto on_axis = [&] {
                const Vec3 n = cross(point, axis);
                return n[0].is_zero() && n[1].is_zero() && n[2].is_zero();
            };
            while (on_axis()) point = draw_point_vector(r);
            return Params{{"point", show_point(point).text}, {"axis", show_point(axis).text},
                          {"angle", draw_rotation_angle(r)}};
        })
        ->solves([](const ParamSet& p) {
            const Vec3 point = p.point("point");
            std::vector<Step> steps;
            const Vec3 axis = p.axis("axis");
            const ex angle = p.angle("angle");
            const Quaternion q = build_rotation(axis, angle, steps);
            const Quaternion inv = unit_inverse(q, steps);
            const Vec3 image = rotate_steps(q, inv, point, "r", steps, axis, angle);
            return single_answer(prose("Using a quaternion, rotate the point ") + inline_math(sym("r = ") + show_point(point)) +
                              rotation_phrase(p) + prose("."),
                          steps, point_value(image));
        })
        ->misconceptions_from([](const ParamSet& p, const std::string&) { return point_mistakes(p.axis("axis"), p.angle("angle"), p.point("point")); })
        ->pictured(Figure::turned_points({"point"}, {"P"}))
        ->leaves_room("7cm")
        ->in_steps(point_chain());
}

/// A vertex rotated by the chain's q: q v q⁻¹ by the worked solution's products.
ChainStep vertex_step(const std::string& id, const std::string& param) {
    return {{id, Kind::point, id + "'", "the image \\(" + id + "'\\) of \\(" + id + "\\)"}, id + "′", {"q"},
            [id, param](const ParamSet& p, const std::vector<Value>& in, std::vector<Step>& steps) -> std::optional<Value> {
                const Quaternion q = quaternion_of(in[0]);
                const Quaternion inv = unit_inverse(q, steps);  // in the worked solution's order
                const Quaternion qv = times_point(q, p.point(param), id, steps);
                const Quaternion image = times_inverse(qv, inv, id, steps);
                if (!nearly_zero(image.w())) return std::nullopt;
                return point_value({image.x(), image.y(), image.z()});
            }};
}

/// The area of the triangle XYZ from the cross product, as one step; `prime` names the
/// vertices ("" for A, B, C; "'" for the rotated A', B', C').
ex area_steps(const Vec3& x, const Vec3& y, const Vec3& z, const std::string& prime, std::vector<Step>& steps) {
    const Vec3 xy{canonical(y[0] - x[0]), canonical(y[1] - x[1]), canonical(y[2] - x[2])};
    const Vec3 xz{canonical(z[0] - x[0]), canonical(z[1] - x[1]), canonical(z[2] - x[2])};
    const Vec3 n = cross(xy, xz);
    const ex area = triangle_area(x, y, z);
    const std::string A = "A" + prime, B = "B" + prime, C = "C" + prime;
    steps.push_back(make_step(
        prose("The area of ") + inline_math(A + B + C, A + B + C) + prose(" from the cross product"),
        {line(sym(A + B, segment_latex(A, B)), show_point(xy)), line(sym(A + C, segment_latex(A, C)), show_point(xz)),
         line(sym(A + B + " x " + A + C, segment_latex(A, B) + "\\times" + segment_latex(A, C)), show_point(n)),
         line(sym("area", "\\text{area}"), sym("|" + A + B + " x " + A + C + "|/2",
                                              "\\tfrac{1}{2}\\left|" + segment_latex(A, B) + "\\times" +
                                                  segment_latex(A, C) + "\\right|")),
         cont(show(area))},
        Value::scalar(area)));
    return area;
}

/// rotation.triangle in steps: q, then A′, B′, C′ from q, then the area from A′, B′, C′.
StepChain triangle_chain() {
    ChainStep area{{"area", Kind::scalar, "\\text{area}", "the area of the triangle"}, "area", {"A", "B", "C"},
                   [](const ParamSet&, const std::vector<Value>& in, std::vector<Step>& steps) -> std::optional<Value> {
                       const auto vec = [](const Value& v) { return Vec3{v.components[0], v.components[1], v.components[2]}; };
                       const ex a = area_steps(vec(in[0]), vec(in[1]), vec(in[2]), "'", steps);
                       if (nearly_zero(a)) return std::nullopt;  // a degenerate triangle has no area to follow
                       return Value::scalar(a);
                   }};
    return {{q_step("axis", "angle", "q", "q", "q", "the unit quaternion \\(q\\) of the rotation"), vertex_step("A", "a"),
             vertex_step("B", "b"), vertex_step("C", "c"), area}};
}

FunctionFamily* rotation_triangle() {
    return (new FunctionFamily(
        "rotation.triangle", "the rotated triangle A'B'C' and its (unchanged) area",
        {{"a", ParamType::point, "vertex A", ""}, {"b", ParamType::point, "vertex B", ""},
         {"c", ParamType::point, "vertex C", ""}, kAxis, kAngle},
        {{"A", Kind::point, "A'", "the image \\(A'\\) of \\(A\\)"},
         {"B", Kind::point, "B'", "the image \\(B'\\) of \\(B\\)"},
         {"C", Kind::point, "C'", "the image \\(C'\\) of \\(C\\)"},
         {"area", Kind::scalar, "\\text{area}", "the area of the triangle"}}))
        ->draws([](Rng& r) {
            for (;;) {
                Vec3 v[3];
                for (auto& x : v) x = {r.uniform(-3, 3), r.uniform(-3, 3), r.uniform(-3, 3)};
                // a real triangle: the vertices not on one line
                const Vec3 ab{v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2]};
                const Vec3 ac{v[2][0] - v[0][0], v[2][1] - v[0][1], v[2][2] - v[0][2]};
                const Vec3 n = cross(ab, ac);
                if (n[0].is_zero() && n[1].is_zero() && n[2].is_zero()) continue;
                return Params{{"a", show_point(v[0]).text}, {"b", show_point(v[1]).text}, {"c", show_point(v[2]).text},
                              {"axis", draw_axis(r)}, {"angle", draw_rotation_angle(r)}};
            }
        })
        ->solves([](const ParamSet& p) {
            const Vec3 a = p.point("a"), b = p.point("b"), c = p.point("c");
            std::vector<Step> steps;
            const Vec3 axis = p.axis("axis");
            const ex angle = p.angle("angle");
            const Quaternion q = build_rotation(axis, angle, steps);
            const Quaternion inv = unit_inverse(q, steps);
            const Vec3 a2 = rotate_steps(q, inv, a, "A", steps, axis, angle);
            const Vec3 b2 = rotate_steps(q, inv, b, "B", steps, axis, angle);
            const Vec3 c2 = rotate_steps(q, inv, c, "C", steps, axis, angle);
            const ex before = area_steps(a, b, c, "", steps), after = area_steps(a2, b2, c2, "'", steps);
            Step same = make_step("The rotation keeps the area",
                                  {line(sym("area(ABC)", "\\text{area}(ABC)"), show(before)),
                                   line(sym("area(A'B'C')", "\\text{area}(A'B'C')"), show(after))},
                                  std::nullopt, prose("A rotation preserves lengths and angles, so the two areas agree."));
            steps.push_back(same);
            Solution s;
            s.statement = prose("Using quaternions, rotate the triangle ") + inline_math("ABC", "ABC") + prose(" with vertices ") +
                          inline_math(sym("A") + show_point(a)) + prose(", ") + inline_math(sym("B") + show_point(b)) +
                          prose(", ") + inline_math(sym("C") + show_point(c)) + rotation_phrase(p) + prose(". Find the rotated vertices ") +
                          inline_math("A', B', C'", "A', B', C'") +
                          prose(" and the area of the triangle, and confirm that the rotation leaves it unchanged.");
            s.steps = std::move(steps);
            s.answers = {{"A", point_value(a2)}, {"B", point_value(b2)}, {"C", point_value(c2)}, {"area", Value::scalar(before)}};
            return s;
        })
        ->misconceptions_from([](const ParamSet& p, const std::string& part) {
            const Vec3 axis = p.axis("axis");
            const ex angle = p.angle("angle");
            if (part == "A") return point_mistakes(axis, angle, p.point("a"));
            if (part == "B") return point_mistakes(axis, angle, p.point("b"));
            if (part == "C") return point_mistakes(axis, angle, p.point("c"));
            const ex area = triangle_area(p.point("a"), p.point("b"), p.point("c"));
            return std::vector<Misconception>{
                {Feedback::incorrect, Value::scalar(canonical(2 * area)), "The area is half the length of the cross product AB × AC."},
                {Feedback::modulus_squared, Value::scalar(canonical(area * area)), "That is the square of the area: take the square root of |AB × AC|² before halving."}};
        })
        ->pictured(Figure::turned_points({"a", "b", "c"}, {"A", "B", "C"}))
        ->leaves_room("3cm")
        ->in_steps(triangle_chain());
}

/// rotation.compose's typical mistakes: the order reversed, full angles.
std::vector<Misconception> compose_mistakes(const ParamSet& p) {
    const Quaternion q1 = rotation_quaternion(p.axis("axis1"), p.angle("angle1"));
    const Quaternion q2 = rotation_quaternion(p.axis("axis2"), p.angle("angle2"));
    std::vector<Misconception> out;
    const Quaternion right = q2 * q1, wrong = q1 * q2;
    auto add = [&](Feedback code, const Quaternion& m, const char* msg) { add_rotation_mistake(out, right, code, m, msg); };
    add(Feedback::order_reversed, wrong, "The first rotation stands on the right: q = q₂ q₁, not q₁ q₂.");
    // q₁ and q₂ built from the full angles θ₁, θ₂ (in either order)
    const Quaternion f1 = rotation_quaternion(p.axis("axis1"), 2 * p.angle("angle1"));
    const Quaternion f2 = rotation_quaternion(p.axis("axis2"), 2 * p.angle("angle2"));
    const char* full = "Each rotation quaternion uses the half angle: q = cos(θ/2) + sin(θ/2) n̂.";
    add(Feedback::full_angle, f2 * f1, full);
    add(Feedback::full_angle, f1 * f2, full);
    return out;
}

/// −q₂q₁, the same rotation.
std::vector<Accepted> compose_accepted(const ParamSet& p) {
    const Quaternion q = rotation_quaternion(p.axis("axis2"), p.angle("angle2")) *
                         rotation_quaternion(p.axis("axis1"), p.angle("angle1"));
    return negation_accepted(q);
}

/// The title of the product q₂ q₁, in the worked solution and its chain alike.
Formula compose_title() {
    return prose("Rotation 1 acts first, so it stands on the right: ") + inline_math("q = q₂ q₁", "q = q_2 q_1");
}

/// rotation.compose in steps: q₁, q₂, then q = q₂ q₁ from them, as the worked solution.
StepChain compose_chain() {
    ChainStep q{{"q", Kind::quaternion, "q", "the single quaternion \\(q = q_2\\,q_1\\)"}, "q", {"q1", "q2"},
                [](const ParamSet&, const std::vector<Value>& in, std::vector<Step>& steps) -> std::optional<Value> {
                    return expand_product(sym("q2 q1", "q_2 q_1"), quaternion_of(in[1]), quaternion_of(in[0]), steps, compose_title())
                        .to_value();
                }};
    q.misconceptions = compose_mistakes;
    q.accepted = compose_accepted;
    return {{q_step("axis1", "angle1", "q1", "q₁", "q_1", "the unit quaternion \\(q_1\\) of rotation 1"),
             q_step("axis2", "angle2", "q2", "q₂", "q_2", "the unit quaternion \\(q_2\\) of rotation 2"), q}};
}

FunctionFamily* rotation_compose() {
    return (new FunctionFamily(
        "rotation.compose", "the one quaternion doing rotation 1 then rotation 2 (q₂q₁)",
        {{"axis1", ParamType::axis, "the first rotation's axis", ""}, {"angle1", ParamType::angle, "the first rotation's angle", ""},
         {"axis2", ParamType::axis, "the second rotation's axis", ""}, {"angle2", ParamType::angle, "the second rotation's angle", ""}},
        {{"", Kind::quaternion}}))
        ->draws([](Rng& r) {
            return Params{{"axis1", draw_axis(r)}, {"angle1", draw_rotation_angle(r)},
                          {"axis2", draw_axis(r)}, {"angle2", draw_rotation_angle(r)}};
        })
        ->solves([](const ParamSet& p) {
            std::vector<Step> steps;
            const Quaternion q1 = build_rotation(p.axis("axis1"), p.angle("angle1"), steps, "q1", " 1");
            const Quaternion q2 = build_rotation(p.axis("axis2"), p.angle("angle2"), steps, "q2", " 2");
            const Quaternion q = expand_product(sym("q2 q1", "q_2 q_1"), q2, q1, steps, compose_title());
            return single_answer(prose("Find the single unit quaternion for the rotation through ") + inline_math(p.angle_as_given("angle1")) +
                              prose(" about ") + inline_math(show_point(p.axis("axis1"))) + prose(" followed by the rotation through ") +
                              inline_math(p.angle_as_given("angle2")) + prose(" about ") + inline_math(show_point(p.axis("axis2"))) +
                              prose(" (both anticlockwise)."),
                          steps, q.to_value());
        })
        ->misconceptions_from([](const ParamSet& p, const std::string&) { return compose_mistakes(p); })
        ->also_accepts([](const ParamSet& p, const std::string&) { return compose_accepted(p); })
        ->pictured(Figure::rotation_axes({{"axis1", "angle1"}, {"axis2", "angle2"}}))
        ->leaves_room("7cm")
        ->in_steps(compose_chain());
}

Value matrix_value(const Quaternion& q) {
    const auto m = rotation_matrix(q);
    return Value::matrix(std::vector<ex>(m.begin(), m.end()));
}

FunctionFamily* rotation_matrix_family() {
    return (new FunctionFamily(
        "rotation.matrix", "the 3×3 rotation matrix (acting on column vectors)", {kAxis, kAngle}, {{"", Kind::matrix}}))
        ->draws([](Rng& r) { return Params{{"axis", draw_axis(r)}, {"angle", draw_rotation_angle(r)}}; })
        ->solves([](const ParamSet& p) {
            std::vector<Step> steps;
            const Quaternion q = build_rotation(p.axis("axis"), p.angle("angle"), steps);
            const Value m = matrix_value(q);
            steps.push_back(make_step(
                prose("Read the matrix off the components of ") + inline_math("q = w + xi + yj + zk", "q = w + xi + yj + zk"),
                {line(sym("R"), sym("[[1-2(y^2+z^2), 2(xy-wz), 2(xz+wy)], [2(xy+wz), 1-2(x^2+z^2), 2(yz-wx)], [2(xz-wy), 2(yz+wx), 1-2(x^2+y^2)]]",
                                    "\\begin{pmatrix} 1-2(y^2+z^2) & 2(xy-wz) & 2(xz+wy) \\\\ 2(xy+wz) & 1-2(x^2+z^2) & 2(yz-wx) \\\\ 2(xz-wy) & 2(yz+wx) & 1-2(x^2+y^2) \\end{pmatrix}")),
                 cont(show(m))},
                m, inline_math("R r", "R\\,r") + prose(" equals ") + inline_math("q r q⁻¹", "q\\,r\\,q^{-1}") + prose(" for every column vector ") +
                   inline_math("r", "r") + prose(".")));
            return single_answer(prose("Find the matrix ") + inline_math("R", "R") + prose(" of the rotation") + rotation_phrase(p) +
                              prose(", acting on column vectors."),
                          steps, m);
        })
        ->misconceptions_from([](const ParamSet& p, const std::string&) {
            const Vec3 axis = p.axis("axis");
            const ex angle = p.angle("angle");
            std::vector<Misconception> out;
            const Quaternion q = rotation_quaternion(axis, angle);
            if (q.conjugate() != q && q.conjugate() != -q)
                out.push_back({Feedback::wrong_direction, matrix_value(q.conjugate()),
                               "That is the transpose, the clockwise rotation: check the signs of the off-diagonal entries."});
            const Quaternion q2 = rotation_quaternion(axis, 2 * angle);
            if (q2 != q && q2 != -q)
                out.push_back({Feedback::full_angle, matrix_value(q2), "That matrix rotates by 2θ: q must be built from the half angle."});
            return out;
        })
        ->pictured(Figure::rotation_axes({{"axis", "angle"}}))
        ->leaves_room("7cm");
}

}  // namespace

void register_rotation_families(std::vector<const Family*>& out) {
    for (FunctionFamily* f : {rotation_quaternion_family(), rotation_point(), rotation_triangle(), rotation_compose(),
                      rotation_matrix_family()})
        out.push_back(declared(f));
}

}  // namespace hamilton
