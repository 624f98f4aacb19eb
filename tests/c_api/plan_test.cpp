// Planning through the C API: options, result accessors, statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "test_support.h"

namespace {

TEST(Plan, CubeThroughTheCApi) {
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::cube(2));
    ASSERT_NE(obj, nullptr);
    fcg_plan_options o;
    ASSERT_EQ(fcg_plan_options_init(&o, sizeof o), FCG_OK);
    fcg_plan_result *r = nullptr;
    EXPECT_EQ(fcg_plan_grasps(&r, obj, &o), FCG_E_INVALID_ARGUMENT);  // mu has no default
    EXPECT_CONTAINS(fcg_last_error(), "mu is not set");
    EXPECT_EQ(r, nullptr);
    o.mu = 0.25;
    ASSERT_EQ(fcg_plan_grasps(&r, obj, &o), FCG_OK) << fcg_last_error();
    size_t n = 0;
    ASSERT_EQ(fcg_plan_result_grasp_count(&n, r), FCG_OK);
    EXPECT_EQ(n, 3u);  // concurrent, flat-pencil and regulus on the best set
    EXPECT_STREQ(fcg_plan_result_reason(r), "");
    fcg_plan_stats s{};
    s.struct_size = sizeof s;
    ASSERT_EQ(fcg_plan_result_stats(&s, r), FCG_OK);
    EXPECT_EQ(s.complete, 1u);
    EXPECT_EQ(s.face_sets_total, 15u);
    EXPECT_EQ(s.orientation_ok, 15u);
    EXPECT_NEAR(s.torque_scale, std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(s.edge_margin, 0.02 * 2 * std::sqrt(3.0), 1e-12);
    for (size_t i = 0; i < n; ++i) {
        fcg_grasp g{};
        g.struct_size = sizeof g;
        ASSERT_EQ(fcg_plan_result_grasp(&g, r, i), FCG_OK);
        EXPECT_EQ(g.force_closure, 1u);
        EXPECT_GT(g.epsilon, 0);
        EXPECT_GE(g.quality, 0);
        EXPECT_LE(g.quality, 1);
        // Re-score the returned contacts through the public scoring entry point.
        fcg_score_options so;
        fcg_score_options_init(&so, sizeof so);
        so.mu = 0.25;
        fcg_contact_score cs{};
        cs.struct_size = sizeof cs;
        ASSERT_EQ(fcg_score_contacts_on_object(&cs, nullptr, obj, &g.points[0][0], &so), FCG_OK);
        EXPECT_EQ(cs.force_closure, 1u);
        EXPECT_NEAR(cs.epsilon, g.epsilon, 1e-9);
    }
    fcg_grasp g{};
    g.struct_size = sizeof g;
    EXPECT_EQ(fcg_plan_result_grasp(&g, r, n), FCG_E_OUT_OF_RANGE);
    EXPECT_CONTAINS(fcg_plan_result_last_error(r), "does not exist");
    fcg_plan_result_destroy(r);
    fcg_plan_result_destroy(nullptr);

    o.mu = 0;
    ASSERT_EQ(fcg_plan_grasps(&r, obj, &o), FCG_OK);
    fcg_plan_result_grasp_count(&n, r);
    EXPECT_EQ(n, 0u);
    EXPECT_STREQ(fcg_plan_result_reason(r), "no face set passed orientation");
    fcg_plan_result_destroy(r);
    o.mu = -1;
    EXPECT_EQ(fcg_plan_grasps(&r, obj, &o), FCG_E_INVALID_ARGUMENT);
    fcg_object_destroy(obj);
}

struct PlanOutcome {
    fcg_status status = FCG_OK;
    uint64_t counts[7] = {};  // complete, examined, evaluated, orientation_ok, position_ok, concurrent_ok, rejected
    std::vector<fcg_grasp> grasps;
};

PlanOutcome plan(const fcg_object *obj, uint32_t threads) {
    fcg_plan_options o;
    fcg_plan_options_init(&o, sizeof o);
    o.mu = 0.5;
    o.threads = threads;
    o.use_symmetry = 0;
    o.max_face_sets = 2048;  // 32 search workers
    PlanOutcome out;
    fcg_plan_result *r = nullptr;
    out.status = fcg_plan_grasps(&r, obj, &o);
    if (out.status != FCG_OK) return out;
    fcg_plan_stats s{};
    s.struct_size = sizeof s;
    fcg_plan_result_stats(&s, r);
    const uint64_t c[7] = {s.complete, s.face_sets_examined, s.face_sets_evaluated, s.orientation_ok,
                           s.position_ok, s.concurrent_ok, s.verification_rejected};
    std::memcpy(out.counts, c, sizeof c);
    out.grasps = fcg::test::grasps_of(r);
    fcg_plan_result_destroy(r);
    return out;
}

// Far more threads asked for than can start: the search and the
// verifications run on those that do and on the calling thread, and the
// result is the one-thread result (neither std::terminate nor an error).
TEST(Plan, ThreadsThatCannotStartLeaveTheResultUnchanged) {
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::prism(fcg::shapes::regular_polygon(40), 0, 1));
    ASSERT_NE(obj, nullptr) << fcg_last_error();
    const PlanOutcome want = plan(obj, 1);
    ASSERT_EQ(want.status, FCG_OK) << fcg_last_error();
    ASSERT_FALSE(want.grasps.empty());

    fcg::test::ThreadCap cap;
    const std::string report = fcg::test::in_child_with_few_threads(4, cap, [&] {
        const PlanOutcome got = plan(obj, 4096);  // the most fcg_plan_options.threads takes
        std::string r = std::to_string(got.status) + " " + fcg_last_error() + "\n";
        r.append(reinterpret_cast<const char *>(got.counts), sizeof got.counts);
        r.append(reinterpret_cast<const char *>(got.grasps.data()), got.grasps.size() * sizeof(fcg_grasp));
        return r;
    });
    fcg_object_destroy(obj);
    ASSERT_EQ(cap.failure, "");
    EXPECT_LE(cap.started, 4) << "the thread cap did not bind";

    const size_t line = report.find('\n');
    ASSERT_NE(line, std::string::npos);
    const std::string status_line = report.substr(0, line);
    ASSERT_EQ(std::stoi(status_line), FCG_OK) << status_line;
    const std::string data = report.substr(line + 1);
    ASSERT_GE(data.size(), sizeof want.counts);
    EXPECT_EQ(std::memcmp(data.data(), want.counts, sizeof want.counts), 0) << "the statistics differ";
    ASSERT_EQ((data.size() - sizeof want.counts) % sizeof(fcg_grasp), 0u);
    std::vector<fcg_grasp> got((data.size() - sizeof want.counts) / sizeof(fcg_grasp));
    std::memcpy(got.data(), data.data() + sizeof want.counts, got.size() * sizeof(fcg_grasp));
    fcg::test::expect_same_grasps(got, want.grasps);
}

}  // namespace
