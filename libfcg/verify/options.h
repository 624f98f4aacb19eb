// Inputs of the wrench-space test: contacts and the options that turn them
// into dimensionless wrenches.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace fcg::verify {

// A point contact with Coulomb friction. `normal` is unit length (within
// kNormalUnitSlack) and points INTO the object, i.e. along the force a finger
// pushes with.
struct Contact {
    Eigen::Vector3d point;
    Eigen::Vector3d normal;
};

// Allowed edge counts of the inscribed polyhedral friction cone. Below 3 the
// "cone" is not a cone; above 64 the hull in R^6 grows large for no useful
// gain in accuracy (the inscribed cone already holds cos(pi/64) > 0.9987 of
// the circular cone's tangential reach).
constexpr int kMinConeEdges = 3;
constexpr int kMaxConeEdges = 64;

// How far |normal| may be from 1. Loose enough for normals that went through
// float storage (float epsilon is 6e-8), tight enough to catch a normal that
// was never normalised.
constexpr double kNormalUnitSlack = 1e-6;

struct WrenchOptions {
    // Coulomb friction coefficient, finite and >= 0. mu = 0 means frictionless:
    // each contact then contributes only its normal force (one wrench).
    double mu = 0.25;

    // Edges of the friction cone inscribed in the circular one (edges lie on
    // the circular cone's boundary, so the test is conservative). 8 keeps
    // cos(pi/8) = 92% of the tangential reach in every direction, and 4
    // contacts give 32 wrenches: a 6-D hull of about 1,000 facets, which
    // qhull builds in 1.2-2 ms (4 edges: ~200 facets, 0.2-0.4 ms; 12 edges:
    // ~2,600 facets, 4-6 ms). The nearest-facet search (origin_depth.h)
    // that answers first when the grasp is well inside closure takes about a
    // sixth of that at 8 edges (0.3 ms) and a ninth at 12; a third on highly
    // symmetric grasps, whose nearest facet needs nearly the whole hull.
    int cone_edges = 8;

    // Torques are taken about this point (the object's centre of mass).
    Eigen::Vector3d center = Eigen::Vector3d::Zero();

    // Torque scale, > 0: torques are divided by it so that wrenches are
    // dimensionless. Pass the largest distance from `center` to a vertex of
    // the object; then every torque coordinate is at most about 1 in size.
    double torque_scale = 1.0;

    // Force closure requires epsilon > tolerance. After scaling by
    // torque_scale every wrench coordinate is a pure number of order 1 (force
    // part unit length, torque part <= |p - c| / L, about 1), so an absolute
    // tolerance on the hull's facet offsets means the same thing for a
    // 1 mm part and a 10 m part: it is size-aware. 1e-9 sits about four orders
    // above the round-off of qhull's hyperplanes for O(1) coordinates (~1e-13)
    // and far below the epsilon of any grasp worth having (typically 1e-3 ..
    // 1e-1), so only grasps on the boundary of closure, up to round-off,
    // are rejected by it. Finite and >= 0.
    double tolerance = 1e-9;
};

// Throws fcg::Error(FCG_E_INVALID_ARGUMENT) naming the first bad field or
// contact: empty contact list, non-finite point/normal/centre, non-unit
// normal, mu < 0 or not finite, cone_edges outside [kMinConeEdges,
// kMaxConeEdges], torque_scale <= 0 or not finite, tolerance < 0 or not finite.
void validate(const std::vector<Contact> &contacts, const WrenchOptions &options);

}  // namespace fcg::verify
