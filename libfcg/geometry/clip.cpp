// Clipping a B-rep by one half-space: 3-D Sutherland-Hodgman.
//
// Every decision is taken from one classification of the vertices (in: more
// than eps inside, on: within eps, out: more than eps outside), so faces that
// share an edge agree about it, and the crossing point of an edge is computed
// once (from its inside end) and shared by both faces. The cut is closed by
// the boundary edges the clipped faces leave unmatched, which is purely
// topological and so cannot disagree with the faces.
#include <algorithm>
#include <limits>
#include <string>
#include <utility>

#include "geometry/brep.h"

namespace fcg::geometry::detail {

void orientLoop(const std::vector<Eigen::Vector3d> &verts, IndexLoop &loop, const Eigen::Vector3d &normal) {
    Eigen::Vector3d newell = Eigen::Vector3d::Zero();
    const size_t m = loop.size();
    for (size_t i = 0; i < m; ++i) newell += verts[loop[i]].cross(verts[loop[(i + 1) % m]]);
    if (newell.dot(normal) < 0.0) std::reverse(loop.begin(), loop.end());
}

Brep boxBrep(const Box &box) {
    Brep r;
    r.dim = 3;
    const Eigen::Matrix3d &a = box.axes;
    const bool aligned = a == Eigen::Matrix3d::Identity();  // exact corners, the common case
    for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d c(i & 1 ? box.hi.x() : box.lo.x(), i & 2 ? box.hi.y() : box.lo.y(),
                                i & 4 ? box.hi.z() : box.lo.z());
        r.verts.push_back(aligned ? c : Eigen::Vector3d(a * c));
    }
    const Eigen::Vector3d ex = a.col(0), ey = a.col(1), ez = a.col(2);
    // Loops counter-clockwise seen from outside (axes is a rotation).
    r.faces = {
        Face{{0, 4, 6, 2}, Plane{-ex, -box.lo.x()}}, Face{{1, 3, 7, 5}, Plane{ex, box.hi.x()}},
        Face{{0, 1, 5, 4}, Plane{-ey, -box.lo.y()}}, Face{{2, 6, 7, 3}, Plane{ey, box.hi.y()}},
        Face{{0, 2, 3, 1}, Plane{-ez, -box.lo.z()}}, Face{{4, 5, 7, 6}, Plane{ez, box.hi.z()}},
    };
    return r;
}

