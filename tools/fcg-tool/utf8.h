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

// s as it may go to a terminal: C0 and C1 control characters (and DEL),
// which could move the cursor or recolour it, as \xNN or \u00NN; the rest,
// malformed bytes included, unchanged. For human output; JSON and SVG
// escape on their own.
std::string terminal_text(const std::string &s);

// What stands in for a byte that starts no well-formed sequence: U+FFFD.
constexpr const char *kReplacementCharacter = "\xEF\xBF\xBD";

}  // namespace fcg::tool
