// The largest circular cone inside C*_i = T_i ∩ C_i (paper Fig. 4c): axis u
// and half-angle beta maximising beta subject to
//   angle(u, n) + beta <= alpha          (inside the friction cone C_i)
//   asin(m_j . u) >= beta, j = 0, 1, 2   (inside T_i = {x : m_j . x >= 0})
// i.e. the spherical Chebyshev centre of a region bounded by one small
// circle and three great circles.
#pragma once

#include "orientation/sphere.h"

namespace fcg::orientation {

struct CircularCone {
    Vec3 axis = Vec3::UnitZ();  // unit
    double half_angle = 0.0;    // radians; negative when the region is empty
};

// The half-angle of the largest cone with axis u inside the region: the
// smallest of the four constraint slacks above. Exact for any u.
double inscribed_half_angle(const Vec3 &n, double alpha, const std::array<Vec3, 3> &m, const Vec3 &u);

// The largest inscribed cone, found by exact enumeration of tangency
// configurations. Each slack is geodesically concave on the hemisphere that
// matters, so the optimum is a point where the active slacks are equal and
// 0 is in the convex hull of their gradients, with 1, 2 or 3 active slacks
// (Caratheodory in the 2-D tangent plane):
//   1: u = n (only the friction cone touches), or u = m_j;
//   2: cap + plane j: on the arc from n towards m_j, t = (alpha - phi_j)/2;
//      planes j, k: the lune centre normalise(m_j + m_k);
//   3: three planes: the in-centre of T_i's spherical triangle;
//      cap + planes j, k: on the bisector circle of j, k, where the slack
//      equation squares to a homogeneous quadratic solved in closed form.
// Every candidate is scored with inscribed_half_angle (so spurious roots
// from squaring only score low and the answer is always a valid inscribed
// cone), and the best is returned: accurate to rounding (~1e-15 rad) except
// at exact double roots, where a 2-slack candidate gives the same optimum.
// n, m_j: unit vectors; 0 <= alpha < pi/2.
CircularCone largest_inscribed_cone(const Vec3 &n, double alpha, const std::array<Vec3, 3> &m);

}  // namespace fcg::orientation
