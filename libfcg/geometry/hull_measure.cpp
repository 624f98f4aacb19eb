#include "geometry/hull_measure.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include <Eigen/Geometry>

#include "geometry/hull.h"

namespace fcg::geometry {

using Eigen::Vector3d;

namespace {

struct Tri {
    int v[3];
    Vector3d n;  // unit, outward
    double off;  // n . x <= off inside
    bool alive;
};

bool make_tri(const std::vector<Vector3d> &p, int a, int b, int c, Tri &t) {
    const Vector3d n = (p[b] - p[a]).cross(p[c] - p[a]);
    const double len = n.norm();
    if (!(len > 0.0)) return false;
    t = Tri{{a, b, c}, n / len, 0.0, true};
    t.off = t.n.dot(p[a]);
    return true;
}

// A set of directed edges (a, b) of one hull: open addressing on a table
// at least twice the size of what goes in, cleared per use. Sorting edge
// lists and binary-searching them cost a quarter of the search.
class EdgeSet {
public:
    void reset(size_t expected) {
        size_t cap = 16;
        while (cap < 2 * expected) cap *= 2;
        slots_.assign(cap, kEmpty);
    }
    // False when (a, b) was already in.
    bool insert(int a, int b) {
        const uint64_t key = pack(a, b);
        for (size_t i = hash(key);; i = (i + 1) & (slots_.size() - 1)) {
            if (slots_[i] == kEmpty) {
                slots_[i] = key;
                return true;
            }
            if (slots_[i] == key) return false;
        }
    }
    bool contains(int a, int b) const {
        const uint64_t key = pack(a, b);
        for (size_t i = hash(key);; i = (i + 1) & (slots_.size() - 1)) {
            if (slots_[i] == kEmpty) return false;
            if (slots_[i] == key) return true;
        }
    }

private:
    static constexpr uint64_t kEmpty = ~uint64_t{0};
    static uint64_t pack(int a, int b) { return (uint64_t(uint32_t(a)) << 32) | uint32_t(b); }
    size_t hash(uint64_t key) const { return size_t((key * 0x9E3779B97F4A7C15ull) >> 32) & (slots_.size() - 1); }
    std::vector<uint64_t> slots_;
};

}  // namespace

std::optional<HullMeasure> hullMeasure(const std::vector<Vector3d> &input, double eps) {
    for (const Vector3d &x : input)
        if (!x.allFinite()) return std::nullopt;
    const std::vector<Vector3d> p = mergeClosePoints(input, eps);  // as convexHull() does
    const int n = static_cast<int>(p.size());
    if (n < 4) return std::nullopt;

    // Starting tetrahedron by farthest points; a set flat within 100 eps is
    // left to convexHull(), which returns it as a polygon (volume 0).
    const double flat = 100.0 * eps;
    int i0 = 0;
    for (int i = 1; i < n; ++i)
        if (p[i].x() < p[i0].x()) i0 = i;
    int i1 = -1;
    double best = flat;
    for (int i = 0; i < n; ++i)
        if ((p[i] - p[i0]).norm() > best) best = (p[i] - p[i0]).norm(), i1 = i;
    if (i1 < 0) return std::nullopt;
    const Vector3d u = (p[i1] - p[i0]).normalized();
    int i2 = -1;
    best = flat;
    for (int i = 0; i < n; ++i) {
        const Vector3d r = p[i] - p[i0];
        const double d = (r - u.dot(r) * u).norm();
        if (d > best) best = d, i2 = i;
    }
    if (i2 < 0) return std::nullopt;
    const Vector3d nz = u.cross(p[i2] - p[i0]).normalized();
    int i3 = -1;
    best = flat;
    for (int i = 0; i < n; ++i) {
        const double d = std::abs(nz.dot(p[i] - p[i0]));
        if (d > best) best = d, i3 = i;
    }
    if (i3 < 0) return std::nullopt;

    std::vector<Tri> tris;
    tris.reserve(4 * static_cast<size_t>(n));
    const Vector3d inner = 0.25 * (p[i0] + p[i1] + p[i2] + p[i3]);
    auto add = [&](int a, int b, int c) {
        Tri t;
        if (!make_tri(p, a, b, c, t)) return false;
        tris.push_back(t);
        return true;
    };
    {
        // Orient the tetrahedron outward.
        int a = i0, b = i1, c = i2;
        if (nz.dot(p[i3] - p[i0]) > 0) std::swap(b, c);  // i3 above (a, b, c): make (a, b, c) face away
        if (!add(a, b, c) || !add(a, i3, b) || !add(b, i3, c) || !add(c, i3, a)) return std::nullopt;
    }
    for (const Tri &t : tris)
        if (t.n.dot(inner) - t.off >= 0.0) return std::nullopt;

    std::vector<char> used(n, 0);
    used[i0] = used[i1] = used[i2] = used[i3] = 1;
    std::vector<std::pair<int, int>> horizon;
    EdgeSet vis_edges;
    std::vector<int> visible;
    for (int q = 0; q < n; ++q) {
        if (used[q]) continue;
        visible.clear();
        for (int f = 0; f < static_cast<int>(tris.size()); ++f)
            if (tris[f].n.dot(p[q]) - tris[f].off > eps) visible.push_back(f);
        if (visible.empty()) continue;  // inside, or within eps of the surface
        used[q] = 1;
        vis_edges.reset(3 * visible.size());
        for (int f : visible)
            for (int k = 0; k < 3; ++k) vis_edges.insert(tris[f].v[k], tris[f].v[(k + 1) % 3]);
        horizon.clear();
        for (int f : visible)
            for (int k = 0; k < 3; ++k) {
                const int a = tris[f].v[k], b = tris[f].v[(k + 1) % 3];
                if (!vis_edges.contains(b, a)) horizon.emplace_back(a, b);
            }
        std::sort(horizon.begin(), horizon.end());  // the new triangles in edge order
        for (int f : visible) tris[f].alive = false;
        for (const auto &e : horizon)
            if (!add(e.first, e.second, q)) return std::nullopt;
        // Drop the dead triangles at once: the next point's visibility scan
        // then reads live ones only (the live ones keep their order).
        tris.erase(std::remove_if(tris.begin(), tris.end(), [](const Tri &t) { return !t.alive; }), tris.end());
    }

    // Certificate: a closed oriented sphere, every point inside every facet.
    EdgeSet edges;
    edges.reset(3 * tris.size());
    std::vector<char> vert(n, 0);
    for (const Tri &t : tris)
        for (int k = 0; k < 3; ++k) {
            if (!edges.insert(t.v[k], t.v[(k + 1) % 3])) return std::nullopt;  // an edge used twice one way
            vert[t.v[k]] = 1;
        }
    for (const Tri &t : tris)
        for (int k = 0; k < 3; ++k)
            if (!edges.contains(t.v[(k + 1) % 3], t.v[k])) return std::nullopt;  // an open edge
    const long V = std::count(vert.begin(), vert.end(), 1), E = 3 * static_cast<long>(tris.size()) / 2,
               F = static_cast<long>(tris.size());
    if (V - E + F != 2) return std::nullopt;
    for (const Tri &t : tris)
        for (const Vector3d &x : p)
            if (t.n.dot(x) - t.off > 8.0 * eps) return std::nullopt;

    // Pyramids from the vertex mean over every triangle (all terms >= 0, as
    // in ConvexPolytope's volume).
    Vector3d c = Vector3d::Zero();
    for (int i = 0; i < n; ++i)
        if (vert[i]) c += p[i];
    c /= static_cast<double>(V);
    double vol = 0.0;
    Vector3d g = Vector3d::Zero();
    for (const Tri &t : tris) {
        const Vector3d a = p[t.v[0]] - c, b = p[t.v[1]] - c, d = p[t.v[2]] - c;
        const double v6 = std::max(0.0, a.dot(b.cross(d)));
        vol += v6;
        g += v6 * (a + b + d);
    }
    if (!(vol > 0.0)) return std::nullopt;
    HullMeasure m;
    m.volume = vol / 6.0;
    m.centroid = c + g / (4.0 * vol);
    return m;
}

}  // namespace fcg::geometry
