#include "polyhedron/polygon2d.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <set>

namespace fcg::polyhedron {
namespace {

double cross2(const Eigen::Vector2d &a, const Eigen::Vector2d &b) { return a.x() * b.y() - a.y() * b.x(); }
double orient(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &c) {
    return cross2(b - a, c - a);
}

// Distance-like turn test: > tol means a strict left turn at b.
double turn(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &c) {
    const double len = std::max((c - a).norm(), 1e-300);
    return orient(a, b, c) / len;  // signed distance of b from line a-c, up to sign
}

bool segments_cross(const Eigen::Vector2d &p1, const Eigen::Vector2d &p2, const Eigen::Vector2d &q1,
                    const Eigen::Vector2d &q2) {
    const double d1 = orient(q1, q2, p1), d2 = orient(q1, q2, p2);
    const double d3 = orient(p1, p2, q1), d4 = orient(p1, p2, q2);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

bool inside_triangle(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b,
                     const Eigen::Vector2d &c) {
    return orient(a, b, p) >= 0 && orient(b, c, p) >= 0 && orient(c, a, p) >= 0;
}

// A polygon vertex: its position and the id of the original point, which
// bridged-in holes duplicate.
struct PVert {
    Eigen::Vector2d p;
    uint32_t id;
};

// Join the holes into the outer loop with bridges (rightmost hole first).
bool bridge_holes(std::vector<PVert> &poly, std::vector<std::vector<PVert>> holes) {
    std::sort(holes.begin(), holes.end(), [](const auto &a, const auto &b) {
        auto mx = [](const std::vector<PVert> &h) {
            double m = -INFINITY;
            for (const auto &v : h) m = std::max(m, v.p.x());
            return m;
        };
        return mx(a) > mx(b);
    });
    for (std::size_t hi = 0; hi < holes.size(); ++hi) {
        const std::vector<PVert> &hole = holes[hi];
        std::size_t hm = 0;
        for (std::size_t i = 1; i < hole.size(); ++i)
            if (hole[i].p.x() > hole[hm].p.x()) hm = i;
        const Eigen::Vector2d m = hole[hm].p;
        // The nearest polygon vertex that m sees: no polygon or hole edge crosses the bridge.
        std::size_t best = poly.size();
        double best_d = INFINITY;
        for (std::size_t i = 0; i < poly.size(); ++i) {
            const double d = (poly[i].p - m).squaredNorm();
            if (d >= best_d) continue;
            bool blocked = false;
            for (std::size_t j = 0; j < poly.size() && !blocked; ++j)
                blocked = segments_cross(m, poly[i].p, poly[j].p, poly[(j + 1) % poly.size()].p);
            // The holes not bridged in yet block it too (this one included).
            for (std::size_t k = hi; k < holes.size() && !blocked; ++k)
                for (std::size_t j = 0; j < holes[k].size() && !blocked; ++j)
                    blocked = segments_cross(m, poly[i].p, holes[k][j].p, holes[k][(j + 1) % holes[k].size()].p);
            if (!blocked) { best = i; best_d = d; }
        }
        if (best == poly.size()) return false;
        std::vector<PVert> merged(poly.begin(), poly.begin() + best + 1);
        for (std::size_t k = 0; k <= hole.size(); ++k) merged.push_back(hole[(hm + k) % hole.size()]);
        merged.push_back(poly[best]);
        merged.insert(merged.end(), poly.begin() + best + 1, poly.end());
        poly.swap(merged);
    }
    return true;
}

// Ear clipping of a (weakly) simple counter-clockwise polygon; triangles as
// indices into poly.
bool ear_clip(const std::vector<PVert> &poly, std::vector<std::array<uint32_t, 3>> &out) {
    std::vector<uint32_t> idx(poly.size());
    std::iota(idx.begin(), idx.end(), 0u);
    std::size_t guard = 0;
    while (idx.size() > 3) {
        bool clipped = false;
        for (std::size_t i = 0; i < idx.size() && !clipped; ++i) {
            const uint32_t a = idx[(i + idx.size() - 1) % idx.size()], b = idx[i], c = idx[(i + 1) % idx.size()];
            if (orient(poly[a].p, poly[b].p, poly[c].p) <= 0) continue;  // reflex or flat: not an ear
            bool empty = true;
            for (uint32_t j : idx) {
                if (j == a || j == b || j == c) continue;
                if (poly[j].id == poly[a].id || poly[j].id == poly[b].id || poly[j].id == poly[c].id) continue;
                if (inside_triangle(poly[j].p, poly[a].p, poly[b].p, poly[c].p)) { empty = false; break; }
            }
            if (!empty) continue;
            out.push_back({a, b, c});
            idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(i));
            clipped = true;
        }
        if (!clipped) {
            // Only flat (collinear) corners are left, or numerics failed.
            if (++guard > 2) return false;
            for (std::size_t i = 0; i < idx.size(); ++i) {
                const uint32_t a = idx[(i + idx.size() - 1) % idx.size()], b = idx[i], c = idx[(i + 1) % idx.size()];
                if (std::abs(orient(poly[a].p, poly[b].p, poly[c].p)) == 0) {
                    idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(i));
                    break;
                }
            }
        }
    }
    if (idx.size() == 3 && orient(poly[idx[0]].p, poly[idx[1]].p, poly[idx[2]].p) > 0)
        out.push_back({idx[0], idx[1], idx[2]});
    // The ears must tile the polygon: a corner lying on an ear's diagonal
    // may test outside it by rounding, and then ears overlap and the last
    // triangle comes out turned over (a 19-corner outline of a scan's face
    // got pieces of 3.6% more than its area). Their areas then add up to
    // more than the polygon's.
    double twice = 0, sum = 0, size = 0;
    for (std::size_t i = 0; i < poly.size(); ++i) twice += cross2(poly[i].p, poly[(i + 1) % poly.size()].p);
    for (const auto &t : out) {
        const double a = orient(poly[t[0]].p, poly[t[1]].p, poly[t[2]].p);
        sum += a;
        size += std::abs(a);
    }
    return std::abs(sum - twice) <= 1e-9 * size;
}

// Hertel–Mehlhorn: drop diagonals while both ends stay convex. Pieces are
// cycles of point ids; `pts` maps ids to positions. Each step merges across
// the first droppable diagonal in (a, b) order of its directed edges.
//
// This finds the same diagonals as rebuilding the edge map and scanning it
// from the start after every merge (which took minutes for a cap of a few
// thousand corners), because a merge changes whether an edge can be dropped
// only at the merged diagonal's two ends: elsewhere each corner keeps its
// two neighbours. (The shared-corner test below looks at whole pieces, but
// a merge only adds corners to a piece, so it can only refuse more later,
// never accept an edge it refused.) So after a merge only the (at most
// eight) edges at those ends that lie before it are looked at again, and
// the scan goes on.
// Pieces keep their slots, and the emptied ones are dropped at the end,
// so the pieces come out in the order the rebuilding scan left them.
std::vector<std::vector<uint32_t>> hertel_mehlhorn(std::vector<std::vector<uint32_t>> pieces,
                                                   const std::vector<Eigen::Vector2d> &pts, double tol) {
    using Edge = std::pair<uint32_t, uint32_t>;
    std::map<Edge, std::size_t> directed;  // edge a->b: its piece
    // Edges that two pieces run the same way: the triangles overlap there (a
    // folded region), and a merge across them would leave the map wrong.
    std::set<Edge> twice;
    for (std::size_t p = 0; p < pieces.size(); ++p)
        for (std::size_t k = 0; k < pieces[p].size(); ++k) {
            const Edge e{pieces[p][k], pieces[p][(k + 1) % pieces[p].size()]};
            if (!directed.emplace(e, p).second) twice.insert(e);
        }
    auto position = [](const std::vector<uint32_t> &cycle, uint32_t v) {
        return static_cast<std::size_t>(std::find(cycle.begin(), cycle.end(), v) - cycle.begin());
    };
    std::vector<uint32_t> seen(pts.size(), 0);  // stamp per point id: in P
    uint32_t stamp = 0;
    // Whether the diagonal a->b of piece p can go (its twin in another piece q).
    auto droppable = [&](const Edge &edge, std::size_t p, std::size_t &q) {
        auto twin = directed.find({edge.second, edge.first});
        if (twin == directed.end()) return false;
        q = twin->second;
        if (q == p) return false;
        if (!twice.empty() && (twice.count(edge) || twice.count(twin->first))) return false;
        const auto &P = pieces[p], &Q = pieces[q];
        const uint32_t a = edge.first, b = edge.second;
        const std::size_t ia = position(P, a), ja = position(Q, a), jb = position(Q, b);
        const std::size_t ib = (ia + 1) % P.size();
        const uint32_t a_prev = P[(ia + P.size() - 1) % P.size()], a_next = Q[(ja + 1) % Q.size()];
        const uint32_t b_prev = Q[(jb + Q.size() - 1) % Q.size()], b_next = P[(ib + 1) % P.size()];
        if (!(turn(pts[a_prev], pts[a], pts[a_next]) >= -tol && turn(pts[b_prev], pts[b], pts[b_next]) >= -tol))
            return false;
        // Pieces that share a corner besides a and b (where the face's region
        // touches itself, or at corners flat within tol) would merge into a
        // cycle passing a point twice: not a convex piece, and position()
        // could no longer find its corners.
        ++stamp;
        for (uint32_t v : P) seen[v] = stamp;
        for (uint32_t v : Q)
            if (v != a && v != b && seen[v] == stamp) return false;
        return true;
    };
    auto it = directed.begin();
    while (it != directed.end()) {
        std::size_t q = 0;
        if (!droppable(it->first, it->second, q)) {
            ++it;
            continue;
        }
        const Edge edge = it->first;
        const std::size_t p = it->second;
        const uint32_t a = edge.first, b = edge.second;
        // Merged cycle: P from b round to a, then Q after a round to before b.
        const auto &P = pieces[p], &Q = pieces[q];
        const std::size_t ib = (position(P, a) + 1) % P.size(), ja = position(Q, a);
        std::vector<uint32_t> m;
        for (std::size_t k = 0; k < P.size(); ++k) m.push_back(P[(ib + k) % P.size()]);
        for (std::size_t k = 1; k + 1 < Q.size(); ++k) m.push_back(Q[(ja + k) % Q.size()]);
        for (std::size_t k = 0; k < Q.size(); ++k) directed[{Q[k], Q[(k + 1) % Q.size()]}] = p;
        directed.erase({b, a});
        it = directed.erase(directed.find(edge));
        pieces[p] = std::move(m);
        pieces[q].clear();
        // The edges at a and b, both ways, that come before the merged one.
        const auto &M = pieces[p];
        std::vector<Edge> again;
        for (uint32_t v : {a, b}) {
            const std::size_t k = position(M, v);
            const uint32_t prev = M[(k + M.size() - 1) % M.size()], next = M[(k + 1) % M.size()];
            for (const Edge &e : {Edge{prev, v}, Edge{v, next}, Edge{v, prev}, Edge{next, v}})
                if (e < edge && directed.count(e)) again.push_back(e);
        }
        std::sort(again.begin(), again.end());
        for (const Edge &e : again) {
            std::size_t unused = 0;
            if (droppable(e, directed.at(e), unused)) {
                it = directed.find(e);
                break;
            }
        }
    }
    pieces.erase(std::remove_if(pieces.begin(), pieces.end(), [](const auto &c) { return c.empty(); }),
                 pieces.end());
    return pieces;
}

}  // namespace

