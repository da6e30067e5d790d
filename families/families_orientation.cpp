// The orientation families of the notes' last chapter: reading axis and angle back off a
// quaternion, a rotation matrix back to its quaternion, Euler angles to a quaternion, gimbal
// lock, and the spherical linear interpolation between two orientations.
#include "algebra/cyclotomic.h"
#include "algebra/angle.h"
#include "algebra/exact.h"
#include "algebra/exact_zero.h"
#include "families/family_kit.h"
#include "families/operation_steps.h"
#include "families/param_set.h"
#include "families/quaternion_steps.h"

#include <ginac/ginac.h>

namespace hamilton {

using namespace GiNaC;

namespace {

/// Exact reals of the exercises: the sign from a double is safe for the short closed forms
/// drawn here, and 0 is decided exactly first.

/// " + v" or " - v", v bracketed when it is negative or a sum ("- (-1)"): the sign typed shows.
Formula signed_term(int sign, const ex& v) {
    const ex c = canonical(v);
    return sym(sign > 0 ? " + " : " - ") + (negative(c) || is_a<add>(c) ? paren(show(c)) : show(c));
}

/// A divisor, bracketed unless it is a whole number: "/ (sqrt(3)/2)", "/ 2".
Formula divisor(const ex& v) {
    const ex c = canonical(v);
    return is_a<numeric>(c) && ex_to<numeric>(c).is_integer() && !negative(c) ? show(c) : paren(show(c));
}

/// The unit quaternion about a coordinate axis (0 = x, 1 = y, 2 = z): cos(θ/2) + sin(θ/2) e.
Quaternion about_axis(int axis, const ex& angle) {
    Vec3 e{0, 0, 0};
    e[static_cast<std::size_t>(axis)] = 1;
    return rotation_quaternion(e, angle);
}

// --- rotation.axis_angle ------------------------------------------------------

/// The rotation read off a unit quaternion, with θ in [0, π]: q replaced by −q when w < 0.
struct AxisAngle {
    Quaternion q;        ///< as given
    Quaternion used;     ///< with w ≥ 0
    ex half_sin;         ///< sin(θ/2) = √(1 − w²)
    ex theta;            ///< 2 acos w, in [0, π]
    Vec3 axis;           ///< v / sin(θ/2); (0, 0, 1) for the identity
    bool identity = false;
};

AxisAngle axis_angle_of(const Quaternion& q) {
    AxisAngle a;
    a.q = q;
    a.used = negative(q.w()) ? -q : q;
    const ex w = a.used.w();
    const auto half = table_acos(w);
    a.theta = canonical(2 * (half ? *half : acos(w)));
    // sin(θ/2) as the table or the angle itself gives it (sin(π/9), not √(1 − cos²(π/9)))
    a.half_sin = half ? exact_sin(*half) : exact_sqrt(canonical(1 - w * w));
    a.identity = a.half_sin.is_zero();
    a.axis = a.identity ? Vec3{0, 0, 1}
                        : Vec3{canonical(a.used.x() / a.half_sin), canonical(a.used.y() / a.half_sin),
                               canonical(a.used.z() / a.half_sin)};
    return a;
}

Quaternion unit_quaternion_param(const ParamSet& p, const std::string& name) {
    const Quaternion q = p.quaternion(name);
    if (equal_exactly(q.squaredNorm(), 1) != Truth::yes)
        throw ParamError(name, name + " = " + show(q).text + " is not a unit quaternion (|" + name + "|^2 = " +
                                   show(canonical(q.squaredNorm())).text + "): a rotation quaternion has length 1");
    return q;
}

/// The worked solution of rotation.axis_angle, with every step.
Solution axis_angle_solution(const ParamSet& p) {
    const Quaternion q = unit_quaternion_param(p, "q");
    const AxisAngle a = axis_angle_of(q);
    std::vector<Step> steps;
    steps.push_back(make_step(inline_math(sym("q")) + prose(" is a unit quaternion, so it describes a rotation"),
                              {line(sym("|q|^2"), raw_sum(squares_of({q.w(), q.x(), q.y(), q.z()}))), cont(sym("1"))},
                              std::nullopt, prose("A rotation through ") + inline_math("θ", "\\theta") + prose(" about the unit axis ") + inline_math("n̂", "\\hat{n}") +
                                      prose(" is ") + inline_math("q = cos(θ/2) + sin(θ/2) n̂", "q = \\cos\\tfrac{\\theta}{2} + \\sin\\tfrac{\\theta}{2}\\,\\hat{n}") + prose(".")));
    if (a.used != q)
        steps.push_back(make_step(inline_math("w < 0", "w < 0") + prose(": use ") + inline_math("−q", "-q") + prose(", the same rotation, so that ") +
                                      inline_math("θ", "\\theta") + prose(" lies in ") + inline_math("[0, π]", "[0, \\pi]"),
                                  {line(sym("-q"), show(a.used))}, a.used.to_value(),
                                  inline_math("q", "q") + prose(" and ") + inline_math("−q", "-q") + prose(" rotate every point alike; ") +
                                      inline_math("cos(θ/2) ≥ 0", "\\cos\\tfrac{\\theta}{2} \\ge 0") + prose(" exactly when ") +
                                      inline_math("θ ∈ [0, π]", "\\theta \\in [0, \\pi]") + prose(".")));
    const Formula w = show(a.used.w());
    steps.push_back(make_step(prose("The scalar part is ") + inline_math("cos(θ/2)", "\\cos\\tfrac{\\theta}{2}"),
                              {line(sym("cos(theta/2)", "\\cos\\tfrac{\\theta}{2}"), w),
                               line(sym("theta", "\\theta"), sym("2 acos(", "2\\arccos\\left(") + w + sym(")", "\\right)")),
                               cont(show(a.theta))},
                              Value::scalar(a.theta)));
    if (a.identity) {
        steps.push_back(make_step(inline_math("θ = 0", "\\theta = 0") + prose(": ") + inline_math(sym("q")) +
                                      prose(" is the identity, and every axis describes it"),
                                  {line(sym("q"), show(a.used))}, point_value(a.axis),
                                  prose("Any unit vector is a right axis; (0, 0, 1) is one.")));
    } else {
        const Formula v = show_point({a.used.x(), a.used.y(), a.used.z()});
        const Formula sin_half = sym("sin(theta/2)", "\\sin\\tfrac{\\theta}{2}");
        std::vector<MathLine> lines;
        // a half turn (w = 0) has sin(θ/2) = sin(π/2) = 1: no √(1 − 0²), no division by 1
        if (a.used.w().is_zero()) lines.push_back(line(sin_half, show(a.half_sin)));
        else lines.insert(lines.end(), {line(sin_half, sqrt_of(sym("1 - ", "1 - ") + paren(w) + sym("^2"))), cont(show(a.half_sin))});
        lines.push_back(line(sym("n", "\\hat{n}"), sym("(x, y, z)/sin(theta/2)", "\\frac{(x, y, z)}{\\sin\\tfrac{\\theta}{2}}")));
        if (!a.half_sin.is_equal(1)) lines.push_back(cont(v + sym(" / ", "\\,/\\,") + divisor(a.half_sin)));
        lines.push_back(cont(show_point(a.axis)));
        steps.push_back(make_step(
            prose("The vector part is ") + inline_math("sin(θ/2) n̂", "\\sin\\tfrac{\\theta}{2}\\,\\hat{n}") +
                prose(": divide by ") + inline_math("sin(θ/2)", "\\sin\\tfrac{\\theta}{2}"),
            lines, point_value(a.axis)));
    }
    Solution s;
    s.statement = prose("The unit quaternion ") + inline_math(sym("q = ") + show(q)) +
                  prose(" describes a rotation. Find its unit axis ") + inline_math(sym("n", "\\hat{n}")) +
                  prose(" and its angle ") + inline_math(sym("theta", "\\theta")) + prose(" in ") +
                  inline_math(sym("[0, pi]", "[0, \\pi]")) + prose(".");
    s.steps = std::move(steps);
    s.answers = {{"axis", point_value(a.axis)}, {"angle", Value::scalar(a.theta)}};
    if (a.identity) s.answers[0].rule = "any unit axis";  // rotation.axis_angle accepts every one
    return s;
}

FunctionFamily* rotation_axis_angle() {
    return (new FunctionFamily(
        "rotation.axis_angle", "the axis and angle (θ in [0, π]) of the rotation of a unit quaternion",
        {{"q", ParamType::quaternion, "a unit quaternion w + xi + yj + zk", ""}},
        {{"axis", Kind::point, "\\hat{n}", "the unit axis \\(\\hat{n}\\)"},
         {"angle", Kind::scalar, "\\theta", "the angle \\(\\theta\\) in \\([0, \\pi]\\)"}}))
        ->draws([](Rng& r) {
            // w < 0 in a third of the draws (240°, 270°, 300°): the case that needs −q
            static const std::vector<long> angles = {60, 90, 120, 180, 240, 270, 300};
            const Vec3 n = normalise(draw_axis_vector(r));
            const long deg = r.pick(angles);
            return Params{{"q", show(rotation_quaternion(n, ex(deg) * Pi / 180)).text}};
        })
        ->solves(axis_angle_solution)
        ->misconceptions_from([](const ParamSet& p, const std::string& part) {
            const AxisAngle a = axis_angle_of(unit_quaternion_param(p, "q"));
            std::vector<Misconception> out;
            const bool flipped = a.used != a.q;
            if (part == "angle") {
                out.push_back({Feedback::angle_not_doubled, Value::scalar(canonical(a.theta / 2)),
                               "That is acos w = θ/2: the scalar part of q is cos(θ/2), so θ = 2 acos w."});
                if (flipped)
                    out.push_back({Feedback::argument_not_principal, Value::scalar(canonical(2 * Pi - a.theta)),
                                   "2 acos w with w < 0 is more than π: take −q (the same rotation) first, so that θ lies in [0, π]."});
                if (!a.theta.is_zero())
                    out.push_back({Feedback::degrees_as_radians, Value::scalar(canonical(a.theta * 180 / Pi)),
                                   "That is the angle in degrees read as radians: write it with ° or in radians with π."});
            } else if (!a.identity) {
                if (!canonical(a.half_sin - 1).is_zero())
                    out.push_back({Feedback::axis_not_normalised, point_value({a.used.x(), a.used.y(), a.used.z()}),
                                   "That is the vector part sin(θ/2) n̂: divide it by sin(θ/2) for the unit axis."});
                if (flipped)
                    out.push_back({Feedback::argument_not_principal, point_value({-a.axis[0], -a.axis[1], -a.axis[2]}),
                                   "That axis goes with an angle over π: with w < 0, take −q first so that θ lies in [0, π]."});
            }
            return out;
        })
        ->also_accepts([](const ParamSet& p, const std::string& part) {
            const AxisAngle a = axis_angle_of(unit_quaternion_param(p, "q"));
            // at θ = π, q = n̂ and −q = −n̂ are the same half turn
            if (part == "axis" && a.used.w().is_zero())
                return std::vector<Accepted>{{point_value({-a.axis[0], -a.axis[1], -a.axis[2]}),
                                              "Correct: a half turn about −n̂ is the same rotation as about n̂."}};
            return std::vector<Accepted>{};
        })
        ->accepts_by_rule([](const ParamSet& p, const std::string& part, const Value& answer) -> std::optional<std::string> {
            if (part != "axis" || answer.kind != Kind::point) return std::nullopt;
            if (!axis_angle_of(unit_quaternion_param(p, "q")).identity) return std::nullopt;
            const ex len2 = answer.components[0] * answer.components[0] + answer.components[1] * answer.components[1] +
                            answer.components[2] * answer.components[2];
            if (equal_exactly(len2, 1) != Truth::yes) return std::nullopt;
            return std::string("Correct: q = ±1 is the identity, and every unit axis describes it.");
        })
        ->pictured(Figure::frames([](const ParamSet& p) { return std::vector<Orientation>{{unit_quaternion_param(p, "q"), "", true}}; },
                                  "\\theta"))  // the angle the exercise asks for
        ->leaves_room("5cm");
}

// --- rotation.from_matrix -----------------------------------------------------

/// R_ij of a row-major 3×3 matrix, 1-based as the notes write them.
struct Entry {
    int i, j;
};

Formula entry_name(Entry e) {
    const std::string ij = std::to_string(e.i) + std::to_string(e.j);
    return sym("R" + ij, "R_{" + ij + "}");
}

/// One branch of the conversion: the component found from the diagonal (the pivot) and the
/// other three as (R_a ± R_b)/(4·pivot).
struct Branch {
    int pivot;                     ///< 0 = w, 1 = x, 2 = y, 3 = z
    std::array<int, 3> diagonal;   ///< the signs of R11, R22, R33 under the root of 1 ± … ± …
    struct Other {
        int component;
        Entry a, b;
        int sign;  ///< R_a + sign·R_b
    };
    std::array<Other, 3> others;
};

const std::array<Branch, 4> kBranches = {{
    {0, {1, 1, 1}, {{{1, {3, 2}, {2, 3}, -1}, {2, {1, 3}, {3, 1}, -1}, {3, {2, 1}, {1, 2}, -1}}}},
    {1, {1, -1, -1}, {{{0, {3, 2}, {2, 3}, -1}, {2, {1, 2}, {2, 1}, 1}, {3, {1, 3}, {3, 1}, 1}}}},
    {2, {-1, 1, -1}, {{{0, {1, 3}, {3, 1}, -1}, {1, {1, 2}, {2, 1}, 1}, {3, {2, 3}, {3, 2}, 1}}}},
    {3, {-1, -1, 1}, {{{0, {2, 1}, {1, 2}, -1}, {1, {1, 3}, {3, 1}, 1}, {2, {2, 3}, {3, 2}, 1}}}},
}};

const char* kComponentNames[4] = {"w", "x", "y", "z"};

using Matrix3 = std::array<ex, 9>;

ex at(const Matrix3& m, Entry e) { return m[static_cast<std::size_t>(3 * (e.i - 1) + (e.j - 1))]; }

Matrix3 rotation_matrix_param(const ParamSet& p) {
    const Matrix3 m = p.matrix("matrix");
    // RᵀR = I and det R = 1
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            ex d = 0;
            for (int k = 0; k < 3; ++k) d += m[static_cast<std::size_t>(3 * k + i)] * m[static_cast<std::size_t>(3 * k + j)];
            if (equal_exactly(d, i == j ? 1 : 0) != Truth::yes)
                throw ParamError("matrix", "the matrix is not a rotation: its columns are not orthonormal (R^T R != I)");
        }
    const ex det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
    if (equal_exactly(det, 1) != Truth::yes)
        throw ParamError("matrix", "the matrix is not a rotation: its determinant is -1 (a reflection)");
    return m;
}

/// A component of a unit axis, written simplest: the axes of exercises have rational squares
/// ((1,2,2)/3, (1,1,1)/√3), so ±√(p/q) is tried for a small q and kept only when proved equal;
/// a quotient of nested radicals such as √10·√(5 − √5)/√(10 − 2√5) becomes 1.
ex unit_component(const ex& e) {
    const double a = approx(e);
    for (long q = 1; q <= 144; ++q) {
        const double p = std::round(a * a * static_cast<double>(q));
        if (std::fabs(a * a * static_cast<double>(q) - p) > 1e-9) continue;
        const ex root = exact_sqrt(ex(numeric(static_cast<long>(p), q)));
        const ex candidate = a < 0 ? canonical(-root) : root;
        if (equal_exactly(candidate, e) == Truth::yes) return candidate;
        break;
    }
    return e;
}

/// The components c of the matrix's quaternion written simplest: the quotients of the
/// branch may keep a root in a denominator (sqrt(2)/(2 sqrt(2 + sqrt(2))) at 45°).
Quaternion simplest_of(const Matrix3& m, const ex& trace, const std::array<ex, 4>& c) {
    // the same numbers written simplest, through the angle when the trace gives one
    // (q = cos(θ/2) + sin(θ/2) n̂, cos θ = (T − 1)/2), else each as ±√(1 ± R11 ± R22 ± R33)/2
    const auto angle = table_acos(canonical((trace - 1) / 2));
    if (angle && !angle->is_zero() && !canonical(*angle - Pi).is_zero()) {
        // R − Rᵀ holds 2 sin θ n̂: divided by the sine itself, n̂ stays free of √(sin²)
        const ex twice_sin = canonical(2 * exact_sin(*angle));
        const ex half = canonical(*angle / 2), c_half = exact_cos(half), s_half = exact_sin(half);
        const Vec3 n{unit_component(canonical((m[7] - m[5]) / twice_sin)), unit_component(canonical((m[2] - m[6]) / twice_sin)),
                     unit_component(canonical((m[3] - m[1]) / twice_sin))};
        return Quaternion(c_half, canonical(s_half * n[0]), canonical(s_half * n[1]), canonical(s_half * n[2]));
    }
    static const std::array<std::array<int, 3>, 4> signs = {{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}};
    std::array<ex, 4> r;
    for (std::size_t k = 0; k < 4; ++k) {
        ex sq = 1;
        for (std::size_t d = 0; d < 3; ++d) sq += signs[k][d] * m[4 * d];
        const ex root = canonical(exact_sqrt(canonical(sq)) / 2);
        r[k] = canonical(c[k]).is_zero() ? ex(0) : negative(c[k]) ? canonical(-root) : root;
    }
    return Quaternion(r[0], r[1], r[2], r[3]);
}

/// The quaternion of R by the branch of its largest diagonal term, w ≥ 0; the steps if asked.
Quaternion matrix_quaternion(const Matrix3& m, std::vector<Step>* steps) {
    const ex trace = canonical(m[0] + m[4] + m[8]);
    // the largest of T, R11, R22, R33 keeps the root furthest from 0
    std::size_t best = 0;
    const std::array<ex, 4> candidates{trace, m[0], m[4], m[8]};
    for (std::size_t k = 1; k < 4; ++k)
        if (approx(candidates[k]) > approx(candidates[best]) + 1e-12) best = k;
    const Branch& b = kBranches[best];
    ex under = 1;
    for (int k = 0; k < 3; ++k) under += b.diagonal[static_cast<std::size_t>(k)] * m[static_cast<std::size_t>(4 * k)];
    std::array<ex, 4> c;
    const ex pivot = canonical(exact_sqrt(canonical(under)) / 2);
    c[static_cast<std::size_t>(b.pivot)] = pivot;
    for (const auto& o : b.others)
        c[static_cast<std::size_t>(o.component)] = canonical((at(m, o.a) + o.sign * at(m, o.b)) / (4 * pivot));
    const Quaternion simplest = simplest_of(m, trace, c);
    for (std::size_t k = 0; k < 4; ++k) c[k] = negative(c[b.pivot]) == negative(simplest[static_cast<std::size_t>(b.pivot)]) ? simplest[k] : canonical(-simplest[k]);
    Quaternion q(c[0], c[1], c[2], c[3]);
    const bool flip = negative(q.w());
    if (flip) q = -q;
    if (!steps) return q;

    const Entry diag[3] = {{1, 1}, {2, 2}, {3, 3}};
    steps->push_back(make_step(
        prose("The trace, and the largest of ") + inline_math("T, R₁₁, R₂₂, R₃₃", "T, R_{11}, R_{22}, R_{33}"),
        {line(sym("T"), sym("R11 + R22 + R33", "R_{11} + R_{22} + R_{33}")), cont(raw_sum({m[0], m[4], m[8]})), cont(show(trace)),
         line(sym("max(T, R11, R22, R33)", "\\max(T, R_{11}, R_{22}, R_{33})"),
              best == 0 ? sym("T") : entry_name(diag[best - 1])),
         cont(show(canonical(candidates[best])))},
        std::nullopt,
        best == 0 ? inline_math("T", "T") + prose(" is the largest, so start from ") + inline_math("w", "w") + prose(": ") +
                        inline_math("4w² = 1 + T", "4w^2 = 1 + T") + prose(" is then far from 0, and dividing by ") +
                        inline_math("w", "w") + prose(" is safe.")
                  : prose("A diagonal entry is the largest, so start from ") +
                        inline_math(std::string(kComponentNames[b.pivot]), std::string(kComponentNames[b.pivot])) +
                        prose(": its square is then far from 0, and dividing by it is safe.")));
    const std::string pn = kComponentNames[b.pivot];
    Formula under_name = sym("1"), under_values = sym("1");
    for (int k = 0; k < 3; ++k) {
        const int sgn = b.diagonal[static_cast<std::size_t>(k)];
        under_name += sym(sgn > 0 ? " + " : " - ") + entry_name(diag[k]);
        under_values += signed_term(sgn, m[static_cast<std::size_t>(4 * k)]);
    }
    std::vector<MathLine> pivot_lines{line(sym(pn), sqrt_of(under_name) + sym("/2", "\\,/\\,2")),
                                      cont(sqrt_of(under_values) + sym("/2", "\\,/\\,2")), cont(show(pivot))};
    const ex pivot_value = c[static_cast<std::size_t>(b.pivot)];
    if (show(pivot_value).text != show(pivot).text) pivot_lines.push_back(cont(show(pivot_value)));  // √(2 + 2cos(2π/7))/2 = cos(π/7)
    steps->push_back(make_step(prose("Start from ") + inline_math(sym(pn)), pivot_lines, Value::scalar(pivot_value)));
    std::vector<MathLine> lines;
    for (const auto& o : b.others) {
        const std::string cn = kComponentNames[o.component];
        const Formula num = entry_name(o.a) + sym(o.sign > 0 ? " + " : " - ") + entry_name(o.b);
        lines.push_back(line(sym(cn), sym("(") + num + sym(")/(4" + pn + ")", ")\\,/\\,(4" + pn + ")")));
        lines.push_back(cont(paren(show(at(m, o.a)) + signed_term(o.sign, at(m, o.b))) + sym(" / ", "\\,/\\,") +
                             divisor(4 * pivot_value)));
        lines.push_back(cont(show(c[static_cast<std::size_t>(o.component)])));
    }
    const Quaternion found(c[0], c[1], c[2], c[3]);
    lines.push_back(line(sym("q"), show(found)));
    steps->push_back(make_step("The other components from the off-diagonal entries", lines, found.to_value()));
    if (flip)
        steps->push_back(make_step(inline_math("w < 0", "w < 0") + prose(": take ") + inline_math("−q", "-q") + prose(", the same rotation, so that ") +
                                       inline_math("w ≥ 0", "w \\ge 0"), {line(sym("q"), show(q))}, q.to_value()));
    return q;
}

FunctionFamily* rotation_from_matrix() {
    return (new FunctionFamily(
        "rotation.from_matrix", "the unit quaternion (w ≥ 0) of a rotation matrix",
        {{"matrix", ParamType::matrix, "a rotation matrix [[a, b, c], [d, e, f], [g, h, i]]", ""}}, {{"", Kind::quaternion}}))
        ->draws([](Rng& r) {
            // a coordinate axis or a body diagonal, and a turn whose matrix has short entries
            static const std::vector<Vec3> axes = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1},
                                                   {1, 1, 1}, {1, -1, 1}, {-1, 1, 1}, {1, 1, -1}};
            static const std::vector<long> degrees = {60, 90, 120, 180, 240, 270};
            for (;;) {
                const Vec3 axis = r.pick(axes);
                const long deg = r.pick(degrees);
                // about a diagonal only by thirds of a turn: the matrix is then a permutation with signs
                if (!axis[0].is_zero() + !axis[1].is_zero() + !axis[2].is_zero() == 3 && deg % 120 != 0) continue;
                const auto m = rotation_matrix(rotation_quaternion(axis, ex(deg) * Pi / 180));
                return Params{{"matrix", show(Value::matrix(std::vector<ex>(m.begin(), m.end()))).text}};
            }
        })
        ->solves([](const ParamSet& p) {
            const Matrix3 m = rotation_matrix_param(p);
            std::vector<Step> steps;
            const Quaternion q = matrix_quaternion(m, &steps);
            return single_answer(prose("Find the unit quaternion ") + inline_math(sym("q = w + xi + yj + zk")) +
                                     prose(", with ") + inline_math(sym("w >= 0", "w \\ge 0")) +
                                     prose(", of the rotation whose matrix (acting on column vectors) is ") +
                                     inline_math(sym("R = ") + show(Value::matrix(std::vector<ex>(m.begin(), m.end())))) + prose("."),
                                 steps, q.to_value());
        })
        ->misconceptions_from([](const ParamSet& p, const std::string&) {
            const Quaternion q = matrix_quaternion(rotation_matrix_param(p), nullptr);
            std::vector<Misconception> out;
            add_rotation_mistake(out, q, Feedback::wrong_direction, q.conjugate(),
                                 "That quaternion turns the other way: x = (R₃₂ − R₂₃)/(4w), not (R₂₃ − R₃₂)/(4w) (that reads Rᵀ).");
            add_rotation_mistake(out, q, Feedback::not_unit, q.scaled(2),
                                 "This has length 2, not 1: w = √(1 + T)/2, and each component is halved likewise.");
            return out;
        })
        ->also_accepts([](const ParamSet& p, const std::string&) { return negation_accepted(matrix_quaternion(rotation_matrix_param(p), nullptr)); })
        ->pictured(Figure::frames([](const ParamSet& p) {
             return std::vector<Orientation>{{matrix_quaternion(rotation_matrix_param(p), nullptr), "", true}};
         }))
        ->leaves_room("6cm");
}

