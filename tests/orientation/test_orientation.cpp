// End-to-end orientation stage on sets with known answers, the quality
// factor V_e, bad input, determinism.
#include <gtest/gtest.h>

#include <random>

#include <thread>

#include <Eigen/Geometry>

#include "common/error.h"
#include "orientation/orientation.h"
#include "orientation/tetra.h"
#include "random_sets.h"

namespace fcg::orientation {
namespace {

// A rotation from a random unit quaternion, as the pipeline's pose test
// makes them (one distribution per test keeps each test's sequence).
Eigen::Matrix3d random_rotation(std::mt19937 &rng, std::normal_distribution<double> &gauss) {
    Eigen::Quaterniond q(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
    q.normalize();
    return q.toRotationMatrix();
}

const Quad kCubeSides{Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0)};
const Quad kTetra{Vec3(1, 1, 1).normalized(), Vec3(1, -1, -1).normalized(), Vec3(-1, 1, -1).normalized(),
                  Vec3(-1, -1, 1).normalized()};

TEST(Orientation, CubeSideFacesAcceptedThroughFriction) {
    const OrientationResult r = evaluate_orientation(kCubeSides, 0.25);
    ASSERT_TRUE(r.accepted) << r.reason;
    EXPECT_NEAR(r.r_star, M_PI / 2, 1e-12);
    EXPECT_NEAR(r.margin, std::atan(0.25), 1e-12);
    EXPECT_NE(r.path, NStarPath::kNormals);  // 0 is only on the boundary of conv(n)
    for (int i = 0; i < 4; ++i) {
        EXPECT_LE(angle_between(r.n_star[i], kCubeSides[i]), r.alpha);
        EXPECT_GT(r.beta[i], 0.0);
    }
    EXPECT_GT(r.ve, 0.0);
    EXPECT_TRUE(r.reason.empty());
}

TEST(Orientation, CubeSideFacesRejectedWithoutFriction) {
    const OrientationResult r = evaluate_orientation(kCubeSides, 0.0);
    EXPECT_FALSE(r.accepted);
    EXPECT_EQ(r.path, NStarPath::kNotSpanning);
    EXPECT_NE(r.reason.find("do not span"), std::string::npos) << r.reason;
}

TEST(Orientation, RegularTetrahedronWithoutFriction) {
    const OrientationResult r = evaluate_orientation(kTetra, 0.0);
    ASSERT_TRUE(r.accepted) << r.reason;
    EXPECT_EQ(r.path, NStarPath::kNormals);
    for (int i = 0; i < 4; ++i) {
        // n* = n, back from the set's own frame (so to rounding, not bit for bit).
        EXPECT_LT((r.n_star[i] - kTetra[i]).norm(), 1e-15);
        EXPECT_NEAR((r.n_f[i] - kTetra[i]).norm(), 0.0, 1e-15);
        EXPECT_EQ(r.beta[i], 0.0);  // mu = 0: the friction cone is a ray
    }
    EXPECT_NEAR(r.ve, 1.0 / 3.0, 1e-15);
    EXPECT_NEAR(r.q3, 1.0, 1e-14);
}

TEST(Orientation, RegularTetrahedronConesLimitedByT) {
    // With enough friction beta is set by T_i: the planes through the
    // origin parallel to the faces are at asin(1/3) from each n_i.
    const OrientationResult r = evaluate_orientation(kTetra, 1.0);
    ASSERT_TRUE(r.accepted);
    for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR((r.n_f[i] - kTetra[i]).norm(), 0.0, 1e-12);
        EXPECT_NEAR(r.beta[i], std::asin(1.0 / 3.0), 1e-12);
        EXPECT_LT(r.beta[i], r.alpha);
    }
    // With little friction the friction cone itself fits in T_i.
    const OrientationResult s = evaluate_orientation(kTetra, 0.2);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(s.beta[i], std::atan(0.2), 1e-14);
}

TEST(Orientation, NormalsInSmallCapRejected) {
    // Normals within 40 degrees of -z: 40 < 90 - atan(0.5) = 63.4 degrees.
    const Vec3 c = -Vec3::UnitZ();
    const double r = 40 * M_PI / 180;
    const Quad n{testing::Rng::at(c, r, 0.0), testing::Rng::at(c, r, 2.1), testing::Rng::at(c, r, 4.2),
                 testing::Rng::at(c, 0.3, 1.0)};
    const OrientationResult o = evaluate_orientation(n, 0.5);
    EXPECT_FALSE(o.accepted);
    EXPECT_LT(o.r_star, M_PI / 2 - std::atan(0.5));
    EXPECT_NEAR(o.r_star, r, 1e-12);
    EXPECT_LT(o.margin, 0.0);
    EXPECT_FALSE(o.reason.empty());
}

TEST(Orientation, VeOfRegularTetrahedronIsOneThird) {
    EXPECT_NEAR(quality_ve(kTetra), 1.0 / 3.0, 1e-15);
    EXPECT_NEAR(quality_q3(kTetra), 1.0, 1e-14);
    EXPECT_EQ(quality_ve(kCubeSides), 0.0);  // flat: origin not strictly inside
    // Origin outside: V_e = 0 (signed inradius negative).
    const Quad cap{Vec3::UnitZ(), Vec3(1, 0, 1).normalized(), Vec3(0, 1, 1).normalized(),
                   Vec3(-1, -1, 1).normalized()};
    EXPECT_LT(origin_inradius(cap), 0.0);
    EXPECT_EQ(quality_ve(cap), 0.0);
}

TEST(Orientation, BadInputGivesClearErrors) {
    auto expect_error = [](const Quad &n, double mu, fcg_status code, const char *words) {
        try {
            evaluate_orientation(n, mu);
            ADD_FAILURE() << "no error for " << words;
        } catch (const Error &e) {
            EXPECT_EQ(e.code(), code) << e.what();
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
        }
    };
    Quad nan = kTetra;
    nan[1].x() = NAN;
    Quad inf = kTetra;
    inf[3].z() = INFINITY;
    Quad longer = kTetra;
    longer[2] *= 2.0;
    Quad zero = kTetra;
    zero[0].setZero();
    expect_error(nan, 0.3, FCG_E_NON_FINITE, "normal 2 has a NaN");
    expect_error(inf, 0.3, FCG_E_NON_FINITE, "normal 4 has a NaN or infinite");
    expect_error(longer, 0.3, FCG_E_INVALID_ARGUMENT, "normal 3 is not a unit vector");
    expect_error(zero, 0.3, FCG_E_INVALID_ARGUMENT, "normal 1 is not a unit vector");
    expect_error(kTetra, -0.1, FCG_E_INVALID_ARGUMENT, "mu must be >= 0");
    expect_error(kTetra, NAN, FCG_E_NON_FINITE, "mu must be finite");
    expect_error(kTetra, INFINITY, FCG_E_NON_FINITE, "mu must be finite");
    // A normal off by rounding only is fine.
    Quad rounding = kTetra;
    rounding[0] *= 1 + 1e-12;
    EXPECT_NO_THROW(evaluate_orientation(rounding, 0.3));
}

TEST(Orientation, DeterministicAcrossThreads) {
    // No global state: the same sets on two threads give identical results.
    testing::Rng rng(8);
    std::vector<Quad> sets;
    for (int s = 0; s < 200; ++s) sets.push_back(testing::near_hemisphere_set(rng, std::atan(0.3)));
    auto run = [&](std::vector<OrientationResult> &out) {
        for (const Quad &n : sets) out.push_back(evaluate_orientation(n, 0.3));
    };
    std::vector<OrientationResult> a, b;
    std::thread ta(run, std::ref(a)), tb(run, std::ref(b));
    ta.join();
    tb.join();
    for (size_t k = 0; k < sets.size(); ++k) {
        EXPECT_EQ(a[k].accepted, b[k].accepted);
        EXPECT_EQ(a[k].path, b[k].path);
        for (int i = 0; i < 4; ++i) {
            EXPECT_EQ(a[k].n_f[i], b[k].n_f[i]);
            EXPECT_EQ(a[k].beta[i], b[k].beta[i]);
        }
    }
}


// The stage turns with the set: a rotated set gives the rotated n_f and the
// same beta and q3, also on the symmetric sets whose LP has many equal
// optima (which one the simplex picked used to depend on the coordinates).
TEST(Orientation, RotatingTheSetRotatesTheResult) {
    testing::Rng rng(20261215);
    std::vector<Quad> sets = {kCubeSides,
                              {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)},
                              {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 0.6, 0.8), Vec3(0, 0.6, -0.8)}};
    while (sets.size() < 40) {
        const Quad n{rng.direction(), rng.direction(), rng.direction(), rng.direction()};
        if (evaluate_orientation(n, 0.3).accepted) sets.push_back(n);
    }
    for (size_t s = 0; s < sets.size(); ++s) {
        const OrientationResult base = evaluate_orientation(sets[s], 0.3);
        ASSERT_TRUE(base.accepted) << "set " << s << ": " << base.reason;
        for (int trial = 0; trial < 3; ++trial) {
            const Eigen::Matrix3d R =
                Eigen::AngleAxisd(rng.uniform(0, 2 * M_PI), rng.direction()).toRotationMatrix();
            Quad m;
            for (int i = 0; i < 4; ++i) m[i] = R * sets[s][i];
            const OrientationResult r = evaluate_orientation(m, 0.3);
            ASSERT_TRUE(r.accepted) << "set " << s << " rotated: " << r.reason;
            EXPECT_EQ(r.path, base.path) << "set " << s;
            EXPECT_NEAR(r.q3, base.q3, 1e-9) << "set " << s;
            for (int i = 0; i < 4; ++i) {
                EXPECT_NEAR(r.beta[i], base.beta[i], 1e-9) << "set " << s << " finger " << i;
                EXPECT_LT((r.n_f[i] - R * base.n_f[i]).norm(), 1e-9) << "set " << s << " finger " << i;
                EXPECT_LT((r.n_star[i] - R * base.n_star[i]).norm(), 1e-9) << "set " << s << " finger " << i;
            }
        }
    }
}

