#include "mesh/surface_repair.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "common/error.h"
#include "common/text.h"
#include "mesh/edge_uses.h"
#include "mesh/mass_properties.h"

namespace fcg::mesh {
namespace {

struct Body {
    std::vector<uint32_t> triangles;  // indices into the kept-triangle list
    double volume = 0;
};

// The bounding-box diagonal of the vertices `tris` use.
template <typename Ids>
double diagonal_of(const std::vector<Eigen::Vector3d> &V, const std::vector<Triangle> &tris, const Ids &ids) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    for (uint32_t t : ids)
        for (uint32_t v : tris[t]) {
            lo = lo.cwiseMin(V[v]);
            hi = hi.cwiseMax(V[v]);
        }
    return lo.x() <= hi.x() ? (hi - lo).norm() : 0.0;
}

// The size every triangle's area is judged against: `length_scale` when
// the triangles form one vertex-connected piece (as a single body's do),
// else the diagonal of the largest piece. So a speck far from the part does
// not make the part's small triangles "degenerate", while a stray sliver or
// a speck far smaller than the part is still judged against the part.
// *pieces: how many pieces there are.
double area_scale(const TriangleMesh &m, double length_scale, std::size_t *pieces) {
    const std::size_t nv = m.vertices.size();
    std::vector<uint32_t> parent(nv);
    std::iota(parent.begin(), parent.end(), 0u);
    auto root = [&](uint32_t v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];
        return v;
    };
    *pieces = nv;
    std::vector<char> used(nv, 0);
    for (const Triangle &t : m.triangles)
        for (int k = 0; k < 3; ++k) {
            used[t[k]] = 1;
            const uint32_t a = root(t[k]), b = root(t[(k + 1) % 3]);
            if (a != b) parent[std::max(a, b)] = std::min(a, b), --*pieces;
        }
    for (std::size_t v = 0; v < nv; ++v) *pieces -= !used[v];
    if (*pieces <= 1) return length_scale;
    std::vector<Eigen::Vector3d> lo(nv, Eigen::Vector3d::Constant(INFINITY)), hi(nv, -lo[0]);
    for (uint32_t v = 0; v < nv; ++v)
        if (used[v]) {
            const uint32_t r = root(v);
            lo[r] = lo[r].cwiseMin(m.vertices[v]);
            hi[r] = hi[r].cwiseMax(m.vertices[v]);
        }
    double largest = 0;
    for (uint32_t v = 0; v < nv; ++v)
        if (used[v] && root(v) == v) largest = std::max(largest, (hi[v] - lo[v]).norm());
    return largest;
}

}  // namespace

