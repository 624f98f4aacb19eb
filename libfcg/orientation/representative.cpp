#include "orientation/representative.h"

#include <cmath>
#include <vector>

#include "orientation/cap_clamp.h"
#include "orientation/simplex.h"
#include "orientation/tetra.h"

namespace fcg::orientation {

const char *to_string(NStarPath p) {
    switch (p) {
    case NStarPath::kNotSpanning: return "not-spanning";
    case NStarPath::kNormals: return "normals";
    case NStarPath::kLp: return "lp";
    case NStarPath::kLpImproved: return "lp+moves";
    case NStarPath::kLpFine: return "lp-fine";
    case NStarPath::kCapPush: return "cap-push";
    case NStarPath::kFailed: return "failed";
    }
    return "?";
}

namespace {

// Tangent basis at unit n, taken from the set itself rather than from the
// coordinate axes: u points from n towards the first of `refs` (the smallest
// cap's centre, then the set's normals) that is not parallel to n. So the
// inscribed cones' edges and the moves below turn with the object, and a
// rotated mesh gets the rotated n* (with the axes, the LP's many equal optima
// on symmetric sets, a box's for one, were picked by the pose). Only when
// every reference is parallel to n are the axes used.
void tangent_basis(const Vec3 &n, const Quad &refs, const Vec3 &centre, Vec3 &u, Vec3 &w) {
    bool found = tangent_towards(n, centre, u);
    for (int k = 0; k < 4 && !found; ++k) found = tangent_towards(n, refs[k], u);
    if (!found) u = any_orthogonal(n);
    w = n.cross(u);
}


// Weight of the tie-breaking reward against t (whose optimum is ~0.05-0.25).
constexpr double kTieBreakReward = 1e-4;

// The LP of ALGORITHM.md: edges e_ik of an inscribed cone with `edges`
// edges and half-angle `half` around each n_i; forces f_i = sum_k l_ik e_ik,
// sum_i f_i = 0, sum l = 1, maximise t <= sum_k l_ik for every i. Returns
// t (0 if infeasible) and the forces.
// What the LP's columns need that depends only on the edge count: cos and
// sin of the edges' angles 2 pi k / edges, and each column's tie-breaking
// reward. The search solves this LP for most face sets, and these were a
// few hundred sin and cos calls each time. Built once per thread and count.
struct EdgeTables {
    int edges = 0;
    std::vector<double> cos_phi, sin_phi, reward;
};

const EdgeTables &edge_tables(int edges) {
    static thread_local std::vector<EdgeTables> cache;
    for (const EdgeTables &t : cache)
        if (t.edges == edges) return t;
    EdgeTables t;
    t.edges = edges;
    for (int k = 0; k < edges; ++k) {
        const double phi = 2 * M_PI * k / edges;
        t.cos_phi.push_back(std::cos(phi));
        t.sin_phi.push_back(std::sin(phi));
    }
    // A small, fixed, uneven reward per edge makes the optimum unique: the
    // plain objective has a whole face of optima on symmetric sets (a box's
    // opposite pairs), and which vertex the simplex ended on followed the
    // rounding of the input (a mesh of floats is symmetric only to ~1e-7).
    // Columns are numbered in the set's own order and frame, so the choice
    // turns and renumbers with the object.
    for (int col = 0; col < 4 * edges; ++col) t.reward.push_back(kTieBreakReward * (0.5 + 0.5 * std::sin(1.0 + 2.3 * col)));
    cache.push_back(std::move(t));
    return cache.back();
}

double solve_balance_lp(const Quad &n, const Vec3 &centre, double half, int edges, Quad &f) {
    const int nl = 4 * edges;
    const int nv = nl + 1 + 4;  // lambdas, t, slacks s_i
    const int t_col = nl;
    const EdgeTables &tab = edge_tables(edges);
    const double cos_half = std::cos(half), sin_half = std::sin(half);
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(8, nv);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(8);
    Eigen::VectorXd c = Eigen::VectorXd::Zero(nv);
    for (int i = 0; i < 4; ++i) {
        Vec3 u, w;
        tangent_basis(n[i], n, centre, u, w);
        for (int k = 0; k < edges; ++k) {
            const Vec3 ek = cos_half * n[i] + sin_half * (tab.cos_phi[k] * u + tab.sin_phi[k] * w);
            const int col = i * edges + k;
            A.block<3, 1>(0, col) = ek;  // rows 0-2: sum of forces = 0
            A(3, col) = 1.0;             // row 3: sum lambda = 1
            A(4 + i, col) = 1.0;         // rows 4-7: weight_i - t - s_i = 0
        }
        A(4 + i, t_col) = -1.0;
        A(4 + i, t_col + 1 + i) = -1.0;
    }
    b(3) = 1.0;
    c(t_col) = 1.0;
    for (int col = 0; col < nl; ++col) c(col) = tab.reward[col];
    const LpSolution s = solve_lp(A, b, c);
    if (s.status != LpSolution::Status::kOptimal) return 0.0;
    for (int i = 0; i < 4; ++i) {
        f[i].setZero();
        for (int k = 0; k < edges; ++k) f[i] += s.x(i * edges + k) * A.block<3, 1>(0, i * edges + k);
    }
    return s.x(t_col);
}

// Smallest LP weight that still gives a usable direction (f_i is a positive
// combination of vectors within < pi/2 of n_i, so |f_i| >= weight * cos).
constexpr double kMinWeight = 1e-9;

// Rotate unit p away from unit c by angle t (towards it for t < 0); p = ±c
// goes towards the first of the set's normals `refs` not parallel to c.
Vec3 push_away(const Vec3 &p, const Vec3 &c, double t, const Quad &refs) {
    Vec3 w = p - p.dot(c) * c;
    if (w.norm() < 1e-12) {
        Vec3 u, unused;
        tangent_basis(c, refs, c, u, unused);
        w = u;
    }
    w.normalize();
    const double a = angle_between(c, p) + t;
    return std::cos(a) * c + std::sin(a) * w;
}

// Differences between facet distances this small are noise, not
// improvement: they must not decide (a rotated copy of the set, or its
// float-rounded mesh, would decide otherwise).
constexpr double kTie = 1e-7;

// Leximin order on sorted facet distances: raise the smallest, and on a tie
// the next one. A plain max-min search stalls on flat starts (e.g. the
// cube's side normals): moving one tip leaves the facet of the other three
// through the origin, so the minimum cannot rise by a single move, but the
// other distances can, and they unlock it on later moves.
bool leximin_better(const std::array<double, 4> &a, const std::array<double, 4> &b) {
    for (int k = 0; k < 4; ++k) {
        if (a[k] > b[k] + kTie) return true;
        if (a[k] < b[k] - kTie) return false;
    }
    return false;
}

}  // namespace

Quad raise_inradius(const Quad &n, double cap, Quad p, const Vec3 &centre) {
    // Pattern search: for each finger in turn try 16 compass moves of the
    // current step in its tangent plane and keep the leximin-best strict
    // improvement; halve the step when no finger improves. Deterministic;
    // a local method, asked only to make conv(p) solid around the origin
    // and not too flat.
    constexpr int kDirs = 16;
    // The compass directions' cosines and sines, and below those of the
    // step, computed once: the search evaluates thousands of moves.
    std::array<double, kDirs> cos_phi, sin_phi;
    for (int k = 0; k < kDirs; ++k) {
        const double phi = 2 * M_PI * k / kDirs;
        cos_phi[k] = std::cos(phi);
        sin_phi[k] = std::sin(phi);
    }
    const CapClamp clamp(cap);
    const Quad start = p;
    std::array<double, 4> best = sorted_facet_distances(p);
    double step = std::max(cap, 1e-3) * 0.25;
    const double min_step = 1e-5;
    int evaluations = 0;
    const int max_evaluations = 1500;
    while (step > min_step && evaluations < max_evaluations) {
        bool improved = false;
        const double cos_step = std::cos(step), sin_step = std::sin(step);
        for (int i = 0; i < 4; ++i) {
            Vec3 u, w;
            tangent_basis(p[i], n, centre, u, w);
            Vec3 best_p = p[i];
            const MovedVertexDistances distances(p, i);
            Quad q = p;
            for (int k = 0; k < kDirs; ++k) {
                const Vec3 dir = cos_phi[k] * u + sin_phi[k] * w;
                q[i] = clamp(n[i], Vec3(cos_step * p[i] + sin_step * dir));  // geodesic(p[i], dir, step)
                ++evaluations;
                // A move with a facet below the smallest distance by more
                // than kTie loses at the first rank: its other facets are
                // not needed.
                std::array<double, 4> d;
                if (!distances.none_below(q, best[0] - kTie, d)) continue;
                if (leximin_better(d, best)) {
                    best = d;
                    best_p = q[i];
                }
            }
            if (best_p != p[i]) {
                p[i] = best_p;
                improved = true;
            }
        }
        if (!improved) step *= 0.5;
    }
    // Moves that leximin calls ties may lower the smallest distance by up to
    // kTie each; they must not add up to a worse start.
    if (origin_inradius(p) < origin_inradius(start)) return start;
    return p;
}

Representative representative_directions(const Quad &n, double alpha, const SpanningTest &span,
                                         const RepresentativeOptions &opt) {
    Representative r;
    if (!span.spans) return r;
    const double rho_n = origin_inradius(n);
    // The paper's first criterion, n* = n, when 0 is inside conv(n) by more
    // than rounding: an opposite pair (a box's faces) leaves 0 on a facet, and
    // rounding alone would decide the path and with it the grasps (0 lies
    // on a facet to within the normals' rounding, opt.rounding).
    const double normals_inradius = opt.rounding;
    if (rho_n > std::max(opt.min_inradius, normals_inradius)) {
        r.path = NStarPath::kNormals;
        r.n_star = n;
        r.inradius = rho_n;
        return r;
    }
    // Good enough without moves: not much flatter than the margin allows.
    const double wanted = std::max(opt.min_inradius, opt.flat_fraction * std::sin(span.margin));
    const double cap = opt.inner_factor * alpha;

    Quad f;
    const Vec3 &centre = span.cap.centre;
    double t = solve_balance_lp(n, centre, cap, opt.edges, f);
    NStarPath path = NStarPath::kLp;
    double cap_used = cap;
    if (t <= kMinWeight) {
        t = solve_balance_lp(n, centre, opt.fine_inner_factor * alpha, opt.fine_edges, f);
        path = NStarPath::kLpFine;
        cap_used = opt.fine_inner_factor * alpha;
    }
    Quad p;
    if (t > kMinWeight) {
        for (int i = 0; i < 4; ++i) p[i] = f[i].normalized();
        r.lp_weight = t;
    } else {
        // No balanced LP solution: start from the tips pushed straight off
        // the smallest cap's centre and let the moves find a solid one.
        path = NStarPath::kCapPush;
        cap_used = opt.fine_inner_factor * alpha;
        for (int i = 0; i < 4; ++i) p[i] = push_away(n[i], centre, cap_used, n);
    }
    double rho = origin_inradius(p);
    // 0 on the boundary of conv(n) (an opposite pair: a box, a prism) leaves
    // the LP a whole face of optima; the tie-breaking reward picks one
    // steadily, but not a good one, so such sets always get the moves, which
    // climb from it to a local optimum that rounding does not move.
    const bool degenerate = std::abs(rho_n) <= normals_inradius;
    if (rho < wanted || degenerate) {
        p = raise_inradius(n, cap_used, p, centre);
        rho = origin_inradius(p);
        if (path == NStarPath::kLp) path = NStarPath::kLpImproved;
    }
    r.n_star = p;
    r.inradius = rho;
    r.path = rho > opt.min_inradius ? path : NStarPath::kFailed;
    return r;
}

}  // namespace fcg::orientation
