// The independent cones T_i and their largest inscribed circular cones
// (paper section 4.1, Fig. 4; ALGORITHM.md section 1).
//
// For each j, Pi_j is the plane through the origin parallel to the triangle
// of the three n* other than n*_j; its unit normal m_j is the outward normal
// of conv(n*) at that facet, so S_j- (the side away from n*_j) is
// {x : m_j . x >= 0}. T_i = ∩_{j != i} S_j-: a trihedral cone that holds
// n*_i in its interior when 0 is strictly inside conv(n*). Any four
// vectors, one from each T_i, positively span R^3: with a_j > 0 the facet
// areas, sum_j a_j m_j = 0, so the 4x4 matrix M_jl = m_j . x_l has
// non-negative off-diagonal entries, non-positive diagonal and a^T M = 0;
// Perron-Frobenius then gives M w = 0 with w > 0, i.e. sum w_l x_l = 0.
#pragma once

#include "orientation/inscribed_cone.h"

namespace fcg::orientation {

struct IndependentCones {
    // T_i = {x : planes[i][k] . x >= 0, k = 0..2}, the m_j with j != i in
    // increasing j.
    std::array<std::array<Vec3, 3>, 4> planes;
    // Largest circular cone in C*_i = T_i ∩ C_i: axis n_fi, half-angle beta_i.
    std::array<CircularCone, 4> cones;
};

// n: validated unit normals; alpha = atan(mu); n_star: representative
// directions with 0 strictly inside conv(n_star).
IndependentCones independent_cones(const Quad &n, double alpha, const Quad &n_star);

}  // namespace fcg::orientation
