// `hamilton check`, `grade` and `compare`: thin wrappers over the grader library.
#include "cli/commands_grade.h"

#include "common/interrupt.h"

#include "cli/family_args.h"
#include "common/number_format.h"
#include "families/family.h"
#include "families/steps.h"
#include "grader/cells.h"
#include "grader/check.h"
#include "grader/check_request.h"
#include "grader/compare.h"
#include "generator/class_summary.h"
#include "generator/pdf.h"
#include "grader/grade.h"
#include "grader/summary.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>

namespace hamilton::cli {

namespace {

namespace fs = std::filesystem;

std::string strip_quotes(const std::string& v) {
    if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'') && v.back() == v.front())
        return v.substr(1, v.size() - 2);
    return v;
}

struct CheckOptions {
    std::string family, expression;
    std::vector<std::string> params;
    std::string part;
    std::string mode, form;
    std::string tolerance;
    std::string answer;
    bool json = false;
};

int run_check(const CheckOptions& o, const CLI::App& cmd) {
    CheckRequest request;
    std::vector<std::string> args = o.params;
    if (!o.expression.empty() && !o.family.empty()) args.insert(args.begin(), o.family);  // a value, not a family
    request.params = parse_assignments(args);
    for (auto& [name, value] : request.params) value = strip_quotes(value);
    if (!o.expression.empty()) request.family = &expression_or_usage_error(o.expression, request.params);
    else if (!o.family.empty()) request.family = &family_or_usage_error(o.family);
    if (cmd.count("--part")) request.part = o.part;
    if (cmd.count("--mode")) request.mode = o.mode;
    if (cmd.count("--form")) request.form = o.form;
    if (cmd.count("--tolerance")) request.tolerance = o.tolerance;
    const CheckQuestion checked = prepare_check(request);
    if (!cmd.count("--answer")) throw UsageError("give the answer to grade with --answer \"…\"");
    const std::shared_ptr<const PreparedQuestion>& question = checked.question;
    const GradingOptions& options = checked.options;
    const Verdict v = check_answer(*question, options, o.answer);
    if (o.json) {
        std::cout << check_json(v).dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
    } else {
        std::cout << join(v.feedback, ", ") << " (score " << format_decimal(v.score) << ")\n" << v.message << "\n";
        if (!v.parsed.empty()) std::cout << "read as: " << v.parsed << "\n";
    }
    return 0;
}

struct GradeOptions {
    std::string key, submissions, out, gradebook, summary, overrides;
    bool json = false;
};

/// summary.csv and summary.pdf in DIR (the folder made if missing; the .tex kept beside them).
int write_summary(const GradeReport& report, const AnswerKey& key, const std::string& dir) {
    const std::vector<QuestionSummary> summary = summarise(report);
    const fs::path d(dir);
    write_file_atomically(d / "summary.csv", [&](std::ostream& out) { write_summary_csv(summary, out); });
    write_file_atomically(d / "summary.tex", class_summary_latex(summary_json(summary, key.title)));
    // no references to resolve: one pdflatex pass, not latexmk's two
    if (const std::string error = build_pdf_single_pass(d, "summary.tex"); !error.empty()) {
        std::cerr << "hamilton grade: " << (d / "summary.pdf").string() << " not built: " << error << "\n";
        return 1;
    }
    return 0;
}

