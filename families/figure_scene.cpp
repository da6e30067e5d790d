// Each kind of figure's geometry from the exact data: the numbers and labels the drawing room
// lays out. Coordinates are approx() of the exact values; captions are typeset here.
#include "families/figure_scene.h"

#include "algebra/exact.h"
#include "algebra/exact_zero.h"
#include "algebra/format.h"
#include "algebra/rotation.h"
#include "families/param_set.h"

#include <ginac/ginac.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace hamilton {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// An angle for a label: "120^\circ" when it is a whole number of degrees, else its exact form.
std::string angle_latex(const GiNaC::ex& radians) {
    const double deg = approx(radians) * 180 / kPi;
    if (std::fabs(deg - std::round(deg)) < 1e-9) return std::to_string(static_cast<long>(std::round(deg))) + "^\\circ";
    return latex(radians);
}

/// Marks recorded in drawing order: the vocabulary of the drawing room's Argand and Space.
class Sketch {
public:
    Sketch(Scene::Kind kind, std::vector<V3> fit) {
        scene_.kind = kind;
        scene_.fit = std::move(fit);
    }
    Scene& scene() { return scene_; }

    void arrow(V3 z, const std::string& label, Stroke stroke = Stroke::given) { add(Mark::Kind::arrow, stroke, {z}, label); }
    void segment(V3 a, V3 b, Stroke stroke) { add(Mark::Kind::segment, stroke, {a, b}, ""); }
    void dashed(V3 a, V3 b) { segment(a, b, Stroke::dashed); }
    void polygon(std::vector<V3> ps, Stroke stroke) { add(Mark::Kind::polygon, stroke, std::move(ps), ""); }
    void circle(double r) {
        Mark& m = add(Mark::Kind::circle, Stroke::dotted, {}, "");
        m.to = r;
    }
    /// An arc about 0 from a to b, of radius min(cap, share · |of| · unit) cm (cap 0: none).
    void arc(double a, double b, V3 of, double share, double cap, const std::string& label, Stroke stroke = Stroke::arc) {
        Mark& m = add(Mark::Kind::arc, stroke, {of}, label);
        m.from = a, m.to = b, m.share = share, m.cap = cap;
    }
    void length_label(V3 z, const std::string& label) { add(Mark::Kind::length_label, Stroke::given, {z}, label); }
    void rotation_axis(V3 n, const std::string& name) { add(Mark::Kind::axis, Stroke::given, {n}, name); }
    void path(V3 p, V3 n, double t, const std::string& label, bool spokes) {
        Mark& m = add(Mark::Kind::path, Stroke::dotted, {p, n}, label);
        m.to = t, m.flag = spokes;
    }
    void point(V3 p, const std::string& label, bool filled = true) { add(Mark::Kind::point, Stroke::given, {p}, label).flag = filled; }

    Scene finish(std::string caption) {
        scene_.caption = std::move(caption);
        return std::move(scene_);
    }

private:
    Mark& add(Mark::Kind kind, Stroke stroke, std::vector<V3> at, std::string label) {
        Mark m;
        m.kind = kind;
        m.stroke = stroke;
        m.at = std::move(at);
        m.label = std::move(label);
        scene_.marks.push_back(std::move(m));
        return scene_.marks.back();
    }
    Scene scene_;
};

// --- Argand diagrams ---------------------------------------------------------------

V3 cnum(const std::pair<GiNaC::ex, GiNaC::ex>& z) { return {approx(z.first), approx(z.second), 0}; }
V3 cval(const Value& v) {
    if (v.kind == Kind::complex) return {approx(v.components[0]), approx(v.components[1]), 0};
    if (v.kind == Kind::polar) {
        const double r = approx(v.components[0]), t = approx(v.components[1]);
        return {r * std::cos(t), r * std::sin(t), 0};
    }
    if (v.kind == Kind::scalar) return {approx(v.components[0]), 0, 0};
    return {};
}
std::string complex_latex(const std::pair<GiNaC::ex, GiNaC::ex>& z) { return show(Value::complex(z.first, z.second)).latex; }
double arg(V3 z) { return std::atan2(z.y, z.x); }
double modulus(V3 z) { return std::hypot(z.x, z.y); }

