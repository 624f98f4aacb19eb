// Random half-space sets and random prism intersections against independent
// brute force: vertices by solving every triple of planes, volume and
// centroid by Qhull on those vertices, membership by testing every plane.
#include <random>

#include <gtest/gtest.h>

#include "geometry/prism.h"
#include "test_util.h"

namespace fcg::geometry {
namespace {

using Eigen::Vector3d;

const Tolerance kTol(1.0);

Vector3d randomUnit(std::mt19937_64 &rng) {
    std::normal_distribution<double> N(0.0, 1.0);
    Vector3d v;
    do v = Vector3d(N(rng), N(rng), N(rng));
    while (v.norm() < 1e-3);
    return v.normalized();
}

struct Stats {
    int solid = 0, empty = 0, flat = 0;
};

// Compares P = box ∩ planes with the brute-force reference.
void check(const std::vector<Plane> &planes, const Box &box, std::mt19937_64 &rng, Stats &st, int trial) {
    SCOPED_TRACE(trial);
    const ConvexPolytope p = ConvexPolytope::fromHalfspaces(planes, box, kTol);
    const std::vector<Vector3d> ref = test::bruteVertices(planes, box);
    double refVol = 0.0;
    Vector3d refCentroid = Vector3d::Zero();
    if (ref.empty()) {
        EXPECT_TRUE(p.empty()) << "reference empty, got dimension " << p.dimension();
        ++st.empty;
        return;
    }
    if (!test::qhullVolumeCentroid(ref, refVol, refCentroid)) {
        // Qhull finds the reference flat: no solid may come out.
        EXPECT_LT(p.volume(), 1e-9);
        ++st.flat;
        return;
    }
    EXPECT_NEAR(p.volume(), refVol, 1e-11 * std::max(1.0, refVol));
    if (refVol < 1e-8) {
        ++st.flat;
        return;
    }
    ++st.solid;
    ASSERT_EQ(p.dimension(), 3);
    EXPECT_NEAR(p.volume(), refVol, 1e-11 * std::max(1.0, refVol));
    test::expectNear(p.centroid(), refCentroid, 1e-10);
    EXPECT_TRUE(test::closedSurface(p));
    // Same vertex sets (the reference is exact; merging may drop none of a
    // generic polytope's vertices).
    for (const auto &v : p.vertices()) {
        double best = 1e300;
        for (const auto &r : ref) best = std::min(best, (v - r).norm());
        EXPECT_LE(best, 1e-8);
    }
    for (const auto &r : ref) {
        double best = 1e300;
        for (const auto &v : p.vertices()) best = std::min(best, (v - r).norm());
        EXPECT_LE(best, 1e-8);
    }
    test::expectInside(p, planes, 2 * kTol.eps());
    // Membership of random points away from every plane.
    std::vector<Plane> all = planes;
    for (const auto &b : test::boxPlanes(box)) all.push_back(b);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    int agree = 0;
    for (int k = 0; k < 300; ++k) {
        const Vector3d x = box.lo + (box.hi - box.lo).cwiseProduct(Vector3d(U(rng), U(rng), U(rng)));
        bool in = true;
        double margin = 1e300;
        for (const auto &pl : all) {
            const Plane u = pl.normalized();
            in &= u.distance(x) <= 0.0;
            margin = std::min(margin, std::abs(u.distance(x)));
        }
        if (margin < 1e-6) continue;
        EXPECT_EQ(p.contains(x), in);
        ++agree;
    }
    EXPECT_GT(agree, 200);
}

TEST(Fuzz, RandomHalfspaceSets) {
    std::mt19937_64 rng(20240601);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    Stats st;
    for (int trial = 0; trial < 300; ++trial) {
        const int n = 4 + static_cast<int>(U(rng) * 12);
        // Every third set may miss the origin, so some come out empty.
        const double lo = trial % 3 == 0 ? -0.6 : 0.1;
        std::vector<Plane> planes;
        for (int i = 0; i < n; ++i) {
            // Planes of any scale: the library normalises them.
            const double scale = 0.5 + 2.0 * U(rng);
            planes.push_back(Plane{scale * randomUnit(rng), scale * (lo + (1.0 - lo) * U(rng))});
        }
        const Box box = Box::cube(Vector3d(0.1, -0.2, 0.05), 1.0 + U(rng));
        check(planes, box, rng, st, trial);
    }
    EXPECT_GT(st.solid, 200);
    EXPECT_GT(st.empty, 10);
    std::cout << "solid " << st.solid << ", empty " << st.empty << ", flat " << st.flat << "\n";
}

// A random convex polygon: hull of random points on a circle in a random
// plane through c.
Polygon3 randomPolygon(std::mt19937_64 &rng, const Vector3d &c) {
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const Vector3d n = randomUnit(rng);
    const Vector3d u = n.unitOrthogonal(), v = n.cross(u);
    const int k = 3 + static_cast<int>(U(rng) * 5);
    std::vector<double> ang;
    for (int i = 0; i < k; ++i) ang.push_back(6.283185307179586 * U(rng));
    std::sort(ang.begin(), ang.end());
    Polygon3 p;
    p.normal = n;
    const double r = 0.3 + 0.7 * U(rng);
    for (double a : ang) p.points.push_back(c + r * (std::cos(a) * u + std::sin(a) * v));
    return p;
}

TEST(Fuzz, RandomPrismIntersections) {
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    Stats st;
    const Box box = Box::cube(Vector3d::Zero(), 3.0);
    int trial = 0;
    while (trial < 150) {
        const int m = 2 + trial % 3;
        std::vector<Plane> planes;
        std::vector<ConvexPolytope> prisms;
        bool ok = true;
        for (int i = 0; i < m; ++i) {
            const Polygon3 poly = randomPolygon(rng, 0.4 * Vector3d(U(rng), U(rng), U(rng)));
            const Vector3d d = randomUnit(rng);
            if (std::abs(d.dot(poly.normal)) < 0.2) {
                ok = false;  // too oblique for the brute force's conditioning
                break;
            }
            // Skip polygons with very short edges (random angles too close).
            for (size_t k = 0; k < poly.points.size(); ++k)
                if ((poly.points[k] - poly.points[(k + 1) % poly.points.size()]).norm() < 1e-2) ok = false;
            if (!ok) break;
            const auto h = prismHalfspaces(poly, d, kTol);
            planes.insert(planes.end(), h.begin(), h.end());
            prisms.push_back(prism(poly, d, box, kTol));
        }
        if (!ok) continue;
        check(planes, box, rng, st, 1000 + trial);
        // Intersecting the prisms as polytopes gives the same set as
        // clipping the box by all their planes.
        const ConvexPolytope a = intersect(prisms);
        const ConvexPolytope b = ConvexPolytope::fromHalfspaces(planes, box, kTol);
        EXPECT_EQ(a.dimension(), b.dimension());
        EXPECT_NEAR(a.volume(), b.volume(), 1e-11);
        ++trial;
    }
    EXPECT_GT(st.solid, 40);
    EXPECT_GT(st.empty, 10);
    std::cout << "solid " << st.solid << ", empty " << st.empty << ", flat " << st.flat << "\n";
}

// Opposite plane pairs within eps of each other: always flat (dimension
// <= 2, on the plane), never a solid.
TEST(Fuzz, OppositePairsGiveFlatSets) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    for (int trial = 0; trial < 100; ++trial) {
        const Vector3d n = randomUnit(rng);
        const double b = 0.3 * U(rng);
        const double slack = 0.9e-9 * U(rng);
        std::vector<Plane> planes{Plane{n, b}, Plane{-n, -b + slack}};
        for (int i = 0; i < 5; ++i) planes.push_back(Plane{randomUnit(rng), 0.5 + 0.5 * std::abs(U(rng))});
        const ConvexPolytope p = ConvexPolytope::fromHalfspaces(planes, Box::cube(Vector3d::Zero(), 1.0), kTol);
        EXPECT_LE(p.dimension(), 2) << trial;
        EXPECT_EQ(p.volume(), 0.0);
        for (const auto &v : p.vertices()) EXPECT_LE(std::abs(n.dot(v) - b), 2e-9);
        if (p.dimension() == 2) {
            EXPECT_GT(p.area(), 0.0);
        }
    }
}

}  // namespace
}  // namespace fcg::geometry

