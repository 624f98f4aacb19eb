// The largest cone inside C*_i = T_i ∩ C_i, by exact enumeration, against an
// independent reference: bisection on beta with an exact feasibility test
// (do the caps cap(n, alpha - beta) and cap(m_j, pi/2 - beta) intersect?).
#include <gtest/gtest.h>

#include <vector>

#include "orientation/inscribed_cone.h"
#include "orientation/orientation.h"
#include "random_sets.h"

namespace fcg::orientation {
namespace {

struct SphCap {
    Vec3 c;
    double cos_r;  // u is inside iff c.u >= cos_r
};

// Do the caps have a common point? Their intersection, if not empty, holds
// a cap centre or a point where two cap boundaries cross.
bool caps_intersect(const std::vector<SphCap> &caps) {
    const double slack = 1e-13;
    auto inside_all = [&](const Vec3 &u) {
        for (const SphCap &k : caps) {
            if (k.c.dot(u) < k.cos_r - slack) return false;
        }
        return true;
    };
    for (const SphCap &k : caps) {
        if (inside_all(k.c)) return true;
    }
    for (size_t a = 0; a < caps.size(); ++a) {
        for (size_t b = a + 1; b < caps.size(); ++b) {
            const Vec3 &p = caps[a].c, &q = caps[b].c;
            const double g = p.dot(q);
            const Vec3 e = p.cross(q);
            const double e2 = e.squaredNorm();
            if (e2 < 1e-24) continue;
            // u = x p + y q + z e with p.u = cos_ra, q.u = cos_rb, |u| = 1.
            const double det = 1 - g * g;
            const double x = (caps[a].cos_r - g * caps[b].cos_r) / det;
            const double y = (caps[b].cos_r - g * caps[a].cos_r) / det;
            const Vec3 base = x * p + y * q;
            const double z2 = (1 - base.squaredNorm()) / e2;
            if (z2 < 0) continue;
            const double z = std::sqrt(z2);
            if (inside_all(base + z * e) || inside_all(base - z * e)) return true;
        }
    }
    return false;
}

double reference_beta(const Vec3 &n, double alpha, const std::array<Vec3, 3> &m) {
    auto feasible = [&](double beta) {
        std::vector<SphCap> caps{{n, std::cos(alpha - beta)}};
        for (const Vec3 &mj : m) caps.push_back({mj, std::sin(beta)});
        return caps_intersect(caps);
    };
    double lo = 0.0, hi = alpha;
    if (!feasible(lo)) return -1.0;
    for (int it = 0; it < 80; ++it) {
        const double mid = 0.5 * (lo + hi);
        (feasible(mid) ? lo : hi) = mid;
    }
    return lo;
}

void expect_matches_reference(const Vec3 &n, double alpha, const std::array<Vec3, 3> &m, int &compared) {
    const CircularCone cone = largest_inscribed_cone(n, alpha, m);
    const double ref = reference_beta(n, alpha, m);
    if (ref < 0) return;  // region without interior: nothing to compare
    ++compared;
    EXPECT_NEAR(cone.half_angle, ref, 1e-10) << "alpha " << alpha;
    // The returned cone really is inside: its own slacks give beta.
    EXPECT_NEAR(inscribed_half_angle(n, alpha, m, cone.axis), cone.half_angle, 1e-15);
    EXPECT_NEAR(cone.axis.norm(), 1.0, 1e-14);
}

TEST(InscribedCone, MatchesBisectionReferenceOnRandomRegions) {
    testing::Rng rng(11);
    int compared = 0;
    for (int s = 0; s < 3000; ++s) {
        // A random trihedral cone around a random direction, and a friction
        // cone whose axis is near it: all tangency configurations occur.
        const Vec3 centre = rng.direction();
        std::array<Vec3, 3> m;
        for (Vec3 &mj : m) mj = testing::Rng::at(centre, rng.uniform(0.3, 1.5), rng.uniform(0, 2 * M_PI));
        const double alpha = rng.uniform(0.02, 1.3);
        const Vec3 n = rng.in_cap(centre, rng.uniform(0.0, 0.8));
        expect_matches_reference(n, alpha, m, compared);
    }
    EXPECT_GT(compared, 1500);
}

TEST(InscribedCone, MatchesReferenceOnPipelineRegions) {
    testing::Rng rng(12);
    int compared = 0;
    for (double mu : {0.1, 0.3, 1.0}) {
        for (int s = 0; s < 400; ++s) {
            const Quad n = testing::near_hemisphere_set(rng, std::atan(mu));
            const OrientationResult r = evaluate_orientation(n, mu);
            if (!r.accepted) continue;
            for (int i = 0; i < 4; ++i) {
                expect_matches_reference(n[i], r.alpha, r.t_planes[i], compared);
                // The stage computes in the set's own frame; T_i comes back rotated, so to rounding.
                EXPECT_NEAR(r.beta[i], largest_inscribed_cone(n[i], r.alpha, r.t_planes[i]).half_angle, 1e-12);
            }
        }
    }
    EXPECT_GT(compared, 1000);
}

TEST(InscribedCone, WholeFrictionConeInsideT) {
    // T = the positive octant around (1,1,1); a thin cone on its axis fits whole.
    const std::array<Vec3, 3> m{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
    const Vec3 n = Vec3(1, 1, 1).normalized();
    const CircularCone c = largest_inscribed_cone(n, 0.1, m);
    EXPECT_NEAR(c.half_angle, 0.1, 1e-15);
    EXPECT_NEAR((c.axis - n).norm(), 0.0, 1e-15);
    // A wide friction cone: T limits; the octant's in-cone has sin(beta) = 1/sqrt(3).
    const CircularCone w = largest_inscribed_cone(n, 1.2, m);
    EXPECT_NEAR(w.half_angle, std::asin(1 / std::sqrt(3.0)), 1e-14);
}

TEST(InscribedCone, FrictionConeCutByOnePlane) {
    // n at 0.05 rad from the plane x = 0 (inside x >= 0), far from the others:
    // the cone slides away from the plane, beta = (alpha + phi) / 2.
    const double phi = 0.05, alpha = 0.3;
    const Vec3 n(std::sin(phi), 0, std::cos(phi));
    const std::array<Vec3, 3> m{Vec3::UnitX(), Vec3(0, 1, 1).normalized(), Vec3(0, -1, 1).normalized()};
    const CircularCone c = largest_inscribed_cone(n, alpha, m);
    EXPECT_NEAR(c.half_angle, 0.5 * (alpha + phi), 1e-14);
    EXPECT_NEAR(std::asin(c.axis.x()), c.half_angle, 1e-14);
}

}  // namespace
}  // namespace fcg::orientation
