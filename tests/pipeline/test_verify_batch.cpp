// verify_batch: the outcome one thread going through the list in order
// would find, for any thread count; a chain's tries after its first pass
// skipped when one thread runs them; errors rethrown.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "pipeline/internal.h"

using namespace fcg::pipeline;

namespace {

// Tasks whose grasp.quality says whether they pass (1) or fail (0); their
// epsilon field numbers them. kind: 0 alone, 1 chain 0, 2 chain 1.
std::vector<detail::VerifyTask> make_tasks(const std::vector<std::pair<int, bool>> &spec) {
    std::vector<detail::VerifyTask> tasks;
    for (size_t i = 0; i < spec.size(); ++i) {
        detail::VerifyTask t;
        t.chain = spec[i].first;
        t.kind = spec[i].first + 1;
        t.grasp.quality = spec[i].second ? 1.0 : 0.0;
        t.grasp.epsilon = static_cast<double>(i);
        tasks.push_back(t);
    }
    return tasks;
}

bool slow_verify(Grasp &g) {
    // Long enough that the threads overlap; uneven, so they finish out of order.
    std::this_thread::sleep_for(std::chrono::microseconds(200 + 300 * (static_cast<int>(g.epsilon) % 3)));
    g.force_closure = g.quality > 0.5;
    return g.force_closure;
}

// Index of the first passing try of each chain (-1: none) and the passes of the lone tasks.
std::vector<int> outcome(const std::vector<detail::VerifyTask> &tasks) {
    std::vector<int> out;
    for (int chain = -1; chain < 2; ++chain) {
        for (size_t i = 0; i < tasks.size(); ++i) {
            if (tasks[i].chain != chain) continue;
            if (chain < 0) {
                out.push_back(tasks[i].passed ? 1 : 0);
                EXPECT_TRUE(tasks[i].ran) << "a lone task is always verified";
            } else if (tasks[i].passed) {
                out.push_back(static_cast<int>(i));
                break;
            }
        }
        out.push_back(-100);  // separator
    }
    return out;
}

const std::vector<std::pair<int, bool>> kSpec = {
    {-1, true}, {-1, false}, {0, false}, {0, false}, {0, true}, {0, false}, {0, true}, {0, true},
    {1, false}, {1, false}, {1, false}, {-1, true},
};

}  // namespace

TEST(VerifyBatch, OneThreadStopsEachChainAtItsFirstPass) {
    auto tasks = make_tasks(kSpec);
    detail::verify_batch(tasks, 1, slow_verify);
    // Chain 0: tries 2, 3 fail, 4 passes, 5..7 are not run. Chain 1: all run, none passes.
    const std::vector<bool> ran = {true, true, true, true, true, false, false, false, true, true, true, true};
    for (size_t i = 0; i < tasks.size(); ++i) EXPECT_EQ(tasks[i].ran, ran[i]) << "task " << i;
    for (const auto &t : tasks) EXPECT_EQ(t.passed, t.ran && t.grasp.quality > 0.5);
    for (const auto &t : tasks) EXPECT_EQ(t.grasp.force_closure, t.passed) << "verify wrote into the task's grasp";
}

TEST(VerifyBatch, ThreadCountDoesNotChangeTheOutcome) {
    auto one = make_tasks(kSpec);
    detail::verify_batch(one, 1, slow_verify);
    const auto expected = outcome(one);
    for (unsigned threads : {2u, 3u, 4u, 16u}) {
        for (int round = 0; round < 5; ++round) {
            auto tasks = make_tasks(kSpec);
            detail::verify_batch(tasks, threads, slow_verify);
            EXPECT_EQ(outcome(tasks), expected) << threads << " threads, round " << round;
            // Every try before a chain's first pass ran; the time is recorded.
            for (size_t i = 0; i <= 4; ++i) EXPECT_TRUE(tasks[i].ran) << i;
            for (const auto &t : tasks)
                if (t.ran) {
                    EXPECT_GT(t.time_s, 0.0);
                }
        }
    }
}

