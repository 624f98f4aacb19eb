// The order in which a set's four faces go through the pipeline, decided by
// their normals' geometry alone, so that renumbering the faces of a mesh (or
// exporting it from another program) does not change the grasps. Several
// steps depend on the finger order (the LP's column order picks one of many
// equal optima; the moves raise one finger after another).
#pragma once

#include <array>

#include "orientation/sphere.h"

namespace fcg::orientation {

// A permutation of 0..3, greedy: next comes the normal whose cosines to the
// normals already taken (in their order), then to the others (ascending),
// are lexicographically smallest; on a tie, the face with the larger
// `size[i]` and then the smaller `offset[i]` (the caller's pose-free
// measures of the faces, e.g. area and distance from the centre of mass,
// compared to 1e-6 of `scale`). Cosines are compared to 1e-6, above the
// ~1e-7 errors of a mesh stored in floats, so neither rounding nor those
// errors decide; only faces that none of this tells apart go by index.
// So the order is the same for the set rotated, and for it renumbered
// unless two faces are told apart only by their index (mirror images).
//
// With `positions` (per face, where it lies relative to the centre of mass
// over the object's size, e.g. its centroid), such ties go to the faces'
// positions instead: of the orders that all of the above scores alike (the
// same cosines between the faces in order, the same sizes and offsets), the
// one whose positions span the largest signed volume, det(p1 - p0, p2 - p0,
// p3 - p0), compared to 1e-6. That volume is the same for the set rotated
// and changes sign for its mirror image, so of two orders that are mirror
// images of each other the same one is taken however the faces are
// numbered; orders left tied are turned copies of each other, which the
// stages treat alike. Only orders with flat positions still go by index.
std::array<int, 4> canonical_order(const Quad &n, const std::array<double, 4> &size = {},
                                   const std::array<double, 4> &offset = {}, double scale = 1.0,
                                   const Quad *positions = nullptr);

}  // namespace fcg::orientation