// --- rotation.euler and rotation.gimbal ------------------------------------------

const ParamInfo kYaw{"yaw", ParamType::angle, "ψ, about z (applied last)", ""};
const ParamInfo kPitch{"pitch", ParamType::angle, "θ, about y", ""};
const ParamInfo kRoll{"roll", ParamType::angle, "φ, about x (applied first)", ""};

struct EulerFactors {
    Quaternion yaw, pitch, roll;
};

EulerFactors euler_factors(const ex& yaw, const ex& pitch, const ex& roll) {
    return {about_axis(2, yaw), about_axis(1, pitch), about_axis(0, roll)};
}

/// The step building the three coordinate-axis quaternions from the half angles.
Step axis_quaternions_step(const EulerFactors& f, const ex& yaw, const ex& pitch, const ex& roll) {
    auto one = [](const std::string& name, const std::string& greek_text, const std::string& greek, const char* unit,
                  const ex& angle, const Quaternion& q, std::vector<MathLine>& lines) {
        lines.push_back(line(sym("q_" + name + "(" + greek_text + ")", "q_" + name + "(" + greek + ")"),
                             sym("cos(" + greek_text + "/2) + sin(" + greek_text + "/2) " + unit,
                                 "\\cos\\tfrac{" + greek + "}{2} + \\sin\\tfrac{" + greek + "}{2}\\," + unit)));
        lines.push_back(cont(show(q)));
        (void)angle;
    };
    std::vector<MathLine> lines;
    one("z", "psi", "\\psi", "k", yaw, f.yaw, lines);
    one("y", "theta", "\\theta", "j", pitch, f.pitch, lines);
    one("x", "phi", "\\varphi", "i", roll, f.roll, lines);
    return make_step("The three rotations about the coordinate axes, from the half angles", lines, std::nullopt,
                     prose("A rotation through ") + inline_math("α", "\\alpha") + prose(" about a coordinate axis ") + inline_math("e", "e") +
                         prose(" is ") + inline_math("cos(α/2) + sin(α/2) e", "\\cos\\tfrac{\\alpha}{2} + \\sin\\tfrac{\\alpha}{2}\\,e") + prose("."));
}

