// `hamilton check`'s request made into one prepared question, every refusal one line.
#include "grader/check_request.h"

#include "common/error.h"
#include "families/steps.h"
#include "grader/cells.h"

#include <algorithm>

namespace hamilton {

namespace {

[[noreturn]] void refuse(const std::string& why) { throw Error(why, Error::Status::usage); }

void check_params(const Family& family, const Params& params) {
    const auto infos = family.params();
    std::vector<std::string> names;
    for (const auto& p : infos) names.push_back(p.name);
    for (const auto& [name, value] : params)
        if (std::find(names.begin(), names.end(), name) == names.end())
            refuse("unknown parameter \"" + name + "\" for " + std::string(family.name()) + " (parameters: " + join(names, ", ") + ")");
}

/// The part as the family spells it ("" for a single answer).
std::string part_of(const CheckRequest& r) {
    const Family& family = *r.family;
    std::vector<PartInfo> parts;
    try {
        parts = family.parts_for(r.params);
    } catch (const ParamError&) {
        parts = family.parts();  // the parameter's own error comes when the question is prepared
    }
    const bool single = parts.size() == 1 && parts[0].name.empty();
    if (r.part && family.steps().find(*r.part)) return *r.part;  // asked in steps (ask: steps)
    std::vector<std::string> names;
    for (const auto& p : parts) names.push_back(p.name);
    if (single) {
        if (r.part) refuse(std::string(family.name()) + " has no parts; leave out --part");
        return "";
    }
    if (!r.part) refuse(std::string(family.name()) + " has parts " + join(names, ", ") + ": choose one with --part");
    // part names match case-insensitively, as question ids do in grade (--part Area)
    for (const auto& n : names)
        if (lower(n) == lower(*r.part)) return n;
    refuse(std::string(family.name()) + " has no part \"" + *r.part + "\" (parts: " + join(names, ", ") + ")");
}

/// The flags, by the one reader of grading options.
GradingOptions options_of(const CheckRequest& r) {
    GradingOptions options;
    for (const auto& [flag, value] : {std::pair<const char*, const std::optional<std::string>*>{"mode", &r.mode},
                                      {"form", &r.form}, {"tolerance", &r.tolerance}})
        if (*value)
            if (auto why = set_grading_option(options, flag, **value)) refuse(std::string("--") + flag + ": " + *why);
    if (r.tolerance) {
        if (r.mode && options.mode != GradingMode::numeric) refuse("--tolerance applies to --mode numeric only");
        options.mode = GradingMode::numeric;
    }
    return options;
}

}  // namespace

CheckQuestion prepare_check(const CheckRequest& r) {
    if (!r.family) refuse("name a family (see `hamilton families`)");
    check_params(*r.family, r.params);
    const std::string part = part_of(r);
    CheckQuestion out;
    out.options = options_of(r);
    try {
        out.question = prepare_question(*r.family, r.params, part);
    } catch (const ParamError& e) {
        refuse(std::string(r.family->name()) + ": " + e.param() + ": " + e.what());
    } catch (const LookupError& e) {
        refuse(e.what());
    }
    return out;
}

}  // namespace hamilton
