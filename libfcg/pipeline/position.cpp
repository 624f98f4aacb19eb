// Position stage (ALGORITHM.md section 2): full prisms D_i of the shrunk
// pieces along n_fi, their pair intersections, the pairings {jk | rh} whose
// pair regions overlap along n_I, and D_T = D_1 ∩ D_2 ∩ D_3 ∩ D_4.
//
// "Non-empty" means three-dimensional here (a polytope of positive volume
// wider than eps): sets whose regions only touch are rejected, so that the
// contacts built from them have room inside the shrunk faces.
#include <algorithm>
#include <chrono>
#include <limits>

#include "geometry/projection.h"
#include "orientation/set_frame.h"
#include "pipeline/internal.h"

namespace fcg::pipeline::detail {

int pair_index(int a, int b) {
    if (a > b) std::swap(a, b);
    static constexpr int idx[4][4] = {{-1, 0, 1, 2}, {0, -1, 3, 4}, {1, 3, -1, 5}, {2, 4, 5, -1}};
    return idx[a][b];
}

namespace {
// Below this |a x b| the two force directions are taken as parallel: their
// force plane, hence n_I, is undefined, and the pairing is skipped.
constexpr double kParallel = 1e-9;
// Whether the prisms of two pieces along d_a and d_b cannot meet, decided
// in 1-D: x = p + s d_a = q + t d_b needs (p - q) . u = 0 with
// u = d_a x d_b, so the prisms meet iff the pieces' extents along u overlap.
// Only a clear gap (4 eps) counts, so this never rejects a pair the 3-D
// intersection would keep; it only spares the clipping.
bool prisms_apart(const geometry::Polygon3 &a, const geometry::Polygon3 &b, const Eigen::Vector3d &d_a,
                  const Eigen::Vector3d &d_b, double eps) {
    Eigen::Vector3d u = d_a.cross(d_b);
    if (u.norm() < 1e-6) return false;  // nearly parallel: the extents say little
    u.normalize();
    auto extent = [&u](const geometry::Polygon3 &poly, double &lo, double &hi) {
        lo = std::numeric_limits<double>::infinity();
        hi = -lo;
        for (const Eigen::Vector3d &p : poly.points) {
            lo = std::min(lo, u.dot(p));
            hi = std::max(hi, u.dot(p));
        }
    };
    double alo, ahi, blo, bhi;
    extent(a, alo, ahi);
    extent(b, blo, bhi);
    return ahi < blo - 4 * eps || bhi < alo - 4 * eps;
}

}  // namespace

geometry::Box set_box(const orientation::Quad &n_f, const Geometry &g) {
    int from = -1;
    const Eigen::Matrix3d axes = orientation::set_frame(n_f, from);
    if (from < 0) return geometry::Box::cube(g.com, g.box_half);  // all parallel: no position to judge
    return geometry::Box::cube(g.com, g.box_half, axes);
}

bool evaluate_position(const std::array<const geometry::Polygon3 *, 4> &pieces,
                       const orientation::Quad &n_f, const Geometry &g, SetGeometry &out,
                       double &time_quality_s, bool keep_regions, std::optional<int> only_pairing) {
    out = SetGeometry{};
    // Rule 1: every D_j meets some other D_k. Checked on the pairs that
    // may still meet, first by the 1-D test alone (no prism built yet),
    // then after each face's last pair intersection.
    std::array<bool, 6> solid{}, may_meet{};
    auto rule1_fails_for = [&](int a, const std::array<bool, 6> &meets) {
        for (int b = 0; b < 4; ++b)
            if (b != a && meets[pair_index(a, b)]) return false;
        return true;
    };
    for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b)
            may_meet[pair_index(a, b)] = !prisms_apart(*pieces[a], *pieces[b], n_f[a], n_f[b], g.tol.eps());
    for (int a = 0; a < 4; ++a)
        if (rule1_fails_for(a, may_meet)) return false;
    const geometry::Box box = set_box(n_f, g);
    for (int i = 0; i < 4; ++i) out.D[i] = geometry::prism(*pieces[i], n_f[i], box, g.tol);
    for (int a = 0; a < 4; ++a) {
        for (int b = a + 1; b < 4; ++b) {
            const int p = pair_index(a, b);
            if (!may_meet[p]) continue;
            out.pair[p] = geometry::intersect(*out.D[a], *out.D[b]);
            solid[p] = out.pair[p]->dimension() == 3;
        }
        // Face a's pairs are all known now (those with lower faces earlier).
        if (rule1_fails_for(a, solid)) return false;
    }
    if (solid[0] && solid[5]) {
        geometry::ConvexPolytope dt = geometry::intersect(*out.pair[0], *out.pair[5]);
        if (dt.dimension() == 3) {
            out.concurrent = true;
            out.DT = std::move(dt);
        }
    }
    // Pairings whose regions overlap along n_I, each with an upper bound on
    // its V_c: C_D lies in the sweep of the overlap P of the two projections,
    // between the lowest and highest point of the pair regions along n_I.
    // The best pairing is the one with the largest V_c (ties: the lowest
    // index), so a pairing whose bound is below the best V_c found so far
    // cannot win and its C_D (the costly part) is not built.
    struct Option {
        int p;
        Eigen::Vector3d nI;
        double v_bound;
        geometry::Projection proj_jk, proj_rh;  // made once, for the bound and the sweeps
    };
    std::vector<Option> options;
    const double eps = g.tol.eps();
    for (int p = 0; p < 3; ++p) {
        if (only_pairing && *only_pairing != p) continue;
        const auto &q = kPairings[p];
        const int jk = pair_index(q[0], q[1]), rh = pair_index(q[2], q[3]);
        if (!solid[jk] || !solid[rh]) continue;
        const Eigen::Vector3d u = n_f[q[0]].cross(n_f[q[1]]), w = n_f[q[2]].cross(n_f[q[3]]);
        if (u.norm() < kParallel || w.norm() < kParallel) continue;
        Eigen::Vector3d nI = u.normalized().cross(w.normalized());
        if (nI.norm() < kParallel) continue;  // the two force planes coincide
        nI.normalize();
        geometry::Projection pa = geometry::project(*out.pair[jk], nI);
        geometry::Projection pb = geometry::project(*out.pair[rh], nI);
        if (geometry::overlap(pa.polygon, pb.polygon, g.tol) != geometry::Overlap::Overlapping) continue;
        const geometry::ConvexPolygon2 shadow = geometry::intersection(pa.polygon, pb.polygon, g.tol);
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const auto *pr : {&*out.pair[jk], &*out.pair[rh]})
            for (const Eigen::Vector3d &v : pr->vertices()) {
                lo = std::min(lo, nI.dot(v));
                hi = std::max(hi, nI.dot(v));
            }
        // Generous allowance for points the clipper leaves up to eps outside.
        const auto &sv = shadow.vertices();
        double perimeter = 0;
        for (size_t i = 0; i < sv.size(); ++i) perimeter += (sv[(i + 1) % sv.size()] - sv[i]).norm();
        const double bound =
            (1 + 1e-6) * (shadow.area() + 8 * eps * perimeter + 256 * eps * eps) * (hi - lo + 8 * eps);
        options.push_back({p, nI, bound, std::move(pa), std::move(pb)});
    }
    std::stable_sort(options.begin(), options.end(),
                     [](const Option &a, const Option &b) { return a.v_bound > b.v_bound; });
    for (const Option &o : options) {
        if (out.pairing >= 0 && o.v_bound < out.V_c) break;  // sorted: no later one can win either
        const auto &q = kPairings[o.p];
        const int jk = pair_index(q[0], q[1]), rh = pair_index(q[2], q[3]);
        const auto t0 = std::chrono::steady_clock::now();
        QualityRegion q_r;
        const bool ok = quality_region(*out.pair[jk], *out.pair[rh], o.proj_jk, o.proj_rh, g, keep_regions, q_r);
        time_quality_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (!ok) continue;
        const double vc = q_r.volume;
        if (out.pairing < 0 || vc > out.V_c || (vc == out.V_c && o.p < out.pairing)) {
            out.pairing = o.p;
            out.n_I = o.nI;
            out.part_a = std::move(q_r.part_a);
            out.part_b = std::move(q_r.part_b);
            out.V_c = vc;
            out.d_c = (q_r.centroid - g.com).norm();
            out.CD = std::move(q_r.cd);
        }
    }
    if (out.pairing < 0 && out.concurrent) {
        // Concurrent-only set (every pairing degenerate): D_T stands in for C_D.
        out.CD = out.DT;
        out.V_c = out.DT->volume();
        out.d_c = (out.DT->centroid() - g.com).norm();
    }
    return out.pairing >= 0 || out.concurrent;
}

}  // namespace fcg::pipeline::detail
