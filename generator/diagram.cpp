// TikZ diagrams: Argand diagrams for the complex families, oblique 3-D pictures for rotations.
// Coordinates are computed here (cm) from approx() of the exact data, and labels are placed
// greedily where they overlap least with lines, points and other labels.
#include "generator/diagram.h"

#include "algebra/exact.h"
#include "algebra/exact_zero.h"
#include "algebra/format.h"
#include "algebra/rotation.h"
#include "families/family.h"
#include "generator/latex_printer.h"
#include "families/param_set.h"

#include <ginac/ginac.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>

namespace hamilton {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct P2 {
    double x = 0, y = 0;
};
P2 operator+(P2 a, P2 b) { return {a.x + b.x, a.y + b.y}; }
P2 operator-(P2 a, P2 b) { return {a.x - b.x, a.y - b.y}; }
P2 operator*(double s, P2 a) { return {s * a.x, s * a.y}; }
double norm(P2 a) { return std::hypot(a.x, a.y); }

/// A coordinate with three decimals; never "-0.000".
std::string num(double v) {
    if (std::fabs(v) < 0.0005) v = 0;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    return buf;
}
std::string pt(P2 p) { return "(" + num(p.x) + "," + num(p.y) + ")"; }

struct Box {
    double x0, y0, x1, y1;
    double overlap(const Box& o) const {
        const double w = std::min(x1, o.x1) - std::max(x0, o.x0);
        const double h = std::min(y1, o.y1) - std::max(y0, o.y0);
        return w > 0 && h > 0 ? w * h : 0;
    }
    bool contains(P2 p) const { return p.x > x0 && p.x < x1 && p.y > y0 && p.y < y1; }
};

/// A TikZ picture being assembled: drawing commands, and what labels must avoid.
class Canvas {
public:
    void draw(const std::string& cmd) { cmds_.push_back(cmd); }
    void obstacle(P2 a, P2 b) { segs_.push_back({a, b}); }
    void polyline_obstacle(const std::vector<P2>& ps) {
        for (std::size_t k = 1; k < ps.size(); ++k) obstacle(ps[k - 1], ps[k]);
    }
    void dot(P2 p) { dots_.push_back(p); }
    /// A label already fixed in place (tick labels), as a box to avoid.
    void fixed_box(const Box& b) { fixed_.push_back(b); }

    /// A label in math mode at a point, preferably in direction `prefer` (degrees).
    void label(P2 at, const std::string& math, double prefer, double gap = 0.1) {
        labels_.push_back({at, math, prefer, gap});
    }

    std::string finish(const std::string& caption = "") {
        std::string out = "\\begin{tikzpicture}[line cap=round, line join=round, >=stealth]\n";
        for (const auto& c : cmds_) out += "  " + c + "\n";
        std::vector<Box> placed = fixed_;
        // points drawn on top of each other get one label: "z = zw"
        std::vector<Label> merged;
        for (const auto& l : labels_) {
            auto same = std::find_if(merged.begin(), merged.end(), [&](const Label& m) { return norm(m.at - l.at) < 0.05; });
            if (same != merged.end() && same->gap == l.gap) same->math += " = " + l.math;
            else merged.push_back(l);
        }
        for (const auto& l : merged) out += "  " + place(l, placed) + "\n";
        if (!caption.empty())
            out += "  \\node[below=2pt, font=\\small] at (current bounding box.south) {" +
                   caption + "};\n";
        out += "\\end{tikzpicture}\n";
        return out;
    }

private:
    struct Seg {
        P2 a, b;
    };
    struct Label {
        P2 at;
        std::string math;
        double prefer, gap;
    };
    std::vector<std::string> cmds_;
    std::vector<Seg> segs_;
    std::vector<P2> dots_;
    std::vector<Box> fixed_;
    std::vector<Label> labels_;

    static double width_cm(const std::string& math) { return 0.18 * latex_width(math) + 0.12; }
    static double height_cm(const std::string& math) {
        return math.find("\\frac") != std::string::npos ? 0.78 : math.find("\\sqrt") != std::string::npos ? 0.5 : 0.42;
    }

