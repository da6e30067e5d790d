// The roster: a class list read strictly (every fault a one-line error with its line), and
// personal variants that depend on the seed and the student's id alone.
#include "common/roster.h"
#include "generator/sheet.h"
#include "generator/spec.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <string>

using namespace hamilton;

namespace {

std::string error_of(const std::string& csv) {
    try {
        parse_roster(csv, "R.csv");
    } catch (const RosterError& e) {
        return e.what();
    }
    return "";
}

const char* kSpec = R"(title: Roster test
seed: 11
exercises:
  - id: a
    family: complex.mul
  - id: b
    family: rotation.point
  - id: c
    family: rotation.slerp
)";

/// Each student's drawn params, as the key lists them.
std::map<std::string, std::string> params_by_student(const std::vector<Student>& roster) {
    const Sheet sheet = build_sheet(parse_spec(kSpec, "t.yaml"), roster);
    const auto key = key_json(sheet);
    std::map<std::string, std::string> out;
    for (const auto& s : key["students"]) {
        const long v = s["variant"].get<long>();
        out[s["student"].get<std::string>()] = key["variants"][static_cast<std::size_t>(v - 1)]["questions"].dump();
    }
    return out;
}

}  // namespace

TEST_CASE("roster: a spreadsheet's CSV with a BOM, CRLF, quoted commas, an email column and blank lines") {
    const auto r = parse_roster("\xEF\xBB\xBFname,student,email\r\n\"Lovelace, Ada\",s1,ada@example.org\r\n\r\nÉmile,s2,\r\n", "R.csv");
    REQUIRE(r.size() == 2);
    CHECK(r[0].id == "s1");
    CHECK(r[0].name == "Lovelace, Ada");
    CHECK(r[0].email == "ada@example.org");
    CHECK(r[1].name == "Émile");
}

TEST_CASE("roster: every fault names the file and the line") {
    CHECK(error_of("student,name\ns1,A\ns2,B\ns1,C\n") == "R.csv:4: duplicate student id \"s1\" (first on line 2)");
    CHECK(error_of("student,name\n,A\n") == "R.csv:2: the student id is empty");
    CHECK(error_of("student,name\ns1,A,extra\n") == "R.csv:2: expected 2 cells, found 3");
    CHECK(error_of("id,name\ns1,A\n") == "R.csv:1: unknown column \"id\" in the header; expected student,name[,email]");
    CHECK(error_of("student\ns1\n") == "R.csv:1: the header must have the columns student and name (and optionally email)");
    CHECK(error_of("student,name\n") == "R.csv:1: the roster lists no students");
    CHECK(error_of("") == "R.csv:1: the roster is empty: expected a header student,name");
    CHECK(error_of("student,name\ns1,\"A\xff\"\n") == "R.csv:2: the row is not valid UTF-8");
    // a quoted cell spanning lines still reports the line its row began on
    CHECK(error_of("student,name,email\ns1,A,\"x\ny\"\ns1,C,\n") == "R.csv:4: duplicate student id \"s1\" (first on line 2)");
    CHECK(error_of("student,name\ns1,\"A\nB\"\n") == "R.csv:2: the name has a control character");
    std::string big = "student,name\n";
    for (int k = 0; k <= 2000; ++k) big += "s" + std::to_string(k) + ",N\n";
    CHECK(error_of(big) == "R.csv:2002: more than 2000 students; split the class into several rosters");
}

TEST_CASE("roster: a student's sheet depends on the seed and their id, not on who else is in the class") {
    const auto two = params_by_student({{"s1", "A", ""}, {"s2", "B", ""}});
    const auto four = params_by_student({{"s0", "Z", ""}, {"s1", "A", ""}, {"late", "L", ""}, {"s2", "B", ""}});
    CHECK(two.at("s1") == four.at("s1"));
    CHECK(two.at("s2") == four.at("s2"));
    CHECK(four.at("s0") != four.at("s1"));  // and different students get different sheets
    const Sheet sheet = build_sheet(parse_spec(kSpec, "t.yaml"), {{"s1", "Ada", ""}, {"s2", "Bo", "bo@uni.example"}});
    CHECK(sheet.spec.variants == 2);
    const auto key = key_json(sheet);
    CHECK(key["students"][1]["name"] == "Bo");
    CHECK(key["students"][1]["variant"] == 2);
    // the roster's email goes into the key (for the gradebook), only where there is one
    CHECK(key["students"][1]["email"] == "bo@uni.example");
    CHECK_FALSE(key["students"][0].contains("email"));
}
