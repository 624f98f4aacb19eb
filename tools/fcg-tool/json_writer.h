// A small streaming JSON writer. Numbers are written with shortest_text
// (shortest round-trip form, no locale); non-finite numbers become null.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fcg::tool {

class JsonWriter {
public:
    JsonWriter &begin_object();
    JsonWriter &end_object();
    JsonWriter &begin_array();
    JsonWriter &end_array();
    JsonWriter &key(const std::string &k);
    JsonWriter &value(const std::string &s);
    JsonWriter &value(const char *s) { return value(std::string(s)); }
    JsonWriter &value(double d);
    JsonWriter &value(int64_t i);
    JsonWriter &value(uint64_t u);
    JsonWriter &value(int i) { return value(static_cast<int64_t>(i)); }
    JsonWriter &value(bool b);
    JsonWriter &null();
    JsonWriter &vec3(const double v[3]);
    const std::string &str() const { return out_; }

private:
    void separate();
    void newline();
    std::string out_;
    std::vector<bool> first_;  // per open container: nothing written yet
    std::vector<bool> is_array_;
    bool after_key_ = false;
};

std::string json_escape(const std::string &s);

}  // namespace fcg::tool
