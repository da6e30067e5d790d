// Diagram layout: drawn exercises of every family with a figure, checked for labels that
// collide, axes too short for what they carry, and triangles seen edge-on.
#include "algebra/exact_zero.h"
#include "families/family.h"
#include "families/random.h"
#include "families/steps.h"
#include "generator/canvas.h"
#include "generator/diagram.h"

#include "tests/test_support.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

using namespace hamilton;

namespace {

constexpr int kDraws = 30;

std::string describe(const Params& p) {
    std::string out;
    for (const auto& [k, v] : p) out += k + "=" + v + " ";
    return out;
}

std::string describe(const Box& b) {
    std::ostringstream os;
    os << "[" << b.x0 << ", " << b.x1 << "] x [" << b.y0 << ", " << b.y1 << "]";
    return os.str();
}

/// The area of a polygon drawn on the page (cm²), by the shoelace formula.
double drawn_area(const std::vector<P2>& ps) {
    double twice = 0;
    for (std::size_t k = 0; k < ps.size(); ++k) {
        const P2 a = ps[k], b = ps[(k + 1) % ps.size()];
        twice += a.x * b.y - a.y * b.x;
    }
    return std::fabs(twice) / 2;
}

/// Every box of the picture apart from every other, no box on a dot, and for an Argand
/// diagram every line, point and placed label inside its axes.
void check_layout(const PictureLayout& l) {
    std::vector<Box> all = l.labels;
    all.insert(all.end(), l.frame_labels.begin(), l.frame_labels.end());
    for (std::size_t i = 0; i < all.size(); ++i) {
        for (std::size_t j = i + 1; j < all.size(); ++j)
            CHECK_MESSAGE(all[i].overlap(all[j]) == 0, "labels overlap: " << describe(all[i]) << " and " << describe(all[j]));
        for (const P2& d : l.dots)
            CHECK_MESSAGE(!all[i].near(d, Canvas::kDotRadius), "label " << describe(all[i]) << " covers the point (" << d.x << ", " << d.y << ")");
    }
    if (!l.frame) return;
    REQUIRE(l.ink);
    CHECK_MESSAGE(l.frame->holds(*l.ink), "axes " << describe(*l.frame) << " too short for the drawing " << describe(*l.ink));
    for (const Box& b : l.labels)
        CHECK_MESSAGE(l.frame->holds(b), "axes " << describe(*l.frame) << " too short for the label " << describe(b));
}

}  // namespace

TEST_CASE("diagram: no label overlaps another or covers a point, and the axes hold everything, in drawn exercises of every family") {
    const unsigned long seed = hamilton::test::test_seed();
    int pictures = 0, solution_pictures = 0, families = 0;
    for (const Family* f : all_families()) {
        if (!has_diagram(*f)) continue;
        ++families;
        for (int n = 0; n < kDraws; ++n) {
            Rng rng(derive_seed(seed, n, f->name()));
            const Params p = f->draw(rng);
            const Solution s = f->solve(p);
            for (const DiagramMode mode : {DiagramMode::problem, DiagramMode::solution}) {
                CAPTURE(f->name());
                CAPTURE(describe(p));
                CAPTURE(mode == DiagramMode::solution ? "solution" : "problem");
                const PictureLayout l = diagram_layout(s, mode);
                // a problem sheet may have no picture without the answer; a solution always has one
                if (mode == DiagramMode::solution) {
                    CHECK_MESSAGE(!(l.labels.empty() && l.dots.empty()), "a solution without its picture");
                    ++solution_pictures;
                }
                if (l.labels.empty() && l.dots.empty()) continue;
                ++pictures;
                check_layout(l);
            }
        }
    }
    MESSAGE(pictures << " pictures of " << families << " families checked");
    CHECK(families >= 21);  // every family with a diagram
    CHECK(solution_pictures == families * kDraws);
}