Formula angle_given(const ParamSet& p, const std::string& name, const std::string& greek_text, const std::string& greek) {
    return inline_math(sym(greek_text + " = ", greek + " = ") + p.angle_as_given(name));
}

FunctionFamily* rotation_euler() {
    return (new FunctionFamily(
        "rotation.euler", "the quaternion q_z(yaw) q_y(pitch) q_x(roll) of Z–Y′–X″ Euler angles",
        {kYaw, kPitch, kRoll}, {{"", Kind::quaternion}}))
        ->draws([](Rng& r) {
            // half angles of 30°, 45°, 60°, 90°: the product stays short; pitch away from ±90° (gimbal lock)
            static const std::vector<std::string> turns = {"60deg", "90deg", "120deg", "180deg", "-60deg", "-90deg", "-120deg"};
            static const std::vector<std::string> pitches = {"60deg", "-60deg", "120deg"};
            return Params{{"yaw", r.pick(turns)}, {"pitch", r.pick(pitches)}, {"roll", r.pick(turns)}};
        })
        ->solves([](const ParamSet& p) {
            const ex yaw = p.angle("yaw"), pitch = p.angle("pitch"), roll = p.angle("roll");
            const EulerFactors f = euler_factors(yaw, pitch, roll);
            std::vector<Step> steps{axis_quaternions_step(f, yaw, pitch, roll)};
            const Quaternion zy = expand_product(sym("q_z q_y"), f.yaw, f.pitch, steps,
                                                 prose("Multiply yaw by pitch term by term: roll acts first, so it stands on the right"));
            const Quaternion q = expand_product(sym("q = (q_z q_y) q_x"), zy, f.roll, steps, prose("Then multiply by the roll on the right"));
            return single_answer(prose("Find the unit quaternion of the orientation with yaw ") + angle_given(p, "yaw", "psi", "\\psi") +
                                     prose(", pitch ") + angle_given(p, "pitch", "theta", "\\theta") + prose(" and roll ") +
                                     angle_given(p, "roll", "phi", "\\varphi") +
                                     prose(" (") + inline_math("Z–Y′–X″", "Z\\text{--}Y'\\text{--}X''") +
                                     prose(" Tait–Bryan angles: roll about ") + inline_math("x", "x") + prose(" first, then pitch about ") +
                                     inline_math("y", "y") + prose(", then yaw about ") + inline_math("z", "z") + prose(", so ") +
                                     inline_math(sym("q = q_z(psi) q_y(theta) q_x(phi)", "q = q_z(\\psi)\\,q_y(\\theta)\\,q_x(\\varphi)")) + prose(")."),
                                 steps, q.to_value());
        })
        ->misconceptions_from([](const ParamSet& p, const std::string&) {
            const EulerFactors f = euler_factors(p.angle("yaw"), p.angle("pitch"), p.angle("roll"));
            const Quaternion q = f.yaw * f.pitch * f.roll;
            std::vector<Misconception> out;
            const char* order = "The Euler product has its own order: q = q_z(ψ) q_y(θ) q_x(φ), roll on the right since it acts first.";
            for (const Quaternion& wrong : {f.roll * f.pitch * f.yaw, f.yaw * f.roll * f.pitch, f.pitch * f.yaw * f.roll,
                                            f.pitch * f.roll * f.yaw, f.roll * f.yaw * f.pitch})
                add_rotation_mistake(out, q, Feedback::euler_order, wrong, order);
            const EulerFactors full = euler_factors(2 * p.angle("yaw"), 2 * p.angle("pitch"), 2 * p.angle("roll"));
            add_rotation_mistake(out, q, Feedback::full_angle, full.yaw * full.pitch * full.roll,
                                 "Each factor uses the half angle: q_z(ψ) = cos(ψ/2) + sin(ψ/2) k.");
            return out;
        })
        ->also_accepts([](const ParamSet& p, const std::string&) {
            const EulerFactors f = euler_factors(p.angle("yaw"), p.angle("pitch"), p.angle("roll"));
            return negation_accepted(f.yaw * f.pitch * f.roll);
        })
        ->pictured(Figure::frames([](const ParamSet& p) {
             const EulerFactors f = euler_factors(p.angle("yaw"), p.angle("pitch"), p.angle("roll"));
             return std::vector<Orientation>{{f.yaw * f.pitch * f.roll, ""}};
         }))
        ->leaves_room("6cm");
}

