#include "orientation/orientation.h"

#include "common/text.h"

#include <cmath>

#include "orientation/input.h"
#include "orientation/set_frame.h"
#include "orientation/tetra.h"

namespace fcg::orientation {

namespace {

// The stage works in the set's own frame (set_frame), so a rotated set
// gives the rotated result: its numerical choices (which of the LP's equal
// optima, which of equal inscribed cones) then see the same numbers, not
// numbers that differ by the pose.
OrientationResult evaluate_in_frame(const Quad &n, double alpha, const RepresentativeOptions &opt);


}  // namespace

OrientationResult evaluate_orientation(const Quad &normals, double mu, const RepresentativeOptions &opt,
                                       const Quad *positions, const Quad *axes) {
    const double alpha = friction_half_angle(mu);
    const Quad world = validated_normals(normals);
    int from = -1;
    // Frame coordinates below this are rounding (RepresentativeOptions).
    const double rounding = opt.rounding;
    const Eigen::Matrix3d f = set_frame(world, from, positions, axes, rounding);
    Quad local;
    for (int i = 0; i < 4; ++i) local[i] = (f.transpose() * world[i]).normalized();
    // Exact where the frame makes it so: n_0 is e1, and the normal e2 came
    // from has no e3 part (an opposite face in slot 1 is not that normal).
    // Normals on one line (parallel to n_0 within `rounding`, set_frame) are
    // taken as +-e1, so that neither the pose's rounding nor the float
    // errors of a mesh (~1e-7) decide; n_f may then leave a cone by as much.
    local[0] = Vec3::UnitX();
    if (from > 0) {
        local[from].z() = 0.0;
        local[from].normalize();
        // Coordinates within `rounding` of 0 in this frame are 0: normals in
        // one plane with n_0 and n_from (four sides of an extrusion: z), at
        // right angles to n_0 (x) or to e2 (y) are so exactly. Such sets are
        // symmetric, and which way the representative directions break the
        // symmetry is a tie, which a float mesh's rounding decided by the
        // pose: a hexagonal prism's four sides got n* of inradius 0.069 or
        // 0.102, an L prism's walls facing +x, -x, -x and +z 0.092 or 0.094.
        // Everything below (the spanning test, n_f, beta) then comes from
        // these normals, up to 1.5 `rounding` from the faces' own.
        for (int i = 1; i < 4; ++i) {
            bool snapped = false;
            for (int k = 0; k < 3; ++k)
                if (local[i][k] != 0.0 && std::abs(local[i][k]) <= rounding) {
                    local[i][k] = 0.0;
                    snapped = true;
                }
            if (snapped) local[i].normalize();
        }
    } else {
        for (int i = 1; i < 4; ++i) local[i] = local[i].x() > 0 ? Vec3::UnitX() : Vec3(-Vec3::UnitX());
    }
    OrientationResult r = evaluate_in_frame(local, alpha, opt);
    // Back to the object's coordinates; lengths and angles are unchanged.
    auto back = [&f](Vec3 &v) { v = f * v; };
    back(r.cap_centre);
    for (int i = 0; i < 4; ++i) {
        back(r.n_star[i]);
        back(r.n_f[i]);
        for (Vec3 &plane : r.t_planes[i]) back(plane);
    }
    return r;
}

namespace {

OrientationResult evaluate_in_frame(const Quad &n, double alpha, const RepresentativeOptions &opt) {
    OrientationResult r;
    // Eigen leaves vectors uninitialised: give rejected sets defined zeros,
    // so results are fully deterministic (and comparable) whatever the path.
    for (int i = 0; i < 4; ++i) {
        r.n_star[i].setZero();
        r.n_f[i].setZero();
        for (auto &plane : r.t_planes[i]) plane.setZero();
    }
    r.alpha = alpha;
    const SpanningTest span = spanning_test_unchecked(n, alpha);
    r.r_star = span.r_star;
    r.cap_centre = span.cap.centre;
    r.margin = span.margin;
    if (!span.spans) {
        r.reason = "friction cones do not span R^3: the normals fit in a cap of radius " + number_text(span.r_star) +
                   " rad <= pi/2 - atan(mu) = " + number_text(M_PI / 2 - alpha) + " rad";
        return r;
    }
    const Representative rep = representative_directions(n, alpha, span, opt);
    r.path = rep.path;
    if (rep.path == NStarPath::kFailed) {
        r.reason = "friction cones span R^3 only barely (margin " + number_text(span.margin) +
                   " rad): no representative directions with the origin inside their hull";
        return r;
    }
    r.n_star = rep.n_star;
    r.n_star_inradius = rep.inradius;
    const IndependentCones ic = independent_cones(n, alpha, rep.n_star);
    r.t_planes = ic.planes;
    for (int i = 0; i < 4; ++i) {
        r.n_f[i] = ic.cones[i].axis;
        r.beta[i] = std::max(0.0, ic.cones[i].half_angle);
    }
    r.ve = quality_ve(r.n_f);
    r.q3 = quality_q3(r.n_f);
    r.accepted = true;
    return r;
}

}  // namespace

}  // namespace fcg::orientation