// Two faces with one normal (a non-convex solid's parallel sides, e.g. an L
// prism's) give the LP two equal tips. Exactly equal they leave a facet
// with no plane; equal up to a rotation's rounding they used to give it a
// plane of noise, and the moves then ended elsewhere in some poses.
TEST(Orientation, TwoFacesWithOneNormalTurnWithTheSet) {
    testing::Rng rng(20261216);
    std::vector<Quad> sets = {{Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, -1, 0), Vec3(0, 0, -1)},
                              {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 0.6, 0.8)}};
    while (sets.size() < 12) {
        const Vec3 d = rng.direction();
        const Quad n{d, d, rng.direction(), rng.direction()};
        if (evaluate_orientation(n, 0.25).accepted) sets.push_back(n);
    }
    for (size_t s = 0; s < sets.size(); ++s) {
        const OrientationResult base = evaluate_orientation(sets[s], 0.25);
        ASSERT_TRUE(base.accepted) << "set " << s << ": " << base.reason;
        // Rotations from random unit quaternions, as the pipeline's pose
        // test makes them: the first set's fourth one used to end elsewhere.
        std::mt19937 qrng(5);
        std::normal_distribution<double> gauss;
        for (int trial = 0; trial < 30; ++trial) {
            const Eigen::Matrix3d R = random_rotation(qrng, gauss);
            Quad m;
            for (int i = 0; i < 4; ++i) m[i] = R * sets[s][i];
            const OrientationResult r = evaluate_orientation(m, 0.25);
            ASSERT_TRUE(r.accepted) << "set " << s << " rotated: " << r.reason;
            EXPECT_NEAR(r.q3, base.q3, 1e-9) << "set " << s << " trial " << trial;
            for (int i = 0; i < 4; ++i)
                EXPECT_LT((r.n_f[i] - R * base.n_f[i]).norm(), 1e-9) << "set " << s << " finger " << i;
        }
    }
}

