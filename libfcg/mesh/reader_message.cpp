#include "mesh/reader_message.h"

namespace fcg::mesh {

namespace {

// Cut one quoted run: keep its first characters and say how long it was.
std::string cut_quote(const std::string &quoted) {
    if (quoted.size() <= kMaxQuoted) return quoted;
    return quoted.substr(0, kMaxQuoted / 2) + "... (" + std::to_string(quoted.size()) + " characters)";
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
    const std::size_t tail = kMaxMessage / 4;
    return out.substr(0, kMaxMessage - tail - 5) + " ... " + out.substr(out.size() - tail);
}

}  // namespace fcg::mesh
