#include "orientation/simplex.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace fcg::orientation {
namespace {

constexpr double kPivotTol = 1e-9;    // smallest usable pivot element
constexpr double kCostTol = 1e-11;    // reduced cost counted as positive
constexpr double kFeasTol = 1e-9;     // phase-1 residual accepted as feasible
constexpr double kTieRel = 1e-12;     // reduced costs and ratios this close are ties

// Tableau: rows 0..m-1 are constraints [A | I_art | b], row m the objective
// row holding reduced costs (maximisation: a positive entry can enter).
struct Tableau {
    // Row-major: every pivot is a sweep of row operations.
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> t;
    std::vector<int> basis;
    int m, ncols;  // ncols excludes the rhs column

    void pivot(int r, int col) {
        t.row(r) /= t(r, col);
        for (int i = 0; i <= m; ++i) {
            if (i != r && t(i, col) != 0.0) t.row(i) -= t(i, col) * t.row(r);
        }
        basis[r] = col;
    }

    // Dantzig's rule (largest reduced cost) for speed; after a run of
    // degenerate pivots switch to Bland's rule (lowest-index improving
    // column, lowest basis index among ratio ties), which cannot cycle: the
    // balance rows (sum of forces = 0) make these LPs heavily degenerate.
    LpSolution::Status run(int allowed_cols, int max_iter) {
        int degenerate_run = 0;
        bool bland = false;
        for (int it = 0; it < max_iter; ++it) {
            int enter = -1;
            if (bland) {
                for (int j = 0; j < allowed_cols && enter < 0; ++j)
                    if (t(m, j) > kCostTol) enter = j;
            } else {
                // Dantzig, with costs within kTieRel of the largest taken as
                // equal (the lowest index wins): on symmetric sets they are
                // equal up to rounding, which must not choose the pivot.
                double top = kCostTol;
                for (int j = 0; j < allowed_cols; ++j) top = std::max(top, t(m, j));
                if (top > kCostTol) {
                    const double floor = std::max(kCostTol, top - kTieRel * std::max(1.0, top));
                    for (int j = 0; j < allowed_cols && enter < 0; ++j)
                        if (t(m, j) >= floor) enter = j;
                }
            }
            if (enter < 0) return LpSolution::Status::kOptimal;
            // Ratio test in two passes, so that ties do not chain: the
            // smallest ratio, then the lowest basis index within kTieRel of it.
            double best = INFINITY;
            for (int i = 0; i < m; ++i) {
                const double a = t(i, enter);
                if (a > kPivotTol) best = std::min(best, t(i, ncols) / a);
            }
            int leave = -1;
            if (best < INFINITY) {
                const double tie = kTieRel * std::max(1.0, std::abs(best));
                for (int i = 0; i < m; ++i) {
                    const double a = t(i, enter);
                    if (a <= kPivotTol || t(i, ncols) / a > best + tie) continue;
                    if (leave < 0 || basis[i] < basis[leave]) leave = i;
                }
            }
            if (leave < 0) return LpSolution::Status::kUnbounded;
            degenerate_run = best <= 1e-15 ? degenerate_run + 1 : 0;
            if (degenerate_run > 2 * m) bland = true;
            pivot(leave, enter);
        }
        return LpSolution::Status::kIterationLimit;
    }
};

}  // namespace

LpSolution solve_lp(const Eigen::MatrixXd &A, const Eigen::VectorXd &b, const Eigen::VectorXd &c) {
    const int m = static_cast<int>(A.rows());
    const int n = static_cast<int>(A.cols());
    Tableau tb;
    tb.m = m;
    tb.ncols = n + m;
    tb.t = Eigen::MatrixXd::Zero(m + 1, n + m + 1);
    tb.basis.resize(m);
    for (int i = 0; i < m; ++i) {
        const double s = b(i) < 0 ? -1.0 : 1.0;  // make the rhs non-negative
        tb.t.row(i).head(n) = s * A.row(i);
        tb.t(i, n + i) = 1.0;  // artificial variable
        tb.t(i, n + m) = s * b(i);
        tb.basis[i] = n + i;
    }
    const int max_iter = 50 * (n + m) + 1000;

    // Phase 1: maximise -sum(artificials). Reduced costs of the starting
    // basis: the sum of the constraint rows.
    for (int i = 0; i < m; ++i) tb.t.row(m) += tb.t.row(i);
    tb.t.row(m).segment(n, m).setZero();
    LpSolution out;
    out.status = tb.run(n + m, max_iter);
    if (out.status != LpSolution::Status::kOptimal) return out;
    if (tb.t(m, n + m) > kFeasTol) {  // remaining sum of artificials
        out.status = LpSolution::Status::kInfeasible;
        return out;
    }
    // Drive artificials out of the basis; a row without any usable
    // structural entry is redundant and keeps its (zero) artificial.
    for (int i = 0; i < m; ++i) {
        if (tb.basis[i] < n) continue;
        for (int j = 0; j < n; ++j) {
            if (std::abs(tb.t(i, j)) > kPivotTol) {
                tb.pivot(i, j);
                break;
            }
        }
    }

    // Phase 2: reduced costs c_j - c_B B^-1 A_j, artificials barred.
    tb.t.row(m).setZero();
    tb.t.row(m).head(n) = c.transpose();
    for (int i = 0; i < m; ++i) {
        const int bj = tb.basis[i];
        const double cb = bj < n ? c(bj) : 0.0;
        if (cb != 0.0) tb.t.row(m) -= cb * tb.t.row(i);
    }
    out.status = tb.run(n, max_iter);
    if (out.status != LpSolution::Status::kOptimal) return out;
    out.x = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < m; ++i) {
        if (tb.basis[i] < n) out.x(tb.basis[i]) = std::max(0.0, tb.t(i, n + m));
    }
    out.objective = c.dot(out.x);
    return out;
}

}  // namespace fcg::orientation
