// Choosing a 3-D picture's view: the smallest share of a face's area seen, maximised.
#include "generator/view.h"

#include <algorithm>
#include <cmath>

namespace hamilton {

namespace {

constexpr double kPi = 3.14159265358979323846;
/// A drawn axis shorter than this share of its length looks seen end-on.
constexpr double kMinDrawnLength = 0.3;
/// Two coordinate axes closer than this on the page (degrees) read as one.
constexpr double kMinAxesApart = 20;
/// A rotation axis closer than this to a coordinate axis is drawn on top of it.
constexpr double kMinLineApart = 8;
/// The least share of a face's area a shared view shows where the picture's own best does.
constexpr double kMinSharedShare = 0.4;

/// The angle between two drawn directions as lines (0..90°).
double line_angle(P2 a, P2 b) {
    const double c = std::fabs(a.x * b.x + a.y * b.y) / (norm(a) * norm(b));
    return std::acos(std::min(1.0, c)) * 180 / kPi;
}

}  // namespace

View::View(double azimuth, double elevation) : azimuth_(azimuth), elevation_(elevation) {
    const double p = azimuth * kPi / 180, e = elevation * kPi / 180;
    towards_viewer_ = {std::cos(e) * std::cos(p), std::cos(e) * std::sin(p), std::sin(e)};
    right_ = {-std::sin(p), std::cos(p), 0};
    up_ = cross3(towards_viewer_, right_);
}

double View::area_fraction(V3 normal) const {
    const double l = len3(normal);
    return l > 0 ? std::fabs(dot3(towards_viewer_, normal)) / l : 0;
}

bool View::keeps_apart(const std::vector<V3>& lines) const {
    const P2 axes[3] = {at({1, 0, 0}), at({0, 1, 0}), at({0, 0, 1})};
    for (int i = 0; i < 3; ++i) {
        if (norm(axes[i]) < kMinDrawnLength) return false;
        for (int j = i + 1; j < 3; ++j)
            if (line_angle(axes[i], axes[j]) < kMinAxesApart) return false;
    }
    for (const V3& l : lines) {
        const double n = len3(l);
        if (n <= 0) continue;
        const V3 u = (1 / n) * l;
        const P2 d = at(u);
        if (norm(d) < kMinDrawnLength) return false;
        // a rotation axis along a coordinate axis is rightly drawn on it
        const double along[3] = {std::fabs(u.x), std::fabs(u.y), std::fabs(u.z)};
        for (int i = 0; i < 3; ++i)
            if (along[i] < 0.999 && line_angle(d, axes[i]) < kMinLineApart) return false;
    }
    return true;
}

std::vector<View> View::all_round() {
    // every azimuth, from the front or from behind, and elevations up to a near top view:
    // faces whose normals point down and back are seen well only from behind
    std::vector<View> out;
    for (double e : {5.0, 15.0, 25.0, 35.0, 45.0, 55.0, 65.0, 72.0})
        for (double a = -170; a <= 180; a += 10) out.emplace_back(a, e);
    return out;
}

std::vector<View> View::kept_for(const Needs& picture) {
    std::vector<View> kept;
    for (const View& v : all_round())
        if (v.keeps_apart(picture.lines)) kept.push_back(v);
    return kept;
}

double View::shows(const Needs& picture) const {
    double m = 1;
    for (const V3& n : picture.normals) m = std::min(m, area_fraction(n));
    // a circle is seen best at 45° to its axis: open, and the axis still long
    for (const V3& n : picture.circles) {
        const double open = area_fraction(n);
        m = std::min(m, std::min(open, std::sqrt(std::max(0.0, 1 - open * open))) * std::sqrt(2.0));
    }
    return m;
}

namespace {

/// A share of the best view's that a shared view may show: within the slack, and never
/// under 0.4 of a face's area where the best shows that much (a triangle seen as a sliver).
bool near_best(double shows, double best) {
    return shows >= std::max(best - View::kSharedSlack, std::min(best, kMinSharedShare));
}

double from_usual(const View& v) {
    const View usual = View::standard();
    return std::hypot(v.azimuth() - usual.azimuth(), v.elevation() - usual.elevation());
}

}  // namespace

View View::choose(const std::vector<V3>& normals, const std::vector<V3>& lines, const std::vector<V3>& circles) {
    const Needs picture{normals, lines, circles};
    const std::vector<View> kept = kept_for(picture);
    if (kept.empty()) return standard();
    double best = 0;
    for (const View& v : kept) best = std::max(best, v.shows(picture));
    const View* pick = nullptr;
    for (const View& v : kept)
        if (v.shows(picture) >= best - 0.02 && (!pick || from_usual(v) < from_usual(*pick))) pick = &v;
    return *pick;
}

bool View::serves(const Needs& picture) const {
    if (!keeps_apart(picture.lines)) return false;
    double best = 0;
    for (const View& v : kept_for(picture)) best = std::max(best, v.shows(picture));
    return near_best(shows(picture), best);
}

std::optional<View> View::shared_by(const std::vector<Needs>& pictures) {
    if (pictures.size() < 2) return std::nullopt;
    std::vector<double> best(pictures.size(), 0);
    for (std::size_t k = 0; k < pictures.size(); ++k)
        for (const View& v : kept_for(pictures[k])) best[k] = std::max(best[k], v.shows(pictures[k]));
    std::optional<View> pick;
    std::size_t most = 1;
    for (const View& v : all_round()) {
        std::size_t served = 0;
        for (std::size_t k = 0; k < pictures.size(); ++k)
            served += v.keeps_apart(pictures[k].lines) && near_best(v.shows(pictures[k]), best[k]);
        if (served > most || (served == most && pick && served > 1 && from_usual(v) < from_usual(*pick))) {
            most = served;
            pick = v;
        }
    }
    return pick;
}

}  // namespace hamilton
