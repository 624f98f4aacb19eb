#include "json_reader.h"

#include <charconv>
#include <cmath>

namespace fcg::tool {
namespace {

class Parser {
public:
    explicit Parser(const std::string &t) : t_(t) {}

    bool document(JsonValue &v, std::string &error) {
        if (!value(v, 0)) {
            error = error_ + " at byte " + std::to_string(pos_);
            return false;
        }
        skip();
        if (pos_ != t_.size()) {
            error = "unexpected text after the JSON document at byte " + std::to_string(pos_);
            return false;
        }
        return true;
    }

private:
    void skip() {
        while (pos_ < t_.size() && (t_[pos_] == ' ' || t_[pos_] == '\n' || t_[pos_] == '\r' || t_[pos_] == '\t')) ++pos_;
    }
    bool fail(const char *why) {
        error_ = why;
        return false;
    }
    bool literal(const char *word) {
        const std::string w(word);
        if (t_.compare(pos_, w.size(), w) != 0) return fail("invalid literal");
        pos_ += w.size();
        return true;
    }
    bool string(std::string &out) {
        ++pos_;  // opening quote
        while (pos_ < t_.size() && t_[pos_] != '"') {
            char c = t_[pos_++];
            if (static_cast<unsigned char>(c) < 0x20) return fail("control character in a string");
            if (c == '\\') {
                if (pos_ >= t_.size()) return fail("unterminated escape");
                const char e = t_[pos_++];
                switch (e) {
                    case '"': case '\\': case '/': out += e; break;
                    case 'n': out += '\n'; break;
                    case 't': out += '\t'; break;
                    case 'r': out += '\r'; break;
                    case 'b': out += '\b'; break;
                    case 'f': out += '\f'; break;
                    case 'u':
                        // Only what fcg-tool's inputs need: keep the escape as text.
                        if (pos_ + 4 > t_.size()) return fail("short \\u escape");
                        out += "\\u" + t_.substr(pos_, 4);
                        pos_ += 4;
                        break;
                    default: return fail("invalid escape");
                }
            } else {
                out += c;
            }
        }
        if (pos_ >= t_.size()) return fail("unterminated string");
        ++pos_;
        return true;
    }
    bool value(JsonValue &v, int depth) {
        if (depth > 200) return fail("nesting deeper than 200 levels");
        skip();
        if (pos_ >= t_.size()) return fail("unexpected end of input");
        const char c = t_[pos_];
        if (c == '{') {
            v.kind = JsonValue::Kind::kObject;
            ++pos_;
            skip();
            if (pos_ < t_.size() && t_[pos_] == '}') { ++pos_; return true; }
            while (true) {
                skip();
                if (pos_ >= t_.size() || t_[pos_] != '"') return fail("expected a string key");
                std::string key;
                if (!string(key)) return false;
                skip();
                if (pos_ >= t_.size() || t_[pos_] != ':') return fail("expected ':'");
                ++pos_;
                if (!value(v.object[key], depth + 1)) return false;
                skip();
                if (pos_ < t_.size() && t_[pos_] == ',') { ++pos_; continue; }
                if (pos_ < t_.size() && t_[pos_] == '}') { ++pos_; return true; }
                return fail("expected ',' or '}'");
            }
        }
        if (c == '[') {
            v.kind = JsonValue::Kind::kArray;
            ++pos_;
            skip();
            if (pos_ < t_.size() && t_[pos_] == ']') { ++pos_; return true; }
            while (true) {
                v.array.emplace_back();
                if (!value(v.array.back(), depth + 1)) return false;
                skip();
                if (pos_ < t_.size() && t_[pos_] == ',') { ++pos_; continue; }
                if (pos_ < t_.size() && t_[pos_] == ']') { ++pos_; return true; }
                return fail("expected ',' or ']'");
            }
        }
        if (c == '"') {
            v.kind = JsonValue::Kind::kString;
            return string(v.string);
        }
        if (c == 't') { v.kind = JsonValue::Kind::kBool; v.boolean = true; return literal("true"); }
        if (c == 'f') { v.kind = JsonValue::Kind::kBool; return literal("false"); }
        if (c == 'n') { v.kind = JsonValue::Kind::kNull; return literal("null"); }
        v.kind = JsonValue::Kind::kNumber;
        const char *begin = t_.data() + pos_, *end = t_.data() + t_.size();
        if (*begin == '+') return fail("invalid number");
        const auto r = std::from_chars(begin, end, v.number);
        if (r.ec != std::errc() || !std::isfinite(v.number)) return fail("invalid number");
        pos_ += static_cast<std::size_t>(r.ptr - begin);
        return true;
    }

    const std::string &t_;
    std::size_t pos_ = 0;
    std::string error_;
};

}  // namespace

const JsonValue *JsonValue::find(const std::string &key) const {
    if (kind != Kind::kObject) return nullptr;
    auto it = object.find(key);
    return it == object.end() ? nullptr : &it->second;
}

bool parse_json(const std::string &text, JsonValue &out, std::string &error) {
    out = JsonValue{};
    return Parser(text).document(out, error);
}

}  // namespace fcg::tool
