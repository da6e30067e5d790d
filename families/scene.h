// A figure's geometry as data: what a solution's diagram shows, in the data's own units, for
// the problem sheet and for the solutions. The family's solve computes it from the exact
// values (families/figure_scene.cpp); the drawing room only lays it out and prints it.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace hamilton {

/// A point or direction in space (the data's units); an Argand diagram's points have z = 0.
struct V3 {
    double x = 0, y = 0, z = 0;
};
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot3(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross3(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double len3(V3 a) { return std::sqrt(dot3(a, a)); }

/// Rodrigues' rotation of p by t about the unit axis n, in doubles: for drawing only.
inline V3 turn(V3 p, V3 n, double t) {
    return std::cos(t) * p + std::sin(t) * cross3(n, p) + (1 - std::cos(t)) * dot3(n, p) * n;
}

/// A unit quaternion as doubles (w, u), for drawing frames.
struct Turn {
    double w = 1;
    V3 u;
};

/// p turned by the unit quaternion q: p + 2w (u × p) + 2 u × (u × p).
inline V3 turn_by(const Turn& q, V3 p) {
    const V3 t = cross3(q.u, p);
    return p + (2 * q.w) * t + 2.0 * cross3(q.u, t);
}

/// The largest coordinate of the points a picture holds, at least 1: what it is scaled to.
inline double extent(const std::vector<V3>& fit) {
    double M = 1;
    for (const V3& p : fit) M = std::max({M, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    return M;
}

/// How a mark is stroked; the drawing room gives each its pen.
enum class Stroke : std::uint8_t {
    given,        ///< a vector of the question: a thick arrow
    thin,         ///< a vector drawn for reference: a thin arrow
    answer,       ///< the answer, a turned frame's axis: a very thick arrow
    dashed,       ///< a construction line
    dotted,       ///< a circle, a path
    arc,          ///< an angle's arc: an arrow
    face,         ///< a triangle
    shaded_face,  ///< its image
};

/// One thing drawn.
struct Mark {
    enum class Kind : std::uint8_t {
        arrow,         ///< from 0 to at[0], labelled beyond its tip (Argand)
        segment,       ///< from at[0] to at[1]
        polygon,       ///< closed, through at[…]
        circle,        ///< about 0, of radius `to` (Argand)
        arc,           ///< about 0 from angle `from` to `to` (radians), of radius min(cap, share·|at[0]|·unit) cm
        length_label,  ///< `label` sliding along the segment 0 → at[0], beside it (Argand)
        axis,          ///< a rotation axis through 0 along the unit at[0], named at its tip (3-D)
        path,          ///< the circle of at[0] about the unit axis at[1] through `to`; `flag`: spokes (3-D)
        point,         ///< a dot at at[0], labelled; `flag`: filled (3-D)
        tip_path,      ///< the path of a coordinate axis's tip turned from `turns` front to back, the axis whose path is longest on the page; then each of `turns` from index 2 on, that axis turned, labelled by `labels` (3-D)
    };
    Kind kind = Kind::segment;
    Stroke stroke = Stroke::given;
    std::vector<V3> at;
    std::string label;
    double from = 0, to = 0;
    double share = 1, cap = 0;  ///< an arc's radius rule; cap 0: none
    bool flag = false;
    std::vector<Turn> turns;           ///< tip_path: first, last, then the frames shown
    std::vector<std::string> labels;   ///< tip_path: the frames' labels
};

/// One picture: the plane it is drawn in, what it is scaled to hold, the hints for where a
/// 3-D picture is seen from, its marks in drawing order, and its caption (LaTeX).
struct Scene {
    enum class Kind : std::uint8_t { none, argand, space };
    Kind kind = Kind::none;
    std::vector<V3> fit;
    bool standard_view = false;   ///< space: the usual view, else chosen from the three below
    std::vector<V3> faces;        ///< space: normals of faces to see with a fair share of their area
    std::vector<V3> lines;        ///< space: rotation axes not to see end-on
    std::vector<V3> circles;      ///< space: axes whose paths are to be seen open
    std::vector<Mark> marks;
    std::string caption;

    bool empty() const { return kind == Kind::none; }
};

/// The picture of a solution on the problem sheet (the question's data only) and in the
/// solutions (the answer too).
struct SolutionFigure {
    Scene problem;
    Scene solution;
};

}  // namespace hamilton
