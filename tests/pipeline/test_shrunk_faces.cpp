// Shrinking faces by the edge margin on several threads gives the list one
// thread gives, bit for bit (the planner shrinks a scan's faces on its
// threads before the first set).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "common/error.h"
#include "geometry/prism.h"

#include "helpers.h"
#include "pipeline/face_axis.h"
#include "pipeline/internal.h"

namespace {

using fcg::pipeline::detail::ShrunkFace;

bool same_bits(const Eigen::Vector3d &a, const Eigen::Vector3d &b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

void expect_same(const std::vector<ShrunkFace> &a, const std::vector<ShrunkFace> &b) {
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].face, b[i].face) << i;
        ASSERT_EQ(a[i].areas, b[i].areas) << i;
        ASSERT_TRUE(same_bits(a[i].centroid, b[i].centroid)) << i;
        ASSERT_TRUE(same_bits(fcg::pipeline::detail::face_axis(a[i]), fcg::pipeline::detail::face_axis(b[i]))) << i;
        ASSERT_EQ(a[i].pieces.size(), b[i].pieces.size()) << i;
        for (size_t p = 0; p < a[i].pieces.size(); ++p) {
            ASSERT_EQ(a[i].pieces[p].points.size(), b[i].pieces[p].points.size());
            for (size_t q = 0; q < a[i].pieces[p].points.size(); ++q)
                ASSERT_TRUE(same_bits(a[i].pieces[p].points[q], b[i].pieces[p].points[q])) << i;
        }
    }
}

TEST(ShrinkFaces, AnyThreadCountGivesTheSameList) {
    // 10,800 faces (five workers' worth), some of them excluded by the
    // larger margins: the polar caps' thin triangles, then all.
    const fcg::polyhedron::Polyhedron obj = fcg::test::to_polyhedron(fcg::shapes::uv_sphere(90, 120));
    ASSERT_GT(obj.faces.size(), 10000u);
    const fcg::geometry::Tolerance tol(obj.length_scale);
    for (double margin : {0.0, 0.004, 0.012}) {
        uint64_t ex1 = 0;
        const auto one = fcg::pipeline::detail::shrink_faces(obj, margin, tol, ex1, 1);
        if (margin > 0.01) {
            EXPECT_GT(ex1, 0u);
        }
        for (unsigned threads : {2u, 3u, 8u}) {
            uint64_t ex = 0;
            const auto many = fcg::pipeline::detail::shrink_faces(obj, margin, tol, ex, threads);
            EXPECT_EQ(ex, ex1) << threads << " threads, margin " << margin;
            expect_same(one, many);
        }
    }
}

