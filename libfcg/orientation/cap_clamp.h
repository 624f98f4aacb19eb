// Clamping a direction into a cap around another, as the inradius moves of
// the representative directions do thousands of times per face set.
#pragma once

#include "orientation/sphere.h"

namespace fcg::orientation {

// Keeps p within `cap` of n (clamps along the great circle through n). The
// angle test is decided on the tangent first, and atan2 (a tenth of a whole
// plan's time when it was always called) only where the two tests are
// within rounding of each other, so the result is the atan2 test's.
class CapClamp {
public:
    explicit CapClamp(double cap)
        : cap_(cap), cos_(std::cos(cap)), sin_(std::sin(cap)), tan_(cap < 1.5 ? std::tan(cap) : -1.0) {}

    Vec3 operator()(const Vec3 &n, const Vec3 &p) const {
        if (tan_ > 0.0) {
            // For cap < pi/2: angle(n, p) <= cap iff n.p > 0 and
            // |n x p| <= tan(cap) n.p. A relative 1e-12 is far above the
            // few ulps atan2 and tan may differ by.
            const double s = n.cross(p).norm(), c = n.dot(p);
            if (c > 0.0) {
                if (s < tan_ * c * (1 - 1e-12)) return p.normalized();
                if (s > tan_ * c * (1 + 1e-12)) return outside(n, p);
            } else if (c < 0.0 || s > 0.0) {
                return outside(n, p);  // at least pi/2 away
            }  // p = 0: atan2(0, 0) = 0 decides, as it always did
        }
        if (angle_between(n, p) <= cap_) return p.normalized();
        return outside(n, p);
    }

private:
    Vec3 outside(const Vec3 &n, const Vec3 &p) const {
        Vec3 w = p - p.dot(n) * n;
        if (w.norm() < 1e-15) return n;  // p = -n: no preferred side
        w.normalize();
        return cos_ * n + sin_ * w;
    }
    double cap_, cos_, sin_, tan_;
};

}  // namespace fcg::orientation
