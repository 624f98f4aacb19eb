#include "polyhedron/face_merge.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

#include "mesh/edge_uses.h"

namespace fcg::polyhedron {

namespace {
// The angle allowed for rounding, the triangle's and the seed's together,
// is capped here (ten times the default merge angle): facets of a finely
// tessellated cylinder far from the origin differ by more and stay apart,
// as do real chamfers.
constexpr double kLargestTilt = 0.01;
}  // namespace

std::vector<TriangleRegion> merge_coplanar(const mesh::TriangleMesh &surface, double angle_tol,
                                           double distance_tol, double vertex_rounding, bool fit_planes,
                                           FitStats *fit_stats) {
    const auto &V = surface.vertices;
    const auto &T = surface.triangles;
    const std::size_t n = T.size();
    std::vector<Eigen::Vector3d> normal(n);
    std::vector<double> area(n), tilt(n, 0.0);
    for (std::size_t t = 0; t < n; ++t) {
        const Eigen::Vector3d c = (V[T[t][1]] - V[T[t][0]]).cross(V[T[t][2]] - V[T[t][0]]);
        area[t] = 0.5 * c.norm();
        normal[t] = c.normalized();
        if (vertex_rounding > 0 && area[t] > 0) {
            const double perimeter = (V[T[t][1]] - V[T[t][0]]).norm() + (V[T[t][2]] - V[T[t][1]]).norm() +
                                     (V[T[t][0]] - V[T[t][2]]).norm();
            // Each corner off by up to sqrt(3) vertex_rounding across the
            // plane tilts the normal by that over the corner's height, and
            // the three heights are 2 area / the opposite edges.
            tilt[t] = std::sqrt(3.0) * vertex_rounding * perimeter / (2.0 * area[t]);
        }
    }
    // Each triangle's neighbour across each of its edges, from the edges
    // sorted by their vertex pair (then by triangle and edge): across an edge
    // its first triangle sees its last, the others its first (a boundary
    // edge's one triangle sees itself).
    const std::vector<std::pair<uint64_t, uint64_t>> edges = mesh::sorted_edge_uses(T);
    std::vector<uint32_t> across(3 * n);
    for (size_t i = 0; i < edges.size();) {
        size_t j = i;
        while (j < edges.size() && edges[j].first == edges[i].first) ++j;
        const auto first = static_cast<uint32_t>(edges[i].second / 3), last = static_cast<uint32_t>(edges[j - 1].second / 3);
        for (size_t e = i; e < j; ++e) {
            const auto t = static_cast<uint32_t>(edges[e].second / 3);
            across[edges[e].second] = t == first ? last : first;
        }
        i = j;
    }

    std::vector<uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return area[a] > area[b]; });

    const double cos_tol = std::cos(angle_tol);
    std::vector<char> assigned(n, 0);
    std::vector<TriangleRegion> regions;
    std::vector<uint32_t> stack;  // the flood fill's, shared by every region (a scan has one per triangle)
    // fit_planes: the first growth's marks, by seed (a triangle is in the
    // region grown from seed s when seen[t] == s + 1).
    std::vector<uint32_t> seen(fit_planes ? n : 0, 0);
    // The first growths' triangles taken, over all seeds, at most
    // kFitWorkPerTriangle per triangle: a first growth is lost when its seed
    // is off the plane it fitted or the second takes less, and its triangles
    // are grown again from the next seeds (a plate with bumps took ~1,000
    // per triangle, minutes for 100,000). Past it, seeds keep their planes.
    const uint64_t fit_budget = kFitWorkPerTriangle * uint64_t{n};
    FitStats stats;
    auto centroid_of = [&](uint32_t t) { return Eigen::Vector3d((V[T[t][0]] + V[T[t][1]] + V[T[t][2]]) / 3.0); };
    // Whether triangle u lies on the plane {x : pn . x = pd} (pn unit): its
    // normal within cos_tol of pn, its corners within distance_tol.
    auto on_plane = [&](uint32_t u, const Eigen::Vector3d &pn, double pd) {
        if (normal[u].dot(pn) < cos_tol) return false;
        for (uint32_t v : T[u])
            if (std::abs(pn.dot(V[v]) - pd) > distance_tol) return false;
        return true;
    };
    for (uint32_t seed : order) {
        if (assigned[seed]) continue;
        const Eigen::Vector3d sn = normal[seed];
        const double sd = sn.dot(V[T[seed][0]]);
        auto coplanar = [&](uint32_t u) {
            const double c = normal[u].dot(sn);
            if (c < cos_tol) {
                const double widened = angle_tol + std::min(kLargestTilt, tilt[u] + tilt[seed]);
                if (widened == angle_tol || c < std::cos(std::min(widened, M_PI / 2))) return false;
            }
            for (uint32_t v : T[u])
                if (std::abs(sn.dot(V[v]) - sd) > distance_tol) return false;
            return true;
        };
        // fit_planes: the plane the second growth holds, fitted by the first.
        Eigen::Vector3d fn = sn;
        double fd = sd;
        if (fit_planes && stats.first_growth_taken >= fit_budget) {
            ++stats.seed_planes;
        } else if (fit_planes) {
            Eigen::Vector3d nsum = area[seed] * normal[seed], csum = area[seed] * centroid_of(seed);
            double asum = area[seed];
            seen[seed] = seed + 1;
            stack.assign(1, seed);
            while (!stack.empty() && stats.first_growth_taken < fit_budget) {
                const uint32_t t = stack.back();
                stack.pop_back();
                for (int k = 0; k < 3; ++k) {
                    const uint32_t u = across[3 * uint64_t{t} + k];
                    if (assigned[u] || seen[u] == seed + 1) continue;
                    const Eigen::Vector3d pn = nsum.normalized();
                    if (!on_plane(u, pn, pn.dot(csum / asum))) continue;
                    seen[u] = seed + 1;
                    nsum += area[u] * normal[u], csum += area[u] * centroid_of(u), asum += area[u];
                    stack.push_back(u);
                    if (++stats.first_growth_taken == fit_budget) break;
                }
            }
            fn = nsum.normalized();
            fd = fn.dot(csum / asum);
            // A seed off the plane fitted about it (a curved strip's
            // largest triangle) keeps its own plane, which it lies on; so
            // does one whose first growth the budget cut short.
            if (stats.first_growth_taken >= fit_budget) fn = sn, fd = sd, ++stats.seed_planes;
            else if (!on_plane(seed, fn, fd)) fn = sn, fd = sd;
        }
        TriangleRegion r;
        assigned[seed] = 1;
        stack.assign(1, seed);
        while (!stack.empty()) {
            const uint32_t t = stack.back();
            stack.pop_back();
            r.triangles.push_back(t);
            for (int k = 0; k < 3; ++k) {
                const uint32_t u = across[3 * uint64_t{t} + k];
                if (!assigned[u] && (fit_planes ? on_plane(u, fn, fd) : coplanar(u))) {
                    assigned[u] = 1;
                    stack.push_back(u);
                }
            }
        }
        std::sort(r.triangles.begin(), r.triangles.end());
        Eigen::Vector3d nsum = Eigen::Vector3d::Zero(), csum = Eigen::Vector3d::Zero();
        for (uint32_t t : r.triangles) {
            nsum += area[t] * normal[t];
            csum += area[t] * (V[T[t][0]] + V[T[t][1]] + V[T[t][2]]) / 3.0;
            r.area += area[t];
        }
        r.outward_normal = nsum.normalized();
        r.point = csum / r.area;
        if (fit_planes) {
            // The face's plane is the one its corners were held to.
            r.outward_normal = fn;
            r.point -= (fn.dot(r.point) - fd) * fn;
        }
        regions.push_back(std::move(r));
    }
    // Faces numbered in the order of their first triangle, as the file has
    // them: placed by it (regions share no triangle), not sorted, which
    // moved every region of a scan some twenty times.
    if (fit_stats) *fit_stats = stats;
    std::vector<uint32_t> region_from(n, UINT32_MAX);
    for (uint32_t i = 0; i < regions.size(); ++i) region_from[regions[i].triangles[0]] = i;
    std::vector<TriangleRegion> numbered;
    numbered.reserve(regions.size());
    for (uint32_t i : region_from)
        if (i != UINT32_MAX) numbered.push_back(std::move(regions[i]));
    return numbered;
}

}  // namespace fcg::polyhedron
