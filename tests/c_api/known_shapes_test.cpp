// Face counts, exact volume, centre of mass, bounds and face geometry of
// solids with known answers, built from arrays and read back from every
// common file format.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include <Eigen/Geometry>

#include "test_support.h"

using fcg::shapes::Mesh;
using fcg::test::TempDir;

namespace {

struct Known {
    const char *name;
    std::function<Mesh()> make;
    size_t triangles, faces;
    double volume, area;
    std::array<double, 3> com;
    size_t nonconvex_faces;  // faces split into more than one convex piece
};

const double r2 = std::sqrt(2.0), r3 = std::sqrt(3.0), r5 = std::sqrt(5.0);

std::vector<Known> corpus() {
    const double a = 1.7;  // an edge length that is not 1
    return {
        {"cube", [=] { return fcg::shapes::cube(a); }, 12, 6, a * a * a, 6 * a * a, {0, 0, 0}, 0},
        {"tetrahedron", [=] { return fcg::shapes::tetrahedron(a); }, 4, 4, a * a * a / (6 * r2), r3 * a * a, {0, 0, 0}, 0},
        {"octahedron", [=] { return fcg::shapes::octahedron(a); }, 8, 8, r2 / 3 * a * a * a, 2 * r3 * a * a, {0, 0, 0}, 0},
        {"dodecahedron", [=] { return fcg::shapes::dodecahedron(a); }, 36, 12, (15 + 7 * r5) / 4 * a * a * a,
         3 * std::sqrt(25 + 10 * r5) * a * a, {0, 0, 0}, 0},
        {"icosahedron", [=] { return fcg::shapes::icosahedron(a); }, 20, 20, 5 * (3 + r5) / 12 * a * a * a,
         5 * r3 * a * a, {0, 0, 0}, 0},
        {"rhombicuboctahedron", [=] { return fcg::shapes::rhombicuboctahedron(a); }, 44, 26,
         (12 + 10 * r2) / 3 * a * a * a, (18 + 2 * r3) * a * a, {0, 0, 0}, 0},
        // L: the 2x2 square minus its [1,2]x[1,2] corner, extruded from z=-1 to z=2.
        {"L-prism", [] { return fcg::shapes::prism(fcg::shapes::l_shape(), -1, 2); }, 20, 8, 9, 2 * 3 + 8 * 3,
         {2.5 / 3, 2.5 / 3, 0.5}, 2},
        // A frame: caps with a square hole, inner faces facing the hole.
        {"frame", [] { return fcg::shapes::frame(); }, 32, 10, 8, 2 * 8 + 12 + 4, {1.5, 1.5, 0.5}, 2},
        // Far from the origin, odd proportions.
        {"far box", [] { return fcg::shapes::box({3, 0.5, 7}, {1000, -2000, 3000}); }, 12, 6, 10.5,
         2 * (1.5 + 21 + 3.5), {1000, -2000, 3000}, 0},
        // A micro-part in metres: assimp's JoinIdenticalVertices, with its
        // fixed epsilon, merged three of its corners (5 faces, 1/6 the volume).
        {"micro box", [] { return fcg::shapes::transformed(fcg::shapes::box({3, 1, 2}, {10, -20, 5}), 1e-9, {0, 0, 0}); }, 12, 6, 6e-27,
         2 * (3e-18 + 6e-18 + 2e-18), {1e-8, -2e-8, 5e-9}, 0},
        {"scaled moved tetrahedron",
         [=] { return fcg::shapes::transformed(fcg::shapes::tetrahedron(1), 250, {-40, 7, 1200}); }, 4, 4,
         250.0 * 250 * 250 / (6 * r2), r3 * 250 * 250, {-40, 7, 1200}, 0},
    };
}

enum class Source { kArrays, kStlAscii, kStlBinary, kObj, kPly, kOff };
const char *source_name(Source s) {
    switch (s) {
        case Source::kArrays: return "arrays";
        case Source::kStlAscii: return "stl-ascii";
        case Source::kStlBinary: return "stl-binary";
        case Source::kObj: return "obj";
        case Source::kPly: return "ply";
        case Source::kOff: return "off";
    }
    return "?";
}

fcg_object *load(const Mesh &m, Source s, const TempDir &dir) {
    std::string path;
    bool ok = true;
    switch (s) {
        case Source::kArrays: return fcg::test::from_mesh(m);
        case Source::kStlAscii: ok = fcg::shapes::write_stl_ascii(m, path = dir.path("m.stl")); break;
        case Source::kStlBinary: ok = fcg::shapes::write_stl_binary(m, path = dir.path("m.stl")); break;
        case Source::kObj: ok = fcg::shapes::write_obj(m, path = dir.path("m.obj")); break;
        case Source::kPly: ok = fcg::shapes::write_ply_ascii(m, path = dir.path("m.ply")); break;
        case Source::kOff: ok = fcg::shapes::write_off(m, path = dir.path("m.off")); break;
    }
    EXPECT_TRUE(ok) << "could not write " << path;
    fcg_object *obj = nullptr;
    const fcg_status st = fcg_object_load_file(&obj, path.c_str(), nullptr);
    EXPECT_EQ(st, FCG_OK) << fcg_last_error();
    return obj;
}

class KnownShapes : public ::testing::TestWithParam<Source> {};

TEST_P(KnownShapes, FacesVolumeCentroidBoundsAndFaceGeometry) {
    const Source src = GetParam();
    // Files pass through assimp's single-precision vertices; arrays stay double.
    const double rel = src == Source::kArrays ? 1e-12 : 2e-6;
    TempDir dir;
    for (const Known &k : corpus()) {
        SCOPED_TRACE(std::string(k.name) + " from " + source_name(src));
        const Mesh mesh = k.make();
        ASSERT_EQ(mesh.triangles.size(), k.triangles);
        fcg_object *obj = load(mesh, src, dir);
        ASSERT_NE(obj, nullptr);
        const double size = std::cbrt(k.volume);
        double largest = 0;  // lengths are as good as the largest coordinate's precision
        for (const auto &p : mesh.vertices)
            for (double x : p) largest = std::max(largest, std::abs(x));
        const double len_tol = rel * (size + largest);

        size_t nf = 0;
        ASSERT_EQ(fcg_object_face_count(&nf, obj), FCG_OK);
        EXPECT_EQ(nf, k.faces);
        double vol = 0, com[3], lo[3], hi[3];
        fcg_object_volume(&vol, obj);
        fcg_object_center_of_mass(com, obj);
        fcg_object_bounds(lo, hi, obj);
        EXPECT_NEAR(vol, k.volume, k.volume * (src == Source::kArrays ? 1e-12 : 1e-5));
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(com[c], k.com[c], len_tol) << "axis " << c;
        // Bounds are those of the vertices (the extreme points of a polyhedron).
        for (int c = 0; c < 3; ++c) {
            double mn = INFINITY, mx = -INFINITY;
            for (const auto &p : mesh.vertices) { mn = std::min(mn, p[c]); mx = std::max(mx, p[c]); }
            EXPECT_NEAR(lo[c], mn, len_tol);
            EXPECT_NEAR(hi[c], mx, len_tol);
        }
        fcg_mesh_report rep{};
        rep.struct_size = sizeof rep;
        ASSERT_EQ(fcg_object_report(&rep, obj), FCG_OK);
        EXPECT_EQ(rep.input_triangles, k.triangles);
        EXPECT_EQ(rep.triangles, k.triangles);
        EXPECT_EQ(rep.degenerate_triangles, 0u);
        EXPECT_EQ(rep.reoriented_triangles, 0u);
        EXPECT_EQ(rep.inside_out, 0u);
        EXPECT_EQ(rep.bodies_found, 1u);
        EXPECT_EQ(rep.faces, k.faces);
        size_t warnings = 99;
        fcg_object_warning_count(&warnings, obj);
        EXPECT_EQ(warnings, 0u);

        double area_sum = 0;
        size_t nonconvex = 0, all_tris = 0;
        for (size_t f = 0; f < nf; ++f) {
            const auto d = fcg::test::face_data(obj, f);
            area_sum += d.area;
            const Eigen::Vector3d n(d.normal[0], d.normal[1], d.normal[2]);
            EXPECT_NEAR(n.norm(), 1.0, 1e-12);
            ASSERT_FALSE(d.loops.empty());
            // The polygon lies on its plane; its signed area (seen along the
            // inward normal, clockwise = counter-clockwise from outside) is the face area.
            const auto &outer = d.loops[0];
            Eigen::Vector3d p0(outer[0], outer[1], outer[2]);
            Eigen::Vector3d area_vec = Eigen::Vector3d::Zero();
            double piece_area = 0;
            for (size_t i = 0; i < outer.size() / 3; ++i) {
                Eigen::Vector3d p(&outer[3 * i]), q(&outer[3 * ((i + 1) % (outer.size() / 3))]);
                EXPECT_NEAR(n.dot(p - p0), 0.0, len_tol);
                area_vec += p.cross(q) / 2;
            }
            for (size_t h = 1; h < d.loops.size(); ++h)
                for (size_t i = 0; i < d.loops[h].size() / 3; ++i) {
                    Eigen::Vector3d p(&d.loops[h][3 * i]), q(&d.loops[h][3 * ((i + 1) % (d.loops[h].size() / 3))]);
                    area_vec += p.cross(q) / 2;
                }
            EXPECT_NEAR(-area_vec.dot(n), d.area, len_tol * size * 10);
            // Inward: the centre of mass is on the inner side of every face of a convex solid.
            if (k.nonconvex_faces == 0) {
                EXPECT_GT(n.dot(Eigen::Vector3d(com) - p0), 0);
            }
            // Convex pieces tile the face, each convex and counter-clockwise from outside.
            for (const auto &piece : d.pieces) {
                const size_t m = piece.size() / 3;
                Eigen::Vector3d pa = Eigen::Vector3d::Zero();
                for (size_t i = 0; i < m; ++i) {
                    Eigen::Vector3d a(&piece[3 * i]), b(&piece[3 * ((i + 1) % m)]), c(&piece[3 * ((i + 2) % m)]);
                    pa += a.cross(b) / 2;
                    EXPECT_GE(-n.dot((b - a).cross(c - b)), -len_tol * size) << "reflex corner in a piece";
                }
                piece_area += -pa.dot(n);
            }
            EXPECT_NEAR(piece_area, d.area, len_tol * size * 10);
            if (d.pieces.size() > 1) ++nonconvex;
            size_t nt = 0;
            EXPECT_EQ(fcg_object_face_triangles(nullptr, &nt, obj, f, 0), FCG_E_BUFFER_TOO_SMALL);
            all_tris += nt;
        }
        EXPECT_EQ(all_tris, k.triangles);
        EXPECT_NEAR(area_sum, k.area, k.area * rel * 10);
        EXPECT_EQ(nonconvex, k.nonconvex_faces);
        fcg_object_destroy(obj);
    }
}

INSTANTIATE_TEST_SUITE_P(AllSources, KnownShapes,
                         ::testing::Values(Source::kArrays, Source::kStlAscii, Source::kStlBinary, Source::kObj,
                                           Source::kPly, Source::kOff),
                         [](const auto &info) {
                             std::string s = source_name(info.param);
                             for (char &c : s) if (c == '-') c = '_';
                             return s;
                         });

TEST(KnownShapes, LPrismCapsAreNonConvexWithTwoPiecesEach) {
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::prism(fcg::shapes::l_shape(), 0, 1));
    ASSERT_NE(obj, nullptr);
    size_t nf = 0;
    fcg_object_face_count(&nf, obj);
    ASSERT_EQ(nf, 8u);
    int caps = 0;
    for (size_t f = 0; f < nf; ++f) {
        const auto d = fcg::test::face_data(obj, f);
        if (std::abs(d.normal[2]) > 0.99) {
            ++caps;
            EXPECT_EQ(d.loops[0].size() / 3, 6u);  // the L's six corners
            EXPECT_EQ(d.pieces.size(), 2u);        // an L splits into two rectangles
            EXPECT_NEAR(d.area, 3.0, 1e-12);
        } else {
            EXPECT_EQ(d.pieces.size(), 1u);
        }
    }
    EXPECT_EQ(caps, 2);
    fcg_object_destroy(obj);
}

TEST(KnownShapes, FrameCapsHaveAHoleAndConvexPieces) {
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::frame());
    ASSERT_NE(obj, nullptr);
    size_t nf = 0;
    fcg_object_face_count(&nf, obj);
    ASSERT_EQ(nf, 10u);
    for (size_t f = 0; f < nf; ++f) {
        const auto d = fcg::test::face_data(obj, f);
        if (std::abs(d.normal[2]) > 0.99) {
            ASSERT_EQ(d.loops.size(), 2u);  // outer square and the hole
            EXPECT_EQ(d.loops[0].size() / 3, 4u);
            EXPECT_EQ(d.loops[1].size() / 3, 4u);
            EXPECT_NEAR(d.area, 8.0, 1e-12);
            // A square ring needs four convex pieces; Hertel–Mehlhorn may use a few more.
            EXPECT_GE(d.pieces.size(), 4u);
            EXPECT_LE(d.pieces.size(), 6u);
        } else {
            EXPECT_EQ(d.loops.size(), 1u);
            EXPECT_EQ(d.pieces.size(), 1u);
        }
    }
    fcg_object_destroy(obj);
}

}  // namespace
