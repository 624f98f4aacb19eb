// Infinite prisms of convex polygons: D_i = {x : x - t d in A_i for some
// real t} (ALGORITHM.md section 2: a line of action is a full line, so the
// sweep goes both ways).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "geometry/polytope.h"
#include "geometry/tolerance.h"
#include "geometry/types.h"

namespace fcg::geometry {

// A convex polygon in 3-D: a counter-clockwise loop of points about `normal`
// (any length, not necessarily unit), all in one plane.
struct Polygon3 {
    std::vector<Eigen::Vector3d> points;
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

// The polygon after checking, with consecutive points closer than eps merged
// and a unit normal. Throws fcg::Error (FCG_E_NON_FINITE for NaN/inf, else
// FCG_E_INVALID_ARGUMENT) with a message naming the problem: zero normal;
// fewer than 3 distinct points; a point farther than tol.planarity() from the
// polygon's plane ("not planar"); a clockwise loop; a right turn by more than
// eps ("not convex"); total turning other than one full turn (degenerate,
// or a star that winds twice). Points within eps of the line through their
// neighbours are accepted.
Polygon3 validatePolygon(const Polygon3 &polygon, const Tolerance &tol);
Polygon3 validatePolygon(Polygon3 &&polygon, const Tolerance &tol);  // the same, reusing its points
// The same for points already merged as above (every point, the first after
// the last included, more than eps from the one before it: what the merge
// leaves), which are then taken as they are. The search's shrunk pieces come
// merged, and merging again cost a square root per point.
Polygon3 validateMergedPolygon(Polygon3 &&polygon, const Tolerance &tol);

// One slab plane per polygon edge: the plane through the edge that contains
// d, oriented outward. d must make an angle of at least tol.angle() with the
// polygon's plane (else fcg::Error "parallel").
std::vector<Plane> prismHalfspaces(const Polygon3 &polygon, const Eigen::Vector3d &d, const Tolerance &tol);

// The prism clipped to `box`, which bounds it (use a box a few times the
// object's size).
ConvexPolytope prism(const Polygon3 &polygon, const Eigen::Vector3d &d, const Box &box, const Tolerance &tol);

}  // namespace fcg::geometry
