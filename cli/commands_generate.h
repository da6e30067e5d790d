// `hamilton generate` (problem sheets, worked solutions, key) and, later, `export moodle`.
#pragma once

namespace CLI {
class App;
}

namespace hamilton::cli {

/// Registers `generate SPEC.yaml [--seed N] [--variants K] [--out DIR] [--pdf] [--templates DIR]`.
/// Sets exit_code per CONTRACT.md: 0 done, 2 for a spec problem (one line naming file, line
/// and field), 1 for anything else (nothing is left half-written in DIR).
void add_generate_commands(CLI::App& app, int& exit_code);

}  // namespace hamilton::cli
