// Text helpers of the grader: trimming, quoting, UTF-8 validation, CSV cells.
#include "grader/cells.h"

#include <cctype>
#include <cstdint>
#include <cstring>

namespace hamilton {

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}


std::string csv_id_cell(const std::string& v) {
    const bool quote = v.find_first_of(",\"\r\n") != std::string::npos || (!v.empty() && (v.front() == ' ' || v.back() == ' '));
    if (!quote) return v;
    std::string out = "\"";
    for (char c : v) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

std::string csv_cell(const std::string& s) {
    if (!s.empty() && std::strchr("=+-@\t\r", s[0])) return csv_id_cell('\'' + s);
    return csv_id_cell(s);
}

}  // namespace hamilton
