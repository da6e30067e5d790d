// A TikZ picture being assembled: what is drawn, and labels placed so that none overlaps
// another label or covers a drawn point.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace hamilton {

/// A point on the page, in cm.
struct P2 {
    double x = 0, y = 0;
};
inline P2 operator+(P2 a, P2 b) { return {a.x + b.x, a.y + b.y}; }
inline P2 operator-(P2 a, P2 b) { return {a.x - b.x, a.y - b.y}; }
inline P2 operator*(double s, P2 a) { return {s * a.x, s * a.y}; }
inline double norm(P2 a) { return std::hypot(a.x, a.y); }

/// An axis-parallel rectangle on the page (cm), x0 ≤ x1 and y0 ≤ y1.
struct Box {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    /// The area the two boxes share (0 when they only touch or are apart).
    double overlap(const Box& o) const;
    /// True if p lies in the box or within `margin` of it.
    bool near(P2 p, double margin = 0) const;
    /// The length of the segment a–b that lies inside the box.
    double crossing(P2 a, P2 b) const;
    /// True if o lies wholly inside this box.
    bool holds(const Box& o) const { return o.x0 >= x0 && o.y0 >= y0 && o.x1 <= x1 && o.y1 <= y1; }
    Box grown(double m) const { return {x0 - m, y0 - m, x1 + m, y1 + m}; }
    /// The smallest box holding both.
    Box joined(const Box& o) const;
};

/// Where a finished picture put its things, for checking the layout (cm).
struct PictureLayout {
    std::vector<Box> labels;        ///< every label the picture placed
    std::vector<Box> frame_labels;  ///< labels fixed by the frame: tick numbers, "Re", "Im", "0"
    std::vector<P2> dots;           ///< every point drawn as a dot
    std::optional<Box> ink;         ///< what every line, arc and dot covers, the frame's axes left out
    std::optional<Box> frame;       ///< an Argand diagram's axes: the rectangle they span
    std::vector<std::vector<P2>> faces;  ///< the filled polygons (triangles), as drawn
    double unit = 1;                ///< cm per unit of the data
};

/// The TikZ code of a picture and where it put things.
struct Picture {
    std::string tikz;
    PictureLayout layout;
};

class Canvas {
public:
    /// The radius of a drawn dot (1.7pt), which no label may cover.
    static constexpr double kDotRadius = 0.06;

    /// A drawing command, drawn in the order given.
    void draw(const std::string& cmd) { cmds_.push_back(cmd); }
    /// A drawing command put beneath everything else (the axes).
    void underlay(const std::string& cmd) { under_.push_back(cmd); }
    /// A line labels should keep off; `frame`: one of the axes, not counted as ink.
    void obstacle(P2 a, P2 b, bool frame = false);
    void polyline_obstacle(const std::vector<P2>& ps, bool frame = false);
    /// A drawn point: no label may cover it.
    void dot(P2 p);
    /// A filled polygon already drawn, recorded in the layout.
    void face(const std::vector<P2>& ps) { faces_.push_back(ps); }
    /// A label of the frame fixed in place (a tick number), if it is clear of every dot, every
    /// line but the frame's and every fixed label; returns whether it was kept.
    bool fixed_label(const Box& b);
    /// A label in math mode at a point, preferably in direction `prefer` (degrees), its
    /// nearest edge `gap` cm away.
    void label(P2 at, const std::string& math, double prefer, double gap = 0.1);
    /// A label of a curve: at any of the anchors (each with its preferred direction), the
    /// first ones preferred; for an arc's or a segment's label, which may slide along it.
    struct Anchor {
        P2 at;
        double prefer;
    };
    void label_along(std::vector<Anchor> anchors, const std::string& math, double gap = 0.1);

    /// What the lines, arcs and dots drawn so far cover (the frame left out); empty if nothing.
    std::optional<Box> ink() const;
    /// The boxes the labels would take, placed in order, each clear of the fixed labels, the
    /// labels before it and every dot when there is any such place within reach.
    std::vector<Box> placed_boxes() const;
    void set_frame(const Box& frame) { frame_ = frame; }
    void set_unit(double unit) { unit_ = unit; }
    /// The picture, with a caption under it.
    Picture finish(const std::string& caption = "") const;

private:
    struct Seg {
        P2 a, b;
        bool frame;
    };
    struct Label {
        std::vector<Anchor> anchors;
        std::string math;
        double gap;
    };
    struct Placement {
        Box box;
        P2 at;          ///< where the node's anchor sits
        double anchor;  ///< TikZ anchor angle (degrees)
    };
    std::vector<std::string> under_, cmds_;
    std::vector<Seg> segs_;
    std::vector<P2> dots_;
    std::vector<Box> fixed_;
    std::vector<Label> labels_;
    std::vector<std::vector<P2>> faces_;
    std::optional<Box> frame_;
    double unit_ = 1;

    std::vector<Label> merged_labels() const;
    std::vector<Placement> place() const;
    bool clear_of_drawing(const Box& b) const;
};

}  // namespace hamilton
