// Force closure on grasps whose answer is known from mechanics.
#include <gtest/gtest.h>

#include <cmath>

#include "grasps.h"
#include "verify/wrench_check.h"

namespace fcg::verify {
namespace {

using testing::options;

TEST(VerifyForceClosure, TetrahedronFaceCentresWithFriction) {
    const WrenchCheck r = check_wrench_space(testing::tetrahedron_face_centres(),
                                             options(0.25, testing::kTetrahedronL));
    EXPECT_TRUE(r.force_closure) << r.reason;
    EXPECT_GT(r.epsilon, 1e-3);
    EXPECT_GT(r.facet_count, 0);
    EXPECT_EQ(r.wrench_count, 32);
    EXPECT_EQ(r.reason, "");
}

TEST(VerifyForceClosure, TetrahedronFaceCentresFrictionless) {
    // Four normal forces are four wrenches: they cannot span R^6.
    const WrenchCheck r = check_wrench_space(testing::tetrahedron_face_centres(),
                                             options(0.0, testing::kTetrahedronL));
    EXPECT_FALSE(r.force_closure);
    EXPECT_EQ(r.epsilon, 0.0);
    EXPECT_EQ(r.wrench_count, 4);
    EXPECT_EQ(r.facet_count, 0);
    EXPECT_NE(r.reason.find("do not span R^6"), std::string::npos) << r.reason;
}

TEST(VerifyForceClosure, CubeSideFacesAtMidHeight) {
    // Coplanar normals: the vertical force and the torques about horizontal
    // axes come only from friction, so mu > 0 closes and mu = 0 does not.
    const auto contacts = testing::cube_side_face_centres();
    const WrenchCheck with = check_wrench_space(contacts, options(0.25, testing::kCubeL));
    EXPECT_TRUE(with.force_closure) << with.reason;
    EXPECT_GT(with.epsilon, 1e-3);
    const WrenchCheck without = check_wrench_space(contacts, options(0.0, testing::kCubeL));
    EXPECT_FALSE(without.force_closure);
    EXPECT_EQ(without.epsilon, 0.0);
}

TEST(VerifyForceClosure, TwoAntipodalContactsNeverClose) {
    // Point contacts with friction cannot resist a torque about the line
    // joining them: every wrench lies in one hyperplane of R^6, whatever mu.
    const std::vector<Contact> contacts = {{{1, 0.2, -0.3}, {-1, 0, 0}}, {{-1, 0.2, -0.3}, {1, 0, 0}}};
    for (double mu : {0.0, 0.25, 1.0, 5.0}) {
        const WrenchCheck r = check_wrench_space(contacts, options(mu, testing::kCubeL));
        EXPECT_FALSE(r.force_closure) << "mu = " << mu;
        EXPECT_EQ(r.epsilon, 0.0) << "mu = " << mu;
        EXPECT_NE(r.reason.find("do not span R^6"), std::string::npos) << r.reason;
    }
}

TEST(VerifyForceClosure, FewerThanSevenFrictionlessContactsNeverClose) {
    // Frictionless, n contacts give n wrenches; R^6 needs at least 7.
    const double s = 1 / std::sqrt(3.0);
    const std::vector<Contact> all = {{{1, 0, 0}, {-1, 0, 0}},  {{-1, 0.5, 0}, {1, 0, 0}},
                                      {{0, 1, 0.5}, {0, -1, 0}}, {{0.3, -1, 0}, {0, 1, 0}},
                                      {{0, 0, 1}, {0, 0, -1}},   {{0.2, 0.1, -1}, {0, 0, 1}},
                                      {{0.5, 0.5, 0.5}, {-s, -s, -s}}};
    for (std::size_t n = 1; n <= 6; ++n) {
        const std::vector<Contact> some(all.begin(), all.begin() + n);
        const WrenchCheck r = check_wrench_space(some, options(0.0, testing::kCubeL));
        EXPECT_FALSE(r.force_closure) << n << " contacts";
        EXPECT_EQ(r.wrench_count, static_cast<int>(n));
    }
}

TEST(VerifyForceClosure, ThreeFrictionlessContactsDoNotCloseButThreeWithFrictionCan) {
    // Three contacts on a unit sphere's equator, 120 degrees apart, normals to
    // the centre. Frictionless: 3 wrenches. With friction three non-collinear
    // point contacts can close (torque about any axis: some contact is off
    // it), so "three contacts never close" holds only without friction.
    std::vector<Contact> contacts;
    const double pi = std::acos(-1.0);
    for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d p(std::cos(2 * pi * i / 3), std::sin(2 * pi * i / 3), 0);
        contacts.push_back({p, -p});
    }
    EXPECT_FALSE(check_wrench_space(contacts, options(0.0, 1.0)).force_closure);
    const WrenchCheck r = check_wrench_space(contacts, options(0.5, 1.0));
    EXPECT_TRUE(r.force_closure) << r.reason;
}

TEST(VerifyForceClosure, FourContactsOnOneFaceDoNotClose) {
    // All forces push into the same face: nothing pulls the other way. With
    // one normal and one mu every edge has the same normal component, so the
    // wrenches even lie on one affine hyperplane (f_z = const): reported as
    // not spanning R^6, epsilon 0.
    std::vector<Contact> contacts;
    for (double x : {-0.5, 0.5})
        for (double y : {-0.5, 0.5}) contacts.push_back({{x, y, 1}, {0, 0, -1}});
    const WrenchCheck r = check_wrench_space(contacts, options(0.8, testing::kCubeL));
    EXPECT_FALSE(r.force_closure);
    EXPECT_EQ(r.epsilon, 0.0);
    EXPECT_NE(r.reason.find("do not span R^6"), std::string::npos) << r.reason;
}

TEST(VerifyForceClosure, OffCentreContactsNeedMoreFriction) {
    // Full-dimensional hull with the origin outside: negative epsilon.
    WrenchOptions o = options(0.2, testing::kSkewedL);
    o.center = testing::kSkewedCentre;
    const WrenchCheck low = check_wrench_space(testing::skewed_tetrahedron(), o);
    EXPECT_FALSE(low.force_closure);
    EXPECT_LT(low.epsilon, -1e-3);
    EXPECT_GT(low.facet_count, 0);
    EXPECT_NE(low.reason.find("outside"), std::string::npos) << low.reason;
    o.mu = 0.5;
    const WrenchCheck high = check_wrench_space(testing::skewed_tetrahedron(), o);
    EXPECT_TRUE(high.force_closure) << high.reason;
    EXPECT_GT(high.epsilon, 1e-3);
}

TEST(VerifyForceClosure, SingleContactDoesNotClose) {
    const std::vector<Contact> one = {{{0, 0, 1}, {0, 0, -1}}};
    const WrenchCheck r = check_wrench_space(one, options(1.0, 1.0));
    EXPECT_FALSE(r.force_closure);
    EXPECT_EQ(r.wrench_count, 8);
}

TEST(VerifyForceClosure, ToleranceDecidesOnlyAtTheBoundary) {
    // The same grasp fails once the tolerance exceeds its epsilon.
    auto o = options(0.25, testing::kTetrahedronL);
    const auto contacts = testing::tetrahedron_face_centres();
    const double eps = check_wrench_space(contacts, o).epsilon;
    o.tolerance = eps * 1.01;
    const WrenchCheck r = check_wrench_space(contacts, o);
    EXPECT_FALSE(r.force_closure);
    // Well inside closure epsilon comes from the nearest-facet search, at the
    // boundary from qhull's full hull: the same plane, to round-off.
    EXPECT_NEAR(r.epsilon, eps, 1e-14);
    EXPECT_NE(r.reason.find("tolerance"), std::string::npos) << r.reason;
}

}  // namespace
}  // namespace fcg::verify
