// The order in which faces enter the search: farthest-point order of their
// normals (start: the largest shrunk face; next: the face whose normal is
// farthest from every normal taken so far, by 1 - cos; ties: the lower
// index). Sets are enumerated lexicographically in this order, so the first
// sets have well-spread normals and a capped or time-budgeted search meets
// valid sets at once instead of after every set of neighbouring faces. A
// complete search examines the same sets whatever the order; the order only
// breaks ties between equal Q.
//
// Taking a face can only lower the distances of faces nearer to it than the
// current largest distance R, so past a few hundred faces only those are
// updated: normals are bucketed in a grid, and a face's cells are visited
// when they meet the box of half-width sqrt(2 R) (plus rounding) about the
// normal taken; the farthest face comes from a max-heap of (distance, index)
// with stale entries skipped. Same arithmetic, same ties, so the same order
// as updating every face at every step, in about F log F instead of F^2
// (23,700 faces of a scan: 0.9 s before the first face set).
#include <algorithm>
#include <cmath>
#include <queue>

#include "pipeline/internal.h"

namespace fcg::pipeline::detail {

namespace {

// Below this many faces every face is updated at every step.
constexpr size_t kGridFrom = 512;
// Normals whose squared length is off 1 by more than this keep the plain
// loop: the box bound below assumes unit vectors.
constexpr double kUnitSlack = 1e-12;

struct Normals {
    std::vector<double> x, y, z;
};

// 1 - m . v as the order has always computed it: (mx x + my y) + mz z.
inline double one_minus_cos(const Eigen::Vector3d &m, const Normals &v, size_t k) {
    return 1.0 - (m.x() * v.x[k] + m.y() * v.y[k] + m.z() * v.z[k]);
}

// Every face not yet taken, updated at every step.
void order_by_scan(const Normals &v, std::vector<double> &closest, std::vector<char> &taken,
                   std::vector<uint32_t> &order) {
    const size_t n = closest.size();
    while (order.size() < n) {
        const Eigen::Vector3d m(v.x[order.back()], v.y[order.back()], v.z[order.back()]);
        size_t best = n;
        for (size_t k = 0; k < n; ++k) {
            if (taken[k]) continue;
            closest[k] = std::min(closest[k], one_minus_cos(m, v, k));
            if (best == n || closest[k] > closest[best]) best = k;  // ties: the lower index
        }
        taken[best] = 1;
        order.push_back(static_cast<uint32_t>(best));
    }
}

void order_by_grid(const Normals &v, std::vector<double> &closest, std::vector<char> &taken,
                   std::vector<uint32_t> &order) {
    const size_t n = closest.size();
    // About four normals per occupied cell: the sphere meets ~3 G^2 cells.
    const int G = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(n) / 12.0)), 1, 128);
    // Monotone in x, so a point inside [lo, hi] is in a cell between theirs.
    auto cell = [G](double x) { return std::clamp(static_cast<int>(std::floor((x + 1.0) * (0.5 * G))), 0, G - 1); };
    std::vector<int> cell_of(n);
    std::vector<size_t> start(static_cast<size_t>(G) * G * G + 1, 0);
    for (size_t k = 0; k < n; ++k) {
        cell_of[k] = (cell(v.x[k]) * G + cell(v.y[k])) * G + cell(v.z[k]);
        ++start[cell_of[k] + 1];
    }
    for (size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    std::vector<uint32_t> members(n);
    {
        std::vector<size_t> fill(start.begin(), start.end() - 1);
        for (size_t k = 0; k < n; ++k) members[fill[cell_of[k]]++] = static_cast<uint32_t>(k);
    }
    // Largest distance first, then the lower index.
    struct Entry {
        double d;
        uint32_t k;
    };
    auto below = [](const Entry &a, const Entry &b) { return a.d < b.d || (a.d == b.d && a.k > b.k); };
    std::priority_queue<Entry, std::vector<Entry>, decltype(below)> heap(below);
    double R = INFINITY;  // no face is farther than this from every face taken
    while (order.size() < n) {
        const Eigen::Vector3d m(v.x[order.back()], v.y[order.back()], v.z[order.back()]);
        // A normal outside the box is more than r from m, so 1 - m . v
        // exceeds R by more than its rounding and cannot lower closest.
        int lo[3] = {0, 0, 0}, hi[3] = {G - 1, G - 1, G - 1};
        if (R < 2.0) {
            const double r = std::sqrt(2.0 * R + 4.0 * kUnitSlack) + kUnitSlack;
            for (int a = 0; a < 3; ++a) lo[a] = cell(m[a] - r), hi[a] = cell(m[a] + r);
        }
        for (int i = lo[0]; i <= hi[0]; ++i)
            for (int j = lo[1]; j <= hi[1]; ++j)
                for (int l = lo[2]; l <= hi[2]; ++l) {
                    const size_t c = (static_cast<size_t>(i) * G + j) * G + l;
                    for (size_t p = start[c]; p < start[c + 1]; ++p) {
                        const uint32_t k = members[p];
                        if (taken[k]) continue;
                        const double d = one_minus_cos(m, v, k);
                        if (d < closest[k]) {
                            closest[k] = d;
                            heap.push({d, k});
                        } else if (R == INFINITY) {
                            heap.push({closest[k], k});  // first step: every face enters the heap
                        }
                    }
                }
        while (taken[heap.top().k] || heap.top().d != closest[heap.top().k]) heap.pop();
        const Entry best = heap.top();
        heap.pop();
        R = best.d;
        taken[best.k] = 1;
        order.push_back(best.k);
    }
}

}  // namespace

std::vector<uint32_t> farthest_point_order(const std::vector<Eigen::Vector3d> &normals, size_t first) {
    const size_t n = normals.size();
    std::vector<uint32_t> order;
    if (n == 0) return order;
    order.reserve(n);
    Normals v;
    bool unit = true;
    for (const Eigen::Vector3d &u : normals) {
        v.x.push_back(u.x());
        v.y.push_back(u.y());
        v.z.push_back(u.z());
        unit = unit && std::abs(u.squaredNorm() - 1.0) <= kUnitSlack;
    }
    std::vector<double> closest(n, 3.0);  // smallest 1 - cos to a face taken so far
    std::vector<char> taken(n, 0);
    taken[first] = 1;
    order.push_back(static_cast<uint32_t>(first));
    if (n >= kGridFrom && unit) order_by_grid(v, closest, taken, order);
    else order_by_scan(v, closest, taken, order);
    return order;
}

std::vector<uint32_t> spread_order(const polyhedron::Polyhedron &object, const std::vector<ShrunkFace> &shrunk) {
    const size_t n = shrunk.size();
    if (n == 0) return {};
    size_t first = 0;
    double area = -1;
    for (size_t i = 0; i < n; ++i) {
        double a = 0;
        for (double x : shrunk[i].areas) a += x;
        if (a > area) area = a, first = i;
    }
    std::vector<Eigen::Vector3d> normals;
    normals.reserve(n);
    for (const ShrunkFace &f : shrunk) normals.push_back(object.faces[f.face].normal);
    return farthest_point_order(normals, first);
}

}  // namespace fcg::pipeline::detail
