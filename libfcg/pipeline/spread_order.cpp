// The farthest-point order of the faces' normals in which each tier of
// search_order.cpp enters the search (start: the tier's largest shrunk
// face; next: the face whose normal is farthest from every normal taken so
// far, by 1 - cos; ties: the lower index). The first sets are those of the
// first faces (the planner's enumeration), so they have well-spread normals
// and a capped or time-budgeted search meets valid sets at once instead of
// after every set of neighbouring faces.
//
// It is computed as far as the search asks (SpreadOrder), since the first
// grasp of a 23,000-face scan needs a handful of faces, and ordering all of
// them took 40 ms. The first steps update every face (a scan): while the
// largest distance R is large, each new normal lowers most distances. Once
// R is small, taking a face can only lower the distances of faces nearer to
// it than R, so only those are updated: normals are bucketed in a grid, a
// face's cells are visited when they meet the box of half-width sqrt(2 R)
// (plus rounding) about the normal taken, and the farthest face is the
// winner of a tournament tree over (distance, -index). Same arithmetic, same
// ties, so the same order as updating every face at every step.
#include "pipeline/spread_order.h"

#include <algorithm>
#include <cmath>

#include "pipeline/internal.h"

namespace fcg::pipeline::detail {

namespace {

// Below this many faces every face is updated at every step.
constexpr size_t kGridFrom = 512;
// Normals whose squared length is off 1 by more than this keep the scan:
// the box bound below assumes unit vectors.
constexpr double kUnitSlack = 1e-12;
// The scan gives way to the grid once R is below this: the box then holds a
// few percent of the sphere (measured on scans of 6,600 and 23,000 faces,
// fastest between 0.02 and 0.2).
constexpr double kGridBelow = 0.1;

}  // namespace

struct SpreadOrder::State {
    size_t n = 0, count = 0;
    std::vector<double> x, y, z, closest;  // closest: smallest 1 - cos to a face taken so far
    std::vector<char> taken;
    std::vector<uint32_t> order;  // n entries, the first `count` computed
    bool grid_allowed = false, grid = false;
    double R = INFINITY;  // no face not taken is farther than this from every face taken
    // Grid of normals: cell c holds members[start[c] .. start[c + 1]).
    int G = 1;
    std::vector<size_t> start;
    std::vector<uint32_t> members;
    // Tournament tree over the faces: node i holds the better of its two
    // children, leaves at [leaves, leaves + n), padding leaves hold n.
    std::vector<double> key;  // closest for faces not taken, -inf for those taken and for n
    std::vector<uint32_t> tree;
    size_t leaves = 1;

    // 1 - m . v as the order has always computed it: (mx x + my y) + mz z.
    double one_minus_cos(const Eigen::Vector3d &m, size_t k) const {
        return 1.0 - (m.x() * x[k] + m.y() * y[k] + m.z() * z[k]);
    }
    int cell(double c) const { return std::clamp(static_cast<int>(std::floor((c + 1.0) * (0.5 * G))), 0, G - 1); }
    bool better(uint32_t a, uint32_t b) const { return key[a] > key[b] || (key[a] == key[b] && a < b); }
    Eigen::Vector3d last() const {
        const uint32_t k = order[count - 1];
        return {x[k], y[k], z[k]};
    }
    void take(uint32_t k) {
        taken[k] = 1;
        order[count++] = k;
    }
    // Leaf k's key went down: only the nodes it won can change.
    void lowered(uint32_t k) {
        for (size_t i = (leaves + k) / 2; i >= 1 && tree[i] == k; i /= 2) {
            const uint32_t a = tree[2 * i], b = tree[2 * i + 1];
            tree[i] = better(b, a) ? b : a;
        }
    }

    void scan_step() {
        const Eigen::Vector3d m = last();
        size_t best = n;
        for (size_t k = 0; k < n; ++k) {
            if (taken[k]) continue;
            closest[k] = std::min(closest[k], one_minus_cos(m, k));
            if (best == n || closest[k] > closest[best]) best = k;  // ties: the lower index
        }
        R = closest[best];
        take(static_cast<uint32_t>(best));
        if (grid_allowed && R < kGridBelow && count < n) start_grid();
    }

