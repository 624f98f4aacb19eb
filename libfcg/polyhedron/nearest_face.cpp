#include "polyhedron/nearest_face.h"

#include <algorithm>
#include <cmath>

namespace fcg::polyhedron {
namespace {

Eigen::Vector3d closest_on_segment(const Eigen::Vector3d &p, const Eigen::Vector3d &a, const Eigen::Vector3d &b) {
    const Eigen::Vector3d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return a + t * ab;
}

// Closest point of a convex planar polygon (counter-clockwise about `outward`).
Eigen::Vector3d closest_on_piece(const Polygon3 &piece, const Eigen::Vector3d &outward, const Eigen::Vector3d &p) {
    const Eigen::Vector3d proj = p - outward.dot(p - piece[0]) * outward;
    bool inside = true;
    for (std::size_t i = 0; i < piece.size() && inside; ++i) {
        const auto &a = piece[i], &b = piece[(i + 1) % piece.size()];
        inside = outward.dot((b - a).cross(proj - a)) >= 0;
    }
    if (inside) return proj;
    Eigen::Vector3d best = piece[0];
    double best_d = INFINITY;
    for (std::size_t i = 0; i < piece.size(); ++i) {
        const Eigen::Vector3d q = closest_on_segment(p, piece[i], piece[(i + 1) % piece.size()]);
        const double d = (q - p).squaredNorm();
        if (d < best_d) { best_d = d; best = q; }
    }
    return best;
}

}  // namespace

FacePoint nearest_point_on_face(const Polyhedron &poly, uint32_t f, const Eigen::Vector3d &query) {
    FacePoint best;
    best.face = f;
    best.distance = INFINITY;
    const Face &face = poly.faces[f];
    for (const Polygon3 &piece : face.pieces) {
        const Eigen::Vector3d q = closest_on_piece(piece, -face.normal, query);
        const double d = (q - query).norm();
        if (d < best.distance) best = {f, q, d};
    }
    return best;
}

FacePoint nearest_face_point(const Polyhedron &poly, const Eigen::Vector3d &query) {
    FacePoint best;
    best.distance = INFINITY;
    for (uint32_t f = 0; f < poly.faces.size(); ++f) {
        const FacePoint c = nearest_point_on_face(poly, f, query);
        if (c.distance < best.distance) best = c;
    }
    return best;
}

double largest_vertex_distance(const Polyhedron &poly, const Eigen::Vector3d &center) {
    double r = 0;
    for (const auto &v : poly.vertices) r = std::max(r, (v - center).norm());
    return r;
}

}  // namespace fcg::polyhedron
