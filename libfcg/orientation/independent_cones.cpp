#include "orientation/independent_cones.h"

#include "orientation/tetra.h"

namespace fcg::orientation {

IndependentCones independent_cones(const Quad &n, double alpha, const Quad &n_star) {
    const std::array<Vec3, 4> m = outward_facet_normals(n_star);
    IndependentCones out;
    for (int i = 0; i < 4; ++i) {
        int k = 0;
        for (int j = 0; j < 4; ++j) {
            if (j != i) out.planes[i][k++] = m[j];
        }
        out.cones[i] = largest_inscribed_cone(n[i], alpha, out.planes[i]);
    }
    return out;
}

}  // namespace fcg::orientation
