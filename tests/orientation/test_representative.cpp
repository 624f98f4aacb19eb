// Representative directions n*: inside the cones, origin strictly inside
// their hull, and which construction path handled which sets.
#include <gtest/gtest.h>

#include <map>

#include "orientation/orientation.h"
#include "orientation/representative.h"
#include "orientation/tetra.h"
#include "random_sets.h"

namespace fcg::orientation {
namespace {

// A batch like ALGORITHM.md's (near-hemisphere sets) at several mu, plus
// uniform sets. Every set with margin > 0.02 rad must get a valid n*.
TEST(Representative, EverySetWithMarginGetsValidDirections) {
    testing::Rng rng(99);
    for (double mu : {0.1, 0.25, 0.5, 1.0}) {
        const double alpha = std::atan(mu);
        std::map<NStarPath, int> count;
        double worst_failed_margin = -INFINITY;
        for (int s = 0; s < 3000; ++s) {
            const Quad n = s % 5 == 0 ? testing::uniform_set(rng) : testing::near_hemisphere_set(rng, alpha);
            const SpanningTest t = spanning_test_unchecked(n, alpha);
            const Representative r = representative_directions(n, alpha, t);
            ++count[r.path];
            // The path is decided by the exact test and by 0 in int conv(n).
            EXPECT_EQ(r.path == NStarPath::kNotSpanning, !t.spans);
            EXPECT_EQ(r.path == NStarPath::kNormals, t.spans && origin_inradius(n) > 0.0);
            if (r.path == NStarPath::kFailed) worst_failed_margin = std::max(worst_failed_margin, t.margin);
            if (t.margin > 0.02) {
                ASSERT_NE(r.path, NStarPath::kFailed) << "mu " << mu << " set " << s << " margin " << t.margin;
            }
            if (r.path == NStarPath::kNotSpanning || r.path == NStarPath::kFailed) continue;
            EXPECT_GT(r.inradius, 0.0);
            EXPECT_TRUE(testing::positively_span(r.n_star, 1e-14)) << "0 must be in int conv(n*)";
            for (int i = 0; i < 4; ++i) {
                EXPECT_NEAR(r.n_star[i].norm(), 1.0, 1e-12);
                EXPECT_LE(angle_between(r.n_star[i], n[i]), alpha + 1e-12);
                if (r.path == NStarPath::kNormals) {
                    EXPECT_EQ(r.n_star[i], n[i]);
                }
            }
        }
        std::printf("mu %.2f n* paths:", mu);
        for (const auto &[p, c] : count) std::printf(" %s=%d", to_string(p), c);
        if (count[NStarPath::kFailed]) std::printf(" (largest failed margin %.4f rad)", worst_failed_margin);
        std::printf("\n");
        // The LP path does most of the friction-only work.
        EXPECT_GT(count[NStarPath::kLp], count[NStarPath::kLpImproved] + count[NStarPath::kLpFine]);
    }
}

TEST(Representative, CoplanarNormalsNeedMovesOrLp) {
    // Cube side faces: n itself is flat; n* must leave the plane.
    const Quad n{Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0)};
    const double alpha = std::atan(0.25);
    const Representative r = representative_directions(n, alpha, spanning_test_unchecked(n, alpha));
    EXPECT_TRUE(r.path == NStarPath::kLp || r.path == NStarPath::kLpImproved) << to_string(r.path);
    EXPECT_GT(r.inradius, 0.01);
    EXPECT_TRUE(testing::positively_span(r.n_star));
}

TEST(Representative, RaiseInradiusClimbsOutOfAFlatStart) {
    const Quad n{Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0)};
    const double cap = 0.2;
    const Quad p = raise_inradius(n, cap, n, Vec3(0, 0, 1));
    EXPECT_NEAR(origin_inradius(n), 0.0, 1e-15);
    // Tilting +x, -x up and +y, -y down by the full cap gives the inradius
    // sin(cap) cos(cap) / sqrt(1 + 3 sin^2(cap)) = 0.184. The search is
    // local (single-finger moves) and is only asked to make conv(p) solid
    // with a usable inradius; it reaches 0.0497 here.
    const double s = std::sin(cap), c = std::cos(cap);
    EXPECT_GT(origin_inradius(p), 0.2 * s * c / std::sqrt(1 + 3 * s * s));
    for (int i = 0; i < 4; ++i) EXPECT_LE(angle_between(p[i], n[i]), cap + 1e-12);
}

TEST(Representative, Deterministic) {
    testing::Rng rng(3);
    const double alpha = std::atan(0.3);
    for (int s = 0; s < 50; ++s) {
        const Quad n = testing::near_hemisphere_set(rng, alpha);
        const SpanningTest t = spanning_test_unchecked(n, alpha);
        const Representative a = representative_directions(n, alpha, t);
        const Representative b = representative_directions(n, alpha, t);
        EXPECT_EQ(a.path, b.path);
        for (int i = 0; i < 4; ++i) EXPECT_EQ(a.n_star[i], b.n_star[i]);
    }
}

}  // namespace
}  // namespace fcg::orientation
