// fcg_object_mesh_vertices / _triangles: the kept body's mesh, and that
// fcg_object_create() on it rebuilds the same faces in the same order (what
// fcgd relies on to load meshes in a child process).
#include <gtest/gtest.h>

#include <vector>

#include "test_support.h"

namespace {

struct ExportedMesh {
    std::vector<double> vertices;
    std::vector<uint32_t> triangles;
};

ExportedMesh export_mesh(const fcg_object *obj) {
    ExportedMesh m;
    size_t nv = 0, nt = 0;
    EXPECT_EQ(fcg_object_mesh_vertices(nullptr, &nv, obj, 0), FCG_E_BUFFER_TOO_SMALL);
    EXPECT_EQ(fcg_object_mesh_triangles(nullptr, &nt, obj, 0), FCG_E_BUFFER_TOO_SMALL);
    m.vertices.resize(3 * nv);
    m.triangles.resize(3 * nt);
    EXPECT_EQ(fcg_object_mesh_vertices(m.vertices.data(), &nv, obj, nv), FCG_OK);
    EXPECT_EQ(fcg_object_mesh_triangles(m.triangles.data(), &nt, obj, nt), FCG_OK);
    return m;
}

void expect_same_faces(const fcg_object *a, const fcg_object *b) {
    size_t na = 0, nb = 0;
    ASSERT_EQ(fcg_object_face_count(&na, a), FCG_OK);
    ASSERT_EQ(fcg_object_face_count(&nb, b), FCG_OK);
    ASSERT_EQ(na, nb);
    for (size_t f = 0; f < na; ++f) {
        const auto fa = fcg::test::face_data(a, f), fb = fcg::test::face_data(b, f);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(fa.normal[k], fb.normal[k]) << "face " << f;
        EXPECT_EQ(fa.area, fb.area) << "face " << f;
        EXPECT_EQ(fa.loops, fb.loops) << "face " << f;
        EXPECT_EQ(fa.pieces, fb.pieces) << "face " << f;
    }
    double ca[3], cb[3];
    fcg_object_center_of_mass(ca, a);
    fcg_object_center_of_mass(cb, b);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(ca[k], cb[k]);
}

TEST(MeshExport, RoundTripRebuildsTheSameFacesFromAFile) {
    fcg::test::TempDir dir;
    const std::vector<std::pair<std::string, fcg::shapes::Mesh>> shapes = {
        {"cube.stl", fcg::shapes::cube(2.0)},
        {"l.stl", fcg::shapes::prism(fcg::shapes::l_shape(), 0, 1)},
        {"frame.stl", fcg::shapes::frame()},
        {"rhombi.stl", fcg::shapes::rhombicuboctahedron(1.0)},
    };
    for (const auto &[name, mesh] : shapes) {
        SCOPED_TRACE(name);
        // STL stores every triangle's corners separately: the loader welds them.
        ASSERT_TRUE(fcg::shapes::write_stl_binary(mesh, dir.path(name)));
        fcg_object *loaded = nullptr;
        ASSERT_EQ(fcg_object_load_file(&loaded, dir.path(name).c_str(), nullptr), FCG_OK);
        const auto m = export_mesh(loaded);
        EXPECT_EQ(m.vertices.size(), 3 * mesh.vertices.size());
        EXPECT_EQ(m.triangles.size(), 3 * mesh.triangles.size());
        fcg_object *rebuilt = nullptr;
        ASSERT_EQ(fcg_object_create(&rebuilt, m.vertices.data(), m.vertices.size() / 3, m.triangles.data(),
                                    m.triangles.size() / 3, nullptr),
                  FCG_OK);
        expect_same_faces(loaded, rebuilt);
        fcg_object_destroy(rebuilt);
        fcg_object_destroy(loaded);
    }
}

TEST(MeshExport, KeepsOnlyTheKeptBodyAndChecksArguments) {
    auto two = fcg::shapes::box({1, 1, 1}, {0, 0, 0});
    const auto small = fcg::shapes::box({0.5, 0.5, 0.5}, {3, 0, 0});
    const uint32_t base = static_cast<uint32_t>(two.vertices.size());
    two.vertices.insert(two.vertices.end(), small.vertices.begin(), small.vertices.end());
    for (auto t : small.triangles) two.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    fcg_object *obj = fcg::test::from_mesh(two);
    ASSERT_NE(obj, nullptr);
    const auto m = export_mesh(obj);
    EXPECT_EQ(m.vertices.size(), 3u * 8);
    EXPECT_EQ(m.triangles.size(), 3u * 12);
    for (size_t i = 0; i < m.vertices.size(); ++i) EXPECT_LE(std::abs(m.vertices[i]), 0.5);
    size_t n = 0;
    double one[3];
    EXPECT_EQ(fcg_object_mesh_vertices(one, &n, obj, 1), FCG_E_BUFFER_TOO_SMALL);
    EXPECT_EQ(n, 8u);
    EXPECT_CONTAINS(fcg_object_last_error(obj), "needs 8");
    EXPECT_EQ(fcg_object_mesh_vertices(one, nullptr, obj, 1), FCG_E_INVALID_ARGUMENT);
    EXPECT_EQ(fcg_object_mesh_triangles(nullptr, &n, nullptr, 0), FCG_E_INVALID_ARGUMENT);
    fcg_object_destroy(obj);
}

}  // namespace