/// ψ − φ in (−π, π]: the one yaw left at pitch 90°.
ex locked_yaw(const ParamSet& p) { return reduce_angle(canonical(p.angle("yaw") - p.angle("roll")), ArgRange::minus_pi_to_pi); }

Quaternion locked_quaternion(const ParamSet& p) {
    const EulerFactors f = euler_factors(p.angle("yaw"), Pi / 2, p.angle("roll"));
    return f.yaw * f.pitch * f.roll;
}

/// The worked solution of rotation.gimbal, with every step.
Solution gimbal_solution(const ParamSet& p) {
    const ex yaw = p.angle("yaw"), roll = p.angle("roll");
    const ex phi = locked_yaw(p);
    const bool deg = p.in_degrees("yaw") || p.in_degrees("roll");
    auto angle = [&](const ex& a) { return deg ? degrees_formula(a) : show(a); };
    std::vector<Step> steps;
    const Quaternion qy = about_axis(1, Pi / 2);
    steps.push_back(make_step(prose("At pitch ") + inline_math("90°", "90^\\circ") + prose(", the pitch quaternion is ") +
                                  inline_math("(1 + j)/√2", "(1 + j)/\\sqrt{2}"),
                              {line(sym("q_y(90°)", "q_y(90^\\circ)"), sym("cos 45° + sin 45° j", "\\cos 45^\\circ + \\sin 45^\\circ\\, j")),
                               cont(show(qy))},
                              qy.to_value()));
    // the product in the half angles a = ψ/2, b = φ/2, as the notes expand it
    steps.push_back(make_step(
        prose("Multiply out with ") + inline_math("a = ψ/2", "a = \\psi/2") + prose(" and ") +
            inline_math("b = φ/2", "b = \\varphi/2") + prose(": only ") + inline_math("a − b", "a - b") + prose(" survives"),
        {line(sym("q"), sym("(cos a + sin a k) (sqrt(2)/2)(1 + j) (cos b + sin b i)",
                            "(\\cos a + \\sin a\\,k)\\,\\tfrac{\\sqrt{2}}{2}(1 + j)\\,(\\cos b + \\sin b\\,i)")),
         cont(sym("(sqrt(2)/2)(cos a + sin a k)(cos b + sin b i + cos b j - sin b k)",
                  "\\tfrac{\\sqrt{2}}{2}(\\cos a + \\sin a\\,k)(\\cos b + \\sin b\\,i + \\cos b\\,j - \\sin b\\,k)")),
         cont(sym("(sqrt(2)/2)(cos(a - b) - sin(a - b) i + cos(a - b) j + sin(a - b) k)",
                  "\\tfrac{\\sqrt{2}}{2}\\bigl(\\cos(a-b) - \\sin(a-b)\\,i + \\cos(a-b)\\,j + \\sin(a-b)\\,k\\bigr)")),
         cont(sym("(cos(a - b) + sin(a - b) k) (sqrt(2)/2)(1 + j)",
                  "\\bigl(\\cos(a-b) + \\sin(a-b)\\,k\\bigr)\\,\\tfrac{\\sqrt{2}}{2}(1 + j)")),
         cont(sym("q_z(psi - phi) q_y(90°)", "q_z(\\psi - \\varphi)\\,q_y(90^\\circ)"))},
        std::nullopt,
        inline_math("cos a cos b + sin a sin b = cos(a − b)", "\\cos a\\cos b + \\sin a\\sin b = \\cos(a - b)") + prose(" and ") +
            inline_math("sin a cos b − cos a sin b = sin(a − b)", "\\sin a\\cos b - \\cos a\\sin b = \\sin(a - b)") +
            prose(": yaw and roll now turn about the same axis, so one of the three degrees of freedom is lost.")));
    const ex diff = canonical(yaw - roll);
    std::vector<MathLine> yaw_lines{line(sym("psi'", "\\psi'"), sym("psi - phi", "\\psi - \\varphi")),
                                    cont(angle(yaw) + sym(" - ") + (negative(roll) ? paren(angle(roll)) : angle(roll))),
                                    cont(angle(diff))};
    if (!canonical(diff - phi).is_zero()) yaw_lines.push_back(cont(angle(phi)));
    steps.push_back(make_step(prose("The one yaw left, in ") + inline_math("(−180°, 180°]", "(-180^\\circ, 180^\\circ]"), yaw_lines, Value::scalar(phi)));
    const Quaternion q = locked_quaternion(p), locked = about_axis(2, phi) * qy;
    // the check with the numbers only where they are plain radicals (not at 85°, say)
    bool plain = true;
    for (const ex& c : q.components()) plain = plain && !c.has(cos(wild())) && !c.has(sin(wild()));
    if (plain) steps.push_back(make_step(
        "Check with the numbers",
        {line(sym("q_z(psi) q_y(90°) q_x(phi)", "q_z(\\psi)\\,q_y(90^\\circ)\\,q_x(\\varphi)"), show(q)),
         line(sym("q_z(psi') q_y(90°)", "q_z(\\psi')\\,q_y(90^\\circ)"), show(locked))},
        std::nullopt, prose(locked == q ? "The same quaternion." : "The same rotation: the two differ only in sign.")));
    return single_answer(prose("An orientation has yaw ") + angle_given(p, "yaw", "psi", "\\psi") +
                             prose(", pitch ") + inline_math(sym("theta = 90°", "\\theta = 90^\\circ")) + prose(" and roll ") +
                             angle_given(p, "roll", "phi", "\\varphi") + prose(", so ") +
                             inline_math(sym("q = q_z(psi) q_y(90°) q_x(phi)", "q = q_z(\\psi)\\,q_y(90^\\circ)\\,q_x(\\varphi)")) +
                             prose(". Show that this is gimbal lock: find the one yaw angle ") + inline_math(sym("psi'", "\\psi'")) +
                             prose(" in ") + inline_math(sym("(-180°, 180°]", "(-180^\\circ, 180^\\circ]")) + prose(" with ") +
                             inline_math(sym("q = ±q_z(psi') q_y(90°)", "q = \\pm q_z(\\psi')\\,q_y(90^\\circ)")) +
                             prose(", with no roll left."),
                         steps, Value::scalar(phi));
}

