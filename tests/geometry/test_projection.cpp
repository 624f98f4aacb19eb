// Projections along a direction, 2-D overlap / intersection, and sweeps
// (D' and D'' of the position stage).
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "geometry/hull.h"
#include "geometry/projection.h"
#include "test_util.h"

namespace fcg::geometry {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

const Tolerance kTol(1.0);  // eps = 1e-9
const Box kUnit{Vector3d::Zero(), Vector3d::Ones()};

ConvexPolygon2 rect(double x0, double y0, double x1, double y1) {
    return ConvexPolygon2::hull({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, kTol);
}

TEST(Projection, BasisIsOrthonormalAndDeterministic) {
    for (const Vector3d &d : {Vector3d(1, 1, 1), Vector3d(0, 0, 1), Vector3d(-3, 0.1, 2), Vector3d(1, 1, 0)}) {
        const PlaneBasis b = basisNormalTo(d);
        EXPECT_NEAR(b.u.norm(), 1.0, 1e-15);
        EXPECT_NEAR(b.v.norm(), 1.0, 1e-15);
        EXPECT_NEAR(b.u.dot(b.v), 0.0, 1e-15);
        EXPECT_NEAR(b.u.dot(b.n), 0.0, 1e-15);
        EXPECT_LE((b.u.cross(b.v) - b.n).norm(), 1e-15);
        EXPECT_LE((b.n - d.normalized()).norm(), 1e-15);
        const PlaneBasis c = basisNormalTo(2.5 * d);  // same direction, other length
        EXPECT_LE((b.u - c.u).norm(), 1e-15);
    }
}

// The unit cube seen along a body diagonal: a regular hexagon of side
// sqrt(2/3) (the projected edge length), area sqrt(3).
TEST(Projection, CubeAlongBodyDiagonalIsRegularHexagon) {
    const ConvexPolytope c = ConvexPolytope::fromBox(kUnit, kTol);
    const Projection p = project(c, Vector3d(1, 1, 1));
    const auto &v = p.polygon.vertices();
    ASSERT_EQ(v.size(), 6u);
    EXPECT_NEAR(p.polygon.area(), std::sqrt(3.0), 1e-14);
    const Vector2d centre = p.basis.project(Vector3d::Constant(0.5));
    EXPECT_LE((p.polygon.centroid() - centre).norm(), 1e-14);
    for (size_t i = 0; i < 6; ++i) {
        EXPECT_NEAR((v[i] - centre).norm(), std::sqrt(2.0 / 3.0), 1e-14);
        EXPECT_NEAR((v[(i + 1) % 6] - v[i]).norm(), std::sqrt(2.0 / 3.0), 1e-14);
    }
    // Along an axis: the unit square.
    EXPECT_NEAR(project(c, Vector3d(0, 0, -1)).polygon.area(), 1.0, 1e-15);
    EXPECT_EQ(project(c, Vector3d(0, 0, -1)).polygon.vertices().size(), 4u);
}

TEST(Projection, DegenerateProjections) {
    const ConvexPolytope face = ConvexPolytope::fromBox(kUnit, kTol).clipped(Plane{Vector3d::UnitX(), 0.0});
    const Projection edgeOn = project(face, Vector3d::UnitY());
    EXPECT_EQ(edgeOn.polygon.dimension(), 1);
    EXPECT_NEAR((edgeOn.polygon.vertices()[0] - edgeOn.polygon.vertices()[1]).norm(), 1.0, 1e-15);
    const ConvexPolytope seg = face.clipped(Plane{Vector3d::UnitY(), 0.0});
    EXPECT_EQ(project(seg, Vector3d::UnitZ()).polygon.dimension(), 0);
    EXPECT_TRUE(project(ConvexPolytope(kTol), Vector3d::UnitZ()).polygon.empty());
}

TEST(Polygon2, HullIsCanonical) {
    // Same set in any order, with interior, duplicate and collinear points:
    // the same vertices, counter-clockwise from the lexicographic minimum.
    std::vector<Vector2d> pts = {{1, 0}, {0, 0}, {1, 1}, {0.5, 0.5}, {0, 1}, {0.5, 0}, {1, 1}, {0, 0.5 + 1e-12}};
    const ConvexPolygon2 a = ConvexPolygon2::hull(pts, kTol);
    std::reverse(pts.begin(), pts.end());
    const ConvexPolygon2 b = ConvexPolygon2::hull(pts, kTol);
    ASSERT_EQ(a.vertices().size(), 4u);
    EXPECT_EQ(a.vertices(), b.vertices());
    EXPECT_EQ(a.vertices()[0], Vector2d(0, 0));
    EXPECT_EQ(a.vertices()[1], Vector2d(1, 0));
    EXPECT_NEAR(a.area(), 1.0, 1e-15);
    // A needle keeps its ends (not its middle point, which lies within eps
    // of the segment between them, while each end lies on the line through
    // the other two).
    const ConvexPolygon2 needle = ConvexPolygon2::hull({{0, 0}, {1, 1}, {2, 2 + 1e-12}}, kTol);
    ASSERT_EQ(needle.dimension(), 1);
    std::vector<Vector2d> ends = needle.vertices();
    std::sort(ends.begin(), ends.end(), [](const Vector2d &a, const Vector2d &b) { return a.x() < b.x(); });
    EXPECT_EQ(ends.front(), Vector2d(0, 0));
    EXPECT_EQ(ends.back(), Vector2d(2, 2 + 1e-12));
    EXPECT_EQ(ConvexPolygon2::hull({{3, 3}, {3, 3 + 1e-12}}, kTol).dimension(), 0);
    EXPECT_EQ(ConvexPolygon2::hull({}, kTol).dimension(), -1);
}

// How far p lies outside the convex polygon (0 inside).
double outside(const ConvexPolygon2 &poly, const Vector2d &p) {
    double worst = 0;
    for (const HalfPlane &h : poly.halfplanes()) worst = std::max(worst, h.normal.dot(p) - h.offset);
    return worst;
}

// Points on two nearly vertical edges, their x apart by less than eps: the
// lexicographic sort visits each edge's points out of order along it, and a
// chain test with eps used to drop a corner. This is the projection of a T
// prism's pair region along n_I in its axis-aligned pose (eps 4.36e-9),
// whose hull lost the corner (1.9189, -4.8886).
TEST(Polygon2, HullKeepsTheCornersOfEdgesTheSortCrossesOutOfOrder) {
    const std::vector<Vector2d> pts = {{1.9189074602301721, -0.50000000000000178}, {1.081092539691878, -0.50000000000000089},
                                       {1.9189074593468716, 3.8886166908212596},  {1.0810925388085779, 3.8886166908212614},
                                       {1.9189074602301723, -4.8886166908212614}, {1.0810925396918782, -4.8886166908212614},
                                       {1.9189074593468716, -0.5},                {1.0810925388085777, -0.49999999999999911}};
    const Tolerance tol(4.36);
    const ConvexPolygon2 h = ConvexPolygon2::hull(pts, tol);
    EXPECT_EQ(h.vertices().size(), 4u);
    EXPECT_NEAR(h.area(), (1.9189074602301721 - 1.081092539691878) * 2 * 4.3886166908212614, 1e-7);
    for (const Vector2d &p : pts) EXPECT_LE(outside(h, p), 2 * tol.eps()) << p.transpose();
    // Random boxes, long and thin, each edge's points jittered across it by
    // less than eps, in random order: every point stays within 2 eps.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 2000; ++trial) {
        const double w = std::pow(10.0, 3 * u(rng)), len = 10 * (1 + u(rng) * 0.9);
        const double c = std::cos(trial * 0.37), sn = std::sin(trial * 0.37);
        std::vector<Vector2d> q;
        for (int k = 0; k < 12; ++k) {
            const double x = (k % 2 ? w : 0.0) + 0.9 * kTol.eps() * u(rng);
            const double y = (k % 3 == 0 ? -len : (k % 3 == 1 ? len : len * u(rng)));
            q.emplace_back(c * x - sn * y, sn * x + c * y);
        }
        std::shuffle(q.begin(), q.end(), rng);
        const ConvexPolygon2 hq = ConvexPolygon2::hull(q, kTol);
        for (const Vector2d &p : q) ASSERT_LE(outside(hq, p), 2 * kTol.eps()) << "trial " << trial;
        EXPECT_NEAR(hq.area(), w * 2 * len, 4 * len * kTol.eps() + 1e-12) << "trial " << trial;
    }
}

TEST(Polygon2, SeparationAndOverlap) {
    const ConvexPolygon2 a = rect(0, 0, 1, 1);
    // Overlapping by 0.25 along x: penetration depth 0.25.
    EXPECT_NEAR(separation(a, rect(0.75, 0, 1.75, 1)), -0.25, 1e-15);
    EXPECT_EQ(overlap(a, rect(0.75, 0, 1.75, 1), kTol), Overlap::Overlapping);
    // Touching along an edge / at a corner, and within eps of it.
    EXPECT_EQ(overlap(a, rect(1, 0, 2, 1), kTol), Overlap::Touching);
    EXPECT_EQ(overlap(a, rect(1, 1, 2, 2), kTol), Overlap::Touching);
    EXPECT_EQ(overlap(a, rect(1 + 0.5e-9, 0, 2, 1), kTol), Overlap::Touching);
    EXPECT_EQ(overlap(a, rect(1 - 0.5e-9, 0, 2, 1), kTol), Overlap::Touching);
    // Gaps: along an axis, and diagonally (vertex to vertex: sqrt 2 x gap).
    EXPECT_NEAR(separation(a, rect(1.3, 0.2, 2, 0.8)), 0.3, 1e-15);
    EXPECT_NEAR(separation(a, rect(1.3, 1.3, 2, 2)), 0.3 * std::sqrt(2.0), 1e-15);
    EXPECT_EQ(overlap(a, rect(1 + 2e-9, 0, 2, 1), kTol), Overlap::Disjoint);
    // Degenerate sets: a point inside / outside, crossing segments.
    const ConvexPolygon2 pin = ConvexPolygon2::hull({{0.5, 0.5}}, kTol);
    const ConvexPolygon2 pout = ConvexPolygon2::hull({{1.5, 0.5}}, kTol);
    EXPECT_NEAR(separation(a, pin), -0.5, 1e-15);
    EXPECT_NEAR(separation(a, pout), 0.5, 1e-15);
    const ConvexPolygon2 s1 = ConvexPolygon2::hull({{0, 0}, {2, 2}}, kTol);
    const ConvexPolygon2 s2 = ConvexPolygon2::hull({{0, 2}, {2, 0}}, kTol);
    const ConvexPolygon2 s3 = ConvexPolygon2::hull({{0, 1}, {2, 3}}, kTol);  // parallel to s1
    EXPECT_LT(separation(s1, s2), 0.0);
    EXPECT_NEAR(separation(s1, s3), std::sqrt(0.5), 1e-15);
    EXPECT_EQ(overlap(a, ConvexPolygon2(), kTol), Overlap::Disjoint);
}

TEST(Polygon2, Intersection) {
    const ConvexPolygon2 a = rect(0, 0, 2, 2);
    const ConvexPolygon2 i = intersection(a, rect(1, 1, 3, 3), kTol);
    EXPECT_NEAR(i.area(), 1.0, 1e-15);
    EXPECT_LE((i.centroid() - Vector2d(1.5, 1.5)).norm(), 1e-15);
    // A triangle against the square.
    const ConvexPolygon2 t = ConvexPolygon2::hull({{-1, 0}, {3, 0}, {1, 4}}, kTol);
    EXPECT_NEAR(intersection(t, a, kTol).area(), intersection(a, t, kTol).area(), 1e-14);
    // Touching: the shared edge; disjoint: empty.
    const ConvexPolygon2 e = intersection(a, rect(2, 0, 3, 1), kTol);
    EXPECT_EQ(e.dimension(), 1);
    EXPECT_NEAR((e.vertices()[0] - e.vertices()[1]).norm(), 1.0, 1e-15);
    EXPECT_TRUE(intersection(a, rect(3, 0, 4, 1), kTol).empty());
    EXPECT_EQ(intersection(a, rect(2, 2, 3, 3), kTol).dimension(), 0);
}

TEST(Sweep, CubeAlongDiagonal) {
    const ConvexPolytope c = ConvexPolytope::fromBox(kUnit, kTol);
    const Vector3d d(1, 1, 1);
    const auto h = sweepHalfspaces(c, d);
    ASSERT_EQ(h.size(), 6u);
    for (const Plane &p : h) {
        EXPECT_NEAR(p.normal.norm(), 1.0, 1e-15);
        EXPECT_NEAR(p.normal.dot(d), 0.0, 1e-15);
    }
    const ConvexPolytope s = sweep(c, d, Box::cube(Vector3d::Zero(), 5.0));
    for (double t : {-4.0, -1.0, 0.0, 2.0, 4.0}) {
        EXPECT_TRUE(s.contains(Vector3d(1, 0, 0) + t * d));  // a silhouette vertex's line
        EXPECT_TRUE(s.contains(Vector3d::Constant(0.5) + t * d));
        EXPECT_FALSE(s.contains(Vector3d(1.1, -0.1, 0) + t * d));
    }
    // The sweep's cross-section normal to d is the projection: a slab of it
    // between two planes normal to d has volume sqrt(3) x thickness.
    const Vector3d n = d.normalized();
    const ConvexPolytope slab = s.clipped({Plane{n, 0.5}, Plane{-n, 0.5}});
    EXPECT_NEAR(slab.volume(), std::sqrt(3.0), 1e-13);
}

// D' ∩ D'' is non-empty exactly when the projections overlap: check the
// sweep construction against the 2-D test on random tetrahedron pairs.
TEST(Sweep, SweepIntersectionMatchesProjectionOverlap) {
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    const Box box = Box::cube(Vector3d::Zero(), 8.0);
    int disjoint = 0, overlapping = 0;
    for (int trial = 0; trial < 200; ++trial) {
        auto tet = [&](const Vector3d &c) {
            std::vector<Vector3d> p;
            for (int k = 0; k < 4; ++k) p.push_back(c + 0.6 * Vector3d(U(rng), U(rng), U(rng)));
            return convexHull(p, kTol);
        };
        const ConvexPolytope a = tet(Vector3d(U(rng), U(rng), U(rng)));
        const ConvexPolytope b = tet(Vector3d(U(rng), U(rng), U(rng)));
        const Vector3d dir(U(rng), U(rng), U(rng));
        if (a.dimension() < 3 || b.dimension() < 3 || dir.norm() < 0.1) continue;
        const Overlap o = overlapAlong(a, b, dir);
        const ConvexPolytope both = intersect(sweep(a, dir, box), sweep(b, dir, box));
        if (o == Overlap::Disjoint) {
            ++disjoint;
            EXPECT_TRUE(both.empty()) << trial;
        } else if (o == Overlap::Overlapping) {
            ++overlapping;
            EXPECT_EQ(both.dimension(), 3) << trial;
            // The common part projects onto the 2-D intersection.
            const ConvexPolygon2 i = intersection(project(a, dir).polygon, project(b, dir).polygon, kTol);
            EXPECT_NEAR(project(both, dir).polygon.area(), i.area(), 1e-9) << trial;
        }
    }
    EXPECT_GT(disjoint, 20);
    EXPECT_GT(overlapping, 20);
}

}  // namespace
}  // namespace fcg::geometry
