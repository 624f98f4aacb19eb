// Merging coplanar triangles into faces when the mesh came in floats (as
// every file does: assimp reads into floats). A float's rounding is relative
// to each coordinate, so a part far from its file's origin has the triangles
// of one face off their common plane by far more than 1e-6 of its own size.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "common/error.h"
#include "polyhedron/face_merge.h"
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


// ---- Faces of fitted planes (BuildOptions::fit_planes, FCG_LOAD_FIT_FACE_PLANES)

namespace {

polyhedron::Polyhedron build(const shapes::Mesh &m, double angle, double distance, bool fit) {
    mesh::TriangleMesh t;
    for (const auto &v : m.vertices) t.vertices.emplace_back(v[0], v[1], v[2]);
    for (const auto &f : m.triangles) t.triangles.push_back({f[0], f[1], f[2]});
    polyhedron::BuildOptions o;
    o.coplanar_angle_rad = angle;
    o.coplanar_distance = distance;
    o.fit_planes = fit;
    return polyhedron::build_polyhedron(t, o);
}

// The largest distance of a corner of any face's triangles from that face's
// plane, and the largest angle of a triangle's normal from its face's.
struct Spread {
    double distance = 0, angle = 0;
};
Spread spread(const shapes::Mesh &m, const polyhedron::Polyhedron &p) {
    Spread s;
    for (const polyhedron::Face &f : p.faces)
        for (uint32_t id : f.triangle_ids) {
            Eigen::Vector3d x[3];
            for (int k = 0; k < 3; ++k) {
                const auto &v = m.vertices[m.triangles[id][k]];
                x[k] = Eigen::Vector3d(v[0], v[1], v[2]);
                s.distance = std::max(s.distance, std::abs(f.normal.dot(x[k]) - f.offset));
            }
            const Eigen::Vector3d inward = -(x[1] - x[0]).cross(x[2] - x[0]).normalized();
            s.angle = std::max(s.angle, std::acos(std::clamp(inward.dot(f.normal), -1.0, 1.0)));
        }
    return s;
}

double diagonal(const polyhedron::Polyhedron &p) { return (p.bounds_max - p.bounds_min).norm(); }

}  // namespace

// A scanned box, each side's vertices 0.01 off its plane (its triangles
// tilted by up to ~8 degrees): judged against each face's first triangle
// nothing merges at the widest seed-plane settings; against the fitted
// plane the six sides come back, each within the distance of its plane.
TEST(FaceMerge, FittedPlanesMergeAScansSides) {
    const shapes::Mesh scan = shapes::scanned_box(20, 0.01, 11);
    const double distance = 0.025 / std::sqrt(12.0);  // 0.025 of the box, in its diagonal's terms
    const polyhedron::Polyhedron seeded = build(scan, 0.1, distance, false);
    EXPECT_GT(seeded.faces.size(), 1000u);
    const polyhedron::Polyhedron fitted = build(scan, 0.5, distance, true);
    ASSERT_EQ(fitted.faces.size(), 6u);
    for (const polyhedron::Face &f : fitted.faces) {
        EXPECT_GT(f.normal.cwiseAbs().maxCoeff(), 1 - 1e-4) << f.normal.transpose();  // an axis
        EXPECT_NEAR(f.area, 4.0, 0.05);  // its triangles' own area, bumps and all
        EXPECT_EQ(f.triangle_ids.size(), 800u);
    }
    const Spread s = spread(scan, fitted);
    EXPECT_LE(s.distance, distance * diagonal(fitted) * (1 + 1e-12));
    EXPECT_LE(s.angle, 0.5);
    EXPECT_GT(s.angle, 0.1);  // the seed-plane cap could not have merged these
}

// Every corner within the distance of its face's plane also where the
// faces are patches of a curved surface, along which a plane refitted as
// the face grows turns (the second growth holds the first one's plane):
// a finely divided cylinder and a scanned one.
TEST(FaceMerge, FittedPlaneFacesOfACurvedSurfaceStayWithinTheDistance) {
    const struct {
        std::string name;
        shapes::Mesh mesh;
        std::vector<double> distances;  // (the scan's above its noise, 0.002 of 3.5)
    } cases[] = {{"400-gon prism", shapes::prism(shapes::regular_polygon(400), 0, 1), {1e-4, 1e-3, 1e-2}},
                 {"scanned cylinder", shapes::scanned_cylinder(96, 32, 16, 0.002, 5), {2e-3, 1e-2}}};
    for (const auto &c : cases)
        for (double distance : c.distances) {
            const polyhedron::Polyhedron p = build(c.mesh, 1.0, distance, true);
            const Spread s = spread(c.mesh, p);
            EXPECT_LE(s.distance, distance * diagonal(p) * (1 + 1e-12)) << c.name << " at " << distance;
            EXPECT_LE(s.angle, 1.0) << c.name << " at " << distance;
            // ... and the faces did take several facets each.
            EXPECT_LT(p.faces.size(), c.mesh.triangles.size() / 4) << c.name << " at " << distance;
        }
}

