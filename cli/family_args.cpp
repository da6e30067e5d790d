// NAME=VALUE argument parsing for family commands.
#include "cli/family_args.h"

#include "families/expression/exercise.h"
#include "families/family.h"

namespace hamilton::cli {

const Family& family_or_usage_error(const std::string& name) {
    const Family* f = find_family(name);
    if (!f) throw UsageError("unknown family \"" + name + "\" (see `hamilton families`)");
    return *f;
}

const Family& expression_or_usage_error(const std::string& expression, const Params& values) {
    try {
        return expression::expression_family(expression::single_ask(expression, values));
    } catch (const expression::DefinitionError& e) {
        if (e.column() > 0) throw UsageError("--expr:" + std::to_string(e.column()) + ": " + e.what());
        if (e.field().rfind("given.", 0) == 0) throw UsageError(e.field().substr(6) + ": " + e.what());
        throw UsageError(std::string("--expr: ") + e.what());
    }
}

Params parse_assignments(const std::vector<std::string>& args) {
    Params out;
    for (const auto& a : args) {
        const auto eq = a.find('=');
        if (eq == std::string::npos || eq == 0)
            throw UsageError("parameter \"" + a + "\" is not of the form NAME=VALUE");
        const std::string name = a.substr(0, eq);
        for (const auto& [n, v] : out)
            if (n == name) throw UsageError("parameter \"" + name + "\" is given twice");
        out.emplace_back(name, a.substr(eq + 1));
    }
    return out;
}

}  // namespace hamilton::cli
