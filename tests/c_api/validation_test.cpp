// Every way a mesh can be unusable: the status code and a message a person can act on.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_support.h"

using fcg::shapes::Mesh;
using fcg::test::TempDir;

namespace {

struct Outcome {
    fcg_status status;
    std::string message;
    fcg_object *obj;
};

Outcome load_file(const std::string &path, const fcg_load_options *opts = nullptr) {
    fcg_object *obj = nullptr;
    const fcg_status st = fcg_object_load_file(&obj, path.c_str(), opts);
    return {st, st == FCG_OK ? "" : fcg_last_error(), obj};
}

Outcome create(const Mesh &m, const fcg_load_options *opts = nullptr) {
    fcg_status st;
    fcg_object *obj = fcg::test::from_mesh(m, &st, opts);
    return {st, st == FCG_OK ? "" : fcg_last_error(), obj};
}

fcg_mesh_report report(const fcg_object *obj) {
    fcg_mesh_report r{};
    r.struct_size = sizeof r;
    fcg_object_report(&r, obj);
    return r;
}

std::string first_warning(const fcg_object *obj) {
    const char *w = "";
    fcg_object_warning(&w, obj, 0);
    return w;
}

Mesh two_bodies(double big_edge) {
    Mesh a = fcg::shapes::cube(1.0);
    const Mesh b = fcg::shapes::box({big_edge, big_edge, big_edge}, {10, 0, 0});
    const uint32_t off = static_cast<uint32_t>(a.vertices.size());
    a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
    for (auto t : b.triangles) a.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
    return a;
}

TEST(Validation, MissingFile) {
    const auto r = load_file("/nonexistent/dir/part.stl");
    EXPECT_EQ(r.status, FCG_E_IO);
    EXPECT_EQ(r.obj, nullptr);
    EXPECT_CONTAINS(r.message, "/nonexistent/dir/part.stl");
    EXPECT_CONTAINS(r.message, "No such file");
}

TEST(Validation, DirectoryIsNotAMesh) {
    TempDir dir;
    const auto r = load_file(dir.path(""));
    EXPECT_EQ(r.status, FCG_E_IO);
    EXPECT_CONTAINS(r.message, "is a directory");
}

TEST(Validation, EmptyFile) {
    TempDir dir;
    const auto r = load_file(dir.write("empty.stl", ""));
    EXPECT_EQ(r.status, FCG_E_FORMAT);
    EXPECT_CONTAINS(r.message, "empty");
}

TEST(Validation, UnknownFormat) {
    TempDir dir;
    const auto r = load_file(dir.write("notes.qqq", "this is not a mesh, just some words\n"));
    EXPECT_EQ(r.status, FCG_E_FORMAT);
    EXPECT_CONTAINS(r.message, "not recognised");
}

TEST(Validation, CorruptStl) {
    TempDir dir;
    const auto r = load_file(dir.write("broken.stl", std::string("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n")));
    EXPECT_NE(r.status, FCG_OK);
    EXPECT_EQ(r.obj, nullptr);
    EXPECT_FALSE(r.message.empty());
}

TEST(Validation, PointCloudHasNoTriangles) {
    TempDir dir;
    const auto r = load_file(dir.write("cloud.ply",
                                       "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                                       "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"));
    EXPECT_EQ(r.status, FCG_E_NO_TRIANGLES);
    EXPECT_CONTAINS(r.message, "no triangles");
}

TEST(Validation, LinesOnlyObjHasNoTriangles) {
    TempDir dir;
    const auto r = load_file(dir.write("wire.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n"));
    EXPECT_EQ(r.status, FCG_E_NO_TRIANGLES);
    EXPECT_CONTAINS(r.message, "no triangles");
}

// Files that parse but hold nothing to grasp: an STL of no facets, an OFF
// of vertices only (assimp calls these a validation failure or "no valid
// faces"; status.h's FCG_E_NO_TRIANGLES is what they are).
TEST(Validation, FilesOfNoFacetsHaveNoTriangles) {
    TempDir dir;
    for (const auto &[name, text] : {std::pair<std::string, std::string>{"empty.stl", "solid x\nendsolid x\n"},
                                     {"vertices.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"}}) {
        const auto r = load_file(dir.write(name, text));
        EXPECT_EQ(r.status, FCG_E_NO_TRIANGLES) << name << ": " << r.message;
        EXPECT_CONTAINS(r.message, "holds no triangles");
        EXPECT_CONTAINS(r.message, name);
    }
}

TEST(Validation, NoTrianglesFromArrays) {
    const auto r = create(Mesh{});
    EXPECT_EQ(r.status, FCG_E_NO_TRIANGLES);
}

TEST(Validation, NonFiniteCoordinate) {
    Mesh m = fcg::shapes::cube(1);
    m.vertices[3][1] = std::nan("");
    const auto r = create(m);
    EXPECT_EQ(r.status, FCG_E_NON_FINITE);
    EXPECT_CONTAINS(r.message, "vertex 3");
    EXPECT_CONTAINS(r.message, "non-finite");
    m.vertices[3][1] = INFINITY;
    EXPECT_EQ(create(m).status, FCG_E_NON_FINITE);
}

TEST(Validation, NonFiniteCoordinateInFile) {
    TempDir dir;
    const Mesh m = fcg::shapes::cube(1);
    fcg::shapes::write_obj(m, dir.path("c.obj"));
    std::string text = "v nan 0 0\n";
    // Rewrite the first vertex as NaN.
    FILE *f = std::fopen(dir.path("c.obj").c_str(), "r");
    char line[256];
    bool first = true;
    while (std::fgets(line, sizeof line, f)) {
        if (first && line[0] == 'v') { first = false; continue; }
        text += line;
    }
    std::fclose(f);
    const auto r = load_file(dir.write("nan.obj", text));
    // assimp reads "nan" as a number; either way the load must fail clearly.
    EXPECT_TRUE(r.status == FCG_E_NON_FINITE || r.status == FCG_E_FORMAT) << r.status << " " << r.message;
    EXPECT_EQ(r.obj, nullptr);
}

TEST(Validation, InfiniteAndHugeCoordinatesInFileAreNamed) {
    // A vertex "inf 1 1" was reported as (inf, -nan, -nan): the identity
    // transform made NaNs of the other coordinates. 1e300 is finite in the
    // file but not in assimp's floats.
    TempDir dir;
    std::string cube;
    {
        fcg::shapes::write_stl_ascii(fcg::shapes::cube(1), dir.path("c.stl"));
        FILE *f = std::fopen(dir.path("c.stl").c_str(), "r");
        char line[256];
        while (std::fgets(line, sizeof line, f)) cube += line;
        std::fclose(f);
    }
    const size_t at = cube.find("vertex ");
    ASSERT_NE(at, std::string::npos);
    const size_t end = cube.find('\n', at);
    for (const char *value : {"inf", "1e300"}) {
        std::string text = cube;
        text.replace(at, end - at, std::string("vertex ") + value + " 0.5 0.5");
        const auto r = load_file(dir.write("bad.stl", text));
        EXPECT_EQ(r.status, FCG_E_NON_FINITE) << value << ": " << r.message;
        EXPECT_CONTAINS(r.message, "(inf, 0.5, 0.5)");
        EXPECT_CONTAINS(r.message, "32-bit floats");
        EXPECT_EQ(r.obj, nullptr);
    }
}

TEST(Validation, IndexOutOfRange) {
    Mesh m = fcg::shapes::cube(1);
    m.triangles[5][2] = 8;  // a cube has vertices 0..7
    const auto r = create(m);
    EXPECT_EQ(r.status, FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(r.message, "triangle 5 refers to vertex 8");
}

TEST(Validation, DegenerateTrianglesAreDroppedAndCounted) {
    Mesh m = fcg::shapes::cube(1);
    // A triangle with a repeated corner, and one whose corners are distinct
    // vertices at one position (a CAD export's sliver): both zero-area.
    m.triangles.push_back({0, 0, 1});
    m.vertices.push_back(m.vertices[2]);
    m.vertices.push_back(m.vertices[2]);
    m.triangles.push_back({2, 8, 9});
    const auto r = create(m);
    ASSERT_EQ(r.status, FCG_OK) << r.message;
    EXPECT_EQ(report(r.obj).degenerate_triangles, 2u);
    EXPECT_EQ(report(r.obj).triangles, 12u);
    EXPECT_CONTAINS(first_warning(r.obj), "dropped 2 degenerate");
    double v = 0;
    fcg_object_volume(&v, r.obj);
    EXPECT_NEAR(v, 1.0, 1e-12);
    fcg_object_destroy(r.obj);
}

TEST(Validation, AllDegenerate) {
    Mesh m;
    m.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    m.triangles = {{0, 1, 2}};
    const auto r = create(m);
    EXPECT_EQ(r.status, FCG_E_DEGENERATE);
    EXPECT_CONTAINS(r.message, "degenerate");
}

TEST(Validation, OpenMeshCountsBoundaryEdges) {
    Mesh m = fcg::shapes::cube(1);
    m.triangles.pop_back();
    const auto r = create(m);
    EXPECT_EQ(r.status, FCG_E_OPEN_MESH);
    EXPECT_CONTAINS(r.message, "3 boundary edges");
    EXPECT_CONTAINS(r.message, "closed");
}

TEST(Validation, NonManifoldEdge) {
    // Two cubes sharing one edge: that edge belongs to four triangles.
    Mesh m = fcg::shapes::box({1, 1, 1}, {0.5, 0.5, 0.5});
    const Mesh b = fcg::shapes::box({1, 1, 1}, {1.5, 1.5, 0.5});
    const uint32_t off = static_cast<uint32_t>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
    for (auto t : b.triangles) m.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
    const auto r = create(m);
    EXPECT_EQ(r.status, FCG_E_NON_MANIFOLD);
    EXPECT_CONTAINS(r.message, "1 edges are shared by more than two triangles");
}

TEST(Validation, InconsistentWindingIsRepaired) {
    Mesh m = fcg::shapes::cube(2);
    std::swap(m.triangles[3][1], m.triangles[3][2]);
    std::swap(m.triangles[7][1], m.triangles[7][2]);
    const auto r = create(m);
    ASSERT_EQ(r.status, FCG_OK) << r.message;
    EXPECT_EQ(report(r.obj).reoriented_triangles, 2u);
    EXPECT_CONTAINS(first_warning(r.obj), "repaired the winding of 2 triangles");
    double v = 0;
    fcg_object_volume(&v, r.obj);
    EXPECT_NEAR(v, 8.0, 1e-12);
    size_t nf = 0;
    fcg_object_face_count(&nf, r.obj);
    EXPECT_EQ(nf, 6u);
    fcg_object_destroy(r.obj);
}

TEST(Validation, NonOrientableSurfaceIsRejected) {
    // The 6-vertex real projective plane: closed, every edge in two
    // triangles, and no consistent winding exists.
    Mesh m;
    m.vertices = {{0, 0, 1}, {1, 0.1, 0}, {0.3, 1, 0.2}, {-1, 0.4, -0.1}, {-0.2, -1, 0.3}, {0.5, -0.6, -1}};
    const uint32_t t[10][3] = {{0, 1, 3}, {0, 1, 5}, {0, 2, 4}, {0, 2, 5}, {0, 3, 4},
                               {1, 2, 3}, {1, 2, 4}, {1, 4, 5}, {2, 3, 5}, {3, 4, 5}};
    for (auto &tr : t) m.triangles.push_back({tr[0], tr[1], tr[2]});
    const auto r = create(m);
    EXPECT_EQ(r.status, FCG_E_NON_ORIENTABLE);
    EXPECT_CONTAINS(r.message, "not orientable");
}

TEST(Validation, InsideOutMeshIsFlipped) {
    Mesh m = fcg::shapes::cube(1);
    for (auto &t : m.triangles) std::swap(t[1], t[2]);
    const auto r = create(m);
    ASSERT_EQ(r.status, FCG_OK) << r.message;
    EXPECT_EQ(report(r.obj).inside_out, 1u);
    EXPECT_EQ(report(r.obj).reoriented_triangles, 0u);
    EXPECT_CONTAINS(first_warning(r.obj), "inside out");
    double v = 0, n[3];
    fcg_object_volume(&v, r.obj);
    EXPECT_NEAR(v, 1.0, 1e-12);
    // Normals still point inward: towards the centre.
    size_t nf = 0;
    fcg_object_face_count(&nf, r.obj);
    for (size_t f = 0; f < nf; ++f) {
        const auto d = fcg::test::face_data(r.obj, f);
        fcg_object_face_normal(n, r.obj, f);
        EXPECT_LT(n[0] * d.loops[0][0] + n[1] * d.loops[0][1] + n[2] * d.loops[0][2], 0);
    }
    fcg_object_destroy(r.obj);
}

TEST(Validation, SeveralBodiesKeepLargestByDefault) {
    const auto r = create(two_bodies(2.0));
    ASSERT_EQ(r.status, FCG_OK) << r.message;
    const auto rep = report(r.obj);
    EXPECT_EQ(rep.bodies_found, 2u);
    EXPECT_EQ(rep.bodies_dropped, 1u);
    EXPECT_EQ(rep.dropped_triangles, 12u);
    EXPECT_CONTAINS(first_warning(r.obj), "2 disconnected bodies");
    double v = 0, c[3];
    fcg_object_volume(&v, r.obj);
    fcg_object_center_of_mass(c, r.obj);
    EXPECT_NEAR(v, 8.0, 1e-12);
    EXPECT_NEAR(c[0], 10.0, 1e-12);
    fcg_object_destroy(r.obj);
}

// A part whose triangles range widely in size (some of 1e-4 of its box, as
// a scan's or a fine hull's), and the same part with a small body far away.
Mesh fine_hull() {
    std::vector<fcg::shapes::Point> points;
    uint64_t x = 20261224;
    auto next = [&x] {  // splitmix64, so that the part is the same everywhere
        uint64_t z = (x += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1p-53;
    };
    while (points.size() < 400) {
        const fcg::shapes::Point p{2 * next() - 1, 2 * next() - 1, 2 * next() - 1};
        const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        if (r > 0.1 && r <= 1) points.push_back({p[0] / r, p[1] / r, p[2] / r});
    }
    return fcg::shapes::convex_hull(points);
}
Mesh with_speck(Mesh m, double distance) {
    const Mesh speck = fcg::shapes::transformed(fcg::shapes::tetrahedron(0.03), 1.0, {distance, 0, 0});
    const uint32_t off = static_cast<uint32_t>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), speck.vertices.begin(), speck.vertices.end());
    for (auto t : speck.triangles) m.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
    return m;
}

// The kept body's tolerances are its own: a speck far away used to set them
// through the whole mesh's size, so that at 100 sizes two pairs of the
// part's faces merged, and at 100,000 half its triangles were dropped as
// "degenerate" and the part was refused as open.
TEST(Validation, ABodyDroppedFarAwayChangesNothingOfTheKeptOne) {
    const Mesh part = fine_hull();
    const auto alone = create(part);
    ASSERT_EQ(alone.status, FCG_OK) << alone.message;
    size_t faces = 0;
    fcg_object_face_count(&faces, alone.obj);
    fcg_plan_options po;
    ASSERT_EQ(fcg_plan_options_init(&po, sizeof po), FCG_OK);
    po.mu = 0.5;
    po.max_face_sets = 3000;
    po.max_face_sets_returned = 3;
    fcg_plan_result *plan_alone = nullptr;
    ASSERT_EQ(fcg_plan_grasps(&plan_alone, alone.obj, &po), FCG_OK);
    const std::vector<fcg_grasp> want = fcg::test::grasps_of(plan_alone);
    ASSERT_FALSE(want.empty());
    for (double distance : {1e5, 100.0}) {
        SCOPED_TRACE("speck at " + std::to_string(distance));
        const auto r = create(with_speck(part, distance));
        ASSERT_EQ(r.status, FCG_OK) << r.message;
        EXPECT_EQ(report(r.obj).bodies_dropped, 1u);
        EXPECT_EQ(report(r.obj).degenerate_triangles, 0u);
        size_t n = 0;
        fcg_object_face_count(&n, r.obj);
        ASSERT_EQ(n, faces);
        for (size_t f = 0; f < n; ++f) {
            const auto a = fcg::test::face_data(alone.obj, f), b = fcg::test::face_data(r.obj, f);
            ASSERT_EQ(a.area, b.area) << "face " << f;
            ASSERT_EQ(a.loops, b.loops) << "face " << f;
        }
        fcg_plan_result *plan = nullptr;
        ASSERT_EQ(fcg_plan_grasps(&plan, r.obj, &po), FCG_OK);
        fcg::test::expect_same_grasps(fcg::test::grasps_of(plan), want);
        fcg_plan_result_destroy(plan);
        fcg_object_destroy(r.obj);
    }
    fcg_plan_result_destroy(plan_alone);
    fcg_object_destroy(alone.obj);
}

TEST(Validation, SeveralBodiesRejectedOnRequest) {
    fcg_load_options o;
    ASSERT_EQ(fcg_load_options_init(&o, sizeof o), FCG_OK);
    o.bodies = FCG_BODIES_REJECT;
    const auto r = create(two_bodies(2.0), &o);
    EXPECT_EQ(r.status, FCG_E_MULTIPLE_BODIES);
    EXPECT_CONTAINS(r.message, "2 disconnected bodies (volumes 8, 1)");
}

TEST(Validation, FlatClosedSurfaceHasNoVolume) {
    Mesh m;
    // One triangle, both sides: closed, every edge in two triangles, flat.
    m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
    m.triangles = {{0, 1, 2}, {0, 2, 1}};
    const auto r = create(m);
    EXPECT_EQ(r.status, FCG_E_DEGENERATE);
    EXPECT_CONTAINS(r.message, "no volume");
}

}  // namespace

namespace {

TEST(Validation, RiskyFormatsNeedTheFlag) {
    const char *md5 = "/usr/share/assimp/models/MD5/SimpleCube.md5mesh";
    ASSERT_NE(std::fopen(md5, "rb"), nullptr) << "assimp-testmodels must be installed (tools/setup.sh)";
    const auto refused = load_file(md5);
    EXPECT_EQ(refused.status, FCG_E_FORMAT);
    EXPECT_CONTAINS(refused.message, "known memory-safety bugs");
    EXPECT_CONTAINS(refused.message, "FCG_LOAD_ALLOW_RISKY_FORMATS");
    fcg_load_options o;
    fcg_load_options_init(&o, sizeof o);
    o.flags = FCG_LOAD_ALLOW_RISKY_FORMATS;
    const auto allowed = load_file(md5, &o);
    // With the flag the MD5 importer runs (this file is a real cube).
    EXPECT_EQ(allowed.status, FCG_OK) << allowed.message;
    EXPECT_EQ(allowed.message.find("known memory-safety bugs"), std::string::npos);
    fcg_object_destroy(allowed.obj);
    o.flags = 0x80;
    EXPECT_EQ(load_file(md5, &o).status, FCG_E_INVALID_ARGUMENT);
}

}  // namespace

// assimp 5.2.5 quotes the rest of the file when a number does not parse;
// the message keeps its start and what went wrong, not megabytes of mesh.
TEST(Validation, UnparsableNumberGivesAShortMessage) {
    TempDir dir;
    std::string stl = "solid s\n";
    for (int i = 0; i < 20000; ++i)
        stl += "facet normal 0 0 0\nouter loop\nvertex np.float64(0.5) np.float64(0.25) np.float64(1)\n"
               "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";
    stl += "endsolid s\n";
    const auto r = load_file(dir.write("numpy.stl", stl));
    EXPECT_EQ(r.status, FCG_E_FORMAT);
    EXPECT_EQ(r.obj, nullptr);
    EXPECT_CONTAINS(r.message, "numpy.stl");
    EXPECT_CONTAINS(r.message, "np.float64(0.5)");
    EXPECT_CONTAINS(r.message, "as a real number");
    EXPECT_LT(r.message.size(), 600u) << r.message;
}

// AC3D's subdivision is not evaluated (each level is 4x the faces: this
// file's nine levels took assimp over 5 GB); the control polygons are the
// polyhedron, and a warning says so.
TEST(Validation, Ac3dSubdivisionIsNotEvaluated) {
    std::FILE *f = std::fopen("/usr/share/assimp/models/AC/sample_subdiv.ac", "rb");
    ASSERT_NE(f, nullptr) << "assimp-testmodels installed? (tools/setup.sh installs it)";
    std::string text;
    for (int c; (c = std::fgetc(f)) != EOF;) text.push_back(static_cast<char>(c));
    std::fclose(f);
    const std::size_t at = text.find("subdiv 6");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 8, "subdiv 9");
    fcg_object *obj = nullptr;
    ASSERT_EQ(fcg_object_load_memory(&obj, text.data(), text.size(), "ac", nullptr), FCG_OK) << fcg_last_error();
    size_t faces = 0;
    fcg_object_face_count(&faces, obj);
    EXPECT_EQ(faces, 14u);  // the control mesh: a 12-sided prism
    EXPECT_CONTAINS(first_warning(obj), "Catmull-Clark subdivision (subdiv 9 at most, in 1 object)");
    fcg_object_destroy(obj);
}

// A closed mesh that libfcg's own steps break says which step: welding (a
// plate thinner than the weld distance), the degenerate-triangle floor, or
// float coordinates far from the origin whose spacing merged corners.
TEST(Validation, ABrokenSurfaceSaysWhichStepBrokeIt) {
    // A 1 x 1 x 1e-9 plate of eight corners: welded (1e-9 of the
    // diagonal) its top meets its bottom; unwelded it loads.
    Mesh plate;
    for (int k = 0; k < 8; ++k)
        plate.vertices.push_back({(k & 1) ? 0.5 : -0.5, (k & 2) ? 0.5 : -0.5, (k & 4) ? 5e-10 : -5e-10});
    plate.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                       {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
    auto r = create(plate);
    EXPECT_EQ(r.status, FCG_E_NON_MANIFOLD);
    EXPECT_CONTAINS(r.message, "welding joined corners closer than");
    EXPECT_CONTAINS(r.message, "needs a smaller weld_tolerance");
    fcg_load_options unwelded;
    fcg_load_options_init(&unwelded, sizeof unwelded);
    unwelded.weld_tolerance = 0;
    r = create(plate, &unwelded);
    EXPECT_EQ(r.status, FCG_OK) << r.message;
    fcg_object_destroy(r.obj);
    // An open mesh with near-duplicate corners is not told to weld less:
    // unwelded it is just as open.
    Mesh open = plate;
    for (auto &v : open.vertices) v[2] = v[2] > 0 ? 0.5 : -0.5;  // a unit cube
    open.triangles.pop_back();
    open.vertices.push_back({0.5, 0.5, 0.5 + 1e-12});  // corner 7 again, welded into it
    open.triangles.back() = {1, 3, 8};
    r = create(open);
    EXPECT_TRUE(r.status == FCG_E_OPEN_MESH || r.status == FCG_E_NON_MANIFOLD) << r.status;
    EXPECT_EQ(r.message.find("weld_tolerance"), std::string::npos) << r.message;
    fcg_load_options o;
    fcg_load_options_init(&o, sizeof o);
    o.weld_tolerance = 0;
    r = create(fcg::shapes::box({1, 1, 1e-12}, {0, 0, 0}), &o);
    EXPECT_EQ(r.status, FCG_E_OPEN_MESH);
    EXPECT_CONTAINS(r.message, "were dropped as degenerate first");
    // Half-unit cube corners 3e7 from the origin: floats there are 2 apart.
    std::string obj;
    for (int k = 0; k < 8; ++k)
        obj += "v " + std::to_string(30000000 + 0.5 * (k & 1)) + " " + std::to_string(0.5 * ((k >> 1) & 1)) + " " +
               std::to_string(0.5 * ((k >> 2) & 1)) + "\n";
    obj += "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
    fcg_object *far = nullptr;
    const fcg_status st = fcg_object_load_memory(&far, obj.data(), obj.size(), "obj", nullptr);
    EXPECT_TRUE(st == FCG_E_NON_MANIFOLD || st == FCG_E_OPEN_MESH) << st << " " << fcg_last_error();
    EXPECT_CONTAINS(std::string(fcg_last_error()), "move the part nearer its file's origin");
    // A sound mesh gets no such words.
    r = create(fcg::shapes::box({1, 1, 1}, {0, 0, 0}));
    EXPECT_EQ(r.status, FCG_OK);
    fcg_object_destroy(r.obj);
}

// A binary STL whose triangle count disagrees with its size: assimp says
// only that it cannot tell the storage; the message adds the arithmetic.
TEST(Validation, BinaryStlOfTheWrongSizeSaysByHowMuch) {
    TempDir dir;
    std::string tri(50, '\0');
    for (const auto &[count, trailing] : {std::pair<uint32_t, size_t>{100, 0}, {12, 1000}, {0, 50}}) {
        std::string stl(80, 'x');
        for (int k = 0; k < 4; ++k) stl.push_back(static_cast<char>((count >> (8 * k)) & 0xFF));
        for (int t = 0; t < 12; ++t) stl += tri;
        stl += std::string(trailing, '\0');
        const auto r = load_file(dir.write("bad.stl", stl));
        EXPECT_EQ(r.status, FCG_E_FORMAT);
        const std::string says = "its header claims " + std::to_string(count) + " triangles (84 + 50 x " +
                                 std::to_string(count) + " = " + std::to_string(84 + 50 * count) +
                                 " bytes) but it holds " + std::to_string(stl.size()) + " bytes";
        EXPECT_CONTAINS(r.message, says);
        fcg_object *obj = nullptr;
        EXPECT_EQ(fcg_object_load_memory(&obj, stl.data(), stl.size(), "stl", nullptr), FCG_E_FORMAT);
        EXPECT_CONTAINS(std::string(fcg_last_error()), says);
    }
}
