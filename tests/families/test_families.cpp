// Every family: the notes' worked examples with their intermediate results, and random
// draws checked by an independent route.
#include "algebra/angle.h"
#include "algebra/reader.h"
#include "algebra/rotation.h"
#include "families/family.h"
#include "generator/printers.h"
#include "families/random.h"

#include "tests/test_support.h"

#include <nlohmann/json.hpp>

#include <set>

using namespace hamilton;
using namespace GiNaC;
using hamilton::test::ex_of;
using hamilton::test::same;

namespace {

Solution solve(const std::string& family, const Params& params) {
    const Family* f = find_family(family);
    REQUIRE(f != nullptr);
    return f->solve(params);
}

bool same_value(const Value& a, const Value& b) {
    if (a.kind != b.kind || a.components.size() != b.components.size()) return false;
    for (std::size_t i = 0; i < a.components.size(); ++i)
        if (!same(a.components[i], b.components[i])) return false;
    return true;
}

Value quat(const std::string& w, const std::string& x, const std::string& y, const std::string& z) {
    return {Kind::quaternion, {ex_of(w), ex_of(x), ex_of(y), ex_of(z)}};
}
Value pt(const std::string& x, const std::string& y, const std::string& z) {
    return Value::point(ex_of(x), ex_of(y), ex_of(z));
}

/// True if some step produced exactly this value.
bool has_step_result(const Solution& s, const Value& v) {
    for (const Step& st : s.steps)
        if (st.result && same_value(*st.result, v)) return true;
    return false;
}


}  // namespace

TEST_CASE("families: every family of the contract is registered, once") {
    const std::vector<std::string> names = {
        "complex.add", "complex.sub", "complex.mul", "complex.div", "complex.reciprocal", "complex.conjugate",
        "complex.modulus", "complex.polar", "complex.rotate", "quaternion.add", "quaternion.sub",
        "quaternion.product", "quaternion.combine", "quaternion.conjugate", "quaternion.inverse",
        "quaternion.modulus", "quaternion.sandwich", "rotation.quaternion", "rotation.point",
        "rotation.triangle", "rotation.compose", "rotation.matrix"};
    // the first edition's table; a family added later registers itself and needs no line here
    for (const std::string& n : names) CHECK_MESSAGE(find_family(n) != nullptr, n);
    std::set<std::string> seen;
    for (const Family* f : all_families()) CHECK_MESSAGE(seen.insert(std::string(f->name())).second, f->name());
    CHECK(all_families().size() >= names.size());
    CHECK(find_family("quaternion.division") == nullptr);
}

TEST_CASE("families: the notes' quaternion product expands term by term to 2 + 13i + 8j + 13k") {
    const Solution s = solve("quaternion.product", {{"p", "2+3i+k"}, {"q", "4+2i+3j"}});
    CHECK(same_value(s.answer(), quat("2", "13", "8", "13")));
    CHECK(show(s.answer()).text == "2 + 13i + 8j + 13k");
    // the expansion line the notes write: (8 + 4i + 6j) + (12i + 6i^2 + 9ij) + (4k + 2ki + 3kj)
    REQUIRE(s.steps.size() == 2);
    CHECK(s.steps[0].lines.back().rhs.text == "(8 + 4i + 6j) + (12i + 6i^2 + 9ij) + (4k + 2ki + 3kj)");
}

TEST_CASE("families: sums and combinations from the notes") {
    CHECK(same_value(solve("quaternion.add", {{"p", "2+i+3j"}, {"q", "-1+4i-2j+k"}}).answer(), quat("1", "5", "1", "1")));
    CHECK(same_value(solve("quaternion.combine", {{"a", "2"}, {"p", "2+i+3j"}, {"b", "-4"}, {"q", "-1+4i-2j+k"}}).answer(),
                     quat("8", "-14", "14", "-4")));
    CHECK(same_value(solve("quaternion.product", {{"p", "1-2i+j+3k"}, {"q", "2i-j+4k"}}).answer(), quat("-7", "9", "13", "4")));
}

