#include "polyhedron/face_boundary.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace fcg::polyhedron {

// Sorted vectors rather than a set and a multimap of the edges: a scan's
// faces are single triangles, and their tree nodes were a fifth of the
// allocations of building the polyhedron. The walk is the one the maps gave:
// each loop starts at the smallest directed boundary edge left, and a vertex
// with several edges out offers them in ascending order of their ends.
std::vector<std::vector<uint32_t>> boundary_loops(const mesh::TriangleMesh &surface,
                                                  const TriangleRegion &region) {
    const auto &V = surface.vertices;
    using Edge = std::pair<uint32_t, uint32_t>;
    std::vector<Edge> inner;
    inner.reserve(3 * region.triangles.size());
    for (uint32_t t : region.triangles)
        for (int k = 0; k < 3; ++k) inner.emplace_back(surface.triangles[t][k], surface.triangles[t][(k + 1) % 3]);
    std::sort(inner.begin(), inner.end());
    inner.erase(std::unique(inner.begin(), inner.end()), inner.end());
    // Directed boundary edges: those whose reverse is not in the region (sorted, as inner is).
    std::vector<Edge> out;
    for (const auto &[a, b] : inner)
        if (!std::binary_search(inner.begin(), inner.end(), Edge{b, a})) out.emplace_back(a, b);
    std::vector<char> used(out.size(), 0);

    const Eigen::Vector3d n = region.outward_normal;
    std::vector<std::vector<uint32_t>> loops;
    std::size_t left = out.size(), first = 0;
    while (left > 0) {
        while (used[first]) ++first;
        const uint32_t start = out[first].first;
        uint32_t prev = start, cur = out[first].second;
        used[first] = 1;
        --left;
        std::vector<uint32_t> loop{start};
        std::size_t guard = 0;
        while (cur != start && guard++ < surface.vertices.size() + 8) {
            loop.push_back(cur);
            const std::size_t lo =
                static_cast<std::size_t>(std::lower_bound(out.begin(), out.end(), Edge{cur, 0}) - out.begin());
            std::size_t hi = lo;
            while (hi < out.size() && out[hi].first == cur) ++hi;
            std::size_t pick = lo, open = 0;
            for (std::size_t k = lo; k < hi; ++k)
                if (!used[k]) {
                    if (open++ == 0) pick = k;
                }
            if (open == 0) break;  // cannot happen on a closed manifold; stop rather than loop
            // Where loops touch at a vertex, keep to this loop's side: take the
            // outgoing edge reached first turning clockwise from the way back.
            if (open > 1) {
                const Eigen::Vector3d back = V[prev] - V[cur];
                double best = INFINITY;
                for (std::size_t k = lo; k < hi; ++k) {
                    if (used[k]) continue;
                    const Eigen::Vector3d d = V[out[k].second] - V[cur];
                    double ang = std::atan2(d.cross(back).dot(n), d.dot(back));
                    if (ang <= 0) ang += 2 * M_PI;
                    if (ang < best) { best = ang; pick = k; }
                }
            }
            prev = cur;
            cur = out[pick].second;
            used[pick] = 1;
            --left;
        }
        loops.push_back(std::move(loop));
    }
    return loops;
}

}  // namespace fcg::polyhedron
