#include "capi/capi_common.h"

#include <atomic>
#include <iterator>

#include "fcg/status.h"

namespace fcg::capi {
namespace {
thread_local std::string thread_error;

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

}  // namespace

void ErrorSlots::set(const std::string &message) const {
    const uint64_t me = thread_serial();
    const std::shared_ptr<std::atomic<bool>> &alive = thread_alive();
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = slots_.begin(); it != slots_.end();)  // the slots of ended threads
        it = it->second.alive->load(std::memory_order_acquire) ? std::next(it) : slots_.erase(it);
    Slot &slot = slots_[me];
    slot.alive = alive;
    slot.text = message;
}

const char *ErrorSlots::get() const {
    const uint64_t me = thread_serial();
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = slots_.find(me);
    return it == slots_.end() ? "" : it->second.text.c_str();
}

void set_thread_error(const std::string &message) { thread_error = message; }
const char *thread_error_text() { return thread_error.c_str(); }

}  // namespace fcg::capi

extern "C" FCG_API const char *fcg_last_error(void) { return fcg::capi::thread_error_text(); }