Sketch argand(std::vector<V3> fit) { return Sketch(Scene::Kind::argand, std::move(fit)); }

Scene binary_scene(const Figure& fig, const ParamSet& ps, const Solution& s, bool answer) {
    const auto zx = ps.complex("z"), wx = ps.complex("w");
    const V3 z = cnum(zx), w = cnum(wx);
    const V3 r = cval(s.answer());
    std::vector<V3> fit{z, w};
    if (answer) fit.push_back(r);
    Sketch a = argand(fit);
    a.arrow(z, "z");
    a.arrow(w, "w");
    if (answer) {
        if (fig.parallelogram) a.dashed(z, r), a.dashed(w, r);
        if (fig.difference) a.dashed(w, z);
        a.arrow(r, fig.result, Stroke::answer);
    }
    return a.finish("\\(z = " + complex_latex(zx) + "\\), \\(w = " + complex_latex(wx) + "\\)");
}

Scene unary_scene(const Figure& fig, const ParamSet& ps, const Solution& s, bool answer) {
    const auto zx = ps.complex("z");
    const V3 z = cnum(zx), r = cval(s.answer());
    std::vector<V3> fit{z};
    if (answer) fit.push_back(r);
    if (fig.unit_circle) fit.push_back({1, 1, 0}), fit.push_back({-1, -1, 0});
    Sketch a = argand(fit);
    if (fig.unit_circle) a.circle(1);
    a.arrow(z, "z");
    if (answer) {
        if (fig.mirror) a.dashed(z, r);
        a.arrow(r, fig.result, Stroke::answer);
    }
    return a.finish("\\(z = " + complex_latex(zx) + "\\)" + (fig.unit_circle ? ", dotted: \\(|z| = 1\\)" : ""));
}

/// Short labels on the picture (r, θ), their values in the caption: fractions such as
/// -5π/6 next to the small arc would crowd the ticks.
Scene length_scene(const Figure& fig, const ParamSet& ps, const Solution& s, bool answer) {
    const auto zx = ps.complex("z");
    const V3 z = cnum(zx);
    Sketch a = argand({z});
    a.arrow(z, "z");
    std::string values;
    if (answer && modulus(z) > 0) {
        const std::string& r = fig.result;
        a.length_label(z, r);
        values = r + " = " + show(s.answer().components[0]).latex;
        if (fig.argument) {
            const double theta = approx(s.answer().components[1]);
            if (std::fabs(theta) > 1e-9) a.arc(0, theta, z, 0.45, 0.8, "\\theta");
            values += ",\\ \\theta = " + latex(s.answer().components[1]);
        }
    }
    return a.finish("\\(z = " + complex_latex(zx) + "\\)" + (values.empty() ? "" : ": \\(" + values + "\\)"));
}

Scene turn_scene(const ParamSet& ps, const Solution& s, bool answer) {
    const auto zx = ps.complex("z");
    const V3 z = cnum(zx);
    const GiNaC::ex angle = ps.angle("angle");
    const double t = approx(angle);
    const V3 r = answer ? cval(s.answer()) : V3{z.x * std::cos(t) - z.y * std::sin(t), z.x * std::sin(t) + z.y * std::cos(t), 0};
    Sketch a = argand({z, r});
    a.arrow(z, "z");
    a.arc(arg(z), arg(z) + t, z, 0.4, 0.7, angle_latex(angle));
    if (answer) {
        a.arc(arg(z), arg(z) + t, z, 1, 0, "", Stroke::dotted);
        a.arrow(r, "z'", Stroke::answer);
    }
    return a.finish("\\(z = " + complex_latex(zx) + "\\) turned by \\(" + angle_latex(angle) + "\\)");
}

