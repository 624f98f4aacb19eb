#include "capi/capi_common.h"

#include <atomic>
#include <iterator>

#include "fcg/status.h"
#include "verify/options.h"

namespace fcg::capi {
namespace {
// The thread's last error: `shown` points at `text`, or at kOutOfMemory.
thread_local std::string thread_error;
thread_local const char *thread_error_shown = "";

// Who this thread is to the error slots: a serial number, drawn once from a
// counter (0: none yet), and a flag its slots share that turns false when the
// thread ends. The flag is stored with release and read with acquire, so all
// the thread did with its slots (reading their text through the pointers it
// was given) happens before another thread drops them. (A weak_ptr's
// expired() would not do: it reads the count relaxed.)
std::atomic<uint64_t> next_thread_serial{1};
struct ThreadIdentity {
    uint64_t serial = 0;
    std::shared_ptr<std::atomic<bool>> alive;
    ~ThreadIdentity() {
        if (alive) alive->store(false, std::memory_order_release);
    }
};
thread_local ThreadIdentity self;

uint64_t thread_serial() noexcept {
    if (self.serial == 0) self.serial = next_thread_serial.fetch_add(1, std::memory_order_relaxed);
    return self.serial;
}

const std::shared_ptr<std::atomic<bool>> &thread_alive() {
    if (!self.alive) self.alive = std::make_shared<std::atomic<bool>>(true);
    return self.alive;
}

// text = prefix + message; the text to show: text, or kOutOfMemory if that fails.
const char *store(std::string &text, const char *prefix, const char *message) noexcept {
    try {
        text.assign(prefix).append(message);
        return text.c_str();
    } catch (...) {
        return kOutOfMemory;
    }
}

}  // namespace

void ErrorSlots::set(const char *prefix, const char *message) const noexcept {
    const uint64_t me = thread_serial();
    try {
        const std::shared_ptr<std::atomic<bool>> &alive = thread_alive();
        std::lock_guard<std::mutex> lock(mutex_);
        for (auto it = slots_.begin(); it != slots_.end();)  // the slots of ended threads
            it = it->second.alive->load(std::memory_order_acquire) ? std::next(it) : slots_.erase(it);
        Slot &slot = slots_[me];
        slot.alive = alive;
        slot.shown = store(slot.text, prefix, message);
        uint64_t was = me;
        unstored_.compare_exchange_strong(was, 0);
    } catch (...) {
        // No slot could be made (no memory for it, or for the thread's
        // flag): get() reads kOutOfMemory for this thread. Only one thread
        // at a time can be remembered so; that is enough short of several
        // threads running out of memory on one handle at once.
        unstored_.store(me);
    }
}

const char *ErrorSlots::get() const noexcept {
    const uint64_t me = thread_serial();
    try {
        std::lock_guard<std::mutex> lock(mutex_);
        auto it = slots_.find(me);
        if (it != slots_.end()) return it->second.shown;
    } catch (...) {  // std::mutex::lock() failing: there is nothing better to say
    }
    return unstored_.load() == me ? kOutOfMemory : "";
}

fcg_status record_failure(const ErrorSlots *slots, fcg_status code, const char *prefix, const char *message) noexcept {
    thread_error_shown = store(thread_error, prefix, message);
    if (slots) slots->set(prefix, message);
    return code;
}

const char *thread_error_text() noexcept { return thread_error_shown; }

bool flag_field(uint32_t value, const char *field) {
    if (value > 1) fail(FCG_E_INVALID_ARGUMENT, std::string(field) + " is " + std::to_string(value) + ": it must be 0 or 1");
    return value != 0;
}

int cone_edges_field(uint32_t value, const char *field) {
    constexpr auto lo = static_cast<uint32_t>(verify::kMinConeEdges), hi = static_cast<uint32_t>(verify::kMaxConeEdges);
    if (value < lo || value > hi)
        fail(FCG_E_INVALID_ARGUMENT, std::string(field) + " is " + std::to_string(value) + ": it must be in " +
                                         std::to_string(lo) + ".." + std::to_string(hi));
    return static_cast<int>(value);
}

}  // namespace fcg::capi

extern "C" FCG_API const char *fcg_last_error(void) { return fcg::capi::thread_error_text(); }
