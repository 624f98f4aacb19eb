// Properties of the Ferrari-Canny epsilon that hold by construction:
// invariance under translation and scaling (thanks to the torque scale),
// growth with friction, nesting of cone refinements, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "grasps.h"
#include "verify/wrench_check.h"

namespace fcg::verify {
namespace {

using testing::options;

struct Case {
    const char *name;
    std::vector<Contact> contacts;
    Eigen::Vector3d center;
    double L;
    double mu_min;  // smallest mu at which the grasp closes, rounded up
};

std::vector<Case> cases() {
    // The skewed grasp keeps invariance from being an accident of symmetry.
    const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    return {{"tetrahedron", testing::tetrahedron_face_centres(), origin, testing::kTetrahedronL, 0.02},
            {"cube sides", testing::cube_side_face_centres(), origin, testing::kCubeL, 0.02},
            {"skewed tetrahedron", testing::skewed_tetrahedron(), testing::kSkewedCentre, testing::kSkewedL,
             0.4}};
}

WrenchOptions options_for(const Case &c, double mu) {
    WrenchOptions o = options(mu, c.L);
    o.center = c.center;
    return o;
}

double epsilon(const std::vector<Contact> &contacts, const WrenchOptions &o) {
    const WrenchCheck r = check_wrench_space(contacts, o);
    EXPECT_TRUE(r.force_closure) << r.reason;
    return r.epsilon;
}

TEST(VerifyEpsilon, InvariantUnderTranslation) {
    for (const Case &c : cases()) {
        const double e0 = epsilon(c.contacts, options_for(c, 0.6));
        const Eigen::Vector3d t(12.5, -3.25, 7.0);
        auto moved = c.contacts;
        for (auto &k : moved) k.point += t;
        auto o = options_for(c, 0.6);
        o.center += t;
        EXPECT_NEAR(epsilon(moved, o), e0, 1e-12) << c.name;
    }
}

TEST(VerifyEpsilon, InvariantUnderScalingWithTheTorqueScale) {
    for (const Case &c : cases()) {
        const double e0 = epsilon(c.contacts, options_for(c, 0.6));
        for (double s : {1e-3, 0.5, 40.0, 1e4}) {
            auto scaled = c.contacts;
            for (auto &k : scaled) k.point *= s;
            auto o = options_for(c, 0.6);
            o.center *= s;
            o.torque_scale *= s;
            EXPECT_NEAR(epsilon(scaled, o), e0, 1e-12) << c.name << " s = " << s;
        }
    }
}

TEST(VerifyEpsilon, IncreasesWithFriction) {
    for (const Case &c : cases()) {
        double previous = 0.0;
        for (double mu : {0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0}) {
            if (mu < c.mu_min) continue;
            const double e = epsilon(c.contacts, options_for(c, mu));
            EXPECT_GT(e, previous) << c.name << " mu = " << mu;
            previous = e;
        }
    }
}

TEST(VerifyEpsilon, HugeFrictionIsTheLimitOfLargeFriction) {
    // mu = 1e155 overflowed the cone edges' squared norm: every edge was 0
    // and no set was force closure. Beyond 1e20 the cones are half-spaces
    // to double precision, so epsilon no longer changes.
    for (const Case &c : cases()) {
        const double e20 = epsilon(c.contacts, options_for(c, 1e20));
        EXPECT_GT(e20, 0) << c.name;
        for (double mu : {1e99, 1e101, 1e155, 1e300, 1.7e308})
            EXPECT_NEAR(epsilon(c.contacts, options_for(c, mu)), e20, 1e-12) << c.name << " mu = " << mu;
    }
}

TEST(VerifyEpsilon, DoublingConeEdgesNeverLowersIt) {
    // The edges of the m-edge cone are among those of the 2m-edge cone, so
    // the hull can only grow. (Stops at 8 -> 16: hull size grows fast with
    // m, about 0.1 s at 64 wrenches, 1 s at 128, 10 s at 256.)
    for (const Case &c : cases()) {
        auto o = options_for(c, 0.6);
        for (int m : {3, 4, 6, 8}) {
            o.cone_edges = m;
            const double coarse = epsilon(c.contacts, o);
            o.cone_edges = 2 * m;
            EXPECT_GE(epsilon(c.contacts, o), coarse - 1e-14) << c.name << " m = " << m;
        }
    }
}

TEST(VerifyEpsilon, IndependentOfContactOrder) {
    for (const Case &c : cases()) {
        const double e0 = epsilon(c.contacts, options_for(c, 0.6));
        auto permuted = c.contacts;
        std::reverse(permuted.begin(), permuted.end());
        std::rotate(permuted.begin(), permuted.begin() + 1, permuted.end());
        EXPECT_NEAR(epsilon(permuted, options_for(c, 0.6)), e0, 1e-12) << c.name;
    }
}

TEST(VerifyEpsilon, DeterministicAndThreadSafe) {
    const auto contacts = testing::tetrahedron_face_centres();
    const auto o = options(0.4, testing::kTetrahedronL);
    const WrenchCheck ref = check_wrench_space(contacts, o);
    // Each call owns its qhull state, and the nearest-facet search its
    // thread's buffers, so concurrent calls give bit-identical answers to a
    // lone one.
    std::vector<double> eps(2 * 20);
    std::vector<int> facets(eps.size());
    auto work = [&](std::size_t first) {
        for (std::size_t i = first; i < eps.size(); i += 2) {
            const WrenchCheck r = check_wrench_space(contacts, o);
            eps[i] = r.epsilon;
            facets[i] = r.facet_count;
        }
    };
    std::thread a(work, 0), b(work, 1);
    a.join();
    b.join();
    for (std::size_t i = 0; i < eps.size(); ++i) {
        EXPECT_EQ(eps[i], ref.epsilon);
        EXPECT_EQ(facets[i], ref.facet_count);
    }
}

}  // namespace
}  // namespace fcg::verify
