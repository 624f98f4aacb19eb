// Verification of one face set's grasps side by side (see internal.h). Each
// verification is a 6-D Qhull run of a few milliseconds, and a set has three
// or more of them (concurrent, flat-pencil, regulus offsets), so on several
// cores the first grasp comes back in about the time of the slowest one.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <limits>
#include <memory>
#include <thread>

#include "pipeline/internal.h"

namespace fcg::pipeline::detail {

void verify_batch(std::vector<VerifyTask> &tasks, unsigned threads, const std::function<bool(Grasp &)> &verify) {
    constexpr size_t kNone = std::numeric_limits<size_t>::max();
    int chains = 0;
    for (const VerifyTask &t : tasks) chains = std::max(chains, t.chain + 1);
    // Per chain, the lowest index of a task that passed (kNone: none yet).
    std::unique_ptr<std::atomic<size_t>[]> first_pass(new std::atomic<size_t>[static_cast<size_t>(chains) + 1]);
    for (int c = 0; c <= chains; ++c) first_pass[c].store(kNone);
    std::atomic<size_t> next{0};
    std::vector<std::exception_ptr> errors(tasks.size());

    auto work = [&] {
        for (;;) {
            const size_t i = next.fetch_add(1);
            if (i >= tasks.size()) return;
            VerifyTask &t = tasks[i];
            // A later try of a chain whose earlier try passed is not wanted.
            // Tries before the chain's first pass are never skipped, so
            // which one is first does not depend on the thread count.
            if (t.chain >= 0 && first_pass[t.chain].load() < i) continue;
            const auto t0 = std::chrono::steady_clock::now();
            try {
                t.passed = verify(t.grasp);
            } catch (...) {
                errors[i] = std::current_exception();
                t.passed = false;
            }
            t.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            t.ran = true;
            if (t.passed && t.chain >= 0) {
                size_t seen = first_pass[t.chain].load();
                while (i < seen && !first_pass[t.chain].compare_exchange_weak(seen, i)) {
                }
            }
        }
    };
    // A worker whose thread does not start runs on this one after the list
    // is done, and finds nothing left.
    const size_t helpers = std::min<size_t>(threads > 1 ? threads - 1 : 0, tasks.size() > 1 ? tasks.size() - 1 : 0);
    run_workers(static_cast<unsigned>(helpers) + 1, [&](unsigned) { work(); });
    // The error a single thread would have met first.
    for (size_t i = 0; i < tasks.size(); ++i) {
        if (!errors[i]) continue;
        const int c = tasks[i].chain;
        if (c >= 0 && first_pass[c].load() < i) continue;  // a try one thread would have skipped
        std::rethrow_exception(errors[i]);
    }
}

unsigned face_workers(size_t n, unsigned threads) {
    constexpr size_t kFacesPerWorker = 2048;
    return static_cast<unsigned>(std::clamp<size_t>(n / kFacesPerWorker, 1, std::max(1u, threads)));
}

void run_workers(unsigned workers, const std::function<void(unsigned)> &work, std::atomic<bool> *failed) {
    std::vector<std::exception_ptr> errors(workers);
    auto guarded = [&](unsigned w) {
        try {
            work(w);
        } catch (...) {
            errors[w] = std::current_exception();
            if (failed) failed->store(true, std::memory_order_relaxed);
        }
    };
    std::vector<std::thread> pool;
    try {
        pool.reserve(workers > 0 ? workers - 1 : 0);
        for (unsigned w = 1; w < workers; ++w) pool.emplace_back(guarded, w);
    } catch (...) {
        // No more threads (or memory for them): this one runs the rest.
    }
    if (workers > 0) guarded(0);
    for (auto w = static_cast<unsigned>(pool.size()) + 1; w < workers; ++w) guarded(w);
    for (std::thread &th : pool) th.join();
    for (const std::exception_ptr &e : errors)
        if (e) std::rethrow_exception(e);
}

}  // namespace fcg::pipeline::detail