double twice_signed_area(const Loop2 &loop) {
    double a = 0;
    for (std::size_t i = 0; i < loop.size(); ++i) a += cross2(loop[i], loop[(i + 1) % loop.size()]);
    return a;
}

std::vector<std::size_t> simplify_loop(const Loop2 &loop, double tolerance) {
    const std::size_t n = loop.size();
    std::vector<std::size_t> keep(n);
    std::iota(keep.begin(), keep.end(), std::size_t{0});
    // Whether every corner of the loop from ia to ic (cyclically, both ends
    // excluded) lies within tolerance of the segment from ia to ic. Judging
    // only the corner removed against its current neighbours let the loop
    // drift: on a scan's jagged boundary, with a coplanar distance of its
    // noise, each removal moved it up to the tolerance further, and faces
    // came out with half or one and a half times their triangles' area.
    auto walk = [&](std::size_t ia, std::size_t ic) {
        const Eigen::Vector2d &a = loop[ia], &c = loop[ic];
        const Eigen::Vector2d e = c - a;
        const double len2 = e.squaredNorm();
        for (std::size_t k = (ia + 1) % n; k != ic; k = (k + 1) % n) {
            const double t = len2 > 0 ? std::clamp((loop[k] - a).dot(e) / len2, 0.0, 1.0) : 0.0;
            if ((loop[k] - (a + t * e)).norm() > tolerance) return false;
        }
        return true;
    };
    // Along a straight run the left end stays while the right one advances,
    // and walking the whole gap each time took 21 s for an outline of 50,000
    // corners a side. So the corners seen from the left end a are kept as a
    // wedge of directions: a corner p farther than the tolerance from a is
    // within it of segment a-c only if the angle between c - a and p - a is
    // at most asin(tol / |p - a|), and is whenever also |c - a| >= |p - a|. The
    // wedge decides the clear cases (bounds widened and narrowed by far more
    // than their rounding); the walk decides the rest.
    struct Wedge {
        std::size_t anchor = SIZE_MAX, end = 0;  // corners (anchor, end) are in
        double ref = 0, lo_in = 0, hi_in = 0, lo_out = 0, hi_out = 0, farthest = 0;
        bool any = false;  // some corner farther than the tolerance from the anchor
    } w;
    auto spans = [&](std::size_t ia, std::size_t ic) {
        const Eigen::Vector2d &a = loop[ia];
        if (w.anchor != ia) w = Wedge{ia, (ia + 1) % n};
        if ((ic + n - ia) % n < (w.end + n - ia) % n) return walk(ia, ic);  // holds corners past ic
        for (; w.end != ic; w.end = (w.end + 1) % n) {
            const Eigen::Vector2d v = loop[w.end] - a;
            const double r = v.norm();
            if (r <= tolerance) continue;  // within it of a, whatever c is
            const double angle = std::atan2(v.y(), v.x());
            if (!w.any) w.ref = angle, w.lo_in = w.lo_out = -INFINITY, w.hi_in = w.hi_out = INFINITY;
            w.any = true;
            const double rel = std::remainder(angle - w.ref, 2 * M_PI), half = std::asin(tolerance / r);
            w.lo_in = std::max(w.lo_in, rel - (half * (1 - 1e-9) - 1e-12));
            w.hi_in = std::min(w.hi_in, rel + (half * (1 - 1e-9) - 1e-12));
            w.lo_out = std::max(w.lo_out, rel - (half * (1 + 1e-9) + 1e-12));
            w.hi_out = std::min(w.hi_out, rel + (half * (1 + 1e-9) + 1e-12));
            w.farthest = std::max(w.farthest, r);
        }
        if (!w.any) return true;
        const Eigen::Vector2d e = loop[ic] - a;
        const double rel = std::remainder(std::atan2(e.y(), e.x()) - w.ref, 2 * M_PI);
        if (rel < w.lo_out || rel > w.hi_out) return false;
        if (rel >= w.lo_in && rel <= w.hi_in && e.norm() >= w.farthest) return true;
        return walk(ia, ic);
    };
    bool changed = true;
    while (changed && keep.size() > 3) {
        changed = false;
        for (std::size_t i = 0; i < keep.size() && keep.size() > 3; ++i) {
            const std::size_t ia = keep[(i + keep.size() - 1) % keep.size()], ic = keep[(i + 1) % keep.size()];
            const auto &a = loop[ia];
            const auto &b = loop[keep[i]];
            const auto &c = loop[ic];
            const bool duplicate = (b - a).norm() <= tolerance;
            // On the line a-c and between a and c (a spike back is not collinear).
            const bool collinear = std::abs(turn(a, b, c)) <= tolerance && (b - a).dot(c - b) > 0;
            if ((duplicate || collinear) && spans(ia, ic)) {
                keep.erase(keep.begin() + static_cast<std::ptrdiff_t>(i));
                changed = true;
                --i;
            }
        }
    }
    // A loop narrower than the tolerance (a sliver face, which a coplanar
    // tolerance of a scan's noise leaves between larger faces) can lose the
    // corners of both its sides and come out turned the other way, a hole
    // without an outer boundary: a loop whose signed area would change sign
    // (or vanish), or had none, is kept as it is. The areas are taken about
    // the loop's first corner: about the origin, a sliver 1e6 away had the
    // sign of its area wrong more often than right.
    if (keep.size() == n) return keep;
    const Eigen::Vector2d &o = loop[0];
    double before = 0, after = 0;  // twice the signed areas
    for (std::size_t i = 0; i < n; ++i) before += cross2(loop[i] - o, loop[(i + 1) % n] - o);
    for (std::size_t i = 0, m = keep.size(); i < m; ++i) after += cross2(loop[keep[i]] - o, loop[keep[(i + 1) % m]] - o);
    if (!((before > 0 && after > 0) || (before < 0 && after < 0))) {
        keep.resize(loop.size());
        std::iota(keep.begin(), keep.end(), std::size_t{0});
    }
    return keep;
}

