// Representative directions n*_i (ALGORITHM.md section 1): one direction
// inside each friction cone, angle(n*_i, n_i) <= alpha, with the origin
// strictly inside conv(n*_1..n*_4). The independent cones T_i are built from
// them, so they must form a solid tetrahedron around the origin.
#pragma once

#include "orientation/spanning.h"

namespace fcg::orientation {

// Which construction produced n* (recorded per set so that tests and users
// can see which path handles what).
enum class NStarPath {
    kNotSpanning,  // the cones do not span R^3: no n* exists
    kNormals,      // 0 in int conv(n), inradius > 1e-6: n* = n (no friction needed)
    kLp,           // LP over inscribed 16-edge cones of half-angle 0.95 alpha
    kLpImproved,   // LP result flat or nearly so; single-finger moves fixed it
    kLpFine,       // the 16-edge LP was infeasible; 64 edges at 0.995 alpha
    kCapPush,      // no LP worked: tips pushed off the smallest cap, then moves
    kFailed,       // the cones span R^3 (barely) but no valid n* was found
};

const char *to_string(NStarPath p);

struct Representative {
    NStarPath path = NStarPath::kNotSpanning;
    Quad n_star;             // valid when path is not kNotSpanning / kFailed
    double inradius = 0.0;   // origin_inradius(n_star); > 0 when valid
    double lp_weight = 0.0;  // LP optimum: smallest per-finger weight (sum lambda = 1)
};

// Tuning of the construction; the defaults are the documented method.
struct RepresentativeOptions {
    double inner_factor = 0.95;       // inscribed cone half-angle / alpha
    int edges = 16;                   // edges of each inscribed polyhedral cone
    double fine_inner_factor = 0.995; // retry when the first LP is infeasible
    int fine_edges = 64;
    // n* counts as good enough without moves when its origin inradius is at
    // least this fraction of the set's spanning margin (sin of it): flatter
    // tetrahedra give needle-thin T_i.
    double flat_fraction = 0.05;
    double min_inradius = 1e-9;       // below this 0 is not "strictly" inside
    // How far (rad) the normals may be from their exact directions by the
    // mesh's rounding: directions closer than this are taken as parallel,
    // frame coordinates smaller as 0 (evaluate_orientation), and n* = n only
    // when conv(n) holds 0 by more. A float mesh's normals are off by about
    // 6e-8 times its largest coordinate over the face's size, ~1e-7 near the
    // origin: 1e-6 covers that, and the planner widens it (from 1e-6 up) for
    // faces a float mesh rounds more.
    double rounding = 1e-6;
};

// On validated unit normals, alpha = atan(mu), and their spanning test.
Representative representative_directions(const Quad &n, double alpha, const SpanningTest &span,
                                         const RepresentativeOptions &opt = {});

// Single-finger moves (deterministic pattern search, at most 1500 trial
// moves, steps down to 1e-5 rad) that raise origin_inradius(p), leximin on
// the four facet distances (gains under 1e-7 do not count) so that flat
// starts can be left, keeping angle(p_i, n_i) <= cap. Run when the LP's n*
// is too flat, and always on sets with 0 on the boundary of conv(n).
// The moves' compass is oriented from `centre` (the smallest cap's centre of
// n), so the result turns with the set. A local method. Exposed for tests.
Quad raise_inradius(const Quad &n, double cap, Quad p, const Vec3 &centre);

}  // namespace fcg::orientation
