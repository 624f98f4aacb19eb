// A small dense two-phase simplex solver for the representative-direction
// LP (representative.h): ~70 variables, 8 rows. Written here instead of
// adding an LP package: the problem is tiny, and Bland's rule makes it
// terminate on the heavily degenerate rows (sum of forces = 0) that such
// an LP always has.
#pragma once

#include <Eigen/Core>

namespace fcg::orientation {

struct LpSolution {
    enum class Status { kOptimal, kInfeasible, kUnbounded, kIterationLimit };
    Status status = Status::kInfeasible;
    Eigen::VectorXd x;       // primal solution (size n) when kOptimal
    double objective = 0.0;  // c^T x
};

// maximise c^T x  subject to  A x = b,  x >= 0.
// Tolerances are absolute and suited to data of order 1 (the callers' rows
// are unit-vector components and 0/1 weights).
LpSolution solve_lp(const Eigen::MatrixXd &A, const Eigen::VectorXd &b, const Eigen::VectorXd &c);

}  // namespace fcg::orientation
