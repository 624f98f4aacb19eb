// Text from outside (a mesh's file name) made safe inside XML attributes and
// elements: markup characters escaped, and anything XML 1.0 does not allow
// (bytes that are not well-formed UTF-8, control characters, U+FFFE/U+FFFF)
// replaced by U+FFFD, so the document always parses.
#pragma once

#include <string>

namespace fcg::tool {

std::string xml_text(const std::string &s);

}  // namespace fcg::tool
