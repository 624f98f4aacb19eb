#include "polyhedron/polygon2d.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>

#include "polyhedron/reflex_chords.h"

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

// Hertel–Mehlhorn: drop diagonals while both ends stay convex. Pieces are
// cycles of point ids; `pts` maps ids to positions.
std::vector<std::vector<uint32_t>> hertel_mehlhorn(std::vector<std::vector<uint32_t>> pieces,
                                                   const std::vector<Eigen::Vector2d> &pts, double tol) {
    bool merged_any = true;
    while (merged_any) {
        merged_any = false;
        std::map<std::pair<uint32_t, uint32_t>, std::size_t> directed;  // edge a->b: piece
        for (std::size_t p = 0; p < pieces.size(); ++p)
            for (std::size_t k = 0; k < pieces[p].size(); ++k)
                directed[{pieces[p][k], pieces[p][(k + 1) % pieces[p].size()]}] = p;
        for (const auto &[edge, p] : directed) {
            auto twin = directed.find({edge.second, edge.first});
            if (twin == directed.end()) continue;
            const std::size_t q = twin->second;
            if (q == p) continue;
            const auto &P = pieces[p], &Q = pieces[q];
            const uint32_t a = edge.first, b = edge.second;
            const std::size_t ia = std::find(P.begin(), P.end(), a) - P.begin();
            const std::size_t ja = std::find(Q.begin(), Q.end(), a) - Q.begin();
            const std::size_t jb = std::find(Q.begin(), Q.end(), b) - Q.begin();
            const std::size_t ib = (ia + 1) % P.size();
            const uint32_t a_prev = P[(ia + P.size() - 1) % P.size()], a_next = Q[(ja + 1) % Q.size()];
            const uint32_t b_prev = Q[(jb + Q.size() - 1) % Q.size()], b_next = P[(ib + 1) % P.size()];
            if (turn(pts[a_prev], pts[a], pts[a_next]) < -tol) continue;
            if (turn(pts[b_prev], pts[b], pts[b_next]) < -tol) continue;
            // Merged cycle: P from b round to a, then Q after a round to before b.
            std::vector<uint32_t> m;
            for (std::size_t k = 0; k < P.size(); ++k) m.push_back(P[(ib + k) % P.size()]);
            for (std::size_t k = 1; k + 1 < Q.size(); ++k) m.push_back(Q[(ja + k) % Q.size()]);
            pieces[p] = std::move(m);
            pieces.erase(pieces.begin() + static_cast<std::ptrdiff_t>(q));
            merged_any = true;
            break;
        }
    }
    return pieces;
}

}  // namespace

double twice_signed_area(const Loop2 &loop) {
    double a = 0;
    for (std::size_t i = 0; i < loop.size(); ++i) a += cross2(loop[i], loop[(i + 1) % loop.size()]);
    return a;
}

std::vector<std::size_t> simplify_loop(const Loop2 &loop, double tolerance) {
    std::vector<std::size_t> keep(loop.size());
    std::iota(keep.begin(), keep.end(), std::size_t{0});
    bool changed = true;
    while (changed && keep.size() > 3) {
        changed = false;
        for (std::size_t i = 0; i < keep.size() && keep.size() > 3; ++i) {
            const auto &a = loop[keep[(i + keep.size() - 1) % keep.size()]];
            const auto &b = loop[keep[i]];
            const auto &c = loop[keep[(i + 1) % keep.size()]];
            const bool duplicate = (b - a).norm() <= tolerance;
            // On the line a-c and between a and c (a spike back is not collinear).
            const bool collinear = std::abs(turn(a, b, c)) <= tolerance && (b - a).dot(c - b) > 0;
            if (duplicate || collinear) {
                keep.erase(keep.begin() + static_cast<std::ptrdiff_t>(i));
                changed = true;
                --i;
            }
        }
    }
    return keep;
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
    if (auto cells = reflex_chord_split(outer, holes, tolerance)) return std::move(*cells);
    // Rounding left the chords' arrangement inconsistent: the face's own
    // triangles, merged (they follow the mesh's triangulation, not the face).
    const std::vector<Eigen::Vector2d> &pts = fallback_points;
    std::vector<std::vector<uint32_t>> pieces;
    for (const auto &t : fallback_triangles) pieces.push_back({t[0], t[1], t[2]});
    pieces = hertel_mehlhorn(std::move(pieces), pts, tolerance);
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
