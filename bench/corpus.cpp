#include "corpus.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>

namespace fcg::bench {
namespace {

using fcg::shapes::Point;

// Deterministic points on the unit sphere: std::mt19937's output is fixed by
// the standard (the distributions are not), so the corpus is the same
// everywhere.
std::vector<Point> sphere_points(int n, uint32_t seed) {
    std::mt19937 rng(seed);
    const double pi = std::acos(-1.0);
    std::vector<Point> pts;
    pts.reserve(n);
    for (int i = 0; i < n; ++i) {
        const double u = rng() / 4294967296.0, v = rng() / 4294967296.0;
        const double z = 2 * u - 1, r = std::sqrt(std::max(0.0, 1 - z * z)), phi = 2 * pi * v;
        pts.push_back({r * std::cos(phi), r * std::sin(phi), z});
    }
    return pts;
}

}  // namespace

std::vector<Item> corpus(bool quick) {
    std::vector<Item> c;
    c.push_back({"tetrahedron", fcg::shapes::tetrahedron(1)});
    c.push_back({"cube", fcg::shapes::cube(1)});
    c.push_back({"octahedron", fcg::shapes::octahedron(1)});
    c.push_back({"prism-4", fcg::shapes::prism(fcg::shapes::regular_polygon(4), 0, 1)});  // 6 faces, not a cube
    c.push_back({"dodecahedron", fcg::shapes::dodecahedron(1)});
    c.push_back({"prism-10", fcg::shapes::prism(fcg::shapes::regular_polygon(10), 0, 1)});
    c.push_back({"icosahedron", fcg::shapes::icosahedron(1)});
    c.push_back({"rhombicuboctahedron", fcg::shapes::rhombicuboctahedron(1)});
    if (quick) return c;
    c.push_back({"prism-20", fcg::shapes::prism(fcg::shapes::regular_polygon(20), 0, 1)});
    c.push_back({"prism-40", fcg::shapes::prism(fcg::shapes::regular_polygon(40), 0, 1)});
    c.push_back({"prism-100", fcg::shapes::prism(fcg::shapes::regular_polygon(100), 0, 1)});
    c.push_back({"sphere-hull-20", fcg::shapes::convex_hull(sphere_points(20, 20240601))});
    c.push_back({"sphere-hull-50", fcg::shapes::convex_hull(sphere_points(50, 20240602))});
    c.push_back({"sphere-hull-100", fcg::shapes::convex_hull(sphere_points(100, 20240603))});
    // 500 and 1,000 faces: latitude-longitude spheres (planar trapezoids).
    c.push_back({"uv-sphere-500", fcg::shapes::uv_sphere(20, 25), 0.005});
    c.push_back({"uv-sphere-1000", fcg::shapes::uv_sphere(25, 40), 0.005});
    // Scan-sized: geodesic spheres of 5,120 and 20,480 triangles, their
    // vertices jittered so that no two faces are parallel and no rotation
    // maps the object onto itself, for the time to the first grasp on meshes
    // of the size users bring; the margin leaves their faces room.
    c.push_back({"geosphere-5120", fcg::shapes::geodesic_sphere(4, 0.3, 20240604), 0.001});
    c.push_back({"geosphere-20480", fcg::shapes::geodesic_sphere(5, 0.3, 20240605), 0.001});
    // Scans of flat-sided solids: a box and a cylinder whose sides come as
    // grids of small triangles, their vertices off the surface by up to 1%
    // so that none merge, and the normals lie in a few tight bundles (the
    // box's six, the caps' two) or along one circle (the cylinder's side).
    c.push_back({"scanned-box-1200", fcg::shapes::scanned_box(10, 0.01, 20240606), 0.001});
    c.push_back({"scanned-box-4800", fcg::shapes::scanned_box(20, 0.01, 20240607), 0.001});
    c.push_back({"scanned-box-19200", fcg::shapes::scanned_box(40, 0.01, 20240608), 0.001});
    c.push_back({"scanned-cylinder-1104", fcg::shapes::scanned_cylinder(24, 8, 8, 0.01, 20240609), 0.001});
    c.push_back({"scanned-cylinder-4512", fcg::shapes::scanned_cylinder(48, 16, 16, 0.01, 20240610), 0.001});
    c.push_back({"scanned-cylinder-18240", fcg::shapes::scanned_cylinder(96, 32, 32, 0.01, 20240611), 0.001});
    // A scan five times larger, as high-resolution scanners give: the setup
    // (shrinking the faces, the search order) grows with the face count.
    c.push_back({"scanned-box-97200", fcg::shapes::scanned_box(90, 0.01, 20240612), 0.001});
    return c;
}


}  // namespace fcg::bench
