// UTF-8 as it arrives from outside (file names are bytes): which sequences
// are well-formed, so that fcg-tool's JSON and SVG are always valid text.
#pragma once

#include <cstdint>
#include <string>

namespace fcg::tool {

// The length of the well-formed UTF-8 sequence at s[i] (RFC 3629: shortest
// forms only, no surrogates, at most U+10FFFF) and its code point in cp, or
// 0 when the byte at i starts none.
size_t utf8_sequence(const std::string &s, size_t i, uint32_t &cp);

// Appends code point cp (at most U+10FFFF, no surrogate) as UTF-8.
void utf8_append(std::string &out, uint32_t cp);

// What stands in for a byte that starts no well-formed sequence: U+FFFD.
constexpr const char *kReplacementCharacter = "\xEF\xBF\xBD";

}  // namespace fcg::tool
