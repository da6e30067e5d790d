// Fair variants (docs/SHEETS.md): 30 drawn variants of every family are the same work — one
// n for powers and roots, answers within longest ≤ 3 × shortest + 12 characters, denominators
// of one size — unless the teacher says otherwise in `draw:`.
#include "algebra/exact.h"
#include "families/draw_rules.h"
#include "families/family.h"
#include "generator/sheet.h"
#include "generator/spec.h"

#include "tests/test_support.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>

using namespace hamilton;

namespace {

std::string underscored(std::string_view name) {
    std::string s(name);
    std::replace(s.begin(), s.end(), '.', '_');
    return s;
}

/// A sheet that draws every family, nothing fixed.
std::string every_family_spec(unsigned long seed, int variants) {
    std::string s = "title: Every family\nseed: " + std::to_string(seed) + "\nvariants: " + std::to_string(variants) +
                    "\nexercises:\n";
    for (const Family* f : all_families()) s += "  - {id: x_" + underscored(f->name()) + ", family: " + std::string(f->name()) + "}\n";
    return s;
}

/// Characters of text, counted by hand: UTF-8 bytes that do not continue a character.
std::size_t characters(const std::string& text) {
    return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

struct Sizes {
    std::vector<long> lengths, denominators;
    std::set<std::string> ns;
};

/// Every exercise's sizes over the variants of `sheet`, by exercise id.
std::map<std::string, Sizes> sizes_of(const Sheet& sheet) {
    std::map<std::string, Sizes> out;
    for (const Variant& v : sheet.variants)
        for (const Exercise& e : v.exercises) {
            Sizes& s = out[sheet.spec_of(e).id];
            long length = 0, denominator = 1;
            for (const PartAnswer& a : e.solution.answers) {
                length += static_cast<long>(characters(show_answer(a).text));
                for (const GiNaC::ex& c : a.value.components) denominator = std::max(denominator, largest_denominator(canonical(c)));
            }
            s.lengths.push_back(length);
            s.denominators.push_back(denominator);
            for (const auto& [name, value] : e.params)
                if (name == "n") s.ns.insert(value);
        }
    return out;
}

bool balanced(const std::vector<long>& v) {
    return *std::max_element(v.begin(), v.end()) <= 3 * *std::min_element(v.begin(), v.end()) + 12;
}

void check_fair(const Sheet& sheet) {
    for (const auto& [id, s] : sizes_of(sheet)) {
        CAPTURE(id);
        CAPTURE(*std::min_element(s.lengths.begin(), s.lengths.end()));
        CAPTURE(*std::max_element(s.lengths.begin(), s.lengths.end()));
        CHECK(balanced(s.lengths));
        CHECK(balanced(s.denominators));
        CHECK(s.ns.size() <= 1);
    }
}

}  // namespace

TEST_CASE("fair variants: 30 drawn variants of every family keep the balance rule and one n") {
    const unsigned long seed = test::test_seed();
    for (unsigned long k = 0; k < 3; ++k) {
        CAPTURE(seed + k);
        const Sheet sheet = build_sheet(parse_spec(every_family_spec(seed + k, 30), "spec.yaml"));
        REQUIRE(sheet.variants.size() == 30);
        check_fair(sheet);
    }
}

TEST_CASE("fair variants: 30 students' personal sheets keep them too, and all share the one n") {
    std::vector<Student> roster;
    for (int k = 1; k <= 30; ++k) roster.push_back({"s" + std::to_string(1000 + k), "Student " + std::to_string(k), ""});
    const Sheet sheet = build_sheet(parse_spec(every_family_spec(5, 1), "spec.yaml"), roster);
    REQUIRE(sheet.variants.size() == 30);
    check_fair(sheet);
    // one more student changes nobody's sheet, the shared n included
    roster.push_back({"s9999", "Late Student", ""});
    const Sheet more = build_sheet(parse_spec(every_family_spec(5, 1), "spec.yaml"), roster);
    for (std::size_t v = 0; v < 30; ++v)
        for (std::size_t i = 0; i < sheet.variants[v].exercises.size(); ++i)
            CHECK(sheet.variants[v].exercises[i].params == more.variants[v].exercises[i].params);
}

TEST_CASE("fair variants: what the teacher's draw: block changes") {
    const std::string head = "title: T\nseed: 3\nvariants: 30\nexercises:\n";
    SUBCASE("n: [2, 6] draws the count of roots per variant, from that range") {
        const Sheet sheet = build_sheet(parse_spec(head + "  - {id: r, family: complex.roots, draw: {n: [2, 6]}}\n", "spec.yaml"));
        const Sizes s = sizes_of(sheet).at("r");
        CHECK(s.ns.size() >= 4);
        for (const std::string& n : s.ns) CHECK((n >= "2" && n <= "6"));
    }
    SUBCASE("balance: false gives the family's whole spread back (rotation.point's axis-aligned turns)") {
        const Sheet sheet = build_sheet(parse_spec(head + "  - {id: p, family: rotation.point, draw: {balance: false}}\n", "spec.yaml"));
        CHECK_FALSE(balanced(sizes_of(sheet).at("p").lengths));
        const Sheet fair = build_sheet(parse_spec(head + "  - {id: p, family: rotation.point}\n", "spec.yaml"));
        CHECK(balanced(sizes_of(fair).at("p").lengths));
    }
    SUBCASE("a fixed n is the teacher's: every variant has it") {
        const Sheet sheet = build_sheet(parse_spec(head + "  - {id: w, family: complex.power, params: {n: 7}}\n", "spec.yaml"));
        CHECK(sizes_of(sheet).at("w").ns == std::set<std::string>{"7"});
    }
}

TEST_CASE("fair variants: mistakes in n and balance are one line naming the field") {
    const std::string head = "title: T\nseed: 3\nvariants: 4\nexercises:\n";
    const auto error_of = [&](const std::string& exercise) -> std::string {
        try {
            (void)build_sheet(parse_spec(head + exercise, "spec.yaml"));
        } catch (const SpecError& e) {
            return e.field() + ": " + e.reason();
        }
        return "no error";
    };
    CHECK(error_of("  - {id: a, family: complex.add, draw: {n: [2, 4]}}\n") == "exercises[0].draw.n: complex.add draws no n for the whole exercise");
    CHECK(error_of("  - {id: a, family: complex.power, params: {n: 3}, draw: {n: [2, 4]}}\n") ==
          "exercises[0].draw.n: n is fixed in params; give either params.n or draw.n");
    CHECK(error_of("  - {id: a, family: complex.roots, draw: {n: [5, 3]}}\n") == "exercises[0].draw.n: the range [5, 3] is empty");
    CHECK(error_of("  - {id: a, family: complex.roots, draw: {n: [2, 40]}}\n") ==
          "exercises[0].draw.n: \"40\" is not a whole number from -12 to 12");
    CHECK(error_of("  - {id: a, family: complex.roots, draw: {n: [1, 4]}}\n").rfind("exercises[0].draw.n: cannot use \"1\" as the number of roots", 0) == 0);
    CHECK(error_of("  - {id: a, family: complex.roots, draw: {n: 4}}\n") ==
          "exercises[0].draw.n: expected a range of two whole numbers such as [3, 6]");
    CHECK(error_of("  - {id: a, family: rotation.point, draw: {balance: maybe}}\n") ==
          "exercises[0].draw.balance: \"maybe\" is neither true nor false");
}
