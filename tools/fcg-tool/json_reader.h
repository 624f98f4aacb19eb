// A small JSON reader for fcg-tool's inputs (contact sets). Numbers are read
// with std::from_chars, so the C locale never matters.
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
