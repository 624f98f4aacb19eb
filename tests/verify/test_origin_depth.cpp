// certified_origin_depth(), the nearest-facet fast path of the wrench test:
// known answers, agreement with qhull's full hull on random and symmetric
// wrench sets, and that it declines (returns nothing) whenever it is not sure.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

#include "grasps.h"
#include "verify/hull_margin.h"
#include "verify/origin_depth.h"
#include "verify/wrench_check.h"
#include "verify/wrenches.h"

namespace fcg::verify {
namespace {

Eigen::MatrixXd cross_polytope6(double r) {
    Eigen::MatrixXd p(6, 12);
    p << r * Eigen::MatrixXd::Identity(6, 6), -r * Eigen::MatrixXd::Identity(6, 6);
    return p;
}

// Four random contacts on the unit sphere, normals roughly inward.
std::vector<Contact> random_contacts(std::mt19937 &rng) {
    std::normal_distribution<double> g;
    std::vector<Contact> c;
    for (int i = 0; i < 4; ++i) {
        const Eigen::Vector3d p = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
        const Eigen::Vector3d n = (-p + 0.5 * Eigen::Vector3d(g(rng), g(rng), g(rng))).normalized();
        c.push_back({p, n});
    }
    return c;
}

TEST(VerifyOriginDepth, CrossPolytope) {
    const auto d = certified_origin_depth(cross_polytope6(2.0), 1e-9);
    ASSERT_TRUE(d.has_value());
    EXPECT_NEAR(d->depth, 2.0 / std::sqrt(6.0), 1e-12);
    EXPECT_EQ(d->vertices, 12);  // every facet is at the same distance: all are needed
    EXPECT_EQ(d->facets, 64);
}

TEST(VerifyOriginDepth, OffCentreSimplex) {
    // A simplex with the origin inside but off its centre, so its facets are
    // at different distances; the nearest one is qhull's.
    Eigen::MatrixXd p(6, 7);
    p << -Eigen::MatrixXd::Identity(6, 6), 2.0 * Eigen::VectorXd::Ones(6);
    p.array() += 0.1;
    const HullMargin ref = origin_margin(p, 1e-9);
    ASSERT_EQ(ref.status, HullMargin::Status::ok);
    ASSERT_GT(ref.margin, 0.0);
    const auto d = certified_origin_depth(p, 1e-9);
    ASSERT_TRUE(d.has_value());
    EXPECT_NEAR(d->depth, ref.margin, 1e-12);
    EXPECT_EQ(d->facets, 7);
}

// Random wrench sets with every cone edge count the library is commonly run
// with: whenever it answers, the answer is qhull's to round-off, and it
// answers on (nearly) every set that is well inside closure.
TEST(VerifyOriginDepth, AgreesWithQhullOnRandomWrenches) {
    std::mt19937 rng(11);
    const double mus[] = {0.2, 0.5, 1.0};
    const int edges[] = {3, 4, 8, 12};
    int inside = 0, answered = 0, outside = 0;
    long facets = 0, refits = 0;
    for (int t = 0; t < 800; ++t) {
        WrenchOptions o;
        o.mu = mus[t % 3];
        o.cone_edges = edges[(t / 3) % 4];
        const Eigen::MatrixXd w = contact_wrenches(random_contacts(rng), o);
        const HullMargin ref = origin_margin(w, o.tolerance);
        const auto d = certified_origin_depth(w, 2e-9);
        const bool well_inside = ref.status == HullMargin::Status::ok && ref.margin > 2e-9;
        inside += well_inside;
        outside += !well_inside;
        if (!d) continue;
        ++answered;
        ASSERT_TRUE(well_inside) << "set " << t << ": answered " << d->depth << ", qhull " << ref.margin;
        EXPECT_NEAR(d->depth, ref.margin, 1e-12) << "set " << t;
        EXPECT_LE(d->vertices, w.cols());
        facets += d->facets;
        refits += d->refits;
    }
    EXPECT_GT(inside, 200);
    EXPECT_GT(outside, 200);
    EXPECT_GE(answered, inside * 99 / 100) << answered << " of " << inside;
    // The cheap plane formula gives nearly every new facet (speed, not
    // correctness: the fallback gives the same planes).
    EXPECT_LT(refits, facets / 20) << refits << " refits for " << facets << " facets";
}

// Symmetric grasps put many facets at one distance and many points on one
// facet plane (each contact's cone edges lie on a circle): the hardest input.
TEST(VerifyOriginDepth, SymmetricGraspsMatchQhull) {
    struct Case {
        std::vector<Contact> contacts;
        double mu, L;
    };
    const Case cases[] = {
        {testing::tetrahedron_face_centres(), 0.25, testing::kTetrahedronL},
        {testing::tetrahedron_face_centres(), 0.0001, testing::kTetrahedronL},
        {testing::cube_side_face_centres(), 0.5, testing::kCubeL},
        {testing::cube_side_face_centres(), 1.0, testing::kCubeL},
    };
    for (const Case &c : cases)
        for (const int e : {4, 8, 16}) {
            WrenchOptions o = testing::options(c.mu, c.L);
            o.cone_edges = e;
            const Eigen::MatrixXd w = contact_wrenches(c.contacts, o);
            const HullMargin ref = origin_margin(w, o.tolerance);
            const auto d = certified_origin_depth(w, 2e-9);
            if (ref.status != HullMargin::Status::ok || ref.margin <= 2e-9) {
                EXPECT_FALSE(d.has_value()) << "mu " << c.mu << " edges " << e;
                continue;
            }
            ASSERT_TRUE(d.has_value()) << "mu " << c.mu << " edges " << e;
            EXPECT_NEAR(d->depth, ref.margin, 1e-12) << "mu " << c.mu << " edges " << e;
        }
}

TEST(VerifyOriginDepth, DeclinesWhenNotSure) {
    // Origin outside: the cross-polytope moved by more than its inradius.
    Eigen::MatrixXd moved = cross_polytope6(1.0);
    moved.row(0).array() += 1.5;
    EXPECT_FALSE(certified_origin_depth(moved, 1e-9).has_value());
    // Origin on the boundary: a box corner.
    Eigen::MatrixXd corner(6, 64);
    for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 6; ++i) corner(i, j) = (j >> i & 1) ? 1.0 : 0.0;
    EXPECT_FALSE(certified_origin_depth(corner, 1e-9).has_value());
    // Deeper than asked for is fine; shallower than min_depth is declined.
    const double r = 1.0 / std::sqrt(6.0);
    EXPECT_TRUE(certified_origin_depth(cross_polytope6(1.0), r - 1e-6).has_value());
    EXPECT_FALSE(certified_origin_depth(cross_polytope6(1.0), r + 1e-6).has_value());
    // Flat: 20 points in a 5-D subspace.
    std::mt19937 rng(5);
    std::normal_distribution<double> g;
    Eigen::MatrixXd flat(6, 20);
    for (int j = 0; j < 20; ++j)
        for (int i = 0; i < 6; ++i) flat(i, j) = i == 5 ? 0.0 : g(rng);
    EXPECT_FALSE(certified_origin_depth(flat, 1e-9).has_value());
    // Too few points, the wrong dimension, and a NaN.
    EXPECT_FALSE(certified_origin_depth(cross_polytope6(1.0).leftCols(6), 1e-9).has_value());
    EXPECT_FALSE(certified_origin_depth(Eigen::MatrixXd::Identity(5, 5), 1e-9).has_value());
    Eigen::MatrixXd nan = cross_polytope6(1.0);
    nan(2, 3) = std::nan("");
    EXPECT_FALSE(certified_origin_depth(nan, 1e-9).has_value());
}

// The whole wrench test takes the fast path where it can and gives the same
// verdict and epsilon as the full hull (origin_margin) everywhere.
TEST(VerifyOriginDepth, WrenchCheckAgreesWithFullHull) {
    std::mt19937 rng(23);
    int closed = 0, fast = 0;
    for (int t = 0; t < 300; ++t) {
        WrenchOptions o;
        o.mu = t % 2 ? 0.3 : 0.8;
        const std::vector<Contact> c = random_contacts(rng);
        const WrenchCheck r = check_wrench_space(c, o);
        const HullMargin ref = origin_margin(contact_wrenches(c, o), o.tolerance);
        ASSERT_EQ(ref.status, HullMargin::Status::ok);
        EXPECT_EQ(r.force_closure, ref.margin > o.tolerance) << "set " << t;
        EXPECT_NEAR(r.epsilon, ref.margin, 1e-12) << "set " << t;
        // Which path answered shows in the facet count: the partial hull has
        // far fewer facets than qhull's whole one on these asymmetric sets.
        if (r.force_closure) {
            ++closed;
            fast += r.facet_count < ref.facets;
        }
    }
    EXPECT_GT(closed, 50);
    EXPECT_GE(fast, closed * 9 / 10) << fast << " of " << closed;
}

// Points just beyond a facet (between the visibility tolerance and the final
// convexity check), far and tiny coordinates, duplicates, frictionless
// contacts and 64-edge cones: answered right or not at all.
TEST(VerifyOriginDepth, AwkwardInputAnsweredRightOrNotAtAll) {
    auto check = [](const Eigen::MatrixXd &p, const char *what, double scale) {
        const HullMargin ref = origin_margin(p, -1.0);
        const auto d = certified_origin_depth(p, 1e-9 * scale);
        if (!d) return false;
        EXPECT_EQ(ref.status, HullMargin::Status::ok) << what;
        EXPECT_NEAR(d->depth, ref.margin, 1e-10 * scale) << what;
        return true;
    };
    // The cross-polytope with a point 5e-11 beyond the centre of every facet.
    Eigen::MatrixXd bumped(6, 12 + 64);
    bumped.leftCols(12) = cross_polytope6(1.0);
    for (int f = 0; f < 64; ++f) {
        Eigen::VectorXd c(6);
        for (int i = 0; i < 6; ++i) c(i) = (f >> i & 1) ? 1.0 / 6 : -1.0 / 6;
        bumped.col(12 + f) = c + 5e-11 * c.normalized();
    }
    check(bumped, "bumped cross-polytope", 1.0);
    // Scaled far up and down.
    for (const double k : {1e3, 1e-3}) EXPECT_TRUE(check(k * cross_polytope6(1.0), "scaled", k)) << k;
    // Every wrench twice.
    std::mt19937 rng(41);
    WrenchOptions o;
    o.mu = 0.7;
    Eigen::MatrixXd w;
    do w = contact_wrenches(random_contacts(rng), o);
    while (origin_margin(w, 1e-9).margin < 1e-3);
    Eigen::MatrixXd twice(6, 2 * w.cols());
    twice << w, w;
    EXPECT_TRUE(check(twice, "duplicates", 1.0));
    // Frictionless: one wrench per contact, so it takes seven or more.
    o.mu = 0.0;
    int answered = 0;
    for (int t = 0; t < 200; ++t) {
        std::vector<Contact> c;
        for (int k = 0; k < 3; ++k)
            for (const Contact &x : random_contacts(rng)) c.push_back(x);
        answered += check(contact_wrenches(c, o), "frictionless", 1.0);
    }
    EXPECT_GT(answered, 5);
    // 64-edge cones: 256 wrenches, a partial hull big enough that its
    // buffers are given back after (and used again) (qhull's whole hull would take seconds, so
    // the reference is the 32-edge hull, whose wrenches are a subset: its
    // epsilon is a lower bound, and every direction's support an upper one).
    o.mu = 0.5;
    o.cone_edges = 32;
    // The symmetric tetrahedron grasp: its nearest facet needs nearly the
    // whole hull.
    const std::vector<Contact> wide = testing::tetrahedron_face_centres();
    o.torque_scale = testing::kTetrahedronL;
    const Eigen::MatrixXd w32 = contact_wrenches(wide, o);
    o.cone_edges = 64;
    const Eigen::MatrixXd w64 = contact_wrenches(wide, o);
    const HullMargin ref32 = origin_margin(w32, 1e-9);
    ASSERT_GT(ref32.margin, 1e-2);
    const auto d64 = certified_origin_depth(w64, 1e-9);
    ASSERT_TRUE(d64.has_value());
    EXPECT_GE(d64->depth, ref32.margin - 1e-12);
    std::normal_distribution<double> g;
    for (int t = 0; t < 2000; ++t) {
        Eigen::VectorXd u(6);
        for (int i = 0; i < 6; ++i) u(i) = g(rng);
        u.normalize();
        EXPECT_GE((u.transpose() * w64).maxCoeff(), d64->depth - 1e-12);
    }
    EXPECT_GT(d64->facets, 3000);  // the buffers grew well past a default search's
    EXPECT_TRUE(check(cross_polytope6(1.0), "after 64 edges", 1.0));
    // A negative min_depth would let an origin outside through: refused.
    EXPECT_FALSE(certified_origin_depth(cross_polytope6(1.0), -1.0).has_value());
}

// Its work buffers are per thread: threads running side by side get what
// one thread gets.
TEST(VerifyOriginDepth, ThreadsAgree) {
    std::mt19937 rng(31);
    std::vector<Eigen::MatrixXd> sets;
    WrenchOptions o;
    o.mu = 0.6;
    for (int t = 0; t < 80; ++t) sets.push_back(contact_wrenches(random_contacts(rng), o));
    std::vector<double> alone(sets.size(), -1.0);
    for (size_t k = 0; k < sets.size(); ++k)
        if (const auto d = certified_origin_depth(sets[k], 2e-9)) alone[k] = d->depth;
    std::vector<std::vector<double>> seen(4, std::vector<double>(sets.size(), -1.0));
    std::vector<std::thread> pool;
    for (int th = 0; th < 4; ++th)
        pool.emplace_back([&, th] {
            for (int rep = 0; rep < 3; ++rep)
                for (size_t k = 0; k < sets.size(); ++k) {
                    const size_t j = (k * 7 + th * 13) % sets.size();
                    if (const auto d = certified_origin_depth(sets[j], 2e-9)) seen[th][j] = d->depth;
                }
        });
    for (std::thread &t : pool) t.join();
    for (int th = 0; th < 4; ++th) EXPECT_EQ(seen[th], alone) << "thread " << th;
}

}  // namespace
}  // namespace fcg::verify
