// Bad input is rejected with FCG_E_INVALID_ARGUMENT and a message naming it.
#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "common/error.h"
#include "grasps.h"
#include "verify/wrench_check.h"

namespace fcg::verify {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// Applies `spoil` to a valid grasp and expects an invalid-argument error
// whose message contains `words`.
void expect_rejected(const std::function<void(std::vector<Contact> &, WrenchOptions &)> &spoil,
                     const std::string &words) {
    auto contacts = testing::tetrahedron_face_centres();
    auto o = testing::options(0.25, testing::kTetrahedronL);
    spoil(contacts, o);
    try {
        check_wrench_space(contacts, o);
        ADD_FAILURE() << "accepted; expected an error mentioning '" << words << "'";
    } catch (const fcg::Error &e) {
        EXPECT_EQ(e.code(), FCG_E_INVALID_ARGUMENT);
        EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
}

TEST(VerifyBadInput, NonFinitePointOrNormal) {
    expect_rejected([](auto &c, auto &) { c[2].point.y() = kNaN; }, "contact 2: point is not finite");
    expect_rejected([](auto &c, auto &) { c[1].normal.x() = kInf; }, "contact 1: normal is not finite");
}

TEST(VerifyBadInput, ZeroOrNonUnitNormal) {
    expect_rejected([](auto &c, auto &) { c[0].normal.setZero(); }, "contact 0: normal must be unit length");
    expect_rejected([](auto &c, auto &) { c[3].normal *= 2.0; }, "contact 3: normal must be unit length");
}

TEST(VerifyBadInput, Friction) {
    expect_rejected([](auto &, auto &o) { o.mu = -0.1; }, "mu must be finite and >= 0");
    expect_rejected([](auto &, auto &o) { o.mu = kNaN; }, "mu must be finite and >= 0");
    expect_rejected([](auto &, auto &o) { o.mu = kInf; }, "mu must be finite and >= 0");
}

TEST(VerifyBadInput, ConeEdgesOutOfRange) {
    expect_rejected([](auto &, auto &o) { o.cone_edges = 2; }, "cone_edges must be in [3, 64]");
    expect_rejected([](auto &, auto &o) { o.cone_edges = 65; }, "cone_edges must be in [3, 64]");
}

TEST(VerifyBadInput, ConeEdgesCheckedEvenWhenFrictionless) {
    // mu = 0 ignores the edge count, but a bad one is still a caller bug.
    expect_rejected([](auto &, auto &o) { o.mu = 0; o.cone_edges = 0; }, "cone_edges");
}

TEST(VerifyBadInput, TorqueScale) {
    expect_rejected([](auto &, auto &o) { o.torque_scale = 0.0; }, "torque_scale must be finite and > 0");
    expect_rejected([](auto &, auto &o) { o.torque_scale = -1.0; }, "torque_scale must be finite and > 0");
    expect_rejected([](auto &, auto &o) { o.torque_scale = kNaN; }, "torque_scale must be finite and > 0");
}

TEST(VerifyBadInput, CentreToleranceAndEmptyList) {
    expect_rejected([](auto &, auto &o) { o.center.z() = kNaN; }, "centre of mass is not finite");
    expect_rejected([](auto &, auto &o) { o.tolerance = -1e-9; }, "tolerance must be finite and >= 0");
    expect_rejected([](auto &c, auto &) { c.clear(); }, "no contacts");
}

TEST(VerifyBadInput, AcceptsNormalsWithinSlack) {
    auto contacts = testing::tetrahedron_face_centres();
    contacts[0].normal *= 1.0 + 0.5 * kNormalUnitSlack;
    EXPECT_NO_THROW(check_wrench_space(contacts, testing::options(0.25, testing::kTetrahedronL)));
}

}  // namespace
}  // namespace fcg::verify
