// What every C entry point shares: error text (per thread, and per object and
// thread), the exception barrier, and argument checks.
#pragma once

#include <atomic>
#include <cstring>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <new>
#include <string>
#include <type_traits>
#include <cstddef>

#include "common/error.h"
#include "fcg/status.h"

namespace fcg::capi {

// What a failed call reports when its message cannot be stored.
inline constexpr const char kOutOfMemory[] = "out of memory";

// Per-handle error text, one slot per thread, so a handle shared between
// threads never hands one thread's message to another. A slot is written only
// by its own thread; the mutex guards the map's structure. Slots are keyed by
// a serial number each thread draws once from a counter, never reused (glibc
// gives a joined thread's std::thread::id to the next thread it starts, which
// would see the ended thread's message); a slot is dropped once its thread
// has ended, at the next set() on the handle, so a long-lived handle keeps no
// more slots than there are live threads that failed on it.
class ErrorSlots {
public:
    // This thread's last error on the handle becomes prefix + message; when
    // that cannot be stored, kOutOfMemory.
    void set(const char *prefix, const char *message) const noexcept;
    const char *get() const noexcept;

private:
    struct Slot {
        std::shared_ptr<const std::atomic<bool>> alive;  // false once the slot's thread has ended
        std::string text;
        const char *shown = "";  // text, or kOutOfMemory
    };
    mutable std::mutex mutex_;
    mutable std::map<uint64_t, Slot> slots_;
    // The thread whose slot could not even be made (0: none).
    mutable std::atomic<uint64_t> unstored_{0};
};

// Records prefix + message as the thread's last error and, when slots is not
// NULL, the handle's; what cannot be stored reads kOutOfMemory. Returns code.
fcg_status record_failure(const ErrorSlots *slots, fcg_status code, const char *prefix, const char *message) noexcept;
const char *thread_error_text() noexcept;

// Runs body() behind the exception barrier. On failure the message goes to
// the thread's last error and, when slots is not NULL, to the handle's. The
// handlers build no std::string (that could throw out of this noexcept
// function): the text is put together by record_failure().
template <class Body>
fcg_status guarded(const ErrorSlots *slots, Body &&body) noexcept {
    try {
        return body();
    } catch (const fcg::Error &e) {
        return record_failure(slots, e.code(), "", e.what());
    } catch (const std::bad_alloc &) {
        return record_failure(slots, FCG_E_OUT_OF_MEMORY, "", kOutOfMemory);
    } catch (const std::exception &e) {
        return record_failure(slots, FCG_E_INTERNAL, "internal error in libfcg: ", e.what());
    } catch (...) {
        return record_failure(slots, FCG_E_INTERNAL, "internal error in libfcg: unknown exception", "");
    }
}

inline void require(bool ok, const char *message) {
    if (!ok) fail(FCG_E_INVALID_ARGUMENT, message);
}

// Option fields, checked with the caller's value in the message. `field` is
// the name the caller knows, e.g. "fcg_plan_options.use_symmetry".
// A 0/1 field: any other value is refused (docs/ABI.md).
bool flag_field(uint32_t value, const char *field);
// cone_edges: kMinConeEdges..kMaxConeEdges (verify/options.h).
int cone_edges_field(uint32_t value, const char *field);

// The body of an entry point on a handle `h` (any handle with an `errors`
// member) named `what` in the messages: a NULL handle is refused, errors
// go to the handle's last error, the statements run behind the barrier.
#define FCG_HANDLE_CALL(fn, h, what, ...)                               \
    ::fcg::capi::guarded((h) ? &(h)->errors : nullptr, [&]() -> fcg_status { \
        ::fcg::capi::require((h) != nullptr, fn ": " what " is NULL");  \
        __VA_ARGS__                                                      \
        return FCG_OK;                                                   \
    })

// The sizes a caller's struct_size may have: at least the field itself, and
// at most 0xFFFF (no struct of this ABI comes near it; anything larger is an
// uninitialised field, and would have the library read or write gigabytes).
inline bool plausible_struct_size(std::size_t struct_size) {
    return struct_size >= sizeof(uint32_t) && struct_size <= 0xFFFF;
}

// Options structs: a caller's struct may be older (smaller: the rest keeps its
// defaults) or newer (larger: accepted only if the fields we do not know are
// all zero, i.e. left at their defaults by a newer _init()).
template <class Options>
void check_struct_size(const Options *in, const char *name) {
    if (!plausible_struct_size(in->struct_size))
        fail(FCG_E_INVALID_ARGUMENT, std::string(name) + ".struct_size is " + std::to_string(in->struct_size) +
                                         ": fill the struct with its _init() function first");
    if (in->struct_size > sizeof(Options)) {
        const unsigned char *tail = reinterpret_cast<const unsigned char *>(in) + sizeof(Options);
        for (std::size_t i = 0; i < in->struct_size - sizeof(Options); ++i)
            if (tail[i] != 0)
                fail(FCG_E_STRUCT_VERSION,
                     std::string(name) + " is " + std::to_string(in->struct_size) + " bytes and sets fields this libfcg (" +
                         std::to_string(sizeof(Options)) + " bytes) does not know: the program was built against a newer libfcg");
    }
}

// True when the caller's struct reaches the whole of the field at [offset, offset+size).
inline bool has_field(uint32_t struct_size, std::size_t offset, std::size_t size) {
    return struct_size >= offset + size;
}
#define FCG_COPY_FIELD(dst, src, field)                                                   \
    do {                                                                                 \
        if (::fcg::capi::has_field((src)->struct_size, offsetof(std::remove_pointer_t<decltype(src)>, field), \
                                   sizeof((src)->field)))                                \
            std::memcpy(&(dst).field, &(src)->field, sizeof((src)->field));            \
    } while (0)

// The body of every fcg_..._options_init(): write `defaults` into the
// caller's struct as far as the caller's size goes, zero whatever lies
// beyond what this library knows, and record the caller's size.
template <class Options>
void init_options(Options *opts, std::size_t struct_size, Options defaults, const char *fn) {
    if (!opts) fail(FCG_E_INVALID_ARGUMENT, std::string(fn) + ": opts is NULL");
    if (!plausible_struct_size(struct_size))
        fail(FCG_E_INVALID_ARGUMENT, std::string(fn) + ": struct_size must be sizeof the options struct");
    std::memset(opts, 0, struct_size);
    std::memcpy(opts, &defaults, struct_size < sizeof defaults ? struct_size : sizeof defaults);
    opts->struct_size = static_cast<uint32_t>(struct_size);
}

// Fill an output struct the caller sized: only as far as its struct_size
// goes, and a newer caller's fields this library does not know (the bytes
// from sizeof(Out) to struct_size) are zeroed, as _init() does for options.
template <class Out>
void copy_out(Out *out, const Out &full) {
    const uint32_t size = out->struct_size;
    if (!plausible_struct_size(size))
        fail(FCG_E_INVALID_ARGUMENT,
             "the output struct's struct_size is " + std::to_string(size) + ": set it to sizeof the struct");
    unsigned char *bytes = reinterpret_cast<unsigned char *>(out);
    const std::size_t n = size < sizeof(Out) ? size : sizeof(Out);
    std::memcpy(bytes + sizeof(uint32_t), reinterpret_cast<const unsigned char *>(&full) + sizeof(uint32_t),
                n - sizeof(uint32_t));
    if (size > sizeof(Out)) std::memset(bytes + sizeof(Out), 0, size - sizeof(Out));
}

}  // namespace fcg::capi
