// Shared pictures: which recur, the copies that place them, and PDFs that look the same with
// and without them (every page rendered and compared pixel by pixel).
#include "generator/pdf.h"
#include "generator/shared_pictures.h"
#include "generator/sheet.h"
#include "generator/spec.h"

#include "tests/binary_runner.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

using namespace hamilton;
namespace fs = std::filesystem;

namespace {

const std::string kPreamble = "\\documentclass{article}\n\\usepackage{tikz}\n\\csname endofdump\\endcsname\n\\begin{document}\n";
const std::string kLine = "\\begin{tikzpicture}\n\\draw (0,0) -- (1,1);\n\\end{tikzpicture}";
const std::string kCircle = "\\begin{tikzpicture}\\draw (0,0) circle (1);\\end{tikzpicture}";
const std::string kPage = "\\begin{tikzpicture}\\node {\\thepage};\\end{tikzpicture}";
const std::string kTheta = "\\begin{tikzpicture}\\node {$\\theta$};\\end{tikzpicture}";

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

/// One page rendered by pdftoppm: width, height, RGB bytes.
struct Raster {
    int width = 0, height = 0;
    std::string rgb;
};

/// Every page of `pdf` at `dpi` (pdftoppm's PPM), in order.
std::vector<Raster> render(const fs::path& pdf, int dpi) {
    const fs::path out = pdf.parent_path() / ("render-" + pdf.stem().string());
    fs::remove_all(out);
    fs::create_directories(out);
    const std::string cmd = "pdftoppm -r " + std::to_string(dpi) + " '" + pdf.string() + "' '" + (out / "p").string() + "'";
    REQUIRE_MESSAGE(std::system(cmd.c_str()) == 0, cmd);
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(out)) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::vector<Raster> pages;
    for (const fs::path& f : files) {
        const std::string data = hamilton::test::slurp(f);
        // "P6\n<width> <height>\n255\n" and the bytes
        Raster r;
        char magic[3] = {};
        int maxval = 0, used = 0;
        REQUIRE(std::sscanf(data.c_str(), "%2s %d %d %d%n", magic, &r.width, &r.height, &maxval, &used) == 4);
        REQUIRE(std::string(magic) == "P6");
        r.rgb = data.substr(static_cast<std::size_t>(used) + 1);
        REQUIRE(r.rgb.size() == static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height) * 3);
        pages.push_back(std::move(r));
    }
    return pages;
}

/// Pixels of two same-sized pages that differ by more than an edge's anti-aliasing (a
/// channel by over 64 of 255): a glyph or a line in another place, not the same drawing
/// at a sub-pixel offset.
long strong_differences(const Raster& a, const Raster& b) {
    long n = 0;
    for (std::size_t k = 0; k + 2 < a.rgb.size(); k += 3)
        for (std::size_t c = 0; c < 3; ++c)
            if (std::abs(static_cast<unsigned char>(a.rgb[k + c]) - static_cast<unsigned char>(b.rgb[k + c])) > 64) {
                ++n;
                break;
            }
    return n;
}

/// Builds `files` (name → text) in `dir`/shared and `dir`/inline, with and without shared
/// pictures, and checks that every page of every PDF looks the same; the shared build's report.
PdfReport build_both_and_compare(const fs::path& dir, const std::vector<std::pair<std::string, std::string>>& files, int dpi) {
    std::vector<std::string> names;
    for (const char* sub : {"shared", "inline"}) {
        fs::create_directories(dir / sub);
        for (const auto& [name, text] : files) hamilton::test::spit(dir / sub / name, text);
    }
    for (const auto& f : files) names.push_back(f.first);
    PdfOptions off;
    off.share_pictures = false;
    const PdfReport shared = build_pdfs(dir / "shared", names);
    const PdfReport plain = build_pdfs(dir / "inline", names, off);
    for (const PdfFailure& f : shared.failures) FAIL_CHECK(f.file << ": " << f.error);
    for (const PdfWarning& w : shared.warnings) FAIL_CHECK(w.file << ": " << w.message);
    REQUIRE(shared.built.size() == files.size());
    REQUIRE(plain.built.size() == files.size());
    CHECK(plain.shared_pictures == 0);
    for (const std::string& pdf : shared.built) {
        const std::vector<Raster> a = render(dir / "shared" / pdf, dpi), b = render(dir / "inline" / pdf, dpi);
        REQUIRE_MESSAGE(a.size() == b.size(), pdf << ": the pages are not as many");
        for (std::size_t p = 0; p < a.size(); ++p) {
            REQUIRE(a[p].rgb.size() == b[p].rgb.size());
            // a picture drawn from the shared PDF and the same picture inline can rasterize an
            // arrow tip a pixel apart at some sub-pixel offsets (9 pixels at 60 dpi, seen);
            // a label or a line moved is dozens to hundreds
            CHECK_MESSAGE(strong_differences(a[p], b[p]) <= 12, pdf << " page " << p + 1 << " differs");
        }
    }
    return shared;
}

