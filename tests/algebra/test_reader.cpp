// Tests of the answer reader (algebra/reader.h): notations, kinds, polar forms, decimals,
// echo strings, error columns and hostile input. Expected values are computed by hand.
#include "algebra/exact.h"
#include "algebra/reader.h"
#include "algebra/reader_bounds.h"
#include "algebra/value.h"

#include <doctest/doctest.h>
#include <ginac/ginac.h>

#include <chrono>
#include <random>
#include <string>
#include <vector>

using namespace hamilton;
using GiNaC::ex;
using GiNaC::numeric;

namespace {

const ex Pi = GiNaC::Pi;
ex sq(int n) { return GiNaC::sqrt(ex(n)); }
ex q(int a, int b) { return ex(numeric(a, b)); }

bool same(const ex& a, const ex& b) { return canonical(a - b).is_zero(); }

/// Equal to the expected values, and already in canonical form (so structural comparison works).
bool components_are(const Value& v, const std::vector<ex>& expected) {
    if (v.components.size() != expected.size()) return false;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        if (!same(v.components[i], expected[i])) return false;
        if (!canonical(v.components[i]).is_equal(v.components[i])) return false;
    }
    return true;
}

void check_value(const std::string& text, Kind kind, const std::vector<ex>& expected) {
    INFO("answer: ", text);
    const Reading r = read_answer(text);
    CHECK(kind_name(r.value.kind) == kind_name(kind));
    CHECK(components_are(r.value, expected));
}

void check_scalar(const std::string& text, const ex& v) { check_value(text, Kind::scalar, {v}); }
void check_complex(const std::string& text, const ex& re, const ex& im) {
    check_value(text, Kind::complex, {re, im});
}
void check_quaternion(const std::string& text, const ex& w, const ex& x, const ex& y, const ex& z) {
    check_value(text, Kind::quaternion, {w, x, y, z});
}
void check_polar(const std::string& text, const ex& r, const ex& theta) {
    check_value(text, Kind::polar, {r, theta});
}

void check_plain(const std::string& text, const std::string& plain) {
    INFO("answer: ", text);
    CHECK(read_answer(text).plain == plain);
}

/// The column of the ReadError that text raises (0 if none is raised).
std::size_t error_column(const std::string& text, const ReadLimits& limits = {}) {
    try {
        read_answer(text, limits);
    } catch (const ReadError& e) {
        return e.column();
    }
    return 0;
}

