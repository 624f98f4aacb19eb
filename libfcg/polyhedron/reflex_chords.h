// Convex split of a plane polygon with holes by chords from its reflex
// corners: at every reflex corner the incoming edge is extended into the
// polygon until it meets the boundary, and the chords with the boundary cut
// the polygon into convex cells, one per chord and hole (every corner of a
// cell is a convex corner of the polygon, the straight or the remaining
// part of a reflex one, or where a chord ends: none turns right).
//
// Nothing in it depends on where a loop starts, on the order of the holes or
// on the 2-D frame: a turned or renumbered face gets the same cells, turned.
// Ear clipping and Hertel–Mehlhorn merging (polygon2d.cpp) do depend on
// them: a star prism's caps were split otherwise when renumbered or turned
// (Q moved by 0.007, a set gained or lost a grasp type), and it kept 2 of
// its 10 rotations.
//
// Only for polygons whose chords do not cross (an L, T, U, a star, a frame,
// one hole): where they cross, the cells of their arrangement would dice
// the face (a 100 x 60 plate with four 32-gon holes: 787 cells, the largest
// 39 of its 5800), so there is no split, and the caller uses ear clipping.
#pragma once

#include <optional>
#include <vector>

#include "polyhedron/polygon2d.h"

namespace fcg::polyhedron {

// `outer` counter-clockwise, `holes` clockwise, each without repeated or
// collinear corners within `tolerance` (a length; simplify_loop). Cells come
// back counter-clockwise, largest first, each starting at its lowest corner
// (by x, then y). nullopt when two chords cross, or when rounding on
// near-degenerate input leaves the arrangement inconsistent (a ray that
// meets no edge, a cell that is not convex or winds twice, areas that do
// not add up); the caller then splits another way.
std::optional<std::vector<Loop2>> reflex_chord_split(const Loop2 &outer, const std::vector<Loop2> &holes,
                                                     double tolerance);

}  // namespace fcg::polyhedron