std::size_t occurrences(const std::string& text, const std::string& word) {
    std::size_t n = 0;
    for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
    return n;
}

}  // namespace

TEST_CASE("shared pictures: a file's kind is its template") {
    CHECK(file_kind("solutions-12.tex") == "solutions");
    CHECK(file_kind("sheet-7.tex") == "sheet");
    CHECK(file_kind("answers.tex") == "answers");
    CHECK(file_kind("my-notes.tex") == "my-notes");
    CHECK(file_kind("2024.tex") == "2024");
}

TEST_CASE("shared pictures: only pictures that recur among the files of one kind, and none that depend on their place") {
    const std::string one = kPreamble + kLine + "\n" + kPage + "\n" + kTheta + "\n% " + kCircle + "\n\\end{document}\n";
    const std::string two = kPreamble + "Some text " + kLine + " more.\n" + kCircle + "\n" + kPage + "\n" + kTheta + "\n\\end{document}\n";
    const std::string own = kPreamble + kCircle + kCircle + "\n\\end{document}\n";        // recurs within one file
    const std::string styled = kPreamble + "\\tikzset{every picture/.style={red}}\n" + kLine + "\n\\end{document}\n";
    const std::string nested = kPreamble + "\\begin{tikzpicture}\\node {\\begin{tikzpicture}\\end{tikzpicture}};\\end{tikzpicture}\n" +
                               "\\begin{tikzpicture}\\node {\\begin{tikzpicture}\\end{tikzpicture}};\\end{tikzpicture}\n\\end{document}\n";
    const std::string in_preamble = "\\documentclass{article}\n\\newcommand\\logo{" + kLine + "}\n\\begin{document}\n\\end{document}\n";
    const SharedPictures s = find_shared_pictures({one, two, own, styled, nested, in_preamble, in_preamble},
                                                  {"sheet", "sheet", "answers", "sheet", "other", "head", "head"});
    REQUIRE(s.documents.size() == 2);
    // "answers" sorts before "sheet": one document per kind, in the kinds' order
    CHECK(s.documents[0].name == "pictures-answers");
    CHECK(s.documents[0].pictures == std::vector<std::string>{kCircle});
    CHECK(s.documents[1].name == "pictures-sheet");
    CHECK(s.documents[1].preamble_from == 0);
    // the circle is commented out in the first file, so it occurs once among the sheets;
    // \thepage differs from page to page; \theta is a letter
    CHECK(s.documents[1].pictures == std::vector<std::string>{kLine, kTheta});
    CHECK(s.document_of == std::vector<int>{1, 1, 0, -1, -1, -1, -1});
    REQUIRE(s.places[1].size() == 2);
    CHECK(two.substr(s.places[1][0].begin, s.places[1][0].end - s.places[1][0].begin) == kLine);
    CHECK(s.places[1][0].page == 1);
    CHECK(two.substr(s.places[1][1].begin, s.places[1][1].end - s.places[1][1].begin) == kTheta);
    CHECK(s.places[1][1].page == 2);
    CHECK(s.places[2].size() == 2);
    CHECK(s.places[3].empty());  // its body sets TikZ options the pictures document would not see
}

TEST_CASE("shared pictures: a copy wraps each place and keeps every line where it was; the log gives depths and the font") {
    const std::string text = kPreamble + "Some text " + kLine + " more.\n" + kTheta + "\n\\end{document}\n";
    const SharedPictures s = find_shared_pictures({text, text}, {"sheet", "sheet"});
    REQUIRE(s.places[0].size() == 2);
    const PictureLog log = read_picture_log("(x.tex\nhamilton-picture-context:T1/cmr/m/n/10/normal/0 g 0 G\n"
                                            "hamilton-picture-depth:0\nhamilton-picture-depth:12345\n)\n",
                                            2);
    REQUIRE(log.ok);
    CHECK(log.context == "T1/cmr/m/n/10/normal/0 g 0 G");
    CHECK(log.depths == std::vector<long>{0, 12345});
    const std::string copy = with_shared_pictures(text, s.places[0], "pictures-sheet.pdf", log);
    CHECK(lines(copy) == lines(text));
    CHECK(copy.find("Some text \\hamiltonsharedpicture{1}{0}{" + kLine + "} more.") != std::string::npos);
    CHECK(copy.find("\\hamiltonsharedpicture{2}{12345}{" + kTheta + "}") != std::string::npos);
    CHECK(copy.find("\\def\\hamiltonpicturepdf{pictures-sheet.pdf}\\def\\hamiltonpicturecontext{T1/cmr/m/n/10/normal/0 g 0 G}") !=
          std::string::npos);
    // a log that lacks a page, or a context a \def cannot carry: nothing is placed
    CHECK_FALSE(read_picture_log("hamilton-picture-context:T1/cmr/m/n/10/normal\nhamilton-picture-depth:0\n", 2).ok);
    CHECK_FALSE(read_picture_log("hamilton-picture-context:T1/\\cmr\nhamilton-picture-depth:0\n", 1).ok);
    CHECK_FALSE(read_picture_log("hamilton-picture-depth:0\n", 1).ok);
    CHECK(with_shared_pictures(text, s.places[0], "pictures-sheet.pdf", PictureLog{}) == text);
}

