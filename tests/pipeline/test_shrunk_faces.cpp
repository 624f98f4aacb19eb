// Shrinking faces by the edge margin on several threads gives the list one
// thread gives, bit for bit (the planner shrinks a scan's faces on its
// threads before the first set).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

#include "common/error.h"
#include "geometry/prism.h"

#include "helpers.h"
#include "pipeline/face_axis.h"
#include "pipeline/internal.h"

namespace {

using fcg::pipeline::detail::ShrunkFace;

bool same_bits(const Eigen::Vector3d &a, const Eigen::Vector3d &b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

void expect_same(const fcg::pipeline::detail::ShrunkFaces &a, const fcg::pipeline::detail::ShrunkFaces &b) {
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

// A triangle is shrunk in closed form (scaled about its incentre), and a
// piece tilted off the plane normal to its face's outward normal by the
// clips. Either way the result is what clipping by the three half-planes
// {x : in_i . (x - p_i) >= margin} (in_i normal to `outward` and to edge i,
// pointing in) leaves, computed here on its own: random triangles (slivers
// and obtuse ones among them) in random planes, some tilted by up to 1e-3
// rad, at margins from 0 to past their inradius.
TEST(ShrinkFaces, ATriangleIsClippedByItsThreeEdgesMovedInByTheMargin) {
    auto clip_by_edges = [](const std::vector<Eigen::Vector3d> &tri, const Eigen::Vector3d &outward, double margin) {
        std::vector<Eigen::Vector3d> poly = tri;
        for (int i = 0; i < 3; ++i) {
            const Eigen::Vector3d in = outward.cross(tri[(i + 1) % 3] - tri[i]).normalized();
            const double b = in.dot(tri[i]) + margin;
            std::vector<Eigen::Vector3d> next;
            for (size_t k = 0; k < poly.size(); ++k) {
                const Eigen::Vector3d &p = poly[k], &q = poly[(k + 1) % poly.size()];
                const double sp = in.dot(p) - b, sq = in.dot(q) - b;
                if (sp >= 0) next.push_back(p);
                if ((sp >= 0) != (sq >= 0)) next.push_back(p + sp / (sp - sq) * (q - p));
            }
            poly = next;
        }
        return poly;
    };
    uint64_t state = 12345;
    auto uniform = [&state]() {  // [0, 1), a fixed LCG so that the draws are the same everywhere
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(state >> 11) / 9007199254740992.0;
    };
    const fcg::geometry::Tolerance tol(1.0);
    int kept = 0, vanished = 0, tilted = 0, closed_applied = 0;
    for (int t = 0; t < 2000; ++t) {
        const Eigen::Vector3d n =
            Eigen::Vector3d(uniform() - 0.5, uniform() - 0.5, uniform() - 0.5).normalized();
        const Eigen::Vector3d u = n.unitOrthogonal(), w = n.cross(u);
        // Corners in the plane; every fourth triangle a sliver (its third
        // corner near the first edge's line).
        const double x2 = uniform() * 2 - 0.5, y2 = t % 4 == 0 ? 0.02 * uniform() + 1e-4 : 0.2 + uniform();
        const double scale = 0.1 + uniform();
        const Eigen::Vector3d origin = Eigen::Vector3d(uniform(), uniform(), uniform()) - Eigen::Vector3d::Constant(0.5);
        std::vector<Eigen::Vector3d> tri{origin, origin + scale * u, origin + scale * (x2 * u + y2 * w)};
        Eigen::Vector3d outward = -n;  // the loop turns clockwise about -n: reverse it
        std::swap(tri[1], tri[2]);
        if (t % 3 == 0) {
            // A piece of a merged face: its plane off the face's by up to 1e-3 rad.
            outward = (outward + 1e-3 * uniform() * u).normalized();
            ++tilted;
        }
        const double inradius = [&] {
            const double a = (tri[2] - tri[1]).norm(), b = (tri[0] - tri[2]).norm(), c = (tri[1] - tri[0]).norm();
            return (tri[1] - tri[0]).cross(tri[2] - tri[0]).norm() / (a + b + c);
        }();
        // Margin 0 on untilted triangles too (the clips may leave a tilted
        // one a fourth point on an edge, from the sign of rounding noise).
        const double margin = t % 10 == 1 && t % 3 != 0 ? 0.0 : inradius * 1.2 * uniform();
        const auto got = fcg::pipeline::detail::shrink_polygon(tri, outward, margin, tol.eps());
        // The closed form is what shrink_polygon used, unless the piece is
        // tilted or a corner would merge with another.
        std::optional<std::vector<Eigen::Vector3d>> closed;
        double closed_area = 0;
        const bool applies = fcg::pipeline::detail::shrink_triangle(tri, outward, margin, tol.eps(), closed, closed_area);
        // (1 - cos of its tilt: the closed form needs at most 1e-12; near
        // that bound either way is right.)
        const double off = 1 - (tri[1] - tri[0]).cross(tri[2] - tri[0]).normalized().dot(outward);
        if (off > 2e-12) {
            EXPECT_FALSE(applies) << "triangle " << t << ": tilted, yet the closed form applied";
        } else if (off < 5e-13 && (inradius - margin) / inradius * (tri[1] - tri[0]).norm() > 1e-6) {
            EXPECT_TRUE(applies) << "triangle " << t;
            closed_applied += applies;
        }
        if (applies) {
            EXPECT_EQ(closed.has_value(), got.has_value()) << "triangle " << t;
            if (closed && got) {
                EXPECT_EQ(*closed, *got) << "triangle " << t;
            }
        }
        // (At margin 0 the triangle itself: clipping it by its own edges may
        // add a point on an edge from the sign of rounding noise.)
        const std::vector<Eigen::Vector3d> want = margin > 0 ? clip_by_edges(tri, outward, margin) : tri;
        double want_area = 0;
        if (want.size() >= 3) {
            Eigen::Vector3d sum = Eigen::Vector3d::Zero();
            for (size_t k = 0; k < want.size(); ++k) sum += want[k].cross(want[(k + 1) % want.size()]);
            want_area = 0.5 * sum.dot(outward);
        }
        if (want_area <= 1e-9) {
            // Nothing left, or a sliver below what shrink_polygon keeps (1e6 eps^2).
            if (want_area <= 1e-13) {
                EXPECT_FALSE(got) << "triangle " << t;
            }
            vanished += !got;
            continue;
        }
        ASSERT_TRUE(got) << "triangle " << t << ": margin " << margin << " of inradius " << inradius;
        ASSERT_EQ(got->size(), 3u) << "triangle " << t;
        ASSERT_EQ(want.size(), 3u) << "triangle " << t;
        // The same corners, up to where the loop starts.
        int shift = 0;
        for (int k = 1; k < 3; ++k)
            if ((want[k] - (*got)[0]).norm() < (want[shift] - (*got)[0]).norm()) shift = k;
        for (int k = 0; k < 3; ++k)
            EXPECT_LT(((*got)[k] - want[(k + shift) % 3]).norm(), 1e-12)
                << "triangle " << t << ", corner " << k << ", margin " << margin << " of inradius " << inradius;
        ++kept;
    }
    // Both outcomes, and tilted pieces, in numbers.
    EXPECT_GT(kept, 1000);
    EXPECT_GT(vanished, 100);
    EXPECT_GT(tilted, 600);
    EXPECT_GT(closed_applied, 900);
}

}  // namespace

namespace {

// The face id, area and centroid shrink_faces knows before it makes a face's
// pieces are the ones of the pieces made later, bit for bit. For a face that
// is one triangle they come from the closed-form survey, which must agree
// with the shrink that makes the pieces (and keep exactly the faces it keeps:
// a face the survey keeps and the shrink drops throws FCG_E_INTERNAL here;
// the converse shows in PiecesAreTheOnesValidatePolygonGives, which counts
// the faces kept). Faces of larger or several pieces are made up front, and
// their values come from the faces made. Pieces are asked for in a scattered
// order, and on 10,800 faces with one and three workers (whose parts must
// join at the right offsets): a scan's triangles, and a UV sphere's quads,
// made up front.
TEST(ShrinkFaces, WhatIsKnownBeforeThePiecesAreMadeIsWhatTheyGive) {
    const std::vector<fcg::shapes::Mesh> meshes{fcg::shapes::prism(fcg::shapes::star(5, 1.0, 0.4), 0, 0.5),
                                                fcg::shapes::geodesic_sphere(3, 0.3, 11), fcg::shapes::uv_sphere(12, 16),
                                                fcg::shapes::scanned_box(10, 0.01, 2), fcg::shapes::scanned_box(30, 0.01, 4),
                                                fcg::shapes::uv_sphere(90, 120)};
    size_t checked = 0, triangles = 0;
    for (const auto &mesh : meshes) {
        const fcg::polyhedron::Polyhedron obj = fcg::test::to_polyhedron(mesh);
        const fcg::geometry::Tolerance tol(obj.length_scale);
        for (double margin : {0.0, 0.005, 0.02, 0.2}) {
            for (unsigned threads : {1u, 3u}) {
                uint64_t excluded = 0;
                const auto shrunk = fcg::pipeline::detail::shrink_faces(obj, margin, tol, excluded, threads);
                const size_t n = shrunk.size();
                for (size_t k = 0; k < n; ++k) {
                    const size_t i = (k * 7919) % n;  // scattered (7919 is prime, n not a multiple of it)
                    ASSERT_NE(n % 7919, 0u);
                    const ShrunkFace &sf = shrunk[i];
                    ASSERT_EQ(sf.face, shrunk.face(i));
                    double area = 0;
                    for (double x : sf.areas) area += x;
                    ASSERT_EQ(area, shrunk.area(i)) << "face " << sf.face << ", margin " << margin;
                    ASSERT_TRUE(same_bits(sf.centroid, shrunk.centroid(i))) << "face " << sf.face << ", margin " << margin;
                    ++checked;
                    const auto &face = obj.faces[sf.face];
                    triangles += face.pieces.size() == 1 && face.pieces[0].size() == 3;
                }
            }
        }
    }
    EXPECT_GT(checked, 50000u);
    EXPECT_GT(2 * triangles, checked);  // most of them through the survey
}

}  // namespace