    std::string place(const Label& l, std::vector<Box>& placed) const {
        const double w = width_cm(l.math), h = height_cm(l.math);
        double best_cost = 1e18;
        double best_angle = l.prefer, best_gap = l.gap;
        Box best_box{};
        for (int k = 0; k < 48; ++k) {
            const double a = l.prefer + 22.5 * (((k % 16) + 1) / 2) * (k % 2 ? 1 : -1);
            const double gap = l.gap + 0.25 * (k / 16);
            const double r = a * kPi / 180;
            // the node's border point at angle a+180 sits at `at + gap·dir`
            const P2 dir{std::cos(r), std::sin(r)};
            const double ex = std::fabs(dir.x) * w / 2, ey = std::fabs(dir.y) * h / 2;
            // centre of a box whose border point towards -dir touches at+gap·dir
            const double t = std::min(ex > 1e-9 ? (w / 2) / std::fabs(dir.x) : 1e9, ey > 1e-9 ? (h / 2) / std::fabs(dir.y) : 1e9);
            const P2 c = l.at + (gap + t) * dir;
            const Box b{c.x - w / 2, c.y - h / 2, c.x + w / 2, c.y + h / 2};
            double cost = 0.004 * std::fabs(a - l.prefer) + 0.8 * (gap - l.gap);
            for (const Box& o : placed) cost += 40 * b.overlap(o);
            for (const P2& d : dots_)
                if (b.contains(d)) cost += 3;
            for (const Seg& s : segs_) {
                const double len = norm(s.b - s.a);
                const int n = std::max(2, static_cast<int>(len / 0.06));
                int inside = 0;
                for (int i = 0; i <= n; ++i)
                    if (b.contains(s.a + (static_cast<double>(i) / n) * (s.b - s.a))) ++inside;
                cost += 0.25 * inside;
            }
            if (cost < best_cost - 1e-9) best_cost = cost, best_angle = a, best_box = b, best_gap = gap;
        }
        placed.push_back(best_box);
        const double r = best_angle * kPi / 180;
        const P2 at = l.at + best_gap * P2{std::cos(r), std::sin(r)};
        double anchor = std::fmod(best_angle + 180, 360);
        if (anchor < 0) anchor += 360;
        return "\\node[anchor=" + num(anchor) + ", inner sep=1pt, font=\\small] at " + pt(at) + " {\\(" + l.math + "\\)};";
    }
};

/// A nice tick step for data of extent R: 1, 2, 5, 10, … with at most ~5 ticks.
double tick_step(double R) {
    double step = 1;
    while (R / step > 5) {
        if (R / (step * 2) <= 5) return step * 2;
        if (R / (step * 5) <= 5) return step * 5;
        step *= 10;
    }
    return step;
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
    explicit Argand(const std::vector<C2>& fit) {
        double minx = 0, maxx = 0, miny = 0, maxy = 0, R = 0;
        for (const C2& z : fit) {
            minx = std::min(minx, z.re), maxx = std::max(maxx, z.re);
            miny = std::min(miny, z.im), maxy = std::max(maxy, z.im);
            R = std::max({R, std::fabs(z.re), std::fabs(z.im)});
        }
        if (R <= 0) R = 1;
        const double pad = 0.3 * R;
        x0_ = minx - pad, x1_ = maxx + pad, y0_ = miny - pad, y1_ = maxy + pad;
        const double span = std::max(x1_ - x0_, y1_ - y0_);
        unit_ = std::min(1.0, 4.4 / span);
        step_ = tick_step(R);
        axes();
    }

    P2 at(C2 z) const { return {z.re * unit_, z.im * unit_}; }
    double unit() const { return unit_; }
    Canvas& canvas() { return c_; }

    void arrow(C2 z, const std::string& label, const std::string& style = "thick") {
        const P2 p = at(z);
        c_.draw("\\draw[->, " + style + "] (0,0) -- " + pt(p) + ";");
        c_.draw("\\fill " + pt(p) + " circle[radius=1.6pt];");
        c_.obstacle({0, 0}, p);
        c_.dot(p);
        if (!label.empty()) c_.label(p, label, std::atan2(z.im, z.re) * 180 / kPi);
    }
    void dashed(C2 a, C2 b) {
        c_.draw("\\draw[dashed] " + pt(at(a)) + " -- " + pt(at(b)) + ";");
        c_.obstacle(at(a), at(b));
    }
    /// An arc about 0 from angle a to angle b (radians) at radius r (cm), with a label.
    void arc(double a, double b, double r, const std::string& label, const std::string& style = "->") {
        std::vector<P2> ps;
        const int n = std::max(8, static_cast<int>(std::fabs(b - a) * 12));
        for (int k = 0; k <= n; ++k) {
            const double t = a + (b - a) * k / n;
            ps.push_back({r * std::cos(t), r * std::sin(t)});
        }
        std::string path = "\\draw[" + style + "] " + pt(ps.front());
        path += " arc[start angle=" + num(a * 180 / kPi) + ", end angle=" + num(b * 180 / kPi) + ", radius=" + num(r) + "];";
        c_.draw(path);
        c_.polyline_obstacle(ps);
        if (!label.empty()) {
            const double m = (a + b) / 2;
            c_.label({r * std::cos(m), r * std::sin(m)}, label, m * 180 / kPi, 0.06);
        }
    }
    std::string finish(const std::string& caption = "") { return c_.finish(caption); }

private:
    Canvas c_;
    double x0_, x1_, y0_, y1_, unit_, step_;

    void axes() {
        const P2 a{x0_ * unit_, 0}, b{x1_ * unit_, 0}, c{0, y0_ * unit_}, d{0, y1_ * unit_};
        c_.draw("\\draw[->] " + pt(a) + " -- " + pt(b) + " node[right, font=\\small] {Re};");
        c_.draw("\\draw[->] " + pt(c) + " -- " + pt(d) + " node[above, font=\\small] {Im};");
        c_.obstacle(a, b);
        c_.obstacle(c, d);
        c_.fixed_box({b.x, -0.2, b.x + 0.7, 0.2});
        c_.fixed_box({-0.3, d.y, 0.3, d.y + 0.4});
        const double tick = 0.07;
        for (int axis = 0; axis < 2; ++axis) {
            const double lo = axis == 0 ? x0_ : y0_, hi = axis == 0 ? x1_ : y1_;
            for (long k = static_cast<long>(std::ceil(lo / step_)); k * step_ <= hi; ++k) {
                if (k == 0) continue;
                const double v = k * step_ * unit_;
                if (std::fabs(v) > (axis == 0 ? std::fabs(x1_ * unit_) : std::fabs(y1_ * unit_)) - 0.3 && v > 0) continue;
                const std::string txt = std::to_string(static_cast<long>(k * step_));
                if (axis == 0) {
                    c_.draw("\\draw " + pt({v, -tick}) + " -- " + pt({v, tick}) + " node[pos=0, below, font=\\scriptsize, inner sep=1.5pt] {$" + txt + "$};");
                    c_.fixed_box({v - 0.15, -0.4, v + 0.15, -tick});
                } else {
                    c_.draw("\\draw " + pt({-tick, v}) + " -- " + pt({tick, v}) + " node[pos=0, left, font=\\scriptsize, inner sep=1.5pt] {$" + txt + "$};");
                    c_.fixed_box({-0.45, v - 0.12, -tick, v + 0.12});
                }
            }
        }
        c_.draw("\\node[below left, font=\\scriptsize, inner sep=1.5pt] at (0,0) {$0$};");
        c_.fixed_box({-0.3, -0.35, 0, 0});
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

std::string complex_diagram(const Figure& fig, const ParamSet& ps, const Solution& s, bool answer) {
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
            a.arrow(r, fig.result, "very thick");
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
        if (fig.unit_circle) {
            a.canvas().draw("\\draw[densely dotted] (0,0) circle[radius=" + num(a.unit()) + "];");
        }
        a.arrow(z, "z");
        if (answer) {
            if (fig.mirror) a.dashed(z, r);
            a.arrow(r, fig.result, "very thick");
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
            const P2 mid = 0.5 * a.at(z);
            const std::string& r = fig.result;
            a.canvas().label(mid, r, arg(z) * 180 / kPi + 90, 0.08);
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
            a.arc(arg(z), arg(z) + t, rz, "", "densely dotted");
            a.arrow(r, "z'", "very thick");
        }
        return a.finish("\\(" + zl + "\\) turned by \\(" + angle_latex(angle) + "\\)");
    }
    if (fig.kind == Figure::Kind::argand_roots) {
        // the roots on their circle, a regular polygon; z itself only where it fits beside them
        std::vector<C2> roots;
        for (const PartAnswer& a : s.answers) roots.push_back(cval(a.value));
        if (roots.empty()) return "";
        const double rho = modulus(roots[0]);
        const bool show_z = modulus(z) <= 2.5 * rho;
        std::vector<C2> fit{{rho, rho}, {-rho, -rho}};
        if (show_z) fit.push_back(z);
        Argand a(fit);
        if (show_z) a.arrow(z, "z", "thin");
        if (!answer) return a.finish("\\(" + zl + "\\)");
        a.canvas().draw("\\draw[densely dotted] (0,0) circle[radius=" + num(rho * a.unit()) + "];");
        if (roots.size() > 2) {
            std::string path = "\\draw[dashed] ";
            for (const C2& w : roots) path += pt(a.at(w)) + " -- ";
            a.canvas().draw(path + "cycle;");
        }
        for (std::size_t k = 0; k < roots.size(); ++k) a.arrow(roots[k], "w_{" + std::to_string(k) + "}", "very thick");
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
            a.arrow(powers.back(), "z^{" + std::to_string(n) + "}", "very thick");
        }
        return a.finish("\\(" + zl + "\\), \\(n = " + std::to_string(n) + "\\)");
    }
    return "";
}

// --- 3-D pictures ----------------------------------------------------------------------

struct V3 {
    double x = 0, y = 0, z = 0;
};
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot3(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross3(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double len3(V3 a) { return std::sqrt(dot3(a, a)); }
V3 v3(const Vec3& v) { return {approx(v[0]), approx(v[1]), approx(v[2])}; }
V3 v3(const Value& v) { return {approx(v.components[0]), approx(v.components[1]), approx(v.components[2])}; }

/// Rodrigues' rotation of p by t about the unit axis n (for drawing the path only).
V3 turn(V3 p, V3 n, double t) {
    return std::cos(t) * p + std::sin(t) * cross3(n, p) + (1 - std::cos(t)) * dot3(n, p) * n;
}

/// A cabinet-style oblique projection: y to the right, z up, x towards the viewer
/// (drawn down-left at 30° below the horizontal, foreshortened to 0.6), scaled so the data fit ~5 cm.
class Space {
public:
    explicit Space(const std::vector<V3>& fit) {
        double M = 1;
        for (const V3& p : fit) M = std::max({M, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
        M_ = M;
        unit_ = 2.3 / M;
        axes();
    }
    P2 at(V3 p) const {
        // x at 210° rather than the usual 225°: at 45° the common axis (1, 1, 1) would be
        // drawn on top of the x-axis
        const double k = 0.6, cx = k * std::cos(kPi / 6), cy = k * std::sin(kPi / 6);
        return {unit_ * (p.y - cx * p.x), unit_ * (p.z - cy * p.x)};
    }
    double extent() const { return M_; }
    Canvas& canvas() { return c_; }

    void segment(V3 a, V3 b, const std::string& style) {
        c_.draw("\\draw[" + style + "] " + pt(at(a)) + " -- " + pt(at(b)) + ";");
        c_.obstacle(at(a), at(b));
    }
    void point(V3 p, const std::string& label, bool filled = true) {
        const P2 q = at(p);
        c_.draw(std::string(filled ? "\\fill " : "\\filldraw[fill=white] ") + pt(q) + " circle[radius=1.7pt];");
        c_.dot(q);
        if (!label.empty()) c_.label(q, label, prefer_away(q));
    }
    void polygon(const std::vector<V3>& ps, const std::string& style) {
        std::string path = "\\draw[" + style + "] ";
        for (const V3& p : ps) path += pt(at(p)) + " -- ";
        path += "cycle;";
        c_.draw(path);
        for (std::size_t k = 0; k < ps.size(); ++k) c_.obstacle(at(ps[k]), at(ps[(k + 1) % ps.size()]));
    }
    /// The rotation axis through 0 along the unit vector n, with its name at the tip.
    void rotation_axis(V3 n, const std::string& name) {
        const double L = 1.35 * M_;
        const V3 a = -L * n, b = L * n;
        c_.draw("\\draw[->, very thick, dash pattern=on 5pt off 2pt] " + pt(at(a)) + " -- " + pt(at(b)) + ";");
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
        std::string cmd = "\\draw[->, densely dotted, thick] ";
        for (std::size_t k = 0; k < ps.size(); ++k) cmd += (k ? " -- " : "") + pt(ps[k]);
        c_.draw(cmd + ";");
        c_.polyline_obstacle(ps);
        if (spokes) {
            segment(c, p, "densely dashed, thin");
            segment(c, turn(p, n, t), "densely dashed, thin");
            c_.draw("\\fill " + pt(at(c)) + " circle[radius=1pt];");
        }
        if (!label.empty()) {
            const P2 mid = at(turn(p, n, t / 2));
            const P2 centre = at(c);
            c_.label(mid, label, std::atan2(mid.y - centre.y, mid.x - centre.x) * 180 / kPi, 0.06);
        }
    }
    std::string finish(const std::string& caption) { return c_.finish(caption); }

private:
    Canvas c_;
    double M_ = 1, unit_ = 1;
    P2 centre_{};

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
            c_.draw("\\draw[->, gray] " + pt(a) + " -- " + pt(b) + ";");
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
std::string frames_diagram(const Figure& fig, const ParamSet& ps, bool answer) {
    std::vector<Orientation> all = fig.orientations(ps);
    std::vector<Orientation> shown;
    for (const auto& o : all)
        if (answer || o.given) shown.push_back(o);
    if (shown.empty()) return "";
    Space sp({{1.25, 1.25, 1.25}});
    const V3 e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    if (all.size() == 1) {
        const Q4 q = q4(shown[0].q);
        const double s_half = len3(q.u);
        if (s_half > 1e-9) {
            const double sign = q.w < 0 ? -1 : 1;  // θ in [0, π]: the axis of the q with w ≥ 0
            const V3 n = (sign / s_half) * q.u;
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
            sp.segment({0, 0, 0}, tip, "->, very thick");
            sp.point(tip, names[i], false);
        }
        return sp.finish("The frame turned by \\(q\\): axes \\(x', y', z'\\)");
    }
    // the path of one axis tip along the interpolation, then that axis in each frame: the axis
    // whose tip travels furthest on the page, so the arc is not seen end-on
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
    std::string path = "\\draw[->, densely dotted, thick] ";
    for (std::size_t k = 0; k < tip.size(); ++k) path += (k ? " -- " : "") + pt(tip[k]);
    sp.canvas().draw(path + ";");
    sp.canvas().polyline_obstacle(tip);
    for (const auto& o : shown) {
        const V3 end = turn_by(q4(o.q), e[best]);
        sp.segment({0, 0, 0}, end, "->, very thick");
        sp.point(end, o.label, true);
    }
    const char* axis_names[3] = {"x", "y", "z"};
    return sp.finish(std::string("The \\(") + axis_names[best] + "\\)-axis turned by each orientation, and the path of its tip");
}

std::string rotation_diagram(const Figure& fig, const ParamSet& ps, const Solution& s, bool answer) {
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
        Space sp(fit);
        sp.rotation_axis(n, "\\vec n");
        if (orig.size() == 3) {
            sp.polygon(orig, "thick, fill=black!12");
            if (answer) sp.polygon(image, "thick, dashed, fill=black!30, fill opacity=0.6");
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
        Space sp({{1.6, 1.6, 1.6}});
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
    return "";
}

}  // namespace

bool has_diagram(const Family& family) { return family.figure().kind != Figure::Kind::none; }

std::string diagram_latex(const Solution& s, DiagramMode mode) {
    const Family* f = find_family(s.family);
    if (!f || !has_diagram(*f)) return "";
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
        return "";  // a picture is a help, never a reason to fail the sheet
    }
}

}  // namespace hamilton
