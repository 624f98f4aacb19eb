// Wrench construction: cone edges on the circular cone's boundary, the
// deterministic tangent basis, torques about c scaled by L.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "grasps.h"
#include "verify/wrench_check.h"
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

TEST(VerifyWrenches, ConesAreTurnedTowardsTheCentre) {
    Eigen::Vector3d u, v;
    // Normal +z, the centre at (-2, 0, 1) from the contact: the tangential
    // part of (c - p) is (-2, 0, 0), so u = -x and v = z x -x = -y.
    const std::vector<Contact> one{{Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(0, 0, 1)}};
    contact_tangent_basis(one, 0, {0, 0, 1}, Eigen::Vector3d(-1, 1, 2), 1e-6, u, v);
    EXPECT_TRUE(u.isApprox(Eigen::Vector3d(-1, 0, 0)));
    EXPECT_TRUE(v.isApprox(Eigen::Vector3d(0, -1, 0)));
    // The centre on the normal line, and no other contact: the axis rule.
    Eigen::Vector3d ua, va;
    tangent_basis({0, 0, 1}, ua, va);
    contact_tangent_basis(one, 0, {0, 0, 1}, Eigen::Vector3d(1, 1, 4), 1e-6, u, v);
    EXPECT_EQ(u, ua);
    EXPECT_EQ(v, va);
}

TEST(VerifyWrenches, EpsilonDoesNotChangeWhenTheGraspIsTurned) {
    // Turning the contacts and the centre together turns every wrench's
    // force and torque, so the hull and its distance from 0 are the same.
    std::mt19937 rng(3);
    std::normal_distribution<double> g;
    auto dir = [&] { return Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized(); };
    int compared = 0;
    for (int s = 0; s < 40; ++s) {
        std::vector<Contact> cs;
        for (int i = 0; i < 4; ++i) {
            const Eigen::Vector3d p = dir();
            cs.push_back({p, (-p + 0.3 * dir()).normalized()});  // roughly inward
        }
        WrenchOptions o = testing::options(0.4, 1.0);
        o.center = Eigen::Vector3d(0.05, -0.1, 0.02);
        const WrenchCheck base = check_wrench_space(cs, o);
        const Eigen::Matrix3d R = Eigen::AngleAxisd(2.0 + s, dir()).toRotationMatrix();
        const Eigen::Vector3d shift(3, -1, 2);
        std::vector<Contact> turned;
        for (const Contact &c : cs) turned.push_back({R * c.point + shift, R * c.normal});
        WrenchOptions ot = o;
        ot.center = R * o.center + shift;
        const WrenchCheck t = check_wrench_space(turned, ot);
        EXPECT_EQ(t.force_closure, base.force_closure) << s;
        EXPECT_NEAR(t.epsilon, base.epsilon, 1e-9) << s;
        ++compared;
    }
    EXPECT_EQ(compared, 40);
}

TEST(VerifyWrenches, ContactsFacingTheCentreTurnWithTheGraspToo) {
    // A concurrent grasp through the centre (every regular solid's best):
    // each normal line passes through c, so no contact has a direction
    // towards it, and the coordinate axes made epsilon move with the pose
    // (an audit: 1.65% over 40 poses of one hull grasp). The other
    // contacts' centroid turns the cone instead, or, when that is on the
    // line too (a regular tetrahedron's face centres), the farthest other
    // contact; both turn with the grasp.
    std::mt19937 rng(5);
    std::normal_distribution<double> g;
    auto dir = [&] { return Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized(); };
    const double s3 = 1 / std::sqrt(3.0);
    const std::vector<std::vector<Eigen::Vector3d>> sets = {
        {{s3, s3, s3}, {s3, -s3, -s3}, {-s3, s3, -s3}, {-s3, -s3, s3}},  // a regular tetrahedron's face centres
        {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, 0, 1}},                   // a cube's
        {dir(), dir(), dir(), dir()}};                                    // anywhere on a sphere about c
    for (size_t k = 0; k < sets.size(); ++k) {
        std::vector<Contact> cs;
        for (const Eigen::Vector3d &p : sets[k]) cs.push_back({p, -p.normalized()});
        WrenchOptions o = testing::options(0.3, 1.0);
        o.center = Eigen::Vector3d::Zero();
        const WrenchCheck base = check_wrench_space(cs, o);
        for (int r = 0; r < 20; ++r) {
            const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3 + r, dir()).toRotationMatrix();
            const Eigen::Vector3d shift = 5 * dir();
            std::vector<Contact> turned;
            for (const Contact &c : cs) turned.push_back({R * c.point + shift, R * c.normal});
            WrenchOptions ot = o;
            ot.center = shift;
            const WrenchCheck t = check_wrench_space(turned, ot);
            EXPECT_EQ(t.force_closure, base.force_closure) << k << " " << r;
            EXPECT_NEAR(t.epsilon, base.epsilon, 1e-9) << k << " " << r;
        }
    }
    // Contact 0 of the cube at (1, 0, 0): the others' centroid (0, 1, 1) / 3
    // lies off its normal line, so u is (0, 1, 1) / sqrt 2, whatever their order.
    std::vector<Contact> cube;
    for (const Eigen::Vector3d &p : sets[1]) cube.push_back({p, -p});
    Eigen::Vector3d u, v;
    contact_tangent_basis(cube, 0, cube[0].normal, Eigen::Vector3d::Zero(), 1e-6, u, v);
    EXPECT_TRUE(u.isApprox(Eigen::Vector3d(0, 1, 1).normalized(), 1e-15)) << u.transpose();
    EXPECT_TRUE(v.isApprox(cube[0].normal.cross(u), 1e-15));
    std::swap(cube[2], cube[3]);
    Eigen::Vector3d u2, v2;
    contact_tangent_basis(cube, 0, cube[0].normal, Eigen::Vector3d::Zero(), 1e-6, u2, v2);
    EXPECT_TRUE(u2.isApprox(u, 1e-15));
    // The tetrahedron's: the others' centroid is -p_0 / 3, on the line; all
    // three are equally far off it, and the first in order, contact 1, decides.
    std::vector<Contact> tet;
    for (const Eigen::Vector3d &p : sets[0]) tet.push_back({p, -p});
    contact_tangent_basis(tet, 0, tet[0].normal, Eigen::Vector3d::Zero(), 1e-6, u, v);
    const Eigen::Vector3d d = tet[1].point - tet[0].point, n0 = tet[0].normal;
    EXPECT_TRUE(u.isApprox((d - d.dot(n0) * n0).normalized(), 1e-12)) << u.transpose();
}

}  // namespace
}  // namespace fcg::verify
