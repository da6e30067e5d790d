// Reading NAME=VALUE arguments for a family (shared by solve and check).
#pragma once

#include "common/error.h"

#include "families/solution.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace hamilton {
class Family;
}

namespace hamilton::cli {

/// A usage error: printed as one line, exit status 2.
struct UsageError : Error {
    explicit UsageError(const std::string& message) : Error(message, Status::usage) {}
};

/// The family of that name, or UsageError listing how to see the names.
const Family& family_or_usage_error(const std::string& name);

/// The family of a teacher's expression with these fixed values (`solve --expr "p q conj(p)"
/// p=… q=…`); a mistake in it is a UsageError naming its column: `--expr:7: unknown name "x"`.
const Family& expression_or_usage_error(const std::string& expression, const Params& values);

/// NAME=VALUE pairs in the given order; UsageError for a malformed one or a repeated name.
Params parse_assignments(const std::vector<std::string>& args);

}  // namespace hamilton::cli
