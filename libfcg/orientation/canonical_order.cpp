#include "orientation/canonical_order.h"

#include <algorithm>
#include <cmath>

namespace fcg::orientation {

namespace {

// Entries within the caller's `tie` are equal (not rounded to a grid, whose
// steps noise could straddle).

// What the order sees of face i when the faces in `before` (in order) come
// first and those in `after` later: its cosines to `before` in order, then
// to `after` ascending (always 3), then its size and offset.
using Key = std::array<double, 5>;

struct Faces {
    const Quad &n;
    const std::array<double, 4> &size, &offset;
    double unit;
    double tie;

    Key key(int i, const int *before, int n_before, const int *after, int n_after) const {
        Key k{};
        int len = 0;
        for (int s = 0; s < n_before; ++s) k[len++] = n[i].dot(n[before[s]]);
        const int first_after = len;
        for (int s = 0; s < n_after; ++s) k[len++] = n[i].dot(n[after[s]]);
        std::sort(k.begin() + first_after, k.begin() + 3);
        k[3] = -size[i] / (unit * unit);
        k[4] = offset[i] / unit;
        return k;
    }
};

// -1, 0, 1: a is less than, equal to (within tie), greater than b.
int compare(const Key &a, const Key &b, double tie) {
    for (size_t k = 0; k < a.size(); ++k) {
        if (a[k] < b[k] - tie) return -1;
        if (a[k] > b[k] + tie) return 1;
    }
    return 0;
}

// A whole order compared by the keys of its faces in turn.
int compare_orders(const Faces &f, const std::array<int, 4> &a, const std::array<int, 4> &b) {
    for (int s = 0; s < 4; ++s) {
        const int c = compare(f.key(a[s], a.data(), s, a.data() + s + 1, 3 - s),
                              f.key(b[s], b.data(), s, b.data() + s + 1, 3 - s), f.tie);
        if (c != 0) return c;
    }
    return 0;
}

// What an order says of where its faces lie relative to their normals, in
// slot order: n_i . p_j for all i, j, then p_i . p_j for i < j. Turned
// copies of the set agree on all of it. Orders that tie on the keys and on
// the signed volume may still differ here: an even permutation keeps the
// volume (a star prism's two caps and two of its sides, swapped in pairs).
using Placement = std::array<double, 22>;
Placement placement(const Faces &f, const Quad &p, const std::array<int, 4> &a) {
    Placement r{};
    int k = 0;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r[k++] = f.n[a[i]].dot(p[a[j]]);
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) r[k++] = p[a[i]].dot(p[a[j]]);
    return r;
}

// Whether a is larger than b at the first entry where they differ by more than tie.
bool larger(const Placement &a, const Placement &b, double tie) {
    for (size_t k = 0; k < a.size(); ++k) {
        if (a[k] > b[k] + tie) return true;
        if (a[k] < b[k] - tie) return false;
    }
    return false;
}

// The greedy broke a tie by index: another choice there can lead to smaller
// keys later. Of all 24 orders the smallest by compare_orders; among those
// tied, the largest signed volume of the positions (when given), then the
// largest placement, then the greedy's order, then the first found.
std::array<int, 4> smallest_order(const Faces &f, const std::array<int, 4> &greedy, const Quad *positions) {
    std::array<int, 4> best = greedy, perm{0, 1, 2, 3};
    do {
        if (compare_orders(f, perm, best) < 0) best = perm;
    } while (std::next_permutation(perm.begin(), perm.end()));
    if (!positions) return compare_orders(f, greedy, best) == 0 ? greedy : best;
    auto volume = [positions](const std::array<int, 4> &a) {
        const Quad &p = *positions;
        return (p[a[1]] - p[a[0]]).dot((p[a[2]] - p[a[0]]).cross(p[a[3]] - p[a[0]]));
    };
    const std::array<int, 4> smallest = best;
    if (compare_orders(f, greedy, smallest) == 0) best = greedy;
    double best_volume = volume(best);
    perm = {0, 1, 2, 3};
    do {
        if (compare_orders(f, perm, smallest) != 0) continue;
        const double v = volume(perm);
        if (v > best_volume + f.tie) {
            best = perm;
            best_volume = v;
        }
    } while (std::next_permutation(perm.begin(), perm.end()));
    Placement best_placement = placement(f, *positions, best);
    perm = {0, 1, 2, 3};
    do {
        if (compare_orders(f, perm, smallest) != 0 || !(volume(perm) >= best_volume - f.tie)) continue;
        const Placement pl = placement(f, *positions, perm);
        if (larger(pl, best_placement, f.tie)) {
            best = perm;
            best_placement = pl;
        }
    } while (std::next_permutation(perm.begin(), perm.end()));
    return best;
}

}  // namespace

std::array<int, 4> canonical_order(const Quad &n, const std::array<double, 4> &size,
                                   const std::array<double, 4> &offset, double scale, const Quad *positions,
                                   double tie) {
    const Faces f{n, size, offset, scale > 0 ? scale : 1.0, tie};
    // Greedy: at each step the face with the smallest key given the faces
    // taken so far; ties keep the lower index.
    std::array<int, 4> order{};
    std::array<bool, 4> taken{};
    bool tied = false;  // some step chose by index
    for (int step = 0; step < 4; ++step) {
        int best = -1;
        Key best_key{};
        for (int i = 0; i < 4; ++i) {
            if (taken[i]) continue;
            int after[3], n_after = 0;
            for (int j = 0; j < 4; ++j)
                if (j != i && !taken[j]) after[n_after++] = j;
            const Key key = f.key(i, order.data(), step, after, n_after);
            const int c = best < 0 ? -1 : compare(key, best_key, f.tie);
            if (c < 0) {
                best = i;
                best_key = key;
            } else if (c == 0) {
                tied = true;
            }
        }
        order[step] = best;
        taken[best] = true;
    }
    return tied ? smallest_order(f, order, positions) : order;
}

}  // namespace fcg::orientation
