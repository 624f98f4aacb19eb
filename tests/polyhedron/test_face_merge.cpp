// Merging coplanar triangles into faces when the mesh came in floats (as
// every file does: assimp reads into floats). A float's rounding is relative
// to each coordinate, so a part far from its file's origin has the triangles
// of one face off their common plane by far more than 1e-6 of its own size.
#include <cmath>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "polyhedron/polyhedron.h"
#include "shapes.h"

using namespace fcg;

namespace {

polyhedron::Polyhedron float_mesh_at(const shapes::Mesh &m, double distance,
                                     const Eigen::Quaterniond &turn = Eigen::Quaterniond(0.8, -0.3, 0.4, 0.35),
                                     const Eigen::Vector3d &towards = Eigen::Vector3d(0.6, -0.48, 0.64)) {
    const Eigen::Matrix3d R = turn.normalized().toRotationMatrix();  // no face along an axis
    mesh::TriangleMesh t;
    for (const auto &v : m.vertices) {
        Eigen::Vector3d x = R * Eigen::Vector3d(v[0], v[1], v[2]) + distance * towards;
        for (int k = 0; k < 3; ++k) x[k] = shapes::round_to_float(x[k]);
        t.vertices.push_back(x);
    }
    for (const auto &f : m.triangles) t.triangles.push_back({f[0], f[1], f[2]});
    return polyhedron::build_polyhedron(t, {});
}

}  // namespace

TEST(FaceMerge, FloatPartsFarFromTheOriginKeepTheirFaces) {
    std::vector<std::array<double, 2>> hexagon;
    for (int i = 0; i < 6; ++i) hexagon.push_back({std::cos(i * M_PI / 3), std::sin(i * M_PI / 3)});
    const struct {
        std::string name;
        shapes::Mesh mesh;
        size_t faces;
    } cases[] = {{"box", shapes::box({1, 2, 3}, {0, 0, 0}), 6},
                 {"flat box", shapes::box({2, 1, 0.3}, {0, 0, 0}), 6},
                 {"hexagonal prism", shapes::prism(hexagon, 0, 1.5), 8},
                 {"L prism", shapes::prism(shapes::l_shape(), 0, 1), 8},
                 {"star prism", shapes::prism(shapes::star(5, 1, 0.5), 0, 0.4), 12},
                 {"needle", shapes::box({1, 1, 50}, {0, 0, 0}), 6}};
    // Up to 300 times the part's size from the origin (a part in assembly
    // coordinates), where float rounding reaches ~2e-5 of its size.
    for (const auto &c : cases)
        for (double distance : {0.0, 10.0, 100.0, 300.0}) {
            const polyhedron::Polyhedron p = float_mesh_at(c.mesh, distance);
            EXPECT_EQ(p.faces.size(), c.faces) << c.name << " in floats, " << distance << " from the origin";
        }
}

// 1,000 sizes out the rounding (~6e-5 of the size) tilts a thin triangle's
// normal by that over its height: a star cap's sliver triangles, a needle's
// long sides, beyond the 1e-3 rad merge angle, and the caps came apart (an
// audit found 21 faces for the star's 12, 10 for the needle's 6, and grasps
// with two fingers on one cap). The angle now allows for each triangle's
// own rounding tilt.
TEST(FaceMerge, ThinTrianglesFarFromTheOriginKeepTheirFaces) {
    const struct {
        std::string name;
        shapes::Mesh mesh;
        size_t faces;
    } cases[] = {{"star prism", shapes::prism(shapes::star(5, 1, 0.5), 0, 0.4), 12},
                 {"thin star prism", shapes::prism(shapes::star(7, 1, 0.15), 0, 0.3), 16},
                 {"needle", shapes::box({1, 1, 50}, {0, 0, 0}), 6},
                 {"plank", shapes::box({0.2, 3, 40}, {0, 0, 0}), 6}};
    const Eigen::Quaterniond turns[] = {{0.8, -0.3, 0.4, 0.35}, {0.3, 0.9, -0.2, 0.25}, {0.5, 0.5, 0.5, -0.1},
                                        {0.1, -0.7, 0.6, 0.3}, {0.95, 0.1, 0.2, -0.2}, {0.4, 0.3, -0.8, 0.3}};
    const Eigen::Vector3d towards[] = {{0.6, -0.48, 0.64}, {-0.36, 0.8, 0.48}, {0.8, 0.36, -0.48}};
    for (const auto &c : cases)
        for (const auto &q : turns)
            for (const auto &d : towards)
                for (double distance : {1000.0, 2000.0}) {
                    const polyhedron::Polyhedron p = float_mesh_at(c.mesh, distance, q, d);
                    EXPECT_EQ(p.faces.size(), c.faces)
                        << c.name << " in floats, " << distance << " from the origin, turned " << q.coeffs().transpose();
                }
}

// The allowance is capped (0.01 rad in all): a cylinder's facets, 0.025 rad
// apart, are never merged however far out (an uncapped allowance merged up to
// five of them 1,000 sizes out). Facets 1/40,000 of the largest coordinate
// wide may come apart there (the README's limit is about 1/1,000), so far
// out only "no fewer faces" is asked; near, the exact count.
TEST(FaceMerge, CylinderFacetsFarFromTheOriginAreNeverMerged) {
    const shapes::Mesh cylinder = shapes::prism(shapes::regular_polygon(256), 0, 2);
    const Eigen::Quaterniond turns[] = {{0.8, -0.3, 0.4, 0.35}, {0.3, 0.9, -0.2, 0.25}, {0.5, 0.5, 0.5, -0.1}};
    for (const auto &q : turns) {
        for (double distance : {0.0}) {
            EXPECT_EQ(float_mesh_at(cylinder, distance, q).faces.size(), 258u) << distance << " from the origin";
        }
        for (double distance : {5.0, 100.0, 1000.0, 2000.0}) {
            EXPECT_GE(float_mesh_at(cylinder, distance, q).faces.size(), 258u) << distance << " from the origin";
        }
    }
}

