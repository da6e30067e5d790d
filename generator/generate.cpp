// The generate pipeline in named stages: read, solve, write, typeset, commit.
#include "generator/generate.h"

#include "common/error.h"
#include "common/interrupt.h"
#include "common/roster.h"
#include "generator/pdf.h"
#include "generator/sheet.h"
#include "generator/spec.h"

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>

namespace hamilton {

namespace fs = std::filesystem;

namespace {

/// Runs `work`; a template that cannot be read or rendered is the teacher's fault for their
/// own templates (usage, 2) and a broken install for the built-in ones (failure, 1).
template <class F>
auto with_templates(bool own_templates, F&& work) {
    try {
        return work();
    } catch (const TemplateError& e) {
        if (own_templates) throw;
        throw Error(e.what(), Error::Status::failure);
    }
}

/// Sheets of an earlier run with more variants, which this run does not replace.
std::vector<std::string> stale_files(const fs::path& dir, const std::set<std::string>& written) {
    std::vector<std::string> out;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return out;
    static const std::regex ours(R"((sheet|solutions)-[0-9]+\.(tex|pdf|log))");
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        const std::string n = e.path().filename().string();
        if (std::regex_match(n, ours) && !written.count(n)) out.push_back(n);
    }
    std::sort(out.begin(), out.end());
    return out;
}

bool is_tex(const std::string& name) { return name.size() > 4 && name.compare(name.size() - 4, 4, ".tex") == 0; }

/// One run of the pipeline: the staging folder and the names that go into place with it.
class Generation {
public:
    explicit Generation(const GenerateRequest& r) : r_(r), staging_(fs::path(r.out)) {}

    GenerateReport run(SheetSpec spec, const Templates& templates, std::vector<Student> roster) {
        const OnInterrupt remove_staging([this] {
            // a file written meanwhile can make one removal fail; nothing makes the folder again
            std::error_code ec;
            for (int k = 0; k < 100 && fs::exists(staging_.path(), ec); ++k) fs::remove_all(staging_.path(), ec);
        });
        // the preamble's format is made on another core while the sheet is solved
        std::optional<EarlyFormat> early;
        if (r_.pdf) early.emplace(staging_.path() / kBuildFolder, template_preamble(templates.sheet));
        const Sheet sheet = build_sheet(std::move(spec), std::move(roster));
        write(with_templates(!r_.templates.empty(), [&] { return sheet_files(sheet, templates); }));
        std::string pdf_summary;
        if (r_.pdf) pdf_summary = typeset(sheet, &*early);
        commit();
        report_.summary = summary(sheet) + pdf_summary;
        return std::move(report_);
    }

private:
    void write(const std::vector<OutputFile>& files) {
        for (const OutputFile& f : files) {
            staging_.write(f);
            names_.push_back(f.name);
            if (is_tex(f.name)) tex_.push_back(f.name);
        }
    }

    std::string in_out(const std::string& file) const { return (fs::path(r_.out) / file).string(); }

    /// Every .tex as a PDF; the failures reported, each with its log kept. Returns the
    /// summary's "; built 9 of 9 PDFs".
    std::string typeset(const Sheet& sheet, EarlyFormat* early) {
        // the .aux files of the last run are the first guesses of this one (docs/SHEETS.md)
        PdfOptions options;
        options.earlier = staging_.target() / kBuildFolder;
        options.early = early;
        const PdfReport pdfs = build_pdfs(staging_.path(), tex_, options);
        for (const std::string& p : pdfs.built) names_.push_back(p);
        const bool combined_built = r_.combined && combine(sheet, pdfs);
        for (const PdfFailure& f : pdfs.failures) {
            const std::string stem = f.file.substr(0, f.file.size() - 4);
            std::error_code ec;
            if (fs::exists(staging_.path() / (stem + ".log"), ec)) names_.push_back(stem + ".log");
            report_.errors.push_back(in_out(f.file) + ": " + f.error);
            // a PDF of an earlier run would no longer match its .tex
            fs::remove(staging_.target() / (stem + ".pdf"), ec);
            report_.complete = false;
        }
        for (const PdfWarning& w : pdfs.warnings) report_.warnings.push_back(in_out(w.file) + ": " + w.message);
        const std::size_t built = pdfs.built.size() + (combined_built ? 1 : 0);
        return "; built " + std::to_string(built) + " of " + std::to_string(tex_.size() + (r_.combined ? 1 : 0)) + " PDFs";
    }

    /// sheets.pdf: every problem sheet in one file, once every one of them was built.
    bool combine(const Sheet& sheet, const PdfReport& pdfs) {
        std::vector<std::string> sheets;
        std::vector<int> pages;
        for (const PdfBuilt& b : pdfs.details)
            if (b.pdf.rfind("sheet-", 0) == 0) {
                sheets.push_back(b.pdf);
                pages.push_back(b.pages);
            }
        std::string error;
        if (sheets.size() != static_cast<std::size_t>(sheet.spec.variants)) error = "not built: not every problem sheet was";
        else error = build_combined_pdf(staging_.path(), sheets, pages, "sheets.pdf");
        if (!error.empty()) {
            report_.errors.push_back(in_out("sheets.pdf") + ": " + error);
            report_.complete = false;
            return false;
        }
        names_.push_back("sheets.pdf");
        return true;
    }

    /// The files (and the build folder) into place together; what an earlier run left noted.
    void commit() {
        const std::vector<std::string> stale = stale_files(staging_.target(), {names_.begin(), names_.end()});
        {
            const InterruptDeferred whole;
            staging_.commit(names_);
            if (r_.pdf) staging_.commit_folder(kBuildFolder);
        }
        if (!stale.empty())
            report_.note = r_.out + " still holds " + std::to_string(stale.size()) + " file(s) of an earlier run (" +
                           stale.front() + (stale.size() > 1 ? ", …" : "") + ") that are not part of this sheet";
    }

    std::string summary(const Sheet& sheet) const {
        const int v = sheet.spec.variants;
        const std::size_t e = sheet.spec.exercises.size();
        std::string s;
        if (!sheet.roster.empty()) s = "one personal variant for each of " + std::to_string(v) + " students; ";
        return s + "wrote " + std::to_string(v) + (v == 1 ? " problem sheet, " : " problem sheets, ") + std::to_string(v) +
               (v == 1 ? " solutions sheet" : " solutions sheets") + ", answers.tex and key.json (" + std::to_string(e) +
               (e == 1 ? " exercise" : " exercises") + ", seed " + std::to_string(sheet.spec.seed) + ") to " + r_.out;
    }

    const GenerateRequest& r_;
    Staging staging_;
    std::vector<std::string> names_, tex_;
    GenerateReport report_;
};

}  // namespace

GenerateReport generate(const GenerateRequest& r) {
    SheetSpec spec = read_spec(r.spec, SpecOverrides{r.seed, r.variants});
    if (r.pdf && find_pdflatex().empty())
        throw SystemError("--pdf needs pdflatex, which is not on PATH (Debian: apt install texlive-latex-extra); "
                          "nothing was written");
    const bool own = !r.templates.empty();
    const Templates templates =
        with_templates(own, [&] { return Templates::load(own ? fs::path(r.templates) : Templates::default_dir()); });
    std::vector<Student> roster;
    if (!r.roster.empty()) {
        if (r.variants)
            throw Error("--roster gives every student their own variant; leave out --variants", Error::Status::usage);
        roster = read_roster(r.roster);
    }
    return Generation(r).run(std::move(spec), templates, std::move(roster));
}

}  // namespace hamilton
