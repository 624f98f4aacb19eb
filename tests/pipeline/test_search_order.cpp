// The search order (pipeline/search_order.h): the faces in tiers by how
// nearly they face the centre of mass, each tier in its own farthest-point
// order; on a solid whose every face faces it, the farthest-point order of
// all faces; and on scanned boxes, whose sides are hundreds of small faces,
// a grasp within the first few sets (the farthest-point order alone needed
// 131,072).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include "helpers.h"
#include "pipeline/internal.h"

using fcg::pipeline::detail::farthest_point_order;
using fcg::pipeline::detail::SearchOrder;

namespace {

std::vector<Eigen::Vector3d> random_normals(size_t n, uint32_t seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> g;
    std::vector<Eigen::Vector3d> v;
    while (v.size() < n) {
        const Eigen::Vector3d u(g(rng), g(rng), g(rng));
        if (u.norm() > 1e-3) v.push_back(u.normalized());
    }
    return v;
}

// What the order must be: the faces of each tier in the farthest-point
// order of their own normals from the largest of them, tier by tier.
std::vector<uint32_t> expected(const std::vector<Eigen::Vector3d> &normals, const std::vector<unsigned char> &tier,
                               const std::vector<double> &area) {
    std::vector<uint32_t> out;
    for (unsigned want = 0; want < 256; ++want) {
        std::vector<uint32_t> ids;
        std::vector<Eigen::Vector3d> n;
        size_t first = 0;
        for (uint32_t i = 0; i < normals.size(); ++i)
            if (tier[i] == want) {
                if (ids.empty() || area[i] > area[ids[first]]) first = ids.size();
                ids.push_back(i);
                n.push_back(normals[i]);
            }
        for (uint32_t k : farthest_point_order(n, first)) out.push_back(ids[k]);
    }
    return out;
}

TEST(SearchOrder, EveryFaceFacingGivesTheFarthestPointOrderOfAll) {
    for (size_t n : {5u, 100u, 2000u}) {  // below and above the spread order's grid
        const auto normals = random_normals(n, 7 + static_cast<uint32_t>(n));
        std::vector<double> area(n);
        for (size_t i = 0; i < n; ++i) area[i] = 1.0 + static_cast<double>((i * 37) % 101);
        size_t first = 0;
        for (size_t i = 1; i < n; ++i)
            if (area[i] > area[first]) first = i;
        const SearchOrder order(normals, std::vector<unsigned char>(n, 0), area);
        EXPECT_EQ(order.facing(), n);
        EXPECT_EQ(order.all(), farthest_point_order(normals, first)) << n;
    }
}

TEST(SearchOrder, TiersComeInTurnEachInItsOwnOrder) {
    std::mt19937 rng(11);
    for (size_t n : {1u, 6u, 300u, 3000u}) {
        const auto normals = random_normals(n, 3 + static_cast<uint32_t>(n));
        std::vector<unsigned char> tier(n);
        std::vector<double> area(n);
        size_t count = 0;
        for (size_t i = 0; i < n; ++i) {
            tier[i] = static_cast<unsigned char>(rng() % 3 == 0 ? 0 : 1 + 2 * (rng() % 4));  // tiers 2, 4, 6 empty
            count += tier[i] == 0;
            area[i] = static_cast<double>(rng() % 50);  // ties: the lower index
        }
        const SearchOrder order(normals, tier, area);
        EXPECT_EQ(order.facing(), count);
        const std::vector<uint32_t> want = expected(normals, tier, area);
        ASSERT_EQ(want.size(), n);
        // Read position by position from two threads, as the workers do.
        std::vector<uint32_t> a(n), b(n);
        std::thread t([&] {
            for (size_t p = 0; p < n; ++p) a[p] = order[p];
        });
        for (size_t p = n; p-- > 0;) b[p] = order[p];
        t.join();
        EXPECT_EQ(a, want) << n;
        EXPECT_EQ(b, want) << n;
        EXPECT_EQ(order.all(), want) << n;
    }
}

// The distance from c's foot on the triangle's plane to the triangle, over
// c's height above it on its inner side (-1: the foot is inside; infinity: c
// is not above it), by the triangle's own closest point (Ericson, Real-Time
// Collision Detection 5.1.5), not the library's edge loop.
double off_foot(const std::vector<Eigen::Vector3d> &q, const Eigen::Vector3d &inward, const Eigen::Vector3d &c) {
    const Eigen::Vector3d &a = q[0], &b = q[1], &d = q[2];
    const double h = inward.dot(c - a);
    if (!(h > 0)) return std::numeric_limits<double>::infinity();
    const Eigen::Vector3d p = c - h * inward;
    const Eigen::Vector3d ab = b - a, ac = d - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return (p - a).norm() / h;
    const Eigen::Vector3d bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return (p - b).norm() / h;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm() / h;
    const Eigen::Vector3d cp = p - d;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return (p - d).norm() / h;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm() / h;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
        return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (d - b))).norm() / h;
    return -1;  // inside
}

