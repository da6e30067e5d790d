// A course's roster at later starts: late students added without changing anyone's variant;
// a removed or renamed student refused.
#include "server_fixture.h"

#include "generator/sheet.h"

using hamilton::test::kServeRoster;
using hamilton::test::kServeSpec;
using namespace hamilton;

namespace {

/// Each student's exercises as the page shows them: statement and question ids.
std::map<std::string, std::string> statements(const server::Course& c) {
    std::map<std::string, std::string> out;
    for (const server::StudentRecord& s : c.students())
        for (const server::CourseExercise& e : c.variant_of(s).exercises) out[s.id] += e.id + ": " + e.statement_latex + "\n";
    return out;
}

const std::string kLateRoster = std::string(kServeRoster) + "s0,Aaron Early-Alphabet\r\ns4,Dee\r\n";

}  // namespace

TEST_CASE("course: a later start whose roster adds students adds them, and no one else's variant changes") {
    const auto dir = hamilton::test::scratch("course", "late");
    const SheetSpec spec = parse_spec(kServeSpec, "spec.yaml");
    std::map<std::string, std::string> before;
    std::vector<server::StudentRecord> records;
    {
        auto db = server::open_sqlite_storage((dir / "course.db").string());
        std::optional<server::FreshLinks> fresh;
        auto c = server::Course::open(spec, parse_roster(kServeRoster, "roster.csv"), *db, "course.db", fresh);
        REQUIRE(fresh);
        CHECK_FALSE(fresh->late);
        before = statements(*c);
        records = c->students();
    }
    // the late students come first and last in the file; the order of a roster does not matter
    const std::string roster = "student,name\r\ns0,Aaron Early-Alphabet\r\ns3,Cy\r\ns1,Ada Lovelace\r\ns2,Bob <b>Bold</b>\r\ns4,Dee\r\n";
    auto db = server::open_sqlite_storage((dir / "course.db").string());
    std::optional<server::FreshLinks> fresh;
    auto c = server::Course::open(spec, parse_roster(roster, "roster.csv"), *db, "course.db", fresh);
    REQUIRE(fresh);
    CHECK(fresh->late);
    CHECK(fresh->teacher.empty());
    REQUIRE(fresh->students.size() == 2);
    CHECK(fresh->students[0].first.id == "s0");
    CHECK(fresh->students[1].first.id == "s4");
    // the students the course had keep their places, variants, tokens and exercises; the late ones follow
    const std::vector<server::StudentRecord> now = c->students();
    REQUIRE(now.size() == 5);
    for (std::size_t i = 0; i < records.size(); ++i) {
        CHECK(now[i].id == records[i].id);
        CHECK(now[i].variant == records[i].variant);
        CHECK(now[i].token == records[i].token);
    }
    CHECK(now[3].id == "s0");
    CHECK(now[3].variant == 4);
    CHECK(now[4].id == "s4");
    const auto after = statements(*c);
    for (const auto& [id, text] : before) CHECK(after.at(id) == text);
    // a late student's variant is the one a course made with them from the start would give
    // them: drawn from the seed and their id alone
    const Sheet alone = build_sheet(spec, parse_roster("student,name\ns4,Dee\n", "r.csv"));
    CHECK(after.at("s4").find(alone.variants[0].exercises[2].solution.statement.latex) != std::string::npos);
    CHECK(db->students().size() == 5);

    // the next start with the same roster adds no one
    std::optional<server::FreshLinks> again;
    auto c2 = server::Course::open(spec, parse_roster(roster, "roster.csv"), *db, "course.db", again);
    CHECK_FALSE(again);
    CHECK(c2->students().size() == 5);
}

TEST_CASE("course: a roster that drops or renames a student of the course is refused, and nothing is added") {
    const auto dir = hamilton::test::scratch("course", "refused");
    const SheetSpec spec = parse_spec(kServeSpec, "spec.yaml");
    auto db = server::open_sqlite_storage((dir / "course.db").string());
    std::optional<server::FreshLinks> fresh;
    server::Course::open(spec, parse_roster(kServeRoster, "roster.csv"), *db, "course.db", fresh);
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"student,name\r\ns1,Ada Lovelace\r\ns3,Cy\r\ns4,Dee\r\n", "student s2, who is not in the roster"},
        {"student,name\r\ns1,Ada Lovelace\r\ns2,Bob\r\ns3,Cy\r\ns4,Dee\r\n", "student s2 is \"Bob <b>Bold</b>\" in the course and \"Bob\""},
    };
    for (const auto& [roster, why] : cases) {
        CAPTURE(roster);
        std::optional<server::FreshLinks> f;
        CHECK_THROWS_WITH_AS(server::Course::open(spec, parse_roster(roster, "roster.csv"), *db, "course.db", f),
                             doctest::Contains(why.c_str()), server::CourseError);
        CHECK(db->students().size() == 3);
    }
    // a changed spec with a late student: still the key's one-line error, and no one added
    std::string changed = kServeSpec;
    changed.replace(changed.find("4+2i+3j"), 7, "4+2i+5j");
    std::optional<server::FreshLinks> f;
    CHECK_THROWS_WITH_AS(server::Course::open(parse_spec(changed, "spec.yaml"), parse_roster(kLateRoster, "roster.csv"), *db,
                                              "course.db", f),
                         doctest::Contains("another spec or roster (the exercises of student s1 differ)"), server::CourseError);
    CHECK(db->students().size() == 3);
}
