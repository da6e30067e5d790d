// `hamilton generate`: spec → variants → .tex sheets and key.json, staged and renamed into place.
#include "cli/commands_generate.h"

#include "cli/family_args.h"
#include "common/interrupt.h"
#include "common/roster.h"

#include "generator/pdf.h"
#include "generator/sheet.h"
#include "generator/spec.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <regex>
#include <set>

namespace hamilton::cli {

namespace fs = std::filesystem;

namespace {

struct GenerateOptions {
    std::string spec;
    std::optional<std::uint64_t> seed;
    std::optional<int> variants;
    std::string out = "out";
    std::string templates;
    std::string roster;
    bool pdf = false;
    bool combined = false;
};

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

int generate(const GenerateOptions& o) {
    // Ctrl-C removes the staging folder and stops pdflatex (before any thread starts)
    stop_cleanly_on_interrupt();
    SheetSpec spec = read_spec(o.spec, SpecOverrides{o.seed, o.variants});
    if (o.pdf && find_pdflatex().empty())
        throw Error("--pdf needs pdflatex, which is not on PATH (Debian: apt install texlive-latex-extra); "
                    "nothing was written",
                    Error::Status::failure);
    const bool own_templates = !o.templates.empty();
    // a template that cannot be read or rendered: the teacher's own are input (2), the
    // built-in ones failing is a broken install (1)
    const auto with_templates = [own_templates](auto&& work) {
        try {
            return work();
        } catch (const TemplateError& e) {
            if (own_templates) throw;
            throw Error(e.what(), Error::Status::failure);
        }
    };
    const Templates templates = with_templates(
        [&] { return Templates::load(own_templates ? fs::path(o.templates) : Templates::default_dir()); });
    std::vector<Student> roster;
    if (!o.roster.empty()) {
        if (o.variants) throw UsageError("--roster gives every student their own variant; leave out --variants");
        roster = read_roster(o.roster);
    }
    Staging staging{fs::path(o.out)};
    const OnInterrupt remove_staging([&staging] {
        // a file written meanwhile can make one removal fail; nothing makes the folder again
        std::error_code ec;
        for (int k = 0; k < 100 && fs::exists(staging.path(), ec); ++k) fs::remove_all(staging.path(), ec);
    });
    // the preamble's format is made on another core while the sheet is solved
    std::optional<EarlyFormat> early;
    if (o.pdf) early.emplace(staging.path() / kBuildFolder, template_preamble(templates.sheet));
    Sheet sheet = build_sheet(std::move(spec), std::move(roster));
    const std::vector<OutputFile> files = with_templates([&] { return sheet_files(sheet, templates); });

    std::vector<std::string> names, tex;
    for (const OutputFile& f : files) {
        staging.write(f);
        names.push_back(f.name);
        if (f.name.size() > 4 && f.name.compare(f.name.size() - 4, 4, ".tex") == 0) tex.push_back(f.name);
    }
    int status = 0;
    std::string pdf_summary;
    if (o.pdf) {
        // the .aux files of the last run are the first guesses of this one (docs/SHEETS.md)
        PdfOptions pdf_options;
        pdf_options.earlier = staging.target() / kBuildFolder;
        pdf_options.early = &*early;
        const PdfReport report = build_pdfs(staging.path(), tex, pdf_options);
        for (const std::string& p : report.built) names.push_back(p);
        bool combined_built = false;
        if (o.combined) {
            std::vector<std::string> sheets;
            std::vector<int> pages;
            for (const PdfBuilt& b : report.details)
                if (b.pdf.rfind("sheet-", 0) == 0) {
                    sheets.push_back(b.pdf);
                    pages.push_back(b.pages);
                }
            if (sheets.size() != static_cast<std::size_t>(sheet.spec.variants)) {
                std::cerr << "hamilton generate: sheets.pdf not built: not every problem sheet was\n";
                status = 1;
            } else if (const std::string error = build_combined_pdf(staging.path(), sheets, pages, "sheets.pdf");
                       !error.empty()) {
                std::cerr << "hamilton generate: " << (fs::path(o.out) / "sheets.pdf").string() << ": " << error << "\n";
                status = 1;
            } else {
                names.push_back("sheets.pdf");
                combined_built = true;
            }
        }
        for (const PdfFailure& f : report.failures) {
            const std::string log = f.file.substr(0, f.file.size() - 4) + ".log";
            std::error_code ec;
            if (fs::exists(staging.path() / log, ec)) names.push_back(log);
            std::cerr << "hamilton generate: " << (fs::path(o.out) / f.file).string() << ": " << f.error << "\n";
            // a PDF of an earlier run would no longer match its .tex
            fs::remove(staging.target() / (f.file.substr(0, f.file.size() - 4) + ".pdf"), ec);
            status = 1;
        }
        for (const PdfWarning& w : report.warnings)
            std::cerr << "hamilton generate: warning: " << (fs::path(o.out) / w.file).string() << ": " << w.message << "\n";
        const std::size_t built = report.built.size() + (combined_built ? 1 : 0);
        pdf_summary = "; built " + std::to_string(built) + " of " + std::to_string(tex.size() + (o.combined ? 1 : 0)) + " PDFs";
    }
    const std::vector<std::string> stale = stale_files(staging.target(), {names.begin(), names.end()});
    {
        const InterruptDeferred whole;  // the files and the build folder go into place together
        staging.commit(names);
        if (o.pdf) staging.commit_folder(kBuildFolder);
    }

    const int v = sheet.spec.variants;
    if (!sheet.roster.empty()) std::cout << "one personal variant for each of " << v << " students; ";
    std::cout << "wrote " << v << (v == 1 ? " problem sheet, " : " problem sheets, ") << v
              << (v == 1 ? " solutions sheet" : " solutions sheets") << ", answers.tex and key.json (" << sheet.spec.exercises.size()
              << (sheet.spec.exercises.size() == 1 ? " exercise" : " exercises") << ", seed " << sheet.spec.seed << ") to "
              << o.out << pdf_summary << "\n";
    if (!stale.empty())
        std::cerr << "note: " << o.out << " still holds " << stale.size() << " file(s) of an earlier run (" << stale.front()
                  << (stale.size() > 1 ? ", …" : "") << ") that are not part of this sheet\n";
    return status;
}

}  // namespace

void add_generate_commands(CLI::App& app, int& exit_code) {
    auto opt = std::make_shared<GenerateOptions>();
    auto* gen = app.add_subcommand("generate", "Problem sheets, worked solutions and an answer key from a sheet spec");
    gen->add_option("spec", opt->spec, "the sheet spec (YAML)")->required();
    gen->add_option("--seed", opt->seed, "the random seed (overrides the spec's seed)");
    gen->add_option("--variants", opt->variants, "how many variants (overrides the spec; 1 to 500)");
    gen->add_option("--out", opt->out, "the output directory (default: out)");
    gen->add_option("--roster", opt->roster, "a class list CSV (student,name[,email]): one personal variant per student, drawn from the seed and the student's id");
    gen->add_option("--templates", opt->templates, "a directory with sheet.tex and solutions.tex to use instead of the built-in templates");
    auto* pdf = gen->add_flag("--pdf", opt->pdf, "also compile every .tex with pdflatex (no shell escape), and answers.pdf: every variant's answers");
    gen->add_flag("--combined", opt->combined, "with --pdf, also sheets.pdf: every problem sheet in one PDF, for printing")->needs(pdf);
    gen->callback([opt, &exit_code] { exit_code = generate(*opt); });
}

}  // namespace hamilton::cli
