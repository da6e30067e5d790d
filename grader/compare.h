// `hamilton compare`: the equivalence engine alone, one JSON line in, one JSON line out.
#pragma once

#include "algebra/value.h"
#include "families/grading_options.h"

#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

namespace hamilton {

/// One line of CONTRACT.md's compare protocol: {"id", "kind", "expected", "answer"
/// [, "mode": "exact"|"auto"|"numeric"] [, "tolerance": T]} → {"id", "equal", "parsed"}
/// or {"id", "error"} (bad JSON, unknown kind, unreadable expected or answer, an expected
/// value that is not of the kind). `id` is echoed as given (null when absent or unreadable).
/// Default mode exact: decimals are the exact fractions they are. Never throws.
std::string compare_line(std::string_view line);

/// What the fast exact path decided: equal or not (both proven), and the answer as read.
struct FastVerdict {
    bool equal = false;
    std::string parsed;
};

/// The fast exact path (algebra/fast_reader.h) that compare_line tries first: both strings
/// read in ℚ(√2, √3, …) without GiNaC, compared term by term after the kind adaptation of
/// adapt(). Only where the verdict is exact equality alone (mode exact, or auto without
/// decimals in the answer; never numeric, never polar); nullopt whenever either reader
/// declines or the expected value does not adapt (the slow path then words the error). A
/// Surd is canonical, so equal is proven and so is different.
std::optional<FastVerdict> fast_verdict(const std::string& expected_text, const std::string& answer_text, Kind kind,
                                        GradingMode mode);

/// compare_line for every line of `in`, in order, each answer flushed as it is written.
/// Returns the number of lines read.
std::size_t compare_stream(std::istream& in, std::ostream& out);

}  // namespace hamilton
