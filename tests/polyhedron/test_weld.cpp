// Welding (mesh/weld.h) against a brute-force weld of the same rule: each
// vertex, in first-use order, joins the nearest vertex already kept within
// the tolerance (the first kept on ties), else is kept. Near the origin and
// 1e8 away, where the coordinates' spacing (1.5e-8) is coarser than the
// tolerance and the grid's cells are sized by it.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "mesh/weld.h"

namespace {

using fcg::mesh::TriangleMesh;

TriangleMesh brute_force_weld(const TriangleMesh &in, double tolerance) {
    TriangleMesh out;
    std::vector<uint32_t> remap(in.vertices.size(), UINT32_MAX);
    for (const auto &t : in.triangles)
        for (uint32_t v : t) {
            if (remap[v] != UINT32_MAX) continue;
            uint32_t best = UINT32_MAX;
            double best_d2 = tolerance * tolerance;
            for (uint32_t r = 0; r < out.vertices.size(); ++r) {
                const double d2 = (out.vertices[r] - in.vertices[v]).squaredNorm();
                if (d2 < best_d2 || (d2 == best_d2 && best == UINT32_MAX)) best = r, best_d2 = d2;
            }
            if (best == UINT32_MAX) {
                best = static_cast<uint32_t>(out.vertices.size());
                out.vertices.push_back(in.vertices[v]);
            }
            remap[v] = best;
        }
    for (const auto &t : in.triangles) out.triangles.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
    return out;
}

// Clusters of copies of 300 points: copies off by up to 0.7 of the
// tolerance (welded), and copies off by 0.9 to 3 of it, which may or may not be.
TriangleMesh soup(const Eigen::Vector3d &offset, double tolerance, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1), far(0.9, 3.0);
    TriangleMesh m;
    for (int i = 0; i < 300; ++i) {
        const Eigen::Vector3d p = offset + Eigen::Vector3d(u(rng), u(rng), u(rng));
        m.vertices.push_back(p);
        for (int c = 0; c < 4; ++c) {
            const Eigen::Vector3d d = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
            m.vertices.push_back(p + d * (c < 2 ? 0.7 * std::abs(u(rng)) : far(rng)) * tolerance);
        }
    }
    std::vector<uint32_t> ids(m.vertices.size());
    for (uint32_t i = 0; i < ids.size(); ++i) ids[i] = i;
    std::shuffle(ids.begin(), ids.end(), rng);
    for (size_t i = 0; i + 2 < ids.size(); i += 3) m.triangles.push_back({ids[i], ids[i + 1], ids[i + 2]});
    return m;
}

TEST(Weld, JoinsWhatABruteForceWeldJoins) {
    for (const Eigen::Vector3d offset : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1e8, -2e8, 3e8)})
        for (double tolerance : {1e-9, 1e-6, 1e-3})
            for (uint32_t seed : {1u, 2u, 3u}) {
                const TriangleMesh in = soup(offset, tolerance, seed);
                const TriangleMesh got = fcg::mesh::weld_vertices(in, tolerance).mesh;
                const TriangleMesh want = brute_force_weld(in, tolerance);
                ASSERT_EQ(got.vertices.size(), want.vertices.size()) << offset.transpose() << " tol " << tolerance;
                EXPECT_EQ(got.triangles, want.triangles) << offset.transpose() << " tol " << tolerance;
                EXPECT_LT(got.vertices.size(), in.vertices.size());
            }
}

}  // namespace
