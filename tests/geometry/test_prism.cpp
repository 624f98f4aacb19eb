// Prisms of convex polygons and their intersections (the D_i of the
// position stage).
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "geometry/prism.h"
#include "test_util.h"

namespace fcg::geometry {
namespace {

using Eigen::Vector3d;
using test::expectNear;

const Tolerance kTol(1.0);  // eps = 1e-9
const double kPi = 3.14159265358979323846;

Polygon3 square(double x0, double y0, double side = 1.0) {
    return Polygon3{{{x0, y0, 0}, {x0 + side, y0, 0}, {x0 + side, y0 + side, 0}, {x0, y0 + side, 0}}, Vector3d::UnitZ()};
}

// Regular hexagon of circumradius r centred at c in the plane normal to n.
Polygon3 hexagon(const Vector3d &c, const Vector3d &n, double r) {
    const Vector3d nn = n.normalized();
    const Vector3d u = nn.unitOrthogonal(), v = nn.cross(u);
    Polygon3 p;
    p.normal = n;
    for (int k = 0; k < 6; ++k) p.points.push_back(c + r * (std::cos(k * kPi / 3) * u + std::sin(k * kPi / 3) * v));
    return p;
}

TEST(Prism, SquareAlongItsNormal) {
    const ConvexPolytope p = prism(square(0, 0), Vector3d::UnitZ(), Box::cube(Vector3d::Zero(), 2.0), kTol);
    EXPECT_EQ(p.dimension(), 3);
    EXPECT_NEAR(p.volume(), 4.0, 1e-14);  // 1 x 1 x height 4
    expectNear(p.centroid(), Vector3d(0.5, 0.5, 0), 1e-14);
    // The opposite direction gives the same set.
    EXPECT_NEAR(prism(square(0, 0), -Vector3d::UnitZ(), Box::cube(Vector3d::Zero(), 2.0), kTol).volume(), 4.0, 1e-14);
}

// Skew prism of a tilted hexagon between the box's z faces: volume is the
// perpendicular cross-section A |cos| times the length along d, 2 / |d_z|.
TEST(Prism, SkewDirectionVolumeByHand) {
    const Vector3d n = Vector3d(1, 2, 3).normalized();
    const Vector3d d = Vector3d(0.3, -0.2, 1).normalized();
    const double r = 0.5, area = 1.5 * std::sqrt(3.0) * r * r;
    const Box box{Vector3d(-10, -10, -1), Vector3d(10, 10, 1)};
    for (double sign : {1.0, -1.0}) {
        const ConvexPolytope p = prism(hexagon(Vector3d::Zero(), n, r), sign * d, box, kTol);
        EXPECT_NEAR(p.volume(), area * std::abs(n.dot(d)) * 2.0 / std::abs(d.z()), 1e-13);
        expectNear(p.centroid(), Vector3d::Zero(), 1e-13);
        EXPECT_EQ(p.faces().size(), 8u);  // 6 slabs + 2 box faces
    }
    // The slab planes contain d and the polygon's edges.
    const auto planes = prismHalfspaces(hexagon(Vector3d::Zero(), n, r), d, kTol);
    ASSERT_EQ(planes.size(), 6u);
    const Polygon3 h = hexagon(Vector3d::Zero(), n, r);
    for (size_t i = 0; i < 6; ++i) {
        EXPECT_NEAR(planes[i].normal.norm(), 1.0, 1e-15);
        EXPECT_NEAR(planes[i].normal.dot(d), 0.0, 1e-15);
        EXPECT_NEAR(planes[i].distance(h.points[i]), 0.0, 1e-15);
        EXPECT_NEAR(planes[i].distance(h.points[(i + 1) % 6]), 0.0, 1e-15);
        EXPECT_LT(planes[i].distance(Vector3d::Zero()), 0.0);  // outward
    }
}

// Two perpendicular square prisms: axis-aligned squares give the unit cube;
// diamonds |x|+|y| <= 1 (along z) and |y|+|z| <= 1 (along x) give a
// Steinmetz-like solid of volume int 4 (1-|y|)^2 dy = 8/3.
TEST(Prism, PerpendicularPrisms) {
    const Box box = Box::cube(Vector3d::Zero(), 5.0);
    const ConvexPolytope a = prism(square(0, 0), Vector3d::UnitZ(), box, kTol);
    const Polygon3 yz{{{0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}}, Vector3d::UnitX()};
    const ConvexPolytope b = prism(yz, Vector3d::UnitX(), box, kTol);
    const ConvexPolytope cube = intersect(a, b);
    EXPECT_NEAR(cube.volume(), 1.0, 1e-14);
    expectNear(cube.centroid(), Vector3d::Constant(0.5), 1e-14);

    const Polygon3 dz{{{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}}, Vector3d::UnitZ()};
    const Polygon3 dx{{{0, 1, 0}, {0, 0, 1}, {0, -1, 0}, {0, 0, -1}}, Vector3d::UnitX()};
    const ConvexPolytope s = intersect(prism(dz, Vector3d::UnitZ(), box, kTol), prism(dx, Vector3d::UnitX(), box, kTol));
    EXPECT_NEAR(s.volume(), 8.0 / 3.0, 1e-13);
    expectNear(s.centroid(), Vector3d::Zero(), 1e-14);
    EXPECT_EQ(s.vertices().size(), 6u);  // (+-1,0,0), (0,+-1,0), (0,0,+-1)
}

TEST(Prism, DisjointPrismsAreEmpty) {
    const Box box = Box::cube(Vector3d::Zero(), 5.0);
    EXPECT_TRUE(intersect(prism(square(0, 0), Vector3d::UnitZ(), box, kTol),
                          prism(square(2, 0), Vector3d::UnitZ(), box, kTol))
                    .empty());
    // Skew prisms whose lines pass each other: a thin square along x at
    // z in [0, 0.1] and one along y at z in [1, 1.1].
    const Polygon3 a{{{0, 0, 0}, {0, 1, 0}, {0, 1, 0.1}, {0, 0, 0.1}}, Vector3d::UnitX()};
    const Polygon3 b{{{0, 0, 1}, {0, 0, 1.1}, {1, 0, 1.1}, {1, 0, 1}}, Vector3d::UnitY()};
    EXPECT_TRUE(intersect(prism(a, Vector3d(1, 0.2, 0), box, kTol), prism(b, Vector3d(0.1, 1, 0), box, kTol)).empty());
}

// Prisms that share only a face. Stated tolerance: the intersection is the
// shared face (dimension 2, volume 0) while the gap or overlap is within
// eps = 1e-9; a gap beyond eps is empty; an overlap beyond eps is a solid.
TEST(Prism, TouchingPrismsAreLowerDimensional) {
    const Box box = Box::cube(Vector3d::Zero(), 5.0);
    const ConvexPolytope a = prism(square(0, 0), Vector3d::UnitZ(), box, kTol);
    const ConvexPolytope f = intersect(a, prism(square(1, 0), Vector3d::UnitZ(), box, kTol));
    EXPECT_EQ(f.dimension(), 2);
    EXPECT_EQ(f.volume(), 0.0);
    EXPECT_NEAR(f.area(), 10.0, 1e-13);  // 1 wide, box 10 high
    EXPECT_EQ(intersect(a, prism(square(1 + 0.5e-9, 0), Vector3d::UnitZ(), box, kTol)).dimension(), 2);
    EXPECT_EQ(intersect(a, prism(square(1 - 0.5e-9, 0), Vector3d::UnitZ(), box, kTol)).dimension(), 2);
    EXPECT_TRUE(intersect(a, prism(square(1 + 2e-9, 0), Vector3d::UnitZ(), box, kTol)).empty());
    const ConvexPolytope s = intersect(a, prism(square(1 - 1e-6, 0), Vector3d::UnitZ(), box, kTol));
    EXPECT_EQ(s.dimension(), 3);
    EXPECT_NEAR(s.volume(), 1e-5, 1e-13);
    // Sharing only an edge: dimension 1.
    EXPECT_EQ(intersect(a, prism(square(1, 1), Vector3d::UnitZ(), box, kTol)).dimension(), 1);
}

TEST(Prism, CollinearAndDuplicatePointsAccepted) {
    // Mid-edge points and a repeated point do not change the prism.
    const Polygon3 p{{{0, 0, 0}, {0.5, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, Vector3d(0, 0, 2)};
    const ConvexPolytope q = prism(p, Vector3d(0, 1, 1), Box{Vector3d(-10, -10, -3), Vector3d(10, 10, 3)}, kTol);
    // Volume: cross-section of the slab z in [-3, 3] is the unit square.
    EXPECT_NEAR(q.volume(), 6.0, 1e-13);
}


// Polygons of more than six edges are swept directly (a prism cut by the box
// planes) instead of clipping the box by every slab plane: checked against
// that clipping (fromHalfspaces of the same slab planes) and against the
// brute-force vertex enumeration of test_util.h, on random convex polygons
// of 7 to 64 edges in random planes, swept along random directions up to
// 80 degrees off the normal, inside a box that cuts both ends.
TEST(Prism, DirectSweepMatchesBoxClipping) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Box box = Box::cube(Vector3d(0.1, -0.2, 0.3), 3.0);
    for (int round = 0; round < 120; ++round) {
        const int n = 7 + static_cast<int>(rng() % 58);
        Vector3d normal(u(rng), u(rng), u(rng));
        if (normal.norm() < 0.1) normal = Vector3d::UnitZ();
        normal.normalize();
        const Vector3d e1 = normal.unitOrthogonal(), e2 = normal.cross(e1);
        const Vector3d centre(0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng));
        // Random angles sorted: a convex polygon inscribed in an ellipse.
        std::vector<double> angles;
        for (int k = 0; k < n; ++k) angles.push_back((k + 0.8 * (u(rng) + 1) / 2) * 2 * kPi / n);
        const double ra = 0.3 + 0.5 * (u(rng) + 1), rb = 0.3 + 0.5 * (u(rng) + 1);
        Polygon3 poly;
        poly.normal = normal;
        for (double a : angles) poly.points.push_back(centre + ra * std::cos(a) * e1 + rb * std::sin(a) * e2);
        // A direction at most 80 degrees from the normal, either way.
        const double tilt = 80.0 * kPi / 180.0 * (u(rng) + 1) / 2, turn = kPi * u(rng);
        Vector3d dir = std::cos(tilt) * normal + std::sin(tilt) * (std::cos(turn) * e1 + std::sin(turn) * e2);
        if (rng() % 2) dir = -dir;

        const ConvexPolytope swept = prism(poly, dir, box, kTol);
        const ConvexPolytope clipped = ConvexPolytope::fromHalfspaces(prismHalfspaces(poly, dir, kTol), box, kTol);
        ASSERT_EQ(swept.dimension(), 3) << "round " << round;
        ASSERT_EQ(clipped.dimension(), 3);
        EXPECT_NEAR(swept.volume(), clipped.volume(), 1e-9 * clipped.volume()) << "round " << round << ", " << n << " edges";
        expectNear(swept.centroid(), clipped.centroid(), 1e-9);
        EXPECT_TRUE(test::closedSurface(swept)) << "round " << round;
        // The same planes (as a set) and the same vertices (within eps).
        ASSERT_EQ(swept.halfspaces().size(), clipped.halfspaces().size()) << "round " << round;
        for (const Plane &a : swept.halfspaces()) {
            bool found = false;
            for (const Plane &b : clipped.halfspaces())
                if (a.normal == b.normal && a.offset == b.offset) found = true;
            EXPECT_TRUE(found) << "round " << round << ": a plane the box clipping does not have";
        }
        ASSERT_EQ(swept.vertices().size(), clipped.vertices().size()) << "round " << round;
        for (const Vector3d &v : swept.vertices()) {
            double nearest = 1e300;
            for (const Vector3d &w : clipped.vertices()) nearest = std::min(nearest, (v - w).norm());
            EXPECT_LE(nearest, 1e-9) << "round " << round;
        }
        if (round % 4 == 0) {  // brute force is O(planes^4)
            const auto brute = test::bruteVertices(prismHalfspaces(poly, dir, kTol), box);
            EXPECT_EQ(brute.size(), swept.vertices().size()) << "round " << round;
            EXPECT_NEAR(test::qhullVolume(brute), swept.volume(), 1e-9 * swept.volume()) << "round " << round;
        }
    }
}


// Where the sweep and the box clipping could part: corners that are straight
// within eps (validatePolygon accepts them; the clipping drops their
// redundant planes), and prisms that leave the box sideways or miss it.
TEST(Prism, DirectSweepAgreesOnStraightCornersAndOutsideTheBox) {
    auto same = [](const ConvexPolytope &a, const ConvexPolytope &b, const char *what) {
        ASSERT_EQ(a.dimension(), b.dimension()) << what;
        if (b.dimension() < 3) return;
        EXPECT_NEAR(a.volume(), b.volume(), 1e-9 * b.volume()) << what;
        EXPECT_EQ(a.halfspaces().size(), b.halfspaces().size()) << what;
        EXPECT_EQ(a.vertices().size(), b.vertices().size()) << what;
        EXPECT_TRUE(test::closedSurface(a)) << what;
    };
    const Box box = Box::cube(Vector3d::Zero(), 2.0);
    const Vector3d dir = Vector3d(0.3, -0.2, 1.0).normalized();
    // A square with three extra points on every edge (16 points, 4 true corners).
    Polygon3 sq;
    sq.normal = Vector3d::UnitZ();
    const Vector3d corner[4] = {{-0.5, -0.5, 0}, {0.5, -0.5, 0}, {0.5, 0.5, 0}, {-0.5, 0.5, 0}};
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 4; ++j) sq.points.push_back(corner[k] + 0.25 * j * (corner[(k + 1) % 4] - corner[k]));
    same(prism(sq, dir, box, kTol), ConvexPolytope::fromHalfspaces(prismHalfspaces(sq, dir, kTol), box, kTol),
         "square with straight corners");
    EXPECT_EQ(prism(sq, dir, box, kTol).halfspaces().size(), 6u) << "4 sides + the 2 box planes that cut it";
    // A 12-gon moved sideways: partly out of the box, then wholly out.
    for (double shift : {1.6, 2.4, 5.0}) {
        Polygon3 g;
        g.normal = Vector3d::UnitZ();
        for (int k = 0; k < 12; ++k)
            g.points.push_back(Vector3d(shift + 0.7 * std::cos(k * kPi / 6), 0.7 * std::sin(k * kPi / 6), 0.1));
        const std::string what = "12-gon shifted by " + std::to_string(shift);
        same(prism(g, dir, box, kTol), ConvexPolytope::fromHalfspaces(prismHalfspaces(g, dir, kTol), box, kTol),
             what.c_str());
    }
}

}  // namespace
}  // namespace fcg::geometry
