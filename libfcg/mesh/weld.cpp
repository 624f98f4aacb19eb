#include "mesh/weld.h"

#include <cmath>
#include <map>
#include <string>
#include <unordered_map>

#include "common/error.h"
#include "common/text.h"

namespace fcg::mesh {
namespace {

struct CellHash {
    std::size_t operator()(const std::array<int64_t, 3> &c) const noexcept {
        uint64_t h = 1469598103934665603ull;
        for (int64_t v : c) h = (h ^ static_cast<uint64_t>(v)) * 1099511628211ull;
        return static_cast<std::size_t>(h);
    }
};

}  // namespace

WeldResult weld_vertices(const TriangleMesh &input, double tolerance) {
    WeldResult result;
    result.input_vertices = input.vertices.size();
    const std::size_t n = input.vertices.size();
    for (std::size_t t = 0; t < input.triangles.size(); ++t)
        for (uint32_t v : input.triangles[t]) {
            if (v >= n)
                fail(FCG_E_INVALID_ARGUMENT, "triangle " + std::to_string(t) + " refers to vertex " +
                                                 std::to_string(v) + " but there are only " +
                                                 std::to_string(n) + " vertices");
            if (!input.vertices[v].allFinite())
                fail(FCG_E_NON_FINITE, "vertex " + std::to_string(v) + " (used by triangle " +
                                           std::to_string(t) + ") has a non-finite coordinate " +
                                           point_text(input.vertices[v]));
        }

    const uint32_t unset = 0xFFFFFFFFu;
    std::vector<uint32_t> remap(n, unset);
    auto &out = result.mesh;
    auto add = [&](uint32_t v) {
        remap[v] = static_cast<uint32_t>(out.vertices.size());
        out.vertices.push_back(input.vertices[v]);
    };

    if (tolerance <= 0) {
        std::map<std::array<double, 3>, uint32_t> seen;
        for (const Triangle &t : input.triangles)
            for (uint32_t v : t) {
                if (remap[v] != unset) continue;
                const auto &p = input.vertices[v];
                auto [it, inserted] = seen.try_emplace({p.x(), p.y(), p.z()}, 0);
                if (inserted) { add(v); it->second = remap[v]; }
                else remap[v] = it->second;
            }
    } else {
        // A grid of cells of the tolerance's size: a vertex's partners lie in
        // the 27 cells around it.
        std::unordered_map<std::array<int64_t, 3>, std::vector<uint32_t>, CellHash> grid;
        auto cell_of = [&](const Eigen::Vector3d &p) {
            return std::array<int64_t, 3>{static_cast<int64_t>(std::floor(p.x() / tolerance)),
                                          static_cast<int64_t>(std::floor(p.y() / tolerance)),
                                          static_cast<int64_t>(std::floor(p.z() / tolerance))};
        };
        const double tol2 = tolerance * tolerance;
        for (const Triangle &t : input.triangles)
            for (uint32_t v : t) {
                if (remap[v] != unset) continue;
                const auto &p = input.vertices[v];
                const auto c = cell_of(p);
                uint32_t best = unset;
                double best_d2 = tol2;
                for (int dx = -1; dx <= 1; ++dx)
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dz = -1; dz <= 1; ++dz) {
                            auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
                            if (it == grid.end()) continue;
                            for (uint32_t r : it->second) {
                                const double d2 = (out.vertices[r] - p).squaredNorm();
                                if (d2 <= best_d2 && (best == unset || d2 < best_d2 || r < best)) {
                                    best = r;
                                    best_d2 = d2;
                                }
                            }
                        }
                if (best != unset) {
                    remap[v] = best;
                } else {
                    add(v);
                    grid[c].push_back(remap[v]);
                }
            }
    }

    out.triangles.reserve(input.triangles.size());
    for (const Triangle &t : input.triangles) out.triangles.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
    return result;
}

}  // namespace fcg::mesh
