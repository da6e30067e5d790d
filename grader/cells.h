// Text shared by the key reader, the submissions reader and the report: trimming, quoting,
// UTF-8 and CSV cells (internal to grader/; scores are common/number_format.h's).
#pragma once

#include "common/text.h"

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <string>
#include <string_view>

namespace hamilton {

/// s in ASCII lower case (question ids match case-insensitively).
std::string lower(std::string s);
/// s in double quotes for a message, cut after `max` bytes with "…".
std::string quote_text(std::string_view s, std::size_t max = 40);
/// One RFC 4180 cell: quoted when needed, and a leading = + - @ tab or CR neutralised with
/// an apostrophe so a spreadsheet never runs it as a formula. For what people wrote: names,
/// answers, messages.
std::string csv_cell(const std::string& s);
/// One RFC 4180 cell, quoted when needed and otherwise as it is: for identifiers (student and
/// question ids), which an LMS matches character for character, so `-s1` must stay `-s1`.
std::string csv_id_cell(const std::string& s);

/// A JSON value as the text a teacher would write it: a string as it is, a number or a
/// boolean as JSON writes it (0.001, true). The key's params and grading options, and
/// compare's options, are read from this text.
std::string json_text(const nlohmann::ordered_json& v);

}  // namespace hamilton
