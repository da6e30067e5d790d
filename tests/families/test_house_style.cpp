// Every family's keys at twenty off-table angles, as a lecturer prints them (docs/HOUSE-STYLE.md):
// no trig function or radical below a fraction bar, no trig function of an angle the table has
// in radicals, no root of a perfect power, nothing the cyclotomic reduction shortens.
#include <doctest/doctest.h>

#include "algebra/cyclotomic.h"
#include "algebra/exact.h"
#include "algebra/format.h"
#include "families/family.h"
#include "families/random.h"
#include "families/solution.h"

#include <ginac/ginac.h>

#include <iterator>
#include <optional>
#include <regex>
#include <string>
#include <vector>

using namespace hamilton;
using namespace GiNaC;

namespace {

// none of them a multiple of 15° or 18°: their cosines stay cos(π/18) and so on
const std::vector<long> kOffTableDegrees = {10, 20, 40, 50, 70, 80, 100, 110, 130, 140,
                                            160, 170, 5, 25, 35, 55, 65, 85, 95, 115};

std::string param(const Params& p, const std::string& name) {
    for (const auto& [n, v] : p)
        if (n == name) return v;
    return {};
}

void set_param(Params& p, const std::string& name, const std::string& value) {
    for (auto& [n, v] : p)
        if (n == name) {
            v = value;
            return;
        }
    p.emplace_back(name, value);
}

/// A drawn variant with every angle parameter at `degrees` (slerp: the second rotation about
/// the same axis 90° further on, so that the quaternions meet at 45° and slerp stays exact).
Params off_table(const Family& f, long degrees, long seed) {
    Rng rng(static_cast<std::uint64_t>(seed));
    Params p = f.draw(rng);
    long offset = 0;
    for (const ParamInfo& info : f.params()) {
        if (info.type != ParamType::angle) continue;
        set_param(p, info.name, std::to_string(degrees + offset) + "deg");
        if (f.name() == "rotation.slerp") offset += 90;
    }
    if (f.name() == "rotation.slerp") set_param(p, "axis2", param(p, "axis1"));
    return p;
}

/// The key of `family` at `degrees` about a drawn axis, as parameter text: the input of the
/// families that take a rotation back apart (axis_angle from its quaternion, from_matrix from
/// its matrix).
std::string rotation_text(const char* family, long degrees, long seed) {
    const Family* f = find_family(family);
    const Value v = f->solve(off_table(*f, degrees, seed)).answers.at(0).value;
    if (v.kind != Kind::matrix) return show(v).text;
    std::string out = "[";
    for (std::size_t i = 0; i < 9; ++i)
        out += std::string(i % 3 ? ", " : i ? "], [" : "[") + show(v.components[i]).text;
    return out + "]]";
}

/// Parameters at `degrees`, or nothing for a family no angle goes into.
std::optional<Params> at_angle(const Family& f, long degrees, long seed) {
    if (f.name() == "rotation.axis_angle") return Params{{"q", rotation_text("rotation.quaternion", degrees, seed)}};
    if (f.name() == "rotation.from_matrix") return Params{{"matrix", rotation_text("rotation.matrix", degrees, seed)}};
    for (const ParamInfo& info : f.params())
        if (info.type == ParamType::angle) return off_table(f, degrees, seed);
    return std::nullopt;
}

std::size_t trig_count(const std::string& text) {
    static const std::regex trig(R"(\b(sin|cos|tan)\()");
    return static_cast<std::size_t>(std::distance(std::sregex_iterator(text.begin(), text.end(), trig), std::sregex_iterator()));
}

/// What a printed component may not contain, or "" if it is in the house style.
std::string fault(const ex& component, const std::string& text) {
    if (std::regex_search(text, std::regex(R"(/\(?[^)]*\b(sin|cos|tan|sqrt)\()")))
        return "a trig function or a radical below the fraction bar";
    if (text.find("^(") != std::string::npos) return "a root or power left unreduced";
    static const std::regex trig(R"((sin|cos)\(((\d+)\*)?pi(/(\d+))?\))");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), trig); it != std::sregex_iterator(); ++it) {
        const long num = (*it)[3].matched ? std::stol((*it)[3]) : 1;
        const long den = (*it)[5].matched ? std::stol((*it)[5]) : 1;
        if (exact_cos_pi(numeric(num, den))) return "the trig function of a table angle: " + (*it)[0].str();
    }
    // fewer terms or fewer trig functions (cos 50° and sin 40° are one function each: either is simplest)
    const ex reduced = reduce_cyclotomic(component);
    const std::string shorter = show(reduced).text;
    if (terms_of(reduced).size() < terms_of(component).size() || trig_count(shorter) < trig_count(text))
        return "a simpler form: " + shorter;
    return {};
}

}  // namespace

TEST_CASE("house style: every family's keys at 20 off-table angles") {
    int families = 0, keys = 0;
    for (const Family* f : all_families()) {
        if (!at_angle(*f, 10, 1)) continue;
        ++families;
        int solved = 0;
        for (std::size_t i = 0; i < kOffTableDegrees.size(); ++i) {
            const long degrees = kOffTableDegrees[i];
            const Params p = *at_angle(*f, degrees, static_cast<long>(i) + 1);
            Solution s;
            try {
                s = f->solve(p);
            } catch (const ParamError& e) {
                const std::string why = std::string(f->name()) + " at " + std::to_string(degrees) + "° refused: " + e.what();
                FAIL_CHECK(why);
                continue;
            }
            ++solved;
            for (const PartAnswer& a : s.answers)
                for (const ex& c : a.value.components) {
                    ++keys;
                    const std::string text = show(c).text;
                    const std::string why = fault(c, text);
                    INFO(f->name(), " at ", degrees, "°, part '", a.part, "': ", text);
                    CHECK_MESSAGE(why.empty(), why);
                }
        }
        INFO(f->name());
        CHECK(solved == static_cast<int>(kOffTableDegrees.size()));
    }
    CHECK(families == 11);  // complex.rotate and every rotation.* family
    CHECK(keys > 900);
}

TEST_CASE("house style: half angles of the table are printed one way in every term") {
    // Euler 30°/45°/60°: the table values a lecturer multiplies, their coefficients summed per radical
    const Family* euler = find_family("rotation.euler");
    REQUIRE(euler);
    const Solution s = euler->solve({{"yaw", "30deg"}, {"pitch", "45deg"}, {"roll", "60deg"}});
    CHECK(show(s.answers.at(0).value.components.at(0)).text ==
          "((3*sqrt(2) + sqrt(6))*sqrt(2 + sqrt(2)) + (sqrt(6) - sqrt(2))*sqrt(2 - sqrt(2)))/16");
    // cos 15° cos 22.5° cos 30° + sin 15° sin 22.5° sin 30°, by the double route
    const ex w = cos(Pi / 12) * cos(Pi / 8) * cos(Pi / 6) + sin(Pi / 12) * sin(Pi / 8) * sin(Pi / 6);
    CHECK(abs(ex_to<numeric>((s.answers.at(0).value.components.at(0) - w).evalf())) < numeric(1, 1000000000));
    // 72° about (1,1,0): sin 36°/√2 = √2·√(10−2√5)/8, written with one root
    const Family* rq = find_family("rotation.quaternion");
    REQUIRE(rq);
    const Solution r = rq->solve({{"axis", "(1,1,0)"}, {"angle", "72deg"}});
    CHECK(show(r.answers.at(0).value.components.at(1)).text == "sqrt(5 - sqrt(5))/4");
}
