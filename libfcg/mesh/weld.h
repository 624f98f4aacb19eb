// Welding: vertices closer than a tolerance become one, so triangles that
// touch in space share indices. STL stores every triangle's corners apart,
// and assimp's own join only merges vertices whose normals also agree.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace fcg::mesh {

struct WeldResult {
    TriangleMesh mesh;            // only referenced vertices, in first-use order
    std::size_t input_vertices = 0;
};

// tolerance is an absolute length (0: exact duplicates only). Deterministic:
// the first vertex (in index order) of a cluster is its representative.
// Throws FCG_E_NON_FINITE for a NaN/inf coordinate in a used vertex and
// FCG_E_INVALID_ARGUMENT for an index out of range.
WeldResult weld_vertices(const TriangleMesh &input, double tolerance);

}  // namespace fcg::mesh
