// Validation of the orientation stage's inputs. Every public entry point of
// fcg::orientation calls this first, so bad input fails loudly (fcg::Error)
// instead of producing a silently wrong accept/reject.
#pragma once

#include "orientation/sphere.h"

namespace fcg::orientation {

// How far |n| may be from 1 and still count as a unit normal. Normals coming
// from the mesh layer are normalised in double precision (error ~1e-16); a
// larger deviation means the caller passed something that is not a normal.
inline constexpr double kUnitTolerance = 1e-9;

// Throws fcg::Error unless every normal is finite (FCG_E_NON_FINITE) and of
// unit length within kUnitTolerance (FCG_E_INVALID_ARGUMENT). Returns the
// normals renormalised to full precision.
Quad validated_normals(const Quad &normals);

// alpha = atan(mu). Throws fcg::Error for NaN or infinite mu
// (FCG_E_NON_FINITE) and for mu < 0 (FCG_E_INVALID_ARGUMENT). mu = +inf is
// refused because the paper requires alpha < pi/2.
double friction_half_angle(double mu);

}  // namespace fcg::orientation
