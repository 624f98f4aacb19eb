// The convex split of faces with holes or reflex corners
// (polyhedron/polygon2d.h, ear clipping and Hertel-Mehlhorn): known shapes,
// and random polygons with holes, whose pieces must be convex,
// counter-clockwise and tile the polygon exactly once (checked at sample
// points); a plate with four round holes keeps large pieces.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "polyhedron/polygon2d.h"

using fcg::polyhedron::convex_decomposition;
using fcg::polyhedron::simplify_loop;
using fcg::polyhedron::Loop2;
using fcg::polyhedron::twice_signed_area;
using V2 = Eigen::Vector2d;

namespace {

constexpr double kTol = 1e-9;

Loop2 loop(std::initializer_list<std::array<double, 2>> pts) {
    Loop2 l;
    for (const auto &p : pts) l.emplace_back(p[0], p[1]);
    return l;
}

std::vector<Loop2> split(const Loop2 &outer, const std::vector<Loop2> &holes = {}) {
    return convex_decomposition(outer, holes, kTol, {}, {});
}

std::vector<double> areas(const std::vector<Loop2> &cells) {
    std::vector<double> a;
    for (const Loop2 &c : cells) a.push_back(twice_signed_area(c) / 2);
    return a;
}

// Whether the cell (convex, counter-clockwise) holds p more than m inside
// (1), less than m from its boundary (0), or not (-1).
int holds(const Loop2 &c, const V2 &p, double m) {
    int r = 1;
    for (size_t i = 0; i < c.size(); ++i) {
        const V2 e = c[(i + 1) % c.size()] - c[i], w = p - c[i];
        const double d = (e.x() * w.y() - e.y() * w.x()) / e.norm();
        if (d < -m) return -1;
        if (d < m) r = 0;
    }
    return r;
}

bool in_loop(const Loop2 &l, const V2 &p) {  // even-odd
    bool in = false;
    for (size_t i = 0, j = l.size() - 1; i < l.size(); j = i++)
        if ((l[i].y() > p.y()) != (l[j].y() > p.y()) &&
            p.x() < (l[j].x() - l[i].x()) * (p.y() - l[i].y()) / (l[j].y() - l[i].y()) + l[i].x())
            in = !in;
    return in;
}

// Cells convex and counter-clockwise, their areas adding up to the
// polygon's, and every sample point inside the polygon in exactly one cell,
// every point outside in none (points within 1e-7 of a cell's side skipped).
void expect_tiling(const Loop2 &outer, const std::vector<Loop2> &holes, const std::vector<Loop2> &cells,
                   std::mt19937 &rng, const std::string &what) {
    double area = twice_signed_area(outer), sum = 0;
    for (const Loop2 &h : holes) area += twice_signed_area(h);
    for (const Loop2 &c : cells) {
        ASSERT_GE(c.size(), 3u) << what;
        sum += twice_signed_area(c);
        for (size_t i = 0; i < c.size(); ++i) {
            const V2 &a = c[i], &b = c[(i + 1) % c.size()], &d = c[(i + 2) % c.size()];
            const V2 e1 = b - a, e2 = d - b;
            EXPECT_GT(e1.x() * e2.y() - e1.y() * e2.x(), -1e-9 * e1.norm() * e2.norm()) << what << ": a right turn";
        }
    }
    EXPECT_NEAR(sum, area, 1e-9 * std::abs(area)) << what;
    V2 lo = outer[0], hi = outer[0];
    for (const V2 &p : outer) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y());
    int checked = 0;
    for (int k = 0; k < 3000; ++k) {
        const V2 p(ux(rng), uy(rng));
        bool inside = in_loop(outer, p);
        for (const Loop2 &h : holes) inside = inside && !in_loop(h, p);
        int count = 0;
        bool near = false;
        for (const Loop2 &c : cells) {
            const int h = holds(c, p, 1e-7);
            near |= h == 0;
            count += h == 1;
        }
        if (near) continue;
        ++checked;
        ASSERT_EQ(count, inside ? 1 : 0) << what << ": point (" << p.x() << ", " << p.y() << ")";
    }
    EXPECT_GT(checked, 2000) << what;
}

