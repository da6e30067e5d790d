// `hamilton generate`: spec → variants → .tex sheets and key.json, staged and renamed into place.
#include "cli/commands_generate.h"

#include "common/interrupt.h"
#include "generator/generate.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

namespace hamilton::cli {

namespace {

/// `generate`'s outcome on the terminal: problems and warnings on stderr, the summary on
/// stdout; exit 1 when a PDF could not be built.
int run_generate(const GenerateRequest& request) {
    // Ctrl-C removes the staging folder and stops pdflatex (before any thread starts)
    stop_cleanly_on_interrupt();
    const GenerateReport r = hamilton::generate(request);
    for (const std::string& e : r.errors) std::cerr << "hamilton generate: " << e << "\n";
    for (const std::string& w : r.warnings) std::cerr << "hamilton generate: warning: " << w << "\n";
    std::cout << r.summary << "\n";
    if (!r.note.empty()) std::cerr << "note: " << r.note << "\n";
    return r.complete ? 0 : 1;
}

}  // namespace

void add_generate_commands(CLI::App& app, int& exit_code) {
    auto opt = std::make_shared<GenerateRequest>();
    auto* gen = app.add_subcommand("generate", "Problem sheets, worked solutions and an answer key from a sheet spec");
    gen->add_option("spec", opt->spec, "the sheet spec (YAML)")->required();
    gen->add_option("--seed", opt->seed, "the random seed (overrides the spec's seed)");
    gen->add_option("--variants", opt->variants, "how many variants (overrides the spec; 1 to 500)");
    gen->add_option("--out", opt->out, "the output directory (default: out)");
    gen->add_option("--roster", opt->roster, "a class list CSV (student,name[,email]): one personal variant per student, drawn from the seed and the student's id");
    gen->add_option("--templates", opt->templates, "a directory with sheet.tex and solutions.tex to use instead of the built-in templates");
    auto* pdf = gen->add_flag("--pdf", opt->pdf, "also compile every .tex with pdflatex (no shell escape), and answers.pdf: every variant's answers");
    gen->add_flag("--combined", opt->combined, "with --pdf, also sheets.pdf: every problem sheet in one PDF, for printing")->needs(pdf);
    gen->callback([opt, &exit_code] { exit_code = run_generate(*opt); });
}

}  // namespace hamilton::cli
