// `hamilton export moodle`: spec → variants → one Moodle XML file, written all or nothing.
#include "cli/commands_export.h"

#include "common/interrupt.h"

#include "generator/moodle.h"
#include "generator/sheet.h"
#include "generator/spec.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <optional>

namespace hamilton::cli {

namespace {

struct MoodleOptions {
    std::string spec;
    std::optional<std::uint64_t> seed;
    std::optional<int> variants;
    std::string out;
};

int export_moodle(const MoodleOptions& o) {
    stop_cleanly_on_interrupt();  // Ctrl-C leaves no temporary file beside the export
    const Sheet sheet = build_sheet(read_spec(o.spec, SpecOverrides{o.seed, o.variants}));
    const std::string xml = moodle_quiz_xml(sheet);
    write_file_atomically(o.out, xml);
    const std::size_t exercises = sheet.spec.exercises.size();
    const std::size_t variants = sheet.variants.size();
    std::cout << "wrote " << exercises * variants << (exercises * variants == 1 ? " Cloze question" : " Cloze questions")
              << " (" << exercises << (exercises == 1 ? " exercise" : " exercises") << " x " << variants
              << (variants == 1 ? " variant" : " variants") << ", one category per exercise, seed " << sheet.spec.seed
              << ") to " << o.out << "\n";
    return 0;
}

}  // namespace

void add_export_commands(CLI::App& app, int& exit_code) {
    auto* exp = app.add_subcommand("export", "Export a sheet's exercises for a learning platform");
    exp->require_subcommand(1);

    auto opt = std::make_shared<MoodleOptions>();
    auto* moodle = exp->add_subcommand("moodle", "A Moodle XML quiz: one Cloze question per exercise and variant, "
                                                 "the worked solution as feedback (docs/MOODLE.md)");
    moodle->add_option("spec", opt->spec, "the sheet spec (YAML)")->required();
    moodle->add_option("--seed", opt->seed, "the random seed (overrides the spec's seed)");
    moodle->add_option("--variants", opt->variants, "how many variants (overrides the spec; 1 to 500)");
    moodle->add_option("--out", opt->out, "the Moodle XML file to write")->required();
    moodle->callback([opt, &exit_code] { exit_code = export_moodle(*opt); });
}

}  // namespace hamilton::cli
