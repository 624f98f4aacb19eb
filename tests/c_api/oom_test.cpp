// A failing call whose error text cannot be stored: the allocation of the
// message, of the thread's or the handle's copy of it, fails. The call must
// still return (no std::terminate from the exception barrier) with an error
// status, and the thread's and the handle's last error must name the failure
// or read "out of memory", never "" nor an older message.
//
// This program replaces the global operator new and delete (all of libfcg's
// allocations of error text go through them; the replacement is the
// program's, so no LD_PRELOAD is needed): while armed, the allocation number
// `fail_at` from the arming (and, in the persistent mode, every later one)
// throws std::bad_alloc. Every allocation of the call is made to fail in
// turn, until one is reached that the call does not make.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>
#include <thread>

#include "test_support.h"

namespace {

std::atomic<bool> armed{false};
std::atomic<bool> persistent{false};
std::atomic<long> count{0}, fail_at{0}, failed{0};

void *allocate(std::size_t n) noexcept {
    if (armed.load()) {
        const long k = ++count;
        if (k == fail_at.load() || (persistent.load() && k > fail_at.load())) {
            ++failed;
            return nullptr;
        }
    }
    return std::malloc(n ? n : 1);
}

void *allocate_or_throw(std::size_t n) {
    if (void *p = allocate(n)) return p;
    throw std::bad_alloc();
}

}  // namespace

void *operator new(std::size_t n) { return allocate_or_throw(n); }
void *operator new[](std::size_t n) { return allocate_or_throw(n); }
void *operator new(std::size_t n, const std::nothrow_t &) noexcept { return allocate(n); }
void *operator new[](std::size_t n, const std::nothrow_t &) noexcept { return allocate(n); }
void operator delete(void *p) noexcept { std::free(p); }
void operator delete[](void *p) noexcept { std::free(p); }
void operator delete(void *p, std::size_t) noexcept { std::free(p); }
void operator delete[](void *p, std::size_t) noexcept { std::free(p); }
void operator delete(void *p, const std::nothrow_t &) noexcept { std::free(p); }
void operator delete[](void *p, const std::nothrow_t &) noexcept { std::free(p); }

namespace {

struct Outcome {
    fcg_status status = FCG_OK;
    std::string thread_error, object_error;
    bool injected = false;  // the allocation fail_at was reached
};

// On a fresh thread (an empty thread error, no slot on obj yet), a call that
// fails on obj with allocation `k` (and in the persistent mode every later
// one) failing.
Outcome fail_with_allocation(fcg_object *obj, long k, bool every_later, size_t face) {
    Outcome out;
    std::thread([&] {
        count = 0;
        fail_at = k;
        failed = 0;
        persistent = every_later;
        armed = true;
        double area = 0;
        out.status = fcg_object_face_area(&area, obj, face);
        const char *t = fcg_last_error();
        const char *o = fcg_object_last_error(obj);
        armed = false;
        out.injected = failed > 0;
        out.thread_error = t;
        out.object_error = o;
    }).join();
    return out;
}

void check_every_allocation(bool every_later) {
    long k = 1;
    for (; k < 1000; ++k) {
        fcg_object *obj = fcg::test::from_mesh(fcg::shapes::cube(1));
        ASSERT_NE(obj, nullptr);
        const size_t face = 1000000 + static_cast<size_t>(k);
        const std::string message = "face " + std::to_string(face) + " does not exist";
        const Outcome r = fail_with_allocation(obj, k, every_later, face);
        fcg_object_destroy(obj);
        SCOPED_TRACE("allocation " + std::to_string(k) + (every_later ? " and every later one" : "") + " failing");
        EXPECT_TRUE(r.status == FCG_E_OUT_OF_RANGE || r.status == FCG_E_OUT_OF_MEMORY) << r.status;
        for (const std::string *e : {&r.thread_error, &r.object_error})
            EXPECT_TRUE(*e == "out of memory" || e->find(message) != std::string::npos) << "\"" << *e << "\"";
        if (!r.injected) {
            EXPECT_EQ(r.status, FCG_E_OUT_OF_RANGE);
            EXPECT_NE(r.object_error.find(message), std::string::npos) << r.object_error;
            break;
        }
    }
    EXPECT_GT(k, 3) << "the failing call made almost no allocations: the test tests nothing";
    EXPECT_LT(k, 1000) << "the failing call never got through";
}

TEST(OutOfMemory, EachAllocationOfAFailingCallFailingInTurn) { check_every_allocation(false); }

TEST(OutOfMemory, EveryAllocationFromSomePointOnFailing) { check_every_allocation(true); }

}  // namespace
