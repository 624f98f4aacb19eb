// Winding repair (mesh/surface_repair.h) on meshes whose right winding is
// known: a geodesic sphere and two boxes, wound outward by construction, with
// random triangles flipped. The repaired surface must give every triangle
// its original winding back, count the flipped ones, and keep the volume.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "common/error.h"
#include "common/text.h"
#include "mesh/surface_repair.h"
#include "shapes.h"

namespace {

using fcg::mesh::TriangleMesh;

TriangleMesh to_mesh(const std::vector<fcg::shapes::Mesh> &parts) {
    TriangleMesh m;
    for (const auto &p : parts) {
        const auto base = static_cast<uint32_t>(m.vertices.size());
        for (const auto &v : p.vertices) m.vertices.emplace_back(v[0], v[1], v[2]);
        for (const auto &t : p.triangles) m.triangles.push_back({base + t[0], base + t[1], base + t[2]});
    }
    return m;
}

// Whether triangle `t` of `s` runs through the same points in the same
// cyclic order as `want` of `m`.
bool same_winding(const fcg::mesh::Surface &s, size_t t, const TriangleMesh &m, const fcg::mesh::Triangle &want) {
    const auto &got = s.mesh.triangles[t];
    for (int r = 0; r < 3; ++r) {
        bool all = true;
        for (int k = 0; k < 3; ++k) all = all && s.mesh.vertices[got[(k + r) % 3]] == m.vertices[want[k]];
        if (all) return true;
    }
    return false;
}

TEST(SurfaceRepair, FlippedTrianglesGetTheirWindingBack) {
    const std::vector<std::vector<fcg::shapes::Mesh>> objects{
        {fcg::shapes::geodesic_sphere(3, 0.3, 11)},
        {fcg::shapes::box({1, 2, 3}, {0, 0, 0})},
        {fcg::shapes::box({1, 1, 1}, {0, 0, 0}), fcg::shapes::box({0.5, 0.5, 0.5}, {5, 0, 0})}};
    std::mt19937 rng(7);
    int cases = 0;
    for (const auto &parts : objects)
        for (double share : {0.0, 0.1, 0.3, 0.45}) {
            const TriangleMesh right = to_mesh(parts);
            TriangleMesh mixed = right;
            std::vector<bool> flipped(right.triangles.size(), false);
            size_t kept_flipped = 0;
            const size_t first_body_end = parts[0].triangles.size();  // the largest body comes first
            for (size_t t = 0; t < mixed.triangles.size(); ++t)
                if (std::uniform_real_distribution<double>(0, 1)(rng) < share) {
                    std::swap(mixed.triangles[t][1], mixed.triangles[t][2]);
                    flipped[t] = true;
                    kept_flipped += t < first_body_end;
                }
            fcg::mesh::RepairReport report;
            const fcg::mesh::Surface s =
                fcg::mesh::repair_surface(mixed, 10.0, fcg::mesh::BodiesPolicy::kKeepLargest, report);
            ASSERT_EQ(s.mesh.triangles.size(), first_body_end);
            for (size_t t = 0; t < s.mesh.triangles.size(); ++t)
                ASSERT_TRUE(same_winding(s, t, right, right.triangles[s.triangle_ids[t]]))
                    << "triangle " << s.triangle_ids[t] << (flipped[s.triangle_ids[t]] ? " (flipped)" : "")
                    << ", share " << share;
            EXPECT_FALSE(report.inside_out);
            EXPECT_EQ(report.reoriented_triangles, kept_flipped);
            EXPECT_GT(s.volume, 0);
            ++cases;
        }
    EXPECT_EQ(cases, 12);
}

// Every triangle flipped: the body is inside out, and comes back outward.
TEST(SurfaceRepair, AnInsideOutBodyIsTurned) {
    const TriangleMesh right = to_mesh({fcg::shapes::geodesic_sphere(2, 0.2, 3)});
    TriangleMesh inside_out = right;
    for (auto &t : inside_out.triangles) std::swap(t[1], t[2]);
    fcg::mesh::RepairReport report;
    const fcg::mesh::Surface s = fcg::mesh::repair_surface(inside_out, 2.0, fcg::mesh::BodiesPolicy::kReject, report);
    EXPECT_TRUE(report.inside_out);
    for (size_t t = 0; t < s.mesh.triangles.size(); ++t)
        ASSERT_TRUE(same_winding(s, t, right, right.triangles[s.triangle_ids[t]])) << t;
}

// The first edge named by the open and non-manifold errors: the smallest
// (lower vertex, higher vertex) pair among the open edges, and the edge
// whose third triangle comes first (not the smallest such edge).
TEST(SurfaceRepair, ErrorsNameTheFirstBadEdge) {
    const TriangleMesh closed = to_mesh({fcg::shapes::box({1, 1, 1}, {0, 0, 0})});
    const auto &V = closed.vertices;
    auto edge_text = [&](uint32_t a, uint32_t b) {
        return fcg::point_text(V[std::min(a, b)]) + " to " + fcg::point_text(V[std::max(a, b)]);
    };
    auto edge = [](uint32_t a, uint32_t b) { return std::pair<uint32_t, uint32_t>(std::min(a, b), std::max(a, b)); };
    auto message = [](const TriangleMesh &m, fcg_status code) {
        fcg::mesh::RepairReport report;
        try {
            fcg::mesh::repair_surface(m, 2.0, fcg::mesh::BodiesPolicy::kReject, report);
        } catch (const fcg::Error &e) {
            EXPECT_EQ(e.code(), code) << e.what();
            return std::string(e.what());
        }
        ADD_FAILURE() << "accepted";
        return std::string();
    };
    TriangleMesh m = closed;
    m.triangles.erase(m.triangles.begin() + 5);  // opens its three edges
    const auto &t = closed.triangles[5];
    std::pair<uint32_t, uint32_t> smallest{UINT32_MAX, UINT32_MAX};
    for (int k = 0; k < 3; ++k) smallest = std::min(smallest, edge(t[k], t[(k + 1) % 3]));
    const std::string open = message(m, FCG_E_OPEN_MESH);
    EXPECT_NE(open.find("3 boundary edges"), std::string::npos) << open;
    EXPECT_NE(open.find("e.g. from " + edge_text(smallest.first, smallest.second) + ")"), std::string::npos) << open;

    // Two edges of the box get a third triangle each, the one of the larger
    // edge first.
    const auto e1 = edge(closed.triangles[0][0], closed.triangles[0][1]);
    const auto e2 = edge(closed.triangles[7][1], closed.triangles[7][2]);
    ASSERT_NE(e1, e2);
    const auto small = std::min(e1, e2), large = std::max(e1, e2);
    m = closed;
    for (const auto &e : {large, small}) {
        m.vertices.emplace_back(0.1 * m.vertices.size(), 0.3, 9.0);
        m.triangles.push_back({e.first, e.second, static_cast<uint32_t>(m.vertices.size() - 1)});
    }
    const std::string nm = message(m, FCG_E_NON_MANIFOLD);
    EXPECT_NE(nm.find("2 edges are shared by more than two triangles (the first from " +
                      edge_text(large.first, large.second) + ")"),
              std::string::npos)
        << nm;

    // A copy of a triangle gives its three edges their third use at once:
    // the first is its edge 0 (by use, not the smallest of the three).
    size_t pick = closed.triangles.size();
    for (size_t i = 0; i < closed.triangles.size() && pick == closed.triangles.size(); ++i) {
        const auto &c = closed.triangles[i];
        if (edge(c[1], c[2]) < edge(c[0], c[1]) || edge(c[2], c[0]) < edge(c[0], c[1])) pick = i;
    }
    ASSERT_LT(pick, closed.triangles.size());
    m = closed;
    m.triangles.push_back(closed.triangles[pick]);
    const auto &c = closed.triangles[pick];
    const std::string copy = message(m, FCG_E_NON_MANIFOLD);
    EXPECT_NE(copy.find("3 edges are shared by more than two triangles (the first from " + edge_text(c[0], c[1]) + ")"),
              std::string::npos)
        << copy;
}

}  // namespace

