#include "verify/origin_depth.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace fcg::verify {
namespace {

constexpr int kDim = 6;
using Vec = std::array<double, kDim>;

// Tolerances in units of scale_, the largest coordinate or 1 if that is
// smaller (the wrenches are O(1)).
// A point less than kVisible beyond a facet's plane counts as on it; a facet
// whose plane has a point of the whole set less than kSupport beyond it
// supports the set; the final check allows kConvex. Round-off of a facet
// plane through O(1) points is ~1e-15.
constexpr double kVisible = 1e-12;
constexpr double kSupport = 1e-12;
constexpr double kConvex = 1e-10;
// A plane found from its neighbours' (pencil_plane) must pass this close to
// its own vertices.
constexpr double kOnPlane = 1e-13;
// A simplex with an edge vector this short (relative to the longest) once
// the previous edges' directions are taken out is too thin for plane() to
// trust. An interior point closer than this (times scale_) to a new plane
// does not orient it: the search gives up, since the winding argument of
// origin_depth.h rests on that orientation.
constexpr double kThin = 1e-9;

struct Facet {
    std::array<int, kDim> v;   // vertices (indices into the points), ascending
    std::array<int, kDim> nb;  // nb[k]: the facet across the ridge opposite v[k]
    Vec n;                     // unit outward normal
    double h;                  // n . x = h on the facet; the origin's distance when > 0
    bool alive;
    int mark;                  // visibility epoch
};

// A ridge through the new point, known by its other four vertices packed
// into 16 bits each, and where it sits: facet * kDim + slot.
struct RidgeKey {
    uint64_t verts;
    int where;
};

struct Work {
    std::vector<Facet> facets;
    std::vector<int> stack, visible, in_hull;
    std::vector<RidgeKey> keys;
    std::vector<int> table;  // indices into keys, -1 empty
    std::vector<std::pair<double, int>> heap;  // (h, facet), nearest on top
};

double dot(const Vec &a, const double *b) {
    double s = 0;
    for (int i = 0; i < kDim; ++i) s += a[i] * b[i];
    return s;
}

class Expander {
public:
    Expander(const Eigen::MatrixXd &points, Work &w)
        : p_(points.data()), count_(static_cast<int>(points.cols())), w_(w) {
        scale_ = 1.0;
        for (Eigen::Index i = 0; i < points.size(); ++i) scale_ = std::max(scale_, std::abs(points.data()[i]));
    }

    std::optional<OriginDepth> run(double min_depth);

private:
    const double *pt(int i) const { return p_ + static_cast<std::ptrdiff_t>(kDim) * i; }
    bool initial_simplex(std::array<int, kDim + 1> &s);
    bool plane(Facet &f) const;
    bool pencil_plane(Facet &f, const Facet &seen, const Facet &unseen, const double *p) const;
    bool add_point(int facet, int point);
    bool certify(int nearest) const;