TEST_CASE("families: the inverse of 2 - 3i + j + 4k is (2 + 3i - j - 4k)/30, and q q^-1 = 1 is shown") {
    const Solution s = solve("quaternion.inverse", {{"q", "2-3i+j+4k"}});
    CHECK(same_value(s.answer(), quat("1/15", "1/10", "-1/30", "-2/15")));
    CHECK(has_step_result(s, Value::scalar(30)));
    CHECK(has_step_result(s, quat("2", "3", "-1", "-4")));
    CHECK(has_step_result(s, quat("1", "0", "0", "0")));
    const auto mistakes = find_family("quaternion.inverse")->misconceptions({{"q", "2-3i+j+4k"}}, "");
    bool conj = false;
    for (const auto& m : mistakes) conj = conj || (m.code == Feedback::conjugate_not_inverse && same_value(m.value, quat("2", "3", "-1", "-4")));
    CHECK(conj);
}

TEST_CASE("families: the sandwich q1 q2 conj(q1) of the notes' exercise") {
    const Solution s = solve("quaternion.sandwich", {{"p", "1+i-4j+6k"}, {"q", "2+4i-0j+3k"}});
    CHECK(has_step_result(s, quat("-20", "-6", "13", "31")));
    CHECK(same_value(s.answer(), quat("108", "-188", "-134", "140")));
}

TEST_CASE("families: rotating (1,2,3) by 120deg about (1,1,1) passes through q r = -3 + i + 2k") {
    const Solution s = solve("rotation.point", {{"point", "(1,2,3)"}, {"axis", "(1,1,1)"}, {"angle", "120deg"}});
    CHECK(same_value(s.answer(), pt("3", "1", "2")));
    CHECK(has_step_result(s, quat("1/2", "1/2", "1/2", "1/2")));
    CHECK(has_step_result(s, quat("-3", "1", "0", "2")));
    CHECK(has_step_result(s, pt("sqrt(3)/3", "sqrt(3)/3", "sqrt(3)/3")));
    const auto j = render_json(s);
    CHECK(j["answer"]["components"] == nlohmann::json::array({"3", "1", "2"}));
    CHECK(j["answer"]["text"] == "(3, 1, 2)");
}

TEST_CASE("families: rotating (1,2,3) by 90deg about z passes through q r = (-3 - i + 3j + 3k)/sqrt(2)") {
    const Solution s = solve("rotation.point", {{"point", "(1,2,3)"}, {"axis", "(0,0,1)"}, {"angle", "90deg"}});
    CHECK(same_value(s.answer(), pt("-2", "1", "3")));
    CHECK(has_step_result(s, quat("-3/sqrt(2)", "-1/sqrt(2)", "3/sqrt(2)", "3/sqrt(2)")));
}

TEST_CASE("families: the notes' triangle exercise, A'B'C' and the area 3 sqrt(2)") {
    const Solution s = solve("rotation.triangle",
                             {{"a", "(1,-1,0)"}, {"b", "(2,1,-1)"}, {"c", "(-1,1,2)"}, {"axis", "(0,0,1)"}, {"angle", "60deg"}});
    CHECK(same_value(s.answer("A"), pt("(1+sqrt(3))/2", "(sqrt(3)-1)/2", "0")));
    CHECK(same_value(s.answer("B"), pt("1-sqrt(3)/2", "sqrt(3)+1/2", "-1")));
    CHECK(same_value(s.answer("C"), pt("-(1+sqrt(3))/2", "(1-sqrt(3))/2", "2")));
    CHECK(same_value(s.answer("area"), Value::scalar(ex_of("3*sqrt(2)"))));
    CHECK(has_step_result(s, pt("6", "0", "6")) == false);  // the cross product is a step line, not a result
}

TEST_CASE("families: the notes' polar forms of 3+3i, 2+2sqrt(3)i and -sqrt(6)-sqrt(2)i") {
    CHECK(same_value(solve("complex.polar", {{"z", "3+3i"}}).answer(), Value::polar(ex_of("3*sqrt(2)"), Pi / 4)));
    CHECK(same_value(solve("complex.polar", {{"z", "2+2sqrt(3)i"}}).answer(), Value::polar(4, Pi / 3)));
    CHECK(same_value(solve("complex.polar", {{"z", "-sqrt(6)-sqrt(2)i"}}).answer(), Value::polar(ex_of("2*sqrt(2)"), 7 * Pi / 6)));
    CHECK(same_value(solve("complex.polar", {{"z", "-sqrt(6)-sqrt(2)i"}, {"argument", "(-pi,pi]"}}).answer(),
                     Value::polar(ex_of("2*sqrt(2)"), -5 * Pi / 6)));
    // 3 + 6i has theta = atan(2), written so in the key (CONTRACT.md)
    const auto j = render_json(solve("complex.polar", {{"z", "3+6i"}}));
    CHECK(j["answer"]["components"] == nlohmann::json::array({"3*sqrt(5)", "atan(2)"}));
}

