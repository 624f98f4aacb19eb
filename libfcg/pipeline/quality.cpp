// Quality (ALGORITHM.md section 3): the region C_D of a pairing, and
// Q = q1 q2 q3 with the maxima taken over all valid sets the search saw.
#include <algorithm>

#include "geometry/hull.h"
#include "geometry/projection.h"
#include "pipeline/internal.h"

namespace fcg::pipeline::detail {

bool quality_region(const geometry::ConvexPolytope &pjk, const geometry::ConvexPolytope &prh,
                    const Eigen::Vector3d &n_I, const Geometry &g,
                    std::optional<geometry::ConvexPolytope> &part_a,
                    std::optional<geometry::ConvexPolytope> &part_b,
                    std::optional<geometry::ConvexPolytope> &cd) {
    // D' ⊇ D_j ∩ D_k, so D' ∩ D'' ∩ D_j ∩ D_k = D'' ∩ (D_j ∩ D_k); likewise for
    // the other pair. The sweeps are applied as half-spaces (no box clip).
    (void)g;
    geometry::ConvexPolytope a = pjk.clipped(geometry::sweepHalfspaces(prh, n_I));
    if (a.empty()) return false;
    geometry::ConvexPolytope b = prh.clipped(geometry::sweepHalfspaces(pjk, n_I));
    if (b.empty()) return false;
    cd = geometry::convexHull(a, b);
    if (cd->empty()) return false;
    part_a = std::move(a);
    part_b = std::move(b);
    return true;
}

void score_and_rank(std::vector<Candidate> &cs) {
    double dmax = 0, vmax = 0;
    for (const auto &c : cs) {
        dmax = std::max(dmax, c.d_c);
        vmax = std::max(vmax, c.V_c);
    }
    for (auto &c : cs) {
        c.q1 = dmax > 0 ? (dmax - c.d_c) / dmax : 1.0;
        c.q2 = vmax > 0 ? c.V_c / vmax : 1.0;
        c.Q = c.q1 * c.q2 * c.q3;
    }
    std::stable_sort(cs.begin(), cs.end(), [](const Candidate &a, const Candidate &b) {
        if (a.Q != b.Q) return a.Q > b.Q;
        return a.order < b.order;
    });
}

}  // namespace fcg::pipeline::detail
