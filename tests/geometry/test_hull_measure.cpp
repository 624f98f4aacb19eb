// hullMeasure() (the search's fast volume and centroid of a hull) against
// convexHull() (Qhull) and against analytic answers, on random sets, sets
// with many coplanar points, two clipped polytopes, slivers and flat sets.
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "geometry/hull.h"
#include "geometry/hull_measure.h"
#include "geometry/prism.h"

namespace fcg::geometry {
namespace {

using Eigen::Vector3d;
const Tolerance kTol(1.0);

// Returns whether the fast path answered; when it did, it must agree with Qhull.
bool agrees_with_qhull(const std::vector<Vector3d> &pts, const char *what) {
    const auto m = hullMeasure(pts, kTol.eps());
    const ConvexPolytope q = convexHull(pts, kTol);
    if (!m) return false;
    EXPECT_EQ(q.dimension(), 3) << what;
    EXPECT_NEAR(m->volume, q.volume(), 1e-9 * std::max(1.0, q.volume())) << what;
    EXPECT_LT((m->centroid - q.centroid()).norm(), 1e-9) << what;
    return true;
}

TEST(HullMeasure, UnitCubeCornersAndGrid) {
    std::vector<Vector3d> corners;
    for (int i = 0; i < 8; ++i) corners.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    const auto m = hullMeasure(corners, kTol.eps());
    ASSERT_TRUE(m);
    EXPECT_NEAR(m->volume, 1.0, 1e-14);
    EXPECT_LT((m->centroid - Vector3d(0.5, 0.5, 0.5)).norm(), 1e-14);
    // A 5x5x5 grid: 98 points on the surface are coplanar with a facet,
    // 27 inside. Same cube.
    std::vector<Vector3d> grid;
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j)
            for (int k = 0; k < 5; ++k) grid.emplace_back(i / 4.0, j / 4.0, k / 4.0);
    const auto g = hullMeasure(grid, kTol.eps());
    ASSERT_TRUE(g);
    EXPECT_NEAR(g->volume, 1.0, 1e-12);
    EXPECT_LT((g->centroid - Vector3d(0.5, 0.5, 0.5)).norm(), 1e-12);
}

TEST(HullMeasure, RandomSetsAgreeWithQhull) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    int answered = 0, total = 0;
    for (int n : {4, 5, 8, 16, 46, 100})
        for (int t = 0; t < 50; ++t) {
            std::vector<Vector3d> pts;
            for (int i = 0; i < n; ++i) pts.emplace_back(u(rng), 0.5 * u(rng), 0.2 * u(rng));
            answered += agrees_with_qhull(pts, "random");
            ++total;
        }
    EXPECT_EQ(answered, total);  // general position: the fast path always certifies
}

TEST(HullMeasure, ClippedPolytopesAgreeWithQhull) {
    // conv(A ∪ B) of two prisms cut by a box, as in the quality stage:
    // many points on shared planes.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    const Box box = Box::cube(Vector3d::Zero(), 2.0);
    int answered = 0, total = 0;
    for (int t = 0; t < 200; ++t) {
        auto polygon = [&](double z) {
            Polygon3 p;
            const int k = 3 + t % 5;
            for (int i = 0; i < k; ++i) {
                const double a = 2 * M_PI * i / k;
                p.points.emplace_back(0.5 * std::cos(a), 0.5 * std::sin(a), z);
            }
            p.normal = Vector3d::UnitZ();
            return p;
        };
        const Vector3d d1(0.3 * u(rng), 0.3 * u(rng), 1), d2(0.3 * u(rng), 0.3 * u(rng), 1);
        const ConvexPolytope a = prism(polygon(0), d1, box, kTol).clipped(Plane{Vector3d::UnitZ(), 0.2 * u(rng)});
        const ConvexPolytope b =
            prism(polygon(0), d2, box, kTol).clipped(Plane{-Vector3d::UnitZ(), -0.8 - 0.1 * u(rng)});
        std::vector<Vector3d> pts = a.vertices();
        pts.insert(pts.end(), b.vertices().begin(), b.vertices().end());
        answered += agrees_with_qhull(pts, "prisms");
        ++total;
    }
    std::printf("fast path certified %d of %d\n", answered, total);
    EXPECT_GE(answered, total * 9 / 10);
}

TEST(HullMeasure, FlatAndTinySetsAreLeftToQhull) {
    std::vector<Vector3d> square{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1e-12}};
    EXPECT_FALSE(hullMeasure(square, kTol.eps()));
    EXPECT_FALSE(hullMeasure({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, kTol.eps()));
    EXPECT_FALSE(hullMeasure({}, kTol.eps()));
    // Duplicates within eps count once: a tetrahedron given twice.
    std::vector<Vector3d> tet{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    auto twice = tet;
    for (const auto &p : tet) twice.push_back(p + Vector3d(1e-12, 0, 0));
    const auto m = hullMeasure(twice, kTol.eps());
    ASSERT_TRUE(m);
    EXPECT_NEAR(m->volume, 1.0 / 6.0, 1e-12);
    EXPECT_LT((m->centroid - Vector3d(0.25, 0.25, 0.25)).norm(), 1e-12);
    EXPECT_FALSE(hullMeasure({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, std::nan("")}}, kTol.eps()));
}

TEST(HullMeasure, ThinSliverAgreesWithQhull) {
    std::vector<Vector3d> pts;
    for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1, ((i >> 1) & 1) * 1e-6, ((i >> 2) & 1) * 0.5);
    ASSERT_TRUE(agrees_with_qhull(pts, "sliver"));
}

}  // namespace
}  // namespace fcg::geometry