namespace {

// Dimensions 0..2: the vertex list is the (cyclic) boundary; clip it as a
// polygon and re-hull in the set's own plane.
Brep clipFlat(const Brep &b, const Plane &pl, double eps) {
    const size_t n = b.verts.size();
    std::vector<double> d(n);
    bool anyIn = false, anyOut = false;
    for (size_t i = 0; i < n; ++i) {
        d[i] = pl.distance(b.verts[i]);
        anyIn |= d[i] < -eps;
        anyOut |= d[i] > eps;
    }
    if (!anyOut) return b;
    std::vector<Eigen::Vector3d> pts;
    for (size_t i = 0; i < n; ++i) {
        const size_t j = (i + 1) % n;
        if (d[i] <= eps) pts.push_back(b.verts[i]);
        if (!anyIn) continue;  // what is left is what lies on the plane
        const bool inOut = d[i] < -eps && d[j] > eps, outIn = d[i] > eps && d[j] < -eps;
        if (inOut || outIn) {
            const size_t in = inOut ? i : j, out = inOut ? j : i;
            const double t = d[in] / (d[in] - d[out]);
            pts.push_back(b.verts[in] + t * (b.verts[out] - b.verts[in]));
        }
    }
    const Eigen::Vector3d *normal = b.dim == 2 ? &b.faces.front().plane.normal : nullptr;
    return flatBrep(pts, normal, eps);
}

// Closed loops from a set of directed edges in which every vertex has as many
// edges in as out (the boundary of a union of closed loops, minus matched
// pairs, has that property), appended to `faces` on `plane`. `out` must be
// sorted ascending by (from, to). Deterministic: starts and branches take
// the smallest index. `used` and `loop` are working arrays.
void chainLoops(const std::vector<std::pair<int, int>> &out, const Plane &plane, std::vector<Face> &faces,
                std::vector<char> &used, std::vector<int> &loop) {
    used.assign(out.size(), 0);
    size_t left = out.size(), first = 0;
    // The first unused edge leaving `v` (the smallest target), or npos.
    auto next_from = [&](int v) {
        auto it = std::lower_bound(out.begin(), out.end(), std::make_pair(v, std::numeric_limits<int>::min()));
        for (size_t k = static_cast<size_t>(it - out.begin()); k < out.size() && out[k].first == v; ++k)
            if (!used[k]) return k;
        return std::string::npos;
    };
    while (left > 0) {
        while (used[first]) ++first;
        const int start = out[first].first;
        loop.assign(1, start);
        int cur = start;
        for (;;) {
            const size_t k = next_from(cur);
            if (k == std::string::npos) break;  // not closed: only if the caller's edges were inconsistent
            used[k] = 1;
            --left;
            const int next = out[k].second;
            if (next == start) break;
            loop.push_back(next);
            cur = next;
        }
        if (loop.size() >= 3) faces.push_back(Face{IndexLoop(loop), plane});
    }
}

// Per-thread working arrays of clipSolid: the search clips thousands of
// times per second, and allocating these each time cost as much as the
// clipping itself.
// The result is built in `out` and swapped with the caller's B-rep, so the
// buffers of both circulate between the clips of one thread.
struct ClipScratch {
    std::vector<double> d;
    std::vector<int> s, rep, keep, newId, loop;
    std::vector<char> onPlane, used;
    std::vector<Eigen::Vector3d> verts;
    std::vector<std::pair<std::pair<int, int>, int>> crossings;
    std::vector<std::pair<int, int>> edges, capOut;
    Brep out;
};

// Not inlined: inlined, gcc re-derives the thread-local address (a
// __tls_get_addr call in a shared library) at dozens of places in
// clipSolid, which cost 6% of a search.
[[gnu::noinline]] ClipScratch &scratch() {
    static thread_local ClipScratch w;
    return w;
}

// b ∩ {pl <= 0} into `out` (distinct from b). False: the plane leaves
// every vertex within eps inside, so the result is b itself (out untouched).
bool clipSolid(const Brep &b, const Plane &pl, double eps, ClipScratch &w, Brep &out) {
    const int n = static_cast<int>(b.verts.size());
    std::vector<double> &d = w.d;
    std::vector<int> &s = w.s;  // -1 in, 0 on, +1 out
    d.resize(n);
    s.resize(n);
    bool anyIn = false, anyOut = false;
    for (int i = 0; i < n; ++i) {
        d[i] = pl.distance(b.verts[i]);
        s[i] = d[i] < -eps ? -1 : (d[i] > eps ? 1 : 0);
        anyIn |= s[i] < 0;
        anyOut |= s[i] > 0;
    }
    if (!anyOut) return false;  // redundant (or supporting) plane
    if (!anyIn) {
        // Nothing more than eps inside: the result is the face, edge or
        // vertex lying on the plane, or nothing.
        std::vector<Eigen::Vector3d> on;
        for (int i = 0; i < n; ++i)
            if (s[i] == 0) on.push_back(b.verts[i]);
        out = flatBrep(on, &pl.normal, eps);
        return true;
    }

    std::vector<Eigen::Vector3d> &verts = w.verts;
    verts.assign(b.verts.begin(), b.verts.end());
    std::vector<char> &onPlane = w.onPlane;
    onPlane.resize(n);
    for (int i = 0; i < n; ++i) onPlane[i] = s[i] == 0;
    // Each crossed edge is met by its two faces: a short list beats a map.
    auto &crossings = w.crossings;
    crossings.clear();
    auto crossing = [&](int i, int j) {
        const std::pair<int, int> key = std::minmax(i, j);
        for (const auto &c : crossings)
            if (c.first == key) return c.second;
        const int in = s[i] < 0 ? i : j, out = s[i] < 0 ? j : i;
        // From the inside end: |X - v_in| >= |d_in| > eps, so a crossing is
        // never a near-duplicate of the inside vertex.
        const double t = d[in] / (d[in] - d[out]);
        verts.push_back(b.verts[in] + t * (b.verts[out] - b.verts[in]));
        onPlane.push_back(1);
        const int id = static_cast<int>(verts.size()) - 1;
        crossings.emplace_back(key, id);
        return id;
    };

    std::vector<Face> &faces = out.faces;
    faces.clear();
    for (const Face &f : b.faces) {
        const size_t m = f.loop.size();
        Face g;
        g.plane = f.plane;
        g.loop.reserve(m + 1);
        for (size_t k = 0; k < m; ++k) {
            const int cur = f.loop[k], nxt = f.loop[(k + 1) % m];
            if (s[cur] <= 0) g.loop.push_back(cur);
            if ((s[cur] < 0 && s[nxt] > 0) || (s[cur] > 0 && s[nxt] < 0)) g.loop.push_back(crossing(cur, nxt));
        }
        if (!g.loop.empty()) faces.push_back(std::move(g));
    }

    // Merge near-duplicates. Only points on the cut plane can be new, and a
    // crossing is farther than eps from every inside vertex, so only the
    // on-plane vertices need comparing. The older (lower) index survives.
    std::vector<int> &rep = w.rep, &keep = w.keep;
    rep.resize(verts.size());
    keep.clear();
    for (size_t i = 0; i < verts.size(); ++i) rep[i] = static_cast<int>(i);
    for (size_t i = 0; i < verts.size(); ++i) {
        if (!onPlane[i]) continue;
        for (int k : keep)
            if ((verts[i] - verts[k]).norm() <= eps) {
                rep[i] = k;
                break;
            }
        if (rep[i] == static_cast<int>(i)) keep.push_back(static_cast<int>(i));
    }

    // Remap the loops in place (a loop only shrinks), dropping collapsed faces.
    size_t kept = 0;
    for (size_t fi = 0; fi < faces.size(); ++fi) {
        IndexLoop &loop = faces[fi].loop;
        size_t len = 0;
        for (size_t k = 0; k < loop.size(); ++k) {
            const int r = rep[loop[k]];
            if (len == 0 || loop[len - 1] != r) loop[len++] = r;
        }
        loop.resize(len);
        while (loop.size() > 1 && loop.back() == loop.front()) loop.pop_back();
        if (loop.size() < 3) continue;  // collapsed to an edge or a point
        // A face lying in the cut plane is replaced by the cap.
        if (std::all_of(loop.begin(), loop.end(), [&](int v) { return onPlane[v] != 0; })) continue;
        if (kept != fi) faces[kept] = std::move(faces[fi]);
        ++kept;
    }
    faces.resize(kept);

    // The cap: the kept faces' directed edges without a reverse partner, each
    // reversed. They all lie on the cut plane (an edge loses its partner
    // only where a face was cut or dropped there; a face with a vertex
    // inside is never dropped, and both faces at an edge from an inside
    // vertex keep it, crossing point included), so only edges between two
    // on-plane vertices are looked at.
    auto &edges = w.edges, &capOut = w.capOut;  // sorted directed edges, repeats kept
    edges.clear();
    capOut.clear();
    for (const Face &f : faces)
        for (size_t k = 0; k < f.loop.size(); ++k) {
            const int a = f.loop[k], b = f.loop[(k + 1) % f.loop.size()];
            if (onPlane[a] && onPlane[b]) edges.emplace_back(a, b);
        }
    std::sort(edges.begin(), edges.end());
    for (const auto &e : edges)
        if (!std::binary_search(edges.begin(), edges.end(), std::make_pair(e.second, e.first)))
            capOut.emplace_back(e.second, e.first);
    std::sort(capOut.begin(), capOut.end());
    // Usually one loop. None: the cut only removed slivers that merging
    // collapsed. Several (rare, eps-level folds): each is a coplanar piece of
    // the cap, and together they still close the surface.
    chainLoops(capOut, pl, faces, w.used, w.loop);

    // Compact: keep referenced vertices in their old order.
    std::vector<int> &newId = w.newId;
    newId.assign(verts.size(), -1);
    for (const Face &f : faces)
        for (int v : f.loop) newId[v] = 0;
    out.dim = 3;
    out.verts.clear();
    for (size_t i = 0; i < verts.size(); ++i)
        if (newId[i] == 0) {
            newId[i] = static_cast<int>(out.verts.size());
            out.verts.push_back(verts[i]);
        }
    for (Face &f : faces)
        for (int &v : f.loop) v = newId[v];
    if (out.faces.size() >= 4 && out.verts.size() >= 4) return true;
    // Merging collapsed the solid (a sliver whose cross-section shrank below
    // eps, e.g. two faces of a needle folded onto each other). Merges move
    // points by at most eps, so what is left is flat to within a few eps:
    // take it as the flat hull of the remaining vertices in their best plane.
    if (out.verts.empty()) {
        out = Brep{};
        return true;
    }
    const AffineFrame fr = affineFrame(out.verts, eps);
    Brep flat = flatBrep(out.verts, fr.dim >= 2 ? &fr.n : nullptr, eps);
    out = std::move(flat);
    return true;
}

}  // namespace

void clipBrepInPlace(Brep &b, const Plane &pl, double eps) {
    if (b.dim < 0) return;
    if (b.dim < 3) {
        if (std::all_of(b.verts.begin(), b.verts.end(),
                        [&](const Eigen::Vector3d &v) { return pl.distance(v) <= eps; }))
            return;  // clipFlat would return b unchanged
        b = clipFlat(b, pl, eps);
        return;
    }
    ClipScratch &w = scratch();
    if (clipSolid(b, pl, eps, w, w.out)) std::swap(b, w.out);
}

}  // namespace fcg::geometry::detail