bool loop_is_clear(const Loop2 &loop, const std::vector<Loop2> &others) {
    // The edges by the smallest x they reach, swept: only edges whose x
    // ranges overlap are compared. Loop 0 is `loop`, 1.. the others.
    struct Edge {
        Eigen::Vector2d a, b;
        double lo, hi;
        std::size_t loop, index, count;
    };
    std::vector<Edge> edges;
    auto add = [&](const Loop2 &q, std::size_t l) {
        for (std::size_t i = 0; i < q.size(); ++i) {
            const Eigen::Vector2d &a = q[i], &b = q[(i + 1) % q.size()];
            edges.push_back({a, b, std::min(a.x(), b.x()), std::max(a.x(), b.x()), l, i, q.size()});
        }
    };
    if (loop.size() < 3) return false;
    for (std::size_t i = 0; i < loop.size(); ++i)
        if (loop[i] == loop[(i + 1) % loop.size()]) return false;
    add(loop, 0);
    for (std::size_t l = 0; l < others.size(); ++l) add(others[l], l + 1);
    std::sort(edges.begin(), edges.end(), [](const Edge &x, const Edge &y) { return x.lo < y.lo; });
    auto within = [](const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &c) {
        return std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= c.y() &&
               c.y() <= std::max(a.y(), b.y());
    };
    for (std::size_t i = 0; i < edges.size(); ++i)
        for (std::size_t j = i + 1; j < edges.size() && edges[j].lo <= edges[i].hi; ++j) {
            const Edge &e = edges[i], &f = edges[j];
            if (e.loop != 0 && f.loop != 0) continue;
            const double d1 = orient(e.a, e.b, f.a), d2 = orient(e.a, e.b, f.b);
            if (e.loop == f.loop && ((e.index + 1) % e.count == f.index || (f.index + 1) % f.count == e.index)) {
                // Consecutive: they share a corner, and meet elsewhere only
                // when the other ends fold back onto one line.
                const bool e_first = (e.index + 1) % e.count == f.index;
                const Eigen::Vector2d &f_far = e_first ? f.b : f.a, &e_far = e_first ? e.a : e.b;
                const Eigen::Vector2d &shared = e_first ? e.b : e.a;
                if (orient(e_far, shared, f_far) == 0 && (e_far - shared).dot(f_far - shared) > 0) return false;
                continue;
            }
            if (segments_cross(e.a, e.b, f.a, f.b)) return false;
            const double d3 = orient(f.a, f.b, e.a), d4 = orient(f.a, f.b, e.b);
            if ((d1 == 0 && within(e.a, e.b, f.a)) || (d2 == 0 && within(e.a, e.b, f.b)) ||
                (d3 == 0 && within(f.a, f.b, e.a)) || (d4 == 0 && within(f.a, f.b, e.b)))
                return false;  // touching
        }
    return true;
}

