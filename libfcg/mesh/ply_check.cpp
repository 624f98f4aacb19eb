#include "mesh/ply_check.h"

#include <sys/stat.h>

#include <charconv>
#include <cstdint>
#include <cstring>
#include <locale>
#include <sstream>
#include <vector>

#include "common/error.h"
#include "common/text.h"

namespace fcg::mesh {

namespace {

// A header longer than this is not a PLY header (real ones are a few
// hundred bytes; comments may add some).
constexpr std::size_t kMaxHeaderBytes = 1 << 20;

// Bytes one after the other, from a buffer or a file.
class Bytes {
public:
    Bytes(const char *data, std::size_t size) : mem_(data), size_(size) {}
    explicit Bytes(std::FILE *f) : file_(f), buf_(1 << 16) {
        struct stat st {};
        size_ = fstat(fileno(f), &st) == 0 ? static_cast<std::size_t>(st.st_size) : 0;
    }
    // The next byte, or -1 at the end.
    int get() {
        const int c = peek();
        if (c >= 0) ++pos_, ++at_;
        return c;
    }
    // The next byte, left to read (-1 at the end).
    int peek() {
        if (pos_ >= size_) return -1;
        if (!file_) return static_cast<unsigned char>(mem_[pos_]);
        if (at_ == got_ && !fill()) return -1;
        return static_cast<unsigned char>(buf_[at_]);
    }
    // Skip n bytes; false when fewer are left.
    bool skip(uint64_t n) {
        if (n > size_ - pos_) {
            pos_ = size_;
            return false;
        }
        pos_ += n;
        if (file_) {
            if (n <= got_ - at_) {
                at_ += n;
            } else {
                at_ = got_ = 0;
                if (std::fseek(file_, static_cast<long>(pos_), SEEK_SET) != 0) pos_ = size_;
            }
        } else {
            at_ += n;
        }
        return true;
    }
    // One line (ended by \n, \r\n or a lone \r, as assimp's reader takes
    // them), at most `limit` bytes kept; false at the end with nothing read.
    bool line(std::string &out, std::size_t limit, std::size_t *bytes = nullptr) {
        out.clear();
        std::size_t n = 0;
        int c = get();
        if (c < 0) return false;
        for (; c >= 0 && c != '\n' && c != '\r'; c = get()) {
            if (out.size() < limit) out.push_back(static_cast<char>(c));
            ++n;
        }
        if (c == '\r' && peek() == '\n') get();
        if (bytes) *bytes = n + 1;
        return true;
    }

private:
    bool fill() {
        got_ = std::fread(buf_.data(), 1, buf_.size(), file_);
        at_ = 0;
        if (got_ == 0) pos_ = size_;  // shorter than fstat said: the end
        return got_ > 0;
    }
    const char *mem_ = nullptr;
    std::FILE *file_ = nullptr;
    std::size_t size_ = 0, pos_ = 0;
    std::vector<char> buf_;
    std::size_t at_ = 0, got_ = 0;
};

struct Property {
    bool list = false;
    int size = 0;        // a scalar's bytes, or a list item's (0: a type PLY does not define)
    int count_size = 0;  // a list's length's bytes
    bool count_signed = false;
};

struct Element {
    std::string name;
    uint64_t count = 0;
    std::vector<Property> properties;
};

enum class Format { kAscii, kLittle, kBig };

// Bytes of a PLY scalar type; 0 for one PLY does not define.
int type_size(const std::string &t) {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
    if (t == "double" || t == "float64" || t == "int64" || t == "uint64") return 8;
    return 0;
}

bool is_integer_type(const std::string &t) { return t != "float" && t != "float32" && t != "double" && t != "float64"; }

struct Header {
    Format format = Format::kAscii;
    std::vector<Element> elements;
};

Header read_header(Bytes &in, const std::string &what) {
    auto bad = [&](const std::string &why) { fail(FCG_E_FORMAT, "cannot read " + what + ": " + why); };
    Header h;
    bool have_format = false;
    std::size_t read = 0;
    for (bool first = true;; first = false) {
        std::string line;
        std::size_t bytes = 0;
        if (!in.line(line, kMaxHeaderBytes, &bytes))
            bad("its PLY header does not end (the file ends before an end_header line)");
        read += bytes;
        if (read > kMaxHeaderBytes)
            bad("its PLY header does not end (no end_header line in its first " + std::to_string(kMaxHeaderBytes) +
                " bytes)");
        std::istringstream l(line);
        l.imbue(std::locale::classic());  // not the host's global C++ locale: "1.000" is 1
        std::string w;
        l >> w;
        if (first) continue;  // "ply", checked by looks_like_ply
        if (w == "end_header") break;
        if (w == "format") {
            std::string f;
            l >> f;
            if (f == "ascii") h.format = Format::kAscii;
            else if (f == "binary_little_endian") h.format = Format::kLittle;
            else if (f == "binary_big_endian") h.format = Format::kBig;
            else bad("its PLY format '" + f + "' is none of ascii, binary_little_endian, binary_big_endian");
            have_format = true;
        } else if (w == "element") {
            Element e;
            std::string count;
            l >> e.name >> count;
            const auto r = std::from_chars(count.data(), count.data() + count.size(), e.count);
            if (count.empty() || r.ec != std::errc() || r.ptr != count.data() + count.size())
                bad("its PLY header's element '" + e.name + "' has no count (got '" + count + "')");
            h.elements.push_back(std::move(e));
        } else if (w == "property") {
            if (h.elements.empty()) bad("its PLY header has a property before any element");
            Property p;
            std::string t;
            l >> t;
            if (t == "list") {
                std::string count_type, item_type;
                l >> count_type >> item_type;
                p.list = true;
                p.count_size = is_integer_type(count_type) ? type_size(count_type) : 0;
                p.count_signed = !count_type.empty() && count_type[0] != 'u';
                p.size = type_size(item_type);
                if (p.count_size == 0)
                    bad("its PLY header has a list property whose length type is '" + count_type +
                        "' (a list's length must be an integer type)");
            } else {
                p.size = type_size(t);
            }
            h.elements.back().properties.push_back(p);
        }
        // comment, obj_info and blank lines: nothing to check
    }
    if (!have_format) bad("its PLY header has no format line");
    if (h.format != Format::kAscii)
        for (const Element &e : h.elements)
            for (const Property &p : e.properties)
                if (p.size == 0)
                    bad("its binary PLY header has a property of a type PLY does not define in element '" + e.name +
                        "' (its size is unknown)");
    return h;
}

// Whitespace-separated words of an ASCII data line.
std::vector<std::string> words(const std::string &line) {
    std::vector<std::string> w;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) w.push_back(line.substr(start, i - start));
    }
    return w;
}

