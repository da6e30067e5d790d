// `hamilton solve` and `hamilton families`: the teacher's calculator.
#pragma once

namespace CLI {
class App;
}

namespace hamilton::cli {

/// Registers `solve FAMILY NAME=VALUE… [--text|--latex|--json]` and `families`.
/// The command sets exit_code per CONTRACT.md (2 for an unknown family or a bad parameter).
void add_solve_commands(CLI::App& app, int& exit_code);

}  // namespace hamilton::cli
