// Diagrams laid out from a solution's Scene (families/scene.h): Argand diagrams and 3-D
// pictures, once as a Drawing. The geometry comes with the solution; here the Canvas places
// the labels, the View chooses where a 3-D picture is seen from, and the TikZ and SVG
// printers print the same Drawing. Nothing here reads a parameter or an exact value.
#include "generator/diagram.h"

#include "families/scene.h"
#include "generator/canvas.h"
#include "generator/svg_printer.h"
#include "generator/tikz_printer.h"
#include "generator/view.h"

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


class Argand {
public:
    /// Scaled so that the points of `fit` take about 4.4 cm; the axes are drawn last,
    /// sized to what was drawn and labelled.
    explicit Argand(const std::vector<V3>& fit) {
        double minx = 0, maxx = 0, miny = 0, maxy = 0, R = 0;
        for (const V3& z : fit) {
            minx = std::min(minx, z.x), maxx = std::max(maxx, z.x);
            miny = std::min(miny, z.y), maxy = std::max(maxy, z.y);
            R = std::max({R, std::fabs(z.x), std::fabs(z.y)});
        }
        if (R <= 0) R = 1;
        const double pad = 0.3 * R;
        const double span = std::max(maxx - minx, maxy - miny) + 2 * pad;
        unit_ = std::min(1.0, 4.4 / span);
        step_ = tick_step(R, unit_);
        frame_ = {(minx - pad) * unit_, (miny - pad) * unit_, (maxx + pad) * unit_, (maxy + pad) * unit_};
    }

    P2 at(V3 z) const { return {z.x * unit_, z.y * unit_}; }
    double unit() const { return unit_; }
    Canvas& canvas() { return c_; }

