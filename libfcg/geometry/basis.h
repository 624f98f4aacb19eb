// A deterministic orthonormal frame (u, v, n) for the plane normal to a
// direction, so that two projections along the same direction use the same
// 2-D coordinates bit for bit.
#pragma once

#include <Eigen/Geometry>  // Core plus cross products

namespace fcg::geometry {

struct PlaneBasis {
    Eigen::Vector3d u, v, n;  // right-handed: u x v = n, all unit

    Eigen::Vector2d project(const Eigen::Vector3d &x) const { return {u.dot(x), v.dot(x)}; }
    // The direction in 3-D of a 2-D vector.
    Eigen::Vector3d lift(const Eigen::Vector2d &y) const { return y.x() * u + y.y() * v; }
};

// n = dir / |dir| (throws fcg::Error on a zero or non-finite dir); u is n
// crossed with the coordinate axis least aligned with n (the first such axis
// on ties), normalised; v = n x u. The frame depends on the sign of dir.
PlaneBasis basisNormalTo(const Eigen::Vector3d &dir);

}  // namespace fcg::geometry
