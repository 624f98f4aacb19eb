// Candidates dropped during the search (candidate_bound.cpp): the sets kept
// rank exactly as the best of the full list, whatever d_max >= d0 and V_max
// turn out to be, and a planned search gives the same grasps with the drop
// as without it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "helpers.h"
#include "pipeline/internal.h"

using namespace fcg;
using pipeline::detail::Candidate;

namespace {

// Random candidates with ties and the edge cases of the keys: d_c at d0
// (q1 = 0), within eps of c_m (counted as 0), V_c = 0, exact repeats.
std::vector<Candidate> random_candidates(std::mt19937 &rng, size_t n, double eps, double &d0, double &v0) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Candidate> cs(n);
    d0 = 0;
    v0 = 0;
    for (size_t i = 0; i < n; ++i) {
        Candidate &c = cs[i];
        c.order = i;
        const double r = u(rng);
        if (r < 0.05 && i > 0) {  // a repeat of an earlier one (a symmetric copy)
            const uint64_t order = c.order;
            c = cs[rng() % i];
            c.order = order;
        } else {
            c.d_c = r < 0.1 ? 0.5 * eps : u(rng);
            c.V_c = r > 0.97 ? 0.0 : u(rng) * u(rng);
            c.q3 = 0.05 + 0.95 * u(rng);
        }
        d0 = std::max(d0, pipeline::detail::ranking_distance(c, eps));
        v0 = std::max(v0, c.V_c);
    }
    return cs;
}

std::vector<uint64_t> ranked_orders(std::vector<Candidate> cs, double eps, double d_max, double v_max, size_t top) {
    pipeline::detail::score_and_rank(cs, eps, d_max, v_max);
    std::vector<uint64_t> o;
    for (size_t i = 0; i < std::min(top, cs.size()); ++i) o.push_back(cs[i].order);
    return o;
}

TEST(CandidateBound, KeptSetsRankAsTheBestOfTheFullList) {
    std::mt19937 rng(20261223);
    const double eps = 1e-9;
    size_t dropped_total = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const size_t n = 50 + rng() % 2000;
        const uint64_t levels = 1 + rng() % 40;
        double d0, v0;
        std::vector<Candidate> all = random_candidates(rng, n, eps, d0, v0);
        std::vector<Candidate> kept = all;
        const size_t dropped = pipeline::detail::drop_beaten_candidates(kept, eps, d0, levels);
        dropped_total += dropped;
        ASSERT_EQ(kept.size() + dropped, n);
        ASSERT_GE(kept.size(), std::min<size_t>(n, levels));
        // Kept in their order, a subset.
        for (size_t i = 1; i < kept.size(); ++i) ASSERT_LT(kept[i - 1].order, kept[i].order);
        // The best `levels` agree for the d_max the search ends with: d0
        // itself, farther sets found later, or far more.
        for (double d_max : {d0, d0 * 1.0000001, d0 * 1.5, d0 * 10, d0 * 1e6})
            for (double v_max : {v0, v0 * 3}) {
                SCOPED_TRACE(testing::Message() << "trial " << trial << " d_max " << d_max << " v_max " << v_max);
                ASSERT_EQ(ranked_orders(kept, eps, d_max, v_max, levels), ranked_orders(all, eps, d_max, v_max, levels));
            }
    }
    // The drop did drop (the test would pass trivially otherwise).
    EXPECT_GT(dropped_total, 100000u);
}

TEST(CandidateBound, SetsAllAtTheCentreOfMassRankByVolumeAndDirections) {
    // Every d_c within eps of c_m (d0 = 0): q1 = 1 for all of them, whatever
    // d_max the search ends with, so V_c q3 alone ranks them.
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double eps = 1e-9;
    std::vector<Candidate> all(3000);
    double v0 = 0;
    for (size_t i = 0; i < all.size(); ++i) {
        all[i].order = i;
        all[i].d_c = u(rng) * eps;
        all[i].V_c = u(rng);
        all[i].q3 = 0.1 + 0.9 * u(rng);
        v0 = std::max(v0, all[i].V_c);
    }
    std::vector<Candidate> kept = all;
    EXPECT_GT(pipeline::detail::drop_beaten_candidates(kept, eps, 0.0, 20), 2900u);
    for (double d_max : {0.0, 0.5, 3.0})
        EXPECT_EQ(ranked_orders(kept, eps, d_max, v0, 20), ranked_orders(all, eps, d_max, v0, 20)) << d_max;
}

TEST(CandidateBound, EqualSetsAreNeverDroppedForEachOther) {
    // 100 symmetric copies of one set: none beats another, all are kept.
    std::vector<Candidate> cs(100);
    for (size_t i = 0; i < cs.size(); ++i) {
        cs[i].order = i;
        cs[i].d_c = 0.3;
        cs[i].V_c = 0.2;
        cs[i].q3 = 0.5;
    }
    cs.push_back(cs[0]);
    cs.back().d_c = 0.6;  // the farthest (q1 = 0) ...
    cs.back().order = 100;
    // ... ties with the others as d_max grows without bound, so it stays;
    // with a smaller V_c it is below them for every d_max and goes.
    EXPECT_EQ(pipeline::detail::drop_beaten_candidates(cs, 1e-9, 0.6, 5), 0u);
    cs.back().V_c = 0.1;
    EXPECT_EQ(pipeline::detail::drop_beaten_candidates(cs, 1e-9, 0.6, 5), 1u);
    EXPECT_EQ(cs.size(), 100u);
    EXPECT_EQ(pipeline::detail::drop_beaten_candidates(cs, 1e-9, 0.6, 100), 0u);
}

