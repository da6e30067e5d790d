// The SVG printer: well-formed, accessible, every label in Unicode, and the TikZ printer's
// coordinates for the same Drawing; and the LaTeX-to-Unicode reader behind its labels.
#include "families/family.h"
#include "generator/diagram.h"
#include "generator/svg_printer.h"
#include "generator/tikz_printer.h"
#include "generator/unicode_math.h"

#include "tests/test_support.h"

#include <pugixml.hpp>

#include <cmath>
#include <cstdio>
#include <regex>
#include <set>

using namespace hamilton;

namespace {

std::string num3(double v) {
    if (std::fabs(v) < 0.0005) v = 0;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    return buf;
}

std::string text_of(const pugi::xml_node& text) {
    std::string out;
    for (const pugi::xml_node& c : text.children())
        out += c.type() == pugi::node_pcdata ? c.value() : c.text().get();
    return out;
}

struct Parsed {
    pugi::xml_document doc;
    pugi::xml_node svg;
};

void parse(const std::string& svg, Parsed& p) {
    const pugi::xml_parse_result r = p.doc.load_buffer(svg.data(), svg.size());
    REQUIRE_MESSAGE(r, "not well-formed XML: " << r.description() << " at " << r.offset);
    p.svg = p.doc.child("svg");
    REQUIRE(p.svg);
}

}  // namespace

TEST_CASE("unicode math: the labels and captions the diagrams write") {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"z + w", "z + w"},
        {"\\bar z", "z\u0304"},
        {"z'", "z\u2032"},
        {"\\theta", "\u03b8"},
        {"120^\\circ", "120\u00b0"},
        {"90^\\circ\\ (1)", "90\u00b0 (1)"},
        {"w_{0}", "w\u2080"},
        {"z^{12}", "z\u00b9\u00b2"},
        {"\\vec n_1", "n\u20d7\u2081"},
        {"\\hat n", "n\u0302"},
        {"t = \\frac{1}{3}", "t = 1/3"},
        {"-\\frac{5\\pi}{6}", "\u22125\u03c0/6"},
        {"3\\sqrt{2}", "3\u221a2"},
        {"\\frac{\\sqrt{3}}{2} - \\frac{1}{2}i", "\u221a3/2 \u2212 (1/2)i"},
        {"-\\sqrt{6} - \\sqrt{2}i", "\u2212\u221a6 \u2212 \u221a2i"},
        {"\\frac{1 + \\sqrt{5}}{2}", "(1 + \u221a5)/2"},
        {"\\sqrt{x + 1}", "\u221a(x + 1)"},
        {"\\sqrt[3]{2}", "\u221b2"},
        {"P \\mapsto P'", "P \u21a6 P\u2032"},
        {"\\left(1, 1, 1\\right)", "(1, 1, 1)"},
        {"z^{ab}", "z^(ab)"},
        {"}{\\frac{1}", "1/"},  // broken input reads on, never throws
    };
    for (const auto& [latex, text] : cases) {
        CAPTURE(latex);
        CHECK(plain_text(unicode_math(latex)) == text);
    }
    // variables italic, numbers and π upright
    const std::vector<TextRun> runs = unicode_math("2\\pi r");
    REQUIRE(runs.size() == 2);
    CHECK(runs[0].text == "2\u03c0 ");
    CHECK_FALSE(runs[0].italic);
    CHECK(runs[1].text == "r");
    CHECK(runs[1].italic);
    const std::vector<TextRun> degrees = unicode_math("120^\\circ");
    REQUIRE(degrees.size() == 2);
    CHECK(degrees[1].text == "\u2218");
    CHECK(degrees[1].script == TextRun::Script::super);
    const std::vector<TextRun> w0 = unicode_math("w_{0}");
    REQUIRE(w0.size() == 2);
    CHECK(w0[1].script == TextRun::Script::sub);
    CHECK(plain_text(unicode_prose("Rotation by \\(120^\\circ\\) about \\(\\vec n = (1, 1, 1)\\)")) ==
          "Rotation by 120\u00b0 about n\u20d7 = (1, 1, 1)");
}

