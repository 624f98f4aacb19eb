// Convex hull of point sets (C_D).
#include <random>

#include <gtest/gtest.h>

#include "geometry/hull.h"
#include "test_util.h"

namespace fcg::geometry {
namespace {

using Eigen::Vector3d;
using test::expectNear;

const Tolerance kTol(1.0);

TEST(Hull, CubeCornersWithInteriorPoints) {
    std::vector<Vector3d> p;
    for (int i = 0; i < 8; ++i) p.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    p.emplace_back(0.5, 0.5, 0.5);
    p.emplace_back(0.2, 0.9, 0.4);
    p.emplace_back(0.5, 0.5, 1.0);  // on a face
    const ConvexPolytope h = convexHull(p, kTol);
    EXPECT_EQ(h.dimension(), 3);
    EXPECT_NEAR(h.volume(), 1.0, 1e-14);
    expectNear(h.centroid(), Vector3d::Constant(0.5), 1e-14);
    EXPECT_EQ(h.faces().size(), 6u);
    EXPECT_EQ(h.vertices().size(), 8u);
}

TEST(Hull, TwoTetrahedraAgainstQhullVolume) {
    // C_D-like: conv of two disjoint polytopes' vertices.
    const ConvexPolytope a = convexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, kTol);
    const ConvexPolytope b = convexHull({{2, 2, 2}, {3, 2, 2}, {2, 3, 2}, {2, 2, 3}}, kTol);
    const ConvexPolytope c = convexHull(a, b);
    std::vector<Vector3d> all = a.vertices();
    all.insert(all.end(), b.vertices().begin(), b.vertices().end());
    EXPECT_NEAR(c.volume(), test::qhullVolume(all), 1e-12);
    EXPECT_TRUE(test::closedSurface(c));
    for (const auto &v : all) EXPECT_TRUE(c.contains(v));
}

TEST(Hull, RandomPointClouds) {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> N(0.0, 1.0);
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<Vector3d> p;
        const int n = 4 + trial % 40;
        for (int k = 0; k < n; ++k) p.emplace_back(N(rng), N(rng), N(rng));
        const ConvexPolytope h = convexHull(p, kTol);
        ASSERT_EQ(h.dimension(), 3);
        EXPECT_NEAR(h.volume(), test::qhullVolume(p), 1e-11 * h.volume()) << trial;
        for (const auto &q : p) EXPECT_TRUE(h.contains(q)) << trial;
        // Every hull vertex is one of the input points.
        for (const auto &v : h.vertices()) {
            double best = 1e300;
            for (const auto &q : p) best = std::min(best, (v - q).norm());
            EXPECT_LE(best, 1e-9) << trial;
        }
        EXPECT_TRUE(test::closedSurface(h)) << trial;
    }
}

TEST(Hull, FlatInputs) {
    EXPECT_TRUE(convexHull(std::vector<Vector3d>{}, kTol).empty());
    const ConvexPolytope pt = convexHull({{1, 2, 3}, {1, 2, 3 + 1e-12}}, kTol);
    EXPECT_EQ(pt.dimension(), 0);
    const ConvexPolytope seg = convexHull({{0, 0, 0}, {1, 1, 1}, {0.5, 0.5, 0.5}, {2, 2, 2}}, kTol);
    EXPECT_EQ(seg.dimension(), 1);
    expectNear(seg.centroid(), Vector3d::Constant(1.0), 1e-15);
    // Coplanar square with an interior point, tilted.
    const Vector3d u = Vector3d(1, 1, 0).normalized(), v = Vector3d(0, 0, 1);
    const ConvexPolytope sq = convexHull({u * 0, u * 2, u * 2 + v * 2, v * 2, u + v}, kTol);
    EXPECT_EQ(sq.dimension(), 2);
    EXPECT_NEAR(sq.area(), 4.0, 1e-14);
    EXPECT_EQ(sq.volume(), 0.0);
    expectNear(sq.centroid(), u + v, 1e-14);
}

}  // namespace
}  // namespace fcg::geometry
