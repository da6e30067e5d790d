// The direction a 3-D picture is seen from, chosen so that its faces are not seen edge-on.
#pragma once

#include "families/scene.h"
#include "generator/canvas.h"

#include <cmath>
#include <optional>
#include <vector>

namespace hamilton {

/// An orthographic view with z drawn up: the viewer in direction d = (cos e cos φ, cos e sin φ,
/// sin e), azimuth φ from the x-axis towards y and elevation e above the xy-plane (degrees).
class View {
public:
    View(double azimuth, double elevation);
    /// The usual view: x towards the viewer and down-left, y to the right, z up.
    static View standard() { return {30, 20}; }
    /// The view, among a few hundred all round, that shows the faces (by their normals)
    /// with the largest smallest share of their true area, and each circle about one of
    /// `circles` (a rotation's path about its axis) open, its axis not seen end-on either;
    /// among views within 0.02 of the best, the one nearest the usual. Every view kept draws
    /// the coordinate axes apart and each of `lines` (the rotation axes) clear of them, so
    /// none is drawn on top of another.
    static View choose(const std::vector<V3>& normals, const std::vector<V3>& lines = {},
                       const std::vector<V3>& circles = {});

    /// What one picture asks of its view: the normals of its faces, its rotation axes and
    /// the axes of its circles, as for choose.
    struct Needs {
        std::vector<V3> normals, lines, circles;
    };
    /// One view for all the pictures of a sheet, so that its 3-D diagrams are seen from one
    /// place: among the views that draw each picture within kSharedSlack of its own best
    /// (serves), the one that serves the most of them (the nearest the usual on a tie);
    /// nullopt when none serves two.
    static std::optional<View> shared_by(const std::vector<Needs>& pictures);
    /// Whether this view draws the picture apart (as choose requires) and shows it within
    /// kSharedSlack of the best view's share.
    bool serves(const Needs& picture) const;
    static constexpr double kSharedSlack = 0.3;

    /// Where p is drawn: (right, up) on the picture plane, in the data's units.
    P2 at(V3 p) const { return {dot3(right_, p), dot3(up_, p)}; }
    /// The share of a face's true area that the view shows: |d·N| for the face's normal N.
    double area_fraction(V3 normal) const;
    double azimuth() const { return azimuth_; }
    double elevation() const { return elevation_; }

private:
    /// The smallest share of a face's area seen, each circle counted as open (choose).
    double shows(const Needs& picture) const;
    /// Every view choose looks at, and those of them that keep the picture's lines apart.
    static std::vector<View> all_round();
    static std::vector<View> kept_for(const Needs& picture);
    double azimuth_, elevation_;
    V3 towards_viewer_, right_, up_;
    /// True if each coordinate axis and each of the lines is drawn long enough and at an
    /// angle from the others on the page.
    bool keeps_apart(const std::vector<V3>& lines) const;
};

}  // namespace hamilton
