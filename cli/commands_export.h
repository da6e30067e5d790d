// `hamilton export moodle`: the sheet's exercises as a Moodle XML quiz (docs/MOODLE.md).
#pragma once

namespace CLI {
class App;
}

namespace hamilton::cli {

/// Registers `export moodle SPEC.yaml [--seed N] [--variants K] --out QUIZ.xml`.
/// Sets exit_code per CONTRACT.md: 0 done, 2 for a spec problem (one line naming file,
/// line and field) or a usage error, 1 for anything else (QUIZ.xml is then untouched:
/// it is written to a temporary file and renamed into place). exit_code must outlive
/// app.parse().
void add_export_commands(CLI::App& app, int& exit_code);

}  // namespace hamilton::cli
