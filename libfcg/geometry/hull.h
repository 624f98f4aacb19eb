// Convex hull of a point set as a ConvexPolytope (C_D = conv of two
// polytopes' vertex sets, ALGORITHM.md section 3).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "geometry/polytope.h"

namespace fcg::geometry {

// conv(points). Points closer than eps are merged first (the first one
// survives). Flat sets (affine dimension < 3 within about 2 eps) give the
// point, segment or polygon directly; solid sets use Qhull (reentrant
// libqhull_r): the vertices are input points bit for bit, the faces Qhull's
// facets (coplanar triangles merged at Qhull's precision) as
// counter-clockwise loops with Qhull's unit outward normals. Empty input
// gives the empty polytope; a NaN or infinite coordinate throws
// FCG_E_NON_FINITE; a Qhull failure throws FCG_E_INTERNAL with its message.
ConvexPolytope convexHull(const std::vector<Eigen::Vector3d> &points, const Tolerance &tol);

// The points without those closer than eps to an earlier survivor (the
// first one survives): how convexHull() and hullMeasure() merge, and how
// the clipper merges vertices.
std::vector<Eigen::Vector3d> mergeClosePoints(const std::vector<Eigen::Vector3d> &points, double eps);

// conv(a ∪ b) of two polytopes' vertex sets, with the looser tolerance.
ConvexPolytope convexHull(const ConvexPolytope &a, const ConvexPolytope &b);

}  // namespace fcg::geometry
