// The orientation stage for one set of four faces: everything the position
// stage and the quality measure need, in one call. Pure function of its
// arguments: no global state, thread-safe, deterministic.
#pragma once

#include <string>

#include "orientation/independent_cones.h"
#include "orientation/representative.h"
#include "orientation/spanning.h"

namespace fcg::orientation {

struct OrientationResult {
    bool accepted = false;
    std::string reason;  // why not, when !accepted; empty otherwise
    double alpha = 0.0;  // atan(mu)
    double r_star = 0.0; // smallest-cap radius of n_1..n_4 (see spanning.h)
    Vec3 cap_centre = Vec3::UnitZ();
    double margin = 0.0; // r* - (pi/2 - alpha); > 0 iff the cones span R^3
    NStarPath path = NStarPath::kNotSpanning;
    Quad n_star;                 // representative directions (when accepted)
    double n_star_inradius = 0.0;
    std::array<std::array<Vec3, 3>, 4> t_planes;  // T_i = {x : t_planes[i][k] . x >= 0}
    Quad n_f;                    // axes of the largest cones in T_i ∩ C_i
    std::array<double, 4> beta{};  // their half-angles (0 when mu = 0)
    double ve = 0.0;             // V_e: inradius of conv(n_f) about the origin
    double q3 = 0.0;             // V_e / (1/3)
};

// Throws fcg::Error for non-unit or non-finite normals and for mu < 0, NaN
// or infinite. A set is accepted iff the cones span R^3 (exact test) and a
// valid n* was built (always, in practice, when margin > ~0.005 rad). Both,
// and n_f and beta, are computed for the normals in the set's own frame with
// coordinates within opt.rounding (at least 1e-6) of 0 made 0 (rounding of
// right angles; see orientation.cpp), so they may differ from the given
// normals' by about that much.
//
// `positions` (optional): where each face lies, e.g. its centroid minus the
// centre of mass over the object's size. Used only when the four normals lie
// on one line: any rotation about it fits the normals alike, and the stage's
// frame then turns towards the first position off that line (set_frame), so
// that such a set's result turns with the object instead of following an
// axis rule of the pose. `axes` (optional): a direction in each face's
// plane that turns with the face (zero for none), for the frame when the
// positions lie on that line too (a square frame's four walls facing +-y).
OrientationResult evaluate_orientation(const Quad &normals, double mu,
                                       const RepresentativeOptions &opt = {}, const Quad *positions = nullptr,
                                       const Quad *axes = nullptr);

}  // namespace fcg::orientation
