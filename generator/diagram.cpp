// Diagrams: Argand diagrams for the complex families, 3-D pictures for rotations, laid out
// once as a Drawing. Coordinates are computed here (cm) from approx() of the exact data; the
// Canvas places the labels, the View chooses where a 3-D picture is seen from; the TikZ and
// SVG printers print the same Drawing.
#include "generator/diagram.h"

#include "algebra/exact.h"
#include "algebra/exact_zero.h"
#include "algebra/format.h"
#include "algebra/rotation.h"
#include "families/family.h"
#include "families/param_set.h"
#include "generator/canvas.h"
#include "generator/svg_printer.h"
#include "generator/tikz_printer.h"
#include "generator/view.h"

#include <ginac/ginac.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <optional>

namespace hamilton {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Points along a curve for its label to slide on: the middle first, then out to a third
/// either side, each with the direction (degrees) the label prefers there.
std::vector<Canvas::Anchor> anchors_along(const std::function<P2(double)>& at, const std::function<double(double)>& prefer) {
    std::vector<Canvas::Anchor> out;
    for (double t : {0.5, 0.42, 0.58, 0.34, 0.66})
        out.push_back({at(t), prefer(t)});
    return out;
}

/// A nice tick step for data of extent R drawn at `unit` cm: 1, 2, 5, 10, … with at most ~5
/// ticks, and never closer than 0.6 cm, where the numbers "−4" and "−3" would touch.
double tick_step(double R, double unit) {
    for (double step = 1;; step *= 10)
        for (double m : {1.0, 2.0, 5.0})
            if (R / (m * step) <= 5 && m * step * unit >= 0.6) return m * step;
}

/// An angle for a label: "120^\circ" when it is a whole number of degrees, else its exact form.
std::string angle_latex(const GiNaC::ex& radians) {
    const double deg = approx(radians) * 180 / kPi;
    if (std::fabs(deg - std::round(deg)) < 1e-9) return std::to_string(static_cast<long>(std::round(deg))) + "^\\circ";
    return latex(radians);
}

// --- Argand diagrams ---------------------------------------------------------------

struct C2 {
    double re = 0, im = 0;
};

class Argand {
public:
    /// Scaled so that the points of `fit` take about 4.4 cm; the axes are drawn last,
    /// sized to what was drawn and labelled.
    explicit Argand(const std::vector<C2>& fit) {
        double minx = 0, maxx = 0, miny = 0, maxy = 0, R = 0;
        for (const C2& z : fit) {
            minx = std::min(minx, z.re), maxx = std::max(maxx, z.re);
            miny = std::min(miny, z.im), maxy = std::max(maxy, z.im);
            R = std::max({R, std::fabs(z.re), std::fabs(z.im)});
        }
        if (R <= 0) R = 1;
        const double pad = 0.3 * R;
        const double span = std::max(maxx - minx, maxy - miny) + 2 * pad;
        unit_ = std::min(1.0, 4.4 / span);
        step_ = tick_step(R, unit_);
        frame_ = {(minx - pad) * unit_, (miny - pad) * unit_, (maxx + pad) * unit_, (maxy + pad) * unit_};
    }

    P2 at(C2 z) const { return {z.re * unit_, z.im * unit_}; }
    double unit() const { return unit_; }
    Canvas& canvas() { return c_; }

