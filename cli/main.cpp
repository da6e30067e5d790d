// hamilton: the command line. Each command group registers itself; main dispatches and is the
// one place where an error becomes an exit status.
#include "cli/commands_export.h"
#include "cli/commands_generate.h"
#include "cli/commands_grade.h"
#include "cli/commands_serve.h"
#include "cli/commands_solve.h"

#include "common/error.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

namespace {

/// "solve", "export moodle": the subcommands that ran, for the message's prefix.
std::string command_path(const CLI::App& app) {
    std::string path;
    for (const CLI::App* sub = &app; !sub->get_subcommands().empty();) {
        sub = sub->get_subcommands().front();
        path += (path.empty() ? "" : " ") + sub->get_name();
    }
    return path;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"hamilton: exact complex-number and quaternion problem sheets, worked solutions and grading"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "hamilton 0.1.0");
    int exit_code = 0;
    hamilton::cli::add_solve_commands(app, exit_code);
    hamilton::cli::add_generate_commands(app, exit_code);
    hamilton::cli::add_grade_commands(app, exit_code);
    hamilton::cli::add_export_commands(app, exit_code);
    hamilton::cli::add_serve_commands(app, exit_code);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // usage errors are exit 2 (CONTRACT.md); --help and --version are not errors
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    } catch (const hamilton::Error& e) {
        // every error a user can cause or meet: one line, and its status decides the exit
        if (e.names_its_place()) std::cerr << e.what() << "\n";
        else std::cerr << "hamilton " << command_path(app) << ": " << e.what() << "\n";
        return e.exit_code();
    } catch (const std::exception& e) {
        std::cerr << "hamilton " << command_path(app) << ": " << e.what() << "\n";
        return 1;
    }
    return exit_code;
}
