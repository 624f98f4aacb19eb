// Small vector helpers on the unit sphere shared by the orientation stage.
// Angles are computed with atan2 rather than acos: acos loses half the digits
// near 0 and pi, and the spanning test and the inscribed-cone search compare
// angles to ~1e-12.
#pragma once

#include <array>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fcg::orientation {

using Vec3 = Eigen::Vector3d;
// The four inward unit face normals (or any four directions), finger order.
using Quad = std::array<Vec3, 4>;

// Angle in [0, pi] between two non-zero vectors.
inline double angle_between(const Vec3 &a, const Vec3 &b) {
    return std::atan2(a.cross(b).norm(), a.dot(b));
}

// A unit vector orthogonal to the unit vector n (deterministic choice).
inline Vec3 any_orthogonal(const Vec3 &n) {
    // Cross with the coordinate axis least aligned with n: never degenerate.
    Eigen::Index k;
    n.cwiseAbs().minCoeff(&k);
    return n.cross(Vec3::Unit(k)).normalized();
}

// The unit direction from unit n towards r within n's tangent plane, when r
// has a tangential part longer than min_length (else false, u untouched): how the
// stage's frames and tangent bases take their first axis from the set itself.
inline bool tangent_towards(const Vec3 &n, const Vec3 &r, Vec3 &u, double min_length = 1e-6) {
    const Vec3 t = r - r.dot(n) * n;
    if (!(t.norm() > min_length)) return false;
    u = t.normalized();
    return true;
}

// The point at angle t from unit n along the great circle towards unit
// tangent w (w orthogonal to n).
inline Vec3 geodesic(const Vec3 &n, const Vec3 &w, double t) {
    return std::cos(t) * n + std::sin(t) * w;
}

}  // namespace fcg::orientation
