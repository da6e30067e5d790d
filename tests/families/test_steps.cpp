// The chains of steps: each part computed by the family's own steps agrees with its worked
// solution, the order and dependencies are the contract's, and the guards refuse what they must.
#include "algebra/exact_zero.h"
#include "families/family.h"
#include "families/random.h"
#include "families/steps.h"

#include <doctest/doctest.h>
#include <ginac/ginac.h>

#include <map>
#include <set>

using namespace hamilton;
using namespace GiNaC;

namespace {

bool equal_values(const Value& a, const Value& b) {
    if (a.kind != b.kind || a.components.size() != b.components.size()) return false;
    for (std::size_t i = 0; i < a.components.size(); ++i)
        if (equal_exactly(a.components[i], b.components[i]) != Truth::yes) return false;
    return true;
}

const Family& family(const char* name) {
    const Family* f = find_family(name);
    REQUIRE_MESSAGE(f, "no family " << name);
    return *f;
}

Value quaternion(const ex& w, const ex& x, const ex& y, const ex& z) { return {Kind::quaternion, {w, x, y, z}}; }

}  // namespace

TEST_CASE("chains: the contract's parts, in order, with their dependencies") {
    const std::map<std::string, std::vector<std::pair<std::string, std::vector<std::string>>>> want{
        {"rotation.point", {{"q", {}}, {"qinv", {"q"}}, {"qr", {"q"}}, {"point", {"qr", "qinv"}}}},
        {"rotation.compose", {{"q1", {}}, {"q2", {}}, {"q", {"q1", "q2"}}}},
        {"complex.polar", {{"r", {}}, {"theta", {}}}},
        {"complex.power", {{"r", {}}, {"theta", {}}, {"power", {"r", "theta"}}}},
        {"rotation.triangle", {{"q", {}}, {"A", {"q"}}, {"B", {"q"}}, {"C", {"q"}}, {"area", {"A", "B", "C"}}}}};
    for (const Family* f : all_families()) {
        const auto it = want.find(std::string(f->name()));
        if (it == want.end()) {
            CHECK_MESSAGE(f->steps().empty(), f->name() << " has a chain the contract does not list");
            continue;
        }
        std::vector<std::pair<std::string, std::vector<std::string>>> got;
        for (const ChainStep& s : f->steps().steps) got.emplace_back(s.part.name, s.depends);
        CHECK_MESSAGE(got == it->second, f->name());
    }
}

TEST_CASE("chains: every part computed from the key's earlier parts is the worked solution's value, on random draws") {
    for (const char* name : {"rotation.point", "rotation.compose", "complex.polar", "complex.power", "rotation.triangle"}) {
        const Family& f = family(name);
        for (std::uint64_t seed = 1; seed <= 12; ++seed) {
            Rng rng(seed * 7919);
            const Params params = f.draw(rng);
            const std::string family_name = name;
            CAPTURE(family_name);
            CAPTURE(seed);
            const Solution plain = f.solve(params), steps = solve_in_steps(f, params);
            CHECK(steps.in_steps);
            CHECK(steps.steps.size() == plain.steps.size());  // the same worked solution
            std::map<std::string, Value> known;
            for (const PartAnswer& a : steps.answers) known[a.part] = a.value;
            for (const ChainStep& s : f.steps().steps) {
                std::vector<Value> in;
                for (const std::string& d : s.depends) in.push_back(known.at(d));
                const std::optional<Value> v = step_value(f, params, s.part.name, in);
                REQUIRE(v);
                CHECK(equal_values(*v, known.at(s.part.name)));
                // the earlier values the key holds are admissible for their own steps
                CHECK(!step_inadmissible(f, params, s.part.name, known.at(s.part.name)));
            }
            // the last step is what the exercise asked for all along (a polar form: r and θ)
            const Value& last = steps.answers.back().value;
            if (plain.has_parts()) {
                CHECK(equal_values(last, plain.answer(steps.answers.back().part)));
            } else if (plain.answer().kind == Kind::polar) {
                CHECK(equal_values(known.at("r"), Value::scalar(plain.answer().components[0])));
                CHECK(equal_values(known.at("theta"), Value::scalar(plain.answer().components[1])));
            } else {
                CHECK(equal_values(last, plain.answer()));
            }
        }
    }
}

TEST_CASE("chains: the worked solution's steps carry the chain's values as their results") {
    const Family& f = family("rotation.point");
    const Params params{{"point", "(1,2,3)"}, {"axis", "(1,1,1)"}, {"angle", "120deg"}};
    const Solution s = solve_in_steps(f, params);
    std::vector<Value> results;
    for (const Step& st : s.steps)
        if (st.result) results.push_back(*st.result);
    for (const PartAnswer& a : s.answers) {
        bool found = false;
        for (const Value& r : results) found = found || equal_values(r, a.value);
        CHECK_MESSAGE(found, "no step shows " << a.part);
    }
}