TEST_CASE("families: the notes' rotation of 1 + i by pi/2 in the plane gives -1 + i; |1 + i| is sqrt(2), not 1") {
    CHECK(same_value(solve("complex.rotate", {{"z", "1+i"}, {"angle", "90deg"}}).answer(), Value::complex(-1, 1)));
    CHECK(same_value(solve("complex.modulus", {{"z", "1+i"}}).answer(), Value::scalar(ex_of("sqrt(2)"))));
}

TEST_CASE("families: complex arithmetic") {
    CHECK(same_value(solve("complex.mul", {{"z", "3+2i"}, {"w", "1-4i"}}).answer(), Value::complex(11, -10)));
    CHECK(same_value(solve("complex.div", {{"z", "1+i"}, {"w", "1-i"}}).answer(), Value::complex(0, 1)));
    CHECK(same_value(solve("complex.reciprocal", {{"z", "3-4i"}}).answer(), Value::complex(ex_of("3/25"), ex_of("4/25"))));
    CHECK(same_value(solve("complex.conjugate", {{"z", "3-4i"}}).answer(), Value::complex(3, 4)));
    CHECK(same_value(solve("complex.sub", {{"z", "3-4i"}, {"w", "i"}}).answer(), Value::complex(3, -5)));
}

TEST_CASE("families: rotation quaternion, composition and matrix") {
    CHECK(same_value(solve("rotation.quaternion", {{"axis", "(0,0,2)"}, {"angle", "60deg"}}).answer(),
                     quat("sqrt(3)/2", "0", "0", "1/2")));
    // 90° about z then 90° about x: q = q2 q1
    const Solution c = solve("rotation.compose", {{"axis1", "(0,0,1)"}, {"angle1", "90deg"}, {"axis2", "(1,0,0)"}, {"angle2", "90deg"}});
    CHECK(same_value(c.answer(), quat("1/2", "1/2", "-1/2", "1/2")));
    const Solution m = solve("rotation.matrix", {{"axis", "(0,0,1)"}, {"angle", "90deg"}});
    CHECK(same_value(m.answer(), Value::matrix({0, -1, 0, 1, 0, 0, 0, 0, 1})));
}

TEST_CASE("families: bad parameters are ParamErrors naming the parameter") {
    const Family& f = *find_family("rotation.point");
    CHECK_THROWS_AS(f.solve({{"point", "(1,2,3)"}, {"axis", "(0,0,0)"}, {"angle", "90deg"}}), ParamError);
    try {
        f.solve({{"point", "(1,2,3)"}, {"axis", "(1,1,1)"}, {"angle", "12o deg"}});
        FAIL("no error");
    } catch (const ParamError& e) {
        CHECK(e.param() == "angle");
    }
    CHECK_THROWS_AS(f.solve({{"point", "(1,2,3)"}, {"axis", "(1,1,1)"}}), ParamError);
    CHECK_THROWS_AS(f.solve({{"point", "(1,2,3)"}, {"axis", "(1,1,1)"}, {"angle", "1"}}), ParamError);
    CHECK_THROWS_AS(f.solve({{"point", "(1,2,3)"}, {"axis", "(1,1,1)"}, {"angle", "90deg"}, {"spin", "1"}}), ParamError);
    CHECK_THROWS_AS(find_family("quaternion.inverse")->solve({{"q", "0"}}), ParamError);
    CHECK_THROWS_AS(find_family("complex.div")->solve({{"z", "1"}, {"w", "0"}}), ParamError);
}

