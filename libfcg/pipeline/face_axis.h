// A direction in a shrunk face's plane that turns with the face
// (face_axis.cpp): it turns the orientation stage's frame when neither the
// set's normals nor its positions can. The planner computes it the first
// time the search asks for a face's (lazy_per_face.h).
#pragma once

#include <Eigen/Core>

#include "pipeline/internal.h"

namespace fcg::pipeline::detail {

// The direction of the integral of |x|^2 x over the face's pieces about
// their centroid (a trapezoid's points to its wider side); where that is
// below 1e-4 of its scale (a centrally symmetric face), the major axis of
// area, towards the side of positive third moment; where that is below 1e-4
// too (a rectangle) the sign is the eigen-solver's; zero when the two
// in-plane moments are within 1e-4 of each other (a square, a regular
// polygon).
Eigen::Vector3d face_axis(const ShrunkFace &face);

}  // namespace fcg::pipeline::detail