Surface repair_surface(const TriangleMesh &welded, double length_scale, BodiesPolicy policy,
                       RepairReport &report) {
    const auto &V = welded.vertices;

    // 1. Degenerate triangles: repeated corners or zero area relative to
    //    the size of the mesh's largest piece.
    std::size_t pieces = 0;
    const double scale = area_scale(welded, length_scale, &pieces);
    const double area_floor = 1e-12 * scale * scale;
    std::vector<Triangle> tris;
    std::vector<uint32_t> ids;
    for (std::size_t t = 0; t < welded.triangles.size(); ++t) {
        const Triangle &tr = welded.triangles[t];
        const bool repeated = tr[0] == tr[1] || tr[1] == tr[2] || tr[0] == tr[2];
        if (repeated || (V[tr[1]] - V[tr[0]]).cross(V[tr[2]] - V[tr[0]]).norm() <= 2 * area_floor) {
            ++report.degenerate_triangles;
            continue;
        }
        tris.push_back(tr);
        ids.push_back(static_cast<uint32_t>(t));
    }
    if (report.degenerate_triangles)
        report.warnings.push_back("dropped " + std::to_string(report.degenerate_triangles) +
                                  " degenerate (zero-area) triangles");
    if (tris.empty()) fail(FCG_E_DEGENERATE, "every triangle of the mesh is degenerate (zero area)");

    // 2. Edge topology: every edge must be used by exactly two triangles.
    //    The sorted uses give each edge's triangles in the order they come.
    std::vector<std::pair<uint64_t, uint64_t>> uses = sorted_edge_uses(tris);
    // Per use, the other triangle at its edge (when the edge has two).
    std::vector<uint32_t> across(uses.size(), 0);
    std::size_t non_manifold = 0, boundary = 0;
    uint64_t first_bad = 0, first_open = 0;
    uint64_t first_bad_use = UINT64_MAX;  // the use that made it the first edge with three
    for (std::size_t i = 0; i < uses.size();) {
        std::size_t j = i + 1;
        while (j < uses.size() && uses[j].first == uses[i].first) ++j;
        const std::size_t count = j - i;
        if (count == 1 && boundary++ == 0) first_open = uses[i].first;  // the smallest key: uses are sorted
        if (count == 2) {
            across[uses[i].second] = static_cast<uint32_t>(uses[i + 1].second / 3);
            across[uses[i + 1].second] = static_cast<uint32_t>(uses[i].second / 3);
        }
        if (count >= 3) {
            ++non_manifold;
            if (uses[i + 2].second < first_bad_use) first_bad_use = uses[i + 2].second, first_bad = uses[i].first;
        }
        i = j;
    }
    auto edge_text = [&](uint64_t key) {
        return point_text(V[key >> 32]) + " to " + point_text(V[key & 0xFFFFFFFFu]);
    };
    if (non_manifold)
        fail(FCG_E_NON_MANIFOLD, "the mesh is not manifold: " + std::to_string(non_manifold) +
                                     " edges are shared by more than two triangles (the first from " +
                                     edge_text(first_bad) +
                                     "); a solid's surface meets itself only along edges of two triangles");
    if (boundary)
        fail(FCG_E_OPEN_MESH, "the mesh is open: " + std::to_string(boundary) +
                                  " boundary edges (edges of one triangle only, e.g. from " +
                                  edge_text(first_open) +
                                  "); the surface must be closed to enclose a volume");
    uses = {};

    // 3. Bodies and winding: walk each edge-connected body, making every
    //    neighbour traverse the shared edge in the opposite direction.
    std::vector<int8_t> flip(tris.size(), -1);  // -1 unvisited, 0 keep, 1 flipped
    std::vector<Body> bodies;
    auto oriented = [&](uint32_t t) {
        Triangle tr = tris[t];
        if (flip[t] == 1) std::swap(tr[1], tr[2]);
        return tr;
    };
    for (uint32_t seed = 0; seed < tris.size(); ++seed) {
        if (flip[seed] != -1) continue;
        Body body;
        flip[seed] = 0;
        std::vector<uint32_t> stack{seed};
        while (!stack.empty()) {
            const uint32_t t = stack.back();
            stack.pop_back();
            body.triangles.push_back(t);
            const Triangle tr = oriented(t);
            for (int k = 0; k < 3; ++k) {
                const uint32_t a = tr[k], b = tr[(k + 1) % 3];
                // Edge k of the flipped triangle (v0, v2, v1) is its edge 2 - k.
                const uint32_t u = across[3 * uint64_t{t} + static_cast<uint64_t>(flip[t] == 1 ? 2 - k : k)];
                // Does u, as it stands, run a->b too (the same way as t)?
                const Triangle &ut = tris[u];
                bool same = false;
                for (int j = 0; j < 3; ++j)
                    if (ut[j] == a && ut[(j + 1) % 3] == b) same = true;
                const int8_t want = same ? 1 : 0;
                if (flip[u] == -1) {
                    flip[u] = want;
                    stack.push_back(u);
                } else if (flip[u] != want) {
                    fail(FCG_E_NON_ORIENTABLE,
                         "the mesh is not orientable (like a Moebius strip or Klein bottle): its triangles "
                         "cannot all be wound consistently (conflict at the edge from " +
                             point_text(V[a]) + " to " + point_text(V[b]) + ")");
                }
            }
        }
        std::sort(body.triangles.begin(), body.triangles.end());
        std::vector<Triangle> bt;
        for (uint32_t t : body.triangles) bt.push_back(oriented(t));
        body.volume = mass_properties(V, bt).volume;
        // Inside-out as a whole: flip the body so its volume is positive.
        if (body.volume < 0) {
            for (uint32_t t : body.triangles) flip[t] = static_cast<int8_t>(1 - flip[t]);
            body.volume = -body.volume;
        }
        bodies.push_back(std::move(body));
    }
    report.bodies_found = bodies.size();

    // 4. Which body to keep.
    std::size_t keep = 0;
    for (std::size_t b = 1; b < bodies.size(); ++b)
        if (bodies[b].volume > bodies[keep].volume) keep = b;
    if (bodies.size() > 1) {
        std::vector<std::size_t> order(bodies.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return bodies[a].volume > bodies[b].volume; });
        std::string list;
        for (std::size_t i = 0; i < order.size() && i < 8; ++i)
            list += (i ? ", " : "") + number_text(bodies[order[i]].volume, 6);
        if (order.size() > 8) list += ", ...";
        if (policy == BodiesPolicy::kReject)
            fail(FCG_E_MULTIPLE_BODIES, "the mesh holds " + std::to_string(bodies.size()) +
                                            " disconnected bodies (volumes " + list +
                                            "); grasp one object at a time, or load with the keep-largest policy");
        report.bodies_dropped = bodies.size() - 1;
        for (std::size_t b = 0; b < bodies.size(); ++b)
            if (b != keep) report.dropped_triangles += bodies[b].triangles.size();
        report.warnings.push_back("the mesh holds " + std::to_string(bodies.size()) +
                                  " disconnected bodies (volumes " + list + "); kept the largest, dropped " +
                                  std::to_string(report.bodies_dropped) + " with " +
                                  std::to_string(report.dropped_triangles) + " triangles");
    }
    const Body &body = bodies[keep];
    // The kept body's own size, when the mesh held more than it (other
    // bodies, or pieces dropped as degenerate): they do not set its
    // tolerances (a part's faces do not depend on a speck far away).
    const double body_scale =
        bodies.size() > 1 || pieces > 1 ? diagonal_of(V, tris, body.triangles) : length_scale;
    if (!(body.volume > 1e-12 * body_scale * body_scale * body_scale))
        fail(FCG_E_DEGENERATE, "the mesh encloses no volume (it is flat or folded onto itself)");

    // 5. Report the repairs made on the kept body.
    std::size_t flipped = 0;
    for (uint32_t t : body.triangles) flipped += flip[t] == 1;
    if (flipped == body.triangles.size()) {
        report.inside_out = true;
        report.warnings.push_back("the mesh was inside out (normals pointing inward); flipped it");
    } else if (flipped) {
        report.reoriented_triangles = flipped;
        report.warnings.push_back("repaired the winding of " + std::to_string(flipped) +
                                  " triangles to match their neighbours");
    }

    // 6. The kept body, with its own compact vertex list.
    Surface s;
    std::vector<uint32_t> remap(V.size(), 0xFFFFFFFFu);
    for (uint32_t t : body.triangles) {
        Triangle tr = oriented(t);
        for (auto &v : tr) {
            if (remap[v] == 0xFFFFFFFFu) {
                remap[v] = static_cast<uint32_t>(s.mesh.vertices.size());
                s.mesh.vertices.push_back(V[v]);
            }
            v = remap[v];
        }
        s.mesh.triangles.push_back(tr);
        s.triangle_ids.push_back(ids[t]);
    }
    const MassProperties mp = mass_properties(s.mesh.vertices, s.mesh.triangles);
    s.volume = mp.volume;
    s.centroid = mp.centroid;
    s.length_scale = body_scale;
    return s;
}

}  // namespace fcg::mesh
