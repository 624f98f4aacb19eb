// The exact orientation test (ALGORITHM.md section 1): the friction cones
// C_i (axis n_i, half-angle alpha) positively span R^3 iff no closed
// half-space through the origin holds them all, iff the smallest spherical
// cap holding n_1..n_4 has angular radius r* > pi/2 - alpha.
#pragma once

#include "orientation/sphere.h"

namespace fcg::orientation {

// A spherical cap: the unit vectors within `radius` (radians) of `centre`.
struct Cap {
    Vec3 centre = Vec3::UnitZ();
    double radius = 0.0;
};

// The smallest cap holding the four unit vectors:
//   r* = min over unit c of max_i angle(c, n_i),   0 <= r* < pi.
// Convention: this is computed exactly in every case, also when no
// hemisphere holds the normals; then r* > pi/2 (r* > pi/2 iff the origin is
// strictly inside conv(n_1..n_4); r* = pi/2 when they fit in a closed but no
// open hemisphere). The minimiser is a stationary point of a max of angle
// functions, so it is equidistant from 1, 2 or 3 of the n_i: a normal, the
// midpoint of a pair, or the circumcentre of a triple, each with either sign.
// All those candidates are evaluated and the best is returned; there is no
// containment tolerance because every candidate's radius is its own max angle.
// Input must be unit vectors (not checked here; see exact_spanning_test).
Cap smallest_enclosing_cap(const Quad &n);

struct SpanningTest {
    double alpha = 0.0;   // atan(mu)
    Cap cap;              // smallest cap holding n_1..n_4; cap.radius is r*
    double r_star = 0.0;  // = cap.radius
    double margin = 0.0;  // r* - (pi/2 - alpha); the cones span R^3 iff > 0
    bool spans = false;   // margin > 0 (strict: a tangent half-space does not span)
};

// Validates the input (fcg::Error on non-unit / non-finite normals, bad mu).
SpanningTest exact_spanning_test(const Quad &normals, double mu);

// Same on already validated unit normals and alpha = atan(mu).
SpanningTest spanning_test_unchecked(const Quad &n, double alpha);

}  // namespace fcg::orientation
