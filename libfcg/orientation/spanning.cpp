#include "orientation/spanning.h"

#include <algorithm>
#include <cmath>

#include "orientation/input.h"

namespace fcg::orientation {
namespace {

// Candidates are ranked by the cosine of their radius, min_i c.n_i (cheap;
// larger is better); only the winner's radius is computed as an angle, with
// atan2, so r* keeps full precision near pi/2 where the decision is made.
double cap_cosine_at(const Quad &n, const Vec3 &c) {
    double lo = 2.0;
    for (const Vec3 &v : n) lo = std::min(lo, c.dot(v));
    return lo;
}

struct Best {
    Vec3 centre;
    double cosine = -INFINITY;
};

// Candidates within this of the best so far are ties, kept by the first:
// symmetric sets have several equal caps, and rounding must not pick one.
constexpr double kTie = 1e-9;

void consider(const Quad &n, const Vec3 &c, Best &best) {
    const double cs = cap_cosine_at(n, c);
    if (cs > best.cosine + kTie) {
        best.cosine = cs;
        best.centre = c;
    }
}

// Directions shorter than this are not normalised: they come from coincident
// or antipodal normals, whose optimal cap is then found by another candidate.
constexpr double kTinyDirection = 1e-14;

}  // namespace

Cap smallest_enclosing_cap(const Quad &n) {
    Best best;
    for (int i = 0; i < 4; ++i) consider(n, n[i], best);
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
    // If all normals are +-n_0, every centre orthogonal to n_0 is optimal
    // (r* = pi/2) and the pair/triple constructions above all degenerate.
    // Last, so that it never wins a tie against the candidates above, which
    // depend only on the normals (this one on any_orthogonal's axis rule).
    consider(n, any_orthogonal(n[0]), best);
    Cap cap;
    cap.centre = best.centre;
    for (const Vec3 &v : n) cap.radius = std::max(cap.radius, angle_between(cap.centre, v));
    return cap;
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
