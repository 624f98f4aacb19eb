// fcg_plan_options.progress: reports while the search runs, and stopping it.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

#include "test_support.h"

namespace {

struct Report {
    uint64_t examined, total, valid;
    double elapsed_s;
};

// What the callback saw; it asks to stop at its `stop_at`-th call (0: never).
struct Recorder {
    std::mutex m;
    std::vector<Report> reports;
    unsigned stop_at = 0;
    unsigned sleep_us = 0;  // time each report takes
    std::atomic<int> inside{0}, most_inside{0};
};

int record(uint64_t examined, uint64_t total, uint64_t valid, double elapsed_s, void *payload) {
    auto *rec = static_cast<Recorder *>(payload);
    const int now = ++rec->inside;
    int seen = rec->most_inside.load();
    while (now > seen && !rec->most_inside.compare_exchange_weak(seen, now)) {
    }
    size_t calls;
    {
        std::lock_guard<std::mutex> lock(rec->m);
        rec->reports.push_back({examined, total, valid, elapsed_s});
        calls = rec->reports.size();
    }
    if (rec->sleep_us) std::this_thread::sleep_for(std::chrono::microseconds(rec->sleep_us));
    --rec->inside;
    return rec->stop_at != 0 && calls >= rec->stop_at;
}

fcg_plan_stats stats_of(const fcg_plan_result *r) {
    fcg_plan_stats s;
    std::memset(&s, 0, sizeof s);
    s.struct_size = sizeof s;
    fcg_plan_result_stats(&s, r);
    return s;
}

TEST(Progress, ReportsAndStopsTheSearch) {
    // The 26-face example, every set evaluated: a complete search takes
    // seconds, so the reports come while it runs; the third one stops it.
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::rhombicuboctahedron(1));
    ASSERT_NE(obj, nullptr);
    for (uint32_t threads : {1u, 2u}) {
        SCOPED_TRACE(threads);
        Recorder rec;
        rec.stop_at = 3;
        fcg_plan_options o;
        ASSERT_EQ(fcg_plan_options_init(&o, sizeof o), FCG_OK);
        EXPECT_EQ(o.progress, nullptr);
        EXPECT_EQ(o.progress_interval_s, 0.25);
        o.mu = 0.25;
        o.threads = threads;
        o.progress = record;
        o.progress_payload = &rec;
        o.progress_interval_s = 0.02;
        o.use_symmetry = 0;  // its 24 rotations would finish it in a tenth of the time
        fcg_plan_result *r = nullptr;
        ASSERT_EQ(fcg_plan_grasps(&r, obj, &o), FCG_OK) << fcg_last_error();
        const fcg_plan_stats s = stats_of(r);
        ASSERT_EQ(rec.reports.size(), 3u);  // never called again once it said stop
        EXPECT_EQ(rec.most_inside.load(), 1);
        for (size_t k = 0; k < rec.reports.size(); ++k) {
            const Report &p = rec.reports[k];
            EXPECT_EQ(p.total, 14950u);
            EXPECT_LE(p.valid, p.examined);
            EXPECT_GE(p.elapsed_s, 0.02 * static_cast<double>(k + 1) - 1e-3) << k;
            if (k > 0) {
                EXPECT_GE(p.examined, rec.reports[k - 1].examined);
                EXPECT_GE(p.valid, rec.reports[k - 1].valid);
                EXPECT_GT(p.elapsed_s, rec.reports[k - 1].elapsed_s);
            }
        }
        EXPECT_EQ(s.complete, 0u);
        EXPECT_LT(s.face_sets_examined, s.face_sets_total);
        EXPECT_GE(s.face_sets_examined, rec.reports.back().examined);
        EXPECT_GE(s.position_ok, rec.reports.back().valid);
        // Ranked over what was seen; every grasp returned is still verified.
        const auto gs = fcg::test::grasps_of(r);
        if (s.position_ok > 0) {
            EXPECT_FALSE(gs.empty());
        }
        for (const fcg_grasp &g : gs) {
            EXPECT_EQ(g.force_closure, 1u);
            EXPECT_GT(g.epsilon, 0);
        }
        fcg_plan_result_destroy(r);
    }
    fcg_object_destroy(obj);
}