/// The roots on their circle, a regular polygon; z itself only where it fits beside them.
Scene roots_scene(const ParamSet& ps, const Solution& s, bool answer) {
    const auto zx = ps.complex("z");
    const V3 z = cnum(zx);
    const std::string zl = "\\(z = " + complex_latex(zx) + "\\)";
    std::vector<V3> roots;
    for (const PartAnswer& a : s.answers) roots.push_back(cval(a.value));
    if (roots.empty()) return {};
    if (!answer) {
        // the problem shows z: axes sized to the roots would be empty where z lies off
        // them, and would give away the roots' modulus
        Sketch a = argand({z});
        a.arrow(z, "z");
        return a.finish(zl);
    }
    const double rho = modulus(roots[0]);
    const bool show_z = modulus(z) <= 2.5 * rho;
    std::vector<V3> fit{{rho, rho, 0}, {-rho, -rho, 0}};
    if (show_z) fit.push_back(z);
    Sketch a = argand(fit);
    if (show_z) a.arrow(z, "z", Stroke::thin);
    a.circle(rho);
    if (roots.size() > 2) a.polygon(roots, Stroke::dashed);
    for (std::size_t k = 0; k < roots.size(); ++k) a.arrow(roots[k], "w_{" + std::to_string(k) + "}", Stroke::answer);
    const auto& w0 = s.answers[0].value.components;
    const GiNaC::ex radius = exact_sqrt(canonical(w0[0] * w0[0] + w0[1] * w0[1]));
    return a.finish(zl + ": the " + std::to_string(roots.size()) + " roots on \\(|w| = " + latex(radius) + "\\)");
}

/// z, z², …: each power turns by θ and scales by r, a spiral; the last one is the answer.
Scene power_scene(const ParamSet& ps, bool answer) {
    const auto zx = ps.complex("z");
    const V3 z = cnum(zx);
    const GiNaC::ex nx = ps.scalar("n");
    const long n = GiNaC::is_a<GiNaC::numeric>(nx) ? GiNaC::ex_to<GiNaC::numeric>(nx).to_long() : 1;
    std::vector<V3> powers{z};
    for (long k = 2; k <= std::labs(n) && k <= 12; ++k) {
        const V3 p = powers.back();
        powers.push_back({p.x * z.x - p.y * z.y, p.x * z.y + p.y * z.x, 0});
    }
    Sketch a = argand(answer ? powers : std::vector<V3>{z});
    a.arrow(z, "z");
    if (answer && n > 1) {
        for (std::size_t k = 1; k < powers.size(); ++k) a.dashed(powers[k - 1], powers[k]);
        a.arrow(powers.back(), "z^{" + std::to_string(n) + "}", Stroke::answer);
    }
    return a.finish("\\(z = " + complex_latex(zx) + "\\), \\(n = " + std::to_string(n) + "\\)");
}

// --- 3-D pictures ----------------------------------------------------------------------

V3 v3(const Vec3& v) { return {approx(v[0]), approx(v[1]), approx(v[2])}; }
V3 v3(const Value& v) { return {approx(v.components[0]), approx(v.components[1]), approx(v.components[2])}; }

V3 unit3(V3 v) {
    const double l = len3(v);
    return l > 0 ? (1 / l) * v : V3{0, 0, 1};
}

Turn turn_of(const Quaternion& q) { return {approx(q.w()), {approx(q.x()), approx(q.y()), approx(q.z())}}; }

/// "120^\\circ" for a whole number of degrees, else "" (the picture names the angle instead).
std::string degrees_latex(double radians) {
    const double deg = radians * 180 / kPi;
    if (std::fabs(deg - std::round(deg)) < 1e-6) return std::to_string(static_cast<long>(std::round(deg))) + "^\\circ";
    return "";
}

std::string axis_latex(const Vec3& a) { return show(Value::point(a[0], a[1], a[2])).latex; }

Sketch space(std::vector<V3> fit) { return Sketch(Scene::Kind::space, std::move(fit)); }