    void arrow(V3 z, const std::string& label, Pen pen = Pen::thick_arrow) {
        const P2 p = at(z);
        c_.draw(Vector{pen, p});
        c_.draw(Dot{p, 1.6, false});
        c_.obstacle({0, 0}, p);
        c_.dot(p);
        if (!label.empty()) c_.label(p, label, std::atan2(z.y, z.x) * 180 / kPi);
    }
    void dashed(V3 a, V3 b) {
        c_.draw(Line{Pen::dashed, {at(a), at(b)}});
        c_.obstacle(at(a), at(b));
    }
    /// A closed polygon through the points, dashed.
    void dashed_polygon(const std::vector<V3>& zs) {
        std::vector<P2> ps;
        for (const V3& w : zs) ps.push_back(at(w));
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
    void segment_label(V3 z, const std::string& label) {
        const P2 p = at(z);
        const double side = std::atan2(z.y, z.x) * 180 / kPi + 90;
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

/// A 3-D picture seen orthographically from a View (z up), scaled so the data fit ~5 cm.
class Space {
public:
    Space(const std::vector<V3>& fit, const View& view) : view_(view), M_(extent(fit)) {
        unit_ = 2.3 / M_;
        c_.set_unit(unit_);
        axes();
    }
    P2 at(V3 p) const { return unit_ * view_.at(p); }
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


/// The pen of a stroke, for an Argand diagram's arrows and lines.
Pen pen_of(Stroke s) {
    switch (s) {
    case Stroke::given: return Pen::thick_arrow;
    case Stroke::thin: return Pen::thin_arrow;
    case Stroke::answer: return Pen::bold_arrow;
    case Stroke::dashed: return Pen::dashed;
    case Stroke::dotted: return Pen::dotted;
    case Stroke::arc: return Pen::arrow;
    case Stroke::face: return Pen::face;
    case Stroke::shaded_face: return Pen::shaded_face;
    }
    return Pen::plain;
}

Drawing argand_drawing(const Scene& scene) {
    Argand a(scene.fit);
    for (const Mark& m : scene.marks) {
        switch (m.kind) {
        case Mark::Kind::arrow: a.arrow(m.at[0], m.label, pen_of(m.stroke)); break;
        case Mark::Kind::segment: a.dashed(m.at[0], m.at[1]); break;
        case Mark::Kind::polygon: a.dashed_polygon(m.at); break;
        case Mark::Kind::circle: a.circle(m.to); break;
        case Mark::Kind::length_label: a.segment_label(m.at[0], m.label); break;
        case Mark::Kind::arc: {
            const double r = m.share * (std::hypot(m.at[0].x, m.at[0].y) * a.unit());
            a.arc(m.from, m.to, m.cap > 0 ? std::min(m.cap, r) : r, m.label, pen_of(m.stroke));
            break;
        }
        default: break;  // a 3-D mark has no place in the plane
        }
    }
    return a.finish(scene.caption);
}

/// slerp between unit quaternions as doubles, the path drawn between two frames.
Turn slerp4(const Turn& a, const Turn& b, double t) {
    const double d = std::clamp(a.w * b.w + dot3(a.u, b.u), -1.0, 1.0), om = std::acos(d);
    if (std::sin(om) < 1e-9) return a;
    const double ka = std::sin((1 - t) * om) / std::sin(om), kb = std::sin(t * om) / std::sin(om);
    return {ka * a.w + kb * b.w, ka * a.u + kb * b.u};
}

/// The path of one axis tip along the interpolation, then that axis in each frame: the axis
/// whose tip travels furthest on the page, so the arc is not seen end-on. Returns its name.
const char* tip_path(Space& sp, const Mark& m) {
    const V3 e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const Turn first = m.turns[0], last = m.turns[1];
    auto path_of = [&](V3 v) {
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
        if (drawn_length(path_of(e[i])) > drawn_length(path_of(e[best])) + 1e-6) best = i;
    const std::vector<P2> tip = path_of(e[best]);
    sp.canvas().draw(Line{Pen::dotted_arrow, tip});
    sp.canvas().polyline_obstacle(tip);
    for (std::size_t k = 2; k < m.turns.size(); ++k) {
        const V3 end = turn_by(m.turns[k], e[best]);
        sp.segment({0, 0, 0}, end, Pen::bold_arrow);
        sp.point(end, m.labels[k - 2], true);
    }
    static const char* names[3] = {"x", "y", "z"};
    return names[best];
}

/// What the picture asks of its view.
View::Needs needs_of(const Scene& scene) { return {scene.faces, scene.lines, scene.circles}; }

/// The view a 3-D scene is seen from: the usual one where it asks for it, else the sheet's
/// one where that serves it, else its own best.
View view_of(const Scene& scene, const std::optional<View>& sheet_view) {
    if (scene.standard_view) return View::standard();
    if (sheet_view && sheet_view->serves(needs_of(scene))) return *sheet_view;
    return View::choose(scene.faces, scene.lines, scene.circles);
}

Drawing space_drawing(const Scene& scene, const std::optional<View>& sheet_view) {
    Space sp(scene.fit, view_of(scene, sheet_view));
    std::string caption = scene.caption;
    for (const Mark& m : scene.marks) {
        switch (m.kind) {
        case Mark::Kind::axis: sp.rotation_axis(m.at[0], m.label); break;
        case Mark::Kind::polygon: sp.polygon(m.at, pen_of(m.stroke)); break;
        case Mark::Kind::path: sp.path(m.at[0], m.at[1], m.to, m.label, m.flag); break;
        case Mark::Kind::point: sp.point(m.at[0], m.label, m.flag); break;
        case Mark::Kind::segment: sp.segment(m.at[0], m.at[1], pen_of(m.stroke)); break;
        case Mark::Kind::tip_path:
            caption = std::string("The \\(") + tip_path(sp, m) + "\\)-axis turned by each orientation, and the path of its tip";
            break;
        default: break;  // a plane mark has no place in space
        }
    }
    return sp.finish(caption);
}

const Scene& scene_of(const Solution& s, DiagramMode mode) {
    return mode == DiagramMode::solution ? s.figure.solution : s.figure.problem;
}

/// The picture of the solution in this mode, or none (an empty Drawing).
Drawing draw(const Solution& s, DiagramMode mode, const std::optional<View>& sheet_view = std::nullopt) {
    const Scene& scene = scene_of(s, mode);
    switch (scene.kind) {
    case Scene::Kind::argand: return argand_drawing(scene);
    case Scene::Kind::space: return space_drawing(scene, sheet_view);
    case Scene::Kind::none: return {};
    }
    return {};
}

}  // namespace

Drawing diagram_drawing(const Solution& s, DiagramMode mode) { return draw(s, mode); }

std::string diagram_latex(const Solution& s, DiagramMode mode, const std::optional<View>& sheet_view) {
    return tikz_picture(draw(s, mode, sheet_view));
}

std::optional<View> sheet_view_of(const std::vector<const Solution*>& solutions, DiagramMode mode) {
    std::vector<View::Needs> pictures;
    for (const Solution* s : solutions) {
        const Scene& scene = scene_of(*s, mode);
        if (scene.kind == Scene::Kind::space && !scene.standard_view) pictures.push_back(needs_of(scene));
    }
    return View::shared_by(pictures);
}

std::string diagram_svg(const Solution& s, DiagramMode mode) { return svg_picture(draw(s, mode)); }

PictureLayout diagram_layout(const Solution& s, DiagramMode mode) { return draw(s, mode).layout; }

}  // namespace hamilton
