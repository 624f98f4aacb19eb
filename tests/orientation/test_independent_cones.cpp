// The independent cones T_i: any four vectors, one from each cone of
// half-angle beta_i around n_fi, positively span R^3 (paper section 4.1;
// ALGORITHM.md checked 60,000 draws). Also the containments that make
// C*_i = T_i ∩ C_i non-empty.
#include <gtest/gtest.h>

#include "orientation/orientation.h"
#include "orientation/tetra.h"
#include "random_sets.h"

namespace fcg::orientation {
namespace {

TEST(IndependentCones, FourVectorsFromTheConesAlwaysSpan) {
    testing::Rng rng(2718);
    int sets = 0, draws = 0, failures = 0;
    for (double mu : {0.0, 0.15, 0.25, 0.5, 1.0}) {
        const double alpha = std::atan(mu);
        for (int s = 0; s < 600; ++s) {
            const Quad n = s % 3 == 0 ? testing::uniform_set(rng) : testing::near_hemisphere_set(rng, alpha);
            const OrientationResult r = evaluate_orientation(n, mu);
            if (!r.accepted) continue;
            ++sets;
            for (int i = 0; i < 4; ++i) {
                // n*_i strictly inside T_i; n_f and its cone inside T_i and C_i.
                for (const Vec3 &m : r.t_planes[i]) {
                    EXPECT_GT(m.dot(r.n_star[i]), 0.0);
                    EXPECT_GE(std::asin(m.dot(r.n_f[i])), r.beta[i] - 1e-12);
                }
                EXPECT_LE(angle_between(r.n_f[i], n[i]) + r.beta[i], alpha + 1e-12);
                EXPECT_GE(r.beta[i], 0.0);
                if (mu > 0) {
                    EXPECT_GT(r.beta[i], 0.0);
                }
            }
            EXPECT_TRUE(testing::positively_span(r.n_f)) << "n_f themselves";
            EXPECT_GT(r.ve, 0.0);
            for (int d = 0; d < 40; ++d) {
                Quad x;
                for (int i = 0; i < 4; ++i) x[i] = rng.in_cap(r.n_f[i], r.beta[i]);
                ++draws;
                if (!testing::positively_span(x, 1e-14)) {
                    ++failures;
                    ADD_FAILURE() << "draw does not span: mu " << mu << " set " << s;
                }
            }
        }
    }
    std::printf("T_i property: %d accepted sets, %d draws, %d failures\n", sets, draws, failures);
    EXPECT_GT(draws, 60000 / 2);
    EXPECT_EQ(failures, 0);
}

TEST(IndependentCones, DrawsFromTheWholeTrihedralCones) {
    // Stronger than the circular cones: one vector anywhere in each T_i
    // (rejection sampling around n*_i) still spans.
    testing::Rng rng(1618);
    int draws = 0;
    for (int s = 0; s < 400 && draws < 20000; ++s) {
        const Quad n = testing::near_hemisphere_set(rng, std::atan(0.5));
        const OrientationResult r = evaluate_orientation(n, 0.5);
        if (!r.accepted) continue;
        for (int d = 0; d < 50; ++d) {
            Quad x;
            for (int i = 0; i < 4; ++i) {
                do {
                    x[i] = rng.direction();
                } while (!(r.t_planes[i][0].dot(x[i]) > 0 && r.t_planes[i][1].dot(x[i]) > 0 &&
                           r.t_planes[i][2].dot(x[i]) > 0));
            }
            ++draws;
            EXPECT_TRUE(testing::positively_span(x, 0.0)) << "set " << s;
        }
    }
    EXPECT_GT(draws, 5000);
}

}  // namespace
}  // namespace fcg::orientation
