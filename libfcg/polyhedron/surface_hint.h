// Why a surface that the file holds closed came out open or not manifold:
// libfcg's own steps before the check can do that to a very thin part or to
// a part far from its file's origin, and the message should say so rather
// than blame the file.
#pragma once

#include <cstddef>
#include <string>

namespace fcg::polyhedron {

struct SurfaceSteps {
    bool weld_broke_it = false;                  // the same mesh unwelded passes the check
    double weld_distance = 0;                    // absolute
    double weld_tolerance = 0;                   // relative, as the caller gave it
    double diagonal = 0;
    double largest_coordinate = 0;
    bool floats = false;                         // read through assimp's 32-bit floats
    std::size_t degenerate_triangles = 0;        // dropped before the check
};

// "" or "; ..." sentences to append to the open/non-manifold message.
std::string surface_hint(const SurfaceSteps &s);

}  // namespace fcg::polyhedron
