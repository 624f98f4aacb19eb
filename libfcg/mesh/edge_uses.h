// The edges of a triangle list, for the passes that need each edge's
// triangles (surface repair, coplanar merging): sorting the uses was a
// fraction of the cost of a hash map of the edges on a scan.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace fcg::mesh {

// An undirected edge: its lower vertex in the high half, the higher one low.
inline uint64_t edge_key(uint32_t a, uint32_t b) {
    if (a > b) std::swap(a, b);
    return (static_cast<uint64_t>(a) << 32) | b;
}

// Every use (edge_key, 3 t + k) of edge k (from corner k to k + 1) of
// triangle t, sorted: each edge's uses form one run, in the order of their
// triangles and edges.
std::vector<std::pair<uint64_t, uint64_t>> sorted_edge_uses(const std::vector<Triangle> &triangles);

}  // namespace fcg::mesh
