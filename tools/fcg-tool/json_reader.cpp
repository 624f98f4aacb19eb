#include "json_reader.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

#include "json_writer.h"
#include "utf8.h"

namespace fcg::tool {
namespace {

class Parser {
public:
    explicit Parser(const std::string &t) : t_(t) {}

    bool document(JsonValue &v, std::string &error) {
        // RFC 8259 8.1 lets a parser ignore a leading byte order mark; this one
        // does (byte offsets still count it).
        if (t_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;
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
    enum class Next { kMore, kEnd, kError };

    void skip() {
        while (pos_ < t_.size() && (t_[pos_] == ' ' || t_[pos_] == '\n' || t_[pos_] == '\r' || t_[pos_] == '\t')) ++pos_;
    }
    bool at(char c) const { return pos_ < t_.size() && t_[pos_] == c; }
    bool fail(std::string why) {
        error_ = std::move(why);
        return false;
    }
    bool literal(const char *word) {
        const std::string w(word);
        if (t_.compare(pos_, w.size(), w) != 0) return fail("invalid literal");
        pos_ += w.size();
        return true;
    }
    // Four hex digits at pos_, consumed.
    bool hex4(uint32_t &out) {
        if (pos_ + 4 > t_.size()) return false;
        out = 0;
        for (int k = 0; k < 4; ++k) {
            const char h = t_[pos_ + k];
            const int d = h >= '0' && h <= '9' ? h - '0' : h >= 'a' && h <= 'f' ? h - 'a' + 10
                        : h >= 'A' && h <= 'F' ? h - 'A' + 10 : -1;
            if (d < 0) return false;
            out = out << 4 | static_cast<uint32_t>(d);
        }
        pos_ += 4;
        return true;
    }
    // \uXXXX (pos_ after the u) as UTF-8; a surrogate pair is one code point.
    // Errors are reported at the backslash.
    bool unicode_escape(std::string &out) {
        const std::size_t start = pos_ - 2;
        uint32_t cp = 0, low = 0;
        const char *error = nullptr;
        if (!hex4(cp)) error = "invalid \\u escape";
        else if (cp >= 0xDC00 && cp <= 0xDFFF) error = "unpaired surrogate in a \\u escape";
        else if (cp >= 0xD800 && cp <= 0xDBFF) {
            bool paired = false;
            if (t_.compare(pos_, 2, "\\u") == 0) {
                pos_ += 2;
                paired = hex4(low) && low >= 0xDC00 && low <= 0xDFFF;
            }
            if (paired) cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
            else error = "unpaired surrogate in a \\u escape";
        }
        if (error) {
            pos_ = start;
            return fail(error);
        }
        utf8_append(out, cp);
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
                        if (!unicode_escape(out)) return false;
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
    // RFC 8259's number: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
    // (so not .5, 5., 01 or +1), finite as a double.
    bool number(double &out) {
        std::size_t i = pos_;
        const auto digits = [&] {
            const std::size_t from = i;
            while (i < t_.size() && t_[i] >= '0' && t_[i] <= '9') ++i;
            return i > from;
        };
        if (i < t_.size() && t_[i] == '-') ++i;
        if (i < t_.size() && t_[i] == '0') {
            if (++i < t_.size() && t_[i] >= '0' && t_[i] <= '9') return fail("invalid number (leading zero)");
        } else if (!digits()) {
            return fail("invalid number");
        }
        if (i < t_.size() && t_[i] == '.') {
            ++i;
            if (!digits()) return fail("invalid number");
        }
        if (i < t_.size() && (t_[i] == 'e' || t_[i] == 'E')) {
            if (++i < t_.size() && (t_[i] == '+' || t_[i] == '-')) ++i;
            if (!digits()) return fail("invalid number");
        }
        const auto r = std::from_chars(t_.data() + pos_, t_.data() + i, out);
        if (r.ec == std::errc::result_out_of_range) {
            // Below the smallest double (1e-400, 0.000...1) is an underflow:
            // zero, as strtod rounds it; above the largest (1e400, also
            // 1000...0e-1) is refused. strtod tells them apart (the tool runs
            // in the C locale: it never calls setlocale).
            const std::string text(t_.data() + pos_, i - pos_);
            const double v = std::strtod(text.c_str(), nullptr);
            if (!std::isfinite(v)) return fail("number out of range");
            out = v;
            pos_ = i;
            return true;
        }
        if (r.ec != std::errc() || r.ptr != t_.data() + i || !std::isfinite(out)) return fail("invalid number");
        pos_ = i;
        return true;
    }
    // After a member or an element: ',' and more (not the closing bracket:
    // a trailing comma), or the closing bracket.
    Next next(char close, const char *expected) {
        skip();
        if (at(',')) {
            const std::size_t comma = pos_++;
            skip();
            if (!at(close)) return Next::kMore;
            pos_ = comma;
            fail("trailing comma");
            return Next::kError;
        }
        if (at(close)) {
            ++pos_;
            return Next::kEnd;
        }
        fail(expected);
        return Next::kError;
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
            if (at('}')) { ++pos_; return true; }
            while (true) {
                skip();
                if (!at('"')) return fail("expected a string key");
                const std::size_t key_at = pos_;
                std::string key;
                if (!string(key)) return false;
                skip();
                if (!at(':')) return fail("expected ':'");
                ++pos_;
                const auto [member, added] = v.object.try_emplace(key);
                if (!added) {  // RFC 8259 leaves duplicates' meaning open: refused
                    pos_ = key_at;
                    return fail("duplicate key " + json_escape(key));
                }
                if (!value(member->second, depth + 1)) return false;
                switch (next('}', "expected ',' or '}'")) {
                    case Next::kMore: continue;
                    case Next::kEnd: return true;
                    case Next::kError: return false;
                }
            }
        }
        if (c == '[') {
            v.kind = JsonValue::Kind::kArray;
            ++pos_;
            skip();
            if (at(']')) { ++pos_; return true; }
            while (true) {
                v.array.emplace_back();
                if (!value(v.array.back(), depth + 1)) return false;
                switch (next(']', "expected ',' or ']'")) {
                    case Next::kMore: continue;
                    case Next::kEnd: return true;
                    case Next::kError: return false;
                }
            }
        }
        if (c == '"') {
            v.kind = JsonValue::Kind::kString;
            return string(v.string);
        }
        if (c == 't') { v.kind = JsonValue::Kind::kBool; v.boolean = true; return literal("true"); }
        if (c == 'f') { v.kind = JsonValue::Kind::kBool; return literal("false"); }
        if (c == 'n') { v.kind = JsonValue::Kind::kNull; return literal("null"); }
        if (c == '-' || c == '+' || c == '.' || (c >= '0' && c <= '9')) {
            v.kind = JsonValue::Kind::kNumber;
            return number(v.number);
        }
        return fail("expected a value");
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