// The distance of p from the loop's outline.
double distance_to_loop(const V2 &p, const Loop2 &l) {
    double d = INFINITY;
    for (size_t k = 0; k < l.size(); ++k) {
        const V2 a = l[k], e = l[(k + 1) % l.size()] - a;
        const double t = e.squaredNorm() > 0 ? std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
        d = std::min(d, (p - (a + t * e)).norm());
    }
    return d;
}

// A star-shaped outline around the origin with `holes` small convex holes.
void random_polygon(std::mt19937 &rng, int corners, int holes, Loop2 &outer, std::vector<Loop2> &hv) {
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<double> angle;
    for (int i = 0; i < corners; ++i) angle.push_back(2 * M_PI * (i + 0.8 * u(rng)) / corners);
    outer.clear();
    for (double a : angle) {
        const double r = 0.7 + 0.8 * u(rng);
        outer.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    hv.clear();
    std::vector<std::pair<V2, double>> placed;
    for (int tries = 0; static_cast<int>(hv.size()) < holes && tries < 1000; ++tries) {
        const V2 c(0.9 * u(rng) - 0.45, 0.9 * u(rng) - 0.45);
        const double r = 0.05 + 0.1 * u(rng);
        bool free = in_loop(outer, c);
        for (size_t i = 0; i < outer.size() && free; ++i) {  // clear of the outline
            const V2 &a = outer[i], e = outer[(i + 1) % outer.size()] - a;
            const double s = std::clamp((c - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
            free = (a + s * e - c).norm() > r + 0.02;
        }
        for (const auto &[pc, pr] : placed) free = free && (pc - c).norm() > pr + r + 0.02;
        if (!free) continue;
        placed.emplace_back(c, r);
        const int m = 3 + static_cast<int>(u(rng) * 6);
        const double phase = u(rng);
        Loop2 h;
        for (int i = m - 1; i >= 0; --i) {  // clockwise
            const double a = 2 * M_PI * (i + phase) / m;
            h.push_back(c + r * V2(std::cos(a), std::sin(a)));
        }
        hv.push_back(h);
    }
}

}  // namespace

TEST(ConvexDecomposition, AnLSplitsIntoTwoPieces) {
    const Loop2 l = loop({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
    const auto pieces = split(l);
    EXPECT_EQ(pieces.size(), 2u);
    std::mt19937 rng(1);
    expect_tiling(l, {}, pieces, rng, "L");
}

TEST(ConvexDecomposition, ASquareFrameSplitsIntoFourToSixPieces) {
    const Loop2 outer = loop({{0, 0}, {3, 0}, {3, 3}, {0, 3}});
    const Loop2 hole = loop({{1, 1}, {1, 2}, {2, 2}, {2, 1}});  // clockwise
    const auto pieces = split(outer, {hole});
    EXPECT_GE(pieces.size(), 4u);
    EXPECT_LE(pieces.size(), 6u);
    std::mt19937 rng(2);
    expect_tiling(outer, {hole}, pieces, rng, "frame");
}

// Star-shaped outlines of 5 to 24 corners with up to three holes. Ear
// clipping finds no triangulation of a few polygons with several holes (no
// ear left after bridging); the planner then has the mesh's own triangles,
// which these polygons lack, so those are counted, not checked.
TEST(ConvexDecomposition, RandomPolygonsWithHolesAreTiledByConvexPieces) {
    std::mt19937 rng(20261216);
    int failed = 0, with_holes = 0;
    for (int k = 0; k < 300; ++k) {
        Loop2 outer;
        std::vector<Loop2> holes;
        random_polygon(rng, 5 + k % 20, k % 3 == 0 ? 0 : k % 4, outer, holes);
        with_holes += !holes.empty();
        const std::string what = "polygon " + std::to_string(k);
        const auto pieces = split(outer, holes);
        if (pieces.empty()) {
            EXPECT_GE(holes.size(), 2u) << what;
            ++failed;
            continue;
        }
        expect_tiling(outer, holes, pieces, rng, what);
    }
    EXPECT_GT(with_holes, 100);
    EXPECT_LE(failed, 10);
    std::printf("%d of 300 random polygons (%d with holes) found no triangulation\n", failed, with_holes);
}

TEST(ConvexDecomposition, APlateWithFourRoundHolesKeepsLargePieces) {
    const Loop2 outer = loop({{0, 0}, {100, 0}, {100, 60}, {0, 60}});
    std::vector<Loop2> holes;
    for (const V2 &c : {V2(20, 15), V2(80, 15), V2(20, 45), V2(80, 45)}) {
        Loop2 h;
        for (int i = 31; i >= 0; --i) h.push_back(c + 4 * V2(std::cos(2 * M_PI * i / 32), std::sin(2 * M_PI * i / 32)));
        holes.push_back(h);
    }
    const auto pieces = split(outer, holes);
    std::mt19937 rng(4);
    expect_tiling(outer, holes, pieces, rng, "plate");
    double largest = 0;
    for (double a : areas(pieces)) largest = std::max(largest, a);
    EXPECT_GT(largest, 500.0);  // of 5800
}

// Fan triangles meeting at a corner that lies flat on the line of two
// others (b on a-c): the two halves of the diamond share two edges, a-b and
// b-c. Merged across them one at a time, they made a loop passing q twice
// (p a q b q c), and the pieces after it no longer matched the edge map: on a
// scan merged with a wide coplanar tolerance that ended in a division by
// zero. The pieces must stay simple, convex and tile the diamond.
TEST(ConvexDecomposition, PiecesSharingTwoEdgesStaySimple) {
    const std::vector<V2> pts = {V2(0, 0), V2(1, 0), V2(2, 0), V2(1, 1), V2(1, -1)};  // a b c p q
    const std::vector<std::array<uint32_t, 3>> tris = {{0, 1, 3}, {1, 2, 3}, {0, 4, 1}, {1, 4, 2}};
    // No outer loop for ear clipping: the face's own triangles are split.
    const auto pieces = convex_decomposition({}, {}, 1e-9, pts, tris);
    ASSERT_FALSE(pieces.empty());
    for (const Loop2 &p : pieces)
        for (size_t i = 0; i < p.size(); ++i)
            for (size_t j = i + 1; j < p.size(); ++j) EXPECT_NE(p[i], p[j]) << "a piece passes a point twice";
    std::mt19937 rng(5);
    expect_tiling(loop({{0, 0}, {1, -1}, {2, 0}, {1, 1}}), {}, pieces, rng, "diamond");
}

// A face two triangles wide and narrower than the tolerance (0.0056 here):
// both middle corners lie within it of the long diagonal. Dropping the
// first left the other on the wrong side, a clockwise triangle, and the
// face was taken for a hole without an outer boundary (an internal error
// on a noisy cylinder merged with a coplanar distance of 0.003).
TEST(SimplifyLoop, ALoopNarrowerThanTheToleranceKeepsItsTurn) {
    const Loop2 kite = loop({{0.010339, 0.048857}, {-0.003533, 0.000809}, {-0.006587, -0.049716}, {0.001658, -0.000376}});
    ASSERT_GT(twice_signed_area(kite), 0);
    Loop2 kept;
    for (size_t i : simplify_loop(kite, 0.0056)) kept.push_back(kite[i]);
    ASSERT_GE(kept.size(), 3u);
    EXPECT_GT(twice_signed_area(kept), 0);
}

// Slivers 1e6 from the origin, a micrometre wide and narrower than the
// tolerance: the products of large coordinates round by more than their
// area, and judged about the origin the turn came out wrong for one in
// eight. Judged about a corner of the loop (as here), none may flip.
TEST(SimplifyLoop, SliversFarFromTheOriginKeepTheirTurn) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    auto area_about = [](const Loop2 &l, const V2 &o) {
        Loop2 m;
        for (const V2 &p : l) m.push_back(p - o);
        return twice_signed_area(m);
    };
    int simplified = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const double off = 1e6, w = 1e-6 * (1 + u(rng)), tol = 1e-5;
        Loop2 l;
        for (int k = 0; k < 20; ++k) l.emplace_back(off + k * 0.05, off + u(rng) * w * 0.3);
        for (int k = 19; k >= 0; --k) l.emplace_back(off + k * 0.05, off + w + u(rng) * w * 0.3);
        const auto keep = simplify_loop(l, tol);
        if (keep.size() == l.size()) continue;
        ++simplified;
        Loop2 kept;
        for (size_t i : keep) kept.push_back(l[i]);
        const double before = area_about(l, l[0]), after = area_about(kept, l[0]);
        EXPECT_TRUE((before > 0 && after > 0) || (before < 0 && after < 0)) << "trial " << trial;
    }
    EXPECT_GT(simplified, 100);
}

// Each corner is judged with its neighbours, which move as corners go: on
// a finely divided circle every corner lies within the tolerance of its
// neighbours' chord, and dropping them in turn walked the loop off the
// circle by several tolerances. Every corner dropped must stay within the
// tolerance of the loop that is left.
TEST(SimplifyLoop, DroppedCornersStayWithinTheToleranceOfTheLoop) {
    Loop2 circle;
    for (int i = 0; i < 400; ++i) circle.emplace_back(std::cos(2 * M_PI * i / 400), std::sin(2 * M_PI * i / 400));
    const double tol = 1e-3;  // 8 times the sagitta over two segments: it came out 2.5 tol off
    Loop2 kept;
    for (size_t i : simplify_loop(circle, tol)) kept.push_back(circle[i]);
    EXPECT_LT(kept.size(), 400u);  // it does simplify
    double worst = 0;
    for (const V2 &p : circle) worst = std::max(worst, distance_to_loop(p, kept));
    EXPECT_LE(worst, tol);
}

// Triangles that overlap (two run the edge 0-1 the same way: a fold no
// repaired mesh has, kept out of the map's reach): no merge across that
// edge, in either direction, so each comes back as it was.
TEST(ConvexDecomposition, AnEdgeTwoTrianglesRunTheSameWayIsNotMergedAcross) {
    const std::vector<V2> pts = {V2(0, 0), V2(1, 0), V2(0.5, 1), V2(0.6, 0.8), V2(0.5, -1)};
    const std::vector<std::array<uint32_t, 3>> tris = {{0, 1, 2}, {0, 1, 3}, {1, 0, 4}};
    const auto pieces = convex_decomposition({}, {}, 1e-9, pts, tris);
    ASSERT_EQ(pieces.size(), 3u);
    for (const Loop2 &p : pieces) EXPECT_EQ(p.size(), 3u);
}

// Straight runs are decided from a wedge of directions kept for the run's
// first corner, other cases by walking the run: on squares whose sides
// are runs of corners jittered across (below and above the tolerance) and
// along them (some backwards), every corner dropped stays within the
// tolerance of what is kept; a square of exactly collinear runs keeps its
// four corners.
TEST(SimplifyLoop, RunsOfCornersStayWithinTheTolerance) {
    std::mt19937 rng(11);
    for (int trial = 0; trial < 60; ++trial) {
        const double tol = 1e-3, across = (trial % 3 == 0 ? 0.5 : trial % 3 == 1 ? 1.2 : 3.0) * tol;
        const int per_side = 50 + trial * 10;
        std::uniform_real_distribution<double> jitter(-across, across), along(-0.3, 1.0);
        Loop2 l;
        for (int s = 0; s < 4; ++s)
            for (int k = 0; k < per_side; ++k) {
                const double t = (k + (k > 0 && k % 7 == 0 ? along(rng) : 0.0)) / per_side, j = k == 0 ? 0 : jitter(rng);
                const V2 p = s == 0 ? V2(t, j) : s == 1 ? V2(1 + j, t) : s == 2 ? V2(1 - t, 1 + j) : V2(j, 1 - t);
                l.push_back(p);
            }
        Loop2 kept;
        for (size_t i : simplify_loop(l, tol)) kept.push_back(l[i]);
        double worst = 0;
        for (const V2 &p : l) worst = std::max(worst, distance_to_loop(p, kept));
        EXPECT_LE(worst, tol) << "trial " << trial;
        EXPECT_LT(kept.size(), l.size()) << "trial " << trial;
    }
    Loop2 square;
    for (int s = 0; s < 4; ++s)
        for (int k = 0; k < 5000; ++k) {
            const double t = k / 5000.0;
            square.push_back(s == 0 ? V2(t, 0) : s == 1 ? V2(1, t) : s == 2 ? V2(1 - t, 1) : V2(0, 1 - t));
        }
    EXPECT_EQ(simplify_loop(square, 1e-9).size(), 4u);
}

// A 19-corner outline of a scan's face (a jagged staircase, from a review's
// fuzzing): a corner lying on an ear's diagonal tested outside it by
// rounding, the ears overlapped, the turned-over last triangle was dropped,
// and the pieces came to 3.6% more than the outline's area. Ear clipping
// now checks that its ears tile the polygon.
TEST(ConvexDecomposition, EarsThatOverlapAreNotKept) {
    const Loop2 outline = loop({
                           {-0.005112593348340827, 0.062628946532229904},
                           {-0.005112593348340827, 0.045387583789036186},
                           {-0.022353642883094525, 0.045387321505007724},
                           {-0.022353642883094525, 0.028146018366266502},
                           {-0.039594692417848222, 0.028145756082238037},
                           {-0.022353642883094525, 0.010904715227525279},
                           {-0.022353642883094525, -0.023577950654409662},
                           {-0.03961568111413212, -0.023569311654371164},
                           {-0.022353642883094525, -0.040819253793150878},
                           {0.012132187843637102, -0.040820286538285816},
                           {0.029369565324742344, -0.058059829683352472},
                           {0.029369565324742344, -0.0063358606626763084},
                           {0.012128515789988643, -0.0063361229467047741},
                           {-0.005112593348340827, 0.010904977511553745},
                           {-0.005112593348340827, 0.02814628065029497},
                           {0.012128515789988643, 0.028146542935230171},
                           {0.029369565324742344, 0.010905502080517413},
                           {0.029369565324742344, 0.045388108357999855},
                           {0.012128515789988643, 0.045387846073971387}});
    const auto pieces = convex_decomposition(outline, {}, 1.4308e-6, {}, {});
    ASSERT_FALSE(pieces.empty());
    double area = 0;
    for (const auto &p : pieces) area += twice_signed_area(p) / 2;
    EXPECT_NEAR(area, twice_signed_area(outline) / 2, 1e-12);
}

// ---- loop_is_clear: whether a straightened outline may replace the exact one

using fcg::polyhedron::loop_is_clear;

TEST(LoopIsClear, KnownLoops) {
    const Loop2 square = loop({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    EXPECT_TRUE(loop_is_clear(square, {}));
    EXPECT_TRUE(loop_is_clear(square, {loop({{0.4, 0.4}, {0.4, 0.6}, {0.6, 0.6}, {0.6, 0.4}})}));  // a hole inside
    EXPECT_FALSE(loop_is_clear(loop({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), {}));                        // a bow tie
    EXPECT_FALSE(loop_is_clear(square, {loop({{0.9, 0.4}, {0.9, 0.6}, {1.2, 0.6}, {1.2, 0.4}})}));  // a hole across an edge
    EXPECT_FALSE(loop_is_clear(square, {loop({{0.5, 0.5}, {0.5, 0.7}, {1.0, 0.6}})}));             // touching an edge
    EXPECT_FALSE(loop_is_clear(square, {loop({{0.5, 0.5}, {0.5, 0.7}, {1.0, 1.0}})}));             // sharing a corner
    // A spike that folds back along its own edge, and one that passes a corner twice.
    EXPECT_FALSE(loop_is_clear(loop({{0, 0}, {2, 0}, {1, 0}, {1, 1}}), {}));
    EXPECT_FALSE(loop_is_clear(loop({{0, 0}, {2, 0}, {2, 2}, {1, 0}, {0, 2}}), {}));
    EXPECT_FALSE(loop_is_clear(loop({{0, 0}, {1, 0}, {1, 0}, {0, 1}}), {}));  // a repeated corner
    EXPECT_FALSE(loop_is_clear(loop({{0, 0}, {1, 0}}), {}));
    // The others' own edges are not compared: two holes touching each other.
    EXPECT_TRUE(loop_is_clear(square, {loop({{0.2, 0.2}, {0.2, 0.4}, {0.4, 0.4}}), loop({{0.4, 0.4}, {0.6, 0.4}, {0.6, 0.2}})}));
}

namespace {

// Whether segments ab and cd share a point, by exact rationals-free means:
// the parameter of each on the other, in long double, with ties counted.
bool segments_meet(const V2 &a, const V2 &b, const V2 &c, const V2 &d) {
    auto orient = [](const V2 &p, const V2 &q, const V2 &r) {
        const long double v = (static_cast<long double>(q.x()) - p.x()) * (static_cast<long double>(r.y()) - p.y()) -
                              (static_cast<long double>(q.y()) - p.y()) * (static_cast<long double>(r.x()) - p.x());
        return (v > 0) - (v < 0);
    };
    auto on = [](const V2 &p, const V2 &q, const V2 &r) {
        return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) && std::min(p.y(), q.y()) <= r.y() &&
               r.y() <= std::max(p.y(), q.y());
    };
    const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    return (o1 == 0 && on(a, b, c)) || (o2 == 0 && on(a, b, d)) || (o3 == 0 && on(c, d, a)) || (o4 == 0 && on(c, d, b));
}

// The same question asked of every pair of edges: non-consecutive edges of
// the loop, and each loop edge against every edge of the others, must not
// meet; consecutive ones must meet only at their shared corner.
bool brute_clear(const Loop2 &l, const std::vector<Loop2> &others) {
    const size_t n = l.size();
    if (n < 3) return false;
    for (size_t i = 0; i < n; ++i) {
        if (l[i] == l[(i + 1) % n]) return false;
        for (size_t j = i + 1; j < n; ++j) {
            const V2 &a = l[i], &b = l[(i + 1) % n], &c = l[j], &d = l[(j + 1) % n];
            const bool consecutive = j == i + 1 || (i == 0 && j == n - 1);
            if (!consecutive) {
                if (segments_meet(a, b, c, d)) return false;
                continue;
            }
            // Consecutive: the far end of one on the other (folding back).
            const V2 &shared = j == i + 1 ? b : a, &far_e = j == i + 1 ? a : b, &far_f = j == i + 1 ? d : c;
            const long double cross = (static_cast<long double>(far_e.x()) - shared.x()) * (far_f.y() - shared.y()) -
                                      (static_cast<long double>(far_e.y()) - shared.y()) * (far_f.x() - shared.x());
            if (cross == 0 && (far_e - shared).dot(far_f - shared) > 0) return false;
        }
        for (const Loop2 &o : others)
            for (size_t k = 0; k < o.size(); ++k)
                if (segments_meet(l[i], l[(i + 1) % n], o[k], o[(k + 1) % o.size()])) return false;
    }
    return true;
}

}  // namespace

// Random loops on a coarse grid (so that touching and collinear cases are
// common) and random others: the sweep agrees with the pairwise check.
TEST(LoopIsClear, AgreesWithEveryPairOnRandomGridLoops) {
    std::mt19937 rng(20261224);
    std::uniform_int_distribution<int> coord(0, 6), size(3, 9), count(0, 2);
    int clear = 0, total = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        auto random_loop = [&] {
            Loop2 l;
            for (int k = size(rng); k > 0; --k) l.emplace_back(coord(rng), coord(rng));
            return l;
        };
        // Half of the loops star-shaped about the grid's centre (mostly simple).
        Loop2 l = random_loop();
        if (trial % 2) {
            std::sort(l.begin(), l.end(), [](const V2 &p, const V2 &q) {
                return std::atan2(p.y() - 3.1, p.x() - 3.05) < std::atan2(q.y() - 3.1, q.x() - 3.05);
            });
        }
        std::vector<Loop2> others;
        for (int k = count(rng); k > 0; --k) others.push_back(random_loop());
        const bool expected = brute_clear(l, others);
        ASSERT_EQ(loop_is_clear(l, others), expected) << "trial " << trial;
        clear += expected, ++total;
    }
    // Both answers were asked for often.
    EXPECT_GT(clear, total / 20);
    EXPECT_LT(clear, total - total / 20);
}
