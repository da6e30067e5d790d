// The report's CSV rows, shared by the streamed report and the collected one (internal to grader/).
#pragma once

#include "grader/grade.h"

#include <cstddef>
#include <string>

namespace hamilton {

/// The report's header line, CRLF-terminated.
extern const char* const kReportHeader;
/// One graded answer as a report row.
std::string csv_row(const std::string& student, long variant, const GradedAnswer& a);
/// A student's TOTAL row.
std::string csv_total_row(const std::string& student, long variant, double total, double max, std::size_t correct);

}  // namespace hamilton
