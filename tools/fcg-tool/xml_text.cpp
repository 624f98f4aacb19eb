#include "xml_text.h"

#include "utf8.h"

namespace fcg::tool {

std::string xml_text(const std::string &s) {
    std::string out;
    for (size_t i = 0; i < s.size();) {
        uint32_t cp = 0;
        const size_t len = utf8_sequence(s, i, cp);
        // XML 1.0 allows neither control characters (tab, newline and
        // return aside) nor U+FFFE/U+FFFF; in an attribute those three
        // would be normalised to spaces, so they go too.
        if (len == 0 || cp < 0x20 || cp == 0xFFFE || cp == 0xFFFF) {
            out += kReplacementCharacter;
            i += len ? len : 1;  // a whole disallowed character, or one stray byte
            continue;
        }
        switch (cp) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default: out.append(s, i, len);
        }
        i += len;
    }
    return out;
}

}  // namespace fcg::tool