FunctionFamily* rotation_gimbal() {
    return (new FunctionFamily(
        "rotation.gimbal", "gimbal lock: at pitch 90° only yaw − roll survives",
        {kYaw, kRoll}, {{"", Kind::scalar, "", "", /*degrees=*/true}}))
        // asked in (−180°, 180°]
        ->draws([](Rng& r) {
            for (;;) {
                const std::string yaw = draw_angle(r), roll = draw_angle(r);
                if (yaw != roll) return Params{{"yaw", yaw}, {"roll", roll}};
            }
        })
        ->solves(gimbal_solution)
        ->misconceptions_from([](const ParamSet& p, const std::string&) {
            const ex phi = locked_yaw(p), yaw = p.angle("yaw"), roll = p.angle("roll");
            std::vector<Misconception> out;
            auto add = [&](Feedback code, const ex& v, const std::string& message) {
                if (!canonical(v - phi).is_zero()) out.push_back({code, Value::scalar(canonical(v)), message});
            };
            add(Feedback::sign_error, reduce_angle(canonical(roll - yaw), ArgRange::minus_pi_to_pi),
                "The sign is reversed: at pitch +90° the yaw left is ψ − φ, not φ − ψ.");
            add(Feedback::incorrect, reduce_angle(canonical(yaw + roll), ArgRange::minus_pi_to_pi),
                "At pitch +90° the roll subtracts from the yaw: the angle left is ψ − φ, not ψ + φ.");
            add(Feedback::argument_not_principal, canonical(yaw - roll),
                "The angle is right, but it is asked in (−180°, 180°]: add or subtract 360°.");
            return out;  // a bare number is read in degrees here: the grader names radians typed bare
        })
        ->pictured(Figure::frames([](const ParamSet& p) { return std::vector<Orientation>{{locked_quaternion(p), ""}}; }))
        ->leaves_room("5cm");
}