TEST_CASE("diagram: the notes' awkward cases keep their labels apart (regressions: theta past a short Im axis, 90 degrees on a tick)") {
    const std::vector<std::pair<std::string, Params>> cases = {
        {"complex.polar", {{"z", "-3"}}},                                  // the θ arc over a short Im axis
        {"complex.polar", {{"z", "1-2i"}}},                                // θ near 2π, beyond the negative axes
        {"complex.polar", {{"z", "-4i"}, {"argument", "(-pi,pi]"}}},       // a clockwise arc
        {"complex.rotate", {{"z", "3+i"}, {"angle", "90deg"}}},            // "90°" by its small arc
        {"complex.rotate", {{"z", "2-i"}, {"angle", "270deg"}}},           // a path larger than the Re axis
        {"complex.reciprocal", {{"z", "4+3i"}}},                           // the unit circle beyond z's box
    };
    for (const auto& [family, params] : cases) {
        CAPTURE(family);
        CAPTURE(describe(params));
        check_layout(diagram_layout(find_family(family)->solve(params), DiagramMode::solution));
    }
}

TEST_CASE("diagram: a drawn triangle and its image are each seen with at least 0.4 of their true area (regression: a line and a sliver)") {
    const unsigned long seed = hamilton::test::test_seed();
    const Family* f = find_family("rotation.triangle");
    REQUIRE(f);
    double worst = 1;
    for (int n = 0; n < 100; ++n) {
        Rng rng(derive_seed(seed, n, f->name()));
        const Params p = f->draw(rng);
        CAPTURE(describe(p));
        const Solution s = f->solve(p);
        const PictureLayout l = diagram_layout(s, DiagramMode::solution);
        REQUIRE(l.faces.size() == 2);
        const double area = approx(s.answer("area").components[0]);
        for (const auto& face : l.faces) {
            const double seen = drawn_area(face) / (l.unit * l.unit) / area;
            worst = std::min(worst, seen);
            CHECK(seen >= 0.4);
            CHECK(seen <= 1 + 1e-9);  // an orthographic view never enlarges a face
        }
    }
    MESSAGE("the smallest share of a triangle's area seen: " << worst);
}

TEST_CASE("diagram: an exercise asked in steps keeps its pictures, the image where the plain exercise has it (regression: the steps' parts hid it)") {
    for (const char* name : {"rotation.point", "rotation.triangle"}) {
        CAPTURE(name);
        const Family* f = find_family(name);
        REQUIRE(f != nullptr);
        Rng rng(derive_seed(7, 1, name));
        const Params p = f->draw(rng);
        const Solution plain = f->solve(p);
        const Solution steps = solve_in_steps(*f, p);
        REQUIRE(steps.in_steps);
        for (const DiagramMode mode : {DiagramMode::problem, DiagramMode::solution}) {
            const std::string svg = diagram_svg(steps, mode);
            CHECK(svg.find("<svg") != std::string::npos);
            CHECK(svg == diagram_svg(plain, mode));
        }
        // the image is drawn in the solution only
        CHECK(diagram_svg(steps, DiagramMode::solution) != diagram_svg(steps, DiagramMode::problem));
    }
}

TEST_CASE("diagram: a problem sheet's frame shows the frame alone, never the axis or angle worked out from it (issue 24: Ex 33 drew n and 120 degrees, the parts it asks)") {
    for (const char* name : {"rotation.axis_angle", "rotation.from_matrix"}) {
        CAPTURE(name);
        const Family* f = find_family(name);
        REQUIRE(f != nullptr);
        for (int n = 0; n < 20; ++n) {
            Rng rng(derive_seed(3, n, name));
            const Solution s = f->solve(f->draw(rng));
            const auto has = [](const Scene& sc, Mark::Kind k) {
                return std::any_of(sc.marks.begin(), sc.marks.end(), [k](const Mark& m) { return m.kind == k; });
            };
            REQUIRE(s.figure.problem.kind == Scene::Kind::space);
            CHECK_FALSE(has(s.figure.problem, Mark::Kind::axis));
            CHECK_FALSE(has(s.figure.problem, Mark::Kind::path));
            // the solutions show them, unless the rotation is the identity
            if (has(s.figure.solution, Mark::Kind::axis)) CHECK(has(s.figure.solution, Mark::Kind::path));
            const std::string svg = diagram_svg(s, DiagramMode::problem);
            CHECK(svg.find("n̂") == std::string::npos);
            CHECK(svg.find("°") == std::string::npos);
        }
    }
}