TEST_CASE("families: parameters are exact numbers; functions only of rational multiples of pi") {
    // a fuzzer find: tan 1 in an axis made solving take 9 s
    try {
        find_family("rotation.point")->solve({{"point", "(1,2,3)"}, {"axis", "(2,1,tan1)"}, {"angle", "75deg"}});
        FAIL("no error");
    } catch (const ParamError& e) {
        CHECK(e.param() == "axis");
    }
    CHECK_THROWS_AS(find_family("complex.mul")->solve({{"z", "e^2"}, {"w", "1+i"}}), ParamError);
    CHECK_THROWS_AS(find_family("quaternion.inverse")->solve({{"q", "1+atan(3)i"}}), ParamError);
    // e^(i pi/3) is 1/2 + (sqrt(3)/2) i exactly, and cos(pi/7) stays a function of a multiple of pi
    const Solution s = find_family("complex.polar")->solve({{"z", "2e^(i pi/3)"}});
    CHECK(same_value(s.answer(), Value::polar(2, GiNaC::Pi / 3)));
    CHECK_NOTHROW(find_family("complex.mul")->solve({{"z", "cos(pi/7)"}, {"w", "1+i"}}));
}

TEST_CASE("families: random draws are deterministic, solvable, and right by an independent route") {
    const unsigned long seed = hamilton::test::test_seed();
    for (const Family* f : all_families()) {
        for (int n = 0; n < 12; ++n) {
            Rng r1(derive_seed(seed, n, f->name())), r2(derive_seed(seed, n, f->name()));
            const Params p = f->draw(r1);
            CHECK(p == f->draw(r2));
            std::string shown;
            for (const auto& [k, v] : p) shown += k + "=" + v + " ";
            CAPTURE(f->name());
            CAPTURE(shown);
            const Solution s = f->solve(p);
            REQUIRE(s.answers.size() == f->parts_for(p).size());
            for (const auto& a : s.answers) {
                // the printed answer reads back to the same value
                const Reading back = read_answer(show(a.value).text);
                if (a.value.kind == back.value.kind) CHECK(same_value(back.value, a.value));
                // every misconception carries a mistake's code (never correct, missing, …), a
                // message, and a value of the part's kind
                static const std::vector<Feedback> codes = {
                    Feedback::order_reversed, Feedback::conjugate_not_inverse, Feedback::modulus_squared,
                    Feedback::full_angle, Feedback::wrong_direction, Feedback::axis_not_normalised,
                    Feedback::argument_quadrant, Feedback::argument_not_principal, Feedback::sign_error,
                    Feedback::incorrect, Feedback::long_arc, Feedback::angle_not_doubled, Feedback::euler_order,
                    Feedback::angle_not_multiplied, Feedback::missing_branch, Feedback::not_unit, Feedback::degrees_as_radians};
                for (const auto& m : f->misconceptions(p, a.part)) {
                    CHECK(std::find(codes.begin(), codes.end(), m.code) != codes.end());
                    CHECK_FALSE(m.message.empty());
                    CHECK(m.value.kind == a.value.kind);
                }
            }
            const std::string name(f->name());
            if (name == "quaternion.inverse") {
                const Quaternion q = Quaternion::of(read_answer(p[0].second).value.kind == Kind::quaternion
                                                       ? read_answer(p[0].second).value
                                                       : quat("0", "0", "0", "0"));
                if (!q.is_zero()) CHECK(q * Quaternion::of(s.answer()) == Quaternion(1, 0, 0, 0));
            } else if (name == "rotation.quaternion") {
                CHECK(same(Quaternion::of(s.answer()).squaredNorm(), 1));
            } else if (name == "complex.polar") {
                // r(cos θ + i sin θ) gives z back, exactly
                const ex r = s.answer().components[0], t = s.answer().components[1];
                const Reading z = read_answer(p[0].second);
                const ex x = z.value.components[0], y = z.value.kind == Kind::complex ? z.value.components[1] : ex(0);
                CHECK(same(r * exact_cos(t), x));
                CHECK(same(r * exact_sin(t), y));
            } else if (name == "rotation.matrix") {
                // R r = q r q^-1 for r = (1, 2, 3)
                const Solution pq = find_family("rotation.point")->solve({{"point", "(1,2,3)"}, p[0], p[1]});
                const auto& m = s.answer().components;
                for (int i = 0; i < 3; ++i)
                    CHECK(same(m[3 * i] + 2 * m[3 * i + 1] + 3 * m[3 * i + 2], pq.answer().components[i]));
            }
        }
    }
}