TEST_CASE("shared pictures: placed pictures look as typeset ones, below the baseline too; where the font differs the copy typesets its own") {
    REQUIRE_MESSAGE(!find_pdflatex().empty(), "pdflatex is not on PATH: run scripts/setup.sh");
    // a picture with a depth (its baseline 0.4cm up), a label in the surrounding font, in a line of text
    const std::string picture = "\\begin{tikzpicture}[baseline=0.4cm]\\draw (0,0) rectangle (2,1);\\node at (1,0.5) {Label $\\theta$};\\end{tikzpicture}";
    const std::string pre = "\\documentclass{article}\n\\usepackage{tikz}\n\\csname endofdump\\endcsname\n\\begin{document}\n";
    const std::string first = pre + "Before " + picture + " after.\n\n" + picture + "\n\\end{document}\n";
    const std::string second = pre + "{\\small In small type " + picture + " here.}\n\n{\\bfseries " + picture + "}\n\\end{document}\n";
    const fs::path dir = hamilton::test::scratch("shared-pictures", "context");
    const PdfReport r = build_both_and_compare(dir, {{"pic-1.tex", first}, {"pic-2.tex", second}}, 150);
    CHECK(r.shared_pictures == 1);
    CHECK(r.placed_pictures == 4);
    // pdfTeX names each PDF it places in the log: both of the first file's, none of the
    // second's (\small and \bfseries are not the pictures document's font)
    CHECK(occurrences(hamilton::test::slurp(dir / "shared" / "build" / "pic-1.log"), "pictures-pic.pdf") == 2);
    CHECK(occurrences(hamilton::test::slurp(dir / "shared" / "build" / "pic-2.log"), "pictures-pic.pdf") == 0);
}

TEST_CASE("shared pictures: the example's sheets and solutions look the same with them, page by page") {
    REQUIRE_MESSAGE(!find_pdflatex().empty(), "pdflatex is not on PATH: run scripts/setup.sh");
    SpecOverrides two;
    two.variants = 2;
    const Sheet s = build_sheet(read_spec(fs::path(HAMILTON_SOURCE_DIR) / "examples" / "sheet.yaml", two));
    std::vector<std::pair<std::string, std::string>> files;
    for (const OutputFile& f : sheet_files(s, Templates::load(fs::path(HAMILTON_SOURCE_DIR) / "templates")))
        if (f.name.rfind("sheet-", 0) == 0 || f.name.rfind("solutions-", 0) == 0) files.emplace_back(f.name, f.content);
    REQUIRE(files.size() == 4);
    const PdfReport r = build_both_and_compare(hamilton::test::scratch("shared-pictures", "example"), files, 60);
    // the exercises with fixed parameters draw the same diagram in both variants
    CHECK(r.shared_pictures >= 10);
    CHECK(r.placed_pictures >= 2 * r.shared_pictures);
}

TEST_CASE("shared pictures: files whose format runs up to \\begin{document} (no marker) place them too") {
    REQUIRE_MESSAGE(!find_pdflatex().empty(), "pdflatex is not on PATH: run scripts/setup.sh");
    const std::string pre = "\\documentclass{article}\n\\usepackage{tikz}\n\\begin{document}\n";
    const std::string text = pre + "A picture: " + kLine + "\n\\end{document}\n";
    const fs::path dir = hamilton::test::scratch("shared-pictures", "no-marker");
    const PdfReport r = build_both_and_compare(dir, {{"nm-1.tex", text}, {"nm-2.tex", text}}, 100);
    CHECK(r.formats == 1);
    CHECK(r.shared_pictures == 1);
    CHECK(occurrences(hamilton::test::slurp(dir / "shared" / "build" / "nm-2.log"), "pictures-nm.pdf") == 1);
}
