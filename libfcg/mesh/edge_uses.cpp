#include "mesh/edge_uses.h"

#include <algorithm>

namespace fcg::mesh {

std::vector<std::pair<uint64_t, uint64_t>> sorted_edge_uses(const std::vector<Triangle> &triangles) {
    const size_t n = 3 * triangles.size();
    uint32_t top = 0;  // the largest vertex index
    for (const Triangle &t : triangles) top = std::max({top, t[0], t[1], t[2]});
    // Two stable counting sorts over the vertex indices, by the higher
    // vertex and then by the lower: the uses, made in ascending use order,
    // come out sorted by (edge_key, use), as std::sort of the pairs would
    // sort them (every use is distinct), in O(n + vertices) rather than
    // O(n log n) (the sort was a tenth of building a 100,000-triangle scan).
    std::vector<uint32_t> lo(n), hi(n);
    for (size_t t = 0; t < triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = triangles[t][k], b = triangles[t][(k + 1) % 3];
            lo[3 * t + k] = std::min(a, b);
            hi[3 * t + k] = std::max(a, b);
        }
    std::vector<uint64_t> start(size_t{top} + 2);
    auto by = [&](const std::vector<uint32_t> &digit, const std::vector<uint64_t> &in, std::vector<uint64_t> &out) {
        std::fill(start.begin(), start.end(), 0);
        for (uint64_t u : in) ++start[size_t{digit[u]} + 1];
        for (size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
        for (uint64_t u : in) out[start[digit[u]]++] = u;
    };
    std::vector<uint64_t> order(n), by_hi(n);
    for (size_t u = 0; u < n; ++u) order[u] = u;
    by(hi, order, by_hi);
    by(lo, by_hi, order);
    std::vector<std::pair<uint64_t, uint64_t>> uses;
    uses.reserve(n);
    for (uint64_t u : order) uses.emplace_back(edge_key(lo[u], hi[u]), u);
    return uses;
}

}  // namespace fcg::mesh