// The tiers search_order.cpp documents: 0 inside, then r <= 1/32, 1/16,
// 1/8, 1/4, 1/2, then the rest; -1 when r is within 1e-9 of a bound, where
// rounding may decide.
int tier_of(double r) {
    if (r < 0) return 0;
    const double bounds[] = {1.0 / 32, 1.0 / 16, 1.0 / 8, 1.0 / 4, 1.0 / 2};
    for (int t = 0; t < 5; ++t) {
        if (std::abs(r - bounds[t]) < 1e-9) return -1;
        if (r <= bounds[t]) return t + 1;
    }
    return 6;
}

// The search over a scan's first 64 face sets (mu 0.25, edge margin 0.001, one thread).
fcg::pipeline::PlanResult plan_first_sets(const fcg::polyhedron::Polyhedron &object) {
    auto o = fcg::test::opts(0.25);
    o.edge_margin = 0.001;
    o.max_face_sets = 64;
    o.threads = 1;
    return fcg::pipeline::plan_grasps(object, o);
}

TEST(SearchOrder, ScannedBoxesGetAGraspInTheirFirstSets) {
    // Scans of a box: sides of 10 x 10, 11 x 11 and 20 x 20 cells, inner
    // vertices off the plane by up to 1% or 0.1% of the half-width, 8 seeds
    // each. With the faces holding c_m's foot first and then the spread
    // order of all the others, enumerated by the first position, 6 of these
    // 48 needed more than 64 sets (up to 1,024; and 40 x 40 boxes at 0.1%
    // none within 2^23), the spread order alone 131,072 on one of them.
    for (int cells : {10, 11, 20})
        for (double jitter : {0.01, 0.001})
            for (uint32_t seed = 1; seed <= 8; ++seed) {
                SCOPED_TRACE(::testing::Message() << cells << " cells, jitter " << jitter << ", seed " << seed);
                const auto object = fcg::test::to_polyhedron(fcg::shapes::scanned_box(cells, jitter, seed));
                ASSERT_GE(object.faces.size(), 0.99 * 12 * cells * cells);  // (almost) no two triangles merged
                const auto r = plan_first_sets(object);
                EXPECT_FALSE(r.grasps.empty()) << r.stats.no_grasp_reason;
                EXPECT_FALSE(r.stats.complete);
            }
}

TEST(SearchOrder, AScannedConesFirstTiersAreTakenTogetherUntilTheySpan) {
    // Truncated cones (top radius 0.05 and 0.2) as scans give them: the
    // faces that face the centre of mass are a ring of the side and perhaps
    // some of the top, all pointing downwards, so that no four of them pass
    // orientation. With the first tier alone in the first positions, 20 of
    // these 24 needed more than 64 sets (up to 524,288).
    for (double top : {0.05, 0.2})
        for (double jitter : {0.003, 0.01})
            for (uint32_t seed = 1; seed <= 6; ++seed) {
                SCOPED_TRACE(::testing::Message() << "top " << top << ", jitter " << jitter << ", seed " << seed);
                const auto object =
                    fcg::test::to_polyhedron(fcg::shapes::scanned_cylinder(48, 16, 16, jitter, seed, top));
                const auto r = plan_first_sets(object);
                EXPECT_FALSE(r.grasps.empty()) << r.stats.no_grasp_reason;
            }
}

