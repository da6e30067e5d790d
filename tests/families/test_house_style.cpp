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

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cmath>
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

/// True if some denominator of the printed text has a trig function or a square root in it:
/// what follows a '/' up to its matching bracket, or the one factor after it.
bool irrational_denominator(const std::string& text) {
    for (std::size_t i = text.find('/'); i != std::string::npos; i = text.find('/', i + 1)) {
        std::size_t end = i + 1;
        if (end < text.size() && text[end] == '(') {
            for (int depth = 0; end < text.size(); ++end) {
                depth += text[end] == '(' ? 1 : text[end] == ')' ? -1 : 0;
                if (depth == 0) break;
            }
        } else {
            while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_')) ++end;
        }
        const std::string below = text.substr(i + 1, end - i);
        for (const char* f : {"sin(", "cos(", "tan(", "sqrt("})
            if (below.find(f) != std::string::npos || below == std::string(f).substr(0, std::string(f).size() - 1))
                return true;
    }
    return false;
}

/// A component printed with two or more trig functions that is, to 12 digits, a small rational
/// times √p times one cosine of a multiple of π/72: found by search, with no code of the
/// reduction's, so a form the reduction misses shows up here.
std::string single_trig_term(double v) {
    for (long p : {1, 2, 3, 5, 6, 10, 15, 30})
        for (long j = 1; j < 72; ++j) {
            const double c = std::sqrt(double(p)) * std::cos(double(j) * M_PI / 72);
            for (long den = 1; den <= 24; ++den) {
                const double num = v / c * double(den);
                if (std::fabs(num - std::round(num)) < 1e-9 && std::fabs(num) < 1000 && std::round(num) != 0)
                    return std::to_string(long(std::round(num))) + "/" + std::to_string(den) + " sqrt(" + std::to_string(p) +
                           ") cos(" + std::to_string(j) + "pi/72)";
            }
        }
    return {};
}

/// What a printed component may not contain, or "" if it is in the house style. `combined`:
/// a key whose sums of trig functions are combined (slerp's, where the weights are quotients of
/// sines); a rotated point keeps a cos θ + b sin θ multiplied out, as the working reaches it.
std::string fault(const ex& component, const std::string& text, bool combined) {
    if (irrational_denominator(text)) return "a trig function or a radical below the fraction bar";
    if (text.find("^(") != std::string::npos) return "a root or power left unreduced";
    static const std::regex trig(R"((sin|cos)\(((\d+)\*)?pi(/(\d+))?\))");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), trig); it != std::sregex_iterator(); ++it) {
        const long num = (*it)[3].matched ? std::stol((*it)[3]) : 1;
        const long den = (*it)[5].matched ? std::stol((*it)[5]) : 1;
        if (exact_cos_pi(numeric(num, den))) return "the trig function of a table angle: " + (*it)[0].str();
    }
    if (!combined) return {};
    // fewer terms or fewer trig functions (cos 50° and sin 40° are one function each: either is simplest)
    const ex reduced = reduce_cyclotomic(component);
    const std::string shorter = show(reduced).text;
    if (terms_of(reduced).size() < terms_of(component).size() || trig_count(shorter) < trig_count(text))
        return "a simpler form: " + shorter;
    if (trig_count(text) >= 2) {
        const std::string single = single_trig_term(ex_to<numeric>(component.evalf()).to_double());
        if (!single.empty()) return "one trig term would do: " + single;
    }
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
                    const std::string why = fault(c, text, f->name() == "rotation.slerp");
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
    // two nested radicals in one term, in the order of their text whatever GiNaC's hash order
    // (it hashes type addresses, which change from run to run)
    const Solution e2 = euler->solve({{"yaw", "36deg"}, {"pitch", "45deg"}, {"roll", "72deg"}});
    CHECK(show(e2.answers.at(0).value.components.at(0)).text ==
          "((1 + sqrt(5))*sqrt(10 + 2*sqrt(5))*sqrt(2 + sqrt(2)) + (sqrt(5) - 1)*sqrt(10 - 2*sqrt(5))*sqrt(2 - sqrt(2)))/32");
    // 72° about (1,1,0): sin 36°/√2 = √2·√(10−2√5)/8, written with one root
    const Family* rq = find_family("rotation.quaternion");
    REQUIRE(rq);
    const Solution r = rq->solve({{"axis", "(1,1,0)"}, {"angle", "72deg"}});
    CHECK(show(r.answers.at(0).value.components.at(1)).text == "sqrt(5 - sqrt(5))/4");
}

/// slerp by its definition, in doubles: the axes "(x,y,z)", the angles in degrees, t "p/q".
std::vector<double> slerp_in_doubles(const char* axis1, long a1, const char* axis2, long a2, const char* t_text) {
    const auto quaternion = [](const char* axis, long degrees) {
        double v[3];
        std::sscanf(axis, "(%lf,%lf,%lf)", &v[0], &v[1], &v[2]);
        const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), h = double(degrees) * M_PI / 360;
        return std::vector<double>{std::cos(h), std::sin(h) * v[0] / len, std::sin(h) * v[1] / len, std::sin(h) * v[2] / len};
    };
    std::vector<double> q1 = quaternion(axis1, a1), q2 = quaternion(axis2, a2);
    double num = 0, den = 1;
    std::sscanf(t_text, "%lf/%lf", &num, &den);
    const double t = num / den;
    double dot = 0;
    for (std::size_t k = 0; k < 4; ++k) dot += q1[k] * q2[k];
    if (dot < 0) {
        for (double& x : q2) x = -x;
        dot = -dot;
    }
    const double omega = std::acos(std::min(1.0, dot));
    if (std::sin(omega) < 1e-12) return q1;  // one orientation (or its negative): nothing to interpolate
    std::vector<double> out(4);
    for (std::size_t k = 0; k < 4; ++k)
        out[k] = (std::sin((1 - t) * omega) * q1[k] + std::sin(t * omega) * q2[k]) / std::sin(omega);
    return out;
}

