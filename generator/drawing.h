// A laid-out diagram as data: every line, dot and label where it goes (cm, y up). The TikZ
// printer (generator/tikz_printer.h) and the SVG printer (generator/svg_printer.h) read the
// same Drawing, so a sheet's picture and the web page's are one geometry.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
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

/// A coordinate (cm) as both printers write it: three decimals, never "-0.000", so the
/// sheet's picture and the page's have the same numbers.
inline std::string coordinate_text(double v) {
    if (std::fabs(v) < 0.0005) v = 0;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    return buf;
}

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

/// How a line or face is drawn, named by its look; each printer says what the look is in
/// its language (TikZ options, SVG attributes). An arrow has its tip at the last point.
enum class Pen : std::uint8_t {
    plain,              ///< a thin black line (a tick)
    arrow,              ///< an axis, an angle's arc: "->"
    thin_arrow,         ///< "->, thin"
    thick_arrow,        ///< a given vector: "->, thick"
    bold_arrow,         ///< the answer, a turned frame's axis: "->, very thick"
    gray_arrow,         ///< a 3-D picture's coordinate axis: "->, gray"
    long_dashed_arrow,  ///< a rotation axis: "->, very thick, dash pattern=on 5pt off 2pt"
    dotted_arrow,       ///< a point's path about an axis: "->, densely dotted, thick"
    dashed,             ///< a construction line: "dashed"
    thin_dashed,        ///< a spoke from the axis to a point: "densely dashed, thin"
    dotted,             ///< a circle, a path: "densely dotted"
    face,               ///< a triangle: "thick, fill=black!12"
    shaded_face,        ///< its image: "thick, dashed, fill=black!30, fill opacity=0.6"
};

/// Where a text sits from its point, as TikZ says it ("below left": the text's top right
/// corner at the point).
enum class Side : std::uint8_t { right, above, left, below, below_left, below_right, above_left };

/// A line through the points in order; `closed` joins the last to the first. `tip` is text
/// set beside the last point (an axis's name, "Re").
struct Line {
    Line(Pen pen_, std::vector<P2> points_, bool closed_ = false, std::string tip_ = "", Side tip_side_ = Side::right)
        : pen(pen_), points(std::move(points_)), closed(closed_), tip(std::move(tip_)), tip_side(tip_side_) {}
    Pen pen;
    std::vector<P2> points;
    bool closed = false;
    std::string tip;  ///< plain text, empty for none
    Side tip_side = Side::right;
};
/// An Argand diagram's arrow from the origin 0 to `tip`.
struct Vector {
    Pen pen;
    P2 tip;
};
/// A circle about the origin.
struct Circle {
    Pen pen;
    double radius = 0;
};
/// An arc about the origin from angle `from` to angle `to` (radians, counter-clockwise
/// when to > from).
struct Arc {
    Pen pen;
    double radius = 0, from = 0, to = 0;
};
/// A drawn point: a filled dot, or a white one with a black rim.
struct Dot {
    P2 at;
    double radius_pt = 1.6;
    bool hollow = false;
};
/// A number fixed by the frame (a tick's, the origin's 0), set small beside its point.
struct FrameText {
    P2 at;
    Side side = Side::below;
    std::string text;  ///< plain: digits and a minus sign
};
using Shape = std::variant<Line, Vector, Circle, Arc, Dot, FrameText>;

/// A label placed by the Canvas: LaTeX maths, its point and where its box lies.
struct PlacedLabel {
    P2 at;          ///< where the box's anchor sits
    double anchor;  ///< the anchor's direction from the box's centre (degrees; TikZ's anchor=)
    Box box;        ///< the box it takes (cm)
    std::string math;
};

/// A finished picture: the shapes in drawing order, then the labels; the caption (prose
/// with \( … \) maths) goes under it.
struct Drawing {
    std::vector<Shape> shapes;
    std::vector<PlacedLabel> labels;
    std::string caption;
    PictureLayout layout;
    bool empty() const { return shapes.empty() && labels.empty(); }
};

}  // namespace hamilton