TEST_CASE("families: at 20 degrees the rotation shows the double-angle reduction, and it ends at the answer") {
    const Family* f = find_family("rotation.point");
    REQUIRE(f);
    const Solution s = f->solve({{"point", "(1,2,3)"}, {"axis", "(1,2,2)"}, {"angle", "20deg"}});
    const Step* reduction = nullptr;
    for (const Step& st : s.steps)
        if (st.title.text == "Simplify with the double-angle formulas") reduction = &st;
    REQUIRE(reduction);
    // x' = c² + (13/9)s² + (4/3)cs = 11/9 − (2/9)cos θ + (2/3)sin θ, by hand from n = (1,2,2)/3
    CHECK(reduction->lines[0].rhs.text == "c^2 + (13/9)s^2 + (4/3)c s");
    CHECK(reduction->lines[1].rhs.text == "11/9 - (2/9)cos(theta) + (2/3)sin(theta)");
    CHECK(reduction->lines.back().rhs.text == show(s.answer()).text);
    CHECK(show(s.answer()).text == "((11 + 6*sin(pi/9) - 2*cos(pi/9))/9, (22 - 4*cos(pi/9) - 3*sin(pi/9))/9, (22 + 5*cos(pi/9))/9)");
    // at a table angle there is nothing to reduce: the numbers multiply directly
    const Solution table = f->solve({{"point", "(1,2,3)"}, {"axis", "(1,1,1)"}, {"angle", "120deg"}});
    for (const Step& st : table.steps) CHECK(st.title.text != "Simplify with the double-angle formulas");
}

TEST_CASE("families: quaternion.normalise divides by |q|, and a drawn q/|q| has modulus 1 and points along q") {
    const Solution s = solve("quaternion.normalise", {{"q", "1+2i+2j+4k"}});
    CHECK(same_value(s.answer(), quat("1/5", "2/5", "2/5", "4/5")));  // |q| = √25 = 5, by hand
    REQUIRE(s.steps.size() == 4);
    REQUIRE(s.steps[1].result);
    CHECK(same_value(*s.steps[1].result, Value::scalar(5)));
    const Family* f = find_family("quaternion.normalise");
    REQUIRE(f);
    Rng rng(hamilton::test::test_seed());
    for (int n = 0; n < 30; ++n) {
        const Params p = f->draw(rng);
        const Value typed = read_answer(p[0].second).value;  // 3 + 4i reads as complex, 3i + 4j as a quaternion
        std::vector<ex> c = typed.components;
        c.resize(4, 0);
        const Quaternion q(c[0], c[1], c[2], c[3]);
        const Value u = f->solve(p).answer();
        const Quaternion unit(u.components[0], u.components[1], u.components[2], u.components[3]);
        CAPTURE(p[0].second);
        CHECK(same(unit.squaredNorm(), 1));
        // an independent route: q = |q| · unit, with |q| a whole number by the draw
        const ex len = q.norm();
        CHECK(is_a<numeric>(len));
        CHECK(unit.scaled(len) == q);
    }
}

TEST_CASE("families: complex.power by De Moivre agrees with multiplying z out, for the notes' examples and drawn ones") {
    // (1 + i)⁵ = (√2)⁵ cis(5π/4) = −4 − 4i; (1 + √3 i)³ = 8 cis π = −8; (3 + 4i)³ = −117 + 44i by hand
    CHECK(same_value(solve("complex.power", {{"z", "1+i"}, {"n", "5"}}).answer(), Value::complex(-4, -4)));
    CHECK(same_value(solve("complex.power", {{"z", "1+sqrt(3)i"}, {"n", "3"}}).answer(), Value::complex(-8, 0)));
    CHECK(same_value(solve("complex.power", {{"z", "3+4i"}, {"n", "3"}}).answer(), Value::complex(-117, 44)));
    CHECK_THROWS_AS(solve("complex.power", {{"z", "1+i"}, {"n", "1/2"}}), ParamError);
    const Family* f = find_family("complex.power");
    REQUIRE(f);
    Rng rng(hamilton::test::test_seed());
    for (int k = 0; k < 30; ++k) {
        const Params p = f->draw(rng);
        CAPTURE(p[0].second);
        CAPTURE(p[1].second);
        const Value z = read_answer(p[0].second).value;
        std::vector<ex> c = z.components;
        c.resize(2, 0);
        const long n = std::stol(p[1].second);
        // the second route: (x + yi)ⁿ multiplied out, no polar form at all
        ex re = 1, im = 0;
        for (long m = 0; m < n; ++m) {
            const ex r2 = re * c[0] - im * c[1], i2 = re * c[1] + im * c[0];
            re = canonical(r2);
            im = canonical(i2);
        }
        CHECK(same_value(f->solve(p).answer(), Value::complex(re, im)));
    }
}

