#include "common/text.h"

#include "common/c_locale.h"

#include <atomic>
#include <charconv>
#include <string.h>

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

locale_t c_locale() {
    // Made once and never freed; made again next time if memory ran out
    // (as mesh loading's own newlocale per load was).
    static std::atomic<locale_t> made{static_cast<locale_t>(0)};
    locale_t c = made.load(std::memory_order_acquire);
    if (c) return c;
    const locale_t fresh = newlocale(LC_ALL_MASK, "C", static_cast<locale_t>(0));
    if (!fresh) return fresh;
    if (made.compare_exchange_strong(c, fresh, std::memory_order_acq_rel)) return fresh;
    freelocale(fresh);  // another thread's came first
    return c;
}

std::string system_error_text(int err) {
    // strerror_l does not depend on the thread's locale.
    if (!c_locale()) return "error " + std::to_string(err);
    return strerror_l(err, c_locale());
}

}  // namespace fcg
