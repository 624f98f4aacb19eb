// Volume and centroid of a closed, consistently wound triangle surface by the
// divergence theorem: the sum of signed tetrahedra from a reference point.
// The reference is a vertex of the surface, so a body far from the origin
// keeps its precision.
#pragma once

#include <vector>

#include "mesh/triangle_mesh.h"

namespace fcg::mesh {

struct MassProperties {
    double volume = 0;               // positive when the triangles wind outward
    Eigen::Vector3d centroid{0, 0, 0};
};

MassProperties mass_properties(const std::vector<Eigen::Vector3d> &vertices,
                               const std::vector<Triangle> &triangles);

}  // namespace fcg::mesh