TEST_CASE("families: no step ends by repeating its last line (regression: pq = k = k, theta = pi - atan 2 = pi - atan 2)") {
    auto check_no_repeat = [](const Solution& s) {
        for (const Step& st : s.steps)
            for (std::size_t k = 1; k < st.lines.size(); ++k)
                if (st.lines[k].lhs.text.empty())
                    CHECK_MESSAGE(st.lines[k].rhs.text != st.lines[k - 1].rhs.text,
                                  s.family << ", step \"" << st.title.text << "\": " << st.lines[k].rhs.text);
    };
    check_no_repeat(solve("quaternion.product", {{"p", "i"}, {"q", "j"}}));
    check_no_repeat(solve("complex.polar", {{"z", "-1+2i"}}));
    Rng rng(12);
    for (const Family* f : all_families())
        for (int k = 0; k < 5; ++k) check_no_repeat(f->solve(f->draw(rng)));
}

TEST_CASE("families: the polar reference angle is tan^-1 of |y|/|x| reduced (regression: atan(sqrt(3)/1))") {
    const Solution s = solve("complex.polar", {{"z", "1+sqrt(3)i"}});
    bool found = false;
    for (const Step& st : s.steps)
        for (const MathLine& l : st.lines)
            if (l.lhs.text == "alpha") {
                found = true;
                CHECK(l.rhs.text == "atan(sqrt(3))");
                CHECK(l.rhs.latex == "\\tan^{-1}\\left(\\sqrt{3}\\right)");
            }
    CHECK(found);
}

TEST_CASE("families: the check q q^-1 = 1 shows the product, and a unit q has no 1/1 in front") {
    auto check_lines = [](const Solution& s) {
        for (const Step& st : s.steps)
            if (st.title.text.rfind("Check", 0) == 0) {
                std::vector<std::string> out;
                for (const MathLine& l : st.lines) out.push_back(l.rhs.text);
                return out;
            }
        return std::vector<std::string>{};
    };
    CHECK(check_lines(solve("quaternion.inverse", {{"q", "2-3i+j+4k"}})) ==
          std::vector<std::string>{"q conj(q)/|q|^2", "1/30 (2 - 3i + j + 4k)(2 + 3i - j - 4k)", "1/30 (30 + 0i + 0j + 0k)",
                                   "1"});
    CHECK(check_lines(solve("quaternion.inverse", {{"q", "j"}})) == std::vector<std::string>{"q conj(q)", "(j)(-j)", "1"});
}

TEST_CASE("families: a negative half-angle sine is subtracted when q is built (regression: sqrt2/2 + -sqrt2/2(-k))") {
    const Solution s = solve("rotation.quaternion", {{"axis", "(0,0,-1)"}, {"angle", "-90deg"}});
    bool built = false;
    for (const Step& st : s.steps)
        for (const MathLine& l : st.lines) {
            CHECK_MESSAGE(l.rhs.text.find("+ -") == std::string::npos, l.rhs.text);
            CHECK_MESSAGE(l.rhs.latex.find("+ -") == std::string::npos, l.rhs.latex);
            if (l.rhs.text == "sqrt(2)/2 - sqrt(2)/2 (-k)") built = true;
        }
    CHECK(built);
}

TEST_CASE("families: the area step writes the vector AB with an arrow over both letters") {
    const Solution s = solve("rotation.triangle",
                             {{"a", "(1,-1,0)"}, {"b", "(2,1,-1)"}, {"c", "(-1,1,2)"}, {"axis", "(0,0,1)"}, {"angle", "60deg"}});
    std::string all;
    for (const Step& st : s.steps)
        for (const MathLine& l : st.lines) all += l.lhs.latex + " " + l.rhs.latex + "\n";
    CHECK(all.find("\\overrightarrow{AB}\\times\\overrightarrow{AC}") != std::string::npos);
    CHECK(all.find("\\vec{AB}") == std::string::npos);
}

