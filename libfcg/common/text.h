// Text that does not depend on the host's locale: numbers in messages
// formatted without it (std::to_chars), so a host program's setlocale()
// never turns 0.5 into "0,5"; system errors in English; ASCII case.
#pragma once

#include <string>

#include <Eigen/Core>

namespace fcg {

std::string number_text(double value, int significant = 9);
std::string point_text(const Eigen::Vector3d &p, int significant = 9);  // "(x, y, z)"
// strerror's text for errno value `err` in the C locale ("No such file or
// directory"), whatever the host's setlocale() or uselocale().
std::string system_error_text(int err);
// A..Z to a..z and nothing else, for matching names such as file
// extensions: tolower() follows the locale (a Turkish one keeps 'I', or
// makes it a dotless i).
inline char ascii_lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

}  // namespace fcg
