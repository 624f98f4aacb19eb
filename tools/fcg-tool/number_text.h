// Numbers as text without the C locale (std::to_chars), for fcg-tool's JSON
// and SVG output: a setlocale() anywhere never turns 0.5 into "0,5".
#pragma once

#include <string>

namespace fcg::tool {

// Shortest text that reads back to the same double ("null" when not finite).
std::string shortest_text(double d);

// Exactly `decimals` decimals (as printf's %.*f in the C locale), with no
// minus sign on a value that rounds to zero; "nan" when not finite.
std::string fixed_text(double d, int decimals);

}  // namespace fcg::tool
