// Label placement: every candidate place around a label's anchors is scored, and a place
// that overlaps a label or covers a dot is taken only when there is no other.
#include "generator/canvas.h"

#include "generator/latex_printer.h"

#include <algorithm>
#include <limits>

namespace hamilton {

namespace {

constexpr double kPi = 3.14159265358979323846;
/// Labels keep this far from each other, so that two never touch (cm); from a tick number
/// farther, so that "w" beside "−6" does not read as "w−6".
constexpr double kLabelMargin = 0.05, kFrameLabelMargin = 0.12;

// The size of a label set in \small: the printer's digit widths, and a taller box for a
// fraction or a root.
double width_cm(const std::string& math) { return 0.18 * latex_width(math) + 0.12; }
double height_cm(const std::string& math) {
    return math.find("\\frac") != std::string::npos ? 0.78 : math.find("\\sqrt") != std::string::npos ? 0.5 : 0.42;
}

double distance(const Box& b, P2 p) {
    const double dx = std::max({b.x0 - p.x, 0.0, p.x - b.x1}), dy = std::max({b.y0 - p.y, 0.0, p.y - b.y1});
    return std::hypot(dx, dy);
}

}  // namespace

double Box::overlap(const Box& o) const {
    const double w = std::min(x1, o.x1) - std::max(x0, o.x0);
    const double h = std::min(y1, o.y1) - std::max(y0, o.y0);
    return w > 0 && h > 0 ? w * h : 0;
}

bool Box::near(P2 p, double margin) const { return distance(*this, p) <= margin; }

double Box::crossing(P2 a, P2 b) const {
    // Liang–Barsky: clip the parameter range of a + t(b − a) to the box
    double t0 = 0, t1 = 1;
    const P2 d = b - a;
    const double p[4] = {-d.x, d.x, -d.y, d.y}, q[4] = {a.x - x0, x1 - a.x, a.y - y0, y1 - a.y};
    for (int i = 0; i < 4; ++i) {
        if (std::fabs(p[i]) < 1e-12) {
            if (q[i] < 0) return 0;
            continue;
        }
        const double t = q[i] / p[i];
        if (p[i] < 0) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
        if (t0 > t1) return 0;
    }
    return (t1 - t0) * norm(d);
}

Box Box::joined(const Box& o) const {
    return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
}

void Canvas::obstacle(P2 a, P2 b, bool frame) { segs_.push_back({a, b, frame}); }

void Canvas::polyline_obstacle(const std::vector<P2>& ps, bool frame) {
    for (std::size_t k = 1; k < ps.size(); ++k) obstacle(ps[k - 1], ps[k], frame);
}

void Canvas::dot(P2 p) { dots_.push_back(p); }

bool Canvas::clear_of_drawing(const Box& b) const {
    for (const P2& d : dots_)
        if (b.near(d, kDotRadius)) return false;
    for (const Seg& s : segs_)
        if (!s.frame && b.crossing(s.a, s.b) > 0) return false;
    return true;
}

bool Canvas::fixed_label(const Box& b) {
    if (!clear_of_drawing(b)) return false;
    for (const Box& f : fixed_)
        if (b.grown(kLabelMargin / 2).overlap(f.grown(kLabelMargin / 2)) > 0) return false;
    fixed_.push_back(b);
    return true;
}

void Canvas::label(P2 at, const std::string& math, double prefer, double gap) {
    labels_.push_back({{{at, prefer}}, math, gap});
}

void Canvas::label_along(std::vector<Anchor> anchors, const std::string& math, double gap) {
    if (!anchors.empty()) labels_.push_back({std::move(anchors), math, gap});
}

std::optional<Box> Canvas::ink() const {
    std::optional<Box> out;
    auto add = [&](const Box& b) { out = out ? out->joined(b) : b; };
    for (const Seg& s : segs_)
        if (!s.frame) add({std::min(s.a.x, s.b.x), std::min(s.a.y, s.b.y), std::max(s.a.x, s.b.x), std::max(s.a.y, s.b.y)});
    for (const P2& d : dots_) add(Box{d.x, d.y, d.x, d.y}.grown(kDotRadius));
    return out;
}

std::vector<Canvas::Label> Canvas::merged_labels() const {
    // points drawn on top of each other get one label: "z = zw"
    std::vector<Label> merged;
    for (const Label& l : labels_) {
        auto same = std::find_if(merged.begin(), merged.end(), [&](const Label& m) {
            return m.anchors.size() == 1 && l.anchors.size() == 1 && norm(m.anchors[0].at - l.anchors[0].at) < 0.05 &&
                   m.gap == l.gap;
        });
        if (same != merged.end()) same->math += " = " + l.math;
        else merged.push_back(l);
    }
    return merged;
}

std::vector<Canvas::Placement> Canvas::place() const {
    // rings farther out are tried with every direction; a label may go farther from its
    // anchor to stay clear, never onto another label or a dot while a clear place exists
    static const double kExtraGap[] = {0, 0.08, 0.18, 0.3, 0.45, 0.65, 0.9, 1.2, 1.6};
    std::vector<Box> taken = fixed_;
    std::vector<Placement> out;
    for (const Label& l : merged_labels()) {
        const double w = width_cm(l.math), h = height_cm(l.math);
        double best_cost = std::numeric_limits<double>::infinity();
        bool best_clear = false;
        Placement best{};
        for (std::size_t ai = 0; ai < l.anchors.size(); ++ai) {
            const Anchor& an = l.anchors[ai];
            for (int k = 0; k < 24; ++k) {
                const double turn = 15.0 * ((k + 1) / 2) * (k % 2 ? 1 : -1);
                const double a = an.prefer + turn, r = a * kPi / 180;
                const P2 dir{std::cos(r), std::sin(r)};
                // the distance from the box's centre to its border in direction −dir
                const double t = std::min(std::fabs(dir.x) > 1e-9 ? (w / 2) / std::fabs(dir.x) : 1e9,
                                          std::fabs(dir.y) > 1e-9 ? (h / 2) / std::fabs(dir.y) : 1e9);
                for (double extra : kExtraGap) {
                    const double gap = l.gap + extra;
                    const P2 c = an.at + (gap + t) * dir;
                    const Box b{c.x - w / 2, c.y - h / 2, c.x + w / 2, c.y + h / 2};
                    bool clear = true;
                    for (std::size_t i = 0; i < taken.size(); ++i)
                        if (b.grown(i < fixed_.size() ? kFrameLabelMargin : kLabelMargin).overlap(taken[i]) > 0) clear = false;
                    for (const P2& d : dots_)
                        if (b.near(d, kDotRadius + 0.02)) clear = false;
                    if (!clear && best_clear) continue;
                    double cost = 0.004 * std::fabs(turn) + 1.5 * extra + 0.15 * static_cast<double>(ai);
                    for (const Seg& s : segs_) cost += (s.frame ? 1.5 : 3.0) * b.crossing(s.a, s.b);
                    if (!clear) {
                        for (const Box& o : taken) cost += 40 * b.overlap(o);
                        for (const P2& d : dots_)
                            if (b.near(d, kDotRadius)) cost += 3;
                    }
                    if ((clear && !best_clear) || cost < best_cost - 1e-9) {
                        best_cost = cost, best_clear = clear;
                        const double anchor = std::fmod(std::fmod(a + 180, 360) + 360, 360);
                        best = {b, an.at + gap * dir, anchor};
                    }
                }
            }
        }
        taken.push_back(best.box);
        out.push_back(best);
    }
    return out;
}

std::vector<Box> Canvas::placed_boxes() const {
    std::vector<Box> out;
    for (const Placement& p : place()) out.push_back(p.box);
    return out;
}

Drawing Canvas::finish(const std::string& caption) const {
    Drawing d;
    d.shapes = under_;
    d.shapes.insert(d.shapes.end(), cmds_.begin(), cmds_.end());
    const std::vector<Label> labels = merged_labels();
    const std::vector<Placement> placed = place();
    for (std::size_t k = 0; k < placed.size(); ++k) {
        d.labels.push_back({placed[k].at, placed[k].anchor, placed[k].box, labels[k].math});
        d.layout.labels.push_back(placed[k].box);
    }
    d.caption = caption;
    d.layout.frame_labels = fixed_;
    d.layout.dots = dots_;
    d.layout.ink = ink();
    d.layout.frame = frame_;
    d.layout.faces = faces_;
    d.layout.unit = unit_;
    return d;
}

}  // namespace hamilton