// The faces' tiers are found on the planner's threads: any count gives
// the order one thread gives, on a scan of 19,200 triangles (up to nine
// workers) and a UV sphere of 10,800 faces.
TEST(SearchOrder, AnyThreadCountGivesTheSameOrder) {
    for (const auto &mesh : {fcg::shapes::scanned_box(40, 0.01, 3), fcg::shapes::uv_sphere(90, 120)}) {
        const auto object = fcg::test::to_polyhedron(mesh);
        const fcg::geometry::Tolerance tol(object.length_scale);
        uint64_t excluded = 0;
        const auto shrunk = fcg::pipeline::detail::shrink_faces(object, 0.001, tol, excluded);
        ASSERT_GT(shrunk.size(), 10000u);
        std::vector<double> area(shrunk.size(), 0.0);
        for (size_t i = 0; i < shrunk.size(); ++i)
            for (double a : shrunk[i].areas) area[i] += a;
        const auto one = fcg::pipeline::detail::search_order(object, shrunk, area, object.center_of_mass, tol.eps(), 1);
        for (unsigned threads : {2u, 3u, 16u}) {
            const auto many =
                fcg::pipeline::detail::search_order(object, shrunk, area, object.center_of_mass, tol.eps(), threads);
            EXPECT_EQ(many->facing(), one->facing()) << threads << " threads";
            EXPECT_EQ(many->all(), one->all()) << threads << " threads";
        }
    }
}

TEST(SearchOrder, AScannedBoxsFacesComeInTiersOfHowNearlyTheyFaceTheCentre) {
    for (uint32_t seed : {1u, 5u}) {
        const auto object = fcg::test::to_polyhedron(fcg::shapes::scanned_box(10, 0.01, seed));
        const fcg::geometry::Tolerance tol(object.length_scale);
        uint64_t excluded = 0;
        const auto shrunk = fcg::pipeline::detail::shrink_faces(object, 0.001, tol, excluded);
        std::vector<double> area(shrunk.size(), 0.0);
        for (size_t i = 0; i < shrunk.size(); ++i)
            for (double a : shrunk[i].areas) area[i] += a;
        const auto order = fcg::pipeline::detail::search_order(object, shrunk, area, object.center_of_mass, tol.eps());
        ASSERT_EQ(order->size(), shrunk.size());
        // The first group is tiers 0 to some T, taken together until their
        // normals span; the other tiers follow in turn.
        std::vector<int> tiers;
        for (size_t p = 0; p < order->size(); ++p) {
            const auto &f = object.faces[shrunk[(*order)[p]].face];
            ASSERT_EQ(f.pieces.size(), 1u);
            tiers.push_back(tier_of(off_foot(f.pieces[0], f.normal, object.center_of_mass)));
        }
        ASSERT_GT(order->facing(), 0u);
        int merged = 0;
        for (size_t p = 0; p < order->facing(); ++p) merged = std::max(merged, tiers[p]);
        int last = merged;
        std::vector<size_t> count(7, 0);
        for (size_t p = 0; p < order->size(); ++p) {
            const int t = tiers[p];
            if (t < 0) continue;  // on a bound
            ++count[t];
            if (p < order->facing()) continue;
            EXPECT_GT(t, merged) << "position " << p;
            EXPECT_GE(t, last) << "position " << p;
            last = std::max(last, t);
        }
        EXPECT_LT(merged, 6);
        // Every side has faces within 1/8 of facing the centre.
        EXPECT_GE(count[0] + count[1] + count[2] + count[3], 6u);
        EXPECT_GT(count[6], shrunk.size() / 2);
    }
}

}  // namespace