namespace fcg::geometry {
namespace {

// Degenerate sets as the position stage makes them: normals from a small
// set (faces of a cube, an octahedron, a dodecahedron-like fan), offsets
// through lattice points, so many planes meet in one point or line or
// coincide, some nudged by less or more than eps. Volume must match the
// exact brute force within eps x area, the surface must stay closed, and
// nothing may throw.
TEST(Fuzz, DegeneratePlaneSets) {
    std::mt19937_64 rng(4242);
    std::uniform_int_distribution<int> pick(0, 1 << 30);
    std::vector<Vector3d> normals;
    for (int x = -1; x <= 1; ++x)
        for (int y = -1; y <= 1; ++y)
            for (int z = -1; z <= 1; ++z)
                if (x || y || z) normals.push_back(Vector3d(x, y, z).normalized());
    const double nudges[] = {0.0, 0.0, 0.0, 0.3e-9, -0.3e-9, 3e-9, -3e-9};
    int solid = 0;
    for (int trial = 0; trial < 300; ++trial) {
        SCOPED_TRACE(trial);
        std::vector<Plane> planes;
        const int n = 4 + pick(rng) % 12;
        for (int i = 0; i < n; ++i) {
            const Vector3d &nn = normals[pick(rng) % normals.size()];
            // Through a lattice point of spacing 1/4 near the origin.
            const Vector3d q = 0.25 * Vector3d(pick(rng) % 5 - 2, pick(rng) % 5 - 2, pick(rng) % 5 - 2);
            const double off = nn.dot(q) + 0.25 + nudges[pick(rng) % 7];
            planes.push_back(Plane{nn, off});
        }
        const Box box = Box::cube(Vector3d::Zero(), 1.0);
        ConvexPolytope p(kTol);
        ASSERT_NO_THROW(p = ConvexPolytope::fromHalfspaces(planes, box, kTol));
        if (p.dimension() == 3) {
            ++solid;
            EXPECT_TRUE(test::closedSurface(p));
            test::expectInside(p, planes, 2 * kTol.eps());
        }
        const std::vector<Vector3d> ref = test::bruteVertices(planes, box, 1e-12);
        double refVol = 0.0;
        Vector3d refC;
        if (ref.size() >= 4 && test::qhullVolumeCentroid(ref, refVol, refC)) {
            EXPECT_NEAR(p.volume(), refVol, 1e-7);
            if (refVol > 1e-3) test::expectNear(p.centroid(), refC, 1e-7);
        } else {
            EXPECT_LT(p.volume(), 1e-7);
        }
    }
    EXPECT_GT(solid, 100);
}

}  // namespace
}  // namespace fcg::geometry

