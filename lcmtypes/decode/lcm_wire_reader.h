// LCM's wire format read with every length checked: big-endian integers and
// doubles, and strings as an int32 length counting a terminating NUL, the
// bytes, the NUL. The bounds-checked decoders of the messages we receive
// (fcgd's requests, the clients' responses) walk the raw bytes with it,
// because lcm-gen 1.3.1's generated C decoders trust lengths and terminators.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace fcgmsg {

// A cursor over data[0, size). A number that does not fit returns false
// and moves nothing; a bad string returns false after its length.
class WireReader {
public:
    WireReader(const uint8_t *p, std::size_t n) : p_(p), n_(n) {}
    std::size_t left() const { return n_ - pos_; }
    std::size_t pos() const { return pos_; }
    bool u64(uint64_t *v) {
        if (left() < 8) return false;
        uint64_t x = 0;
        for (int i = 0; i < 8; ++i) x = (x << 8) | p_[pos_ + i];
        pos_ += 8;
        *v = x;
        return true;
    }
    bool i64(int64_t *v) {
        uint64_t x;
        if (!u64(&x)) return false;
        std::memcpy(v, &x, 8);
        return true;
    }
    bool f64(double *v) {
        uint64_t x;
        if (!u64(&x)) return false;
        std::memcpy(v, &x, 8);
        return true;
    }
    bool f64s(double *v, int n) {  // a fixed-size array
        for (int i = 0; i < n; ++i)
            if (!f64(&v[i])) return false;
        return true;
    }
    bool i32(int32_t *v) {
        if (left() < 4) return false;
        uint32_t x = 0;
        for (int i = 0; i < 4; ++i) x = (x << 8) | p_[pos_ + i];
        pos_ += 4;
        std::memcpy(v, &x, 4);
        return true;
    }
    bool i8(int8_t *v) {
        if (left() < 1) return false;
        std::memcpy(v, p_ + pos_++, 1);
        return true;
    }
    // A string: its length must fit what is left, and its only NUL must be
    // the last byte. *why says what is wrong when the length is read but bad.
    bool str(std::string *s, std::string *why) {
        int32_t len;
        if (!i32(&len)) return false;
        if (len < 1 || static_cast<std::size_t>(len) > left()) {
            *why = "string length " + std::to_string(len) + " does not fit the message";
            return false;
        }
        const char *c = reinterpret_cast<const char *>(p_ + pos_);
        if (c[len - 1] != '\0' || std::memchr(c, '\0', len - 1) != nullptr) {
            *why = "string is not terminated where its length says";
            return false;
        }
        s->assign(c, len - 1);
        pos_ += len;
        return true;
    }

    // The 8-byte fingerprint every message starts with; false, with *error
    // set, when it is missing or not `expected` (lcm-gen's for fcgmsg.TYPE).
    bool fingerprint(uint64_t expected, const char *type, std::string *error) {
        uint64_t hash = 0;
        if (!u64(&hash)) {
            *error = "message of " + std::to_string(n_) + " bytes is too short for an LCM fingerprint";
            return false;
        }
        if (hash != expected) {
            *error = "fingerprint " + hex(hash) + " is not fcgmsg." + type + "'s (" + hex(expected) + ")";
            return false;
        }
        return true;
    }
    // What a decoder says when a field does not read: "malformed TYPE: WHY
    // at FIELD (byte POS of SIZE)", WHY "message ends" when empty.
    std::string fault(const char *type, const std::string &why, const char *field) const {
        return std::string("malformed ") + type + ": " + (why.empty() ? std::string("message ends") : why) + " at " +
               field + " (byte " + std::to_string(pos_) + " of " + std::to_string(n_) + ")";
    }

private:
    static std::string hex(uint64_t v) {
        static const char digits[] = "0123456789abcdef";
        std::string s = "0x";
        for (int shift = 60; shift >= 0; shift -= 4) s += digits[(v >> shift) & 0xf];
        return s;
    }
    const uint8_t *p_;
    std::size_t n_;
    std::size_t pos_ = 0;
};

}  // namespace fcgmsg
