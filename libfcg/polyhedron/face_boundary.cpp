#include "polyhedron/face_boundary.h"

#include <cmath>
#include <map>
#include <set>

namespace fcg::polyhedron {

std::vector<std::vector<uint32_t>> boundary_loops(const mesh::TriangleMesh &surface,
                                                  const TriangleRegion &region) {
    const auto &V = surface.vertices;
    std::set<std::pair<uint32_t, uint32_t>> inner;
    for (uint32_t t : region.triangles)
        for (int k = 0; k < 3; ++k)
            inner.insert({surface.triangles[t][k], surface.triangles[t][(k + 1) % 3]});
    // Directed boundary edges: those whose reverse is not in the region.
    std::multimap<uint32_t, uint32_t> out_edges;
    for (const auto &[a, b] : inner)
        if (!inner.count({b, a})) out_edges.emplace(a, b);

    const Eigen::Vector3d n = region.outward_normal;
    std::vector<std::vector<uint32_t>> loops;
    while (!out_edges.empty()) {
        auto first = out_edges.begin();
        const uint32_t start = first->first;
        uint32_t prev = start, cur = first->second;
        out_edges.erase(first);
        std::vector<uint32_t> loop{start};
        std::size_t guard = 0;
        while (cur != start && guard++ < surface.vertices.size() + 8) {
            loop.push_back(cur);
            auto [lo, hi] = out_edges.equal_range(cur);
            if (lo == hi) break;  // cannot happen on a closed manifold; stop rather than loop
            // Where loops touch at a vertex, keep to this loop's side: take the
            // outgoing edge reached first turning clockwise from the way back.
            auto pick = lo;
            if (std::next(lo) != hi) {
                const Eigen::Vector3d back = V[prev] - V[cur];
                double best = INFINITY;
                for (auto it = lo; it != hi; ++it) {
                    const Eigen::Vector3d d = V[it->second] - V[cur];
                    double ang = std::atan2(d.cross(back).dot(n), d.dot(back));
                    if (ang <= 0) ang += 2 * M_PI;
                    if (ang < best) { best = ang; pick = it; }
                }
            }
            prev = cur;
            cur = pick->second;
            out_edges.erase(pick);
        }
        loops.push_back(std::move(loop));
    }
    return loops;
}

}  // namespace fcg::polyhedron
