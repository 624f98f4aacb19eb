// The search order (pipeline/search_order.h): the faces facing the centre of
// mass first, each group in its own farthest-point order; on a solid whose
// every face faces it, the farthest-point order of all faces, as before;
// and on a scanned box, whose sides are hundreds of small faces, a grasp
// within the first few sets (the farthest-point order alone needed 131,072).
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <thread>
#include <tuple>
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

// What the order must be: the facing faces in the farthest-point order of
// their own normals from the largest of them, then the others alike.
std::vector<uint32_t> expected(const std::vector<Eigen::Vector3d> &normals, const std::vector<char> &facing,
                               const std::vector<double> &area) {
    std::vector<uint32_t> out;
    for (char want : {1, 0}) {
        std::vector<uint32_t> ids;
        std::vector<Eigen::Vector3d> n;
        size_t first = 0;
        for (uint32_t i = 0; i < normals.size(); ++i)
            if ((facing[i] != 0) == (want != 0)) {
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
        const SearchOrder order(normals, std::vector<char>(n, 1), area);
        EXPECT_EQ(order.facing(), n);
        EXPECT_EQ(order.all(), farthest_point_order(normals, first)) << n;
    }
}

TEST(SearchOrder, FacingFacesComeFirstEachGroupInItsOwnOrder) {
    std::mt19937 rng(11);
    for (size_t n : {1u, 6u, 300u, 3000u}) {
        const auto normals = random_normals(n, 3 + static_cast<uint32_t>(n));
        std::vector<char> facing(n);
        std::vector<double> area(n);
        size_t count = 0;
        for (size_t i = 0; i < n; ++i) {
            facing[i] = rng() % 3 == 0;
            count += facing[i];
            area[i] = static_cast<double>(rng() % 50);  // ties: the lower index
        }
        const SearchOrder order(normals, facing, area);
        EXPECT_EQ(order.facing(), count);
        const std::vector<uint32_t> want = expected(normals, facing, area);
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

// A box [-1, 1]^3 as a scanner gives it: each side an n x n grid of
// triangle pairs, its inner vertices moved off the side's plane by up to
// 1% of the half-width, so that no two triangles merge into one face.
fcg::shapes::Mesh scanned_box(int n, double amp, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    fcg::shapes::Mesh m;
    std::map<std::tuple<int, int, int>, uint32_t> ids;
    auto vertex = [&](int i, int j, int k) {
        const auto key = std::make_tuple(i, j, k);
        if (auto it = ids.find(key); it != ids.end()) return it->second;
        fcg::shapes::Point p{-1 + 2.0 * i / n, -1 + 2.0 * j / n, -1 + 2.0 * k / n};
        const bool on[3] = {i == 0 || i == n, j == 0 || j == n, k == 0 || k == n};
        if (on[0] + on[1] + on[2] == 1) p[on[0] ? 0 : on[1] ? 1 : 2] *= 1 + amp * u(rng);
        m.vertices.push_back(p);
        return ids[key] = static_cast<uint32_t>(m.vertices.size() - 1);
    };
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side)
            for (int a = 0; a < n; ++a)
                for (int b = 0; b < n; ++b) {
                    auto at = [&](int s, int t) {
                        int c[3];
                        c[axis] = side ? n : 0;
                        c[(axis + 1) % 3] = s;
                        c[(axis + 2) % 3] = t;
                        return vertex(c[0], c[1], c[2]);
                    };
                    uint32_t q[4] = {at(a, b), at(a + 1, b), at(a + 1, b + 1), at(a, b + 1)};
                    if (side == 0) std::swap(q[1], q[3]);
                    m.triangles.push_back({q[0], q[1], q[2]});
                    m.triangles.push_back({q[0], q[2], q[3]});
                }
    return m;
}

TEST(SearchOrder, AScannedBoxGetsAGraspInItsFirstSets) {
    const auto object = fcg::test::to_polyhedron(scanned_box(10, 0.01, 5));
    ASSERT_EQ(object.faces.size(), 1200u);  // no two triangles merged
    auto o = fcg::test::opts(0.25);
    o.edge_margin = 0.001;
    o.max_face_sets = 16;
    o.threads = 1;
    const auto r = fcg::pipeline::plan_grasps(object, o);
    EXPECT_FALSE(r.grasps.empty()) << r.stats.no_grasp_reason;
    EXPECT_FALSE(r.stats.complete);

    // The faces that lead the order are the ones whose polygon holds the foot
    // of the centre of mass (checked here by the triangle's barycentric
    // coordinates), about one per side.
    const fcg::geometry::Tolerance tol(object.length_scale);
    uint64_t excluded = 0;
    const auto shrunk = fcg::pipeline::detail::shrink_faces(object, 0.001, tol, excluded);
    std::vector<double> area(shrunk.size(), 0.0);
    for (size_t i = 0; i < shrunk.size(); ++i)
        for (double a : shrunk[i].areas) area[i] += a;
    const auto order = fcg::pipeline::detail::search_order(object, shrunk, area, object.center_of_mass, tol.eps());
    size_t facing = 0;
    for (size_t p = 0; p < order->size(); ++p) {
        const auto &f = object.faces[shrunk[(*order)[p]].face];
        ASSERT_EQ(f.pieces.size(), 1u);
        const auto &q = f.pieces[0];
        const Eigen::Vector3d c = object.center_of_mass;
        const Eigen::Vector3d foot = c - (f.normal.dot(c) - f.offset) * f.normal;
        const Eigen::Vector3d n = (q[1] - q[0]).cross(q[2] - q[0]);
        const double w0 = (q[2] - q[1]).cross(foot - q[1]).dot(n), w1 = (q[0] - q[2]).cross(foot - q[2]).dot(n),
                     w2 = (q[1] - q[0]).cross(foot - q[0]).dot(n);
        const bool inside = w0 >= -1e-12 && w1 >= -1e-12 && w2 >= -1e-12;
        EXPECT_EQ(inside, p < order->facing()) << "position " << p;
        facing += inside;
    }
    EXPECT_GE(facing, 6u);
    EXPECT_LE(facing, 24u);
}

}  // namespace
