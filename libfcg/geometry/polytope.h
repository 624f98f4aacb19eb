// Bounded convex polytopes in 3-D, held in both representations:
//  * H: closed half-spaces normal . x <= offset with unit normals, and
//  * V/B-rep: vertices plus faces as counter-clockwise index loops (seen from
//    outside, i.e. about the face's outward normal).
// The B-rep is built by clipping a starting box by one plane after another
// (3-D Sutherland-Hodgman, closing each cut with a new face), so the H-rep of
// a full-dimensional result is exactly its face planes: the caller's planes
// (normalised), bit for bit, minus the redundant ones.
//
// Tolerance (see tolerance.h), eps = tol.eps():
//  * A vertex within eps of a cutting plane counts as ON it; it is kept and
//    not moved (so results may stick out of a half-space by up to eps, and a
//    volume may be off by about eps times the cut area; where the plane
//    meets the surface at a small angle t, the cut's outline may be off by
//    up to eps / sin t along the surface).
//  * A cut that leaves no vertex more than eps inside its plane makes the
//    result lower-dimensional (dimension 2, 1 or 0: the face, edge or vertex
//    lying on the plane) or empty (no vertex on it). Two solids that share
//    only a face therefore intersect in that face, dimension 2, volume 0.
//    Thin but thicker-than-eps slivers stay 3-D; callers that want "has
//    volume" should test volume() against their own threshold as well.
//  * Vertices closer than eps are merged. A sliver whose cross-section
//    merging collapses (two faces folded onto each other) becomes the flat
//    set it has turned into.
// Lower-dimensional polytopes are kept exactly as such (a convex polygon, a
// segment, a point) and can be clipped further, intersected, projected.
//
// Values are immutable after construction; all functions are re-entrant and
// share no state between threads (the clipper's working buffers are
// per-thread), so polytopes may be shared across threads.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "geometry/index_loop.h"
#include "geometry/tolerance.h"
#include "geometry/types.h"

namespace fcg::geometry {

// A face of a B-rep: vertex indices counter-clockwise about plane.normal.
struct Face {
    IndexLoop loop;
    Plane plane;
};

class ConvexPolytope;

namespace detail {
struct Brep;
ConvexPolytope makePolytope(Brep &&brep, const Tolerance &tol);
}  // namespace detail

class ConvexPolytope {
public:
    // The empty set.
    explicit ConvexPolytope(const Tolerance &tol);

    // The box itself (throws if it is not finite and wider than eps).
    static ConvexPolytope fromBox(const Box &box, const Tolerance &tol);

    // box ∩ {x : p.normal . x <= p.offset for every p}, clipping in the given
    // order (results are deterministic; a different order may differ in the
    // last bits). Planes are normalised; a zero or non-finite plane throws.
    static ConvexPolytope fromHalfspaces(const std::vector<Plane> &planes, const Box &box, const Tolerance &tol);

    // This polytope clipped by more half-spaces.
    ConvexPolytope clipped(const Plane &plane) const;
    ConvexPolytope clipped(const std::vector<Plane> &planes) const;

    bool empty() const { return dim_ < 0; }
    // -1 empty, 0 point, 1 segment, 2 convex polygon, 3 solid.
    int dimension() const { return dim_; }
    const Tolerance &tolerance() const { return tol_; }

    // Dimension 3: all vertices; 2: the polygon's vertices counter-clockwise
    // about faces()[0].plane.normal; 1: the two end points; 0: the point.
    const std::vector<Eigen::Vector3d> &vertices() const { return verts_; }
    // Dimension 3: the facets (>= 4); 2: one face, the polygon itself (its
    // normal's sign is arbitrary but deterministic); otherwise none.
    const std::vector<Face> &faces() const { return faces_; }

    // An H-representation. Dimension 3: one plane per facet. Lower dimensions
    // pin the affine hull with opposite plane pairs (a polygon: its plane both
    // ways plus one plane per edge; a segment: two end planes and two
    // opposite pairs; a point: six axis planes). Empty: two contradictory
    // planes (x <= -1 and -x <= -1), so clipping by it gives the empty set.
    const std::vector<Plane> &halfspaces() const { return planes_; }

    // Exact (up to rounding) volume: the sum of the pyramids (fans of
    // tetrahedra) from an interior point, the vertex mean, over all faces;
    // 0 unless dimension() == 3. Always >= 0.
    double volume() const { return volume_; }
    // Area of a polygon (dimension 2); for a solid, its surface area; else 0.
    double area() const { return area_; }
    // Centroid of the set's own dimension: solid (volume centroid), polygon
    // (area centroid), segment (mid-point), point. Throws if empty.
    Eigen::Vector3d centroid() const;

    // Whether x satisfies every half-space within eps.
    bool contains(const Eigen::Vector3d &x) const;

    // {t : p + t d in the polytope}, every half-space relaxed by eps (so the
    // end points may lie up to eps outside, and lower-dimensional polytopes
    // can be hit). nullopt when the line misses. d need not be unit.
    std::optional<Interval> intersectLine(const Eigen::Vector3d &p, const Eigen::Vector3d &d) const;

    // The point of polytope ∩ segment [from, to] closest to `to`: `to`
    // itself (bit-identical) when it is inside, otherwise the point where the
    // segment leaves the polytope towards `to`. nullopt when the segment
    // misses the polytope. For D_T and the segment c_t - c_m (c_t in D_T),
    // this is "the point of D_T on c_t - c_m closest to c_m".
    std::optional<Eigen::Vector3d> closestOnSegment(const Eigen::Vector3d &from, const Eigen::Vector3d &to) const;

private:
    friend ConvexPolytope detail::makePolytope(detail::Brep &&brep, const Tolerance &tol);

    Tolerance tol_;
    int dim_ = -1;
    std::vector<Eigen::Vector3d> verts_;
    std::vector<Face> faces_;
    std::vector<Plane> planes_;  // halfspaces(), computed once
    double volume_ = 0.0;
    double area_ = 0.0;
    Eigen::Vector3d centroid_ = Eigen::Vector3d::Zero();
};

// a ∩ b (a clipped by b's H-rep), with the looser of the two tolerances.
ConvexPolytope intersect(const ConvexPolytope &a, const ConvexPolytope &b);
// The intersection of all (at least one; throws on an empty list).
ConvexPolytope intersect(const std::vector<ConvexPolytope> &polytopes);

}  // namespace fcg::geometry
