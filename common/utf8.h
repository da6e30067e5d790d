// UTF-8 checked strictly: what CSV files and answers must be before they are read.
#pragma once

#include <string_view>

namespace hamilton {

/// True if s is valid UTF-8 (no overlong forms, no surrogates, nothing above U+10FFFF).
bool valid_utf8(std::string_view s);

}  // namespace hamilton
