// The fast kernels of the inradius moves give exactly what the formulas
// they replaced gave: MovedVertexDistances (and its early exit) and
// sorted_facet_distances against the original facet-distance code, CapClamp
// against the original atan2 clamp. Including the cases where rounding
// decides: flat quads, coincident vertices, points at the cap's rim and at
// the edges of CapClamp's fast-test band.
#include <gtest/gtest.h>

#include <algorithm>

#include "orientation/cap_clamp.h"
#include "orientation/tetra.h"
#include "random_sets.h"

namespace fcg::orientation {
namespace {

// The original sorted_facet_distances (before the kernels), kept as the
// reference: normal flipped before the dot product, std::sort. `flat`
// reports whether its flat rule fired. Its one later change: a facet with a
// cross product below 1e-12 has no plane (tetra.cpp kNoPlane), not only an
// exactly zero one.
std::array<double, 4> original_distances(const Quad &p, bool &flat) {
    std::array<double, 4> dist{};
    flat = false;
    for (int j = 0; j < 4; ++j) {
        const Vec3 a = p[(j + 1) % 4], b = p[(j + 2) % 4], c = p[(j + 3) % 4];
        Vec3 nrm = (b - a).cross(c - a);
        const double len = nrm.norm();
        if (!(len >= 1e-12)) {
            flat = true;
            dist[j] = 0.0;
            continue;
        }
        nrm /= len;
        const double height = nrm.dot(p[j] - a);
        if (std::abs(height) < 1e-13) flat = true;
        if (height > 0) nrm = -nrm;
        dist[j] = nrm.dot(a);
    }
    if (flat)
        for (double &d : dist) d = -std::abs(d);
    std::sort(dist.begin(), dist.end());
    return dist;
}

// The original clamp: the angle by atan2, then the point on the rim.
Vec3 original_clamp(const Vec3 &n, double cap, const Vec3 &p) {
    if (angle_between(n, p) <= cap) return p.normalized();
    Vec3 w = p - p.dot(n) * n;
    if (w.norm() < 1e-15) return n;
    w.normalize();
    return std::cos(cap) * n + std::sin(cap) * w;
}

// EXPECT_EQ on doubles: equal values, so +0 and -0 count as the same (the
// sign of an exact zero may differ; nothing compares it).
void expect_same(const std::array<double, 4> &a, const std::array<double, 4> &b, const char *what, int s) {
    for (int k = 0; k < 4; ++k) EXPECT_EQ(a[k], b[k]) << what << " set " << s << " k " << k;
}

TEST(SearchKernels, FacetDistancesAreTheOriginalOnes) {
    testing::Rng rng(2024);
    int flat_moves = 0, early_exits = 0, compared = 0;
    for (int s = 0; s < 4000; ++s) {
        Quad base;
        for (Vec3 &v : base) v = rng.direction();
        const int i = static_cast<int>(rng.next() % 4);  // the moved vertex
        // A third of the bases flat (all four in one plane through 0, as
        // the cube's side normals); one in ten with two coincident vertices,
        // the moved one or two of the fixed facet's; one in ten with two
        // equal up to rounding (a rotated copy of two equal tips).
        Vec3 axis = rng.direction();
        const bool coplanar = s % 3 == 1;
        if (coplanar)
            for (Vec3 &v : base) v = (v - v.dot(axis) * axis).normalized();
        if (s % 10 == 3) base[(i + 1) % 4] = base[(i + 2) % 4];
        if (s % 10 == 7) base[i] = base[(i + 3) % 4];
        if (s % 10 == 9) base[(i + 1) % 4] = (base[(i + 3) % 4] + 1e-15 * rng.direction()).normalized();
        bool flat = false;
        expect_same(sorted_facet_distances(base), original_distances(base, flat), "sorted", s);
        const MovedVertexDistances moved(base, i);
        for (int k = 0; k < 8; ++k) {
            Quad q = base;
            if (k < 4) {  // small moves, as the search's
                q[i] = (base[i] + rng.direction() * 1e-3).normalized();
            } else if (k < 6) {  // large ones
                q[i] = (base[i] + rng.direction() * 0.5).normalized();
            } else if (k == 6) {  // within the plane of a flat base
                const Vec3 d = rng.direction();
                q[i] = (base[i] + 0.1 * (d - d.dot(axis) * axis)).normalized();
            } else {  // onto a vertex of the fixed facet
                q[i] = base[(i + 1) % 4];
            }
            const std::array<double, 4> want = original_distances(q, flat);
            if (flat) ++flat_moves;
            expect_same(sorted_facet_distances(q), want, "sorted", s);
            expect_same(moved(q), want, "moved", s);
            ++compared;
            // The early exit: false only when the smallest distance is
            // below the limit, otherwise exactly the distances.
            for (double limit : {want[0] - 1e-9, want[0], want[0] + 1e-9, want[1], want[3] + 1.0}) {
                std::array<double, 4> d{};
                if (moved.none_below(q, limit, d)) {
                    expect_same(d, want, "none_below", s);
                } else {
                    EXPECT_LT(want[0], limit) << "set " << s;
                    ++early_exits;
                }
            }
        }
    }
    EXPECT_EQ(compared, 32000);
    // Flat moves: the in-plane ones on flat bases (~1300) and the
    // coincident ones (4000); an exit on most limits above the minimum.
    EXPECT_GT(flat_moves, 5000) << "the flat rule must be exercised";
    EXPECT_GT(early_exits, 30000) << "the early exit must be exercised";
}

TEST(SearchKernels, CapClampIsTheOriginalClamp) {
    testing::Rng rng(77);
    for (double cap : {1e-4, 0.05, 0.2, 0.4, 1.2, 1.49, 1.5, 1.55}) {
        const CapClamp clamp(cap);
        for (int s = 0; s < 4000; ++s) {
            const Vec3 n = rng.direction();
            const double phi = rng.uniform(0, 2 * M_PI);
            Vec3 p;
            switch (s % 5) {
            case 0:  // on the rim, exactly or to within rounding: the atan2 fallback decides
                p = testing::Rng::at(n, s % 2 ? cap : cap * (1 + (rng.uniform() - 0.5) * 1e-13), phi);
                break;
            case 1: {  // at the edges of the fast test's band (relative 1e-12 in tan)
                static const double kRel[] = {-5e-12, -2e-12, -1.1e-12, -0.9e-12, 0.9e-12, 1.1e-12, 2e-12, 5e-12};
                const double rel = kRel[(s / 5) % 8];
                p = cap < M_PI / 2 ? testing::Rng::at(n, std::atan(std::tan(cap) * (1 + rel)), phi)
                                   : testing::Rng::at(n, cap * (1 + rel), phi);
                break;
            }
            case 2:  // anywhere
                p = testing::Rng::at(n, rng.uniform(0, M_PI), phi);
                break;
            case 3:  // opposite: no preferred side
                p = -n + rng.direction() * 1e-17;
                break;
            default:  // off the unit sphere, as the search's sums are by rounding
                p = testing::Rng::at(n, rng.uniform(0, 2 * cap), phi) * (1 + (rng.uniform() - 0.5) * 1e-15);
            }
            const Vec3 a = clamp(n, p), b = original_clamp(n, cap, p);
            EXPECT_EQ(a, b) << "cap " << cap << " set " << s;
        }
    }
}

}  // namespace
}  // namespace fcg::orientation
