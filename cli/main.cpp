// hamilton: the command line. Each command group registers itself; main only dispatches.
#include "cli/commands_export.h"
#include "cli/commands_generate.h"
#include "cli/commands_grade.h"
#include "cli/commands_solve.h"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"hamilton: exact complex-number and quaternion problem sheets, worked solutions and grading"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "hamilton 0.1.0");
    int exit_code = 0;
    hamilton::cli::add_solve_commands(app, exit_code);
    hamilton::cli::add_generate_commands(app, exit_code);
    hamilton::cli::add_grade_commands(app, exit_code);
    hamilton::cli::add_export_commands(app, exit_code);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // usage errors are exit 2 (CONTRACT.md); --help and --version are not errors
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    } catch (const std::exception& e) {
        std::cerr << "hamilton: " << e.what() << "\n";
        return 1;
    }
    return exit_code;
}
