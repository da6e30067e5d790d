// The `draw:` block: rules that keep every variant of an exercise of one kind of difficulty,
// each family's declared defaults, and the spec mistakes they can make.
#include "algebra/exact.h"
#include "algebra/reader.h"
#include "families/draw_rules.h"
#include "families/family.h"
#include "families/random.h"
#include "generator/sheet.h"
#include "generator/spec.h"

#include "tests/test_support.h"

#include <ginac/ginac.h>

#include <numeric>
#include <string>

using namespace hamilton;

namespace {

const std::string kHead = "title: Sheet\nseed: 11\nvariants: 40\nexercises:\n";

SpecError spec_error(const std::string& text) {
    try {
        (void)build_sheet(parse_spec(text, "spec.yaml"));
    } catch (const SpecError& e) {
        return e;
    }
    FAIL("no SpecError for:\n" << text);
    return SpecError("", 0, "", "");
}

/// The integer components of a drawn quaternion parameter "a + bi + cj + dk".
std::vector<long> integer_components(const std::string& text) {
    const Value q = read_answer(text).value;
    std::vector<long> out;
    for (const GiNaC::ex& c : q.components) {
        REQUIRE(GiNaC::is_a<GiNaC::numeric>(c));
        REQUIRE(GiNaC::ex_to<GiNaC::numeric>(c).is_integer());
        out.push_back(GiNaC::ex_to<GiNaC::numeric>(c).to_long());
    }
    return out;
}

}  // namespace

TEST_CASE("draw rules: the largest denominator of an answer, by hand") {
    using GiNaC::ex;
    using GiNaC::numeric;
    CHECK(largest_denominator(ex(7)) == 1);
    CHECK(largest_denominator(numeric(3, 504)) == 168);                          // 3/504 = 1/168
    CHECK(largest_denominator(GiNaC::sqrt(ex(2)) / 2) == 2);                      // the ½ of √ is no fraction
    CHECK(largest_denominator((1 + GiNaC::sqrt(ex(3))) / 4) == 4);
    CHECK(largest_denominator(GiNaC::Pi / 12) == 12);
    CHECK(largest_denominator(numeric(5, 7) + numeric(1, 9) * GiNaC::sqrt(ex(5))) == 9);
}

TEST_CASE("draw rules: a sheet's block goes over the family's defaults, rule by rule") {
    DrawRules family;
    family.on_axis = false;
    family.max_denominator = 60;
    DrawRules sheet;
    sheet.max_denominator = 30;
    const DrawRules both = family.overridden_by(sheet);
    CHECK(both.on_axis == false);
    CHECK(both.max_denominator == 30);
    CHECK_FALSE(both.max_answer_length);
    CHECK(both.describe() == "{on_axis: false, max_denominator: 30}");
    CHECK(DrawRules{}.describe() == "{}");
}

TEST_CASE("draw rules: every family's draws meet the rules it declares (300 seeds each)") {
    const unsigned long seed = hamilton::test::test_seed();
    int declared = 0;
    for (const Family* f : all_families()) {
        const DrawRules rules = f->draw_rules();
        if (rules.empty()) continue;
        ++declared;
        for (int n = 0; n < 300; ++n) {
            Rng rng(derive_seed(seed, n, f->name()));
            const Params p = f->draw(rng);
            CAPTURE(f->name());
            CAPTURE(p[0].second);
            const auto broken = broken_draw_rule(rules, *f, p, f->solve(p));
            CHECK_MESSAGE(!broken, (broken ? *broken : ""));
        }
    }
    CHECK(declared >= 12);  // ten complex families off the axes, complex.roots on them, quaternion.inverse
}

TEST_CASE("draw rules: max_denominator bounds quaternion.inverse's denominators in every variant") {
    const Sheet sheet = build_sheet(
        parse_spec(kHead + "  - {id: inv, family: quaternion.inverse, draw: {max_denominator: 30}}\n", "spec.yaml"));
    REQUIRE(sheet.variants.size() == 40);
    long largest = 0;
    for (const Variant& v : sheet.variants) {
        // q⁻¹ = q̄/|q|²: component c has the denominator |q|² / gcd(|q|², c), by integers alone
        const std::vector<long> q = integer_components(v.exercises[0].params[0].second);
        long n2 = 0;
        for (long c : q) n2 += c * c;
        for (long c : q) largest = std::max(largest, n2 / std::gcd(n2, c));
    }
    CHECK(largest <= 30);
    CHECK(largest > 10);  // the rule narrows the draw; it does not make it trivial
}

