// boundary_loops (polyhedron/face_boundary.h) walks sorted vectors of edges;
// it must give the loops the std::set / std::multimap walk it replaced gave,
// loop for loop and vertex for vertex (that walk is kept here as the
// reference). On random regions of a triangulated grid, whose loops touch at
// vertices (where the turning rule picks the way on), with holes, and on a
// checkerboard, where every inner vertex is such a touch.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>

#include "polyhedron/face_boundary.h"

namespace {

using fcg::mesh::TriangleMesh;
using fcg::polyhedron::TriangleRegion;

std::vector<std::vector<uint32_t>> reference_loops(const TriangleMesh &surface, const TriangleRegion &region) {
    const auto &V = surface.vertices;
    std::set<std::pair<uint32_t, uint32_t>> inner;
    for (uint32_t t : region.triangles)
        for (int k = 0; k < 3; ++k) inner.insert({surface.triangles[t][k], surface.triangles[t][(k + 1) % 3]});
    std::multimap<uint32_t, uint32_t> out_edges;
    for (const auto &[a, b] : inner)
        if (!inner.count({b, a})) out_edges.emplace(a, b);
    const Eigen::Vector3d n = region.outward_normal;
    std::vector<std::vector<uint32_t>> loops;
    while (!out_edges.empty()) {
        auto first = out_edges.begin();
        const uint32_t start = first->first;
        uint32_t prev = start, cur = first->second;
        out_edges.erase(first);
        std::vector<uint32_t> loop{start};
        std::size_t guard = 0;
        while (cur != start && guard++ < surface.vertices.size() + 8) {
            loop.push_back(cur);
            auto [lo, hi] = out_edges.equal_range(cur);
            if (lo == hi) break;
            auto pick = lo;
            if (std::next(lo) != hi) {
                const Eigen::Vector3d back = V[prev] - V[cur];
                double best = INFINITY;
                for (auto it = lo; it != hi; ++it) {
                    const Eigen::Vector3d d = V[it->second] - V[cur];
                    double ang = std::atan2(d.cross(back).dot(n), d.dot(back));
                    if (ang <= 0) ang += 2 * M_PI;
                    if (ang < best) {
                        best = ang;
                        pick = it;
                    }
                }
            }
            prev = cur;
            cur = pick->second;
            out_edges.erase(pick);
        }
        loops.push_back(std::move(loop));
    }
    return loops;
}

// A k x k grid of unit squares in z = 0, each cut into two triangles
// (counter-clockwise seen from +z), the diagonal alternating with `flip`.
TriangleMesh grid(uint32_t k, bool flip) {
    TriangleMesh m;
    for (uint32_t y = 0; y <= k; ++y)
        for (uint32_t x = 0; x <= k; ++x) m.vertices.emplace_back(double(x), double(y), 0.0);
    auto id = [k](uint32_t x, uint32_t y) { return y * (k + 1) + x; };
    for (uint32_t y = 0; y < k; ++y)
        for (uint32_t x = 0; x < k; ++x) {
            const uint32_t a = id(x, y), b = id(x + 1, y), c = id(x + 1, y + 1), d = id(x, y + 1);
            if (flip && (x + y) % 2) {
                m.triangles.push_back({a, b, d});
                m.triangles.push_back({b, c, d});
            } else {
                m.triangles.push_back({a, b, c});
                m.triangles.push_back({a, c, d});
            }
        }
    return m;
}

TEST(FaceBoundary, LoopsAreTheOnesTheMapWalkGave) {
    std::mt19937 rng(1224);
    size_t loops_seen = 0, multi_loop = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const uint32_t k = 2 + trial % 9;
        const TriangleMesh m = grid(k, trial % 2 == 1);
        TriangleRegion r;
        r.outward_normal = Eigen::Vector3d(0, 0, trial % 3 == 0 ? -1.0 : 1.0);
        // Squares kept at random (with both triangles, or one), or a checkerboard of them.
        for (uint32_t t = 0; t < m.triangles.size(); ++t) {
            const uint32_t sq = t / 2, x = sq % k, y = sq / k;
            const bool keep = trial % 10 == 9 ? (x + y) % 2 == 0 : (trial % 4 == 0 ? rng() % 3 != 0 : rng() % 2 == 0);
            if (keep) r.triangles.push_back(t);
        }
        if (r.triangles.empty()) continue;
        const auto got = fcg::polyhedron::boundary_loops(m, r), want = reference_loops(m, r);
        ASSERT_EQ(got, want) << "trial " << trial;
        loops_seen += got.size();
        multi_loop += got.size() > 1;
    }
    EXPECT_GT(loops_seen, 500u);
    EXPECT_GT(multi_loop, 100u);
}

// Two squares of the grid touching at one corner (vertex 4 of a 2 x 2 grid):
// the walk turns at the touch to keep each square its own loop.
TEST(FaceBoundary, SquaresTouchingAtACornerAreTwoLoops) {
    const TriangleMesh m = grid(2, false);  // vertices y * 3 + x; squares 0 (lower left) .. 3
    TriangleRegion r;
    r.outward_normal = Eigen::Vector3d(0, 0, 1);
    r.triangles = {0, 1, 6, 7};  // squares 0 and 3
    const std::vector<std::vector<uint32_t>> want{{0, 1, 4, 3}, {4, 5, 8, 7}};
    EXPECT_EQ(fcg::polyhedron::boundary_loops(m, r), want);
    EXPECT_EQ(reference_loops(m, r), want);
}

// Triangle soups: repeated and reversed triangles, shared and coincident
// vertices, random normals, boundaries that do not close (the walk stops).
TEST(FaceBoundary, SoupsGiveTheLoopsTheMapWalkGave) {
    std::mt19937 rng(2412);
    std::uniform_real_distribution<double> coord(-1.0, 1.0);
    for (int trial = 0; trial < 2000; ++trial) {
        TriangleMesh m;
        const uint32_t nv = 3 + trial % 12;
        for (uint32_t v = 0; v < nv; ++v) m.vertices.emplace_back(coord(rng), coord(rng), trial % 5 == 0 ? 0.0 : coord(rng));
        if (trial % 7 == 0) m.vertices.back() = m.vertices.front();  // coincident
        const uint32_t nt = 1 + rng() % 10;
        for (uint32_t t = 0; t < nt; ++t) {
            fcg::mesh::Triangle tri{uint32_t(rng() % nv), uint32_t(rng() % nv), uint32_t(rng() % nv)};
            m.triangles.push_back(tri);
            if (rng() % 4 == 0) m.triangles.push_back(tri);                        // repeated
            if (rng() % 4 == 0) m.triangles.push_back({tri[0], tri[2], tri[1]});  // reversed
        }
        TriangleRegion r;
        for (uint32_t t = 0; t < m.triangles.size(); ++t)
            if (rng() % 3 != 0) r.triangles.push_back(t);
        if (r.triangles.empty()) r.triangles.push_back(0);
        r.outward_normal = Eigen::Vector3d(coord(rng), coord(rng), coord(rng)).normalized();
        ASSERT_EQ(fcg::polyhedron::boundary_loops(m, r), reference_loops(m, r)) << "trial " << trial;
    }
}

}  // namespace
