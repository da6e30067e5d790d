// `hamilton check`, `grade` and `compare`: thin wrappers over the grader library.
#include "cli/commands_grade.h"

#include "cli/family_args.h"
#include "common/number_format.h"
#include "families/family.h"
#include "families/steps.h"
#include "grader/check.h"
#include "grader/compare.h"
#include "grader/grade.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>

namespace hamilton::cli {

namespace {

std::string strip_quotes(const std::string& v) {
    if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'') && v.back() == v.front())
        return v.substr(1, v.size() - 2);
    return v;
}

std::string join(const std::vector<std::string>& v, const char* sep) {
    std::string out;
    for (const auto& s : v) out += (out.empty() ? "" : sep) + s;
    return out;
}

struct CheckOptions {
    std::string family;
    std::vector<std::string> params;
    std::string part;
    std::string mode, form;
    std::string tolerance;
    std::string answer;
    bool json = false;
};

int run_check(const CheckOptions& o, const CLI::App& cmd) {
    if (o.family.empty()) throw UsageError("name a family (see `hamilton families`)");
    const Family& family = family_or_usage_error(o.family);
    Params params = parse_assignments(o.params);
    const auto infos = family.params();
    for (auto& [name, value] : params) {
        bool known = false;
        for (const auto& p : infos) known = known || p.name == name;
        if (!known) {
            std::vector<std::string> names;
            for (const auto& p : infos) names.push_back(p.name);
            throw UsageError("unknown parameter \"" + name + "\" for " + std::string(family.name()) +
                             " (parameters: " + join(names, ", ") + ")");
        }
        value = strip_quotes(value);
    }

    std::vector<PartInfo> parts;
    try {
        parts = family.parts_for(params);
    } catch (const ParamError&) {
        parts = family.parts();  // the parameter's own error comes with the grading below
    }
    const bool single = parts.size() == 1 && parts[0].name.empty();
    std::vector<std::string> part_names;
    for (const auto& p : parts) part_names.push_back(p.name);
    const bool step_part = cmd.count("--part") && family.steps().find(o.part);  // asked in steps (ask: steps)
    if (single && cmd.count("--part") && !step_part)
        throw UsageError(std::string(family.name()) + " has no parts; leave out --part");
    if (!single && !step_part) {
        if (!cmd.count("--part"))
            throw UsageError(std::string(family.name()) + " has parts " + join(part_names, ", ") +
                             ": choose one with --part");
        bool known = false;
        for (const auto& n : part_names) known = known || n == o.part;
        if (!known)
            throw UsageError(std::string(family.name()) + " has no part \"" + o.part + "\" (parts: " +
                             join(part_names, ", ") + ")");
    }

    GradingOptions options;
    if (cmd.count("--mode")) {
        try {
            options.mode = grading_mode_from_name(o.mode);
        } catch (const std::exception&) {
            throw UsageError("--mode must be exact, numeric or auto, not \"" + o.mode + "\"");
        }
    }
    if (cmd.count("--form")) {
        try {
            options.form = answer_form_from_name(o.form);
        } catch (const std::exception&) {
            throw UsageError("--form must be evaluated, any or simplest, not \"" + o.form + "\"");
        }
    }
    if (cmd.count("--tolerance")) {
        char* end = nullptr;
        const double t = std::strtod(o.tolerance.c_str(), &end);
        if (o.tolerance.empty() || *end != '\0' || !(t > 0) || !std::isfinite(t))
            throw UsageError("--tolerance must be a positive number, not \"" + o.tolerance + "\"");
        if (cmd.count("--mode") && options.mode != GradingMode::numeric)
            throw UsageError("--tolerance applies to --mode numeric only");
        options.mode = GradingMode::numeric;
        options.tolerance = t;
    }
    if (!cmd.count("--answer")) throw UsageError("give the answer to grade with --answer \"…\"");

    std::shared_ptr<const PreparedQuestion> question;
    try {
        question = prepare_question(family, params, single ? std::string() : o.part);
    } catch (const ParamError& e) {
        throw UsageError(std::string(family.name()) + ": " + e.param() + ": " + e.what());
    } catch (const std::out_of_range& e) {
        throw UsageError(e.what());
    }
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
    std::string key, submissions, out;
    bool json = false;
};

int run_grade(const GradeOptions& o) {
    if (o.key.empty() || o.submissions.empty()) throw UsageError("usage: hamilton grade KEY.json SUBMISSIONS.csv [--out REPORT.csv] [--json]");
    const AnswerKey key = load_key(o.key);
    std::vector<Problem> problems;
    if (o.json) {
        // the JSON report is one document: it is built in memory (a class, not a million rows)
        const GradeReport report = grade_submissions_file(key, o.submissions);
        if (!o.out.empty()) write_report_file(report, o.out);
        std::cout << report_json(report).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
        problems = report.problems;
    } else if (!o.out.empty()) {
        // streamed into a temporary file and renamed: memory stays flat, no partial report
        write_file_atomically(o.out, [&](std::ostream& out) {
            problems = grade_submissions_to_csv(key, o.submissions, out).problems;
        });
    } else {
        problems = grade_submissions_to_csv(key, o.submissions, std::cout).problems;
    }
    std::cout.flush();
    if (!problems.empty()) {
        std::cerr << "hamilton grade: " << problems.size() << " row(s) of " << o.submissions << " were not graded:\n";
        std::size_t shown = 0;
        for (const Problem& p : problems) {
            if (++shown > 20) {
                std::cerr << "  … and " << problems.size() - 20 << " more (see --json)\n";
                break;
            }
            std::cerr << "  " << o.submissions << ":" << p.line << ": " << p.reason << "\n";
        }
    }
    return 0;
}

}  // namespace

void add_grade_commands(CLI::App& app, int& exit_code) {
    {
        auto* cmd = app.add_subcommand("check", "Grade one typed answer to one exercise, with feedback");
        auto o = std::make_shared<CheckOptions>();
        cmd->add_option("family", o->family, "the exercise family (see `hamilton families`)");
        cmd->add_option("params", o->params, "parameters as NAME=VALUE, e.g. p=\"2+3i+k\"");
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
        cmd->add_option("submissions", o->submissions, "CSV with header student,variant,question,answer");
        cmd->add_option("--out", o->out, "write the per-answer report CSV here");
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
