#include "verify/origin_depth.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <vector>

namespace fcg::verify {
namespace {

constexpr int kDim = 6;
using Vec = std::array<double, kDim>;

// Tolerances in units of the largest coordinate (the wrenches are O(1)).
// A point less than kVisible beyond a facet's plane counts as on it; a facet
// whose plane has a point of the whole set less than kSupport beyond it
// supports the set; the final check allows kConvex. Round-off of a facet
// plane through O(1) points is ~1e-15.
constexpr double kVisible = 1e-12;
constexpr double kSupport = 1e-12;
constexpr double kConvex = 1e-10;
// A simplex whose smallest elimination pivot is below this (relative to the
// largest edge) is too thin for its plane to be trusted.
constexpr double kThin = 1e-9;

struct Facet {
    std::array<int, kDim> v;   // vertices (indices into the points)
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
    bool operator<(const RidgeKey &o) const { return verts != o.verts ? verts < o.verts : where < o.where; }
};

struct Work {
    std::vector<Facet> facets;
    std::vector<int> stack, visible, in_hull;
    std::vector<RidgeKey> keys;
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
    bool add_point(int facet, int point);
    bool certify(int nearest) const;

    const double *p_;
    int count_;
    Work &w_;
    double scale_;
    Vec interior_{};
    int epoch_ = 0;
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
    if (std::abs(inside) <= kThin * largest) return false;
    if (inside < 0) {
        for (double &x : n) x = -x;
        h = -h;
    }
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
            Facet nf;
            nf.v = fs[f].v;
            nf.v[k] = point;
            nf.nb.fill(-1);
            nf.nb[k] = across;
            nf.alive = true;
            nf.mark = 0;
            if (!plane(nf)) return false;
            const int id = static_cast<int>(fs.size());
            Facet &other = fs[across];
            int slot = -1;
            for (int m = 0; m < kDim; ++m)
                if (other.nb[m] == f) slot = m;
            if (slot < 0) return false;
            other.nb[slot] = id;
            for (int m = 0; m < kDim; ++m) {
                if (m == k) continue;
                std::array<int, kDim - 2> r;
                int c = 0;
                for (int q = 0; q < kDim; ++q)
                    if (q != k && q != m) r[c++] = nf.v[q];
                std::sort(r.begin(), r.end());
                uint64_t packed = 0;
                for (const int x : r) packed = (packed << 16) | static_cast<uint64_t>(x);
                w_.keys.push_back({packed, id * kDim + m});
            }
            fs.push_back(nf);  // `other` and `fs[f]` may move: not used below
        }
    }
    for (const int f : w_.visible) fs[f].alive = false;
    // The new facets meet across their ridges through `point` in pairs.
    std::sort(w_.keys.begin(), w_.keys.end());
    if (w_.keys.size() % 2) return false;
    for (size_t i = 0; i < w_.keys.size(); i += 2) {
        const RidgeKey &a = w_.keys[i], &b = w_.keys[i + 1];
        if (a.verts != b.verts) return false;
        if (i + 2 < w_.keys.size() && w_.keys[i + 2].verts == a.verts) return false;
        fs[a.where / kDim].nb[a.where % kDim] = b.where / kDim;
        fs[b.where / kDim].nb[b.where % kDim] = a.where / kDim;
    }
    w_.in_hull.push_back(point);
    return true;
}

bool Expander::certify(int nearest) const {
    const std::vector<Facet> &fs = w_.facets;
    for (int id = 0; id < static_cast<int>(fs.size()); ++id) {
        const Facet &f = fs[id];
        if (!f.alive) continue;
        if (!(f.h >= fs[nearest].h)) return false;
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
    std::array<int, kDim + 1> s;
    if (count_ < kDim + 1 || !initial_simplex(s)) return std::nullopt;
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
    epoch_ = 0;
    // Each step adds a point not yet used, so count_ steps always suffice.
    for (int step = 0; step <= count_; ++step) {
        int nearest = -1;
        for (int id = 0; id < static_cast<int>(fs.size()); ++id)
            if (fs[id].alive && (nearest < 0 || fs[id].h < fs[nearest].h)) nearest = id;
        const Facet &f = fs[nearest];
        int far = -1;
        double reach = -INFINITY;
        for (int j = 0; j < count_; ++j) {
            const double d = dot(f.n, pt(j));
            if (d > reach) reach = d, far = j;
        }
        if (reach - f.h <= kSupport * scale_) {
            // The nearest facet supports the whole set.
            if (!(f.h > min_depth) || !certify(nearest)) return std::nullopt;
            OriginDepth out;
            out.depth = f.h;
            out.vertices = static_cast<int>(w_.in_hull.size());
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
    return Expander(points, work).run(min_depth);
}

}  // namespace fcg::verify
