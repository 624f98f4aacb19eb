// The dense simplex solver against hand-solved LPs and against brute-force
// vertex enumeration on small random LPs.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "orientation/simplex.h"
#include "random_sets.h"

namespace fcg::orientation {
namespace {

using Status = LpSolution::Status;

TEST(Simplex, HandSolved) {
    // max x + 2y  s.t. x + y + s1 = 4, x - y + s2 = 1: optimum x = 0, y = 4.
    Eigen::MatrixXd A(2, 4);
    A << 1, 1, 1, 0, 1, -1, 0, 1;
    Eigen::VectorXd b(2), c(4);
    b << 4, 1;
    c << 1, 2, 0, 0;
    const LpSolution s = solve_lp(A, b, c);
    ASSERT_EQ(s.status, Status::kOptimal);
    EXPECT_NEAR(s.objective, 8.0, 1e-12);  // x = 0, y = 4
    EXPECT_NEAR(s.x(1), 4.0, 1e-12);
}

TEST(Simplex, InfeasibleAndUnbounded) {
    Eigen::MatrixXd A(1, 2);
    A << 1, 1;
    Eigen::VectorXd b(1), c(2);
    b << -1;  // x + y = -1 with x, y >= 0
    c << 1, 0;
    EXPECT_EQ(solve_lp(A, b, c).status, Status::kInfeasible);
    A << 1, -1;  // x - y = 1: x grows with y
    b << 1;
    EXPECT_EQ(solve_lp(A, b, c).status, Status::kUnbounded);
}

TEST(Simplex, DegenerateZeroRowsAndRedundancy) {
    // x1 - x2 = 0 twice (redundant), x1 + x2 + x3 = 1, max x1.
    Eigen::MatrixXd A(3, 3);
    A << 1, -1, 0, 1, -1, 0, 1, 1, 1;
    Eigen::VectorXd b(3), c(3);
    b << 0, 0, 1;
    c << 1, 0, 0;
    const LpSolution s = solve_lp(A, b, c);
    ASSERT_EQ(s.status, Status::kOptimal);
    EXPECT_NEAR(s.objective, 0.5, 1e-12);
}

// Optimum of a bounded LP = best basic feasible solution.
double brute_force(const Eigen::MatrixXd &A, const Eigen::VectorXd &b, const Eigen::VectorXd &c) {
    const int m = A.rows(), n = A.cols();
    double best = -INFINITY;
    for (int mask = 0; mask < (1 << n); ++mask) {
        if (__builtin_popcount(mask) != m) continue;
        Eigen::MatrixXd B(m, m);
        std::vector<int> cols;
        for (int j = 0; j < n; ++j) {
            if (mask >> j & 1) cols.push_back(j);
        }
        for (int k = 0; k < m; ++k) B.col(k) = A.col(cols[k]);
        Eigen::FullPivLU<Eigen::MatrixXd> lu(B);
        if (!lu.isInvertible()) continue;
        const Eigen::VectorXd xb = lu.solve(b);
        if (xb.minCoeff() < -1e-12) continue;
        double v = 0;
        for (int k = 0; k < m; ++k) v += c(cols[k]) * xb(k);
        best = std::max(best, v);
    }
    return best;
}

TEST(Simplex, MatchesVertexEnumeration) {
    testing::Rng rng(4);
    int feasible = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const int m = 3, n = 9;
        Eigen::MatrixXd A(m, n);
        for (int i = 0; i < m; ++i)
            for (int j = 0; j < n; ++j) A(i, j) = rng.uniform(-1, 1);
        A.row(0).setOnes();  // sum x = 1 keeps the LP bounded
        Eigen::VectorXd b(m), c(n);
        b << 1, rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3);
        for (int j = 0; j < n; ++j) c(j) = rng.uniform(-1, 1);
        const double ref = brute_force(A, b, c);
        const LpSolution s = solve_lp(A, b, c);
        if (!std::isfinite(ref)) {
            EXPECT_EQ(s.status, Status::kInfeasible);
            continue;
        }
        ++feasible;
        ASSERT_EQ(s.status, Status::kOptimal);
        EXPECT_NEAR(s.objective, ref, 1e-9);
        EXPECT_LT((A * s.x - b).norm(), 1e-9);
        EXPECT_GE(s.x.minCoeff(), 0.0);
    }
    EXPECT_GT(feasible, 100);
}

}  // namespace
}  // namespace fcg::orientation
