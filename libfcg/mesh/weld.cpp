#include "mesh/weld.h"

#include <algorithm>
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
        // A grid of cells twice the reach wide: a vertex's partners lie in
        // the one or two cells per axis that its reach meets (8 cells at most;
        // cells of the tolerance's size needed 27). The reach is the tolerance
        // widened for rounding, by 0.1% of it and a few units in the last
        // place of the largest coordinate (which, far from the origin, may be
        // coarser than the tolerance). Which partner is taken does not depend
        // on the cells looked in, as long as they hold every vertex within the
        // tolerance: the nearest, then the first added.
        double largest = 0;
        for (const Eigen::Vector3d &p : input.vertices)
            if (p.allFinite()) largest = std::max(largest, p.cwiseAbs().maxCoeff());  // (others are unused)
        const double reach = 1.001 * tolerance + 4e-16 * largest, cell = 2 * reach;
        auto index = [&](double x) { return static_cast<int64_t>(std::floor(x / cell)); };
        // Each cell's vertices as a chain: the last one added, then next[r].
        std::unordered_map<std::array<int64_t, 3>, uint32_t, CellHash> last_in_cell;
        last_in_cell.reserve(n);
        std::vector<uint32_t> next;
        const double tol2 = tolerance * tolerance;
        for (const Triangle &t : input.triangles)
            for (uint32_t v : t) {
                if (remap[v] != unset) continue;
                const auto &p = input.vertices[v];
                std::array<int64_t, 3> lo, hi;
                for (int a = 0; a < 3; ++a) {
                    lo[a] = index(p[a] - reach);
                    hi[a] = index(p[a] + reach);
                }
                uint32_t best = unset;
                double best_d2 = tol2;
                for (int64_t x = lo[0]; x <= hi[0]; ++x)
                    for (int64_t y = lo[1]; y <= hi[1]; ++y)
                        for (int64_t z = lo[2]; z <= hi[2]; ++z) {
                            auto it = last_in_cell.find({x, y, z});
                            if (it == last_in_cell.end()) continue;
                            for (uint32_t r = it->second; r != unset; r = next[r]) {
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
                    const uint32_t r = remap[v];
                    next.push_back(unset);
                    auto [it, fresh] = last_in_cell.try_emplace({index(p.x()), index(p.y()), index(p.z())}, r);
                    if (!fresh) {
                        next[r] = it->second;
                        it->second = r;
                    }
                }
            }
    }

    out.triangles.reserve(input.triangles.size());
    for (const Triangle &t : input.triangles) out.triangles.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
    return result;
}

}  // namespace fcg::mesh
