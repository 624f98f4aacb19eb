// origin_margin() on hulls whose answer is known by hand, its degenerate
// cases, and that qhull stays silent.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "verify/hull_margin.h"

namespace fcg::verify {
namespace {

// The 2^d corners of [lo, hi]^d, one per column.
Eigen::MatrixXd box(int d, double lo, double hi) {
    Eigen::MatrixXd p(d, 1 << d);
    for (int j = 0; j < (1 << d); ++j)
        for (int i = 0; i < d; ++i) p(i, j) = (j >> i & 1) ? hi : lo;
    return p;
}

// +-r e_i: the cross-polytope, whose facets are at distance r / sqrt(d).
Eigen::MatrixXd cross_polytope(int d, double r) {
    Eigen::MatrixXd p(d, 2 * d);
    p << r * Eigen::MatrixXd::Identity(d, d), -r * Eigen::MatrixXd::Identity(d, d);
    return p;
}

TEST(VerifyHullMargin, BoxAroundOriginInEveryDimension) {
    for (int d = 2; d <= 6; ++d) {
        const HullMargin h = origin_margin(box(d, -0.5, 2.0), 1e-9);
        ASSERT_EQ(h.status, HullMargin::Status::ok) << h.detail;
        EXPECT_NEAR(h.margin, 0.5, 1e-12) << "d = " << d;
        // Exactly coplanar corners need no merging: the facets are simplices.
        EXPECT_FALSE(h.merged) << "d = " << d;
        EXPECT_GE(h.facets, 2 * d);
    }
}

// Corners jittered by 1e-15: too close to coplanar for qhull without merging
// (Q0 stops with a precision error), so the margin comes from the merged
// rerun, and agrees with the unjittered box.
TEST(VerifyHullMargin, NearlyCoplanarFallsBackToMerging) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int merged = 0;
    for (int t = 0; t < 20; ++t) {
        Eigen::MatrixXd p = box(6, -0.5, 2.0);
        for (Eigen::Index k = 0; k < p.size(); ++k) p.data()[k] += 1e-15 * u(rng);
        const HullMargin h = origin_margin(p, 1e-9);
        ASSERT_EQ(h.status, HullMargin::Status::ok) << h.detail;
        EXPECT_NEAR(h.margin, 0.5, 1e-12);
        if (h.merged) {
            ++merged;
            EXPECT_EQ(h.facets, 12);  // merged: one facet per box side
        }
    }
    EXPECT_GT(merged, 3);  // the fallback path is the one exercised here
}

TEST(VerifyHullMargin, CrossPolytopeIn6D) {
    const HullMargin h = origin_margin(cross_polytope(6, 2.0), 1e-9);
    ASSERT_EQ(h.status, HullMargin::Status::ok) << h.detail;
    EXPECT_NEAR(h.margin, 2.0 / std::sqrt(6.0), 1e-12);
    EXPECT_EQ(h.facets, 64);
}

TEST(VerifyHullMargin, OriginOutsideGivesMinusLargestViolation) {
    // Square [1,3]^2: the origin violates the planes x = 1 and y = 1 by 1.
    const HullMargin h = origin_margin(box(2, 1.0, 3.0), 1e-9);
    ASSERT_EQ(h.status, HullMargin::Status::ok);
    EXPECT_NEAR(h.margin, -1.0, 1e-12);  // the true distance is sqrt(2)
}

TEST(VerifyHullMargin, OriginOnBoundaryGivesZero) {
    const HullMargin h = origin_margin(box(6, 0.0, 1.0), 1e-9);
    ASSERT_EQ(h.status, HullMargin::Status::ok);
    EXPECT_NEAR(h.margin, 0.0, 1e-14);
}

TEST(VerifyHullMargin, TooFewPointsAreFlat) {
    const HullMargin h = origin_margin(Eigen::MatrixXd::Identity(6, 6), 1e-9);
    EXPECT_EQ(h.status, HullMargin::Status::flat);
    EXPECT_EQ(h.margin, 0.0);
    EXPECT_EQ(h.facets, 0);
}

TEST(VerifyHullMargin, PointsOnAHyperplaneAreFlat) {
    Eigen::MatrixXd p = box(6, -1.0, 1.0);
    p.row(3).setConstant(0.25);
    const HullMargin h = origin_margin(p, 1e-9);
    EXPECT_EQ(h.status, HullMargin::Status::flat);
}

TEST(VerifyHullMargin, NearlyFlatBelowToleranceIsFlatAboveIsMeasured) {
    Eigen::MatrixXd p = box(3, -1.0, 1.0);
    p.row(2) *= 1e-12;  // a slab 2e-12 thick
    EXPECT_EQ(origin_margin(p, 1e-9).status, HullMargin::Status::flat);
    p.row(2) *= 1e6;  // 2e-6 thick: thin but real
    const HullMargin h = origin_margin(p, 1e-9);
    ASSERT_EQ(h.status, HullMargin::Status::ok) << h.detail;
    EXPECT_NEAR(h.margin, 1e-6, 1e-15);
}

TEST(VerifyHullMargin, FlatInputReachingQhullIsReportedNotPrinted) {
    // A negative tolerance skips our own flatness check, so qhull itself
    // meets the flat input, fails, and must say so only in `detail`: nothing
    // may reach stdout/stderr.
    Eigen::MatrixXd p = box(6, -1.0, 1.0);
    p.row(5) = p.row(0) * 0.3 + p.row(1) * 0.7;
    ::testing::internal::CaptureStdout();
    ::testing::internal::CaptureStderr();
    const HullMargin h = origin_margin(p, -1.0);
    const std::string out = ::testing::internal::GetCapturedStdout();
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(h.status, HullMargin::Status::flat) << h.detail;
    EXPECT_EQ(h.detail.rfind("QH", 0), 0u) << "expected qhull's message, got: " << h.detail;
    EXPECT_EQ(out, "");
    EXPECT_EQ(err, "");
}

}  // namespace
}  // namespace fcg::verify
