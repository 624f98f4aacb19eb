// Wrench construction: cone edges on the circular cone's boundary, the
// deterministic tangent basis, torques about c scaled by L.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "grasps.h"
#include "verify/wrenches.h"

namespace fcg::verify {
namespace {

const Eigen::Vector3d kNormals[] = {
    {0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, -1, 0}, {0.6, 0.8, 0}, {1 / std::sqrt(3.0), 1 / std::sqrt(3.0), -1 / std::sqrt(3.0)},
};

TEST(VerifyWrenches, TangentBasisIsOrthonormalAndRightHanded) {
    for (const auto &n : kNormals) {
        Eigen::Vector3d u, v;
        tangent_basis(n, u, v);
        EXPECT_NEAR(u.norm(), 1.0, 1e-15);
        EXPECT_NEAR(v.norm(), 1.0, 1e-15);
        EXPECT_NEAR(u.dot(n), 0.0, 1e-15);
        EXPECT_NEAR(v.dot(n), 0.0, 1e-15);
        EXPECT_NEAR(u.dot(v), 0.0, 1e-15);
        EXPECT_NEAR(u.cross(v).dot(n), 1.0, 1e-15);
    }
}

TEST(VerifyWrenches, TangentBasisFollowsTheStatedRule) {
    // n = z: least-aligned axis is x (ties with y go to the lower index),
    // u = z x x = y, v = z x y = -x. The Python check relies on this rule.
    Eigen::Vector3d u, v;
    tangent_basis({0, 0, 1}, u, v);
    EXPECT_TRUE(u.isApprox(Eigen::Vector3d(0, 1, 0)));
    EXPECT_TRUE(v.isApprox(Eigen::Vector3d(-1, 0, 0)));
}

TEST(VerifyWrenches, EdgesAreUnitAndOnTheConeBoundary) {
    for (double mu : {0.1, 0.25, 1.0, 3.0}) {
        for (int m : {3, 8, 64}) {
            for (const auto &n : kNormals) {
                const Eigen::Matrix3Xd e = cone_edges(n, mu, m);
                ASSERT_EQ(e.cols(), m);
                for (int k = 0; k < m; ++k) {
                    EXPECT_NEAR(e.col(k).norm(), 1.0, 1e-15);
                    // Half-angle of the cone is atan(mu): edges lie on it, so
                    // the polyhedral cone is inscribed (conservative).
                    EXPECT_NEAR(std::acos(std::min(1.0, e.col(k).dot(n))), std::atan(mu), 1e-12);
                }
                // Edges are evenly spread: the mean tangential part vanishes.
                const Eigen::Vector3d mean = e.rowwise().mean();
                EXPECT_NEAR((mean - mean.dot(n) * n).norm(), 0.0, 1e-14);
            }
        }
    }
}

TEST(VerifyWrenches, FrictionlessContactGivesOneWrench) {
    auto contacts = testing::tetrahedron_face_centres();
    WrenchOptions o = testing::options(0.0, testing::kTetrahedronL);
    const WrenchMatrix w = contact_wrenches(contacts, o);
    ASSERT_EQ(w.cols(), 4);  // one per contact, not 4 x cone_edges
    for (int i = 0; i < 4; ++i) EXPECT_TRUE(w.col(i).head<3>().isApprox(contacts[i].normal));
}

TEST(VerifyWrenches, TorqueIsAboutCentreAndScaled) {
    std::vector<Contact> contacts = {{{3, 2, 5}, {0, 0, 1}}};
    WrenchOptions o = testing::options(0.5, 4.0);
    o.cone_edges = 5;
    o.center = {1, 2, 3};
    const WrenchMatrix w = contact_wrenches(contacts, o);
    ASSERT_EQ(w.cols(), 5);
    const Eigen::Vector3d arm(2, 0, 2);
    for (int k = 0; k < 5; ++k) {
        const Eigen::Vector3d f = w.col(k).head<3>();
        EXPECT_TRUE(w.col(k).tail<3>().isApprox(arm.cross(f) / 4.0, 1e-14));
    }
}

}  // namespace
}  // namespace fcg::verify
