// Proposition 1 of the paper, as the paper states it, is sufficient: it
// never accepts a set the exact test rejects. It is not necessary: count the
// spanning sets it misses.
#include <gtest/gtest.h>

#include "orientation/proposition1.h"
#include "orientation/spanning.h"
#include "random_sets.h"

namespace fcg::orientation {
namespace {

TEST(Proposition1, IsSufficientButNotNecessary) {
    testing::Rng rng(31);
    const double mu = 0.25, alpha = std::atan(mu);
    int prop_accepts = 0, exact_accepts = 0, missed = 0, wrong = 0, in_hull = 0;
    const int sets = 20000;
    for (int s = 0; s < sets; ++s) {
        const Quad n = testing::near_hemisphere_set(rng, alpha);
        const Proposition1 p = proposition1(n, mu);
        const SpanningTest t = exact_spanning_test(n, mu);
        in_hull += p.origin_in_hull;
        prop_accepts += p.accepted;
        exact_accepts += t.spans;
        // Sufficiency, with a rounding allowance at the exact boundary.
        if (p.accepted && !(t.margin > -1e-9)) {
            ++wrong;
            ADD_FAILURE() << "Prop. 1 accepts set " << s << " with margin " << t.margin;
        }
        if (t.spans && !p.accepted) ++missed;
    }
    std::printf("Prop. 1 on %d near-hemisphere sets, mu = %.2f: accepts %d (%d with 0 in conv(n)); "
                "exact test accepts %d; Prop. 1 rejects %d spanning sets\n",
                sets, mu, prop_accepts, in_hull, exact_accepts, missed);
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(missed, 0);  // it is only sufficient, as ALGORITHM.md says
    EXPECT_GT(prop_accepts, in_hull);  // ...but does accept friction-only sets
}

TEST(Proposition1, CubeSideFaces) {
    const Quad n{Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0)};
    const Proposition1 p = proposition1(n, 0.25);
    EXPECT_FALSE(p.origin_in_hull);
    EXPECT_NEAR(p.phi, 0.0, 1e-15);  // Pi_l passes through the origin
    EXPECT_EQ(p.ray_count, 8);
    EXPECT_TRUE(p.accepted);
    EXPECT_FALSE(proposition1(n, 0.0).accepted);  // phi < alpha fails
}

TEST(Proposition1, RaysBoundThePlaneSection) {
    // Each ray lies in Pi'_l at exactly alpha from its normal.
    testing::Rng rng(5);
    const double mu = 0.4, alpha = std::atan(mu);
    int checked = 0;
    for (int s = 0; s < 500; ++s) {
        const Quad n = testing::near_hemisphere_set(rng, alpha);
        const Proposition1 p = proposition1(n, mu);
        if (p.origin_in_hull) continue;
        for (int k = 0; k < p.ray_count; ++k) {
            EXPECT_NEAR(p.rays[k].dot(p.plane_normal), 0.0, 1e-12);
            EXPECT_NEAR(p.rays[k].norm(), 1.0, 1e-12);
            double best = INFINITY;
            for (const Vec3 &v : n) best = std::min(best, std::abs(angle_between(p.rays[k], v) - alpha));
            EXPECT_LT(best, 1e-9);
            ++checked;
        }
        for (int d : p.defining) EXPECT_NEAR(std::asin(n[d].dot(p.plane_normal)), p.phi, 1e-12);
    }
    EXPECT_GT(checked, 100);
}

}  // namespace
}  // namespace fcg::orientation
