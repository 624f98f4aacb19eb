// assimp's error strings, cut to a length a person can read. Some of its
// parsers quote the rest of the file in their message (5.2.5's number
// parser: `Cannot parse string "<everything after the bad number>" as a
// real number`), which put megabytes into a last-error string.
#pragma once

#include <string>

namespace fcg::mesh {

// `why` with any quoted run longer than kMaxQuoted characters cut to its
// start plus "...", then, if still longer than kMaxMessage, its start and
// end joined by " ... ". Short messages come back unchanged.
std::string shortened_reader_message(const std::string &why);

inline constexpr std::size_t kMaxQuoted = 60;
inline constexpr std::size_t kMaxMessage = 400;

}  // namespace fcg::mesh
