#include "orientation/inscribed_cone.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace fcg::orientation {

namespace {

// min_j m_j . u, clamped to [-1, 1]: asin is increasing, so the smallest
// plane slack is asin of this (one asin instead of three).
double smallest_plane_cosine(const std::array<Vec3, 3> &m, const Vec3 &u) {
    double c = 1.0;
    for (const Vec3 &mj : m) c = std::min(c, std::clamp(mj.dot(u), -1.0, 1.0));
    return c;
}

}  // namespace

double inscribed_half_angle(const Vec3 &n, double alpha, const std::array<Vec3, 3> &m, const Vec3 &u) {
    return std::min(alpha - angle_between(u, n), std::asin(smallest_plane_cosine(m, u)));
}

namespace {

constexpr double kTie = 1e-7;  // rad

// Margin of the cosine tests that skip a candidate: far above their
// rounding (~1e-16), so a skipped candidate could not have been taken.
constexpr double kSkipMargin = 1e-12;

struct Best {
    const Vec3 &n;
    double alpha;
    const std::array<Vec3, 3> &m;
    CircularCone cone{Vec3::UnitZ(), -INFINITY};
    // A candidate is taken only when its half-angle exceeds `need`; a
    // plane cosine below need_sin, or a cosine to n below need_cos, shows
    // it cannot (so its asin and atan2, most of the cost, are skipped).
    double need = -INFINITY, need_sin = -INFINITY, need_cos = -INFINITY;

    void consider(const Vec3 &u) {
        const double len = u.norm();
        if (!(len > 1e-300)) return;
        const Vec3 v = u / len;
        const double c = smallest_plane_cosine(m, v);
        if (c < need_sin || v.dot(n) < need_cos) return;
        const double beta = std::min(alpha - angle_between(v, n), std::asin(c));
        // Ties (symmetric T_i ∩ C_i) go to the first candidate, not to rounding.
        if (beta > need) take(v, beta);
    }

    void take(const Vec3 &v, double beta) {
        cone = {v, beta};
        need = beta + kTie;
        // asin(c) > need needs c > sin(need) (sin increases on [-pi/2, pi/2]);
        // alpha - angle(v, n) > need needs angle < alpha - need, i.e.
        // v . n > cos(alpha - need) (cos decreases on [0, pi]).
        need_sin = need >= M_PI / 2 ? INFINITY : (need <= -M_PI / 2 ? -INFINITY : std::sin(need) - kSkipMargin);
        const double g = alpha - need;
        need_cos = g <= 0 ? INFINITY : (g >= M_PI ? -INFINITY : std::cos(g) - kSkipMargin);
    }
};

// Cap + planes j, k: u = cos(s) b + sin(s) e on the bisector great circle of
// the two planes (b = lune centre, e = common edge of the planes), where
// m_j.u = m_k.u = c cos(s), c = m_j.b. With A = n.b, B = n.e the tangency
// angle(u, n) = alpha - beta, sin(beta) = c cos(s) reads
//   (A - c sin a) X + B Y = cos a sqrt(1 - c^2 X^2),  X = cos s, Y = sin s,
// which squares to the homogeneous quadratic
//   [P^2 - cos^2 a (1 - c^2)] X^2 + 2 P B X Y + [B^2 - cos^2 a] Y^2 = 0.
void cap_and_two_planes(Best &best, const Vec3 &mj, const Vec3 &mk) {
    const Vec3 bsum = mj + mk;
    const Vec3 ecr = mj.cross(mk);
    if (bsum.norm() < 1e-14 || ecr.norm() < 1e-14) return;
    const Vec3 b = bsum.normalized();
    const Vec3 e = ecr.normalized();
    const double c = mj.dot(b);
    const double A = best.n.dot(b), B = best.n.dot(e);
    const double ca = std::cos(best.alpha), sa = std::sin(best.alpha);
    const double P = A - c * sa;
    const double q_xx = P * P - ca * ca * (1 - c * c);
    const double q_xy = P * B;  // half the XY coefficient
    const double q_yy = B * B - ca * ca;
    // Q(th) = (q_xx+q_yy)/2 + (q_xx-q_yy)/2 cos 2th + q_xy sin 2th.
    const double mean = 0.5 * (q_xx + q_yy);
    const double half_diff = 0.5 * (q_xx - q_yy);
    const double R = std::hypot(half_diff, q_xy);
    if (R < 1e-300) return;  // Q constant: no isolated tangency here
    const double psi = std::atan2(q_xy, half_diff);
    const double d = std::acos(std::clamp(-mean / R, -1.0, 1.0));
    for (double two_th : {psi + d, psi - d}) {
        const double th = 0.5 * two_th;
        for (double s : {th, th + M_PI}) best.consider(std::cos(s) * b + std::sin(s) * e);
    }
}

}  // namespace

CircularCone largest_inscribed_cone(const Vec3 &n, double alpha, const std::array<Vec3, 3> &m) {
    Best best{n, alpha, m};
    best.consider(n);
    for (int j = 0; j < 3; ++j) {
        best.consider(m[j]);
        // Cap + plane j: along the great circle from n towards m_j the plane
        // slack is phi_j + t and the cap slack alpha - t.
        const double phi = std::asin(std::clamp(m[j].dot(n), -1.0, 1.0));
        const Vec3 w = m[j] - m[j].dot(n) * n;
        if (w.norm() > 1e-14) best.consider(geodesic(n, w.normalized(), 0.5 * (alpha - phi)));
        for (int k = j + 1; k < 3; ++k) {
            best.consider(m[j] + m[k]);
            cap_and_two_planes(best, m[j], m[k]);
        }
    }
    // Three planes: m_j . u equal for all j.
    Eigen::Matrix3d M;
    for (int j = 0; j < 3; ++j) M.row(j) = m[j].transpose();
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(M);
    if (lu.isInvertible()) {
        const Vec3 u = lu.solve(Vec3::Ones());
        best.consider(u);
        best.consider(-u);
    }
    return best.cone;
}

}  // namespace fcg::orientation
