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
    int refits = 0;      // new facets whose plane the cheap pencil formula could not give
};

// points: 6 x n, coordinates of order 1 (the wrenches are dimensionless).
// Returns a value only when depth > min_depth >= 0, with a margin for its
// own accuracy, and then `depth` is the distance from the origin to the
// boundary of conv(points) to within ~1e-10 of the largest coordinate
// (at least 1). Why it is right:
//  * the partial hull Q is built by beneath-beyond from seven points around
//    an interior point c: each step replaces the facets a new point sees by
//    the cone from it over their horizon, and every new facet is checked to
//    have c strictly on its inner side. So Q's facets always wind once
//    around c: every ray from c meets one, and they cover Q's boundary;
//  * at the end every facet's plane has every vertex of Q on its inner side
//    (Q is convex, so it is the intersection of those half-spaces), every
//    ridge is shared by exactly two facets, and none is nearer than the
//    nearest: the origin is depth from Q's boundary, so at least that far
//    from the boundary of conv(points), which holds Q;
//  * the nearest facet's plane has every one of `points` on its inner side,
//    so it supports conv(points) too: the origin is at most depth from it.
// Deterministic; thread-safe (work buffers are per thread).
std::optional<OriginDepth> certified_origin_depth(const Eigen::MatrixXd &points, double min_depth);

}  // namespace fcg::verify
