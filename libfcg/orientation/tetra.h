// Geometry of the tetrahedron spanned by the tips of four vectors, as seen
// from the origin. Used for "0 in int conv(.)" (n* and n_f), for the planes
// of the independent cones T_i, and for the quality factor V_e.
#pragma once

#include <algorithm>

#include "orientation/sphere.h"

namespace fcg::orientation {

// Signed radius of the largest origin-centred ball inside conv(p_1..p_4):
// min over the four facets of the distance from the origin to the facet's
// plane, positive on the inner side. > 0 iff 0 is strictly inside. For a
// flat (coplanar) set there is no inner side: the result is minus the
// largest facet-plane distance (0 when the common plane holds the origin).
double origin_inradius(const Quad &p);

// The four signed facet-plane distances of the origin (as above, flat sets
// give minus the distances), sorted increasingly. origin_inradius is the
// first; the rest let a search compare configurations leximin-wise.
std::array<double, 4> sorted_facet_distances(const Quad &p);

// sorted_facet_distances for quads that differ from one base quad only in
// vertex i, as a local search evaluates them: the facet opposite vertex i
// keeps its plane, so that plane is computed once. Gives exactly what
// sorted_facet_distances gives (same operations), with a quarter less work.
class MovedVertexDistances {
public:
    MovedVertexDistances(const Quad &base, int i);
    // q must equal the base quad except at vertex i.
    std::array<double, 4> operator()(const Quad &q) const;
    // The same into `out`, unless some facet's raw distance is below
    // `limit`: then false at once, and the smallest of the sorted distances
    // is below `limit` too (a flat set's distances only get smaller).
    bool none_below(const Quad &q, double limit, std::array<double, 4> &out) const;

private:
    int i_;
    bool none_;  // the fixed facet has no plane (its vertices coincide up to rounding)
    Vec3 nrm_, a_;
    double nrm_dot_a_;
};

// Unit outward normals of the facets: m[j] is normal to the facet opposite
// p_j and points away from p_j. Requires a non-flat tetrahedron.
std::array<Vec3, 4> outward_facet_normals(const Quad &p);

// The pipeline's V_e: radius of the largest origin-centred sphere inside
// conv(p), or 0 when the origin is not strictly inside.
inline double quality_ve(const Quad &p) { return std::max(0.0, origin_inradius(p)); }

// q3 with the correct maximum: V_e of four unit vectors is at most 1/3
// (regular tetrahedron), not the paper's 0.5 (ALGORITHM.md section 3).
inline double quality_q3(const Quad &p) { return quality_ve(p) * 3.0; }

}  // namespace fcg::orientation
