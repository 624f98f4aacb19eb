// Quality (ALGORITHM.md section 3): the region C_D of a pairing, and
// Q = q1 q2 q3 with the maxima taken over all valid sets the search saw.
#include <algorithm>

#include "geometry/hull.h"
#include "geometry/hull_measure.h"
#include "geometry/projection.h"
#include "pipeline/internal.h"

namespace fcg::pipeline::detail {

bool quality_region(const geometry::ConvexPolytope &pjk, const geometry::ConvexPolytope &prh,
                    const geometry::Projection &proj_jk, const geometry::Projection &proj_rh, const Geometry &g,
                    bool keep_regions, QualityRegion &out) {
    // D' ⊇ D_j ∩ D_k, so D' ∩ D'' ∩ D_j ∩ D_k = D'' ∩ (D_j ∩ D_k); likewise for
    // the other pair. The sweeps are applied as half-spaces (no box clip).
    (void)g;
    geometry::ConvexPolytope a = pjk.clipped(geometry::sweepHalfspaces(proj_rh));
    if (a.empty()) return false;
    geometry::ConvexPolytope b = prh.clipped(geometry::sweepHalfspaces(proj_jk));
    if (b.empty()) return false;
    if (!keep_regions) {
        std::vector<Eigen::Vector3d> pts = a.vertices();
        pts.insert(pts.end(), b.vertices().begin(), b.vertices().end());
        if (const auto m = geometry::hullMeasure(pts, g.tol.eps())) {
            out.volume = m->volume;
            out.centroid = m->centroid;
            return true;
        }
    }
    geometry::ConvexPolytope cd = geometry::convexHull(a, b);
    if (cd.empty()) return false;
    out.volume = cd.volume();
    out.centroid = cd.centroid();
    if (keep_regions) {
        out.part_a = std::move(a);
        out.part_b = std::move(b);
        out.cd = std::move(cd);
    }
    return true;
}

void score_and_rank(std::vector<Candidate> &cs, double eps, double dmax, double vmax) {
    // A c_d within eps of c_m is at c_m (ranking_distance): such distances
    // are rounding (a regular tetrahedron's one set), and (dmax - d_c) / dmax
    // of them would be 0 or 1 by the pose.
    for (auto &c : cs) {
        c.q1 = dmax > 0 ? (dmax - ranking_distance(c, eps)) / dmax : 1.0;
        c.q2 = vmax > 0 ? c.V_c / vmax : 1.0;
        c.Q = c.q1 * c.q2 * c.q3;
    }
    std::stable_sort(cs.begin(), cs.end(), [](const Candidate &a, const Candidate &b) {
        if (a.Q != b.Q) return a.Q > b.Q;
        return a.order < b.order;
    });
}

}  // namespace fcg::pipeline::detail
