#include "mesh/reader_message.h"

namespace fcg::mesh {

namespace {

// The first n bytes of s, fewer if that would split a UTF-8 character.
std::string head(const std::string &s, std::size_t n) {
    if (n >= s.size()) return s;
    while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;
    return s.substr(0, n);
}

// The bytes of s from about `from` on, starting at a character.
std::string tail(const std::string &s, std::size_t from) {
    while (from < s.size() && (static_cast<unsigned char>(s[from]) & 0xC0) == 0x80) ++from;
    return s.substr(from);
}

// Cut one quoted run: keep its first characters and say how long it was.
std::string cut_quote(const std::string &quoted) {
    if (quoted.size() <= kMaxQuoted) return quoted;
    return head(quoted, kMaxQuoted / 2) + "... (" + std::to_string(quoted.size()) + " characters)";
}

}  // namespace

std::string shortened_reader_message(const std::string &why) {
    if (why.size() <= kMaxMessage) return why;
    // The run between the first '"' and the last '"' is what a parser
    // quoted; file content (COLLADA's XML, say) may hold quotes of its own,
    // so the outermost pair is taken, not the first.
    std::string out = why;
    const std::size_t open = why.find('"');
    const std::size_t close = why.rfind('"');
    if (open != std::string::npos && close > open + 1)
        out = why.substr(0, open + 1) + cut_quote(why.substr(open + 1, close - open - 1)) + why.substr(close);
    if (out.size() <= kMaxMessage) return out;
    const std::size_t end = kMaxMessage / 4;
    return head(out, kMaxMessage - end - 5) + " ... " + tail(out, out.size() - end);
}

}  // namespace fcg::mesh
