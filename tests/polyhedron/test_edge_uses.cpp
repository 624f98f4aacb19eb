// sorted_edge_uses (mesh/edge_uses.h) sorts by counting, in two passes over
// the vertex indices; its list must be the one std::sort gives the same
// pairs: every use once, by (edge_key, use). On random triangle lists with
// shared, repeated and degenerate edges, sparse and large vertex indices,
// and on none.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "mesh/edge_uses.h"

namespace {

std::vector<std::pair<uint64_t, uint64_t>> by_std_sort(const std::vector<fcg::mesh::Triangle> &tris) {
    std::vector<std::pair<uint64_t, uint64_t>> uses;
    for (size_t t = 0; t < tris.size(); ++t)
        for (int k = 0; k < 3; ++k)
            uses.emplace_back(fcg::mesh::edge_key(tris[t][k], tris[t][(k + 1) % 3]), 3 * uint64_t{t} + k);
    std::sort(uses.begin(), uses.end());
    return uses;
}

TEST(EdgeUses, CountingSortGivesTheListStdSortGives) {
    EXPECT_TRUE(fcg::mesh::sorted_edge_uses({}).empty());
    std::mt19937 rng(20261224);
    for (int trial = 0; trial < 200; ++trial) {
        // Few vertices: many edges shared by several triangles, some
        // triangles with a repeated corner; or indices spread up to 3e6.
        const uint32_t vertices = trial % 3 == 0 ? 3000000u : 4u + trial % 40;
        std::uniform_int_distribution<uint32_t> vertex(0, vertices - 1);
        std::vector<fcg::mesh::Triangle> tris(1 + rng() % 300);
        for (auto &t : tris) {
            t = {vertex(rng), vertex(rng), vertex(rng)};
            if (rng() % 10 == 0) t[2] = t[0];
        }
        ASSERT_EQ(fcg::mesh::sorted_edge_uses(tris), by_std_sort(tris)) << "trial " << trial;
    }
}

}  // namespace
