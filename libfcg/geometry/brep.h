// Internal: the mutable boundary representation the clipper works on, and the
// low-level steps that build it. Not part of the layer's public API (use
// polytope.h); kept in a header so clip.cpp, flat.cpp and polytope.cpp can
// share it.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "geometry/polytope.h"

namespace fcg::geometry::detail {

// Same meaning as the fields of ConvexPolytope (dim -1 .. 3).
struct Brep {
    int dim = -1;
    std::vector<Eigen::Vector3d> verts;
    std::vector<Face> faces;
};

// Reverses `loop` when it runs clockwise about `normal` (by its Newell
// normal over `verts`), so that it is counter-clockwise seen from outside.
void orientLoop(const std::vector<Eigen::Vector3d> &verts, IndexLoop &loop, const Eigen::Vector3d &normal);

// The box as a 3-D B-rep: 8 vertices (index bit k set = hi along axis k),
// 6 quadrilateral faces.
Brep boxBrep(const Box &box);

// brep ∩ {plane.distance(x) <= 0}, in place; plane must have a unit normal.
// A plane that leaves every vertex within eps inside changes nothing.
void clipBrepInPlace(Brep &brep, const Plane &plane, double eps);

// The convex hull of points known to be flat (affine dimension <= 2 within
// eps) as a B-rep of dimension -1 (no points) .. 2. With `normal` (unit) the
// points are taken to lie in a plane with that normal; without it the plane
// is found from the points. The polygon's vertices keep their original
// coordinates (no projection onto the plane).
Brep flatBrep(const std::vector<Eigen::Vector3d> &points, const Eigen::Vector3d *normal, double eps);

// The affine dimension (0..3) of a point set within eps, found by the
// farthest-point rule, with the frame it found: origin, direction u (dim >= 1)
// and unit normal n of the plane (dim >= 2). Non-empty input only.
struct AffineFrame {
    int dim = 0;
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    Eigen::Vector3d u = Eigen::Vector3d::UnitX();
    Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
};
AffineFrame affineFrame(const std::vector<Eigen::Vector3d> &points, double eps);

}  // namespace fcg::geometry::detail