// --- rotation.slerp -------------------------------------------------------------

}  // namespace

ex dot4(const Quaternion& a, const Quaternion& b) {
    return canonical(a.w() * b.w() + a.x() * b.x() + a.y() * b.y() + a.z() * b.z());
}

/// Each component reduced in the cyclotomic field of its angles (algebra/cyclotomic.h).
Quaternion reduced(const Quaternion& q) {
    return Quaternion(reduce_cyclotomic(q.w()), reduce_cyclotomic(q.x()), reduce_cyclotomic(q.y()), reduce_cyclotomic(q.z()));
}

/// The interpolation with the shorter arc, or (long) the longer one, q₂ as given. `reduce`:
/// the result reduced in its cyclotomic field (else the weighted sum as it comes, for a caller
/// with a closed form).
Slerp slerp_of(const Quaternion& q1, const Quaternion& q2, const ex& t, bool long_arc, bool reduce) {
    Slerp s;
    s.q1 = q1;
    s.q2 = q2;
    s.t = t;
    const ex d = dot4(q1, q2);
    s.flipped = !long_arc && negative(d);
    s.end = s.flipped ? -q2 : q2;
    s.dot = s.flipped ? canonical(-d) : d;
    s.same = canonical(s.dot - 1).is_zero();
    if (s.same || canonical(s.dot + 1).is_zero()) {
        s.same = true;  // the same orientation (or, long way, its negative): nothing to interpolate
        s.omega = canonical(s.dot - 1).is_zero() ? ex(0) : ex(Pi);
        s.a = 1;
        s.b = 0;
        s.result = q1;
        return s;
    }
    const auto omega = table_acos(s.dot);
    if (!omega)
        throw ParamError("angle2", "q1.q2 = " + show(s.dot).text +
                                       " is not the cosine of a table angle: choose rotations whose quaternions meet at an angle "
                                       "such as 30deg, 45deg or 60deg, so that slerp stays exact");
    s.omega = *omega;
    const ex sin_omega = exact_sin(s.omega);
    s.a = canonical(exact_sin(canonical((1 - t) * s.omega)) / sin_omega);
    s.b = canonical(exact_sin(canonical(t * s.omega)) / sin_omega);
    // the weights' sin Ω in a denominator, and sums of products of trig, reduced where shorter
    const Quaternion sum = q1.scaled(s.a) + s.end.scaled(s.b);
    s.result = reduce ? reduced(sum) : sum;
    return s;
}

