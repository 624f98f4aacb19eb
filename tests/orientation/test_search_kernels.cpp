// The fast kernels of the inradius moves give exactly what the plain
// formulas give: MovedVertexDistances against sorted_facet_distances, and
// CapClamp against the atan2 angle test, including sets and points where
// the answer is decided by rounding (flat quads, points on the cap's rim).
#include <gtest/gtest.h>

#include "orientation/cap_clamp.h"
#include "orientation/tetra.h"
#include "random_sets.h"

namespace fcg::orientation {
namespace {

// The plain clamp: the angle by atan2, then the point on the rim.
Vec3 plain_clamp(const Vec3 &n, double cap, const Vec3 &p) {
    if (angle_between(n, p) <= cap) return p.normalized();
    Vec3 w = p - p.dot(n) * n;
    if (w.norm() < 1e-15) return n;
    w.normalize();
    return std::cos(cap) * n + std::sin(cap) * w;
}

void expect_same(const std::array<double, 4> &a, const std::array<double, 4> &b, const char *what, int s) {
    for (int k = 0; k < 4; ++k) EXPECT_EQ(a[k], b[k]) << what << " set " << s << " k " << k;
}

TEST(SearchKernels, MovedVertexDistancesAreSortedFacetDistances) {
    testing::Rng rng(2024);
    int flat_sets = 0, early_exits = 0;
    for (int s = 0; s < 4000; ++s) {
        Quad base;
        for (Vec3 &v : base) v = rng.direction();
        // Every fourth set flat (all four in one plane through 0, as the
        // cube's side normals), every tenth with two coincident vertices.
        if (s % 4 == 1) {
            const Vec3 axis = rng.direction();
            for (Vec3 &v : base) v = (v - v.dot(axis) * axis).normalized();
        }
        if (s % 10 == 3) base[2] = base[0];
        const int i = s % 4;
        const MovedVertexDistances moved(base, i);
        expect_same(moved(base), sorted_facet_distances(base), "base", s);
        for (int k = 0; k < 8; ++k) {
            Quad q = base;
            // Small moves (as the search's), large ones, and back onto a
            // vertex of the fixed facet (a degenerate quad).
            q[i] = k == 7 ? base[(i + 1) % 4] : (base[i] + rng.direction() * (k < 4 ? 1e-3 : 0.5)).normalized();
            const std::array<double, 4> plain = sorted_facet_distances(q);
            if (plain[3] <= 0.0) ++flat_sets;
            expect_same(moved(q), plain, "moved", s);
            // The early exit: false only when the smallest distance is
            // below the limit, otherwise exactly the distances.
            for (double limit : {plain[0] - 1e-9, plain[0], plain[0] + 1e-9, plain[1], plain[3] + 1.0}) {
                std::array<double, 4> d{};
                if (moved.none_below(q, limit, d)) {
                    expect_same(d, plain, "none_below", s);
                } else {
                    EXPECT_LT(plain[0], limit) << "set " << s;
                    ++early_exits;
                }
            }
        }
    }
    EXPECT_GT(flat_sets, 1000) << "the flat branch must be exercised";
    EXPECT_GT(early_exits, 30000) << "the early exit must be exercised";
}

TEST(SearchKernels, CapClampIsTheAtan2Test) {
    testing::Rng rng(77);
    int rim = 0, inside = 0, outside = 0;
    for (double cap : {1e-4, 0.05, 0.2, 0.4, 1.2, 1.49, 1.5, 1.55}) {
        const CapClamp clamp(cap);
        for (int s = 0; s < 3000; ++s) {
            const Vec3 n = rng.direction();
            Vec3 p;
            if (s % 3 == 0) {
                // On the rim to within rounding: the test is decided there.
                p = testing::Rng::at(n, cap * (1 + (rng.uniform() - 0.5) * 1e-13), rng.uniform(0, 2 * M_PI));
                ++rim;
            } else if (s % 3 == 1) {
                p = testing::Rng::at(n, rng.uniform(0, M_PI), rng.uniform(0, 2 * M_PI));
            } else {
                p = -n + rng.direction() * 1e-17;  // opposite: no preferred side
            }
            const Vec3 a = clamp(n, p), b = plain_clamp(n, cap, p);
            EXPECT_EQ(a, b) << "cap " << cap << " set " << s;
            (angle_between(n, p) <= cap ? inside : outside)++;
        }
    }
    EXPECT_GT(rim, 5000);
    EXPECT_GT(inside, 5000);
    EXPECT_GT(outside, 5000);
}

}  // namespace
}  // namespace fcg::orientation