/// The frame turned by each orientation. One frame: x', y', z', and in the solutions the
/// rotation's axis and the path of one axis tip through θ. Several (slerp): the turned x-axis
/// of each, labelled, and the path its tip takes from the first to the last.
Scene frames_scene(const Figure& fig, const ParamSet& ps, bool answer) {
    std::vector<Orientation> all = fig.orientations(ps);
    std::vector<Orientation> shown;
    for (const auto& o : all)
        if (answer || o.given) shown.push_back(o);
    if (shown.empty()) return {};
    const V3 e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    if (all.size() == 1) {
        const Turn q = turn_of(shown[0].q);
        const double s_half = len3(q.u);
        const double sign = q.w < 0 ? -1 : 1;  // θ in [0, π]: the axis of the q with w ≥ 0
        const V3 n = s_half > 1e-9 ? (sign / s_half) * q.u : V3{0, 0, 1};
        Sketch sp = space({{1.25, 1.25, 1.25}});
        sp.scene().lines = sp.scene().circles = {n};
        std::string named;  // the angle's letter, said in the caption, when it has no whole degrees
        // the axis and the angle are worked out from q, and asked (rotation.axis_angle): the
        // problem sheet shows the frame alone
        if (answer && s_half > 1e-9) {
            const double theta = 2 * std::atan2(s_half, sign * q.w);
            sp.rotation_axis(n, "\\hat n");
            // the tip of the coordinate axis furthest from n, carried round it
            int k = 0;
            for (int i = 1; i < 3; ++i)
                if (std::fabs(dot3(e[i], n)) < std::fabs(dot3(e[k], n))) k = i;
            std::string label = degrees_latex(theta);
            if (label.empty()) label = named = fig.result.empty() ? "\\alpha" : fig.result;
            sp.path(e[k], n, theta, label, false);
        }
        const char* names[3] = {"x'", "y'", "z'"};
        for (int i = 0; i < 3; ++i) {
            const V3 tip = turn_by(q, e[i]);
            sp.segment({0, 0, 0}, tip, Stroke::answer);
            sp.point(tip, names[i], false);
        }
        return sp.finish("The frame turned by \\(q\\): axes \\(x', y', z'\\)" +
                         (named.empty() ? std::string() : ", turned through \\(" + named + "\\) about \\(\\hat n\\)"));
    }
    Sketch sp = space({{1.25, 1.25, 1.25}});
    sp.scene().standard_view = true;
    Mark m;
    m.kind = Mark::Kind::tip_path;
    m.turns = {turn_of(all.front().q), turn_of(all.back().q)};
    for (const auto& o : shown) {
        m.turns.push_back(turn_of(o.q));
        m.labels.push_back(o.label);
    }
    sp.scene().marks.push_back(std::move(m));
    return sp.finish("");  // the caption names the axis the drawing room chooses
}

/// The unit normal of the triangle a, b, c (0 for a degenerate one).
V3 face_normal(const std::vector<V3>& t) { return unit3(cross3(t[1] - t[0], t[2] - t[0])); }

Scene points_scene(const Figure& fig, const ParamSet& ps, const Solution& s, bool answer) {
    const Vec3 axis_x = ps.axis(fig.axis);
    const GiNaC::ex angle = ps.angle(fig.angle);
    const V3 n = unit3(v3(axis_x));
    const double t = approx(angle);
    std::vector<V3> orig;
    const std::vector<std::string>& names = fig.labels;
    for (const std::string& p : fig.points) orig.push_back(v3(ps.point(p)));
    std::vector<V3> image;
    for (std::size_t k = 0; k < orig.size(); ++k) {
        if (answer && s.answers.size() == 1 && !s.has_parts()) image.push_back(v3(s.answer()));
        else if (answer && s.has_parts()) image.push_back(v3(s.answer(names[k])));
        else image.push_back(turn(orig[k], n, t));
    }
    std::vector<V3> fit = orig;
    fit.insert(fit.end(), image.begin(), image.end());
    Sketch sp = space(fit);
    if (orig.size() == 3) {
        // a triangle and its image each seen with a fair share of its area, not edge-on
        sp.scene().faces.push_back(face_normal(orig));
        if (answer) sp.scene().faces.push_back(face_normal(image));
        sp.scene().lines = {n};
    } else {
        // a single point: its circular path open
        sp.scene().lines = sp.scene().circles = {n};
    }
    sp.rotation_axis(n, "\\vec n");
    if (orig.size() == 3) {
        sp.polygon(orig, Stroke::face);
        if (answer) sp.polygon(image, Stroke::shaded_face);
    }
    // the path of the first vertex (or the point), with the angle
    sp.path(orig[0], n, t, angle_latex(angle), orig.size() == 1);
    for (std::size_t k = 0; k < orig.size(); ++k) {
        sp.point(orig[k], names[k]);
        if (answer) sp.point(image[k], names[k] + "'", false);
    }
    std::string caption = "Rotation by \\(" + angle_latex(angle) + "\\) about \\(\\vec n = " + axis_latex(axis_x) + "\\)";
    if (orig.size() == 1 && answer) caption += ": \\(" + names[0] + " \\mapsto " + names[0] + "'\\)";
    return sp.finish(caption);
}