// Normals `n` on one line, with positions `p` and optional face axes `a`:
// the result turns with 30 random rotations (seed), to 1e-12. Returns how
// far it moves without the last hint given (the axes, or else the
// positions), which the hint must have been needed for.
double moved_without_last_hint(const Quad &n, const Quad &p, const Quad *a, uint32_t seed) {
    const OrientationResult base = evaluate_orientation(n, 0.25, {}, &p, a);
    EXPECT_TRUE(base.accepted) << base.reason;
    std::mt19937 qrng(seed);
    std::normal_distribution<double> gauss;
    double moved_without = 0;
    for (int trial = 0; trial < 30; ++trial) {
        const Eigen::Matrix3d R = random_rotation(qrng, gauss);
        Quad m, mp, ma;
        for (int i = 0; i < 4; ++i) m[i] = R * n[i], mp[i] = R * p[i], ma[i] = a ? Vec3(R * (*a)[i]) : Vec3::Zero();
        const OrientationResult r = evaluate_orientation(m, 0.25, {}, &mp, a ? &ma : nullptr);
        EXPECT_TRUE(r.accepted) << "trial " << trial << ": " << r.reason;
        EXPECT_NEAR(r.q3, base.q3, 1e-12) << "trial " << trial;
        for (int i = 0; i < 4; ++i)
            EXPECT_LT((r.n_f[i] - R * base.n_f[i]).norm(), 1e-12) << "trial " << trial << " finger " << i;
        const OrientationResult blind = a ? evaluate_orientation(m, 0.25, {}, &mp) : evaluate_orientation(m, 0.25);
        for (int i = 0; i < 4; ++i) moved_without = std::max(moved_without, (blind.n_f[i] - R * base.n_f[i]).norm());
    }
    return moved_without;
}