TEST_CASE("families: the step q r keeps its maths out of the bold title (regression: 'with r = -i - 2j + 4k' as text)") {
    const Solution s = solve("rotation.point", {{"point", "(1,2,3)"}, {"axis", "(1,1,1)"}, {"angle", "120deg"}});
    bool found = false;
    for (const Step& st : s.steps) {
        CHECK_MESSAGE(st.title.text.find(" = ") == std::string::npos, st.title.text);
        if (st.title.text == "Compute q r") {
            found = true;
            CHECK(st.note.latex == "With \\(r = i + 2j + 3k\\) as a pure quaternion.");
        }
    }
    CHECK(found);
}

TEST_CASE("families: a coefficient whose numerator is all minus signs is subtracted (regression: + (-1-sqrt3)/4 k)") {
    const Formula f = show(Quaternion(ex_of("1/2"), 0, 0, ex_of("(-1-sqrt(3))/4")));
    CHECK(f.latex == "\\frac{1}{2} - \\frac{1 + \\sqrt{3}}{4}k");
    CHECK(f.text == "1/2 - ((1 + sqrt(3))/4)k");
    CHECK(text(ex_of("(-1-sqrt(3))/4")) == "-(1 + sqrt(3))/4");
}

TEST_CASE("families: a negative-valued term is added as written, roots before functions (regression: --cos(4pi/7)*(2)^(1/7))") {
    const Solution s = find_family("complex.roots")->solve({{"z", "2"}, {"n", "7"}});
    CHECK(show(s.answer("k2")).text == "2^(1/7)*cos(4*pi/7) + (2^(1/7)*sin(4*pi/7))i");
    CHECK(show(s.answer("k1")).text == "2^(1/7)*cos(2*pi/7) + (2^(1/7)*sin(2*pi/7))i");
    CHECK(show(s.answer("k5")).latex == "\\sqrt[7]{2} \\cos\\left(\\frac{4\\pi}{7}\\right) - \\sqrt[7]{2} \\sin\\left(\\frac{4\\pi}{7}\\right)i");
    CHECK(text(ex_of("3^(1/5)")) == "3^(1/5)");
}

TEST_CASE("families: titles, notes and statements set their maths as maths (regression: bold titles with text-mode maths, hyphens for minus; notes with q = cos(θ/2) + sin(θ/2) n̂ in roman)") {
    // outside \( … \) the LaTeX of prose is words: no relation, power, root, Greek letter or
    // minus left as text (nor escaped into text with \ensuremath), in drawn solutions of every family
    static const std::vector<std::string> maths_as_text = {"=", "<", "≥", "²", "⁻", "√", "−", "θ", "α", "Ω", "π", "|", "^", "₁", "₂",
                                                           "\\ensuremath"};
    const auto words_of = [](const std::string& latex) {
        std::string words;
        for (std::size_t at = 0; at < latex.size();) {
            const std::size_t open = latex.find("\\(", at);
            words += latex.substr(at, open == std::string::npos ? std::string::npos : open - at);
            if (open == std::string::npos) break;
            const std::size_t close = latex.find("\\)", open);
            REQUIRE_MESSAGE(close != std::string::npos, latex);
            at = close + 2;
        }
        return words;
    };
    Rng rng(hamilton::test::test_seed());
    for (const Family* f : all_families()) {
        for (int n = 0; n < 8; ++n) {
            const Solution s = f->solve(f->draw(rng));
            std::vector<const Formula*> prose_parts{&s.statement};
            for (const Step& st : s.steps) prose_parts.insert(prose_parts.end(), {&st.title, &st.note});
            for (const Formula* p : prose_parts) {
                const std::string words = words_of(p->latex);
                for (const std::string& m : maths_as_text)
                    CHECK_MESSAGE(words.find(m) == std::string::npos, f->name() << ": \"" << p->latex << "\" has " << m << " as text");
            }
        }
    }
    // the plain renderings keep the title as it reads: Unicode, no TeX
    const Solution p = solve("complex.polar", {{"z", "1+i"}});
    CHECK(p.steps[0].title.text == "The modulus r = √(x² + y²)");
    CHECK(p.steps[0].title.latex == "The modulus \\(r = \\sqrt{x^2 + y^2}\\)");
}