/// True if some factor of e is a power with a negative exponent of anything but a number: a
/// trig function or a nested radical left below a fraction bar.
bool irrational_denominator(const ex& e) {
    if (is_a<power>(e) && !is_a<numeric>(e.op(0)) && is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_negative())
        return true;
    for (std::size_t i = 0; i < e.nops(); ++i)
        if (irrational_denominator(e.op(i))) return true;
    return false;
}

namespace {

ex slerp_t(const ParamSet& p) {
    const ex t = p.scalar("t");
    if (!is_a<numeric>(t) || !ex_to<numeric>(t).is_rational() || ex_to<numeric>(t) < 0 || ex_to<numeric>(t) > 1)
        throw ParamError("t", "cannot use \"" + p.text("t") + "\" as t: give a fraction from 0 to 1, such as 1/3");
    return t;
}

}  // namespace

/// For rotations about one axis n̂ (or its opposite) by rational multiples of π, the slerp in
/// closed form: q₁ = cos α + n̂ sin α and the end e = cos β + n̂ sin β lie on one great circle, so
/// slerp = cos γ + n̂ sin γ with γ = (1 − t)α + tβ, β taken within π of α (the arc of Ω). The
/// weighted sum gives the same value as quotients of sines of nested radicals (30° to 45° at
/// t = ½ is cos(5π/48) + sin(5π/48)i); nullopt for axes that are not parallel.
std::optional<Quaternion> slerp_about_one_axis(const Vec3& axis1, const ex& angle1, const Vec3& axis2, const ex& angle2,
                                               const Slerp& s) {
    const Vec3 n = normalise(axis1), m = normalise(axis2);
    int direction = 0;
    if (canonical(n[0] - m[0]).is_zero() && canonical(n[1] - m[1]).is_zero() && canonical(n[2] - m[2]).is_zero()) direction = 1;
    else if (canonical(n[0] + m[0]).is_zero() && canonical(n[1] + m[1]).is_zero() && canonical(n[2] + m[2]).is_zero()) direction = -1;
    const auto a = rational_multiple_of_pi(canonical(angle1 / 2)), b = rational_multiple_of_pi(canonical(direction * angle2 / 2));
    if (direction == 0 || !a || !b) return std::nullopt;
    numeric beta = s.flipped ? *b + 1 : *b;  // −q₂ is the rotation by 2π more: β + π
    while (beta - *a > 1) beta -= 2;
    while (*a - beta > 1) beta += 2;
    const ex gamma = canonical((1 - s.t) * *a * Pi + s.t * beta * Pi);
    const ex c = exact_cos(gamma), sn = exact_sin(gamma);
    return Quaternion(c, canonical(sn * n[0]), canonical(sn * n[1]), canonical(sn * n[2]));
}

