// Bounded memory for long searches: the valid sets that can no longer reach
// the best K are dropped as the search goes.
//
// Q = q1 q2 q3 with q1 = (D - d) / D and q2 = V / V_max, D and V_max the
// maxima over every valid set. V_max only scales every Q, so the ranking at
// the end is that of (D - d) w with w = V q3, for a D >= D0, the largest d
// seen so far. As a function of s = 1/D that key, divided by D, is the line
// w - s d w, so set j beats set i for every D >= D0 when it does at both
// ends, D = D0 and D = infinity: a_j > a_i and b_j > b_i with a = w and
// b = (D0 - d) w. A set beaten so by at least `levels` others is never among
// the best `levels` at the end (the highest-ranked dropped set would have
// all its dominators above it, all kept), so it is dropped.
//
// The comparisons keep a relative margin (kMargin) far above the rounding
// of Q's three divisions and products, so that a set that ties, or nearly
// ties, is never dropped: the sets kept rank exactly as in the full list.
#include <algorithm>
#include <numeric>

#include "pipeline/internal.h"

namespace fcg::pipeline::detail {

namespace {
constexpr double kMargin = 1e-9;

// Counts of the points added so far with rank >= r (Fenwick tree over ranks).
class RankCounter {
public:
    explicit RankCounter(size_t n) : tree_(n + 1, 0) {}
    void add(size_t rank) {
        for (size_t i = rank + 1; i < tree_.size(); i += i & (~i + 1)) ++tree_[i];
    }
    // Points added with rank < r.
    uint64_t below(size_t r) const {
        uint64_t c = 0;
        for (size_t i = r; i > 0; i -= i & (~i + 1)) c += tree_[i];
        return c;
    }

private:
    std::vector<uint64_t> tree_;
};
}  // namespace

double ranking_distance(const Candidate &c, double eps) { return c.d_c > eps ? c.d_c : 0.0; }

bool admits_types(const Candidate &c, unsigned types) {
    return (c.concurrent && (types & unsigned(GraspType::kConcurrent))) ||
           (c.pairing >= 0 && (types & (unsigned(GraspType::kFlatPencil) | unsigned(GraspType::kRegulus))));
}

size_t drop_beaten_candidates(std::vector<Candidate> &cs, double eps, double d0, uint64_t levels) {
    const size_t n = cs.size();
    if (n <= levels) return 0;
    std::vector<double> a(n), b(n);
    for (size_t i = 0; i < n; ++i) {
        a[i] = cs[i].V_c * cs[i].q3;
        // d0 = 0: every set so far has d = 0, so q1 = 1 for it whatever
        // d_max becomes, and a alone ranks them (both ends are the same).
        b[i] = d0 > 0 ? (d0 - ranking_distance(cs[i], eps)) * a[i] : a[i];
    }
    // i in descending a; the sets with a >= (1 + kMargin) a_i are a prefix
    // of that order, added to the counter (by the rank of b) as i goes down.
    std::vector<size_t> by_a(n);
    std::iota(by_a.begin(), by_a.end(), size_t{0});
    std::stable_sort(by_a.begin(), by_a.end(), [&](size_t x, size_t y) { return a[x] > a[y]; });
    std::vector<double> b_sorted(b);
    std::sort(b_sorted.begin(), b_sorted.end());
    RankCounter counter(n);
    uint64_t added = 0;
    std::vector<char> drop(n, 0);
    size_t next = 0;
    for (size_t k = 0; k < n; ++k) {
        const size_t i = by_a[k];
        const double a_need = (1 + kMargin) * a[i];
        for (; next < n && a[by_a[next]] >= a_need; ++next) {
            const size_t j = by_a[next];
            // Only a set with Q > 0 whatever D and V_max turn out to be beats
            // another strictly: a > 0 and b > 0.
            if (!(a[j] > 0 && b[j] > 0)) continue;
            counter.add(static_cast<size_t>(std::lower_bound(b_sorted.begin(), b_sorted.end(), b[j]) -
                                            b_sorted.begin()));
            ++added;
        }
        if (added < levels) continue;
        // Dominators: added with b >= (1 + kMargin) b_i (and b > 0, as added).
        const double b_need = (1 + kMargin) * b[i];
        const size_t r = static_cast<size_t>(std::lower_bound(b_sorted.begin(), b_sorted.end(), b_need) -
                                             b_sorted.begin());
        if (added - counter.below(r) >= levels) drop[i] = 1;
    }
    size_t kept = 0;
    for (size_t i = 0; i < n; ++i)
        if (!drop[i]) {
            if (kept != i) cs[kept] = cs[i];
            ++kept;
        }
    cs.resize(kept);
    return n - kept;
}

}  // namespace fcg::pipeline::detail
