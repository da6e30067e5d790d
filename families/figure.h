// What an exercise's diagram shows, declared by its family; the generator draws it (TikZ).
#pragma once

#include "algebra/quaternion.h"

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace hamilton {

class ParamSet;

/// A frame to draw: the coordinate axes turned by q, with a label ("t = 1/2"; may be empty).
struct Orientation {
    Quaternion q;
    std::string label;
    bool given = false;  ///< part of the exercise's data, so drawn on the problem sheet too
};

/// A diagram as data: which picture, and what it labels. Families declare one in their own
/// file; generator/diagram.cpp draws every kind the same way for every family that uses it,
/// so a new family with an existing kind of picture touches no drawing code.
struct Figure {
    enum class Kind : std::uint8_t {
        none,
        argand_binary,  ///< z and w as arrows, the answer as a thick arrow (params z, w)
        argand_unary,   ///< z, and the answer (param z)
        argand_length,  ///< z with its modulus, and for polar forms the argument θ (param z)
        argand_turn,    ///< z turned about 0 through the angle (params z, angle)
        argand_power,   ///< z, z², …, zⁿ spiralling out (or in), the answer zⁿ thick (params z, n)
        space_points,   ///< points (or a triangle) turned about an axis (params `points`, axis, angle)
        space_axes,     ///< one or more rotations shown by their axes and angles (params `rotations`)
        argand_roots,   ///< the n-th roots of z as a regular polygon on their circle (params z, n; answers k0 …)
        space_frames,   ///< the coordinate frame turned by each of `orientations`, with its axis and angle
    };
    Kind kind = Kind::none;
    std::string result;          ///< the answer's label: "z + w", "\\bar z", "|z|", "r", "z'"
    bool parallelogram = false;  ///< argand_binary: dashed z → result and w → result (a sum)
    bool difference = false;     ///< argand_binary: dashed w → z (a difference)
    bool unit_circle = false;    ///< argand_unary: the dotted circle |z| = 1
    bool mirror = false;         ///< argand_unary: dashed z → result (a reflection)
    bool argument = false;       ///< argand_length: the arc of θ, the answer's second component
    std::vector<std::string> points;  ///< space_points: the point parameters, in order
    std::vector<std::string> labels;  ///< space_points: their labels (P; A, B, C)
    std::string axis = "axis", angle = "angle";  ///< space_points: the parameters of the turn
    std::vector<std::pair<std::string, std::string>> rotations;  ///< space_axes: (axis, angle) parameter names
    /// space_frames: the rotations to draw, computed from the exercise's parameters (one frame:
    /// drawn with its axis and angle; several: the path of the turned x-axis from the first to the last)
    std::function<std::vector<Orientation>(const ParamSet&)> orientations;

    static Figure binary(std::string result) { return make(Kind::argand_binary, std::move(result)); }
    static Figure unary(std::string result) { return make(Kind::argand_unary, std::move(result)); }
    static Figure length(std::string result) { return make(Kind::argand_length, std::move(result)); }
    static Figure turn(std::string result) { return make(Kind::argand_turn, std::move(result)); }
    static Figure powers() { return make(Kind::argand_power, ""); }
    static Figure turned_points(std::vector<std::string> params, std::vector<std::string> names,
                                std::string axis = "axis", std::string angle = "angle") {
        Figure f = make(Kind::space_points, "");
        f.points = std::move(params);
        f.labels = std::move(names);
        f.axis = std::move(axis);
        f.angle = std::move(angle);
        return f;
    }
    static Figure roots() { return make(Kind::argand_roots, ""); }
    /// `angle`: the letter of the turn's angle where it is no whole number of degrees (the
    /// exercise's own θ for rotation.axis_angle; α elsewhere, where θ is Euler's pitch).
    static Figure frames(std::function<std::vector<Orientation>(const ParamSet&)> of, std::string angle = "\\alpha") {
        Figure f = make(Kind::space_frames, std::move(angle));
        f.orientations = std::move(of);
        return f;
    }
    static Figure rotation_axes(std::vector<std::pair<std::string, std::string>> axes_and_angles) {
        Figure f = make(Kind::space_axes, "");
        f.rotations = std::move(axes_and_angles);
        return f;
    }

    // the flags above, set in a declaration: Figure::binary("z + w").with(&Figure::parallelogram)
    Figure with(bool Figure::*flag) const {
        Figure f = *this;
        f.*flag = true;
        return f;
    }

private:
    static Figure make(Kind k, std::string result) {
        Figure f;
        f.kind = k;
        f.result = std::move(result);
        return f;
    }
};

}  // namespace hamilton
