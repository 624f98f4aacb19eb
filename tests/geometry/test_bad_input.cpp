// Bad input is reported as fcg::Error with a status code and a message that
// says what is wrong.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "common/error.h"
#include "geometry/hull.h"
#include "geometry/prism.h"
#include "geometry/projection.h"

namespace fcg::geometry {
namespace {

using Eigen::Vector3d;

const Tolerance kTol(1.0);
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const Box kBox = Box::cube(Vector3d::Zero(), 2.0);

// Runs f, expects fcg::Error with `code` and a message containing `text`.
template <class F>
void expectError(F f, fcg_status code, const std::string &text) {
    try {
        f();
        ADD_FAILURE() << "no error thrown; expected: " << text;
    } catch (const fcg::Error &e) {
        EXPECT_EQ(e.code(), code) << e.what();
        EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << "message: " << e.what();
    }
}

Polygon3 unitSquare() { return Polygon3{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, Vector3d::UnitZ()}; }

TEST(BadInput, Tolerance) {
    expectError([] { (void)Tolerance(0.0); }, FCG_E_INVALID_ARGUMENT, "scale must be > 0");
    expectError([] { (void)Tolerance(-1.0); }, FCG_E_INVALID_ARGUMENT, "scale must be > 0");
    expectError([] { (void)Tolerance(kNaN); }, FCG_E_NON_FINITE, "finite");
    expectError([] { (void)Tolerance(1.0, 0.5); }, FCG_E_INVALID_ARGUMENT, "relative tolerance");
    expectError([] { (void)Tolerance(1.0, 1e-9, 0.5); }, FCG_E_INVALID_ARGUMENT, "angle tolerance");
    expectError([] { (void)Tolerance(1.0, 1e-6, 1e-6, 1e-9); }, FCG_E_INVALID_ARGUMENT, "planarity tolerance");
}

// Numbers in the messages keep their digits (std::to_string's %f made
// -1e-9 "-0.000000").
TEST(BadInput, MessagesShowSmallNumbers) {
    expectError([] { (void)Tolerance(-1e-9); }, FCG_E_INVALID_ARGUMENT, "got -1e-09");
    expectError([] { (void)Tolerance(1.0, 1e-6, 1e-6, 2e-7); }, FCG_E_INVALID_ARGUMENT, "got 2e-07");
    Polygon3 bent = unitSquare();
    bent.points[2].z() = 4e-6;  // the mean plane is at z = 1e-6
    expectError([&] { (void)validatePolygon(bent, Tolerance(1.0, 1e-7, 1e-6, 1e-7)); }, FCG_E_INVALID_ARGUMENT,
                "point 0 is 1e-06 off its plane (planarity tolerance 1e-07)");
}

TEST(BadInput, PlanesAndBoxes) {
    expectError([] { ConvexPolytope::fromHalfspaces({Plane{Vector3d(kNaN, 0, 0), 1.0}}, kBox, kTol); },
                FCG_E_NON_FINITE, "plane normal is not finite");
    expectError([] { ConvexPolytope::fromHalfspaces({Plane{Vector3d::UnitX(), kNaN}}, kBox, kTol); }, FCG_E_NON_FINITE,
                "plane offset is not finite");
    expectError([] { ConvexPolytope::fromHalfspaces({Plane{Vector3d::Zero(), 1.0}}, kBox, kTol); },
                FCG_E_INVALID_ARGUMENT, "plane normal is zero");
    expectError([] { ConvexPolytope::fromBox(Box{Vector3d::Zero(), Vector3d(1, 0, 1)}, kTol); },
                FCG_E_INVALID_ARGUMENT, "box is empty or thinner than the tolerance along axis 1");
    expectError([] { ConvexPolytope::fromBox(Box{Vector3d::Zero(), Vector3d(1, 1, kNaN)}, kTol); }, FCG_E_NON_FINITE,
                "box.hi is not finite");
    const ConvexPolytope c = ConvexPolytope::fromBox(kBox, kTol);
    expectError([&] { c.clipped(Plane{Vector3d::Zero(), 0.0}); }, FCG_E_INVALID_ARGUMENT, "plane normal is zero");
}

TEST(BadInput, Directions) {
    const Box box = kBox;
    expectError([&] { prism(unitSquare(), Vector3d::Zero(), box, kTol); }, FCG_E_INVALID_ARGUMENT,
                "prism direction is a zero direction");
    expectError([&] { prism(unitSquare(), Vector3d(0, kNaN, 1), box, kTol); }, FCG_E_NON_FINITE,
                "prism direction is not finite");
    expectError([&] { prism(unitSquare(), Vector3d(1, 1, 0), box, kTol); }, FCG_E_INVALID_ARGUMENT,
                "parallel to the polygon's plane");
    expectError([&] { prism(unitSquare(), Vector3d(1, 0, 1e-9), box, kTol); }, FCG_E_INVALID_ARGUMENT,
                "parallel to the polygon's plane");
    const ConvexPolytope c = ConvexPolytope::fromBox(kBox, kTol);
    expectError([&] { project(c, Vector3d::Zero()); }, FCG_E_INVALID_ARGUMENT, "projection direction is a zero");
    expectError([&] { sweep(c, Vector3d(kNaN, 0, 0), kBox); }, FCG_E_NON_FINITE, "projection direction is not finite");
    expectError([&] { c.intersectLine(Vector3d::Zero(), Vector3d::Zero()); }, FCG_E_INVALID_ARGUMENT,
                "line direction is zero");
    expectError([&] { c.contains(Vector3d(kNaN, 0, 0)); }, FCG_E_NON_FINITE, "query point is not finite");
    expectError([&] { c.closestOnSegment(Vector3d::Zero(), Vector3d(0, 0, kNaN)); }, FCG_E_NON_FINITE,
                "segment end is not finite");
}

TEST(BadInput, Polygons) {
    const Vector3d d = Vector3d::UnitZ();
    Polygon3 p = unitSquare();
    p.points[2].z() = 1e-3;
    expectError([&] { prismHalfspaces(p, d, kTol); }, FCG_E_INVALID_ARGUMENT, "polygon is not planar");
    // Within the planarity tolerance (default 1e-6 of the scale): accepted.
    p.points[2].z() = 1e-7;
    EXPECT_EQ(prismHalfspaces(p, d, kTol).size(), 4u);
    expectError([&] { prismHalfspaces(p, d, Tolerance(1.0, 1e-9, 1e-6, 1e-8)); }, FCG_E_INVALID_ARGUMENT,
                "polygon is not planar");

    p = unitSquare();
    p.points[2] = Vector3d(0.4, 0.4, 0);  // a dent
    expectError([&] { prismHalfspaces(p, d, kTol); }, FCG_E_INVALID_ARGUMENT, "polygon is not convex (right turn at point 2)");

    p = unitSquare();
    std::reverse(p.points.begin(), p.points.end());  // clockwise
    expectError([&] { prismHalfspaces(p, d, kTol); }, FCG_E_INVALID_ARGUMENT, "polygon is clockwise about its normal");
    // All points on a line.
    p = Polygon3{{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, d};
    expectError([&] { prismHalfspaces(p, d, kTol); }, FCG_E_INVALID_ARGUMENT, "polygon is degenerate");

    // A pentagram turns left at every point but winds twice.
    p.points.clear();
    for (int k = 0; k < 5; ++k) {
        const double a = 2.0 * 3.14159265358979323846 * (2 * k) / 5;
        p.points.emplace_back(std::cos(a), std::sin(a), 0);
    }
    expectError([&] { prismHalfspaces(p, d, kTol); }, FCG_E_INVALID_ARGUMENT, "winds more than once");

    // A small triangle tilted 5e-3 rad from its normal, flat to the
    // planarity tolerance: its turns measured about the normal add up to
    // 2 pi + 1.6e-5, and it is refused, as before triangles skipped the
    // turning sum when their plane is within 1e-9 (1 - cos) of the normal's;
    // tilted 1e-5 rad (1 - cos = 5e-11) it skips it, and one tilted 1e-4
    // (5e-9) is measured and accepted.
    auto tilted = [](double angle) {
        const Vector3d u(1, 0, 0), v(0, std::cos(angle), std::sin(angle));
        Polygon3 t;
        for (int k = 0; k < 3; ++k) {
            const double a = 2.0 * 3.14159265358979323846 * k / 3;
            t.points.push_back(1e-4 * (std::cos(a) * u + std::sin(a) * v));
        }
        t.normal = Vector3d::UnitZ();
        return t;
    };
    expectError([&] { prismHalfspaces(tilted(5e-3), d, kTol); }, FCG_E_INVALID_ARGUMENT, "winds more than once");
    EXPECT_NO_THROW(prismHalfspaces(tilted(1e-5), d, kTol));
    EXPECT_NO_THROW(prismHalfspaces(tilted(1e-4), d, kTol));

    p = unitSquare();
    p.points.resize(2);
    expectError([&] { prismHalfspaces(p, d, kTol); }, FCG_E_INVALID_ARGUMENT, "fewer than 3 distinct points");
    p = Polygon3{{{0, 0, 0}, {1e-12, 0, 0}, {0, 1e-12, 0}}, d};
    expectError([&] { prismHalfspaces(p, d, kTol); }, FCG_E_INVALID_ARGUMENT, "fewer than 3 distinct points");

    p = unitSquare();
    p.points[1].x() = std::numeric_limits<double>::infinity();
    expectError([&] { prismHalfspaces(p, d, kTol); }, FCG_E_NON_FINITE, "polygon point 1 is not finite");

    p = unitSquare();
    p.normal = Vector3d::Zero();
    expectError([&] { prismHalfspaces(p, d, kTol); }, FCG_E_INVALID_ARGUMENT, "polygon normal is a zero direction");
}

// validateMergedPolygon (points already merged, as the search's shrunk
// pieces come) refuses what validatePolygon refuses and, given merged
// points, returns what it returns.
TEST(BadInput, MergedPolygons) {
    const Vector3d d = Vector3d::UnitZ();
    auto both = [](const Polygon3 &p) {
        const Polygon3 a = validatePolygon(p, kTol);
        const Polygon3 b = validateMergedPolygon(Polygon3(p), kTol);
        EXPECT_EQ(a.points, b.points);
        EXPECT_EQ(a.normal, b.normal);
    };
    both(unitSquare());
    both(Polygon3{{{0, 0, 0}, {1, 0, 0}, {0.5, 0.9, 0}}, Vector3d(0, 0, 2)});  // a normal to make unit
    Polygon3 p = unitSquare();
    p.points[2].z() = 1e-3;
    expectError([&] { validateMergedPolygon(Polygon3(p), kTol); }, FCG_E_INVALID_ARGUMENT, "polygon is not planar");
    p = unitSquare();
    p.points[2] = Vector3d(0.4, 0.4, 0);
    expectError([&] { validateMergedPolygon(Polygon3(p), kTol); }, FCG_E_INVALID_ARGUMENT,
                "polygon is not convex (right turn at point 2)");
    p = unitSquare();
    std::reverse(p.points.begin(), p.points.end());
    expectError([&] { validateMergedPolygon(Polygon3(p), kTol); }, FCG_E_INVALID_ARGUMENT, "clockwise");
    p = Polygon3{{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, d};
    expectError([&] { validateMergedPolygon(Polygon3(p), kTol); }, FCG_E_INVALID_ARGUMENT, "polygon is degenerate");
    p = unitSquare();
    p.points.resize(2);
    expectError([&] { validateMergedPolygon(Polygon3(p), kTol); }, FCG_E_INVALID_ARGUMENT, "fewer than 3 distinct points");
    p = unitSquare();
    p.points[1].x() = std::numeric_limits<double>::quiet_NaN();
    expectError([&] { validateMergedPolygon(Polygon3(p), kTol); }, FCG_E_NON_FINITE, "polygon point 1 is not finite");
}

TEST(BadInput, Misc) {
    expectError([] { ConvexPolytope(kTol).centroid(); }, FCG_E_DEGENERATE, "centroid of an empty polytope");
    expectError([] { intersect(std::vector<ConvexPolytope>{}); }, FCG_E_INVALID_ARGUMENT, "empty list");
    expectError([] { convexHull({{0, 0, 0}, {kNaN, 0, 0}}, kTol); }, FCG_E_NON_FINITE, "hull point 1 is not finite");
    expectError([] { ConvexPolygon2::hull({{0, kNaN}}, kTol); }, FCG_E_NON_FINITE, "not finite");
    expectError([] { ConvexPolygon2().centroid(); }, FCG_E_DEGENERATE, "centroid of an empty polygon");
}

}  // namespace
}  // namespace fcg::geometry