    const double *p_;
    int count_;
    Work &w_;
    double scale_;
    Vec interior_{};
    int epoch_ = 0;
    int refits_ = 0;
};

// Seven points spanning R^6, each the farthest from the affine hull of the
// ones before (Gram-Schmidt on the differences); false when flat.
bool Expander::initial_simplex(std::array<int, kDim + 1> &s) {
    int first = 0;
    double best = -1;
    for (int j = 0; j < count_; ++j) {
        double d = 0;
        for (int i = 0; i < kDim; ++i) d += pt(j)[i] * pt(j)[i];
        if (d > best) best = d, first = j;
    }
    s[0] = first;
    std::array<Vec, kDim> basis{};
    for (int k = 1; k <= kDim; ++k) {
        int arg = -1;
        double far = 0;
        Vec argr{};
        for (int j = 0; j < count_; ++j) {
            Vec r;
            for (int i = 0; i < kDim; ++i) r[i] = pt(j)[i] - pt(first)[i];
            for (int b = 0; b < k - 1; ++b) {
                const double c = dot(basis[b], r.data());
                for (int i = 0; i < kDim; ++i) r[i] -= c * basis[b][i];
            }
            const double d = std::sqrt(dot(r, r.data()));
            if (d > far) far = d, arg = j, argr = r;
        }
        if (arg < 0 || far <= kThin * scale_) return false;
        for (int i = 0; i < kDim; ++i) basis[k - 1][i] = argr[i] / far;
        s[k] = arg;
    }
    return true;
}

// The plane through f's six vertices, oriented away from the interior
// point: modified Gram-Schmidt on the five edge vectors from v[0], then the
// coordinate axis least in their span, made orthogonal to it, is the normal.
// Straight-line code: it runs for every facet the search creates. False
// when the simplex is too thin for its plane to be trusted.
bool Expander::plane(Facet &f) const {
    const double *o = pt(f.v[0]);
    Vec q[kDim - 1];
    double largest = 0;
    for (int r = 0; r < kDim - 1; ++r) {
        const double *x = pt(f.v[r + 1]);
        for (int c = 0; c < kDim; ++c) q[r][c] = x[c] - o[c];
        largest = std::max(largest, dot(q[r], q[r].data()));
    }
    largest = std::sqrt(largest);
    if (!(largest > 0)) return false;
    for (int r = 0; r < kDim - 1; ++r) {
        for (int k = 0; k < r; ++k) {
            const double c = dot(q[k], q[r].data());
            for (int i = 0; i < kDim; ++i) q[r][i] -= c * q[k][i];
        }
        const double len = std::sqrt(dot(q[r], q[r].data()));
        if (!(len > kThin * largest)) return false;
        for (double &x : q[r]) x /= len;
    }
    // |e_j - projection|^2 = 1 - sum_k q_k[j]^2: take the largest.
    int axis = 0;
    double best = -1;
    for (int j = 0; j < kDim; ++j) {
        double in_span = 0;
        for (int k = 0; k < kDim - 1; ++k) in_span += q[k][j] * q[k][j];
        if (1.0 - in_span > best) best = 1.0 - in_span, axis = j;
    }
    Vec n{};
    n[axis] = 1.0;
    for (int pass = 0; pass < 2; ++pass)  // twice: orthogonal to round-off
        for (int k = 0; k < kDim - 1; ++k) {
            const double c = dot(q[k], n.data());
            for (int i = 0; i < kDim; ++i) n[i] -= c * q[k][i];
        }
    const double len = std::sqrt(dot(n, n.data()));
    for (double &x : n) x /= len;
    double h = dot(n, o);
    const double inside = h - dot(n, interior_.data());
    if (std::abs(inside) <= kThin * scale_) return false;  // see kThin
    if (inside < 0) {
        for (double &x : n) x = -x;
        h = -h;
    }
    f.n = n;
    f.h = h;
    return true;
}

// The new facet's plane holds the ridge it shares with `seen` (which sees
// p) and `unseen` (which does not), so it lies in the pencil of those two
// planes, and through p: (dV n_unseen - dN n_seen) . x = dV h_unseen - dN h_seen
// with dV, dN the distances of p beyond them (dV > 0 >= dN up to kVisible,
// so the combination keeps the outward side). A fifth of plane()'s work.
// It passes through the ridge and p exactly but for round-off, and more of
// it when the two planes are nearly the same: it is kept only when it passes
// within kOnPlane of all six vertices, else plane() takes over. Unlike
// plane() it accepts thin simplices; their plane is as good as any other
// through their vertices, and the final checks hold it to supporting Q.
bool Expander::pencil_plane(Facet &f, const Facet &seen, const Facet &unseen, const double *p) const {
    const double dv = dot(seen.n, p) - seen.h, dn = dot(unseen.n, p) - unseen.h;
    Vec n;
    for (int i = 0; i < kDim; ++i) n[i] = dv * unseen.n[i] - dn * seen.n[i];
    const double len = std::sqrt(dot(n, n.data()));
    if (!(len > 0)) return false;
    for (double &x : n) x /= len;
    const double h = (dv * unseen.h - dn * seen.h) / len;
    for (int k = 0; k < kDim; ++k)
        if (std::abs(dot(n, pt(f.v[k])) - h) > kOnPlane * scale_) return false;
    if (!(h - dot(n, interior_.data()) > kThin * scale_)) return false;  // see kThin
    f.n = n;
    f.h = h;
    return true;
}

// Replaces the facets that `point` sees (found from `facet`, which sees it)
// by the cone from `point` over their horizon.
bool Expander::add_point(int facet, int point) {
    std::vector<Facet> &fs = w_.facets;
    const double *p = pt(point);
    ++epoch_;
    w_.visible.clear();
    w_.stack.assign(1, facet);
    fs[facet].mark = epoch_;
    while (!w_.stack.empty()) {
        const int f = w_.stack.back();
        w_.stack.pop_back();
        w_.visible.push_back(f);
        for (int k = 0; k < kDim; ++k) {
            Facet &g = fs[fs[f].nb[k]];
            if (g.mark == epoch_) continue;
            if (dot(g.n, p) - g.h > kVisible * scale_) {
                g.mark = epoch_;
                w_.stack.push_back(fs[f].nb[k]);
            }
        }
    }
    w_.keys.clear();
    for (const int f : w_.visible) {
        for (int k = 0; k < kDim; ++k) {
            const int across = fs[f].nb[k];
            if (fs[across].mark == epoch_) continue;  // both sides removed
            // The ridge (f's vertices but v[k], in ascending order) and
            // `point` in its place in that order: vertices stay sorted, so
            // every ridge's vertices come out sorted too.
            Facet nf;
            int pos = 0, c = 0;
            for (int q = 0; q < kDim; ++q) {
                if (q == k) continue;
                const int x = fs[f].v[q];
                if (x < point) ++pos;
                nf.v[c + (x < point ? 0 : 1)] = x;
                ++c;
            }
            nf.v[pos] = point;
            nf.nb.fill(-1);
            nf.nb[pos] = across;
            nf.alive = true;
            nf.mark = 0;
            if (!pencil_plane(nf, fs[f], fs[across], p)) {
                if (!plane(nf)) return false;
                ++refits_;
            }
            const int id = static_cast<int>(fs.size());
            Facet &other = fs[across];
            int slot = -1;
            for (int m = 0; m < kDim; ++m)
                if (other.nb[m] == f) slot = m;
            if (slot < 0) return false;
            other.nb[slot] = id;
            for (int m = 0; m < kDim; ++m) {
                if (m == pos) continue;
                uint64_t packed = 0;
                for (int q = 0; q < kDim; ++q)
                    if (q != pos && q != m) packed = (packed << 16) | static_cast<uint64_t>(nf.v[q]);
                w_.keys.push_back({packed, id * kDim + m});
            }
            fs.push_back(nf);  // `other` and `fs[f]` may move: not used below
            w_.heap.emplace_back(nf.h, id);
            std::push_heap(w_.heap.begin(), w_.heap.end(), std::greater<>());
        }
    }
    for (const int f : w_.visible) fs[f].alive = false;
    // The new facets meet across their ridges through `point` in pairs: an
    // open-addressing table on the packed vertices finds each partner.
    const size_t n = w_.keys.size();
    if (n % 2) return false;
    size_t size = 16;
    while (size < 2 * n) size *= 2;
    w_.table.assign(size, -1);
    for (size_t i = 0; i < n; ++i) {
        const uint64_t key = w_.keys[i].verts;
        size_t at = (key * 0x9E3779B97F4A7C15ull) >> 40 & (size - 1);
        for (;; at = (at + 1) & (size - 1)) {
            const int j = w_.table[at];
            if (j < 0) {
                w_.table[at] = static_cast<int>(i);
                break;
            }
            if (w_.keys[j].verts != key) continue;
            // A third facet on one ridge: not a hull.
            if (w_.keys[j].where < 0) return false;
            const int a = w_.keys[j].where, b = w_.keys[i].where;
            fs[a / kDim].nb[a % kDim] = b / kDim;
            fs[b / kDim].nb[b % kDim] = a / kDim;
            w_.keys[j].where = -1;  // paired
            w_.keys[i].where = -1;
            break;
        }
    }
    for (size_t i = 0; i < n; ++i)
        if (w_.keys[i].where >= 0) return false;  // a ridge with one facet
    w_.in_hull.push_back(point);
    return true;
}

bool Expander::certify(int nearest) const {
    const std::vector<Facet> &fs = w_.facets;
    for (int id = 0; id < static_cast<int>(fs.size()); ++id) {
        const Facet &f = fs[id];
        if (!f.alive) continue;
        if (!(f.h >= fs[nearest].h)) return false;  // belt and braces: the heap's minimum
        for (const int v : w_.in_hull) {
            const double off = dot(f.n, pt(v)) - f.h;
            if (off > kConvex * scale_) return false;
        }
        for (int k = 0; k < kDim; ++k) {
            if (std::abs(dot(f.n, pt(f.v[k])) - f.h) > kConvex * scale_) return false;
            const int g = f.nb[k];
            if (g < 0 || !fs[g].alive) return false;
            // g must point back: every ridge is shared by exactly two facets
            // (the ridges through each new point were matched by their vertices).
            bool back = false;
            for (int m = 0; m < kDim; ++m) back |= fs[g].nb[m] == id;
            if (!back) return false;
        }
    }
    // The nearest plane supports every point.
    const Facet &f = fs[nearest];
    for (int j = 0; j < count_; ++j)
        if (dot(f.n, pt(j)) - f.h > kSupport * scale_) return false;
    return true;
}

std::optional<OriginDepth> Expander::run(double min_depth) {
    if (!(min_depth >= 0)) return std::nullopt;  // an origin outside is not covered
    // The answer is good to about 3 kConvex scale_ (the final checks): only a
    // depth clear of min_depth by more than that is certain to exceed it.
    const double clear = min_depth + 4 * kConvex * scale_;
    std::array<int, kDim + 1> s;
    if (count_ < kDim + 1 || !initial_simplex(s)) return std::nullopt;
    std::sort(s.begin(), s.end());  // facets keep their vertices in ascending order
    interior_.fill(0.0);
    for (const int j : s)
        for (int i = 0; i < kDim; ++i) interior_[i] += pt(j)[i] / (kDim + 1);
    std::vector<Facet> &fs = w_.facets;
    fs.clear();
    w_.in_hull.assign(s.begin(), s.end());
    // Facet k omits s[k]; facets k and m meet across the ridge omitting both.
    for (int k = 0; k <= kDim; ++k) {
        Facet f;
        int c = 0;
        for (int q = 0; q <= kDim; ++q)
            if (q != k) {
                f.v[c] = s[q];
                f.nb[c] = q;
                ++c;
            }
        f.alive = true;
        f.mark = 0;
        if (!plane(f)) return std::nullopt;
        fs.push_back(f);
    }
    w_.heap.clear();
    for (int id = 0; id <= kDim; ++id) w_.heap.emplace_back(fs[id].h, id);
    std::make_heap(w_.heap.begin(), w_.heap.end(), std::greater<>());
    epoch_ = 0;
    // Each step adds a point not yet used, so count_ steps always suffice.
    for (int step = 0; step <= count_; ++step) {
        // The nearest live facet (ties: the lower id); dead ones are dropped
        // from the heap as they come up.
        while (!w_.heap.empty() && !fs[w_.heap.front().second].alive) {
            std::pop_heap(w_.heap.begin(), w_.heap.end(), std::greater<>());
            w_.heap.pop_back();
        }
        if (w_.heap.empty()) return std::nullopt;
        const int nearest = w_.heap.front().second;
        const Facet &f = fs[nearest];
        int far = -1;
        double reach = -INFINITY;
        for (int j = 0; j < count_; ++j) {
            const double d = dot(f.n, pt(j));
            if (d > reach) reach = d, far = j;
        }
        if (reach - f.h <= kSupport * scale_) {
            // The nearest facet supports the whole set.
            if (!(f.h > clear) || !certify(nearest)) return std::nullopt;
            OriginDepth out;
            out.depth = f.h;
            out.vertices = static_cast<int>(w_.in_hull.size());
            out.refits = refits_;
            for (const Facet &g : fs) out.facets += g.alive;
            return out;
        }
        if (std::find(w_.in_hull.begin(), w_.in_hull.end(), far) != w_.in_hull.end()) return std::nullopt;
        if (!add_point(nearest, far)) return std::nullopt;
    }
    return std::nullopt;
}

}  // namespace

std::optional<OriginDepth> certified_origin_depth(const Eigen::MatrixXd &points, double min_depth) {
    // Vertex ids are packed into 16 bits in the ridge keys.
    if (points.rows() != kDim || points.cols() >= (1 << 16)) return std::nullopt;
    for (Eigen::Index i = 0; i < points.size(); ++i)
        if (!std::isfinite(points.data()[i])) return std::nullopt;
    thread_local Work work;
    auto out = Expander(points, work).run(min_depth);
    // A default search creates about 2,000 facets (200 kB); 64-edge cones or
    // many contacts can create far more. Give such buffers back rather than
    // keep them for the thread's lifetime.
    if (work.facets.capacity() > (1u << 12)) work = Work();
    return out;
}

}  // namespace fcg::verify