    void arrow(C2 z, const std::string& label, Pen pen = Pen::thick_arrow) {
        const P2 p = at(z);
        c_.draw(Vector{pen, p});
        c_.draw(Dot{p, 1.6, false});
        c_.obstacle({0, 0}, p);
        c_.dot(p);
        if (!label.empty()) c_.label(p, label, std::atan2(z.im, z.re) * 180 / kPi);
    }
    void dashed(C2 a, C2 b) {
        c_.draw(Line{Pen::dashed, {at(a), at(b)}});
        c_.obstacle(at(a), at(b));
    }
    /// A closed polygon through the points, dashed.
    void dashed_polygon(const std::vector<C2>& zs) {
        std::vector<P2> ps;
        for (const C2& w : zs) ps.push_back(at(w));
        c_.draw(Line{Pen::dashed, ps, true});
        for (std::size_t k = 0; k < zs.size(); ++k) c_.obstacle(at(zs[k]), at(zs[(k + 1) % zs.size()]));
    }
    /// A dotted circle about 0 of radius r (data units).
    void circle(double r) {
        c_.draw(Circle{Pen::dotted, r * unit_});
        std::vector<P2> ps;
        for (int k = 0; k <= 72; ++k) ps.push_back({r * unit_ * std::cos(k * kPi / 36), r * unit_ * std::sin(k * kPi / 36)});
        c_.polyline_obstacle(ps);
    }
    /// A label that may slide along the segment from 0 to z, beside it.
    void segment_label(C2 z, const std::string& label) {
        const P2 p = at(z);
        const double side = std::atan2(z.im, z.re) * 180 / kPi + 90;
        c_.label_along(anchors_along([&](double t) { return t * p; }, [&](double) { return side; }), label, 0.08);
    }
    /// An arc about 0 from angle a to angle b (radians) at radius r (cm), with a label that
    /// stays by the arc.
    void arc(double a, double b, double r, const std::string& label, Pen pen = Pen::arrow) {
        std::vector<P2> ps;
        const int n = std::max(8, static_cast<int>(std::fabs(b - a) * 12));
        for (int k = 0; k <= n; ++k) {
            const double t = a + (b - a) * k / n;
            ps.push_back({r * std::cos(t), r * std::sin(t)});
        }
        c_.draw(Arc{pen, r, a, b});
        c_.polyline_obstacle(ps);
        if (!label.empty()) {
            auto angle = [&](double t) { return a + (b - a) * t; };
            c_.label_along(anchors_along([&](double t) { return P2{r * std::cos(angle(t)), r * std::sin(angle(t))}; },
                                         [&](double t) { return angle(t) * 180 / kPi; }),
                           label, 0.06);
        }
    }

    /// The picture with its axes: long enough to hold every line, point and label drawn, so
    /// that no arc runs past an axis's end or through its name. Each time the labels placed
    /// along the axes need more room, the axes grow and the labels are placed again.
    Drawing finish(const std::string& caption = "") const {
        Box frame = frame_;
        if (const auto ink = c_.ink()) frame = frame.joined(ink->grown(kFrameMargin));
        frame = frame.joined({-kMinStub, -kMinStub, kMinStub, kMinStub});
        Canvas c;
        for (int round = 0; round < 6; ++round) {
            c = c_;
            axes(c, frame);
            Box need = frame;
            for (const Box& b : c.placed_boxes()) need = need.joined(b.grown(kFrameMargin / 2));
            if (frame.holds(need)) break;
            frame = need;
        }
        return c.finish(caption);
    }

private:
    /// Room left between what is drawn and the axes' ends, and the least length of an axis
    /// on either side of 0 (cm).
    static constexpr double kFrameMargin = 0.3, kMinStub = 0.4;
    Canvas c_;
    double unit_ = 1, step_ = 1;
    Box frame_;

