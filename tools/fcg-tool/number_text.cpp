#include "number_text.h"

#include <charconv>
#include <cmath>

namespace fcg::tool {

std::string shortest_text(double d) {
    if (!std::isfinite(d)) return "null";
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, d);
    return std::string(buf, r.ptr);
}

std::string fixed_text(double d, int decimals) {
    if (!std::isfinite(d)) return "nan";
    char buf[400];  // 309 digits of DBL_MAX, a sign, a point and the decimals
    const auto r = std::to_chars(buf, buf + sizeof buf, d, std::chars_format::fixed, decimals);
    std::string s(buf, r.ec == std::errc() ? r.ptr : buf);
    if (s.size() > 1 && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
    return s;
}

}  // namespace fcg::tool
