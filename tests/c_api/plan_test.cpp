// Planning through the C API: options, result accessors, statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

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

}  // namespace
