// A closed polyhedron built from a triangle mesh: faces with their polygons
// and convex pieces, and its exact mass properties.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "common/float_rounding.h"
#include "mesh/surface_repair.h"
#include "mesh/triangle_mesh.h"

namespace fcg::polyhedron {

using Polygon3 = std::vector<Eigen::Vector3d>;

struct Face {
    Eigen::Vector3d normal;            // unit, pointing into the object
    double offset = 0;                 // plane: normal . x = offset
    double area = 0;
    std::vector<uint32_t> triangle_ids;  // input triangle ids, ascending
    std::vector<Polygon3> loops;       // [0] outer (CCW from outside), then holes (CW)
    std::vector<Polygon3> pieces;      // convex pieces, CCW from outside
};

struct BuildOptions {
    mesh::BodiesPolicy bodies = mesh::BodiesPolicy::kKeepLargest;
    double weld_tolerance = 1e-9;       // relative to the bounding-box diagonal
    double coplanar_angle_rad = 1e-3;
    double coplanar_distance = 1e-6;    // relative to the bounding-box diagonal
    // Judge triangles against the plane fitted to the face, not its first
    // triangle's (merge_coplanar); coplanar_angle_rad may then reach
    // kMaxFittedAngle.
    bool fit_planes = false;
};
// The largest coplanar_angle_rad: 0.1 rad, or with fit_planes 1 rad (a
// scan's small triangles tilt by tens of degrees; below pi / 2 the sides
// of a thin plate stay apart).
inline constexpr double kMaxCoplanarAngle = 0.1, kMaxFittedAngle = 1.0;

struct BuildReport {
    std::size_t input_vertices = 0;
    std::size_t input_triangles = 0;
    std::size_t vertices = 0;
    std::size_t triangles = 0;
    std::size_t convex_pieces = 0;
    mesh::RepairReport repair;
};

struct Polyhedron {
    std::vector<Eigen::Vector3d> vertices;  // of the kept body
    std::vector<mesh::Triangle> triangles;  // wound outward
    std::vector<Face> faces;
    double volume = 0;
    Eigen::Vector3d center_of_mass{0, 0, 0};
    Eigen::Vector3d bounds_min{0, 0, 0}, bounds_max{0, 0, 0};
    double length_scale = 0;  // bounding-box diagonal of the kept body (of the input when it is one piece)
    // Relative rounding of the input's coordinates, what the tie and
    // distance windows that must cover it grow with: 2^-24 when they look
    // rounded to floats (all floats, some using all 24 bits: every mesh
    // file, as assimp reads floats, and doubles that came from floats), else
    // 2^-53. Taking doubles as floats made windows 1e8 from the origin about
    // 6 units wide.
    double coordinate_rounding = kFloatRounding;
    BuildReport report;
    std::vector<std::string> warnings;
};

// Throws fcg::Error for every way the mesh can be unusable.
Polyhedron build_polyhedron(const mesh::TriangleMesh &input, const BuildOptions &options);

// The largest |coordinate| of the object's vertices (from its bounds): what
// the coordinates' rounding grows with (coordinate_rounding).
inline double largest_coordinate(const Polyhedron &p) {
    return std::max(p.bounds_min.cwiseAbs().maxCoeff(), p.bounds_max.cwiseAbs().maxCoeff());
}

}  // namespace fcg::polyhedron
