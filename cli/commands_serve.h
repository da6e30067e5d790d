// `hamilton serve`: the course in the browser (server/), started from the command line.
#pragma once

namespace CLI {
class App;
}

namespace hamilton::cli {

/// Registers `serve SPEC.yaml --roster R.csv --db COURSE.db [--listen 127.0.0.1:8080]
/// [--links LINKS.csv] [--url BASE]`. The first start creates the course and writes the
/// login links; later starts reuse the database. Runs until SIGINT or SIGTERM. Sets
/// exit_code: 0 after a clean stop; 2 for a usage error (a spec or roster problem, a
/// database made from another spec, an address other than loopback); 1 otherwise.
void add_serve_commands(CLI::App& app, int& exit_code);

}  // namespace hamilton::cli
