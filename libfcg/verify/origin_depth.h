// The depth of the origin inside conv(points) in R^6, found by growing a
// hull from inside towards the nearest facet only (the expanding-polytope
// idea of GJK/EPA). The full 6-D hull of 32 wrenches has about 1,000 facets;
// the nearest one is usually pinned down long before. Only a certified
// answer is returned; anything else (origin outside or near the boundary,
// flat or degenerate input, any inconsistency) returns nothing and the caller
// builds the full hull with qhull, so this is a fast path, never a second
// opinion.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace fcg::verify {

struct OriginDepth {
    double depth = 0.0;  // distance from the origin to the nearest facet plane
    int facets = 0;      // facets of the partial hull when it stopped
    int vertices = 0;    // points it used
};

// points: 6 x n, coordinates of order 1 (the wrenches are dimensionless).
// Returns a value only when depth > min_depth and the partial hull Q passed
// these checks, which make `depth` the distance from the origin to the
// boundary of conv(points) to within ~1e-10 of the largest coordinate:
//  * every facet of Q is a simplex on 6 of the points whose plane has every
//    vertex of Q on its inner side, and every facet's six neighbours are
//    alive and share its ridges, so Q's facets cover the boundary of a convex
//    polytope Q = conv(its vertices) inside conv(points); the origin is
//    depth from Q's boundary, so at least that far from conv(points)'s;
//  * the nearest facet's plane has every one of `points` on its inner side,
//    so it supports conv(points) too: the origin is at most depth from it.
// Deterministic; thread-safe (work buffers are per thread).
std::optional<OriginDepth> certified_origin_depth(const Eigen::MatrixXd &points, double min_depth);

}  // namespace fcg::verify
