// Faces from triangles: maximal edge-connected sets of coplanar triangles.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/inline_vector.h"
#include "mesh/triangle_mesh.h"

namespace fcg::polyhedron {

struct TriangleRegion {
    // Indices into the surface's triangles, ascending: inline for up to
    // four (a scan's faces are single triangles).
    InlineVector<uint32_t, 4> triangles;
    Eigen::Vector3d outward_normal;   // area-weighted, unit
    Eigen::Vector3d point;            // area-weighted centroid, on the plane
    double area = 0;
};

// Region growing from the largest unassigned triangle. A neighbour joins when
// its normal is within `angle_tol` radians of the seed's and its corners lie
// within `distance_tol` of the seed's plane; judging against the seed (not the
// growing region) stops a finely tessellated curve from merging by drift.
// `vertex_rounding` is how far the coordinates may be off by rounding (a
// float's half unit in the last place of the largest coordinate): the
// normal of a thin triangle tilts by up to sqrt(3) vertex_rounding times
// the sum of 1 / its heights, and that much for it and for the seed, at most
// 0.01 rad in all, is added to `angle_tol` (the corners must still lie
// within distance_tol of the plane). The surface must be
// closed and manifold (every edge in two triangles).
//
// With `fit_planes` (for a scan, whose small triangles tilt by far more
// than its flat sides curve), a triangle is judged against the plane fitted
// to the region instead: its area-weighted normal through its area-weighted
// centroid. The region is grown twice from the seed: first against the
// plane as it grows (refitted at every triangle taken), then, from the
// seed again, against that first region's final plane held fixed, so that
// every corner of the face lies within `distance_tol` of one plane (a plane
// followed as it grows could turn along a curved strip); that plane is the
// region's outward_normal and point. A seed not on the plane fitted about
// it keeps its own. `angle_tol` then bounds a triangle's normal against
// that plane's; below pi / 2, so that the two sides of a plate thinner
// than `distance_tol` stay apart. The rounding allowance does not apply.
//
// The first growths together take at most kFitWorkPerTriangle triangles per
// triangle of the surface (growths lost to a seed off its fitted plane are
// grown again from later seeds); past that, the seeds left keep their own
// planes (counted in FitStats::seed_planes).
inline constexpr uint64_t kFitWorkPerTriangle = 8;
struct FitStats {
    uint64_t first_growth_taken = 0;  // triangles the first growths took, over all seeds
    std::size_t seed_planes = 0;      // faces held to their seed's plane because the budget ran out
};
std::vector<TriangleRegion> merge_coplanar(const mesh::TriangleMesh &surface, double angle_tol,
                                           double distance_tol, double vertex_rounding = 0,
                                           bool fit_planes = false, FitStats *fit_stats = nullptr);

}  // namespace fcg::polyhedron
