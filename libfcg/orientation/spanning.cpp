#include "orientation/spanning.h"

#include <cmath>

#include "orientation/input.h"

namespace fcg::orientation {
namespace {

// Radius of the smallest cap centred at c that holds all four normals.
double cap_radius_at(const Quad &n, const Vec3 &c) {
    double r = 0.0;
    for (const Vec3 &v : n) r = std::max(r, angle_between(c, v));
    return r;
}

void consider(const Quad &n, const Vec3 &c, Cap &best) {
    const double r = cap_radius_at(n, c);
    if (r < best.radius) {
        best.radius = r;
        best.centre = c;
    }
}

// Directions shorter than this are not normalised: they come from coincident
// or antipodal normals, whose optimal cap is then found by another candidate.
constexpr double kTinyDirection = 1e-14;

}  // namespace

Cap smallest_enclosing_cap(const Quad &n) {
    Cap best;
    best.centre = n[0];
    best.radius = cap_radius_at(n, n[0]);
    for (int i = 1; i < 4; ++i) consider(n, n[i], best);
    // If all normals are +-n_0, every centre orthogonal to n_0 is optimal
    // (r* = pi/2) and the pair/triple constructions below all degenerate.
    consider(n, any_orthogonal(n[0]), best);
    for (int i = 0; i < 4; ++i) {
        for (int j = i + 1; j < 4; ++j) {
            const Vec3 mid = n[i] + n[j];
            const double len = mid.norm();
            if (len > kTinyDirection) {
                consider(n, mid / len, best);
                consider(n, -mid / len, best);
            }
            for (int k = j + 1; k < 4; ++k) {
                // The normal of the plane through the three tips is
                // equidistant (in angle) from all three on the sphere.
                const Vec3 cc = (n[j] - n[i]).cross(n[k] - n[i]);
                const double l = cc.norm();
                if (l > kTinyDirection) {
                    consider(n, cc / l, best);
                    consider(n, -cc / l, best);
                }
            }
        }
    }
    return best;
}

SpanningTest spanning_test_unchecked(const Quad &n, double alpha) {
    SpanningTest t;
    t.alpha = alpha;
    t.cap = smallest_enclosing_cap(n);
    t.r_star = t.cap.radius;
    t.margin = t.r_star - (M_PI / 2 - alpha);
    t.spans = t.margin > 0.0;
    return t;
}

SpanningTest exact_spanning_test(const Quad &normals, double mu) {
    const double alpha = friction_half_angle(mu);
    return spanning_test_unchecked(validated_normals(normals), alpha);
}

}  // namespace fcg::orientation
