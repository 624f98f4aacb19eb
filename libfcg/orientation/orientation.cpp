#include "orientation/orientation.h"

#include <sstream>

#include "orientation/input.h"
#include "orientation/tetra.h"

namespace fcg::orientation {

OrientationResult evaluate_orientation(const Quad &normals, double mu, const RepresentativeOptions &opt) {
    const double alpha = friction_half_angle(mu);
    const Quad n = validated_normals(normals);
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
        std::ostringstream msg;
        msg << "friction cones do not span R^3: the normals fit in a cap of radius " << span.r_star
            << " rad <= pi/2 - atan(mu) = " << M_PI / 2 - alpha << " rad";
        r.reason = msg.str();
        return r;
    }
    const Representative rep = representative_directions(n, alpha, span, opt);
    r.path = rep.path;
    if (rep.path == NStarPath::kFailed) {
        std::ostringstream msg;
        msg << "friction cones span R^3 only barely (margin " << span.margin
            << " rad): no representative directions with the origin inside their hull";
        r.reason = msg.str();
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

}  // namespace fcg::orientation
