#include "orientation/tetra.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace fcg::orientation {
namespace {

// The three vertices of the facet opposite vertex j, in a fixed order.
[[gnu::always_inline]] inline void facet(const Quad &p, int j, Vec3 &a, Vec3 &b, Vec3 &c) {
    const int i0 = (j + 1) % 4, i1 = (j + 2) % 4, i2 = (j + 3) % 4;
    a = p[i0];
    b = p[i1];
    c = p[i2];
}

// A tetrahedron whose smallest height is below this (relative to its edge
// scale, which is <= 2 for unit vectors) counts as flat.
constexpr double kFlatHeight = 1e-13;

// A facet whose cross product is shorter than this (twice its area; the
// vertices are unit vectors) has vertices that coincide or are collinear up
// to rounding: its plane would be noise, a direction that a rotated copy of
// the set gets differently (two faces with one normal, as a non-convex
// solid's parallel sides have, give two equal tips). It has no plane, as
// when the vertices coincide exactly. Moves change tips by >= 1e-5 rad, so
// no real facet of the search is this thin.
constexpr double kNoPlane = 1e-12;

// Plane of the facet opposite vertex j: unit normal, not yet oriented, and
// the facet's first vertex. False when the facet has no plane (kNoPlane).
[[gnu::always_inline]] inline bool facet_plane(const Quad &p, int j, Vec3 &nrm, Vec3 &a) {
    Vec3 b, c;
    facet(p, j, a, b, c);
    nrm = (b - a).cross(c - a);
    const double len = nrm.norm();
    if (!(len >= kNoPlane)) return false;
    nrm /= len;
    return true;
}

// The origin's signed distance to a facet plane, positive on the side away
// from the opposite vertex `apex`; sets `flat` when the apex lies in the
// plane. (-n).a is -(n.a) exactly (rounding is symmetric), but for the
// sign of an exact zero, which no comparison sees; so the sign is applied last.
[[gnu::always_inline]] inline double facet_distance(const Vec3 &nrm, const Vec3 &a, double nrm_dot_a, const Vec3 &apex,
                                                    bool &flat) {
    const double height = nrm.dot(apex - a);
    if (std::abs(height) < kFlatHeight) flat = true;
    return height > 0 ? -nrm_dot_a : nrm_dot_a;  // outward normal
}

// Flat sets have no inner side (see tetra.h); then sort increasingly with a
// sorting network (four values, five compare-exchanges).
std::array<double, 4> finish(std::array<double, 4> d, bool flat) {
    if (flat)
        for (double &x : d) x = -std::abs(x);
    auto cx = [&d](int i, int j) {
        if (d[j] < d[i]) std::swap(d[i], d[j]);
    };
    cx(0, 1);
    cx(2, 3);
    cx(0, 2);
    cx(1, 3);
    cx(1, 2);
    return d;
}

}  // namespace

std::array<double, 4> sorted_facet_distances(const Quad &p) {
    std::array<double, 4> dist{};
    bool flat = false;
    for (int j = 0; j < 4; ++j) {
        Vec3 nrm, a;
        if (!facet_plane(p, j, nrm, a)) {  // coincident vertices: facet has no plane
            flat = true;
            dist[j] = 0.0;
            continue;
        }
        dist[j] = facet_distance(nrm, a, nrm.dot(a), p[j], flat);
    }
    return finish(dist, flat);
}

MovedVertexDistances::MovedVertexDistances(const Quad &base, int i) : i_(i) {
    none_ = !facet_plane(base, i, nrm_, a_);
    nrm_dot_a_ = none_ ? 0.0 : nrm_.dot(a_);
}

std::array<double, 4> MovedVertexDistances::operator()(const Quad &q) const {
    std::array<double, 4> d;
    none_below(q, -std::numeric_limits<double>::infinity(), d);
    return d;
}

bool MovedVertexDistances::none_below(const Quad &q, double limit, std::array<double, 4> &out) const {
    std::array<double, 4> dist{};
    bool flat = false;
    // The fixed facet first: it costs one dot product.
    if (none_) {
        flat = true;
    } else {
        dist[i_] = facet_distance(nrm_, a_, nrm_dot_a_, q[i_], flat);
        if (dist[i_] < limit) return false;
    }
    for (int j = 0; j < 4; ++j) {
        if (j == i_) continue;
        Vec3 nrm, a;
        if (!facet_plane(q, j, nrm, a)) {
            flat = true;
            dist[j] = 0.0;
            continue;
        }
        dist[j] = facet_distance(nrm, a, nrm.dot(a), q[j], flat);
        if (dist[j] < limit) return false;
    }
    out = finish(dist, flat);
    return true;
}

double origin_inradius(const Quad &p) {
    return sorted_facet_distances(p)[0];
}

std::array<Vec3, 4> outward_facet_normals(const Quad &p) {
    std::array<Vec3, 4> m;
    for (int j = 0; j < 4; ++j) {
        Vec3 a, b, c;
        facet(p, j, a, b, c);
        Vec3 nrm = (b - a).cross(c - a).normalized();
        if (nrm.dot(p[j] - a) > 0) nrm = -nrm;
        m[j] = nrm;
    }
    return m;
}

}  // namespace fcg::orientation