const Quad kOnOneLine{Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(-1, 0, 0)};

// Normals on one line (a U channel's four walls) fit every rotation about
// it alike; with the faces' positions the stage's frame takes its second
// axis from them, so the result turns with the set. Without positions it
// follows an axis rule of the pose, which is what this test must not see.
TEST(Orientation, NormalsOnOneLineTurnWithTheFacesPositions) {
    const Quad p{Vec3(-0.5, 0.1, 0), Vec3(0.2, 0.2, 0), Vec3(-0.2, 0.2, 0), Vec3(0.5, 0.1, 0)};
    EXPECT_GT(moved_without_last_hint(kOnOneLine, p, nullptr, 5), 1e-3)
        << "without positions the poses should differ, or this test shows nothing";
    // Positions on the line itself say nothing either: the axis rule again,
    // and still a valid result.
    const Quad on_line{Vec3(-0.5, 0, 0), Vec3(0.2, 0, 0), Vec3(-0.2, 0, 0), Vec3(0.5, 0, 0)};
    EXPECT_TRUE(evaluate_orientation(kOnOneLine, 0.25, {}, &on_line).accepted);
}

// Positions on the line too (a square frame's four walls facing +-y,
// centred on one line through c_m): the faces' axes in their planes turn
// the frame. The first face has none (a square): the second's is taken.
TEST(Orientation, PositionsOnTheLineLeaveTheFrameToTheFacesAxes) {
    const Quad p{Vec3(-0.5, 0, 0), Vec3(0.2, 0, 0), Vec3(-0.2, 0, 0), Vec3(0.5, 0, 0)};
    const Quad axes{Vec3(0, 0, 0), Vec3(0, 0.6, 0.8), Vec3(0, 0.6, 0.8), Vec3(0, 1, 0)};
    EXPECT_GT(moved_without_last_hint(kOnOneLine, p, &axes, 6), 1e-3)
        << "without axes the poses should differ, or this test shows nothing";
}

// Near-ties are not left to rounding: perturbing the cube's side normals by
// 1e-14 (as the face normals of a mesh are) changes nothing that matters.
TEST(Orientation, RoundingDoesNotPickAmongEqualOptima) {
    const OrientationResult base = evaluate_orientation(kCubeSides, 0.25);
    testing::Rng rng(7);
    for (int trial = 0; trial < 20; ++trial) {
        Quad m;
        for (int i = 0; i < 4; ++i) m[i] = (kCubeSides[i] + 1e-14 * rng.direction()).normalized();
        const OrientationResult r = evaluate_orientation(m, 0.25);
        ASSERT_TRUE(r.accepted);
        EXPECT_EQ(r.path, base.path);
        EXPECT_NEAR(r.q3, base.q3, 1e-9) << "trial " << trial;
        for (int i = 0; i < 4; ++i) EXPECT_LT((r.n_f[i] - base.n_f[i]).norm(), 1e-9) << "trial " << trial;
    }
}

}  // namespace
}  // namespace fcg::orientation