std::string error_message(const std::string& text) {
    try {
        read_answer(text);
    } catch (const ReadError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("reader: a quaternion written as a sum of terms, with or without '*', in any order") {
    check_quaternion("2 + 13i + 8j + 13k", 2, 13, 8, 13);
    check_quaternion("2+13*i+8*j+13*k", 2, 13, 8, 13);
    check_quaternion("13k + 8j + 2 + 13i", 2, 13, 8, 13);
    check_quaternion("  2 +13 i+  8 j +13k  ", 2, 13, 8, 13);
    check_quaternion("-j", 0, 0, -1, 0);
    check_quaternion("k", 0, 0, 0, 1);
    check_quaternion("i + j", 0, 1, 1, 0);
}

TEST_CASE("reader: tuples of 4 are quaternions, of 3 points, of 2 complex numbers") {
    check_quaternion("(2, 13, 8, 13)", 2, 13, 8, 13);
    check_quaternion("[2,13,8,13]", 2, 13, 8, 13);
    check_value("(3, 1, 2)", Kind::point, {3, 1, 2});
    check_value("[3, -1, 1/2]", Kind::point, {3, -1, q(1, 2)});
    check_value("(3, 4)", Kind::complex, {3, 4});
    CHECK_THROWS_AS(read_answer("(1, 2, 3, 4, 5)"), ReadError);
    CHECK_THROWS_AS(read_answer("(1, i, 2)"), ReadError);  // entries are real
}

TEST_CASE("reader: a pure quaternion stays a quaternion (the grader makes it a point)") {
    check_quaternion("3i + j + 2k", 0, 3, 1, 2);
}

TEST_CASE("reader: a label in front of the answer is skipped") {
    const Reading r = read_answer("A' = (1.366, 0.366, 0)");
    CHECK(r.value.kind == Kind::point);
    CHECK(components_are(r.value, {q(683, 500), q(183, 500), 0}));
    check_value("A′=(1,2,3)", Kind::point, {1, 2, 3});
    check_quaternion("r' = 3i + j + 2k", 0, 3, 1, 2);
    check_complex("z = 3 - 2i", 3, -2);
    check_scalar("\\theta = \\frac{\\pi}{4}", Pi / 4);
    CHECK(read_answer("A' = (1, 2, 3)").plain == "(1, 2, 3)");
}

TEST_CASE("reader: a 3×3 matrix is read row by row") {
    check_value("[[1,0,0],[0,1,0],[0,0,1]]", Kind::matrix, {1, 0, 0, 0, 1, 0, 0, 0, 1});
    check_value("[[1/2, -sqrt(3)/2, 0], [sqrt(3)/2, 1/2, 0], [0, 0, 1]]", Kind::matrix,
                {q(1, 2), -sq(3) / 2, 0, sq(3) / 2, q(1, 2), 0, 0, 0, 1});
    CHECK_THROWS_AS(read_answer("[[1,2],[3,4]]"), ReadError);
    CHECK_THROWS_AS(read_answer("[[1,2,3],[4,5,6]]"), ReadError);
    CHECK_THROWS_AS(read_answer("[[1,2,3],[4,5,6],[7,8,9],[1,1,1]]"), ReadError);
    CHECK_THROWS_AS(read_answer("2[[1,0,0],[0,1,0],[0,0,1]]"), ReadError);
    CHECK(read_answer("[[1,0,0],[0,1,0],[0,0,1]]").latex ==
          "\\begin{pmatrix} 1 & 0 & 0 \\\\ 0 & 1 & 0 \\\\ 0 & 0 & 1 \\end{pmatrix}");
}

TEST_CASE("reader: a scalar factor in front of a bracket scales the quaternion") {
    check_quaternion("1/30 (2+3i-j-4k)", q(1, 15), q(1, 10), q(-1, 30), q(-2, 15));
    check_quaternion("(2+3i-j-4k)/30", q(1, 15), q(1, 10), q(-1, 30), q(-2, 15));
    check_quaternion("\\frac{1}{30}(2+3i-j-4k)", q(1, 15), q(1, 10), q(-1, 30), q(-2, 15));
    check_quaternion("\\frac{\\sqrt{2}}{2}(1+k)", sq(2) / 2, 0, 0, sq(2) / 2);
    check_complex("2(1+i)", 2, 2);
}

TEST_CASE("reader: products follow Hamilton's rules, and a/b is a times the inverse of b") {
    check_quaternion("ij", 0, 0, 0, 1);
    check_quaternion("ji", 0, 0, 0, -1);
    check_quaternion("jk", 0, 1, 0, 0);
    check_quaternion("ki", 0, 0, 1, 0);
    check_quaternion("ijk", -1, 0, 0, 0);
    check_quaternion("i*j*k", -1, 0, 0, 0);
    check_complex("i^2", -1, 0);
    check_quaternion("j^2", -1, 0, 0, 0);
    // (1+2i+3j+4k)(5-6i+7j-8k) by hand: w = 5+12-21+32, x = -6+10-24-28, y = 7+15-24+16, z = -8+20+14+18
    check_quaternion("(1+2i+3j+4k)(5-6i+7j-8k)", 28, -48, 14, 44);
    check_quaternion("(5-6i+7j-8k)(1+2i+3j+4k)", 28, 56, 30, -20);  // pq − qp = 2(v × v′)
    // i/j = i·j⁻¹ = i·(−j) = −k (j⁻¹·i would be +k)
    check_quaternion("i/j", 0, 0, 0, -1);
    check_quaternion("(1+i+j+k)^-1", q(1, 4), q(-1, 4), q(-1, 4), q(-1, 4));
    check_quaternion("(1+i+j+k)(1+i+j+k)^(-1)", 1, 0, 0, 0);
}

TEST_CASE("reader: complex numbers in the usual orders") {
    check_complex("-1 + i", -1, 1);
    check_complex("i - 1", -1, 1);
    check_complex("3 - 2i", 3, -2);
    check_complex("i", 0, 1);
    check_complex("(1+i)(1-i)", 2, 0);
    check_complex("1/(1+i)", q(1, 2), q(-1, 2));
    check_complex("(3+4i)/(1-2i)", -1, 2);
}

TEST_CASE("reader: the kind comes from the form: no unit is a scalar, only i complex, j or k a quaternion") {
    CHECK(read_answer("5").value.kind == Kind::scalar);
    CHECK(read_answer("i*i").value.kind == Kind::complex);
    CHECK(read_answer("k*k").value.kind == Kind::quaternion);
    CHECK(read_answer("2(1, 2, 3)").value.kind == Kind::quaternion);
}

TEST_CASE("reader: polar forms r(cos θ + i sin θ), r cis θ and r e^(iθ) keep r and θ as typed") {
    check_polar("3√2(cos(π/4) + i sin(π/4))", 3 * sq(2), Pi / 4);
    check_polar("3*sqrt(2)*cis(pi/4)", 3 * sq(2), Pi / 4);
    check_polar("3√2 e^(iπ/4)", 3 * sq(2), Pi / 4);
    check_polar("e^(i*pi/4)", 1, Pi / 4);
    check_polar("cos(π/3) + i sin(π/3)", 1, Pi / 3);
    check_polar("i sin(π/3) + cos(π/3)", 1, Pi / 3);
    check_polar("2(cos 45° + i sin 45°)", 2, Pi / 4);
    check_polar("2 cis 120deg", 2, 2 * Pi / 3);
    check_polar("e^{-i\\pi/4}", 1, -Pi / 4);
    check_polar("2e^(9iπ/4)", 2, 9 * Pi / 4);  // not reduced
    check_polar("\\sqrt{2}\\left(\\cos\\frac{\\pi}{4} + i\\sin\\frac{\\pi}{4}\\right)", sq(2), Pi / 4);
    check_polar("\\mathrm{cis}\\,\\frac{\\pi}{4}", 1, Pi / 4);
    check_polar("2\\operatorname{cis}(\\pi/4)", 2, Pi / 4);
    check_polar("√2·cis(π/4)", sq(2), Pi / 4);
    check_polar("1/2 cis(pi/6)", q(1, 2), Pi / 6);
}

TEST_CASE("reader: polar notations inside a larger expression evaluate to Cartesian values") {
    check_complex("1 + cis(pi/2)", 1, 1);
    check_complex("cis(pi/4)/2", sq(2) / 4, sq(2) / 4);
    check_complex("cos(π/3) + i sin(π/6)", q(1, 2), q(1, 2));  // different angles: no polar form
    CHECK(read_answer("e^(iπ)").value.kind == Kind::polar);  // alone, e^(iπ) is a polar form…
    check_complex("e^(iπ) + 0", -1, 0);                     // …in a sum, a Cartesian value
}

TEST_CASE("reader: angles in degrees, minutes and radians") {
    check_scalar("45°", Pi / 4);
    check_scalar("45deg", Pi / 4);
    check_scalar("45 deg", Pi / 4);
    check_scalar("120 degrees", 2 * Pi / 3);
    check_scalar("45^\\circ", Pi / 4);
    check_scalar("45^{\\circ}", Pi / 4);
    check_scalar("45\\degree", Pi / 4);
    check_scalar("22°30′", Pi / 8);
    check_scalar("22°30'", Pi / 8);
    check_scalar("22^\\circ 30'", Pi / 8);
    check_scalar("2pi/3", 2 * Pi / 3);
    check_scalar("2*pi/3", 2 * Pi / 3);
    check_scalar("π/4 rad", Pi / 4);
    CHECK_THROWS_AS(read_answer("30′"), ReadError);
}

TEST_CASE("reader: numbers: integers, fractions, decimals read exactly, roots, powers, pi") {
    check_scalar("0.333", q(333, 1000));
    check_scalar(".5", q(1, 2));
    check_scalar("sqrt(2)", sq(2));
    check_scalar("√2", sq(2));
    check_scalar("\\sqrt{3}", sq(3));
    check_scalar("\\sqrt2", sq(2));
    check_scalar("sqrt(18)", 3 * sq(2));
    check_scalar("2^(1/2)", sq(2));
    check_scalar("2^{1/2}", sq(2));
    check_scalar("8^(2/3)", 4);
    check_scalar("4^(-1/2)", q(1, 2));
    check_scalar("\\sqrt[3]{8}", 2);
    check_scalar("∛8", 2);
    check_scalar("∛-8", -2);
    check_scalar("\\sqrt[4]{16}", 2);
    check_scalar("pi", Pi);
    check_scalar("π", Pi);
    check_scalar("\\pi", Pi);
    check_scalar("2²", 4);
    check_scalar("2⁻¹", q(1, 2));
    check_scalar("\\frac12", q(1, 2));
    check_scalar("\\dfrac{3}{4}", q(3, 4));
    check_scalar("123456789012345678901234567890", ex(numeric("123456789012345678901234567890")));
}

TEST_CASE("reader: trig of rational multiples of π is exact") {
    check_scalar("cos(pi/3)", q(1, 2));
    check_scalar("cos(π/12)", (sq(6) + sq(2)) / 4);
    check_scalar("sin(π/12)", (sq(6) - sq(2)) / 4);
    check_scalar("\\cos\\frac{\\pi}{3}", q(1, 2));
    check_scalar("sin 30°", q(1, 2));
    check_scalar("tan(pi/3)", sq(3));
    check_scalar("atan(1)", Pi / 4);
    check_scalar("arctan(sqrt(3))", Pi / 3);
    check_scalar("atan(2 - √3)", Pi / 12);
    check_scalar("tan^{-1}(1)", Pi / 4);
    check_scalar("cos²(π/4)", q(1, 2));
    check_scalar("cos(atan(2))", sq(5) / 5);
    CHECK_THROWS_AS(read_answer("tan(pi/2)"), ReadError);
    CHECK_THROWS_AS(read_answer("sin^{-1}(1)"), ReadError);
}

TEST_CASE("reader: the exponential of a quaternion") {
    check_scalar("e^0", 1);
    check_scalar("e", GiNaC::exp(ex(1)));
    check_quaternion("exp(j*pi/2)", 0, 0, 1, 0);
    check_quaternion("e^((i+j+k)π/(3√3))", q(1, 2), q(1, 2), q(1, 2), q(1, 2));
    check_complex("2 e^(iπ/2) + 1", 1, 2);
}

TEST_CASE("reader: implicit multiplication") {
    check_scalar("2sqrt(3)", 2 * sq(3));
    check_scalar("3√2", 3 * sq(2));
    check_complex("2i", 0, 2);
    check_complex("2 i", 0, 2);
    check_scalar("2pi", 2 * Pi);
    check_scalar("(2)(3)", 6);
    check_scalar("2(3)", 6);
    check_scalar("6/2(1+2)", 9);  // implicit product = '*', left to right: (6/2)·3
}

TEST_CASE("reader: ambiguous input is read as docs/NOTATION.md says, and echoed with its grouping") {
    check_complex("1/2i", 0, q(1, 2));
    check_plain("1/2i", "(1/2)*i");
    CHECK(read_answer("1/2i").latex == "\\frac{1}{2}i");
    check_complex("√3i", 0, sq(3));
    check_plain("√3i", "sqrt(3)*i");
    check_scalar("cos π/3", q(1, 2));
    check_plain("cos π/3", "cos(pi/3)");
    check_scalar("cos(π)/3", q(-1, 3));
    check_scalar("sin π/6 cos π/6", sq(3) / 4);  // a function name ends the argument of the one before
    check_complex("-i^2", 1, 0);
    check_plain("-i^2", "-(i^2)");
    check_scalar("2^3^2", 512);
    check_plain("2^3^2", "2^(3^2)");
    check_scalar("-2^2", -4);
    check_scalar("2^-1", q(1, 2));
    check_plain("2^-1", "2^(-1)");
    check_plain("1/30 (2+3i-j-4k)", "(1/30)*(2 + 3*i - j - 4*k)");
    check_plain("3√2 e^(iπ/4)", "3*sqrt(2)*e^((i*pi)/4)");
    check_plain("2+13*i+8*j+13*k", "2 + 13*i + 8*j + 13*k");
    check_plain("6/2(1+2)", "(6/2)*(1 + 2)");
    check_plain("22°30′", "(22 + 30/60)deg");
    check_plain("\\sqrt[3]{8}", "8^(1/3)");
    check_scalar("2^1/2", 1);
    check_plain("2^1/2", "(2^1)/2");
    check_plain("e^iπ/4", "(e^i*pi)/4");
    CHECK_THROWS_AS(read_answer("2 3"), ReadError);
    CHECK(error_message("2 3").find("two numbers side by side") != std::string::npos);
    CHECK_THROWS_AS(read_answer("(1+i)2"), ReadError);
}

TEST_CASE("reader: LaTeX notation") {
    check_quaternion("\\left( 1 + i \\right)\\cdot j", 0, 0, 1, 1);
    check_scalar("2 \\times 3", 6);
    check_scalar("2 \\cdot 3", 6);
    check_scalar("{2+1}\\cdot 2", 6);
    check_scalar("3\\left[ 1 + 2 \\right]", 9);
    check_scalar("2^{3}", 8);
    check_scalar("3\\,\\sqrt{2}", 3 * sq(2));
    check_complex("\\mathrm{i}", 0, 1);
    check_complex("e^{i\\pi}+1", 0, 0);
    check_scalar("\\tfrac{\\pi}{2}", Pi / 2);
    check_scalar("$\\frac{1}{2}$", q(1, 2));
    CHECK(read_answer("\\frac{1}{30}(2+3i-j-4k)").latex == "\\frac{1}{30}\\left(2 + 3i - j - 4k\\right)");
    CHECK_THROWS_AS(read_answer("\\foo{2}"), ReadError);
    CHECK_THROWS_AS(read_answer("\\frac{1}"), ReadError);
}

TEST_CASE("reader: Unicode notation") {
    check_complex("3 − 2i", 3, -2);  // U+2212
    check_complex("3 – 2i", 3, -2);  // en dash
    check_scalar("2·3", 6);
    check_complex("2×i", 0, 2);
    check_scalar("√2", sq(2));
    check_scalar("π/2", Pi / 2);
    check_scalar("90°", Pi / 2);
    check_scalar("2\u00A0+\u00A03", 5);  // no-break spaces
    check_complex("i²", -1, 0);
}

TEST_CASE("reader: decimals record the fewest significant figures and the largest half unit") {
    Reading r = read_answer("A' = (1.366, 0.366, 0)");
    CHECK(r.decimals.any);
    CHECK(r.decimals.min_significant == 3);
    CHECK(r.decimals.half_unit == numeric(1, 2000));

    r = read_answer("1.366");
    CHECK(r.decimals.min_significant == 4);
    CHECK(r.decimals.half_unit == numeric(1, 2000));

    r = read_answer("0.05 + 2.0i");
    CHECK(r.decimals.min_significant == 1);
    CHECK(r.decimals.half_unit == numeric(1, 20));  // from 2.0

    r = read_answer("10.50");
    CHECK(r.decimals.min_significant == 4);
    CHECK(r.decimals.half_unit == numeric(1, 200));

    r = read_answer("(3, 1, 2)");
    CHECK_FALSE(r.decimals.any);
    check_scalar("2.0", 2);
}

TEST_CASE("reader: errors name the column where reading stopped") {
    CHECK(error_column("2 3") == 3);
    CHECK(error_column("2 + )") == 5);
    CHECK(error_message("2 + )") ==
          "at column 5: expected a number, a bracket or a unit (i, j, k) after '+', found ')'");
    CHECK(error_column("(1+2") == 5);
    CHECK(error_column("1,5") == 2);
    CHECK(error_column("2x") == 2);
    CHECK(error_column("π + θ") == 5);  // columns count code points, not bytes
    CHECK(error_column("1 + 2 = 3") == 7);
    CHECK(error_column("1/0") == 2);
    CHECK(error_column("sqrt(1-5)") == 1);
    CHECK(error_column("(1]") == 3);
    CHECK(error_column("") == 1);
    CHECK(error_column("   ") != 0);
    CHECK(error_column("2^(1/13)") == 4);
}

TEST_CASE("reader: values outside the reals or the bounds are errors, not results") {
    CHECK_THROWS_AS(read_answer("sqrt(1-5)"), ReadError);  // negative, but not written as a negative
    CHECK_THROWS_AS(read_answer("\\sqrt[4]{-16}"), ReadError);
    CHECK_THROWS_AS(read_answer("(-8)^(1/3)"), ReadError);
    CHECK_THROWS_AS(read_answer("(1+2i)^(1/3)"), ReadError);  // Arg(1+2i) is no rational multiple of π
    CHECK_THROWS_AS(read_answer("(1+j)^(1/2)"), ReadError);   // quaternions: no principal root here
    CHECK_THROWS_AS(read_answer("2^pi"), ReadError);
    CHECK_THROWS_AS(read_answer("cos(i)"), ReadError);
    CHECK_THROWS_AS(read_answer("0^0"), ReadError);
    CHECK_THROWS_AS(read_answer("0^-1"), ReadError);
    CHECK_THROWS_AS(read_answer("1/(1-1)"), ReadError);
    CHECK_THROWS_AS(read_answer("(1+i)/(i-i)"), ReadError);
    CHECK_THROWS_AS(read_answer("2^(1/13)"), ReadError);
    CHECK_THROWS_AS(read_answer("\\sqrt[13]{2}"), ReadError);
    CHECK_THROWS_AS(read_answer("sqrt(99999999977)"), ReadError);
    CHECK_THROWS_AS(read_answer("|3+4i|"), ReadError);
    CHECK_THROWS_AS(read_answer("x + 1"), ReadError);
}

TEST_CASE("reader: hostile input ends in a ReadError quickly") {
    const std::vector<std::string> hostile = {
        "10^10^10",
        "2^99999999999",
        std::string(10000, '(') + "1" + std::string(10000, ')'),
        std::string(1000000, '7'),
        std::string("2+\xC3"),
        std::string("\xFF\xFE"),
        std::string("\xED\xA0\x80"),  // a UTF-16 surrogate
        std::string("\xC0\xAF"),      // an overlong '/'
        std::string("1\0" "2", 3),
        std::string("1+\x01"),
        std::string("1\x7F"),
        std::string("1\x1B[31m"),
        std::string(31, '9'),
        "(10^30)^64",
        "2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64*2^64",
        "(1+√2+√3+√5+√7+√11+√13)^64",
        "(√(2+√3)+√(3+√5)+√(5+√7)+√(7+√11))^64",
        "1/(√2+√3+√5+√7+√11+√13+√17)",
        "cos(atan(123456789012345678901234567890))",
        std::string(41, '(') + "1" + std::string(41, ')'),
        "1" + [] { std::string s; for (int n = 0; n < 450; ++n) s += "+1"; return s; }(),
        "2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2^2",
    };
    for (const std::string& h : hostile) {
        INFO("hostile input starting: ", h.substr(0, 40));
        const auto t0 = std::chrono::steady_clock::now();
        CHECK_THROWS_AS(read_answer(h), ReadError);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        CHECK(ms < 1000.0);  // a hang guard: a millisecond or two on an idle machine, measured by bench/
    }
    CHECK(error_column(std::string(1000000, '7')) == 1001);
    CHECK(error_column(std::string("2+\xC3")) == 3);
    CHECK(error_column(std::string("1\0" "2", 3)) == 2);
    ReadLimits deep;
    deep.max_length = 100000;
    CHECK(error_column(std::string(10000, '(') + "1" + std::string(10000, ')'), deep) == 41);
}

TEST_CASE("reader: every bound of ReadLimits is enforced") {
    ReadLimits small;
    small.max_length = 10;
    CHECK_THROWS_AS(read_answer("1+1+1+1+1+1", small), ReadError);
    CHECK_NOTHROW(read_answer("1+1+1+1+1", small));

    small = {};
    small.max_depth = 2;
    CHECK_NOTHROW(read_answer("((1))", small));
    CHECK_THROWS_AS(read_answer("(((1)))", small), ReadError);

    small = {};
    small.max_digits = 3;
    CHECK_NOTHROW(read_answer("1.23", small));
    CHECK_THROWS_AS(read_answer("1.234", small), ReadError);

    small = {};
    small.max_exponent = 3;
    CHECK_NOTHROW(read_answer("2^3", small));
    CHECK_THROWS_AS(read_answer("2^4", small), ReadError);
    CHECK_THROWS_AS(read_answer("i^-4", small), ReadError);

    small = {};
    small.max_root_index = 2;
    CHECK_NOTHROW(read_answer("2^(1/2)", small));
    CHECK_THROWS_AS(read_answer("8^(1/3)", small), ReadError);
    CHECK_THROWS_AS(read_answer("\\sqrt[3]{8}", small), ReadError);

    small = {};
    small.max_number_bits = 64;
    CHECK_NOTHROW(read_answer("2^30", small));
    CHECK_THROWS_AS(read_answer("2^40*2^40", small), ReadError);

    small = {};
    small.max_nodes = 5;
    CHECK_NOTHROW(read_answer("1+2", small));
    CHECK_THROWS_AS(read_answer("1+2+3+4", small), ReadError);
}

TEST_CASE("reader: the fixed bounds of ReaderBounds hold at their edges, and the messages print them") {
    using reading::ReaderBounds;
    const auto names = [](const std::string& text, const std::string& bound) {
        INFO("answer: ", text, ", bound: ", bound);
        const std::string m = error_message(text);
        CHECK(m.find(bound) != std::string::npos);
    };
    const std::string ten = std::to_string(ReaderBounds::max_ten_exponent);
    const std::string past_ten = std::to_string(ReaderBounds::max_ten_exponent + 1);
    CHECK_NOTHROW(read_answer("1e" + ten));
    names("1e" + past_ten, "above " + ten);
    CHECK_NOTHROW(read_answer("10^" + ten));
    names("10^" + past_ten, "at most " + ten);
    const std::size_t digits = ReaderBounds::max_ten_exponent_digits;
    CHECK_NOTHROW(read_answer("1e" + std::string(digits - 1, '0') + "1"));
    names("1e" + std::string(digits, '0') + "1", "more than " + std::to_string(digits) + " digits");

    const std::uint64_t radicand = ReaderBounds::max_radicand;
    CHECK_NOTHROW(read_answer("sqrt(" + std::to_string(radicand) + ")"));
    names("sqrt(" + std::to_string(radicand + 1) + ")", "beyond 10^" + std::to_string(ReaderBounds::max_radicand_ten_power));

    CHECK_NOTHROW(read_answer("1/(sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7))"));
    names("1/(sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7)+sqrt(11))",
          "more than " + std::to_string(ReaderBounds::max_divisor_radicals) + " different roots");

    const std::string exp = std::to_string(ReaderBounds::max_exp_argument);
    CHECK_NOTHROW(read_answer("e^" + exp));
    names("e^" + std::to_string(ReaderBounds::max_exp_argument + 1), "beyond ±" + exp);

    // products of sums spend the work bound (a bound, not the student's fault: resource_bound)
    const std::string sum = "(1+sqrt(2)+sqrt(3)+sqrt(5))";
    std::string product = sum;
    for (int n = 0; n < 20; ++n) product += "*" + sum;
    names(product, "products that grow too large");
    try {
        read_answer(product);
    } catch (const ReadError& e) {
        CHECK(e.resource_bound());
    }
    // scaling by a rational expands nothing and spends nothing: 60 decimal factors on a sum of
    // four cosines (8 × 4 a product if it were counted) read, and exactly
    std::string scaled = "(cos(pi/9) + sin(pi/9) + cos(2*pi/9) + sin(2*pi/9))";
    for (int n = 0; n < 60; ++n) scaled = "0.5*" + scaled + "*2";
    const ex v = read_answer(scaled).value.components[0];
    CHECK(same(v, cos(Pi / 9) + sin(Pi / 9) + cos(2 * Pi / 9) + sin(2 * Pi / 9)));
}

TEST_CASE("reader: random input throws nothing but ReadError") {
    std::mt19937 rng(2026);
    const std::vector<std::string> pieces = {
        "1", "2", "0", ".5", "3.25", "i", "j", "k", "pi", "π", "e", "+", "-", "−", "*", "·", "/", "^",
        "(", ")", "[", "]", "{", "}", ",", "sqrt", "√", "∛", "cos", "sin", "tan", "atan", "cis", "exp",
        "°", "deg", "′", "'", "\\frac", "\\sqrt", "\\left(", "\\right)", "\\cdot", "^\\circ", "²", "⁻¹",
        " ", "A' =", "\\mathrm{cis}", "x", "\xFF", "\x01", "10^", "0^", "/0", "\\", "=", "|",
    };
    int read = 0, rejected = 0;
    for (int n = 0; n < 3000; ++n) {
        std::string s;
        const int len = 1 + int(rng() % 12);
        for (int m = 0; m < len; ++m) s += pieces[rng() % pieces.size()];
        try {
            read_answer(s);
            ++read;
        } catch (const ReadError&) {
            ++rejected;
        } catch (const std::exception& e) {
            FAIL("a non-ReadError exception for '", s, "': ", e.what());
        } catch (...) {
            FAIL("an unknown exception for '", s, "'");
        }
    }
    CHECK(read + rejected == 3000);
    CHECK(read > 0);
}

TEST_CASE("reader: second edition notations: scientific notation, acos and asin, an angle after i, roots to 12") {
    CHECK(same(read_answer("5.1e-2").value.components[0], numeric(51, 1000)));
    CHECK(read_answer("5.1e-2").decimals.any);
    CHECK(same(read_answer("1.2345E82").value.components[0], numeric(12345) * numeric(10).power(78)));
    CHECK(same(read_answer("1.2345*10^82").value.components[0], numeric(12345) * numeric(10).power(78)));
    CHECK(same(read_answer("acos(1/2)").value.components[0], Pi / 3));
    CHECK(same(read_answer("arcsin(1)").value.components[0], Pi / 2));
    CHECK_THROWS_AS(read_answer("acos(2)"), ReadError);
    const Reading polar = read_answer("4 e^(i 90°)");
    CHECK(polar.value.kind == Kind::polar);
    CHECK(same(polar.value.components[1], Pi / 2));
    CHECK(same(read_answer("64^(1/6)").value.components[0], 2));
    // the square root of a written negative is imaginary
    const Reading root = read_answer("sqrt(-4)");
    CHECK(root.value.kind == Kind::complex);
    CHECK(same(root.value.components[0], 0));
    CHECK(same(root.value.components[1], 2));
    CHECK(read_answer("√-1").value.kind == Kind::complex);
    // a complex root by its principal value: (4 + 4√3 i)^(1/5) = 8^(1/5) cis(π/15)
    const Reading croot = read_answer("i^(1/2)");
    CHECK(croot.value.kind == Kind::complex);
    CHECK(same(croot.value.components[0], sqrt(ex(2)) / 2));
    CHECK(same(croot.value.components[1], sqrt(ex(2)) / 2));
    // Euler's e is still e after a number
    CHECK(read_answer("2e").plain == "2*e");
}

TEST_CASE("reader: an unknown word is named whole, even when it starts with i, j or k (regression: 'idk' read as i·'dk')") {
    auto message = [](const std::string& text) {
        try {
            read_answer(text);
        } catch (const ReadError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    CHECK(message("idk").find("unknown name 'idk'") != std::string::npos);
    CHECK(error_column("idk") == 1);
    CHECK(error_column("2 + idk") == 5);
    CHECK(message("jump").find("unknown name 'jump'") != std::string::npos);
    CHECK_NOTHROW(read_answer("ijk"));  // units written together still multiply
}