// A list's length in binary data, as its count type and byte order say.
bool binary_count(Bytes &in, const Property &p, bool big, uint64_t &n) {
    unsigned char b[8];
    for (int k = 0; k < p.count_size; ++k) {
        const int c = in.get();
        if (c < 0) return false;
        b[big ? k : p.count_size - 1 - k] = static_cast<unsigned char>(c);  // b[0] most significant
    }
    uint64_t v = 0;
    for (int k = 0; k < p.count_size; ++k) v = (v << 8) | b[k];
    if (p.count_signed && (b[0] & 0x80)) return false;  // a negative length
    n = v;
    return true;
}

// One element instance of ASCII data, as assimp reads it: one line (blank
// and comment lines are skipped) holding at least the values the properties
// ask for; more are ignored.
bool ascii_instance(Bytes &in, const Element &e, uint64_t i, const std::string &what) {
    std::string line;
    std::vector<std::string> w;
    do {
        if (!in.line(line, 1 << 20)) return false;
        w = words(line);
    } while (w.empty() || w[0] == "comment");
    std::size_t at = 0;
    for (const Property &p : e.properties) {
        if (at >= w.size()) return false;
        if (!p.list) {
            ++at;
            continue;
        }
        uint64_t n = 0;
        const std::string &t = w[at++];
        const auto r = std::from_chars(t.data(), t.data() + t.size(), n);
        if (r.ec != std::errc() || r.ptr != t.data() + t.size())
            fail(FCG_E_FORMAT, "cannot read " + what + ": " + e.name + " " + std::to_string(i) +
                                   " of its PLY data has a list length '" + t.substr(0, 32) + "' that is not a count");
        if (n > w.size() - at) return false;
        at += static_cast<std::size_t>(n);
    }
    return true;
}

void walk(Bytes &in, const std::string &what) {
    const Header h = read_header(in, what);
    std::string declared;
    for (const Element &e : h.elements)
        declared += (declared.empty() ? "" : ", ") + std::to_string(e.count) + " " + e.name;
    for (const Element &e : h.elements) {
        if (e.properties.empty()) continue;  // takes no bytes, however many
        for (uint64_t i = 0; i < e.count; ++i) {
            bool ok = true;
            if (h.format == Format::kAscii) {
                ok = ascii_instance(in, e, i, what);
            } else {
                for (const Property &p : e.properties) {
                    if (p.list) {
                        uint64_t n = 0;
                        ok = binary_count(in, p, h.format == Format::kBig, n) &&
                             (n <= UINT64_MAX / static_cast<uint64_t>(p.size)) && in.skip(n * p.size);
                    } else {
                        ok = in.skip(static_cast<uint64_t>(p.size));
                    }
                    if (!ok) break;
                }
            }
            if (!ok)
                fail(FCG_E_FORMAT, "cannot read " + what + ": its PLY data ends after " + std::to_string(i) +
                                       " of the " + std::to_string(e.count) + " " + e.name +
                                       " elements its header declares (" + declared +
                                       "): the file is truncated or corrupt");
        }
    }
}

}  // namespace

bool looks_like_ply(const char *head, std::size_t n) {
    // As assimp's PLY reader takes it: "ply" in any case, whatever follows.
    return n >= 3 && ascii_lower(head[0]) == 'p' && ascii_lower(head[1]) == 'l' && ascii_lower(head[2]) == 'y';
}

void check_ply_data(const char *data, std::size_t size, const std::string &what) {
    Bytes in(data, size);
    walk(in, what);
}

void check_ply_file(std::FILE *file, const std::string &what) {
    Bytes in(file);
    walk(in, what);
}

}  // namespace fcg::mesh
