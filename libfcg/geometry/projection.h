// Orthogonal projection of a polytope along a direction, and the sweep of a
// polytope along a direction (ALGORITHM.md section 2: D' and D'' are the
// pair-intersections swept along +-n_I, and D' ∩ D'' is non-empty iff the
// projections of the pair-intersections on the plane normal to n_I overlap).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "geometry/basis.h"
#include "geometry/polygon2.h"
#include "geometry/polytope.h"

namespace fcg::geometry {

struct Projection {
    PlaneBasis basis;        // basisNormalTo(dir): equal dirs give equal bases
    ConvexPolygon2 polygon;  // in (basis.u, basis.v) coordinates
};

// The convex hull of the projected vertices, with the polytope's tolerance.
// Empty polytope -> empty polygon. Throws on a zero or non-finite dir.
Projection project(const ConvexPolytope &p, const Eigen::Vector3d &dir);

// Overlap of the projections of a and b along dir (same basis for both).
Overlap overlapAlong(const ConvexPolytope &a, const ConvexPolytope &b, const Eigen::Vector3d &dir);

// The sweep {x : x - t dir in p, t real} as half-spaces: one plane parallel
// to dir per edge of the projection (a degenerate projection is pinned by
// opposite pairs; an empty polytope gives contradictory planes).
std::vector<Plane> sweepHalfspaces(const ConvexPolytope &p, const Eigen::Vector3d &dir);
// The same from a projection already made (project(p, dir)).
std::vector<Plane> sweepHalfspaces(const Projection &projection);

// The sweep clipped to `box`, with the polytope's tolerance.
ConvexPolytope sweep(const ConvexPolytope &p, const Eigen::Vector3d &dir, const Box &box);

}  // namespace fcg::geometry
