// The face of a polyhedron nearest to a point, and the nearest point on it:
// for snapping user-given contacts onto an object.
#pragma once

#include <cstdint>

#include "polyhedron/polyhedron.h"

namespace fcg::polyhedron {

struct FacePoint {
    uint32_t face = 0;
    Eigen::Vector3d point{0, 0, 0};  // on the face (inside one of its convex pieces)
    double distance = 0;             // from the query point
};

// Exact over the faces' convex pieces; ties go to the lowest face id.
FacePoint nearest_face_point(const Polyhedron &poly, const Eigen::Vector3d &query);
// The nearest point of one face (face < poly.faces.size()).
FacePoint nearest_point_on_face(const Polyhedron &poly, uint32_t face, const Eigen::Vector3d &query);

// Largest distance from `center` to a vertex of the polyhedron.
double largest_vertex_distance(const Polyhedron &poly, const Eigen::Vector3d &center);

}  // namespace fcg::polyhedron
