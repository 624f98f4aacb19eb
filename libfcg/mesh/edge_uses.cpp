#include "mesh/edge_uses.h"

#include <algorithm>

namespace fcg::mesh {

std::vector<std::pair<uint64_t, uint64_t>> sorted_edge_uses(const std::vector<Triangle> &triangles) {
    std::vector<std::pair<uint64_t, uint64_t>> uses;
    uses.reserve(3 * triangles.size());
    for (size_t t = 0; t < triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            uses.emplace_back(edge_key(triangles[t][k], triangles[t][(k + 1) % 3]), 3 * uint64_t{t} + k);
    std::sort(uses.begin(), uses.end());
    return uses;
}

}  // namespace fcg::mesh
