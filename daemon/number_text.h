// Numbers in fcgd's messages: "%g" ("20", "0.5", "-1e-09"), not
// std::to_string's "20.000000". fcgd never sets a locale, so the C one holds.
#pragma once

#include <cstdio>
#include <string>

namespace fcgd {

inline std::string number_text(double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
}

}  // namespace fcgd
