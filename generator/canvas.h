// A picture being assembled: what is drawn, and labels placed so that none overlaps
// another label or covers a drawn point. It finishes as a Drawing, which printers print.
#pragma once

#include "generator/drawing.h"

#include <optional>
#include <string>
#include <vector>

namespace hamilton {

class Canvas {
public:
    /// The radius of a drawn dot (1.7pt), which no label may cover.
    static constexpr double kDotRadius = 0.06;

    /// A shape, drawn in the order given.
    void draw(Shape s) { cmds_.push_back(std::move(s)); }
    /// A shape put beneath everything else (the axes).
    void underlay(Shape s) { under_.push_back(std::move(s)); }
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
    /// The picture with its labels placed, and a caption (prose with \( … \) maths) under it.
    Drawing finish(const std::string& caption = "") const;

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
    std::vector<Shape> under_, cmds_;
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
