// format_decimal (number_format.h): fmt's fixed notation, trimmed.
#include "common/number_format.h"

#include "common/error.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace hamilton {

std::string format_decimal(double x, int places) {
    if (!std::isfinite(x)) throw InternalError("format_decimal(): not a finite number");
    if (places < 0) throw InternalError("format_decimal(): a negative number of places");
    std::string s = fmt::format("{:.{}f}", x, places);  // fmt ignores the locale without 'L'
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
}

}  // namespace hamilton
