// The grasp-wrench-space test every grasp must pass before libfcg returns it
// (ALGORITHM.md section 5): force closure and the Ferrari-Canny epsilon.
#pragma once

#include <string>
#include <vector>

#include "verify/options.h"

namespace fcg::verify {

struct WrenchCheck {
    // True iff the origin is inside the convex hull of the contact wrenches by
    // more than options.tolerance (epsilon > tolerance).
    bool force_closure = false;

    // Ferrari-Canny epsilon, L1 (sum-magnitude) variant for contact forces of
    // unit total magnitude: the distance from the origin to the boundary of
    // the hull of the unit edge wrenches, in the dimensionless units set by
    // torque_scale. Signed: > 0 inside; < 0 outside, then minus the largest
    // violation of a facet plane (same sign as the true signed distance,
    // magnitude a lower bound on it); exactly 0 when the wrenches do not span
    // R^6, where there is no full-dimensional hull to measure. Also 0 up to
    // round-off, and not rare, when the origin lies on the hull's boundary:
    // the wrenches of any two contacts span a hyperplane through the origin
    // (no torque about the line joining them), so when two contacts are
    // antipodal within friction but the others cannot resist that torque in
    // one sense, the origin sits on that facet.
    double epsilon = 0.0;

    // Facets of the 6-D hull, 0 when there is none. Diagnostic only: when
    // epsilon came from the nearest-facet search (origin_depth.h) it counts
    // that search's partial, triangulated hull instead of qhull's.
    int facet_count = 0;
    int wrench_count = 0;  // contacts x cone edges (x 1 when mu == 0)

    // Empty when force_closure; otherwise why not, e.g. "wrenches do not span
    // R^6 (...)" or "origin outside the wrench hull (epsilon = ...)".
    std::string reason;
};

// Deterministic for given input; any number of contacts >= 1. Throws
// fcg::Error(FCG_E_INVALID_ARGUMENT) for bad input (see validate()).
// Thread-safe.
WrenchCheck check_wrench_space(const std::vector<Contact> &contacts, const WrenchOptions &options);

}  // namespace fcg::verify