TEST_CASE("draw rules: on_axis false takes complex.roots off the axes; fixed parameters are never judged") {
    const Sheet off = build_sheet(
        parse_spec(kHead + "  - {id: r, family: complex.roots, draw: {on_axis: false}}\n", "spec.yaml"));
    for (const Variant& v : off.variants) {
        const Value z = read_answer(v.exercises[0].params[0].second).value;
        CAPTURE(v.exercises[0].params[0].second);
        CHECK_FALSE(canonical(z.components[0]).is_zero());
        CHECK_FALSE(canonical(z.components[1]).is_zero());
    }
    // the teacher asked for 4 itself: the family's default {on_axis: false} judges drawn values only
    const Sheet fixed = build_sheet(parse_spec(
        kHead + "  - {id: p, family: complex.rotate, params: {z: \"4\"}}\n", "spec.yaml"));
    for (const Variant& v : fixed.variants) CHECK(v.exercises[0].params[0].second == "4");
}

TEST_CASE("draw rules: max_answer_length keeps long answers out") {
    const Sheet sheet = build_sheet(
        parse_spec(kHead + "  - {id: d, family: complex.div, draw: {max_answer_length: 12}}\n", "spec.yaml"));
    for (const Variant& v : sheet.variants) {
        const std::string text = show(v.exercises[0].solution.answer()).text;
        CAPTURE(text);
        std::size_t chars = 0;
        for (unsigned char c : text) chars += (c & 0xC0) != 0x80;
        CHECK(chars <= 12);
    }
}

TEST_CASE("draw rules: mistakes in a draw block are one line naming the field") {
    SUBCASE("a misspelt rule gets a suggestion") {
        const SpecError e = spec_error(kHead + "  - {id: a, family: quaternion.inverse, draw: {max_denominater: 30}}\n");
        CHECK(e.field() == "exercises[0].draw.max_denominater");
        CHECK(e.reason().find("did you mean max_denominator?") != std::string::npos);
    }
    SUBCASE("a bound out of range") {
        CHECK(spec_error(kHead + "  - {id: a, family: quaternion.inverse, draw: {max_denominator: 0}}\n").field() ==
              "exercises[0].draw.max_denominator");
        CHECK(spec_error(kHead + "  - {id: a, family: quaternion.inverse, draw: {max_answer_length: -3}}\n").field() ==
              "exercises[0].draw.max_answer_length");
        // what is not a number at all is told the same range (it once said "a whole number ≥ 0")
        CHECK(spec_error(kHead + "  - {id: a, family: quaternion.inverse, draw: {max_denominator: x}}\n").reason() ==
              "\"x\" is not a whole number from 1 to 1000000");
        CHECK(spec_error(kHead + "  - {id: a, family: quaternion.inverse, draw: {max_denominator: 0}}\n").reason() ==
              "must be a whole number from 1 to 1000000");
    }
    SUBCASE("a rule the family cannot break") {
        const SpecError e = spec_error(kHead + "  - {id: a, family: quaternion.product, draw: {on_axis: false}}\n");
        CHECK(e.field() == "exercises[0].draw.on_axis");
        CHECK(e.reason() == "quaternion.product draws no complex number");
    }
    SUBCASE("nothing drawn") {
        const SpecError e = spec_error(kHead + "  - {id: a, family: complex.add, params: {z: 1+i, w: 2}, draw: {on_axis: false}}\n");
        CHECK(e.field() == "exercises[0].draw");
        CHECK(e.reason().find("nothing is drawn") != std::string::npos);
    }
    SUBCASE("rules no draw can meet") {
        const SpecError e = spec_error(kHead + "  - {id: a, family: quaternion.inverse, draw: {max_denominator: 1}}\n");
        CHECK(e.field() == "exercises[0].draw");
        CHECK(e.line() == 5);
        CHECK(e.reason().find("no draw of 64 meets the draw rules {max_denominator: 1}") == 0);
        CHECK(e.reason().find("loosen them") != std::string::npos);
    }
}
