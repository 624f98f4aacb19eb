#include "polyhedron/reflex_chords.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <utility>

namespace fcg::polyhedron {
namespace {

using V2 = Eigen::Vector2d;

double cross2(const V2 &a, const V2 &b) { return a.x() * b.y() - a.y() * b.x(); }

// As polygon2d.cpp's turn test: the signed distance of b from the line a-c,
// positive for a left turn.
double turn(const V2 &a, const V2 &b, const V2 &c) {
    return cross2(b - a, c - a) / std::max((c - a).norm(), 1e-300);
}

// Whether a loop without right turns goes round once (a walk gone wrong
// could go round twice, as a pentagram does, turning left everywhere).
bool winds_once(const Loop2 &l) {
    double turning = 0;
    for (size_t i = 0; i < l.size(); ++i) {
        const V2 e1 = l[i] - l[(i + l.size() - 1) % l.size()], e2 = l[(i + 1) % l.size()] - l[i];
        turning += std::atan2(cross2(e1, e2), e1.dot(e2));
    }
    return std::abs(turning - 2 * M_PI) < 1e-6;
}

// Points closer than the tolerance along a chord or an edge become one; the
// lowest index (a corner of the polygon before any new point) represents them.
struct UnionFind {
    std::vector<int> parent;
    int find(int x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    }
    void unite(int a, int b) {
        a = find(a), b = find(b);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
};

// Points on a segment from `a` to `b` (length `len`) by their distance from
// a, ends included, in order; neighbours within tol are united.
std::vector<int> chain(int a, int b, double len, std::vector<std::pair<double, int>> mids, double tol,
                       UnionFind &uf) {
    mids.emplace_back(0.0, a);
    mids.emplace_back(len, b);
    std::stable_sort(mids.begin(), mids.end(),
                     [](const auto &x, const auto &y) { return x.first < y.first; });
    std::vector<int> seq;
    for (size_t k = 0; k < mids.size(); ++k) {
        if (k > 0 && mids[k].first - mids[k - 1].first <= tol) uf.unite(mids[k - 1].second, mids[k].second);
        seq.push_back(mids[k].second);
    }
    return seq;
}

struct Chord {
    int from, to;
    V2 o, d;  // from's point, unit direction
    double len;
    std::vector<std::pair<double, int>> mids;  // chord ends on it: (distance from o, point)
};

}  // namespace

std::optional<std::vector<Loop2>> reflex_chord_split(const Loop2 &outer, const std::vector<Loop2> &holes,
                                                     double tol) {
    // ---- the boundary: corner i starts edge i; the region lies left of every edge.
    std::vector<V2> pts;
    std::vector<int> next_of, prev_of;
    double twice_area = 0, perimeter = 0;
    auto add_loop = [&](const Loop2 &l) {
        const int base = static_cast<int>(pts.size()), m = static_cast<int>(l.size());
        for (int i = 0; i < m; ++i) {
            pts.push_back(l[i]);
            prev_of.push_back(base + (i + m - 1) % m);
            next_of.push_back(base + (i + 1) % m);
            perimeter += (l[(i + 1) % m] - l[i]).norm();
        }
        twice_area += twice_signed_area(l);
    };
    add_loop(outer);
    for (const Loop2 &h : holes) add_loop(h);
    const int nb = static_cast<int>(pts.size());
    std::vector<std::vector<std::pair<double, int>>> edge_mids(nb);  // chord ends inside edge i: (distance from i)

    // ---- one chord per reflex corner, to the first boundary point its incoming edge's extension meets.
    std::vector<Chord> chords;
    for (int v = 0; v < nb; ++v) {
        const V2 a = pts[prev_of[v]], b = pts[v];  // copies: pts grows below
        if (!(turn(a, b, pts[next_of[v]]) < -tol)) continue;
        const V2 d = (b - a).normalized();
        double best_t = std::numeric_limits<double>::infinity();
        int best_vertex = -1, best_edge = -1;
        double best_s = 0;
        for (int e = 0; e < nb; ++e) {
            const int p = e, q = next_of[e];
            if (p == v || q == v) continue;
            const V2 r = pts[q] - pts[p];
            const double rl = r.norm(), den = cross2(d, r);
            if (!(std::abs(den) > 1e-12 * rl)) continue;  // parallel: its ends are tried below
            const V2 w = pts[p] - b;
            const double t = cross2(w, r) / den, s = cross2(w, d) / den;
            if (!(t > tol) || s * rl < -tol || s * rl > rl + tol || !(t < best_t)) continue;
            best_t = t, best_edge = e, best_vertex = -1, best_s = std::clamp(s, 0.0, 1.0);
        }
        for (int w = 0; w < nb; ++w) {  // corners on the ray (within tol), edges along it included
            if (w == v) continue;
            const V2 rel = pts[w] - b;
            const double t = rel.dot(d);
            if (!(t > tol) || std::abs(cross2(d, rel)) > tol || !(t < best_t)) continue;
            best_t = t, best_vertex = w, best_edge = -1;
        }
        int to = best_vertex;
        if (best_edge >= 0) {
            const int p = best_edge, q = next_of[best_edge];
            const double el = (pts[q] - pts[p]).norm();
            if (best_s * el <= tol) {
                to = p;
            } else if ((1 - best_s) * el <= tol) {
                to = q;
            } else {
                to = static_cast<int>(pts.size());
                pts.push_back(pts[p] + best_s * (pts[q] - pts[p]));
                edge_mids[best_edge].emplace_back(best_s * el, to);
            }
        }
        if (to < 0) return std::nullopt;  // a bounded region: every ray meets its boundary
        const double len = (pts[to] - b).norm();
        chords.push_back(Chord{v, to, b, (pts[to] - b) / len, len, {}});
    }

    // ---- where one chord ends on another, or two share a line.
    for (size_t i = 0; i < chords.size(); ++i)
        for (size_t j = i + 1; j < chords.size(); ++j) {
            Chord &A = chords[i], &B = chords[j];
            const V2 w = B.o - A.o;
            const double den = cross2(A.d, B.d);
            auto touch = [&](Chord &C, int id) {
                const double t = (pts[id] - C.o).dot(C.d);
                if (t > tol && t < C.len - tol && std::abs(cross2(C.d, pts[id] - C.o)) <= tol) C.mids.emplace_back(t, id);
            };
            if (std::abs(den) < 1e-12) {  // parallel: on one line they share their overlap
                touch(A, B.from), touch(A, B.to), touch(B, A.from), touch(B, A.to);
                continue;
            }
            const double t = cross2(w, B.d) / den, s = cross2(w, A.d) / den;
            if (t < -tol || t > A.len + tol || s < -tol || s > B.len + tol) continue;
            const bool a_end = t <= tol || t >= A.len - tol, b_end = s <= tol || s >= B.len - tol;
            if (a_end && b_end) continue;  // ends that meet: the same point, or united below
            if (a_end) {
                touch(B, t <= tol ? A.from : A.to);
            } else if (b_end) {
                touch(A, s <= tol ? B.from : B.to);
            } else {
                return std::nullopt;  // chords that cross: see the header
            }
        }

    // ---- the arrangement's edges, with near points united.
    UnionFind uf;
    uf.parent.resize(pts.size());
    std::iota(uf.parent.begin(), uf.parent.end(), 0);
    std::vector<std::vector<int>> boundary_runs, chord_runs;
    for (int e = 0; e < nb; ++e)
        boundary_runs.push_back(chain(e, next_of[e], (pts[next_of[e]] - pts[e]).norm(), edge_mids[e], tol, uf));
    for (const Chord &c : chords) chord_runs.push_back(chain(c.from, c.to, c.len, c.mids, tol, uf));
    for (int i = 1; i < nb; ++i)
        if (uf.find(i) < nb && uf.find(i) != i) return std::nullopt;  // two corners within tol: degenerate

    struct HalfEdge {
        int u, v;
        bool region_left;  // boundary edges one way, chords both ways
        bool visited = false;
    };
    std::vector<HalfEdge> hes;
    std::map<std::pair<int, int>, int> index;
    auto add = [&](int u, int v, bool region_left) {
        auto [it, fresh] = index.try_emplace({u, v}, static_cast<int>(hes.size()));
        if (fresh) hes.push_back(HalfEdge{u, v, region_left});
        return fresh;
    };
    for (const auto &run : boundary_runs)
        for (size_t k = 0; k + 1 < run.size(); ++k) {
            const int u = uf.find(run[k]), v = uf.find(run[k + 1]);
            if (u == v) continue;
            if (!add(u, v, true)) return std::nullopt;  // one boundary edge twice: loops that touch
        }
    for (const auto &run : boundary_runs)
        for (size_t k = 0; k + 1 < run.size(); ++k) {
            const int u = uf.find(run[k]), v = uf.find(run[k + 1]);
            if (u != v) add(v, u, false);
        }
    for (const auto &run : chord_runs)
        for (size_t k = 0; k + 1 < run.size(); ++k) {
            const int u = uf.find(run[k]), v = uf.find(run[k + 1]);
            if (u == v || index.count({u, v}) || index.count({v, u})) continue;  // along the boundary, or twice
            add(u, v, true);
            add(v, u, true);
        }

    // ---- cells: walk each half-edge with the region on its left, turning at
    // every point onto the next edge clockwise from the way back.
    std::vector<std::vector<std::pair<double, int>>> around(pts.size());
    for (const HalfEdge &h : hes) {
        const V2 r = pts[h.v] - pts[h.u];
        around[h.u].emplace_back(std::atan2(r.y(), r.x()), h.v);
    }
    for (auto &a : around) {
        std::sort(a.begin(), a.end());
        for (size_t k = 1; k < a.size(); ++k)
            if (a[k].first == a[k - 1].first) return std::nullopt;  // two edges one way: not split where they meet
    }
    std::vector<std::pair<double, Loop2>> cells;
    double cell_area = 0;
    for (size_t start = 0; start < hes.size(); ++start) {
        if (!hes[start].region_left || hes[start].visited) continue;
        Loop2 loop;
        size_t cur = start, steps = 0;
        do {
            HalfEdge &h = hes[cur];
            if (!h.region_left || h.visited || ++steps > hes.size()) return std::nullopt;
            h.visited = true;
            loop.push_back(pts[h.u]);
            const auto &a = around[h.v];
            const auto back = std::find_if(a.begin(), a.end(), [&](const auto &x) { return x.second == h.u; });
            if (back == a.end()) return std::nullopt;
            const size_t k = static_cast<size_t>(back - a.begin());
            const int w = a[(k + a.size() - 1) % a.size()].second;
            cur = static_cast<size_t>(index.at({h.v, w}));
        } while (cur != start);
        Loop2 clean;
        for (size_t i : simplify_loop(loop, tol)) clean.push_back(loop[i]);
        const double a2 = clean.size() >= 3 ? twice_signed_area(clean) : 0.0;
        double len = 0;
        for (size_t i = 0; i < loop.size(); ++i) len += (loop[(i + 1) % loop.size()] - loop[i]).norm();
        if (a2 <= 2 * tol * len) {  // a sliver thinner than tol (or rounding's): nothing to hold
            if (a2 < -2 * tol * len) return std::nullopt;
            cell_area += a2;
            continue;
        }
        if (!is_convex(clean, tol) || !winds_once(clean)) return std::nullopt;
        cell_area += a2;
        cells.emplace_back(a2, std::move(clean));
    }
    if (!(std::abs(cell_area - twice_area) <= 8 * tol * perimeter)) return std::nullopt;

    // ---- an order of their own: largest first, then by centroid; each from its lowest corner.
    auto lower = [](const V2 &x, const V2 &y) { return x.x() < y.x() || (x.x() == y.x() && x.y() < y.y()); };
    std::vector<std::pair<V2, size_t>> key;
    for (size_t i = 0; i < cells.size(); ++i) {
        Loop2 &c = cells[i].second;
        std::rotate(c.begin(), std::min_element(c.begin(), c.end(), lower), c.end());
        V2 m = V2::Zero();
        for (const V2 &p : c) m += p;
        key.emplace_back(m / static_cast<double>(c.size()), i);
    }
    std::sort(key.begin(), key.end(), [&](const auto &x, const auto &y) {
        if (cells[x.second].first != cells[y.second].first) return cells[x.second].first > cells[y.second].first;
        return lower(x.first, y.first);
    });
    std::vector<Loop2> out;
    for (const auto &k : key) out.push_back(std::move(cells[k.second].second));
    return out;
}

}  // namespace fcg::polyhedron
