// Convex polygons in the plane (the projections of polytopes along a
// direction), with the overlap test and intersection the position stage
// needs. Lengths are compared against tol.eps() as everywhere in this layer.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "geometry/tolerance.h"

namespace fcg::geometry {

// The closed half-plane {y : normal . y <= offset}, unit normal.
struct HalfPlane {
    Eigen::Vector2d normal = Eigen::Vector2d::UnitX();
    double offset = 0.0;
    double distance(const Eigen::Vector2d &y) const { return normal.dot(y) - offset; }
};

// A convex polygon, possibly degenerate: 0 vertices (empty), 1 (point),
// 2 (segment) or >= 3 (counter-clockwise, no two consecutive vertices closer
// than eps, no vertex within eps of the line through its neighbours).
class ConvexPolygon2 {
public:
    ConvexPolygon2() = default;  // empty

    // Convex hull of a point set (Andrew's monotone chain with tolerance).
    // The first vertex is the lexicographically smallest (x, then y), so the
    // result does not depend on the order of the input. Throws on NaN/inf.
    static ConvexPolygon2 hull(const std::vector<Eigen::Vector2d> &points, const Tolerance &tol);

    const std::vector<Eigen::Vector2d> &vertices() const { return v_; }
    bool empty() const { return v_.empty(); }
    // -1 empty, 0 point, 1 segment, 2 polygon.
    int dimension() const { return v_.size() >= 3 ? 2 : static_cast<int>(v_.size()) - 1; }
    double area() const;
    // Area centroid (polygon), mid-point (segment), the point; throws if empty.
    Eigen::Vector2d centroid() const;
    bool contains(const Eigen::Vector2d &y, const Tolerance &tol) const;

    // An H-representation (same conventions as ConvexPolytope::halfspaces():
    // degenerate polygons are pinned by opposite pairs; empty gives two
    // contradictory half-planes).
    std::vector<HalfPlane> halfplanes() const;

private:
    std::vector<Eigen::Vector2d> v_;
};

// Indices into `points` of their convex hull, counter-clockwise from the
// lexicographically smallest point; 1 index for a point-like set, 2 for a
// segment-like one, none for no points. Internal building block of hull().
std::vector<int> hullIndices(const std::vector<Eigen::Vector2d> &points, double eps);

// Signed separation of two convex polygons: their Euclidean distance when
// they are disjoint (> 0), minus their penetration depth (the shortest
// translation that separates them) when they overlap (<= 0). +infinity if
// either is empty.
double separation(const ConvexPolygon2 &a, const ConvexPolygon2 &b);

// Classification of separation() against eps. For two full polygons,
// Overlapping means they share a region wider than eps in every direction.
// For degenerate ones it means a robust meeting that no move shorter than
// eps undoes (two segments crossing at a clear angle overlap, though their
// intersection is a point).
enum class Overlap {
    Disjoint,     // separation > eps
    Touching,     // |separation| <= eps: meet at most in a sliver eps wide
    Overlapping,  // separation < -eps
};
Overlap overlap(const ConvexPolygon2 &a, const ConvexPolygon2 &b, const Tolerance &tol);

// a ∩ b (a clipped by b's half-planes, vertices on an edge within eps kept).
// Touching polygons give their common edge or vertex (dimension < 2).
ConvexPolygon2 intersection(const ConvexPolygon2 &a, const ConvexPolygon2 &b, const Tolerance &tol);

}  // namespace fcg::geometry