TEST_CASE("complex.roots: the roots' modulus is reduced (16^(1/8) = √2), each root to the n is z") {
    const Solution s = solve("complex.roots", {{"z", "16"}, {"n", "8"}});
    CHECK(same_value(s.answer("k1"), Value::complex(1, 1)));  // (1 + i)^8 = 16
    CHECK(same_value(s.answer("k0"), Value::complex(sqrt(ex(2)), 0)));
    const Solution six = solve("complex.roots", {{"z", "8"}, {"n", "6"}});
    CHECK(same_value(six.answer("k0"), Value::complex(sqrt(ex(2)), 0)));
    for (const char* part : {"k0", "k1", "k2", "k3", "k4", "k5"}) {
        // w⁶ = 8 by repeated complex multiplication, independent of De Moivre
        const Value w = six.answer(part);
        ex re = 1, im = 0;
        for (int k = 0; k < 6; ++k) {
            const ex r2 = canonical(re * w.components[0] - im * w.components[1]);
            im = canonical(re * w.components[1] + im * w.components[0]);
            re = r2;
        }
        CHECK(canonical(re - 8).is_zero());
        CHECK(canonical(im).is_zero());
    }
}

TEST_CASE("rotation.gimbal: the angle is asked in degrees, so the key shows it in degrees with unit deg") {
    const Solution s = solve("rotation.gimbal", {{"yaw", "10deg"}, {"roll", "200deg"}});
    const PartAnswer& a = s.part_answer("");
    CHECK(a.degrees);
    CHECK(same(a.value.components.at(0), 17 * Pi / 18));  // 10° − 200° = −190° ≡ 170°, in radians
    CHECK(show_answer(a).text == "170°");
    CHECK(show_answer(a).latex == "170^\\circ");
    const nlohmann::ordered_json j = render_json(s);
    CHECK(j["answer"]["unit"] == "deg");
    CHECK(j["answer"]["text"] == "170°");
    CHECK(j["answer"]["components"][0] == "17*pi/18");
    // other families' angles stay in radians, with no unit
    const Solution axis = solve("rotation.axis_angle", {{"q", "1/2+1/2i+1/2j+1/2k"}});
    CHECK_FALSE(axis.part_answer("angle").degrees);
}

namespace {
/// A cos or sin under a negative power anywhere in e.
bool has_trig_denominator(const ex& e) {
    if (is_a<power>(e) && is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_negative() &&
        (e.op(0).has(cos(wild())) || e.op(0).has(sin(wild()))))
        return true;
    for (std::size_t i = 0; i < e.nops(); ++i)
        if (has_trig_denominator(e.op(i))) return true;
    return false;
}
}  // namespace

TEST_CASE("rotation.slerp: keys with no trig in a denominator and the sums combined (issue 22)") {
    // about one axis slerp turns the angle linearly: q(t) = cos(φ/2) + sin(φ/2) n, φ = (1−t)θ₁ + tθ₂
    // (θ₂ taken on the shorter arc), an independent route to the same quaternion
    const struct {
        const char* angle1;
        const char* angle2;
        const char* t;
        ex half;  // φ/2
    } cases[] = {
        {"20deg", "340deg", "1/2", ex(0)},               // 20° → −20°: the identity
        {"20deg", "100deg", "1/2", Pi / 6},              // 60°
        {"20deg", "140deg", "1/4", 5 * Pi / 36},         // 50°
        {"40deg", "80deg", "1/3", 4 * Pi / 27},          // 53⅓°
    };
    for (const auto& c : cases) {
        const Solution s = solve("rotation.slerp", {{"axis1", "(0,0,1)"}, {"angle1", c.angle1}, {"axis2", "(0,0,1)"},
                                                    {"angle2", c.angle2}, {"t", c.t}});
        const Value v = s.answer();
        CAPTURE(c.angle2);
        CHECK(canonical(v.components[0] - exact_cos(c.half)).is_zero());
        CHECK(canonical(v.components[3] - exact_sin(c.half)).is_zero());
        for (const ex& comp : v.components) CHECK_FALSE(has_trig_denominator(comp));
    }
}
