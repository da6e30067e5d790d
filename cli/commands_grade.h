// `hamilton check`, `hamilton grade` and `hamilton compare`: the grader on the command line.
#pragma once

namespace CLI {
class App;
}

namespace hamilton::cli {

/// Registers `check FAMILY NAME=VALUE… [--part P] [--mode exact|numeric|auto] [--tolerance T]
/// --answer "…" [--json]`, `grade KEY.json SUBMISSIONS.csv [--out REPORT.csv] [--json]` and
/// `compare [FILE.jsonl]`. Each command sets exit_code per CONTRACT.md: 0 when it did its job
/// (a wrong or unreadable student answer is a verdict), 2 for a usage error or an unusable
/// key or submissions file (one line on stderr naming file, line and field), 1 otherwise.
/// exit_code must outlive app.parse().
void add_grade_commands(CLI::App& app, int& exit_code);

}  // namespace hamilton::cli
