// ConvexPolytope: clipping, volume, centroid, lower-dimensional results,
// containment, line intersection, closest point on a segment, determinism.
#include <cstring>
#include <thread>

#include <gtest/gtest.h>

#include "geometry/polytope.h"
#include "test_util.h"

namespace fcg::geometry {
namespace {

using Eigen::Vector3d;
using test::expectNear;

const Tolerance kTol(1.0);  // eps = 1e-9
const Box kUnit{Vector3d::Zero(), Vector3d::Ones()};

ConvexPolytope unitCube() { return ConvexPolytope::fromBox(kUnit, kTol); }

TEST(Polytope, BoxVolumeCentroidArea) {
    const ConvexPolytope c = unitCube();
    EXPECT_EQ(c.dimension(), 3);
    EXPECT_EQ(c.vertices().size(), 8u);
    EXPECT_EQ(c.faces().size(), 6u);
    EXPECT_NEAR(c.volume(), 1.0, 1e-15);
    EXPECT_NEAR(c.area(), 6.0, 1e-14);
    expectNear(c.centroid(), Vector3d::Constant(0.5), 1e-15);
    EXPECT_TRUE(test::closedSurface(c));
}

// Unit cube cut by planes through its centre: volume 1/2 each time.
TEST(Polytope, CubeClippedThroughCentre) {
    const ConvexPolytope a = unitCube().clipped(Plane{Vector3d::UnitX(), 0.5});
    EXPECT_NEAR(a.volume(), 0.5, 1e-15);
    expectNear(a.centroid(), Vector3d(0.25, 0.5, 0.5), 1e-15);

    // x + y <= 1: a triangular prism, centroid (1/3, 1/3, 1/2).
    const ConvexPolytope b = unitCube().clipped(Plane{Vector3d(1, 1, 0), 1.0});
    EXPECT_NEAR(b.volume(), 0.5, 1e-15);
    expectNear(b.centroid(), Vector3d(1.0 / 3, 1.0 / 3, 0.5), 1e-15);
    EXPECT_EQ(b.faces().size(), 5u);

    // x + y + z <= 3/2: hexagonal cut; by the Irwin-Hall density the first
    // moment is 35/192 per axis, so the centroid is (35/96, 35/96, 35/96).
    const ConvexPolytope c = unitCube().clipped(Plane{Vector3d(1, 1, 1), 1.5});
    EXPECT_NEAR(c.volume(), 0.5, 1e-15);
    expectNear(c.centroid(), Vector3d::Constant(35.0 / 96), 1e-15);
    EXPECT_EQ(c.faces().size(), 7u);
    EXPECT_EQ(c.vertices().size(), 10u);
    EXPECT_TRUE(test::closedSurface(c));
    // The cap's plane is the caller's plane, normalised, bit for bit.
    const Plane u = Plane{Vector3d(1, 1, 1), 1.5}.normalized();
    bool found = false;
    for (const auto &h : c.halfspaces()) found |= (h.normal == u.normal && h.offset == u.offset);
    EXPECT_TRUE(found);
}

TEST(Polytope, Tetrahedron) {
    // Corner tetrahedron of the unit cube: volume 1/6, centroid 1/4.
    const ConvexPolytope t = unitCube().clipped(Plane{Vector3d(1, 1, 1), 1.0});
    EXPECT_EQ(t.dimension(), 3);
    EXPECT_EQ(t.vertices().size(), 4u);
    EXPECT_EQ(t.faces().size(), 4u);
    EXPECT_NEAR(t.volume(), 1.0 / 6, 1e-15);
    expectNear(t.centroid(), Vector3d::Constant(0.25), 1e-15);

    // A general tetrahedron from four planes, against |det|/6 and the
    // vertex mean.
    const Vector3d p[4] = {{0.1, 0.2, 0.3}, {1.3, 0.1, -0.2}, {0.4, 1.5, 0.2}, {0.2, 0.3, 1.7}};
    std::vector<Plane> planes;
    for (int i = 0; i < 4; ++i) {
        const Vector3d &a = p[(i + 1) % 4], &b = p[(i + 2) % 4], &c = p[(i + 3) % 4];
        Vector3d n = (b - a).cross(c - a);
        if (n.dot(p[i] - a) > 0) n = -n;
        planes.push_back(Plane{n, n.dot(a)});
    }
    const ConvexPolytope g = ConvexPolytope::fromHalfspaces(planes, Box::cube(Vector3d::Zero(), 3.0), kTol);
    Eigen::Matrix3d m;
    m << p[1] - p[0], p[2] - p[0], p[3] - p[0];
    EXPECT_NEAR(g.volume(), std::abs(m.determinant()) / 6, 1e-14);
    expectNear(g.centroid(), (p[0] + p[1] + p[2] + p[3]) / 4, 1e-14);
    EXPECT_EQ(g.faces().size(), 4u);  // the box faces are gone
}

TEST(Polytope, RedundantAndEmptyingPlanes) {
    const ConvexPolytope c = unitCube();
    const ConvexPolytope r = c.clipped(Plane{Vector3d(1, 1, 1), 10.0});
    EXPECT_EQ(r.faces().size(), 6u);
    EXPECT_EQ(r.volume(), c.volume());
    const ConvexPolytope e = c.clipped(Plane{Vector3d::UnitX(), -0.25});
    EXPECT_TRUE(e.empty());
    EXPECT_EQ(e.dimension(), -1);
    EXPECT_EQ(e.volume(), 0.0);
    EXPECT_FALSE(e.contains(Vector3d::Zero()));
    EXPECT_TRUE(e.clipped(Plane{Vector3d::UnitY(), 1.0}).empty());
}

// A plane that leaves nothing more than eps inside gives the face, edge or
// vertex lying on it.
TEST(Polytope, LowerDimensionalResults) {
    const ConvexPolytope c = unitCube();
    const ConvexPolytope face = c.clipped(Plane{Vector3d::UnitX(), 0.0});
    EXPECT_EQ(face.dimension(), 2);
    EXPECT_EQ(face.volume(), 0.0);
    EXPECT_NEAR(face.area(), 1.0, 1e-15);
    expectNear(face.centroid(), Vector3d(0, 0.5, 0.5), 1e-15);
    // Within eps (1e-9) still the face; beyond eps outside: empty.
    EXPECT_EQ(c.clipped(Plane{Vector3d::UnitX(), 0.5e-9}).dimension(), 2);
    EXPECT_EQ(c.clipped(Plane{Vector3d::UnitX(), -0.5e-9}).dimension(), 2);
    EXPECT_TRUE(c.clipped(Plane{Vector3d::UnitX(), -2e-9}).empty());
    // More than eps inside: a thin solid.
    const ConvexPolytope thin = c.clipped(Plane{Vector3d::UnitX(), 2e-9});
    EXPECT_EQ(thin.dimension(), 3);
    EXPECT_NEAR(thin.volume(), 2e-9, 1e-20);

    const ConvexPolytope edge = c.clipped({Plane{Vector3d::UnitX(), 0.0}, Plane{Vector3d::UnitY(), 0.0}});
    EXPECT_EQ(edge.dimension(), 1);
    ASSERT_EQ(edge.vertices().size(), 2u);
    expectNear(edge.centroid(), Vector3d(0, 0, 0.5), 1e-15);
    EXPECT_NEAR((edge.vertices()[0] - edge.vertices()[1]).norm(), 1.0, 1e-15);

    const ConvexPolytope corner = edge.clipped(Plane{Vector3d::UnitZ(), 0.0});
    EXPECT_EQ(corner.dimension(), 0);
    expectNear(corner.centroid(), Vector3d::Zero(), 0.0);

    // A diagonal plane touching one vertex only.
    const ConvexPolytope v = c.clipped(Plane{Vector3d(1, 1, 1), 0.0});
    EXPECT_EQ(v.dimension(), 0);
    expectNear(v.vertices()[0], Vector3d::Zero(), 0.0);

    // Lower-dimensional sets clip further: the face cut by a diagonal.
    const ConvexPolytope tri = face.clipped(Plane{Vector3d(0, 1, 1), 1.0});
    EXPECT_EQ(tri.dimension(), 2);
    EXPECT_NEAR(tri.area(), 0.5, 1e-15);
    expectNear(tri.centroid(), Vector3d(0, 1.0 / 3, 1.0 / 3), 1e-15);
    // ... and intersect with solids.
    EXPECT_EQ(intersect(face, c).dimension(), 2);
    EXPECT_TRUE(intersect(face, ConvexPolytope::fromBox(Box{Vector3d(0.5, 0, 0), Vector3d(1, 1, 1)}, kTol)).empty());
}

TEST(Polytope, TouchingCubesShareAFace) {
    const ConvexPolytope a = unitCube();
    auto shifted = [](double dx) {
        return ConvexPolytope::fromBox(Box{Vector3d(1 + dx, 0, 0), Vector3d(2 + dx, 1, 1)}, kTol);
    };
    const ConvexPolytope f = intersect(a, shifted(0.0));
    EXPECT_EQ(f.dimension(), 2);
    EXPECT_EQ(f.volume(), 0.0);
    EXPECT_NEAR(f.area(), 1.0, 1e-15);
    EXPECT_EQ(intersect(a, shifted(-0.5e-9)).dimension(), 2);  // overlap below eps: still the face
    EXPECT_TRUE(intersect(a, shifted(2e-9)).empty());           // gap beyond eps
    const ConvexPolytope s = intersect(a, shifted(-1e-6));      // real overlap
    EXPECT_EQ(s.dimension(), 3);
    EXPECT_NEAR(s.volume(), 1e-6, 1e-15);
}

TEST(Polytope, Contains) {
    const ConvexPolytope c = unitCube().clipped(Plane{Vector3d(1, 1, 1), 1.5});
    EXPECT_TRUE(c.contains(Vector3d(0.2, 0.2, 0.2)));
    EXPECT_TRUE(c.contains(Vector3d(0.5, 0.5, 0.5)));          // on the cut
    EXPECT_TRUE(c.contains(Vector3d(0.5, 0.5, 0.5 + 0.5e-9)));  // within eps
    EXPECT_FALSE(c.contains(Vector3d(0.5, 0.5, 0.5 + 1e-6)));
    EXPECT_FALSE(c.contains(Vector3d(-0.1, 0.2, 0.2)));
    const ConvexPolytope face = unitCube().clipped(Plane{Vector3d::UnitX(), 0.0});
    EXPECT_TRUE(face.contains(Vector3d(0, 0.3, 0.3)));
    EXPECT_FALSE(face.contains(Vector3d(1e-6, 0.3, 0.3)));
}

TEST(Polytope, LineIntersection) {
    const ConvexPolytope c = unitCube();
    const double eps = kTol.eps();
    auto iv = c.intersectLine(Vector3d(-1, 0.5, 0.5), Vector3d(1, 0, 0));
    ASSERT_TRUE(iv);
    EXPECT_NEAR(iv->t0, 1.0, 2 * eps);
    EXPECT_NEAR(iv->t1, 2.0, 2 * eps);
    // Non-unit direction: t scales.
    iv = c.intersectLine(Vector3d(-1, 0.5, 0.5), Vector3d(4, 0, 0));
    ASSERT_TRUE(iv);
    EXPECT_NEAR(iv->t0, 0.25, eps);
    EXPECT_NEAR(iv->t1, 0.5, eps);
    // Diagonal through the cube: t in [0, 1].
    iv = c.intersectLine(Vector3d::Zero(), Vector3d::Ones());
    ASSERT_TRUE(iv);
    EXPECT_NEAR(iv->t0, 0.0, 2 * eps);
    EXPECT_NEAR(iv->t1, 1.0, 2 * eps);
    EXPECT_FALSE(c.intersectLine(Vector3d(-1, 2, 0.5), Vector3d(1, 0, 0)));
    // Parallel to a face, on it (hit) and just off it (miss).
    EXPECT_TRUE(c.intersectLine(Vector3d(-1, 1.0, 0.5), Vector3d(1, 0, 0)));
    EXPECT_FALSE(c.intersectLine(Vector3d(-1, 1.0 + 1e-6, 0.5), Vector3d(1, 0, 0)));
    // A lower-dimensional polytope is hit within eps.
    const ConvexPolytope face = c.clipped(Plane{Vector3d::UnitX(), 0.0});
    iv = face.intersectLine(Vector3d(-1, 0.5, 0.5), Vector3d(1, 0, 0));
    ASSERT_TRUE(iv);
    EXPECT_NEAR(iv->t0, 1.0, 2 * eps);
    EXPECT_NEAR(iv->t1, 1.0, 2 * eps);
    EXPECT_FALSE(ConvexPolytope(kTol).intersectLine(Vector3d::Zero(), Vector3d::UnitX()));
}

TEST(Polytope, ClosestOnSegment) {
    const ConvexPolytope c = unitCube().clipped(Plane{Vector3d(1, 1, 1), 1.5});
    const Vector3d ct = c.centroid();
    // c_m inside: c_m itself, bit-identical.
    const Vector3d inside(0.3, 0.2, 0.1);
    auto p = c.closestOnSegment(ct, inside);
    ASSERT_TRUE(p);
    EXPECT_EQ(*p, inside);
    // c_m outside: the point where the segment leaves the polytope.
    const Vector3d outside(1.5, 0.5, 0.5);
    p = c.closestOnSegment(ct, outside);
    ASSERT_TRUE(p);
    EXPECT_LE(std::abs(Vector3d(1, 1, 1).normalized().dot(*p) - 1.5 / std::sqrt(3.0)), 2e-9);  // on the cut
    EXPECT_TRUE(c.contains(*p));
    EXPECT_LE(((*p - ct).cross(outside - ct)).norm(), 1e-12);  // on the segment
    // Leaves through a box face.
    p = unitCube().closestOnSegment(Vector3d::Constant(0.5), Vector3d(0.5, 0.5, 3.0));
    ASSERT_TRUE(p);
    expectNear(*p, Vector3d(0.5, 0.5, 1.0), 2e-9);
    // Segment entirely outside, or starting outside and ending inside.
    EXPECT_FALSE(unitCube().closestOnSegment(Vector3d(2, 2, 2), Vector3d(3, 3, 3)));
    p = unitCube().closestOnSegment(Vector3d(-1, 0.5, 0.5), Vector3d(0.5, 0.5, 0.5));
    ASSERT_TRUE(p);
    EXPECT_EQ(*p, Vector3d(0.5, 0.5, 0.5));
    // Degenerate segment.
    p = unitCube().closestOnSegment(Vector3d::Constant(0.5), Vector3d::Constant(0.5));
    ASSERT_TRUE(p);
    EXPECT_FALSE(unitCube().closestOnSegment(Vector3d::Constant(2), Vector3d::Constant(2)));
}

// A polytope with many cuts, built twice and on two threads: bit-identical.
ConvexPolytope busy() {
    std::vector<Plane> planes;
    for (int i = 0; i < 40; ++i) {
        const double a = 0.7 * i, b = 1.3 * i + 0.2;
        planes.push_back(Plane{Vector3d(std::cos(a) * std::sin(b), std::sin(a) * std::sin(b), std::cos(b)),
                               0.8 + 0.1 * std::sin(3.0 * i)});
    }
    return ConvexPolytope::fromHalfspaces(planes, Box::cube(Vector3d::Zero(), 2.0), kTol);
}

bool identical(const ConvexPolytope &a, const ConvexPolytope &b) {
    if (a.dimension() != b.dimension() || a.vertices().size() != b.vertices().size() ||
        a.faces().size() != b.faces().size())
        return false;
    for (size_t i = 0; i < a.vertices().size(); ++i)
        if (std::memcmp(a.vertices()[i].data(), b.vertices()[i].data(), 3 * sizeof(double)) != 0) return false;
    for (size_t i = 0; i < a.faces().size(); ++i)
        if (a.faces()[i].loop != b.faces()[i].loop ||
            std::memcmp(&a.faces()[i].plane.offset, &b.faces()[i].plane.offset, sizeof(double)) != 0)
            return false;
    const double va = a.volume(), vb = b.volume();
    return std::memcmp(&va, &vb, sizeof va) == 0;
}

TEST(Polytope, Deterministic) {
    const ConvexPolytope a = busy();
    EXPECT_GT(a.volume(), 1.0);
    EXPECT_TRUE(test::closedSurface(a));
    EXPECT_TRUE(identical(a, busy()));
    std::optional<ConvexPolytope> t1, t2;
    std::thread th1([&] { t1 = busy(); });
    std::thread th2([&] { t2 = busy(); });
    th1.join();
    th2.join();
    EXPECT_TRUE(identical(a, *t1));
    EXPECT_TRUE(identical(a, *t2));
}

TEST(Polytope, HalfspacesRoundTrip) {
    // Rebuilding from a polytope's own H-rep gives the same set, for every
    // dimension.
    const ConvexPolytope c = unitCube().clipped(Plane{Vector3d(1, 2, 3), 2.0});
    const Box big = Box::cube(Vector3d::Zero(), 5.0);
    std::vector<ConvexPolytope> cases = {c, c.clipped(Plane{Vector3d(1, 2, 3), 2.0 - 1e-12}).clipped(
                                                Plane{-Vector3d(1, 2, 3), -2.0}),
                                         c.clipped({Plane{Vector3d::UnitX(), 0.0}, Plane{Vector3d::UnitY(), 0.0}}),
                                         c.clipped(Plane{Vector3d(1, 1, 1), 0.0}), ConvexPolytope(kTol)};
    const int dims[] = {3, 2, 1, 0, -1};
    for (size_t i = 0; i < cases.size(); ++i) {
        SCOPED_TRACE(i);
        EXPECT_EQ(cases[i].dimension(), dims[i]);
        const ConvexPolytope r = ConvexPolytope::fromHalfspaces(cases[i].halfspaces(), big, kTol);
        EXPECT_EQ(r.dimension(), cases[i].dimension());
        EXPECT_NEAR(r.volume(), cases[i].volume(), 1e-12);
        EXPECT_NEAR(r.area(), cases[i].area(), 1e-9);
        if (!r.empty()) expectNear(r.centroid(), cases[i].centroid(), 1e-9);
    }
}

TEST(Polytope, IntersectList) {
    std::vector<ConvexPolytope> ps;
    for (int i = 0; i < 3; ++i) {
        Vector3d lo = Vector3d::Zero();
        lo[i] = 0.5;
        ps.push_back(ConvexPolytope::fromBox(Box{lo, lo + Vector3d::Ones()}, kTol));
    }
    const ConvexPolytope r = intersect(ps);
    EXPECT_NEAR(r.volume(), 0.125, 1e-15);
    expectNear(r.centroid(), Vector3d::Constant(0.75), 1e-15);
}

}  // namespace
}  // namespace fcg::geometry