TEST_CASE("guards: q must be a unit quaternion other than ±1; r > 0; no axis angle or r = 1 where they are wrong") {
    const Family& point = family("rotation.point");
    const Params p{{"point", "(1,0,0)"}, {"axis", "(0,0,1)"}, {"angle", "90deg"}};
    const auto q_guard = [&](const Value& v) { return step_inadmissible(point, p, "q", v); };
    CHECK(!q_guard(quaternion(0, 0, 0, 1)));  // k: a half turn, a real rotation
    const auto one = q_guard(quaternion(1, 0, 0, 0)), minus_one = q_guard(quaternion(-1, 0, 0, 0));
    REQUIRE(one);
    REQUIRE(minus_one);
    CHECK(!one->code);  // not wrong in kind: merely no rotation to follow
    const auto long_q = q_guard(quaternion(1, 0, 0, 1));
    REQUIRE(long_q);
    CHECK(long_q->code == Feedback::not_unit);
    CHECK(long_q->message.find("|q|² = 2") != std::string::npos);
    CHECK(!q_guard(quaternion(numeric(7071, 10000), 0, 0, numeric(7071, 10000))));  // decimals near unit
    // q r keeps the length of r
    CHECK(step_inadmissible(point, p, "qr", quaternion(0, 0, 0, 0)));
    CHECK(!step_inadmissible(point, p, "qr", quaternion(0, 0, 1, 0)));
    // (q r) q⁻¹ with a real part is no point
    CHECK(!step_value(point, p, "point", {quaternion(1, 0, 0, 0), quaternion(sqrt(ex(2)) / 2, 0, 0, -sqrt(ex(2)) / 2)}));

    const Family& power = family("complex.power");
    const Params z{{"z", "1+i"}, {"n", "3"}};
    CHECK(step_inadmissible(power, z, "r", Value::scalar(-2)));
    CHECK(step_inadmissible(power, z, "r", Value::scalar(0)));
    CHECK(step_inadmissible(power, z, "r", Value::scalar(1)));
    CHECK(!step_inadmissible(power, z, "r", Value::scalar(2)));
    CHECK(step_inadmissible(power, z, "theta", Value::scalar(0)));
    CHECK(step_inadmissible(power, z, "theta", Value::scalar(Pi)));
    CHECK(!step_inadmissible(power, z, "theta", Value::scalar(3 * Pi / 4)));
    // on an axis where z is: admissible (z = 2i has θ = π/2)
    CHECK(!step_inadmissible(power, {{"z", "2i"}, {"n", "3"}}, "theta", Value::scalar(Pi / 2)));
    CHECK(!step_inadmissible(power, {{"z", "1"}, {"n", "3"}}, "r", Value::scalar(1)));

    const Family& triangle = family("rotation.triangle");
    const Params t{{"a", "(1,0,0)"}, {"b", "(0,1,0)"}, {"c", "(0,0,1)"}, {"axis", "(0,0,1)"}, {"angle", "90deg"}};
    const Value o = Value::point(0, 0, 0), x = Value::point(1, 0, 0), y = Value::point(2, 0, 0);
    CHECK(!step_value(triangle, t, "area", {o, x, y}));  // collinear: degenerate
}

TEST_CASE("steps: a family without a chain cannot be solved in steps") {
    CHECK_THROWS_AS(solve_in_steps(family("complex.add"), {{"z", "1+i"}, {"w", "2"}}), LookupError);
    CHECK(family("complex.add").steps().empty());
}

TEST_CASE("step_work: each part is worked by the worked solution's own steps, ending in its value") {
    for (const char* name : {"rotation.point", "rotation.compose", "complex.polar", "complex.power", "rotation.triangle"}) {
        const Family& f = family(name);
        Rng rng(4242);
        const Params params = f.draw(rng);
        const std::string family_name = name;
        CAPTURE(family_name);
        const Solution s = solve_in_steps(f, params);
        std::set<std::string> titles;
        for (const Step& st : s.steps) titles.insert(st.title.text);
        std::map<std::string, Value> known;
        for (const PartAnswer& a : s.answers) known[a.part] = a.value;
        for (const ChainStep& c : f.steps().steps) {
            CAPTURE(c.part.name);
            std::vector<Value> in;
            for (const std::string& d : c.depends) in.push_back(known.at(d));
            const StepWork w = step_work(f, params, c.part.name, in);
            REQUIRE(w.value);
            CHECK(equal_values(*w.value, known.at(c.part.name)));
            REQUIRE(!w.steps.empty());
            // the worked solution's own functions: its titles, none made up for the chain
            // (complex.power's r and θ are complex.polar's steps; its solution writes one polar step)
            if (!(family_name == "complex.power" && c.depends.empty()))
                for (const Step& st : w.steps) CHECK_MESSAGE(titles.count(st.title.text), "not a step of the solution: " << st.title.text);
            // the last step with a result shows the part's value
            std::optional<Value> last;
            for (const Step& st : w.steps)
                if (st.result) last = st.result;
            REQUIRE(last);
            if (last->kind == w.value->kind) CHECK(equal_values(*last, *w.value));
        }
    }
    // a degenerate triangle: no value, and no steps pretending to one
    const Family& t = family("rotation.triangle");
    const Params tp{{"a", "(1,0,0)"}, {"b", "(0,1,0)"}, {"c", "(0,0,1)"}, {"axis", "(0,0,1)"}, {"angle", "90deg"}};
    const Value p = Value{Kind::point, {0, 1, 0}};
    const StepWork none = step_work(t, tp, "area", {p, p, p});
    CHECK(!none.value);
    CHECK(none.steps.empty());
}