// Sizes with several bodies: triangles are judged degenerate against the
// largest vertex-connected piece's diagonal, and the kept body's size is
// its own. The part: a unit box with one corner cut off 0.001 from it, a
// triangle of area 8.7e-7. With a speck 1,000 away the whole mesh is ~1,000
// across, whose floor (1e-12 of its square, 1e-6) the corner's triangle is
// below: it was dropped, and the part refused as open. What is far smaller
// than the part is still judged against the part (below).
TEST(SurfaceRepair, ThePiecesAreJudgedAgainstTheLargestOnesSize) {
    std::vector<fcg::shapes::Point> corners;
    const double s = 1e-3;
    for (double x : {0.0, 1.0})
        for (double y : {0.0, 1.0})
            for (double z : {0.0, 1.0})
                if (x + y + z < 3) corners.push_back({x, y, z});
    corners.push_back({1 - s, 1, 1});
    corners.push_back({1, 1 - s, 1});
    corners.push_back({1, 1, 1 - s});
    const fcg::shapes::Mesh part = fcg::shapes::convex_hull(corners);
    const fcg::shapes::Mesh speck = fcg::shapes::box({0.01, 0.01, 0.01}, {1000, 0, 0});
    const TriangleMesh alone = to_mesh({part}), both = to_mesh({part, speck});
    auto diagonal = [](const TriangleMesh &m) {
        Eigen::Vector3d lo = m.vertices[0], hi = lo;
        for (const auto &v : m.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
        return (hi - lo).norm();
    };
    fcg::mesh::RepairReport alone_report, report;
    const auto a = fcg::mesh::repair_surface(alone, diagonal(alone), fcg::mesh::BodiesPolicy::kReject, alone_report);
    EXPECT_EQ(a.length_scale, diagonal(alone));  // one body: the size given
    EXPECT_EQ(alone_report.degenerate_triangles, 0u);
    const auto b = fcg::mesh::repair_surface(both, diagonal(both), fcg::mesh::BodiesPolicy::kKeepLargest, report);
    EXPECT_EQ(report.degenerate_triangles, 0u);
    EXPECT_EQ(report.bodies_dropped, 1u);
    EXPECT_EQ(b.length_scale, diagonal(alone));  // the part's own diagonal
    EXPECT_EQ(b.mesh.triangles.size(), a.mesh.triangles.size());
    EXPECT_EQ(b.volume, a.volume);

    // Zero-area triangles are still dropped beside the speck: two of them,
    // back to back on an edge of the part (through its midpoint), which
    // leave the surface closed once dropped.
    TriangleMesh flat = both;
    const fcg::mesh::Triangle t0 = flat.triangles[0];
    const uint32_t mid = static_cast<uint32_t>(flat.vertices.size());
    flat.vertices.push_back(0.5 * (flat.vertices[t0[0]] + flat.vertices[t0[1]]));
    flat.triangles.push_back({t0[0], mid, t0[1]});
    flat.triangles.push_back({t0[1], mid, t0[0]});
    fcg::mesh::RepairReport flat_report;
    const auto c = fcg::mesh::repair_surface(flat, diagonal(flat), fcg::mesh::BodiesPolicy::kKeepLargest, flat_report);
    EXPECT_EQ(c.mesh.triangles.size(), a.mesh.triangles.size());

    // A stray sliver beside the part (1e-11 thick, 0.02 long: its own size
    // would call it a triangle, and leave it open) and a speck of 1e-7 (whose
    // triangles would make it a second body, refused under kReject) are
    // dropped as degenerate against the part's size, as they always were.
    TriangleMesh stray = alone;
    const uint32_t s0 = static_cast<uint32_t>(stray.vertices.size());
    stray.vertices.emplace_back(3.0, 0.0, 0.0);
    stray.vertices.emplace_back(3.01, 0.0, 0.0);
    stray.vertices.emplace_back(3.02, 1e-11, 0.0);
    stray.triangles.push_back({s0, s0 + 1, s0 + 2});
    fcg::mesh::RepairReport stray_report;
    const auto d = fcg::mesh::repair_surface(stray, diagonal(stray), fcg::mesh::BodiesPolicy::kReject, stray_report);
    EXPECT_EQ(stray_report.degenerate_triangles, 1u);
    EXPECT_EQ(d.mesh.triangles.size(), a.mesh.triangles.size());
    const TriangleMesh tiny = to_mesh({part, fcg::shapes::transformed(fcg::shapes::cube(1.0), 1e-7, {3, 0, 0})});
    fcg::mesh::RepairReport tiny_report;
    const auto e = fcg::mesh::repair_surface(tiny, diagonal(tiny), fcg::mesh::BodiesPolicy::kReject, tiny_report);
    EXPECT_EQ(tiny_report.degenerate_triangles, 12u);
    EXPECT_EQ(tiny_report.bodies_found, 1u);
    EXPECT_EQ(e.length_scale, diagonal(alone));  // pieces were dropped: the part's own size
    EXPECT_EQ(flat_report.degenerate_triangles, 2u);
}