// shrink_faces validates its pieces without merging their points again
// (validateMergedPolygon): shrink_polygon leaves them merged. The list is the
// one made piece by piece with validatePolygon, which merges, and with the
// areas of the validated loops: on a star prism (caps of several pieces), a
// jittered geodesic sphere and a UV sphere, at margins that clip and exclude.
TEST(ShrinkFaces, PiecesAreTheOnesValidatePolygonGives) {
    using fcg::geometry::Polygon3;
    auto loop_area = [](const std::vector<Eigen::Vector3d> &loop, const Eigen::Vector3d &outward) {
        Eigen::Vector3d s = Eigen::Vector3d::Zero();
        for (size_t i = 0; i < loop.size(); ++i) s += loop[i].cross(loop[(i + 1) % loop.size()]);
        return 0.5 * s.dot(outward);
    };
    const std::vector<fcg::shapes::Mesh> meshes{fcg::shapes::prism(fcg::shapes::star(5, 1.0, 0.4), 0, 0.5),
                                                fcg::shapes::geodesic_sphere(2, 0.3, 7), fcg::shapes::uv_sphere(12, 16)};
    size_t pieces_seen = 0, multi_piece_faces = 0, excluded_seen = 0;
    for (const auto &mesh : meshes) {
        const fcg::polyhedron::Polyhedron obj = fcg::test::to_polyhedron(mesh);
        const fcg::geometry::Tolerance tol(obj.length_scale);
        for (double margin : {0.0, 0.01, 0.05, 0.2}) {
            std::vector<ShrunkFace> want;
            uint64_t want_excluded = 0;
            for (uint32_t f = 0; f < obj.faces.size(); ++f) {
                const auto &face = obj.faces[f];
                std::vector<std::pair<double, Polygon3>> kept;
                for (const auto &piece : face.pieces) {
                    auto s = fcg::pipeline::detail::shrink_polygon(piece, -face.normal, margin, tol.eps());
                    if (!s) continue;
                    try {
                        Polygon3 v = fcg::geometry::validatePolygon(Polygon3{*s, -face.normal}, tol);
                        EXPECT_EQ(v.points, *s) << "validatePolygon merged points shrink_polygon left";
                        kept.emplace_back(loop_area(v.points, -face.normal), std::move(v));
                    } catch (const fcg::Error &) {
                    }
                }
                if (kept.empty()) {
                    ++want_excluded;
                    continue;
                }
                std::stable_sort(kept.begin(), kept.end(), [](const auto &a, const auto &b) { return a.first > b.first; });
                ShrunkFace sf;
                sf.face = f;
                for (auto &k : kept) sf.areas.push_back(k.first), sf.pieces.push_back(std::move(k.second));
                multi_piece_faces += sf.pieces.size() > 1;
                pieces_seen += sf.pieces.size();
                want.push_back(std::move(sf));
            }
            uint64_t excluded = 0;
            const auto got = fcg::pipeline::detail::shrink_faces(obj, margin, tol, excluded, 1);
            EXPECT_EQ(excluded, want_excluded) << margin;
            excluded_seen += excluded;
            ASSERT_EQ(got.size(), want.size()) << margin;
            for (size_t i = 0; i < got.size(); ++i) {
                ASSERT_EQ(got[i].face, want[i].face);
                ASSERT_EQ(got[i].areas, want[i].areas) << "face " << got[i].face << ", margin " << margin;
                ASSERT_EQ(got[i].pieces.size(), want[i].pieces.size());
                for (size_t p = 0; p < got[i].pieces.size(); ++p) {
                    EXPECT_EQ(got[i].pieces[p].points, want[i].pieces[p].points);
                    EXPECT_TRUE(same_bits(got[i].pieces[p].normal, want[i].pieces[p].normal));
                }
            }
        }
    }
    // The corpus exercises what it is meant to: several pieces, exclusions.
    EXPECT_GT(multi_piece_faces, 0u);
    EXPECT_GT(excluded_seen, 0u);
    EXPECT_GT(pieces_seen, 100u);

    // Loops with points closer than eps (1e-9 here), which only the merge
    // removes, in several planes, at margins that keep them (their short
    // edges are too short to clip): a unit square with a corner cut off by
    // 2e-10; one whose first corner is cut, so that the close pair wraps
    // around the loop's start; and one with a chain of points 0.6e-9 apart
    // along an edge, where each point must be compared with the last one
    // kept, not with the one before it. The chain lies in the xy plane, where
    // its points are exactly on their edge's line: rounded into a tilted
    // plane, its 1.2e-9 edge would point anywhere within 1e-7 rad.
    const fcg::geometry::Tolerance unit(1.0);
    using XY = std::vector<std::pair<double, double>>;
    const std::vector<std::pair<XY, size_t>> loops{  // loop, points left after the merge
        {{{0, 0}, {1, 0}, {1, 1 - 2e-10}, {1 - 2e-10, 1}, {0, 1}}, 4},
        {{{2e-10, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 2e-10}}, 4},
        {{{0, 0}, {0.5, 0}, {0.5 + 6e-10, 0}, {0.5 + 12e-10, 0}, {0.5 + 18e-10, 0}, {1, 0}, {1, 1}, {0, 1}}, 6}};
    for (int k = 0; k < 8; ++k) {
        const Eigen::Vector3d n = k == 0 ? Eigen::Vector3d::UnitZ()
                                         : Eigen::Vector3d(std::sin(0.7 * k), std::cos(1.3 * k), 0.5 + k).normalized();
        const Eigen::Vector3d u = k == 0 ? Eigen::Vector3d::UnitX() : n.unitOrthogonal(), w = n.cross(u);
        for (const auto &[xy, left] : loops) {
            if (k > 0 && left == 6) continue;  // the chain: the xy plane only
            std::vector<Eigen::Vector3d> loop;
            for (auto [x, y] : xy) loop.push_back(x * u + y * w + 0.1 * k * n);
            for (double margin : {0.0, 1e-12}) {
                if (margin > 0 && left == 6) continue;  // the chain's edge is clipped away
                auto s = fcg::pipeline::detail::shrink_polygon(loop, n, margin, unit.eps());
                ASSERT_TRUE(s);
                EXPECT_EQ(s->size(), left) << "k " << k << ", margin " << margin;  // merged as validatePolygon merges
                const Polygon3 v = fcg::geometry::validatePolygon(Polygon3{*s, n}, unit);
                EXPECT_EQ(v.points, *s) << "validatePolygon merged points shrink_polygon left, k " << k;
            }
        }
    }
}

}  // namespace
