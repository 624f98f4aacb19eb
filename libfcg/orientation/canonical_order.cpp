#include "orientation/canonical_order.h"

#include <algorithm>
#include <cmath>

namespace fcg::orientation {

std::array<int, 4> canonical_order(const Quad &n, const std::array<double, 4> &size,
                                   const std::array<double, 4> &offset, double scale) {
    const double unit = scale > 0 ? scale : 1.0;
    // Lexicographic, entries within kTie taken as equal (not rounded to a
    // grid, whose steps noise could straddle).
    constexpr double kTie = 1e-6;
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
            }
        }
        order[step] = best;
        taken[best] = true;
    }
    return order;
}

}  // namespace fcg::orientation
