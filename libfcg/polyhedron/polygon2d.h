// Plane polygons of a face, in 2-D coordinates of the face's plane:
// cleaning of boundary loops and decomposition into convex pieces.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace fcg::polyhedron {

using Loop2 = std::vector<Eigen::Vector2d>;

// Twice the signed area (positive for counter-clockwise loops).
double twice_signed_area(const Loop2 &loop);

// Remove consecutive duplicates and vertices lying on the line of their
// neighbours within `tolerance` (a length), so long as every vertex removed
// stays within `tolerance` of the simplified loop. A loop whose signed area
// would change sign or vanish (one narrower than `tolerance`) comes back
// whole. Returns the kept indices.
std::vector<std::size_t> simplify_loop(const Loop2 &loop, double tolerance);

// Whether `loop` is simple and apart from `others`: none of its edges meets
// (or touches) another of its edges, except consecutive ones at their shared
// corner, or an edge of the others. Edges of the others are not compared
// among themselves. A loop of fewer than three corners is not clear.
bool loop_is_clear(const Loop2 &loop, const std::vector<Loop2> &others);

// True when the counter-clockwise loop has no reflex vertex (beyond `tolerance`).
bool is_convex(const Loop2 &loop, double tolerance);

// Split a polygon (counter-clockwise outer loop, clockwise holes) into convex
// pieces: ear-clipping triangulation with holes bridged in, then
// Hertel–Mehlhorn merging (at most four times the fewest pieces). Pieces come
// back as counter-clockwise loops of points. `fallback_triangles` (a valid
// triangulation of the same region over `fallback_points`, e.g. the mesh's own
// triangles) is used when ear clipping fails numerically. Pieces are never
// merged into a loop that passes a point twice (where the region touches
// itself), nor across an edge two triangles run the same way.
std::vector<Loop2> convex_decomposition(const Loop2 &outer, const std::vector<Loop2> &holes,
                                        double tolerance, const std::vector<Eigen::Vector2d> &fallback_points,
                                        const std::vector<std::array<uint32_t, 3>> &fallback_triangles);

}  // namespace fcg::polyhedron
