#include "orientation/canonical_order.h"

#include <algorithm>
#include <cmath>

namespace fcg::orientation {

namespace {

constexpr double kTie = 1e-6;

// Of the orders that the keys score as `order` (same cosines between the
// faces in order, same sizes and offsets, to kTie), the one with the largest
// signed volume of the positions (see canonical_order.h); `order` on ties.
std::array<int, 4> by_positions(const std::array<int, 4> &order, const Quad &n, const std::array<double, 4> &size,
                                const std::array<double, 4> &offset, double unit, const Quad &p) {
    auto scored_alike = [&](const std::array<int, 4> &a) {
        for (int i = 0; i < 4; ++i) {
            if (std::abs(size[a[i]] - size[order[i]]) > kTie * unit * unit) return false;
            if (std::abs(offset[a[i]] - offset[order[i]]) > kTie * unit) return false;
            for (int j = i + 1; j < 4; ++j)
                if (std::abs(n[a[i]].dot(n[a[j]]) - n[order[i]].dot(n[order[j]])) > kTie) return false;
        }
        return true;
    };
    auto volume = [&p](const std::array<int, 4> &a) {
        const Vec3 &o = p[a[0]];
        return (p[a[1]] - o).dot((p[a[2]] - o).cross(p[a[3]] - o));
    };
    std::array<int, 4> best = order;
    double best_volume = volume(order);
    std::array<int, 4> perm{0, 1, 2, 3};
    while (std::next_permutation(perm.begin(), perm.end())) {
        std::array<int, 4> a;
        for (int i = 0; i < 4; ++i) a[i] = order[perm[i]];
        if (!scored_alike(a)) continue;
        const double v = volume(a);
        if (v > best_volume + kTie) {
            best = a;
            best_volume = v;
        }
    }
    return best;
}

}  // namespace

std::array<int, 4> canonical_order(const Quad &n, const std::array<double, 4> &size,
                                   const std::array<double, 4> &offset, double scale, const Quad *positions) {
    const double unit = scale > 0 ? scale : 1.0;
    // Lexicographic, entries within kTie taken as equal (not rounded to a
    // grid, whose steps noise could straddle).
    // Per candidate: its cosines to the normals taken, then to the others
    // (ascending), always 3; then its size and offset.
    using Key = std::array<double, 5>;
    auto less = [](const Key &a, const Key &b) {
        for (size_t k = 0; k < a.size(); ++k) {
            if (a[k] < b[k] - kTie) return true;
            if (a[k] > b[k] + kTie) return false;
        }
        return false;
    };
    std::array<int, 4> order{};
    std::array<bool, 4> taken{};
    Key key{}, best_key{};
    bool tied = false;  // some step chose by index
    for (int step = 0; step < 4; ++step) {
        int best = -1;
        for (int i = 0; i < 4; ++i) {
            if (taken[i]) continue;
            int len = 0;
            for (int s = 0; s < step; ++s) key[len++] = n[i].dot(n[order[s]]);
            const int first_rest = len;
            for (int j = 0; j < 4; ++j)
                if (j != i && !taken[j]) key[len++] = n[i].dot(n[j]);
            std::sort(key.begin() + first_rest, key.begin() + 3);
            key[3] = -size[i] / (unit * unit);
            key[4] = offset[i] / unit;
            if (best < 0 || less(key, best_key)) {  // ties keep the lower index
                best = i;
                best_key = key;
            } else if (!less(best_key, key)) {
                tied = true;
            }
        }
        order[step] = best;
        taken[best] = true;
    }
    if (!tied || !positions) return order;
    return by_positions(order, n, size, offset, unit, *positions);
}

}  // namespace fcg::orientation
