// Hand-made grasps whose force-closure answer is known, shared by the tests.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "verify/options.h"
#include "verify/wrenches.h"

namespace fcg::verify::testing {

// Regular tetrahedron with vertices (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1),
// centroid at the origin. One contact at the centre of each face, normal
// pointing inward (towards the centroid). L = sqrt(3), the vertex distance.
inline std::vector<Contact> tetrahedron_face_centres() {
    const Eigen::Vector3d v[4] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    std::vector<Contact> out;
    for (int skip = 0; skip < 4; ++skip) {
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        for (int i = 0; i < 4; ++i)
            if (i != skip) centre += v[i] / 3.0;
        // The face opposite vertex `skip` has its centre at -v[skip]/3, and
        // the inward normal points back at the centroid.
        out.push_back({centre, -centre.normalized()});
    }
    return out;
}
inline const double kTetrahedronL = std::sqrt(3.0);

// Cube [-1,1]^3, contacts at the centres of the four side faces x = +-1,
// y = +-1 (all at mid-height z = 0, so the four normals are coplanar).
inline std::vector<Contact> cube_side_face_centres() {
    return {{{1, 0, 0}, {-1, 0, 0}},
            {{-1, 0, 0}, {1, 0, 0}},
            {{0, 1, 0}, {0, -1, 0}},
            {{0, -1, 0}, {0, 1, 0}}};
}
inline const double kCubeL = std::sqrt(3.0);

// The tetrahedron grasp with each contact moved off its face centre (in the
// face plane) and the centre of mass moved off the centroid: no symmetry
// left. Its lines of action no longer meet, so it needs more friction: not
// force closure at mu = 0.2 (epsilon about -0.027), force closure from about
// mu = 0.32 on (epsilon about 0.039 at mu = 0.5).
inline std::vector<Contact> skewed_tetrahedron() {
    const double offsets[4][2] = {{0.15, -0.1}, {-0.2, 0.05}, {0.05, 0.2}, {-0.1, -0.15}};
    std::vector<Contact> out = tetrahedron_face_centres();
    for (int i = 0; i < 4; ++i) {
        Eigen::Vector3d u, v;
        tangent_basis(out[i].normal, u, v);
        out[i].point += offsets[i][0] * u + offsets[i][1] * v;
    }
    return out;
}
inline const Eigen::Vector3d kSkewedCentre(0.05, -0.02, 0.03);
// Largest distance from kSkewedCentre to a vertex, (-1,-1,1) here.
inline const double kSkewedL = (Eigen::Vector3d(-1, -1, 1) - kSkewedCentre).norm();

// Options with the centre at the origin and a given mu and torque scale.
inline WrenchOptions options(double mu, double L) {
    WrenchOptions o;
    o.mu = mu;
    o.torque_scale = L;
    return o;
}

}  // namespace fcg::verify::testing
