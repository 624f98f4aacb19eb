// Input checks shared by the geometry layer. Each throws fcg::Error
// (FCG_E_NON_FINITE or FCG_E_INVALID_ARGUMENT) with a message that names the
// offending argument, so a caller three layers up can tell what went wrong.
#pragma once

#include <string>

#include <Eigen/Core>

#include "geometry/tolerance.h"
#include "geometry/types.h"

namespace fcg::geometry {

// Throws FCG_E_NON_FINITE if any coordinate is NaN or infinite.
void requireFinite(const Eigen::Vector3d &v, const std::string &what);

// A direction normalised to unit length. Directions are scale-free and
// expected to be O(1): |d| < 1e-12 is rejected as a zero direction.
Eigen::Vector3d unitDirection(const Eigen::Vector3d &d, const std::string &what);

// Throws unless the box is finite and wider than eps along every axis.
void validateBox(const Box &box, const Tolerance &tol);

}  // namespace fcg::geometry
