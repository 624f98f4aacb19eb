#include "json_writer.h"

#include <cstdio>

#include "number_text.h"
#include "utf8.h"

namespace fcg::tool {

// JSON text is UTF-8: a byte that starts no well-formed sequence (a file
// name is just bytes) becomes U+FFFD rather than invalid output.
std::string json_escape(const std::string &s) {
    std::string out = "\"";
    for (size_t i = 0; i < s.size();) {
        uint32_t cp = 0;
        const size_t len = utf8_sequence(s, i, cp);
        if (len == 0) {
            out += kReplacementCharacter;
            ++i;
            continue;
        }
        switch (cp) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\n': out += "\\n"; break;
            case '\r': out += "\\r"; break;
            case '\t': out += "\\t"; break;
            default:
                if (cp < 0x20) {
                    char buf[8];
                    std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(cp));
                    out += buf;
                } else {
                    out.append(s, i, len);
                }
        }
        i += len;
    }
    return out + "\"";
}

void JsonWriter::newline() {
    out_ += '\n';
    out_.append(2 * first_.size(), ' ');
}

void JsonWriter::separate() {
    if (after_key_) {
        after_key_ = false;
        return;
    }
    if (first_.empty()) return;
    if (!first_.back()) out_ += ',';
    first_.back() = false;
    // Arrays of numbers stay on one line; objects and nested containers break.
    if (!is_array_.back()) newline();
}

JsonWriter &JsonWriter::begin_object() {
    separate();
    out_ += '{';
    first_.push_back(true);
    is_array_.push_back(false);
    return *this;
}

JsonWriter &JsonWriter::end_object() {
    const bool empty = first_.back();
    first_.pop_back();
    is_array_.pop_back();
    if (!empty) newline();
    out_ += '}';
    if (first_.empty()) out_ += '\n';
    return *this;
}

JsonWriter &JsonWriter::begin_array() {
    separate();
    out_ += '[';
    first_.push_back(true);
    is_array_.push_back(true);
    return *this;
}

JsonWriter &JsonWriter::end_array() {
    first_.pop_back();
    is_array_.pop_back();
    out_ += ']';
    return *this;
}

JsonWriter &JsonWriter::key(const std::string &k) {
    separate();
    out_ += json_escape(k);
    out_ += ": ";
    after_key_ = true;
    return *this;
}

JsonWriter &JsonWriter::value(const std::string &s) {
    separate();
    out_ += json_escape(s);
    return *this;
}

JsonWriter &JsonWriter::value(double d) {
    separate();
    out_ += shortest_text(d);  // "null" when not finite
    return *this;
}

JsonWriter &JsonWriter::value(int64_t i) {
    separate();
    out_ += std::to_string(i);
    return *this;
}

JsonWriter &JsonWriter::value(uint64_t u) {
    separate();
    out_ += std::to_string(u);
    return *this;
}

JsonWriter &JsonWriter::value(bool b) {
    separate();
    out_ += b ? "true" : "false";
    return *this;
}

JsonWriter &JsonWriter::null() {
    separate();
    out_ += "null";
    return *this;
}

JsonWriter &JsonWriter::vec3(const double v[3]) {
    begin_array();
    for (int k = 0; k < 3; ++k) value(v[k]);
    return end_array();
}

}  // namespace fcg::tool