TEST_CASE("svg printer: a rotation's picture is well-formed XML, accessible, every label present, at the TikZ printer's coordinates") {
    const Solution s = find_family("rotation.point")->solve({{"point", "(1,2,3)"}, {"axis", "(1,1,1)"}, {"angle", "120deg"}});
    const Drawing d = diagram_drawing(s, DiagramMode::solution);
    REQUIRE_FALSE(d.empty());
    const std::string tikz = tikz_picture(d), svg = svg_picture(d);
    CHECK(tikz == diagram_latex(s, DiagramMode::solution));
    CHECK(svg == diagram_svg(s, DiagramMode::solution));
    Parsed p;
    parse(svg, p);

    // accessible: an image with a name that says what it shows
    CHECK(std::string(p.svg.attribute("role").value()) == "img");
    const std::string label = p.svg.attribute("aria-label").value();
    CHECK(label.rfind("Diagram: Rotation by 120\u00b0 about n\u20d7 = (1, 1, 1): P \u21a6 P\u2032", 0) == 0);
    CHECK(std::string(p.svg.child("title").text().get()) == label);
    CHECK(svg_caption(d) == "Rotation by 120\u00b0 about n\u20d7 = (1, 1, 1): P \u21a6 P\u2032");
    // nothing that could run or reach out, no style attribute (the page's CSP), no id to clash
    for (const char* bad : {"//script", "//style", "//foreignObject", "//*[@style]", "//*[@id]", "//*[@href]"})
        CHECK_MESSAGE(p.svg.select_nodes(bad).empty(), bad);

    // every label drawn once, in Unicode, centred in the box the Canvas placed it in
    const pugi::xpath_node_set labels = p.svg.select_nodes("g/text");
    REQUIRE(labels.size() == d.labels.size());
    // (drawn as TeX sets them: the prime and the degree's ∘ raised)
    std::set<std::string> want{"x", "y", "z", "P", "P\u2032", "n\u20d7", "120\u2218"};
    std::set<std::string> seen;
    for (std::size_t k = 0; k < d.labels.size(); ++k) {
        const pugi::xml_node t = labels[k].node();
        seen.insert(text_of(t));
        const Box& b = d.labels[k].box;
        CHECK(std::string(t.attribute("x").value()) == num3((b.x0 + b.x1) / 2));
        CHECK(std::string(t.attribute("y").value()) == num3(-(b.y0 + b.y1) / 2));
        // the TikZ node of the same label stands at the anchor of that box
        CHECK(tikz.find("at (" + num3(d.labels[k].at.x) + "," + num3(d.labels[k].at.y) + ") {\\(" + d.labels[k].math + "\\)}") !=
              std::string::npos);
    }
    CHECK(seen == want);

    // every dot where the TikZ picture puts it: (x, y) there is (x, −y) here
    std::set<std::string> tikz_dots, svg_dots;
    const std::regex dot(R"(\\fill(?:draw\[fill=white\])? \((-?[0-9.]+),(-?[0-9.]+)\) circle)");
    for (auto it = std::sregex_iterator(tikz.begin(), tikz.end(), dot); it != std::sregex_iterator(); ++it) {
        const double y = std::stod((*it)[2]);
        tikz_dots.insert((*it)[1].str() + " " + num3(-y));
    }
    for (const pugi::xpath_node& c : p.svg.select_nodes("circle"))
        svg_dots.insert(std::string(c.node().attribute("cx").value()) + " " + c.node().attribute("cy").value());
    CHECK(tikz_dots.size() >= 3);  // P, P', the centre of its path, the origin is no dot
    CHECK(svg_dots == tikz_dots);

    // the lines without a tip are the TikZ lines point for point
    const std::regex spoke(R"(\\draw\[densely dashed, thin\] \((-?[0-9.]+),(-?[0-9.]+)\) -- \((-?[0-9.]+),(-?[0-9.]+)\);)");
    std::set<std::string> tikz_spokes, svg_spokes;
    for (auto it = std::sregex_iterator(tikz.begin(), tikz.end(), spoke); it != std::sregex_iterator(); ++it)
        tikz_spokes.insert((*it)[1].str() + "," + num3(-std::stod((*it)[2])) + " " + (*it)[3].str() + "," +
                           num3(-std::stod((*it)[4])));
    for (const pugi::xpath_node& l : p.svg.select_nodes("polyline[@stroke-dasharray]"))
        if (std::string(l.node().attribute("points").value()).find(' ') == std::string(l.node().attribute("points").value()).rfind(' '))
            svg_spokes.insert(l.node().attribute("points").value());
    CHECK(tikz_spokes.size() == 2);
    for (const std::string& t : tikz_spokes) CHECK_MESSAGE(svg_spokes.count(t), t);
}

TEST_CASE("svg printer: an Argand diagram's axes, ticks and labels; no picture for a family without one") {
    const Solution s = find_family("complex.add")->solve({{"z", "3+i"}, {"w", "-1+2i"}});
    const Drawing d = diagram_drawing(s, DiagramMode::solution);
    Parsed p;
    parse(svg_picture(d), p);
    std::set<std::string> words;
    for (const pugi::xpath_node& t : p.svg.select_nodes("//text")) words.insert(text_of(t.node()));
    for (const char* w : {"Re", "Im", "z", "w", "z + w"}) CHECK_MESSAGE(words.count(w), w);
    int ticks = 0;
    for (const Shape& sh : d.shapes)
        if (const auto* t = std::get_if<FrameText>(&sh)) {
            ++ticks;
            CHECK_MESSAGE(words.count(plain_text(unicode_math(t->text))), t->text);
        }
    CHECK(ticks >= 3);  // some tick numbers and the origin's 0
    CHECK(std::string(p.svg.attribute("aria-label").value()).find("z = 3 + i, w = \u22121 + 2i") != std::string::npos);
    // the viewBox holds every label box
    double x, y, w, h;
    REQUIRE(std::sscanf(p.svg.attribute("viewBox").value(), "%lf %lf %lf %lf", &x, &y, &w, &h) == 4);
    for (const PlacedLabel& l : d.labels) {
        CHECK(l.box.x0 >= x);
        CHECK(l.box.x1 <= x + w);
        CHECK(-l.box.y1 >= y);
        CHECK(-l.box.y0 <= y + h);
    }
    CHECK(svg_picture(diagram_drawing(find_family("quaternion.product")->solve({{"p", "2+3i+k"}, {"q", "4+2i+3j"}}),
                                      DiagramMode::solution)) == "");
}
