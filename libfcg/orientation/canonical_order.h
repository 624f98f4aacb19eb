// The order in which a set's four faces go through the pipeline, decided by
// their normals' geometry alone, so that renumbering the faces of a mesh (or
// exporting it from another program) does not change the grasps. Several
// steps depend on the finger order (the LP's column order picks one of many
// equal optima; the moves raise one finger after another).
#pragma once

#include <array>

#include "orientation/sphere.h"

namespace fcg::orientation {

// A permutation of 0..3: the order whose faces, in turn, are the
// lexicographically smallest by their cosines to the faces before them (in
// order), then to those after them (ascending), then the larger `size[i]`,
// then the smaller `offset[i]` (the caller's pose-free measures of the
// faces, e.g. area and distance from the centre of mass, compared to 1e-6
// of `scale`). Found greedily, face by face; when a step ties, among all 24
// orders. Cosines are compared to 1e-6, above the ~1e-7 errors of a mesh
// stored in floats, so neither rounding nor those errors decide; only
// orders that none of this tells apart go by index. So the order is the
// same for the set rotated, and for it renumbered unless the faces are told
// apart only by their index (mirror images).
//
// With `positions` (per face, where it lies relative to the centre of mass
// over the object's size, e.g. its centroid), such ties go to the faces'
// positions instead: of the orders tied above, the one whose positions span
// the largest signed volume, det(p1 - p0, p2 - p0, p3 - p0), compared to
// 1e-6. That volume is the same for the set rotated and changes sign for its
// mirror image, so of two orders that are mirror images of each other the
// same one is taken however the faces are numbered. An even permutation
// keeps the volume (a star prism's caps and two sides swapped in pairs), so
// orders still tied go to the largest, compared in turn to 1e-6, of the
// products n_i . p_j and then p_i . p_j in slot order; orders left tied
// are turned copies of each other, which the stages treat alike, or have
// flat positions, which go by index.
//
// `tie` widens the 1e-6 for every comparison above (a set whose normals and
// positions a float mesh rounds more: a part far from its file's origin).
std::array<int, 4> canonical_order(const Quad &n, const std::array<double, 4> &size = {},
                                   const std::array<double, 4> &offset = {}, double scale = 1.0,
                                   const Quad *positions = nullptr, double tie = 1e-6);

}  // namespace fcg::orientation