TEST_CASE("diagram: an Euler or gimbal frame names its turn α, never θ, which is the pitch (issue 24); axis_angle's is its own θ") {
    const auto path_labels = [](const Solution& s) {
        std::vector<std::string> out;
        for (const Mark& m : s.figure.solution.marks)
            if (m.kind == Mark::Kind::path) out.push_back(m.label);
        return out;
    };
    // yaw 30°, pitch 20°, roll 10°: the one turn is no whole number of degrees
    const Solution euler = find_family("rotation.euler")->solve({{"yaw", "30deg"}, {"pitch", "20deg"}, {"roll", "10deg"}});
    CHECK(path_labels(euler) == std::vector<std::string>{"\\alpha"});
    CHECK(euler.figure.solution.caption.find("turned through \\(\\alpha\\) about") != std::string::npos);
    const Solution gimbal = find_family("rotation.gimbal")->solve({{"yaw", "50deg"}, {"roll", "20deg"}});
    for (const std::string& l : path_labels(gimbal)) CHECK(l != "\\theta");
    // the quaternion of a 120° turn is labelled in degrees; an off-table one by the θ asked
    const Solution whole = find_family("rotation.axis_angle")->solve({{"q", "1/2+1/2i+1/2j+1/2k"}});
    CHECK(path_labels(whole) == std::vector<std::string>{"120^\\circ"});
    const Solution off = find_family("rotation.axis_angle")->solve({{"q", "3/5+4/5i"}});
    CHECK(path_labels(off) == std::vector<std::string>{"\\theta"});
}

TEST_CASE("diagram: the 3-D pictures of one file are seen from one place where it serves them (issue 24: the viewpoint changed between diagrams)") {
    // the notes' rotations: about x, (1,1,1), z, z, (0,1,1), the frame of a half-turn quaternion
    const std::vector<std::pair<std::string, Params>> exercises = {
        {"rotation.quaternion", {{"axis", "(-1,0,0)"}, {"angle", "300deg"}}},
        {"rotation.point", {{"point", "(1,2,3)"}, {"axis", "(1,1,1)"}, {"angle", "120deg"}}},
        {"rotation.point", {{"point", "(1,0,0)"}, {"axis", "(0,0,1)"}, {"angle", "90deg"}}},
        {"rotation.triangle", {{"a", "(1,0,0)"}, {"b", "(0,1,0)"}, {"c", "(0,0,1)"}, {"axis", "(0,0,1)"}, {"angle", "60deg"}}},
        {"rotation.matrix", {{"axis", "(0,0,-1)"}, {"angle", "30deg"}}},
        {"rotation.axis_angle", {{"q", "1/2+1/2i+1/2j+1/2k"}}},
    };
    std::vector<Solution> solved;
    for (const auto& [family, params] : exercises) solved.push_back(find_family(family)->solve(params));
    std::vector<const Solution*> all;
    for (const Solution& s : solved) all.push_back(&s);
    const std::optional<View> shared = sheet_view_of(all, DiagramMode::solution);
    REQUIRE(shared);
    const auto first_axis = [](const std::string& tikz) {
        const std::size_t at = tikz.find("\\draw[->, gray]");
        return at == std::string::npos ? std::string() : tikz.substr(at, tikz.find('\n', at) - at);
    };
    std::set<std::string> served_axes;
    std::size_t served = 0;
    for (const Solution& s : solved) {
        const Scene& sc = s.figure.solution;
        if (!shared->serves({sc.faces, sc.lines, sc.circles})) continue;
        ++served;
        // a shared view never shows a face worse than 0.4 of its area where the picture's own does
        const View own = View::choose(sc.faces, sc.lines, sc.circles);
        for (const V3& n : sc.faces) CHECK(shared->area_fraction(n) >= std::min(0.4, own.area_fraction(n)) - 1e-9);
        // and it is the view the picture is drawn from: its x axis the same on the page
        served_axes.insert(first_axis(diagram_latex(s, DiagramMode::solution, shared)));
    }
    CHECK(served >= 5);
    CHECK(served_axes.size() == 1);
    CHECK(!sheet_view_of({all[0]}, DiagramMode::solution));  // one picture has nothing to share
}
