// The worked solution's diagram on the page: the SVG the generator's printer draws, with the solution.
#include "server_fixture.h"

#include "generator/diagram.h"
#include "generator/sheet.h"

#include <pugixml.hpp>

using hamilton::test::Browser;
using hamilton::test::json_of;
using hamilton::test::kServeRoster;
using hamilton::test::kServeSpec;
using hamilton::test::ServedCourse;
using namespace hamilton;
using nlohmann::json;

TEST_CASE("serve: the worked solution of an exercise with a figure carries its diagram as SVG, the one the generator draws") {
    ServedCourse c("solution-diagram");
    Browser b(c.port);
    b.login(c.student_path(0));
    // q3 (a drawn product z w, an Argand diagram): settled once both attempts are used
    CHECK(b.get("/api/solution/q3")->status == 403);
    REQUIRE(b.answer("q3", "0")->status == 200);
    REQUIRE(b.answer("q3", "1")->status == 200);
    const json sol = json_of(b.get("/api/solution/q3"));
    REQUIRE(sol.contains("diagram_svg"));
    const std::string svg = sol.at("diagram_svg").get<std::string>();
    pugi::xml_document doc;
    REQUIRE(doc.load_buffer(svg.data(), svg.size()));
    CHECK(std::string(doc.child("svg").attribute("role").value()) == "img");
    CHECK(std::string(doc.child("svg").attribute("aria-label").value()).rfind("Diagram: z = ", 0) == 0);
    CHECK(sol.at("diagram_caption_latex").get<std::string>().rfind("\\(z = ", 0) == 0);
    // the same picture the generator draws for this student's exercise
    const Sheet sheet = build_sheet(parse_spec(kServeSpec, "spec.yaml"), parse_roster(kServeRoster, "roster.csv"));
    CHECK(svg == diagram_svg(sheet.variants[0].exercises[2].solution, DiagramMode::solution));
    // the teacher sees the triangle's; a product of quaternions has none
    Browser t(c.port);
    t.login(c.teacher_path());
    const json tri = json_of(t.get("/api/solution/q2?student=s2"));
    CHECK(tri.at("diagram_svg").get<std::string>().find("<polygon") != std::string::npos);
    CHECK_FALSE(json_of(t.get("/api/solution/q1?student=s2")).contains("diagram_svg"));
}