struct Solid {
    const char *name;
    shapes::Mesh mesh;
};

std::vector<Solid> solids() {
    std::vector<shapes::Point> pts;
    std::mt19937 rng(7);
    std::normal_distribution<double> g;
    for (int i = 0; i < 16; ++i) pts.push_back({g(rng), 0.6 * g(rng), 0.3 * g(rng)});
    return {{"icosahedron", shapes::icosahedron(1)},
            {"random-hull", shapes::convex_hull(pts)},
            {"L-prism", shapes::prism(shapes::l_shape(), 0, 0.7)},
            {"star-prism", shapes::prism(shapes::star(5, 1, 0.5), 0, 0.4)}};
}

void expect_same_plan(const pipeline::PlanResult &a, const pipeline::PlanResult &b) {
    ASSERT_EQ(a.grasps.size(), b.grasps.size());
    for (size_t i = 0; i < a.grasps.size(); ++i) {
        const auto &x = a.grasps[i], &y = b.grasps[i];
        EXPECT_EQ(x.type, y.type);
        EXPECT_EQ(x.faces, y.faces);
        EXPECT_EQ(x.quality, y.quality);  // bit for bit
        EXPECT_EQ(x.epsilon, y.epsilon);
        for (int k = 0; k < 4; ++k) EXPECT_EQ(x.contacts[k].point, y.contacts[k].point);
    }
    EXPECT_EQ(a.stats.position_ok, b.stats.position_ok);
    EXPECT_EQ(a.stats.verification_rejected, b.stats.verification_rejected);
}

TEST(CandidateBound, DroppingDuringTheSearchGivesTheSameGrasps) {
    for (const Solid &s : solids()) {
        const polyhedron::Polyhedron P = test::to_polyhedron(s.mesh);
        for (unsigned k : {1u, 3u})
            for (unsigned threads : {1u, 2u})
                for (bool sym : {true, false}) {
                    SCOPED_TRACE(testing::Message() << s.name << " K " << k << " threads " << threads << " sym " << sym);
                    pipeline::PlanOptions o = test::opts(0.4, k);
                    o.threads = threads;
                    o.use_symmetry = sym;
                    o.candidate_drop_at = 0;
                    const pipeline::PlanResult all = pipeline::plan_grasps(P, o);
                    EXPECT_EQ(all.stats.candidates_dropped, 0u);
                    // Drop whenever the kept sets double, with the default
                    // slack and with none (where any best set that yields no
                    // grasp sends the search round again).
                    o.candidate_drop_at = 1;
                    for (uint32_t slack : {256u, 0u}) {
                        o.candidate_slack = slack;
                        const pipeline::PlanResult bounded = pipeline::plan_grasps(P, o);
                        expect_same_plan(all, bounded);
                        if (slack == 0) {  // not a no-op
                            EXPECT_GT(bounded.stats.candidates_dropped, all.stats.position_ok / 4);
                        }
                    }
                }
    }
}

}  // namespace

namespace {

// Frictionless contacts never hold (four wrenches cannot span R^6), so on
// the icosahedron at mu = 0 every valid set fails verification: more sets
// fail than the slack covers, and the search runs again keeping them all
// (nothing dropped in the result), with the same outcome as without drops.
TEST(CandidateBound, MoreFailuresThanTheSlackRunTheSearchAgain) {
    const polyhedron::Polyhedron P = test::to_polyhedron(shapes::icosahedron(1));
    pipeline::PlanOptions o = test::opts(0.0);
    o.threads = 1;
    o.candidate_drop_at = 0;
    const pipeline::PlanResult all = pipeline::plan_grasps(P, o);
    ASSERT_GT(all.stats.position_ok, 100u);
    ASSERT_TRUE(all.grasps.empty());
    o.candidate_drop_at = 1;
    o.candidate_slack = 2;
    const pipeline::PlanResult again = pipeline::plan_grasps(P, o);
    EXPECT_TRUE(again.grasps.empty());
    EXPECT_EQ(again.stats.candidates_dropped, 0u);
    EXPECT_EQ(again.stats.no_grasp_reason, all.stats.no_grasp_reason);
    EXPECT_EQ(again.stats.verification_rejected, all.stats.verification_rejected);
    EXPECT_EQ(again.stats.position_ok, all.stats.position_ok);
    // With a time budget the second run gets what the first left of it.
    o.time_budget_s = 60;
    const pipeline::PlanResult budgeted = pipeline::plan_grasps(P, o);
    EXPECT_EQ(budgeted.stats.candidates_dropped, 0u);
    EXPECT_TRUE(budgeted.stats.complete);
    EXPECT_EQ(budgeted.stats.verification_rejected, all.stats.verification_rejected);
}

}  // namespace
