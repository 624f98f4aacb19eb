// A small JSON reader for fcg-tool's inputs (contact sets), strict RFC 8259:
// a key twice in one object, a trailing comma, and numbers such as .5, 5.,
// 01 or +1 are errors; \u escapes (surrogate pairs too) become UTF-8; a
// leading UTF-8 byte order mark is skipped. Numbers are read with
// std::from_chars, so the C locale never matters.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fcg::tool {

struct JsonValue {
    enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject } kind = Kind::kNull;
    bool boolean = false;
    double number = 0;
    std::string string;
    std::vector<JsonValue> array;
    std::map<std::string, JsonValue> object;

    const JsonValue *find(const std::string &key) const;  // nullptr unless an object with key
};

// Parses a whole document; on failure returns false and says where in `error`.
bool parse_json(const std::string &text, JsonValue &out, std::string &error);

}  // namespace fcg::tool