TEST(VerifyBatch, UsesSeveralThreads) {
    std::atomic<int> running{0}, most{0};
    auto tasks = make_tasks({{-1, true}, {-1, true}, {-1, true}, {-1, true}});
    detail::verify_batch(tasks, 4, [&](Grasp &) {
        const int now = ++running;
        int seen = most.load();
        while (now > seen && !most.compare_exchange_weak(seen, now)) {
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        --running;
        return true;
    });
    EXPECT_GE(most.load(), 2) << "the four verifications never overlapped";
}

TEST(VerifyBatch, RethrowsTheErrorOneThreadWouldMeet) {
    for (unsigned threads : {1u, 3u}) {
        auto tasks = make_tasks({{-1, true}, {0, true}, {0, true}, {-1, true}});
        // Task 2 would throw, but one thread skips it (task 1 passed); task 3 throws.
        EXPECT_THROW(detail::verify_batch(tasks, threads,
                                          [](Grasp &g) -> bool {
                                              if (g.epsilon == 2.0) throw std::logic_error("skipped try");
                                              if (g.epsilon == 3.0) throw std::runtime_error("task 3");
                                              return true;
                                          }),
                     std::runtime_error)
            << threads << " threads";
    }
    auto empty = make_tasks({});
    EXPECT_NO_THROW(detail::verify_batch(empty, 4, slow_verify));
}

TEST(RunWorkers, RunsEveryWorkerOnceAndTheFirstOnTheCallingThread) {
    for (unsigned workers : {0u, 1u, 2u, 7u}) {
        std::vector<std::atomic<int>> runs(workers);
        std::thread::id first;
        detail::run_workers(workers, [&](unsigned w) {
            ++runs[w];
            if (w == 0) first = std::this_thread::get_id();
        });
        for (unsigned w = 0; w < workers; ++w) EXPECT_EQ(runs[w].load(), 1) << w << " of " << workers;
        if (workers > 0) {
            EXPECT_EQ(first, std::this_thread::get_id());
        }
    }
}

TEST(RunWorkers, EveryWorkerEndsAndTheLowestThrowerIsRethrown) {
    // Workers 2 and 5 throw (5 at once, 2 after the others had time to
    // start): every worker still runs, no thread is left unjoined, and 2's
    // exception is the one rethrown, as on one thread.
    for (int round = 0; round < 20; ++round) {
        std::vector<std::atomic<int>> runs(7);
        try {
            detail::run_workers(7, [&](unsigned w) {
                ++runs[w];
                if (w == 5) throw std::runtime_error("worker 5");
                if (w == 2) {
                    std::this_thread::sleep_for(std::chrono::milliseconds(round % 3));
                    throw std::logic_error("worker 2");
                }
            });
            ADD_FAILURE() << "nothing rethrown";
        } catch (const std::logic_error &e) {
            EXPECT_STREQ(e.what(), "worker 2");
        }
        for (unsigned w = 0; w < 7; ++w) EXPECT_EQ(runs[w].load(), 1) << w;
    }
}

TEST(RunWorkers, AThrowRaisesTheFailedFlagForTheOthers) {
    // Worker 0 throws at once; worker 1 waits (up to a minute, so a failure
    // cannot hang the suite) for the flag that tells it to stop.
    std::atomic<bool> failed{false};
    std::atomic<bool> saw_flag{false};
    try {
        detail::run_workers(
            2,
            [&](unsigned w) {
                if (w == 0) throw std::runtime_error("worker 0");
                const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
                while (!failed.load() && std::chrono::steady_clock::now() < until) std::this_thread::yield();
                saw_flag = failed.load();
            },
            &failed);
        ADD_FAILURE() << "nothing rethrown";
    } catch (const std::runtime_error &e) {
        EXPECT_STREQ(e.what(), "worker 0");
    }
    EXPECT_TRUE(saw_flag.load());
    // No throw: the flag stays down.
    std::atomic<bool> quiet{false};
    detail::run_workers(3, [](unsigned) {}, &quiet);
    EXPECT_FALSE(quiet.load());
}
