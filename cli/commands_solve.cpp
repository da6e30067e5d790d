// `hamilton solve` and `hamilton families`.
#include "cli/commands_solve.h"

#include "cli/family_args.h"
#include "families/family.h"
#include "generator/latex_printer.h"
#include "generator/printers.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iostream>

namespace hamilton::cli {

namespace {

std::string param_type_name(ParamType t) {
    switch (t) {
        case ParamType::complex: return "complex";
        case ParamType::quaternion: return "quaternion";
        case ParamType::point: return "point";
        case ParamType::axis: return "axis";
        case ParamType::angle: return "angle";
        case ParamType::scalar: return "number";
        case ParamType::arg_range: return "range";
        case ParamType::matrix: return "matrix";
    }
    return "?";
}

}  // namespace

void add_solve_commands(CLI::App& app, int& exit_code) {
    auto* solve = app.add_subcommand("solve", "Solve one exercise exactly, with every step");
    struct Options {
        std::string family, expression;
        std::vector<std::string> params;
        bool text = false, latex = false, json = false;
    };
    auto opt = std::make_shared<Options>();
    solve->add_option("family", opt->family, "the exercise family (see `hamilton families`)");
    solve->add_option("--expr", opt->expression, "a teacher's expression instead of a family, e.g. --expr \"p q conj(p)\" p=2+3i+k q=1-j");
    solve->add_option("params", opt->params, "parameters as NAME=VALUE, e.g. point=\"(1,2,3)\" angle=120deg");
    auto* t = solve->add_flag("--text", opt->text, "plain text for the terminal (default)");
    auto* l = solve->add_flag("--latex", opt->latex, "LaTeX");
    auto* j = solve->add_flag("--json", opt->json, "JSON as in CONTRACT.md");
    t->excludes(l)->excludes(j);
    l->excludes(j);
    solve->callback([opt, &exit_code] {
        try {
            std::vector<std::string> args = opt->params;
            if (!opt->expression.empty() && !opt->family.empty()) args.insert(args.begin(), opt->family);  // a value, not a family
            if (opt->expression.empty() && opt->family.empty()) throw UsageError("give a family (see `hamilton families`) or --expr \"…\"");
            const Params params = parse_assignments(args);
            const Family& f = opt->expression.empty() ? family_or_usage_error(opt->family) : expression_or_usage_error(opt->expression, params);
            const Solution s = f.solve(opt->expression.empty() ? params : Params{});
            if (opt->json)
                std::cout << render_json(s).dump(2) << "\n";
            else if (opt->latex)
                std::cout << render_latex(s);
            else
                std::cout << render_text(s);
        } catch (const ParamError& e) {
            throw UsageError((opt->expression.empty() ? opt->family : "--expr") + ": " + e.param() + ": " + e.what());  // with the family for context
        }
    });

    auto* families = app.add_subcommand("families", "List the exercise families and their parameters");
    families->callback([] {
        std::cout << "Drawn exercises keep the balance by default: every variant's answers as long, and its\n"
                     "denominators as large, as the exercise's usual work (docs/SHEETS.md; draw: {balance: false}).\n\n";
        for (const Family* f : all_families()) {
            std::cout << f->name() << " — " << f->summary() << "\n";
            for (const auto& p : f->params())
                std::cout << "    " << p.name << " (" << param_type_name(p.type) << "): " << p.description
                          << (p.default_text.empty() ? "" : " [default " + p.default_text + "]") << "\n";
            if (const DrawRules rules = f->draw_rules(); !rules.empty())
                std::cout << "    draw: " << rules.describe() << "\n";
            for (const std::string& name : f->draw_rules().same_in_every_variant)
                std::cout << "    " << name << ": the same in every variant (draw: {" << name << ": [2, 6]} draws it per variant)\n";
            if (f->parts().size() > 1) {
                std::cout << "    parts:";
                for (const auto& part : f->parts()) std::cout << " " << part.name << " (" << kind_name(part.kind) << ")";
                std::cout << "\n";
            }
        }
        std::cout << "\nAn exercise no family has is written as expressions: given values, then ask: \"p q conj(p)\"\n"
                     "or named parts (docs/EXERCISES.md; hamilton solve --expr \"p q conj(p)\" p=2+3i+k q=1-j).\n";
    });
}

}  // namespace hamilton::cli
