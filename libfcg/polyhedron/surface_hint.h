// Why a surface that the file holds closed came out open or not manifold:
// libfcg's own steps before the check can do that to a very thin part or to
// a part far from its file's origin, and the message should say so rather
// than blame the file.
#pragma once

#include <string>

#include "mesh/surface_repair.h"
#include "mesh/triangle_mesh.h"

namespace fcg::polyhedron {

struct SurfaceSteps {
    const mesh::TriangleMesh *input = nullptr;   // as read
    std::size_t welded_vertices = 0;             // distinct corners after welding
    double weld_distance = 0;                    // absolute
    double weld_tolerance = 0;                   // relative, as the caller gave it
    double diagonal = 0;
    double largest_coordinate = 0;
    bool floats = false;                         // every coordinate a float
    std::size_t degenerate_triangles = 0;        // dropped before the check
};

// "" or "; ..." sentences to append to the open/non-manifold message.
std::string surface_hint(const SurfaceSteps &s);

}  // namespace fcg::polyhedron
