// The paper's Proposition 1 (section 4.1), implemented as the paper states
// it. It is NOT used to select sets: ALGORITHM.md found it sufficient but not
// necessary, and the tests measure that against the exact test
// (spanning.h). Kept so that the claim stays checkable.
#pragma once

#include "orientation/sphere.h"

namespace fcg::orientation {

struct Proposition1 {
    // 0 in int conv(n): the paper's first criterion already accepts the set;
    // Proposition 1 is stated only for the other sets. accepted is true.
    bool origin_in_hull = false;
    bool accepted = false;
    // Pi_l: the plane holding a facet of conv(n_1..n_4) closest to the origin
    // (literal reading: smallest distance, whichever side the origin is on).
    Vec3 plane_normal = Vec3::UnitZ();  // unit, oriented towards the tips on Pi_l
    std::array<int, 3> defining{{0, 1, 2}};  // the normals whose tips span Pi_l
    double phi = 0.0;  // angle between Pi_l and each defining n_i = asin(dist)
    // Boundary rays v_il, v_ir of Pi'_l ∩ C_i for every cone that meets
    // Pi'_l (Pi'_l: the parallel plane through the origin); a tangent cone
    // gives v_il = v_ir.
    int ray_count = 0;
    std::array<Vec3, 8> rays;
    // Largest angular gap between consecutive rays around the plane normal:
    // 0 is in the 2-D interior of conv(rays) iff it is < pi.
    double max_gap = 2 * M_PI;
};

// Validates its input like the other entry points.
Proposition1 proposition1(const Quad &normals, double mu);

}  // namespace fcg::orientation