int run_grade(const GradeOptions& o) {
    stop_cleanly_on_interrupt();  // Ctrl-C leaves no temporary file beside the report
    if (o.key.empty() || o.submissions.empty())
        throw UsageError("usage: hamilton grade KEY.json SUBMISSIONS.csv [--out REPORT.csv] [--gradebook G.csv] [--summary DIR] "
                         "[--overrides O.csv] [--json]");
    const AnswerKey key = load_key(o.key);
    // the whole class in memory (grouped by student), then every output from it
    GradeReport report = grade_submissions_file(key, o.submissions);
    if (!o.overrides.empty()) apply_overrides(report, o.overrides);
    if (!o.out.empty()) write_report_file(report, o.out);
    if (!o.gradebook.empty())
        write_file_atomically(o.gradebook, [&](std::ostream& out) { write_gradebook_csv(report, out); });
    int status = 0;
    if (!o.summary.empty()) status = write_summary(report, key, o.summary);
    if (o.json) std::cout << report_json(report, &key).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
    else if (o.out.empty()) write_report_csv(report, std::cout);
    std::cout.flush();
    const auto& problems = report.problems;
    if (!problems.empty()) {
        std::cerr << "hamilton grade: " << problems.size() << " row(s) were not graded (status problem in the report):\n";
        std::size_t shown = 0;
        for (const Problem& p : problems) {
            if (++shown > 20) {
                std::cerr << "  … and " << problems.size() - 20 << " more (see the report)\n";
                break;
            }
            std::cerr << "  " << (p.file.empty() ? o.submissions : p.file) << ":" << p.line << ": " << p.reason << "\n";
        }
    }
    return status;
}

}  // namespace

void add_grade_commands(CLI::App& app, int& exit_code) {
    {
        auto* cmd = app.add_subcommand("check", "Grade one typed answer to one exercise, with feedback");
        auto o = std::make_shared<CheckOptions>();
        cmd->add_option("family", o->family, "the exercise family (see `hamilton families`)");
        cmd->add_option("params", o->params, "parameters as NAME=VALUE, e.g. p=\"2+3i+k\"");
        cmd->add_option("--expr", o->expression, "a teacher's expression instead of a family, e.g. --expr \"p q conj(p)\" p=2+3i+k q=1-j");
        cmd->add_option("--part", o->part, "the part to grade (A, B, C, area …)");
        cmd->add_option("--mode", o->mode, "exact, numeric or auto (default auto)");
        cmd->add_option("--form", o->form, "evaluated, any or simplest (default evaluated)");
        cmd->add_option("--tolerance", o->tolerance, "numeric mode: absolute tolerance (default 0.001·max(1,|value|))");
        cmd->add_option("--answer", o->answer, "the typed answer (use --answer=\"-i\" for one that starts with -)");
        cmd->add_flag("--json", o->json, "print the verdict as JSON");
        cmd->callback([o, cmd, &exit_code] { exit_code = run_check(*o, *cmd); });
    }
    {
        auto* cmd = app.add_subcommand("grade", "Grade a submissions CSV against a key.json");
        auto o = std::make_shared<GradeOptions>();
        cmd->add_option("key", o->key, "the answer key (key.json from `hamilton generate`)");
        cmd->add_option("submissions", o->submissions, "CSV with header student,variant,question,answer (variant optional with a roster key)");
        cmd->add_option("--out", o->out, "write the per-answer report CSV here");
        cmd->add_option("--gradebook", o->gradebook, "write the gradebook CSV here (student,name,total,max,<questions>; Moodle's grade import)");
        cmd->add_option("--summary", o->summary, "write summary.csv and summary.pdf (charts per question) into this folder");
        cmd->add_option("--overrides", o->overrides, "apply scores set by hand: CSV student,question,score,comment");
        cmd->add_flag("--json", o->json, "print the report as JSON");
        cmd->callback([o, &exit_code] { exit_code = run_grade(*o); });
    }
    {
        auto* cmd = app.add_subcommand("compare", "Compare expected and typed answers in bulk (JSON lines)");
        auto file = std::make_shared<std::string>();
        cmd->add_option("file", *file, "JSON lines {id, kind, expected, answer} (default: standard input)");
        // what a command throws goes to main, which decides the exit status (cli/main.cpp)
        cmd->callback([file, &exit_code] {
            exit_code = 0;
            if (file->empty()) {
                std::ios::sync_with_stdio(false);
                compare_stream(std::cin, std::cout);
                return;
            }
            std::ifstream in(*file, std::ios::binary);
            if (!in) throw InputError(*file + ": cannot open");
            compare_stream(in, std::cout);
        });
    }
}

}  // namespace hamilton::cli
