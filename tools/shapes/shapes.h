// Known solids as triangle meshes, and writers for the common mesh formats:
// the built-in example of fcg-tool and the test corpus. Plain C++, no libfcg.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace fcg::shapes {

using Point = std::array<double, 3>;

struct Mesh {
    std::vector<Point> vertices;
    std::vector<std::array<uint32_t, 3>> triangles;  // wound counter-clockwise seen from outside
};

// The convex hull of a small point set (brute force, for at most ~100 points);
// coplanar hull facets are fanned into triangles.
Mesh convex_hull(const std::vector<Point> &points);

Mesh tetrahedron(double edge);      // regular
Mesh cube(double edge);
Mesh octahedron(double edge);       // regular
Mesh dodecahedron(double edge);     // regular, 12 pentagons
Mesh icosahedron(double edge);      // regular
Mesh rhombicuboctahedron(double edge);  // 26 faces: 8 triangles, 18 squares; 44 triangles
Mesh box(Point size, Point center);
// Latitude-longitude sphere of radius 1: `stacks` bands (>= 2) of `slices`
// (>= 3) planar trapezoids, triangle fans at the poles: stacks * slices faces.
Mesh uv_sphere(int stacks, int slices);
// Geodesic sphere of radius 1: an icosahedron's triangles split in four
// `levels` times (20 * 4^levels triangles), each vertex then moved along the
// sphere by up to `jitter` of the edge length (deterministic in `seed`), so
// that the normals scatter as a scan's do. Closed; with jitter, slightly
// concave at a few edges.
Mesh geodesic_sphere(int levels, double jitter, uint32_t seed);
// The box [-1, 1]^3 as a scanner gives it: each side a cells x cells grid of
// triangle pairs (12 cells^2 triangles), each vertex inside a side moved off
// the side's plane by up to `jitter` of the half-width (deterministic in
// `seed`), so that no two triangles merge into one face and the normals lie
// in six tight bundles. The edges and corners stay exact.
Mesh scanned_box(int cells, double jitter, uint32_t seed);
// A cylinder of radius 1 about z from z = -1 to 1 as a scanner gives it: the
// side `slices` x `stacks` quads, each cap `rings` rings of `slices` quads
// (a fan at the centre), each split in two: 2 slices (stacks + 2 rings - 1)
// triangles. Vertices off the rims are moved off the surface (the side's
// radially, the caps' along z) by up to `jitter` (of the base's radius, 1)
// (deterministic in `seed`); the rims stay exact. top_radius (> 0): the top
// cap's, for a truncated cone.
Mesh scanned_cylinder(int slices, int stacks, int rings, double jitter, uint32_t seed, double top_radius = 1.0);

// A right prism over a simple counter-clockwise polygon (x, y) from z0 to z1.
Mesh prism(const std::vector<std::array<double, 2>> &polygon, double z0, double z1);
std::vector<std::array<double, 2>> l_shape();  // L: 2x2 square minus a 1x1 corner
std::vector<std::array<double, 2>> t_shape();  // T: 3x1 bar on a 1x2 stem, 3 wide, 3 tall
std::vector<std::array<double, 2>> u_shape();  // U: 3x3 square minus a 1x2 slot from the top
// Regular n-gon (n >= 3) of circumradius 1, first vertex at (1, 0), counter-clockwise.
std::vector<std::array<double, 2>> regular_polygon(int n);
// Star with `points` tips at radius r_out and notches at r_in (< r_out).
std::vector<std::array<double, 2>> star(int points, double r_out, double r_in);
// A square frame: [0,3]^2 minus [1,2]^2, from z=0 to z=1 (caps with a hole; genus 1).
Mesh frame();

// Apply x -> s * x + t.
Mesh transformed(Mesh m, double scale, Point translate);

// x rounded to the nearest float, as a file stores it. Through a volatile:
// gcc 12 at -O2 drops a double -> float -> double round trip under its
// default -fexcess-precision=fast in C++ (x[k] = float(x[k]) over a 3-vector
// rounded only the last element).
inline double round_to_float(double x) {
    volatile float f = static_cast<float>(x);
    return f;
}

// Writers; false on I/O failure.
bool write_stl_ascii(const Mesh &m, const std::string &path);
bool write_stl_binary(const Mesh &m, const std::string &path);
bool write_obj(const Mesh &m, const std::string &path);
bool write_ply_ascii(const Mesh &m, const std::string &path);
bool write_off(const Mesh &m, const std::string &path);

}  // namespace fcg::shapes