TEST_CASE("house style: slerp between table rotations, every t, no trig or radical below a bar") {
    const Family* slerp = find_family("rotation.slerp");
    REQUIRE(slerp);
    const std::vector<std::pair<const char*, const char*>> axes = {
        {"(0,0,1)", "(1,0,0)"}, {"(1,0,0)", "(1,0,0)"}, {"(0,1,0)", "(0,0,1)"}, {"(1,1,0)", "(0,0,1)"}};
    int solved = 0, refused = 0;
    for (const auto& [axis1, axis2] : axes)
        for (long a1 : {30, 45, 60, 90, 36, 72, 120, 20})
            for (long a2 : {90, 120, 45, 60, 150, 108, 180})
                for (const char* t : {"1/2", "1/3", "3/4"}) {
                    const Params p = {{"axis1", axis1}, {"angle1", std::to_string(a1) + "deg"},
                                      {"axis2", axis2}, {"angle2", std::to_string(a2) + "deg"}, {"t", t}};
                    Solution s;
                    try {
                        s = slerp->solve(p);
                    } catch (const ParamError&) {
                        ++refused;  // q1·q2 not the cosine of a table angle: the family says so
                        continue;
                    }
                    ++solved;
                    // the key against slerp's definition in doubles: sin((1−t)Ω)/sin Ω q₁ + sin(tΩ)/sin Ω q₂
                    const std::vector<double> expected = slerp_in_doubles(axis1, a1, axis2, a2, t);
                    for (std::size_t k = 0; k < 4; ++k)
                        CHECK(std::fabs(ex_to<numeric>(s.answers.at(0).value.components.at(k).evalf()).to_double() - expected[k]) <
                              1e-12);
                    for (const ex& c : s.answers.at(0).value.components) {
                        const std::string text = show(c).text;
                        const std::string where = "slerp " + std::string(axis1) + " " + std::to_string(a1) + "° → " + axis2 + " " +
                                                  std::to_string(a2) + "° at t = " + t + ": " + text;
                        INFO(where);
                        const std::string why = fault(c, text, true);
                        CHECK_MESSAGE(why.empty(), why);
                    }
                }
    CHECK(solved + refused == 4 * 8 * 7 * 3);
    CHECK(solved >= 240);  // the rest meet at an angle outside the table, and are refused with a reason
}

TEST_CASE("house style: the roots' moduli are in lowest terms") {
    const Family* roots = find_family("complex.roots");
    REQUIRE(roots);
    static const std::regex power(R"((\d+)\^\(1/(\d+)\))");
    int checked = 0;
    for (const char* z : {"16", "-8", "64i", "27", "1+i", "-4", "81", "2+2i", "-32", "8i"})
        for (long n = 2; n <= 8; ++n) {
            const Solution s = roots->solve({{"z", z}, {"n", std::to_string(n)}});
            for (const PartAnswer& a : s.answers)
                for (const ex& c : a.value.components) {
                    const std::string text = show(c).text;
                    for (auto it = std::sregex_iterator(text.begin(), text.end(), power); it != std::sregex_iterator(); ++it) {
                        // b^(1/k) with b a perfect d-th power for some d dividing k is not in lowest terms
                        const long b = std::stol((*it)[1]), k = std::stol((*it)[2]);
                        for (long d = 2; d <= k; ++d) {
                            if (k % d) continue;
                            const long r = std::lround(std::pow(double(b), 1.0 / double(d)));
                            INFO("roots of ", z, ", n = ", n, ": ", text);
                            CHECK_MESSAGE(std::lround(std::pow(double(r), double(d))) != b, "base a perfect power");
                        }
                    }
                    CHECK_MESSAGE(!irrational_denominator(text), text);
                    ++checked;
                }
        }
    CHECK(checked > 300);
}

TEST_CASE("house style: no 1 before a polar bracket, and q q⁻¹ checked to 1, not 1 + 0i + 0j + 0k (issue 24)") {
    const auto lines_of = [](const Solution& s) {
        std::vector<std::string> out;
        for (const Step& step : s.steps)
            for (const std::string& l : display_text(step)) out.push_back(l);
        return out;
    };
    // the fourth roots of i lie on |w| = 1; (cos π/6 + i sin π/6)³ has r³ = 1
    for (const auto& [name, params] : std::vector<std::pair<std::string, Params>>{
             {"complex.roots", {{"z", "i"}, {"n", "4"}}}, {"complex.power", {{"z", "sqrt(3)/2 + i/2"}, {"n", "3"}}}}) {
        CAPTURE(name);
        const Solution s = find_family(name)->solve(params);
        bool polar_lines = false;
        for (const std::string& l : lines_of(s)) {
            CHECK_MESSAGE(l.find("= 1 (cos") == std::string::npos, l);
            polar_lines = polar_lines || l.find("cos(") != std::string::npos;
        }
        CHECK(polar_lines);  // the polar form is still written, without its 1
    }
    for (const char* q : {"2-3i+j+4k", "1/2+1/2i+1/2j+1/2k"}) {
        CAPTURE(q);
        const Solution s = find_family("quaternion.inverse")->solve({{"q", q}});
        const std::vector<std::string> lines = lines_of(s);
        REQUIRE(!lines.empty());
        const std::string& last = lines.back();
        CHECK(last.substr(last.size() - 3) == "= 1");
    }
}