namespace fcg::geometry {
namespace {

// Cuts aimed at the clipper's weak spots: planes within +-2 eps of a
// vertex, planes containing (nearly) an edge, planes within 1e-7 rad of a
// face's plane. These make needles and slivers a few eps wide, vertex
// merges, and faces that collapse. Whatever comes out must be a valid
// polytope: a closed surface, volume >= 0, centroid inside, every vertex
// inside every plane within a few eps; nothing may throw. (This test found
// the needle case that made the clipper fold a solid onto itself, and the
// triple-product volume going negative on needles.)
TEST(Fuzz, NearDegenerateCuts) {
    std::mt19937_64 rng(1);
    std::normal_distribution<double> N(0, 1);
    std::uniform_real_distribution<double> U(-1, 1);
    int clips = 0, flat = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        SCOPED_TRACE(trial);
        ConvexPolytope p = ConvexPolytope::fromBox(Box::cube(Vector3d::Zero(), 1.0), kTol);
        std::vector<Plane> planes;
        for (int k = 0; k < 25 && p.dimension() == 3; ++k) {
            Vector3d n = Vector3d(N(rng), N(rng), N(rng)).normalized();
            const auto &V = p.vertices();
            Vector3d v = V[rng() % V.size()];
            const int mode = trial % 3;
            if (mode == 1) {  // through two vertices: contains an edge or a diagonal
                const Vector3d w = V[rng() % V.size()];
                if ((w - v).norm() > 1e-6) {
                    const Vector3d e = (w - v).normalized();
                    n = (n - n.dot(e) * e).normalized();
                }
            } else if (mode == 2) {  // nearly a face's plane
                const Face &f = p.faces()[rng() % p.faces().size()];
                n = (f.plane.normal + 1e-7 * Vector3d(N(rng), N(rng), N(rng))).normalized();
                v = V[f.loop[0]];
            }
            const Plane pl{n, n.dot(v) + 2e-9 * U(rng) + (k % 4 == 0 ? 0.05 : 0.0)};
            planes.push_back(pl);
            ASSERT_NO_THROW(p = p.clipped(pl));
            ++clips;
            if (p.dimension() < 3) {
                ++flat;
                continue;
            }
            ASSERT_TRUE(test::closedSurface(p)) << "clip " << k;
            ASSERT_GE(p.volume(), 0.0);
            ASSERT_TRUE(p.contains(p.centroid())) << "clip " << k;
            for (const auto &x : p.vertices())
                for (const auto &q : planes) ASSERT_LE(q.distance(x), 3e-9);
        }
    }
    EXPECT_GT(clips, 40000);
    EXPECT_GT(flat, 1000);
}

}  // namespace
}  // namespace fcg::geometry
