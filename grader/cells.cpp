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

std::string quote_text(std::string_view s, std::size_t max) {
    std::string out = "\"";
    if (s.size() > max) {
        out += std::string(s.substr(0, max));
        out += "…";
    } else {
        out += std::string(s);
    }
    return out + "\"";
}

std::string csv_cell(const std::string& s) {
    std::string v = s;
    if (!v.empty() && std::strchr("=+-@\t\r", v[0])) v.insert(v.begin(), '\'');
    const bool quote = v.find_first_of(",\"\r\n") != std::string::npos || (!v.empty() && (v.front() == ' ' || v.back() == ' '));
    if (!quote) return v;
    std::string out = "\"";
    for (char c : v) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

}  // namespace hamilton
