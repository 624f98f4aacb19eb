#include "orientation/tetra.h"

#include <algorithm>
#include <cmath>

namespace fcg::orientation {
namespace {

// The three vertices of the facet opposite vertex j, in a fixed order.
void facet(const Quad &p, int j, Vec3 &a, Vec3 &b, Vec3 &c) {
    const int i0 = (j + 1) % 4, i1 = (j + 2) % 4, i2 = (j + 3) % 4;
    a = p[i0];
    b = p[i1];
    c = p[i2];
}

// A tetrahedron whose smallest height is below this (relative to its edge
// scale, which is <= 2 for unit vectors) counts as flat.
constexpr double kFlatHeight = 1e-13;

}  // namespace

std::array<double, 4> sorted_facet_distances(const Quad &p) {
    std::array<double, 4> dist{};
    bool flat = false;
    for (int j = 0; j < 4; ++j) {
        Vec3 a, b, c;
        facet(p, j, a, b, c);
        Vec3 nrm = (b - a).cross(c - a);
        const double len = nrm.norm();
        if (len == 0.0) {  // coincident vertices: facet has no plane
            flat = true;
            dist[j] = 0.0;
            continue;
        }
        nrm /= len;
        const double height = nrm.dot(p[j] - a);
        if (std::abs(height) < kFlatHeight) flat = true;
        if (height > 0) nrm = -nrm;  // make it outward
        dist[j] = nrm.dot(a);        // > 0: origin on the inner side
    }
    if (flat) {
        for (double &d : dist) d = -std::abs(d);
    }
    std::sort(dist.begin(), dist.end());
    return dist;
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
