// From a welded triangle soup to one closed, consistently outward-wound body:
// drops degenerate triangles, rejects open and non-manifold surfaces, repairs
// winding, flips inside-out bodies, and applies the disconnected-bodies policy.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace fcg::mesh {

enum class BodiesPolicy { kKeepLargest, kReject };

struct RepairReport {
    std::size_t degenerate_triangles = 0;
    std::size_t reoriented_triangles = 0;
    bool inside_out = false;
    std::size_t bodies_found = 0;
    std::size_t bodies_dropped = 0;
    std::size_t dropped_triangles = 0;  // in bodies not kept
    std::vector<std::string> warnings;
};

struct Surface {
    TriangleMesh mesh;                  // the kept body, wound outward; unused vertices removed
    std::vector<uint32_t> triangle_ids; // input id of each kept triangle
    double volume = 0;
    Eigen::Vector3d centroid{0, 0, 0};
    // The kept body's size: length_scale when the mesh was one piece, else
    // the diagonal of the body's own bounding box.
    double length_scale = 0;
};

// `length_scale` (the bounding-box diagonal) sets the degenerate-area
// threshold; a mesh in several vertex-connected pieces has its triangles
// judged against the largest piece's diagonal instead. Throws
// fcg::Error (FCG_E_OPEN_MESH, FCG_E_NON_MANIFOLD, FCG_E_NON_ORIENTABLE,
// FCG_E_MULTIPLE_BODIES, FCG_E_DEGENERATE).
Surface repair_surface(const TriangleMesh &welded, double length_scale, BodiesPolicy policy,
                       RepairReport &report);

}  // namespace fcg::mesh
