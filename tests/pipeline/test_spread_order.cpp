// The search order of the faces: the grid-accelerated farthest-point order
// is the plain one (every face updated at every step, as the planner did
// before), tie for tie, on normals with exact repeats, opposite pairs and
// the symmetric sets of a sphere.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include "pipeline/internal.h"
#include "shapes.h"

using fcg::pipeline::detail::farthest_point_order;
using fcg::pipeline::detail::SpreadOrder;

namespace {

// The planner's order before the grid (a list of the faces not taken, kept
// in index order and erased from), written out again here.
std::vector<uint32_t> plain_order(const std::vector<Eigen::Vector3d> &nv, size_t first) {
    std::vector<uint32_t> order{static_cast<uint32_t>(first)}, left;
    std::vector<double> x, y, z, closest;
    for (size_t i = 0; i < nv.size(); ++i) {
        if (i == first) continue;
        left.push_back(static_cast<uint32_t>(i));
        x.push_back(nv[i].x());
        y.push_back(nv[i].y());
        z.push_back(nv[i].z());
        closest.push_back(3.0);
    }
    Eigen::Vector3d m = nv[first];
    while (!left.empty()) {
        size_t best = 0;
        for (size_t k = 0; k < left.size(); ++k) {
            closest[k] = std::min(closest[k], 1.0 - (m.x() * x[k] + m.y() * y[k] + m.z() * z[k]));
            if (closest[k] > closest[best]) best = k;
        }
        order.push_back(left[best]);
        m = Eigen::Vector3d(x[best], y[best], z[best]);
        for (auto *v : {&x, &y, &z, &closest}) v->erase(v->begin() + static_cast<long>(best));
        left.erase(left.begin() + static_cast<long>(best));
    }
    return order;
}

std::vector<Eigen::Vector3d> random_normals(std::mt19937 &rng, size_t n) {
    std::normal_distribution<double> g;
    std::vector<Eigen::Vector3d> v;
    while (v.size() < n) {
        const double r = std::uniform_real_distribution<double>(0, 1)(rng);
        if (r < 0.1 && !v.empty()) {
            v.push_back(v[rng() % v.size()]);  // an exact repeat (parallel faces)
        } else if (r < 0.2 && !v.empty()) {
            v.push_back(-v[rng() % v.size()]);  // an opposite face
        } else if (r < 0.3) {  // clustered: the many near-equal faces of a scan
            Eigen::Vector3d u = v.empty() ? Eigen::Vector3d::UnitZ() : v.back();
            u += 1e-4 * Eigen::Vector3d(g(rng), g(rng), g(rng));
            v.push_back(u.normalized());
        } else {
            v.push_back(Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized());
        }
    }
    return v;
}

TEST(SpreadOrder, GridOrderIsThePlainOrder) {
    std::mt19937 rng(4242);
    for (size_t n : {3u, 100u, 511u, 512u, 600u, 1500u, 4000u}) {
        for (int trial = 0; trial < 3; ++trial) {
            const auto v = random_normals(rng, n);
            const size_t first = rng() % n;
            ASSERT_EQ(farthest_point_order(v, first), plain_order(v, first)) << n << " normals, trial " << trial;
        }
    }
}

TEST(SpreadOrder, SymmetricNormalsTieAsBefore) {
    // A uv sphere's normals: rings of exactly equal distances, so ties decide
    // most steps; and a float-rounded copy of them (not unit to 1e-12:
    // the plain loop is kept, the same order either way).
    const fcg::shapes::Mesh m = fcg::shapes::uv_sphere(30, 60);
    std::vector<Eigen::Vector3d> v, rounded;
    for (const auto &t : m.triangles) {
        const Eigen::Vector3d a(m.vertices[t[0]][0], m.vertices[t[0]][1], m.vertices[t[0]][2]);
        const Eigen::Vector3d b(m.vertices[t[1]][0], m.vertices[t[1]][1], m.vertices[t[1]][2]);
        const Eigen::Vector3d c(m.vertices[t[2]][0], m.vertices[t[2]][1], m.vertices[t[2]][2]);
        v.push_back((b - a).cross(c - a).normalized());
        const Eigen::Vector3d &u = v.back();  // (through round_to_float: gcc may drop a plain cast's round trip)
        rounded.emplace_back(fcg::shapes::round_to_float(u.x()), fcg::shapes::round_to_float(u.y()),
                             fcg::shapes::round_to_float(u.z()));
    }
    ASSERT_GT(v.size(), 3000u);
    for (size_t first : {size_t{0}, v.size() / 2, v.size() - 1}) {
        EXPECT_EQ(farthest_point_order(v, first), plain_order(v, first));
        EXPECT_EQ(farthest_point_order(rounded, first), plain_order(rounded, first));
    }
}

TEST(SpreadOrder, ReadInAnyOrderFromThreadsIsTheWholeOrder) {
    // The planner reads the order lazily from its workers: whatever is read
    // first, by whichever thread, each position holds the face the whole
    // order puts there (scan, grid and the switch between them included).
    std::mt19937 rng(77);
    for (size_t n : {50u, 700u, 6000u}) {
        const auto v = random_normals(rng, n);
        const size_t first = rng() % n;
        const std::vector<uint32_t> whole = plain_order(v, first);
        {
            const SpreadOrder o(v, first);
            EXPECT_EQ(o[3], whole[3]);  // a capped search's first set
            EXPECT_EQ(o[0], whole[0]);
            EXPECT_EQ(o.all(), whole);
        }
        const SpreadOrder o(v, first);
        std::vector<std::vector<uint32_t>> seen(4, std::vector<uint32_t>(n));
        std::vector<std::thread> pool;
        for (unsigned t = 0; t < 4; ++t)
            pool.emplace_back([&, t] {
                std::mt19937 r(t);
                for (size_t k = 0; k < n; ++k) {
                    // ascending, descending, strided, random
                    const size_t p = t == 0 ? k : t == 1 ? n - 1 - k : t == 2 ? (k * 7919) % n : r() % n;
                    seen[t][p] = o[p] + 1;
                }
            });
        for (auto &th : pool) th.join();
        for (unsigned t = 0; t < 4; ++t)
            for (size_t p = 0; p < n; ++p)
                if (seen[t][p] != 0) {
                    ASSERT_EQ(seen[t][p] - 1, whole[p]) << n << " normals, thread " << t << ", position " << p;
                }
    }
}

}  // namespace
