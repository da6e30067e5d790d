// Text from outside (CSV cells, answers): UTF-8 checked strictly, edge blanks trimmed, markup escaped.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace hamilton {

/// True if s is valid UTF-8 (no overlong forms, no surrogates, nothing above U+10FFFF).
bool valid_utf8(std::string_view s);

/// The number of code points of UTF-8 text ("√2/2" is four), valid UTF-8 assumed.
std::size_t code_points(std::string_view s);

/// s without the leading and trailing characters in `blanks`: by default spaces and tabs (a
/// CSV cell as typed around its value); printers pass " \t\n" for text that ends a line.
std::string trim(std::string_view s, std::string_view blanks = " \t");

/// The parts with `sep` between each two: join({"a", "b"}, ", ") is "a, b".
std::string join(const std::vector<std::string>& parts, std::string_view sep);

/// The name of `names` closest to a misspelling `s` (edit distance ≤ 2; the first of the
/// closest), or "" when none is that close: the "did you mean …?" of every message.
std::string nearest_name(std::string_view s, const std::vector<std::string>& names);

/// s in double quotes for a message, cut after `max` bytes with "…".
std::string quote_text(std::string_view s, std::size_t max = 40);

/// s safe as HTML or XML text and attribute values: & < > " ' as entities, control
/// characters but tab and newline dropped, invalid UTF-8 as U+FFFD.
std::string markup_escape(std::string_view s);

}  // namespace hamilton
