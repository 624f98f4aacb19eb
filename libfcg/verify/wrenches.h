// Contact wrenches from inscribed polyhedral friction cones.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "verify/options.h"

namespace fcg::verify {

using Wrench = Eigen::Matrix<double, 6, 1>;
using WrenchMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// The tangent basis (u, v) of a unit normal n from the coordinate axes: a is
// the axis with the smallest |n_i| (lowest index on ties),
// u = normalize(n x a), v = n x u.
void tangent_basis(const Eigen::Vector3d &n, Eigen::Vector3d &u, Eigen::Vector3d &v);

// The tangent basis the wrenches use for contact i (normal n), part of the
// contract because the polyhedral cone's orientation (and so epsilon, by a
// little) depends on it. u is the unit part orthogonal to n of, the first
// that is longer than kTowardsCentreMin * L:
//   1. c - p_i, towards the centre;
//   2. the centroid of the other contacts minus p_i (the centre on the
//      normal line, as for every contact of a concurrent grasp through c);
//   3. p_j - p_i for the other contact j farthest off the normal line, the
//      first in the contacts' order among those within kTieRelative of the
//      farthest (the centroid on the line too: a symmetric grasp);
// and v = n x u; else the axis rule. All of it turns with the grasp, so
// moving, turning or scaling a grasp together with its centre leaves epsilon
// unchanged (the axis rule alone made it move by up to 2% with the pose);
// only step 3 depends on the contacts' order, and only on ties.
constexpr double kTowardsCentreMin = 1e-6;
constexpr double kTieRelative = 1e-6;
void contact_tangent_basis(const std::vector<Contact> &contacts, size_t i, const Eigen::Vector3d &n,
                           const Eigen::Vector3d &center, double min_length, Eigen::Vector3d &u, Eigen::Vector3d &v);

// Unit edge directions of the friction cone of normal n, as columns:
// e_k = normalize(n + mu (cos t_k u + sin t_k v)), t_k = 2 pi k / m,
// k = 0..m-1, (u, v) the axis basis or the one given. With mu == 0 a single
// column, n itself: m copies of one force would only give qhull duplicate points.
Eigen::Matrix3Xd cone_edges(const Eigen::Vector3d &n, double mu, int m);
Eigen::Matrix3Xd cone_edges(const Eigen::Vector3d &n, double mu, int m, const Eigen::Vector3d &u,
                            const Eigen::Vector3d &v);

// All contact wrenches, one column per cone edge, contact by contact:
// w = (e, (p - c) x e / L). Validates its input first (see validate()).
WrenchMatrix contact_wrenches(const std::vector<Contact> &contacts, const WrenchOptions &options);

}  // namespace fcg::verify
