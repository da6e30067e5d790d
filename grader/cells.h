// Text shared by the key reader, the submissions reader and the report: trimming, quoting,
// UTF-8 and CSV cells (internal to grader/; scores are common/number_format.h's).
#pragma once

#include "common/text.h"

#include <cstddef>
#include <string>
#include <string_view>

namespace hamilton {

/// s in ASCII lower case (question ids match case-insensitively).
std::string lower(std::string s);
/// One RFC 4180 cell: quoted when needed, and a leading = + - @ tab or CR neutralised with
/// an apostrophe so a spreadsheet never runs it as a formula. For what people wrote: names,
/// answers, messages.
std::string csv_cell(const std::string& s);
/// One RFC 4180 cell, quoted when needed and otherwise as it is: for identifiers (student and
/// question ids), which an LMS matches character for character, so `-s1` must stay `-s1`.
std::string csv_id_cell(const std::string& s);

}  // namespace hamilton