namespace {

Slerp slerp_params(const ParamSet& p, bool long_arc = false) {
    // the weighted sum reduced only when no closed form is at hand: the reduction in a field
    // of order 288 (5° steps) is the costly part of a solve
    Slerp s = slerp_of(rotation_quaternion(p.axis("axis1"), p.angle("angle1")), rotation_quaternion(p.axis("axis2"), p.angle("angle2")),
                       slerp_t(p), long_arc, false);
    if (!s.same) {  // the same orientation: q1 as it is, nothing interpolated
        const auto one_axis = slerp_about_one_axis(p.axis("axis1"), p.angle("angle1"), p.axis("axis2"), p.angle("angle2"), s);
        s.result = one_axis ? *one_axis : reduced(s.result);
    }
    for (const ex& c : s.result.components())
        if (irrational_denominator(c))
            throw ParamError("angle2", "slerp's weights sin((1-t)Omega)/sin(Omega) and sin(t Omega)/sin(Omega) at Omega = " +
                                           show(s.omega).text +
                                           " do not reduce to a key without trig below a fraction bar: choose rotations whose "
                                           "quaternions meet at an angle such as 30deg, 45deg or 60deg");
    return s;
}

Formula omega_sym() { return sym("Omega", "\\Omega"); }

/// The worked solution of rotation.slerp, with every step.
Solution slerp_solution(const ParamSet& p) {
    std::vector<Step> steps;
    const Quaternion q1 = build_rotation(p.axis("axis1"), p.angle("angle1"), steps, "q1", " 1");
    const Quaternion q2 = build_rotation(p.axis("axis2"), p.angle("angle2"), steps, "q2", " 2");
    const Slerp s = slerp_params(p);
    const Formula dot_name = sym("q1.q2", "q_1 \\cdot q_2");
    std::vector<ex> products;
    for (std::size_t k = 0; k < 4; ++k) products.push_back(canonical(q1[k] * q2[k]));
    steps.push_back(make_step(prose("The dot product ") + inline_math("q₁·q₂ = cos Ω", "q_1 \\cdot q_2 = \\cos\\Omega"),
                              {line(dot_name, sym("w1 w2 + x1 x2 + y1 y2 + z1 z2", "w_1w_2 + x_1x_2 + y_1y_2 + z_1z_2")),
                               cont(raw_sum(products)), cont(show(dot4(q1, q2)))},
                              Value::scalar(dot4(q1, q2))));
    if (s.flipped)
        steps.push_back(make_step(inline_math("q₁·q₂ < 0", "q_1 \\cdot q_2 < 0") + prose(": take ") + inline_math("−q₂", "-q_2") +
                                      prose(", the same rotation, for the shorter arc"),
                                  {line(sym("-q2", "-q_2"), show(s.end)), line(sym("q1.(-q2)", "q_1 \\cdot (-q_2)"), show(s.dot))},
                                  s.end.to_value(),
                                  inline_math("q₂", "q_2") + prose(" and ") + inline_math("−q₂", "-q_2") + prose(" are the same orientation; the one nearer ") +
                                      inline_math("q₁", "q_1") + prose(" gives the shorter path.")));
    const Formula tt = show(s.t);
    if (s.same) {
        steps.push_back(make_step(inline_math("q₁", "q_1") + prose(" and ") + inline_math("q₂", "q_2") +
                                      prose(" are the same orientation: nothing to interpolate"),
                                  {line(sym("slerp(q1, q2; t)", "\\operatorname{slerp}(q_1, q_2; t)"), show(s.result))},
                                  s.result.to_value()));
    } else {
        steps.push_back(make_step(prose("The angle ") + inline_math("Ω", "\\Omega") + prose(" between them"),
                                  {line(omega_sym(), sym("acos(", "\\arccos\\left(") + show(s.dot) + sym(")", "\\right)")),
                                   cont(show(s.omega)), line(sym("sin(Omega)", "\\sin\\Omega"), show(exact_sin(s.omega)))},
                                  Value::scalar(s.omega)));
        const ex first = canonical((1 - s.t) * s.omega), second = canonical(s.t * s.omega);
        steps.push_back(make_step(
            prose("The weights, with ") + inline_math(sym("t = ") + tt),
            {line(sym("sin((1 - t) Omega)/sin(Omega)", "\\frac{\\sin((1-t)\\Omega)}{\\sin\\Omega}"),
                  sym("sin(", "\\sin ") + show(first) + sym(")/sin(", " \\,/\\, \\sin ") + show(s.omega) + sym(")", "")),
             cont(show(s.a)),
             line(sym("sin(t Omega)/sin(Omega)", "\\frac{\\sin(t\\Omega)}{\\sin\\Omega}"),
                  sym("sin(", "\\sin ") + show(second) + sym(")/sin(", " \\,/\\, \\sin ") + show(s.omega) + sym(")", "")),
             cont(show(s.b))}));
        const Formula end_name = s.flipped ? sym("(-q2)", "(-q_2)") : sym("q2", "q_2");
        steps.push_back(make_step(
            prose("Combine: ") + inline_math("slerp = (weight) q₁ + (weight) q₂",
                                             "\\operatorname{slerp} = (\\text{weight})\\,q_1 + (\\text{weight})\\,q_2"),
            {line(sym("slerp(q1, q2; t)", "\\operatorname{slerp}(q_1, q_2; t)"),
                  show(s.a) + sym(" ") + paren(show(q1)) + sym(" + ") + show(s.b) + sym(" ") + paren(show(s.end))),
             cont(show(s.result))},
            s.result.to_value(), prose("The weights put ") + inline_math("q₁", "q_1") + prose(" at ") + inline_math("t = 0", "t = 0") + prose(" and ") +
                inline_math("q₂", "q_2") + prose(" at ") + inline_math("t = 1", "t = 1") + prose(", and keep the result a unit quaternion.")));
    }
    return single_answer(prose("Find the spherical linear interpolation ") +
                             inline_math(sym("slerp(q1, q2; t)", "\\operatorname{slerp}(q_1, q_2; t)")) + prose(" at ") +
                             inline_math(sym("t = ") + tt) + prose(" between the rotation ") + inline_math(sym("q1", "q_1")) +
                             prose(" through ") + inline_math(p.angle_as_given("angle1")) + prose(" about ") +
                             inline_math(show_point(p.axis("axis1"))) + prose(" and the rotation ") + inline_math(sym("q2", "q_2")) +
                             prose(" through ") + inline_math(p.angle_as_given("angle2")) + prose(" about ") +
                             inline_math(show_point(p.axis("axis2"))) + prose(", along the shorter arc."),
                         steps, s.result.to_value());
}

FunctionFamily* rotation_slerp() {
    return (new FunctionFamily(
        "rotation.slerp", "the spherical linear interpolation slerp(q₁, q₂; t) along the shorter arc",
        {{"axis1", ParamType::axis, "the first orientation's axis", ""}, {"angle1", ParamType::angle, "the first orientation's angle", ""},
         {"axis2", ParamType::axis, "the second orientation's axis", ""}, {"angle2", ParamType::angle, "the second orientation's angle", ""},
         {"t", ParamType::scalar, "the fraction of the way, from 0 to 1", ""}},
        {{"", Kind::quaternion}}))
        ->draws([](Rng& r) {
            // two coordinate-axis rotations whose quaternions meet at a table angle, and a t that
            // keeps sin(tΩ)/sin Ω in closed form; short answers only
            static const std::vector<std::string> axes = {"(1,0,0)", "(0,1,0)", "(0,0,1)", "(-1,0,0)", "(0,-1,0)", "(0,0,-1)"};
            static const std::vector<std::string> angles = {"60deg", "90deg", "120deg", "180deg", "240deg", "270deg"};
            static const std::vector<std::string> ts = {"1/2", "1/3", "2/3", "1/4", "3/4"};
            for (;;) {
                Params p{{"axis1", r.pick(axes)}, {"angle1", r.pick(angles)}, {"axis2", r.pick(axes)},
                         {"angle2", r.pick(angles)}, {"t", r.pick(ts)}};
                try {
                    const Slerp s = slerp_params(ParamSet(*find_family("rotation.slerp"), p));
                    bool plain = !s.same && !s.dot.is_zero();  // at q₁·q₂ = 0 both arcs are equally long
                    for (const ex& c : s.result.components())
                        plain = plain && !c.has(sin(wild())) && !c.has(cos(wild())) && !has_more_nodes_than(c, 24);
                    if (plain) return p;
                } catch (const ParamError&) {
                }
            }
        })
        ->solves(slerp_solution)
        ->misconceptions_from([](const ParamSet& p, const std::string&) {
            const Slerp s = slerp_params(p);
            std::vector<Misconception> out;
            if (s.flipped) {
                const Slerp longer = slerp_params(p, true);
                add_rotation_mistake(out, s.result, Feedback::long_arc, longer.result,
                                     "That is the longer arc: q₁·q₂ < 0, so replace q₂ by −q₂ (the same rotation) first.");
            }
            if (!s.same)
                add_rotation_mistake(out, s.result, Feedback::incorrect, s.q1.scaled(s.b) + s.end.scaled(s.a),
                                     "The weights are swapped: sin((1−t)Ω)/sin Ω belongs to q₁, so that t = 0 gives q₁.");
            return out;
        })
        ->also_accepts([](const ParamSet& p, const std::string&) {
            const Slerp s = slerp_params(p);
            std::vector<Accepted> out = negation_accepted(s.result);
            if (s.dot.is_zero()) {
                // q₁·q₂ = 0: towards −q₂ is just as short, and as right
                const Slerp other = slerp_of(s.q1, -s.q2, s.t);
                for (const Quaternion& q : {other.result, -other.result})
                    out.push_back({q.to_value(), "Correct: with q₁·q₂ = 0 both arcs are equally long, and this is the other one."});
            }
            return out;
        })
        ->pictured(Figure::frames([](const ParamSet& p) {
             const Slerp s = slerp_params(p);
             return std::vector<Orientation>{{s.q1, "t = 0", true}, {s.result, "t = " + show(s.t).latex, false}, {s.end, "t = 1", true}};
         }))
        ->leaves_room("7cm");
}

}  // namespace

void register_orientation_families(std::vector<const Family*>& out) {
    for (FunctionFamily* f : {rotation_axis_angle(), rotation_slerp(), rotation_from_matrix(), rotation_euler(), rotation_gimbal()})
        out.push_back(declared(f));
}

}  // namespace hamilton
