// The boundary of a face: the loops of triangle edges whose other triangle
// belongs to another face, traced with the face on their left (seen from
// outside), so outer loops run counter-clockwise and holes clockwise.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/triangle_mesh.h"
#include "polyhedron/face_merge.h"

namespace fcg::polyhedron {

// Loops as vertex ids of the surface.
std::vector<std::vector<uint32_t>> boundary_loops(const mesh::TriangleMesh &surface,
                                                  const TriangleRegion &region);

}  // namespace fcg::polyhedron
