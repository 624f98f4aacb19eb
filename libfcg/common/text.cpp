#include "common/text.h"

#include <charconv>

namespace fcg {

std::string number_text(double value, int significant) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, significant);
    return std::string(buf, r.ptr);
}

std::string point_text(const Eigen::Vector3d &p, int significant) {
    return "(" + number_text(p.x(), significant) + ", " + number_text(p.y(), significant) + ", " +
           number_text(p.z(), significant) + ")";
}

}  // namespace fcg
