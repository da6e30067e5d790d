// `hamilton compare`: the equivalence engine alone, one JSON line in, one JSON line out.
#pragma once

#include <iosfwd>
#include <string>
#include <string_view>

namespace hamilton {

/// One line of CONTRACT.md's compare protocol: {"id", "kind", "expected", "answer"
/// [, "mode": "exact"|"auto"|"numeric"] [, "tolerance": T]} → {"id", "equal", "parsed"}
/// or {"id", "error"} (bad JSON, unknown kind, unreadable expected or answer, an expected
/// value that is not of the kind). `id` is echoed as given (null when absent or unreadable).
/// Default mode exact: decimals are the exact fractions they are. Never throws.
std::string compare_line(std::string_view line);

/// compare_line for every line of `in`, in order, each answer flushed as it is written.
/// Returns the number of lines read.
std::size_t compare_stream(std::istream& in, std::ostream& out);

}  // namespace hamilton