    // Allocates everything first: should that throw, the state is as before
    // (the step that called it is done), and the exception ends the plan.
    void start_grid() {
        const int g = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(n) / 12.0)), 1, 128);
        G = g;  // about four normals per occupied cell: the sphere meets ~3 G^2 cells
        std::vector<int> cell_of(n);
        std::vector<size_t> st(static_cast<size_t>(G) * G * G + 1, 0);
        for (size_t k = 0; k < n; ++k) {
            cell_of[k] = (cell(x[k]) * G + cell(y[k])) * G + cell(z[k]);
            ++st[cell_of[k] + 1];
        }
        for (size_t c = 1; c < st.size(); ++c) st[c] += st[c - 1];
        std::vector<uint32_t> mem(n);
        {
            std::vector<size_t> fill(st.begin(), st.end() - 1);
            for (size_t k = 0; k < n; ++k) mem[fill[cell_of[k]]++] = static_cast<uint32_t>(k);
        }
        std::vector<double> ky(n + 1, -INFINITY);
        for (size_t k = 0; k < n; ++k)
            if (!taken[k]) ky[k] = closest[k];
        size_t lv = 1;
        while (lv < n) lv *= 2;
        std::vector<uint32_t> tr(2 * lv, static_cast<uint32_t>(n));
        start.swap(st);
        members.swap(mem);
        key.swap(ky);
        leaves = lv;
        tree.swap(tr);
        for (size_t k = 0; k < n; ++k) tree[leaves + k] = static_cast<uint32_t>(k);
        for (size_t i = leaves - 1; i >= 1; --i) {
            const uint32_t a = tree[2 * i], b = tree[2 * i + 1];
            tree[i] = better(b, a) ? b : a;
        }
        grid = true;
    }

    void grid_step() {
        const Eigen::Vector3d m = last();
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
                        const double d = one_minus_cos(m, k);
                        if (d < closest[k]) {
                            closest[k] = d;
                            key[k] = d;
                            lowered(k);
                        }
                    }
                }
        const uint32_t best = tree[1];
        R = closest[best];
        key[best] = -INFINITY;
        lowered(best);
        take(best);
    }

    void extend(size_t wanted) {
        wanted = std::min(wanted, n);
        while (count < wanted) grid ? grid_step() : scan_step();
    }
};

SpreadOrder::SpreadOrder(const std::vector<Eigen::Vector3d> &normals, size_t first)
    : n_(normals.size()), s_(std::make_unique<State>()) {
    State &s = *s_;
    s.n = n_;
    s.order.assign(n_, 0);
    data_ = s.order.data();
    if (n_ == 0) return;
    bool unit = true;
    s.x.reserve(n_);
    s.y.reserve(n_);
    s.z.reserve(n_);
    for (const Eigen::Vector3d &u : normals) {
        s.x.push_back(u.x());
        s.y.push_back(u.y());
        s.z.push_back(u.z());
        unit = unit && std::abs(u.squaredNorm() - 1.0) <= kUnitSlack;
    }
    s.grid_allowed = n_ >= kGridFrom && unit;
    s.closest.assign(n_, 3.0);
    s.taken.assign(n_, 0);
    s.take(static_cast<uint32_t>(first));
    ready_.store(s.count, std::memory_order_release);
}

SpreadOrder::~SpreadOrder() = default;

uint32_t SpreadOrder::extend_to(size_t p) const {
    std::lock_guard<std::mutex> lock(m_);
    State &s = *s_;
    if (p >= s.count) {
        // Doubling: a sweep over the positions takes the lock O(log n) times.
        s.extend(std::max(p + 1, 2 * s.count));
        ready_.store(s.count, std::memory_order_release);
    }
    return data_[p];
}

const std::vector<uint32_t> &SpreadOrder::all() const {
    if (n_ > 0) (void)(*this)[n_ - 1];
    return s_->order;
}

std::vector<uint32_t> farthest_point_order(const std::vector<Eigen::Vector3d> &normals, size_t first) {
    if (normals.empty()) return {};
    return SpreadOrder(normals, first).all();
}

}  // namespace fcg::pipeline::detail