TEST(Progress, ReportsChangeNothingAndNeverOverlap) {
    // 2,000 sets of the example on two workers, a report due before nearly
    // every set and each report taking 100 us: without the one-at-a-time
    // gate two reports would overlap many times over. Every set evaluated
    // (no symmetry), so that the search lasts many reports even on a loaded
    // machine; with symmetry (the default) only the gate and the grasps are
    // checked, below.
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::rhombicuboctahedron(1));
    ASSERT_NE(obj, nullptr);
    fcg_plan_options o;
    ASSERT_EQ(fcg_plan_options_init(&o, sizeof o), FCG_OK);
    o.mu = 0.25;
    o.threads = 2;
    o.max_face_sets = 2000;
    o.use_symmetry = 0;
    fcg_plan_result *r = nullptr;
    ASSERT_EQ(fcg_plan_grasps(&r, obj, &o), FCG_OK);
    const auto want = fcg::test::grasps_of(r);
    fcg_plan_result_destroy(r);
    ASSERT_FALSE(want.empty());

    Recorder rec;
    rec.sleep_us = 100;
    o.progress = record;
    o.progress_payload = &rec;
    o.progress_interval_s = 1e-6;
    ASSERT_EQ(fcg_plan_grasps(&r, obj, &o), FCG_OK);
    const fcg_plan_stats s = stats_of(r);
    EXPECT_EQ(s.face_sets_examined, 2000u);
    EXPECT_GT(rec.reports.size(), 50u);
    EXPECT_EQ(rec.most_inside.load(), 1);
    for (const Report &p : rec.reports) EXPECT_LT(p.examined, 2000u);  // reports come before a set
    fcg::test::expect_same_grasps(fcg::test::grasps_of(r), want);
    fcg_plan_result_destroy(r);

    // With its 24 rotations: one set per orbit evaluated, the examined count
    // jumping by the images between reports.
    o.use_symmetry = 1;
    o.progress = nullptr;
    ASSERT_EQ(fcg_plan_grasps(&r, obj, &o), FCG_OK);
    const auto want_sym = fcg::test::grasps_of(r);
    fcg_plan_result_destroy(r);
    Recorder sym;
    sym.sleep_us = 100;
    o.progress = record;
    o.progress_payload = &sym;
    ASSERT_EQ(fcg_plan_grasps(&r, obj, &o), FCG_OK);
    EXPECT_GT(stats_of(r).symmetry_order, 1u);
    EXPECT_GT(sym.reports.size(), 0u);
    EXPECT_EQ(sym.most_inside.load(), 1);
    for (const Report &p : sym.reports) EXPECT_LT(p.examined, 2000u);
    fcg::test::expect_same_grasps(fcg::test::grasps_of(r), want_sym);
    fcg_plan_result_destroy(r);
    fcg_object_destroy(obj);
}

TEST(Progress, IntervalMustBeFiniteAndPositiveWhenThereIsACallback) {
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::cube(2));
    ASSERT_NE(obj, nullptr);
    for (double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
        fcg_plan_options o;
        ASSERT_EQ(fcg_plan_options_init(&o, sizeof o), FCG_OK);
        o.mu = 0.25;
        o.progress_interval_s = bad;
        fcg_plan_result *r = nullptr;
        EXPECT_EQ(fcg_plan_grasps(&r, obj, &o), FCG_OK) << bad << ": no callback, nothing to time";
        fcg_plan_result_destroy(r);
        Recorder rec;
        o.progress = record;
        o.progress_payload = &rec;
        r = nullptr;
        EXPECT_EQ(fcg_plan_grasps(&r, obj, &o), FCG_E_INVALID_ARGUMENT) << bad;
        EXPECT_CONTAINS(fcg_last_error(), "progress_interval_s");
        EXPECT_EQ(r, nullptr);
    }
    fcg_object_destroy(obj);
}

}  // namespace