    void axes(Canvas& c, const Box& f) const {
        c.set_frame(f);
        c.set_unit(unit_);
        c.underlay(Line{Pen::arrow, {{f.x0, 0}, {f.x1, 0}}, false, "Re", Side::right});
        c.underlay(Line{Pen::arrow, {{0, f.y0}, {0, f.y1}}, false, "Im", Side::above});
        c.obstacle({f.x0, 0}, {f.x1, 0}, true);
        c.obstacle({0, f.y0}, {0, f.y1}, true);
        c.fixed_label({f.x1, -0.2, f.x1 + 0.6, 0.2});
        c.fixed_label({-0.3, f.y1, 0.3, f.y1 + 0.4});
        // tick numbers in \scriptsize: a digit about 0.13 cm, the minus sign 0.2 cm, 1.5pt of padding
        auto width = [](const std::string& t) {
            double w = 0.1;
            for (char ch : t) w += ch == '-' ? 0.2 : 0.13;
            return w;
        };
        const double tick = 0.07, height = 0.3;
        for (int axis = 0; axis < 2; ++axis) {
            const double lo = (axis == 0 ? f.x0 : f.y0) / unit_, hi = (axis == 0 ? f.x1 : f.y1) / unit_;
            for (long k = static_cast<long>(std::ceil(lo / step_)); k * step_ <= hi; ++k) {
                const double v = k * step_ * unit_;
                // none at 0, nor under the arrow heads
                if (k == 0 || v > (axis == 0 ? f.x1 : f.y1) - 0.3 || v < (axis == 0 ? f.x0 : f.y0) + 0.1) continue;
                const std::string txt = std::to_string(static_cast<long>(k * step_));
                const double w = width(txt);
                if (axis == 0) {
                    c.underlay(Line{Pen::plain, {{v, -tick}, {v, tick}}});
                    if (c.fixed_label({v - w / 2, -tick - height, v + w / 2, -tick}))
                        c.underlay(FrameText{{v, -tick}, Side::below, txt});
                } else {
                    c.underlay(Line{Pen::plain, {{-tick, v}, {tick, v}}});
                    if (c.fixed_label({-tick - w, v - height / 2, -tick, v + height / 2}))
                        c.underlay(FrameText{{-tick, v}, Side::left, txt});
                }
            }
        }
        // the origin's 0 in the first free corner, or none
        const double w0 = width("0");
        const struct {
            Box box;
            Side where;
        } corners[] = {{{-w0, -height, 0, 0}, Side::below_left}, {{0, -height, w0, 0}, Side::below_right}, {{-w0, 0, 0, height}, Side::above_left}};
        for (const auto& corner : corners)
            if (c.fixed_label(corner.box)) {
                c.underlay(FrameText{{0, 0}, corner.where, "0"});
                break;
            }
    }
};

C2 cnum(const std::pair<GiNaC::ex, GiNaC::ex>& z) { return {approx(z.first), approx(z.second)}; }
C2 cval(const Value& v) {
    if (v.kind == Kind::complex) return {approx(v.components[0]), approx(v.components[1])};
    if (v.kind == Kind::polar) {
        const double r = approx(v.components[0]), t = approx(v.components[1]);
        return {r * std::cos(t), r * std::sin(t)};
    }
    if (v.kind == Kind::scalar) return {approx(v.components[0]), 0};
    return {};
}
std::string complex_latex(const std::pair<GiNaC::ex, GiNaC::ex>& z) {
    return show(Value::complex(z.first, z.second)).latex;
}
double arg(C2 z) { return std::atan2(z.im, z.re); }
double modulus(C2 z) { return std::hypot(z.re, z.im); }

Drawing complex_diagram(const Figure& fig, const ParamSet& ps, const Solution& s, bool answer) {
    const auto zx = ps.complex("z");
    const C2 z = cnum(zx);
    const std::string zl = "z = " + complex_latex(zx);
    if (fig.kind == Figure::Kind::argand_binary) {
        const auto wx = ps.complex("w");
        const C2 w = cnum(wx);
        const C2 r = cval(s.answer());
        std::vector<C2> fit{z, w};
        if (answer) fit.push_back(r);
        Argand a(fit);
        a.arrow(z, "z");
        a.arrow(w, "w");
        if (answer) {
            if (fig.parallelogram) a.dashed(z, r), a.dashed(w, r);
            if (fig.difference) a.dashed(w, z);
            a.arrow(r, fig.result, Pen::bold_arrow);
        }
        std::string caption = "\\(" + zl + "\\), \\(w = " + complex_latex(wx) + "\\)";
        return a.finish(caption);
    }
    if (fig.kind == Figure::Kind::argand_unary) {
        const C2 r = cval(s.answer());
        std::vector<C2> fit{z};
        if (answer) fit.push_back(r);
        if (fig.unit_circle) fit.push_back({1, 1}), fit.push_back({-1, -1});
        Argand a(fit);
        if (fig.unit_circle) a.circle(1);
        a.arrow(z, "z");
        if (answer) {
            if (fig.mirror) a.dashed(z, r);
            a.arrow(r, fig.result, Pen::bold_arrow);
        }
        return a.finish("\\(" + zl + "\\)" + (fig.unit_circle ? ", dotted: \\(|z| = 1\\)" : ""));
    }
    if (fig.kind == Figure::Kind::argand_length) {
        // short labels on the picture (r, θ), their values in the caption: fractions
        // such as -5π/6 next to the small arc would crowd the ticks
        Argand a({z});
        a.arrow(z, "z");
        std::string values;
        if (answer && modulus(z) > 0) {
            const std::string& r = fig.result;
            a.segment_label(z, r);
            values = r + " = " + show(s.answer().components[0]).latex;
            if (fig.argument) {
                const double theta = approx(s.answer().components[1]);
                const double rad = std::min(0.8, 0.45 * modulus(z) * a.unit());
                if (std::fabs(theta) > 1e-9) a.arc(0, theta, rad, "\\theta");
                values += ",\\ \\theta = " + latex(s.answer().components[1]);
            }
        }
        return a.finish("\\(" + zl + "\\)" + (values.empty() ? "" : ": \\(" + values + "\\)"));
    }
    if (fig.kind == Figure::Kind::argand_turn) {
        const GiNaC::ex angle = ps.angle("angle");
        const double t = approx(angle);
        const C2 r = answer ? cval(s.answer()) : C2{z.re * std::cos(t) - z.im * std::sin(t), z.re * std::sin(t) + z.im * std::cos(t)};
        Argand a({z, r});
        a.arrow(z, "z");
        const double rz = modulus(z) * a.unit();
        a.arc(arg(z), arg(z) + t, std::min(0.7, 0.4 * rz), angle_latex(angle));
        if (answer) {
            a.arc(arg(z), arg(z) + t, rz, "", Pen::dotted);
            a.arrow(r, "z'", Pen::bold_arrow);
        }
        return a.finish("\\(" + zl + "\\) turned by \\(" + angle_latex(angle) + "\\)");
    }
    if (fig.kind == Figure::Kind::argand_roots) {
        // the roots on their circle, a regular polygon; z itself only where it fits beside them
        std::vector<C2> roots;
        for (const PartAnswer& a : s.answers) roots.push_back(cval(a.value));
        if (roots.empty()) return {};
        if (!answer) {
            // the problem shows z: axes sized to the roots would be empty where z lies off
            // them, and would give away the roots' modulus
            Argand a({z});
            a.arrow(z, "z");
            return a.finish("\\(" + zl + "\\)");
        }
        const double rho = modulus(roots[0]);
        const bool show_z = modulus(z) <= 2.5 * rho;
        std::vector<C2> fit{{rho, rho}, {-rho, -rho}};
        if (show_z) fit.push_back(z);
        Argand a(fit);
        if (show_z) a.arrow(z, "z", Pen::thin_arrow);
        a.circle(rho);
        if (roots.size() > 2) a.dashed_polygon(roots);
        for (std::size_t k = 0; k < roots.size(); ++k) a.arrow(roots[k], "w_{" + std::to_string(k) + "}", Pen::bold_arrow);
        const auto& w0 = s.answers[0].value.components;
        const GiNaC::ex radius = exact_sqrt(canonical(w0[0] * w0[0] + w0[1] * w0[1]));
        return a.finish("\\(" + zl + "\\): the " + std::to_string(roots.size()) + " roots on \\(|w| = " + latex(radius) + "\\)");
    }
    if (fig.kind == Figure::Kind::argand_power) {
        const GiNaC::ex nx = ps.scalar("n");
        const long n = GiNaC::is_a<GiNaC::numeric>(nx) ? GiNaC::ex_to<GiNaC::numeric>(nx).to_long() : 1;
        // z, z², …: each power turns by θ and scales by r, a spiral; the last one is the answer
        std::vector<C2> powers{z};
        for (long k = 2; k <= std::labs(n) && k <= 12; ++k) {
            const C2 p = powers.back();
            powers.push_back({p.re * z.re - p.im * z.im, p.re * z.im + p.im * z.re});
        }
        Argand a(answer ? powers : std::vector<C2>{z});
        a.arrow(z, "z");
        if (answer && n > 1) {
            for (std::size_t k = 1; k < powers.size(); ++k) a.dashed(powers[k - 1], powers[k]);
            a.arrow(powers.back(), "z^{" + std::to_string(n) + "}", Pen::bold_arrow);
        }
        return a.finish("\\(" + zl + "\\), \\(n = " + std::to_string(n) + "\\)");
    }
    return {};
}

// --- 3-D pictures ----------------------------------------------------------------------

V3 v3(const Vec3& v) { return {approx(v[0]), approx(v[1]), approx(v[2])}; }
V3 v3(const Value& v) { return {approx(v.components[0]), approx(v.components[1]), approx(v.components[2])}; }

/// Rodrigues' rotation of p by t about the unit axis n (for drawing the path only).
V3 turn(V3 p, V3 n, double t) {
    return std::cos(t) * p + std::sin(t) * cross3(n, p) + (1 - std::cos(t)) * dot3(n, p) * n;
}

/// A 3-D picture seen orthographically from a View (z up), scaled so the data fit ~5 cm.
class Space {
public:
    Space(const std::vector<V3>& fit, const View& view) : view_(view) {
        double M = 1;
        for (const V3& p : fit) M = std::max({M, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
        M_ = M;
        unit_ = 2.3 / M;
        c_.set_unit(unit_);
        axes();
    }
    P2 at(V3 p) const { return unit_ * view_.at(p); }
    double extent() const { return M_; }
    Canvas& canvas() { return c_; }

    void segment(V3 a, V3 b, Pen pen) {
        c_.draw(Line{pen, {at(a), at(b)}});
        c_.obstacle(at(a), at(b));
    }
    void point(V3 p, const std::string& label, bool filled = true) {
        const P2 q = at(p);
        c_.draw(Dot{q, 1.7, !filled});
        c_.dot(q);
        if (!label.empty()) c_.label(q, label, prefer_away(q));
    }
    void polygon(const std::vector<V3>& ps, Pen pen) {
        std::vector<P2> drawn;
        for (const V3& p : ps) drawn.push_back(at(p));
        c_.draw(Line{pen, drawn, true});
        for (std::size_t k = 0; k < ps.size(); ++k) c_.obstacle(drawn[k], drawn[(k + 1) % ps.size()]);
        c_.face(drawn);
    }
    /// The rotation axis through 0 along the unit vector n, with its name at the tip.
    void rotation_axis(V3 n, const std::string& name) {
        const double L = 1.35 * M_;
        const V3 a = -L * n, b = L * n;
        c_.draw(Line{Pen::long_dashed_arrow, {at(a), at(b)}});
        c_.obstacle(at(a), at(b));
        c_.label(at(b), name, std::atan2(at(b).y, at(b).x) * 180 / kPi);
    }
    /// The circular path of p about the axis n through angle t, with the angle's label.
    void path(V3 p, V3 n, double t, const std::string& label, bool spokes) {
        const V3 c = dot3(p, n) * n;
        if (len3(p - c) < 1e-9 * M_) return;  // on the axis: it does not move
        std::vector<P2> ps;
        const int steps = std::max(12, static_cast<int>(std::fabs(t) * 16));
        for (int k = 0; k <= steps; ++k) ps.push_back(at(turn(p, n, t * k / steps)));
        c_.draw(Line{Pen::dotted_arrow, ps});
        c_.polyline_obstacle(ps);
        if (spokes) {
            segment(c, p, Pen::thin_dashed);
            segment(c, turn(p, n, t), Pen::thin_dashed);
            c_.draw(Dot{at(c), 1, false});
            c_.dot(at(c));
        }
        if (!label.empty()) {
            // beside the path, away from its centre, anywhere along its middle third
            const P2 centre = at(c);
            c_.label_along(anchors_along([&](double s) { return at(turn(p, n, t * s)); },
                                         [&](double s) {
                                             const P2 m = at(turn(p, n, t * s));
                                             return std::atan2(m.y - centre.y, m.x - centre.x) * 180 / kPi;
                                         }),
                           label, 0.06);
        }
    }
    Drawing finish(const std::string& caption) const { return c_.finish(caption); }

private:
    Canvas c_;
    View view_;
    double M_ = 1, unit_ = 1;

    double prefer_away(P2 q) const {
        return norm(q) < 1e-6 ? 45 : std::atan2(q.y, q.x) * 180 / kPi;
    }
    void axes() {
        const double L = 1.25 * M_, Ln = 0.75 * M_;
        const char* names[3] = {"x", "y", "z"};
        for (int k = 0; k < 3; ++k) {
            V3 e{};
            (k == 0 ? e.x : k == 1 ? e.y : e.z) = 1;
            const P2 a = at(-Ln * e), b = at(L * e);
            c_.draw(Line{Pen::gray_arrow, {a, b}});
            c_.obstacle(a, b);
            c_.label(b, names[k], std::atan2(b.y, b.x) * 180 / kPi, 0.05);
        }
        c_.dot({0, 0});
    }
};

std::string axis_latex(const Vec3& a) { return show(Value::point(a[0], a[1], a[2])).latex; }

V3 unit3(V3 v) {
    const double l = len3(v);
    return l > 0 ? (1 / l) * v : V3{0, 0, 1};
}

/// A unit quaternion as doubles, for drawing.
struct Q4 {
    double w = 1;
    V3 u;
};

Q4 q4(const Quaternion& q) { return {approx(q.w()), {approx(q.x()), approx(q.y()), approx(q.z())}}; }

/// p turned by q: p + 2w (u × p) + 2 u × (u × p).
V3 turn_by(const Q4& q, V3 p) {
    const V3 t = cross3(q.u, p);
    return p + (2 * q.w) * t + 2.0 * cross3(q.u, t);
}

/// slerp between unit quaternions as doubles, the path drawn between two frames.
Q4 slerp4(const Q4& a, const Q4& b, double t) {
    const double d = std::clamp(a.w * b.w + dot3(a.u, b.u), -1.0, 1.0), om = std::acos(d);
    if (std::sin(om) < 1e-9) return a;
    const double ka = std::sin((1 - t) * om) / std::sin(om), kb = std::sin(t * om) / std::sin(om);
    return {ka * a.w + kb * b.w, ka * a.u + kb * b.u};
}

std::string degrees_latex(double radians) {
    const double deg = radians * 180 / kPi;
    if (std::fabs(deg - std::round(deg)) < 1e-6) return std::to_string(static_cast<long>(std::round(deg))) + "^\\circ";
    return "\\theta";
}

/// The frame turned by each orientation. One frame: x', y', z' with the rotation's axis and
/// the path of one axis tip through θ. Several (slerp): the turned x-axis of each, labelled,
/// and the path its tip takes from the first to the last.
Drawing frames_diagram(const Figure& fig, const ParamSet& ps, bool answer) {
    std::vector<Orientation> all = fig.orientations(ps);
    std::vector<Orientation> shown;
    for (const auto& o : all)
        if (answer || o.given) shown.push_back(o);
    if (shown.empty()) return {};
    const V3 e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    if (all.size() == 1) {
        const Q4 q = q4(shown[0].q);
        const double s_half = len3(q.u);
        const double sign = q.w < 0 ? -1 : 1;  // θ in [0, π]: the axis of the q with w ≥ 0
        const V3 n = s_half > 1e-9 ? (sign / s_half) * q.u : V3{0, 0, 1};
        Space sp({{1.25, 1.25, 1.25}}, View::choose({}, {n}, {n}));
        if (s_half > 1e-9) {
            const double theta = 2 * std::atan2(s_half, sign * q.w);
            sp.rotation_axis(n, "\\hat n");
            // the tip of the coordinate axis furthest from n, carried round it
            int k = 0;
            for (int i = 1; i < 3; ++i)
                if (std::fabs(dot3(e[i], n)) < std::fabs(dot3(e[k], n))) k = i;
            sp.path(e[k], n, theta, degrees_latex(theta), false);
        }
        const char* names[3] = {"x'", "y'", "z'"};
        for (int i = 0; i < 3; ++i) {
            const V3 tip = turn_by(q, e[i]);
            sp.segment({0, 0, 0}, tip, Pen::bold_arrow);
            sp.point(tip, names[i], false);
        }
        return sp.finish("The frame turned by \\(q\\): axes \\(x', y', z'\\)");
    }
    // the path of one axis tip along the interpolation, then that axis in each frame: the axis
    // whose tip travels furthest on the page, so the arc is not seen end-on
    Space sp({{1.25, 1.25, 1.25}}, View::standard());
    const Q4 first = q4(all.front().q), last = q4(all.back().q);
    auto tip_path = [&](V3 v) {
        std::vector<P2> ps;
        for (int k = 0; k <= 24; ++k) ps.push_back(sp.at(turn_by(slerp4(first, last, k / 24.0), v)));
        return ps;
    };
    auto drawn_length = [](const std::vector<P2>& ps) {
        double l = 0;
        for (std::size_t k = 1; k < ps.size(); ++k) l += norm(ps[k] - ps[k - 1]);
        return l;
    };
    int best = 0;
    for (int i = 1; i < 3; ++i)
        if (drawn_length(tip_path(e[i])) > drawn_length(tip_path(e[best])) + 1e-6) best = i;
    const std::vector<P2> tip = tip_path(e[best]);
    sp.canvas().draw(Line{Pen::dotted_arrow, tip});
    sp.canvas().polyline_obstacle(tip);
    for (const auto& o : shown) {
        const V3 end = turn_by(q4(o.q), e[best]);
        sp.segment({0, 0, 0}, end, Pen::bold_arrow);
        sp.point(end, o.label, true);
    }
    const char* axis_names[3] = {"x", "y", "z"};
    return sp.finish(std::string("The \\(") + axis_names[best] + "\\)-axis turned by each orientation, and the path of its tip");
}

/// The unit normal of the triangle a, b, c (0 for a degenerate one).
V3 face_normal(const std::vector<V3>& t) { return unit3(cross3(t[1] - t[0], t[2] - t[0])); }

Drawing rotation_diagram(const Figure& fig, const ParamSet& ps, const Solution& s, bool answer) {
    if (fig.kind == Figure::Kind::space_points) {
        const Vec3 axis_x = ps.axis("axis");
        const GiNaC::ex angle = ps.angle("angle");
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
        // a triangle and its image each seen with a fair share of its area, not edge-on
        std::vector<V3> faces;
        if (orig.size() == 3) {
            faces.push_back(face_normal(orig));
            if (answer) faces.push_back(face_normal(image));
        }
        // a single point: its circular path open
        Space sp(fit, orig.size() == 3 ? View::choose(faces, {n}) : View::choose({}, {n}, {n}));
        sp.rotation_axis(n, "\\vec n");
        if (orig.size() == 3) {
            sp.polygon(orig, Pen::face);
            if (answer) sp.polygon(image, Pen::shaded_face);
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
    if (fig.kind == Figure::Kind::space_axes && !fig.rotations.empty()) {
        const bool two = fig.rotations.size() > 1;
        const Vec3 a1 = ps.axis(fig.rotations[0].first);
        const GiNaC::ex t1 = ps.angle(fig.rotations[0].second);
        std::vector<std::pair<V3, GiNaC::ex>> rots{{unit3(v3(a1)), t1}};
        std::optional<Vec3> a2;
        if (two) {
            a2 = ps.axis(fig.rotations[1].first);
            rots.push_back({unit3(v3(*a2)), ps.angle(fig.rotations[1].second)});
        }
        std::vector<V3> lines;
        for (const auto& r : rots) lines.push_back(r.first);
        Space sp({{1.6, 1.6, 1.6}}, View::choose({}, lines, lines));
        for (std::size_t k = 0; k < rots.size(); ++k) {
            const V3 n = rots[k].first;
            const std::string sub = two ? "_" + std::to_string(k + 1) : "";
            sp.rotation_axis(n, "\\vec n" + sub);
            // a point off the axis, to show the sense of the turn
            V3 helper = std::fabs(n.z) < 0.9 ? cross3(n, {0, 0, 1}) : cross3(n, {1, 0, 0});
            helper = (0.6 * sp.extent()) * unit3(helper) + (0.9 * sp.extent()) * n;
            sp.path(helper, n, approx(rots[k].second), angle_latex(rots[k].second) + (two ? "\\ (" + std::to_string(k + 1) + ")" : ""), false);
        }
        std::string caption = two ? "First \\(" + angle_latex(t1) + "\\) about \\(" + axis_latex(a1) + "\\), then \\(" +
                                        angle_latex(rots[1].second) + "\\) about \\(" + axis_latex(*a2) + "\\)"
                                  : "Rotation by \\(" + angle_latex(t1) + "\\) about \\(\\vec n = " + axis_latex(a1) + "\\)";
        return sp.finish(caption);
    }
    return {};
}

/// The picture of the solution's family, or none (an empty Drawing).
Drawing draw(const Solution& s, DiagramMode mode) {
    const Family* f = find_family(s.family);
    if (!f || !has_diagram(*f)) return {};
    try {
        const ParamSet ps(*f, s.params);
        const bool answer = mode == DiagramMode::solution;
        switch (f->figure().kind) {
        case Figure::Kind::space_points:
        case Figure::Kind::space_axes: return rotation_diagram(f->figure(), ps, s, answer);
        case Figure::Kind::space_frames: return frames_diagram(f->figure(), ps, answer);
        default: return complex_diagram(f->figure(), ps, s, answer);
        }
    } catch (const std::exception&) {
        return {};  // a picture is a help, never a reason to fail the sheet
    }
}

}  // namespace

bool has_diagram(const Family& family) { return family.figure().kind != Figure::Kind::none; }

Drawing diagram_drawing(const Solution& s, DiagramMode mode) { return draw(s, mode); }

std::string diagram_latex(const Solution& s, DiagramMode mode) { return tikz_picture(draw(s, mode)); }

std::string diagram_svg(const Solution& s, DiagramMode mode) { return svg_picture(draw(s, mode)); }

PictureLayout diagram_layout(const Solution& s, DiagramMode mode) { return draw(s, mode).layout; }

}  // namespace hamilton