// A plate thinner than the distance: its sides, at right angles to the
// top, lie within the distance of its plane, and so does the bottom; the
// angle (below pi / 2) keeps the six faces apart.
TEST(FaceMerge, FittedPlanesKeepAThinPlatesSidesApart) {
    const shapes::Mesh plate = shapes::box({1, 1, 1e-4}, {0, 0, 0});
    const polyhedron::Polyhedron p = build(plate, polyhedron::kMaxFittedAngle, 1e-2, true);
    EXPECT_EQ(p.faces.size(), 6u);
}

// Beyond 0.1 rad only with fitted planes, and never beyond 1 rad.
TEST(FaceMerge, WideAnglesNeedFittedPlanes) {
    const shapes::Mesh cube = shapes::box({1, 1, 1}, {0, 0, 0});
    try {
        build(cube, 0.5, 1e-6, false);
        ADD_FAILURE() << "0.5 rad accepted without fit_planes";
    } catch (const fcg::Error &e) {
        EXPECT_EQ(e.code(), FCG_E_INVALID_ARGUMENT);
        EXPECT_NE(std::string(e.what()).find("FCG_LOAD_FIT_FACE_PLANES"), std::string::npos) << e.what();
    }
    EXPECT_EQ(build(cube, 1.0, 1e-6, true).faces.size(), 6u);
    EXPECT_THROW(build(cube, 1.0 + 1e-9, 1e-6, true), fcg::Error);
    EXPECT_THROW(build(cube, 0.1 + 1e-9, 1e-6, false), fcg::Error);
}

// A plate whose top has every third vertex raised (its triangles tilt by
// 0.9 rad): each seed's first growth took the whole flat around it and was
// lost, since the seed lay off the plane fitted there, and every later seed
// grew it again (about 1,000 triangles taken per triangle; 24 s for 116,000
// triangles). The first growths are now capped at kFitWorkPerTriangle per
// triangle, the seeds left keep their planes, and every corner still lies
// within the distance of its face's plane.
TEST(FaceMerge, FittedPlanesTakeBoundedWork) {
    const int N = 100;
    const double s = 1.0 / (N - 1), rise = std::tan(0.9) * s;
    mesh::TriangleMesh m;
    for (int bottom = 0; bottom < 2; ++bottom)
        for (int i = 0; i < N; ++i)
            for (int j = 0; j < N; ++j) {
                const bool raised = !bottom && i % 3 == 1 && j % 3 == 1 && i < N - 1 && j < N - 1;
                m.vertices.emplace_back(i * s, j * s, bottom ? -0.2 : raised ? rise : 0.0);
            }
    const uint32_t B = N * N;
    auto at = [&](int i, int j) { return static_cast<uint32_t>(i * N + j); };
    for (int i = 0; i + 1 < N; ++i)
        for (int j = 0; j + 1 < N; ++j) {
            const uint32_t a = at(i, j), b = at(i + 1, j), c = at(i, j + 1), d = at(i + 1, j + 1);
            m.triangles.push_back({a, b, d}), m.triangles.push_back({a, d, c});
            m.triangles.push_back({B + a, B + d, B + b}), m.triangles.push_back({B + a, B + c, B + d});
        }
    std::vector<uint32_t> ring;
    for (int i = 0; i + 1 < N; ++i) ring.push_back(at(i, 0));
    for (int j = 0; j + 1 < N; ++j) ring.push_back(at(N - 1, j));
    for (int i = N - 1; i > 0; --i) ring.push_back(at(i, N - 1));
    for (int j = N - 1; j > 0; --j) ring.push_back(at(0, j));
    for (size_t k = 0; k < ring.size(); ++k) {
        const uint32_t p = ring[k], q = ring[(k + 1) % ring.size()];
        m.triangles.push_back({p, B + p, B + q}), m.triangles.push_back({p, B + q, q});
    }
    polyhedron::FitStats stats;
    const auto regions = polyhedron::merge_coplanar(m, 1.0, s, 0, true, &stats);
    const uint64_t n = m.triangles.size();
    EXPECT_LE(stats.first_growth_taken, polyhedron::kFitWorkPerTriangle * n);
    EXPECT_GT(stats.seed_planes, 0u);  // this mesh does reach the cap
    size_t covered = 0;
    for (const polyhedron::TriangleRegion &r : regions) {
        covered += r.triangles.size();
        for (uint32_t t : r.triangles)
            for (uint32_t v : m.triangles[t])
                ASSERT_LE(std::abs(r.outward_normal.dot(m.vertices[v] - r.point)), s * (1 + 1e-12));
    }
    EXPECT_EQ(covered, n);
    // An ordinary scan stays far below the cap, and every face is fitted.
    const shapes::Mesh scan = shapes::scanned_box(20, 0.01, 11);
    mesh::TriangleMesh t;
    for (const auto &v : scan.vertices) t.vertices.emplace_back(v[0], v[1], v[2]);
    for (const auto &f : scan.triangles) t.triangles.push_back({f[0], f[1], f[2]});
    polyhedron::FitStats scan_stats;
    polyhedron::merge_coplanar(t, 0.5, 0.025, 0, true, &scan_stats);
    EXPECT_EQ(scan_stats.seed_planes, 0u);
    EXPECT_LE(scan_stats.first_growth_taken, 2 * t.triangles.size());
}
