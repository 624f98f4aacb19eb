#include "capi/capi_common.h"

#include "fcg/status.h"

namespace fcg::capi {
namespace {
thread_local std::string thread_error;
}

void ErrorSlots::set(const std::string &message) const {
    std::lock_guard<std::mutex> lock(mutex_);
    slots_[std::this_thread::get_id()] = message;
}

const char *ErrorSlots::get() const {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = slots_.find(std::this_thread::get_id());
    return it == slots_.end() ? "" : it->second.c_str();
}

void set_thread_error(const std::string &message) { thread_error = message; }
const char *thread_error_text() { return thread_error.c_str(); }

}  // namespace fcg::capi

extern "C" FCG_API const char *fcg_last_error(void) { return fcg::capi::thread_error_text(); }
