// Faces from triangles: maximal edge-connected sets of coplanar triangles.
#pragma once

#include <cstdint>
#include <vector>

#include "common/inline_vector.h"
#include "mesh/triangle_mesh.h"

namespace fcg::polyhedron {

struct TriangleRegion {
    // Indices into the surface's triangles, ascending: inline for up to
    // four (a scan's faces are single triangles).
    InlineVector<uint32_t, 4> triangles;
    Eigen::Vector3d outward_normal;   // area-weighted, unit
    Eigen::Vector3d point;            // area-weighted centroid, on the plane
    double area = 0;
};

// Region growing from the largest unassigned triangle. A neighbour joins when
// its normal is within `angle_tol` radians of the seed's and its corners lie
// within `distance_tol` of the seed's plane; judging against the seed (not the
// growing region) stops a finely tessellated curve from merging by drift.
// `vertex_rounding` is how far the coordinates may be off by rounding (a
// float's half unit in the last place of the largest coordinate): the
// normal of a thin triangle tilts by up to sqrt(3) vertex_rounding times
// the sum of 1 / its heights, and that much for it and for the seed, at most
// 0.01 rad in all, is added to `angle_tol` (the corners must still lie
// within distance_tol of the plane). The surface must be
// closed and manifold (every edge in two triangles).
std::vector<TriangleRegion> merge_coplanar(const mesh::TriangleMesh &surface, double angle_tol,
                                           double distance_tol, double vertex_rounding = 0);

}  // namespace fcg::polyhedron