Scene axes_scene(const Figure& fig, const ParamSet& ps) {
    if (fig.rotations.empty()) return {};
    const bool two = fig.rotations.size() > 1;
    const Vec3 a1 = ps.axis(fig.rotations[0].first);
    const GiNaC::ex t1 = ps.angle(fig.rotations[0].second);
    std::vector<std::pair<V3, GiNaC::ex>> rots{{unit3(v3(a1)), t1}};
    std::optional<Vec3> a2;
    if (two) {
        a2 = ps.axis(fig.rotations[1].first);
        rots.push_back({unit3(v3(*a2)), ps.angle(fig.rotations[1].second)});
    }
    Sketch sp = space({{1.6, 1.6, 1.6}});
    for (const auto& r : rots) sp.scene().lines.push_back(r.first);
    sp.scene().circles = sp.scene().lines;
    const double M = extent(sp.scene().fit);
    for (std::size_t k = 0; k < rots.size(); ++k) {
        const V3 n = rots[k].first;
        const std::string sub = two ? "_" + std::to_string(k + 1) : "";
        sp.rotation_axis(n, "\\vec n" + sub);
        // a point off the axis, to show the sense of the turn
        V3 helper = std::fabs(n.z) < 0.9 ? cross3(n, {0, 0, 1}) : cross3(n, {1, 0, 0});
        helper = (0.6 * M) * unit3(helper) + (0.9 * M) * n;
        sp.path(helper, n, approx(rots[k].second), angle_latex(rots[k].second) + (two ? "\\ (" + std::to_string(k + 1) + ")" : ""), false);
    }
    return sp.finish(two ? "First \\(" + angle_latex(t1) + "\\) about \\(" + axis_latex(a1) + "\\), then \\(" +
                               angle_latex(rots[1].second) + "\\) about \\(" + axis_latex(*a2) + "\\)"
                         : "Rotation by \\(" + angle_latex(t1) + "\\) about \\(\\vec n = " + axis_latex(a1) + "\\)");
}

Scene scene_of(const Figure& fig, const ParamSet& ps, const Solution& s, bool answer) {
    switch (fig.kind) {
    case Figure::Kind::none: return {};
    case Figure::Kind::argand_binary: return binary_scene(fig, ps, s, answer);
    case Figure::Kind::argand_unary: return unary_scene(fig, ps, s, answer);
    case Figure::Kind::argand_length: return length_scene(fig, ps, s, answer);
    case Figure::Kind::argand_turn: return turn_scene(ps, s, answer);
    case Figure::Kind::argand_power: return power_scene(ps, answer);
    case Figure::Kind::argand_roots: return roots_scene(ps, s, answer);
    case Figure::Kind::space_points: return points_scene(fig, ps, s, answer);
    case Figure::Kind::space_axes: return axes_scene(fig, ps);
    case Figure::Kind::space_frames: return frames_scene(fig, ps, answer);
    }
    return {};
}

}  // namespace

SolutionFigure figure_of(const Figure& fig, const ParamSet& ps, const Solution& s) {
    return {scene_of(fig, ps, s, false), scene_of(fig, ps, s, true)};
}

}  // namespace hamilton