bool is_convex(const Loop2 &loop, double tolerance) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
        const auto &a = loop[(i + loop.size() - 1) % loop.size()], &b = loop[i], &c = loop[(i + 1) % loop.size()];
        if (turn(a, b, c) < -tolerance) return false;
    }
    return true;
}

std::vector<Loop2> convex_decomposition(const Loop2 &outer, const std::vector<Loop2> &holes, double tolerance,
                                        const std::vector<Eigen::Vector2d> &fallback_points,
                                        const std::vector<std::array<uint32_t, 3>> &fallback_triangles) {
    std::vector<Eigen::Vector2d> pts;
    std::vector<PVert> poly;
    for (const auto &p : outer) { poly.push_back({p, static_cast<uint32_t>(pts.size())}); pts.push_back(p); }
    std::vector<std::vector<PVert>> hv;
    for (const auto &h : holes) {
        hv.emplace_back();
        for (const auto &p : h) { hv.back().push_back({p, static_cast<uint32_t>(pts.size())}); pts.push_back(p); }
    }
    // Hertel–Mehlhorn keeps the triangulation's diagonals it cannot drop, so
    // the triangulation decides how many pieces remain (an L needs its
    // diagonal from the reflex corner). Ear clipping from a few different
    // starting corners and keeping the fewest pieces finds it in practice.
    std::vector<std::vector<uint32_t>> pieces;
    if (bridge_holes(poly, hv)) {
        const std::size_t tries = std::min<std::size_t>(poly.size(), 16);
        for (std::size_t start = 0; start < tries; ++start) {
            std::vector<PVert> rotated(poly.begin() + static_cast<std::ptrdiff_t>(start), poly.end());
            rotated.insert(rotated.end(), poly.begin(), poly.begin() + static_cast<std::ptrdiff_t>(start));
            std::vector<std::array<uint32_t, 3>> tris;
            if (!ear_clip(rotated, tris)) continue;
            std::vector<std::vector<uint32_t>> tri_pieces;
            for (const auto &t : tris) tri_pieces.push_back({rotated[t[0]].id, rotated[t[1]].id, rotated[t[2]].id});
            auto merged = hertel_mehlhorn(std::move(tri_pieces), pts, tolerance);
            if (pieces.empty() || merged.size() < pieces.size()) pieces = std::move(merged);
        }
    }
    if (pieces.empty()) {
        pts = fallback_points;
        for (const auto &t : fallback_triangles) pieces.push_back({t[0], t[1], t[2]});
        pieces = hertel_mehlhorn(std::move(pieces), pts, tolerance);
    }
    std::vector<Loop2> out;
    for (const auto &piece : pieces) {
        Loop2 loop;
        for (uint32_t id : piece) loop.push_back(pts[id]);
        Loop2 clean;
        for (std::size_t i : simplify_loop(loop, tolerance)) clean.push_back(loop[i]);
        if (clean.size() >= 3 && twice_signed_area(clean) > 0) out.push_back(std::move(clean));
    }
    return out;
}

}  // namespace fcg::polyhedron
