// Coordinates as the file holds them, whatever the importer: assimp 5.2.5
// mirrors z in DirectX .x files, turns DXF and 3DS scenes by 90 degrees
// about x, and libfcg undoes both (mesh/importer_frames.h). A box written
// here as .x and .dxf comes back with the box's bounds and centroid; the
// 3DS sample of assimp-testmodels comes back as its XGL export does.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "test_support.h"

namespace {

using fcg::test::TempDir;

// A 2 x 3 x 1 box from (5, -1, 2): nothing in it is symmetric under the
// importers' turns and mirrors.
const std::array<std::array<double, 3>, 8> kBox = {{{5, -1, 2}, {7, -1, 2}, {7, 2, 2}, {5, 2, 2},
                                                    {5, -1, 3}, {7, -1, 3}, {7, 2, 3}, {5, 2, 3}}};
const int kTris[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                          {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};

std::string num(double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", x);
    return b;
}

std::string box_x() {
    std::string s = "xof 0303txt 0032\nMesh box {\n 8;\n";
    for (size_t i = 0; i < kBox.size(); ++i)
        s += " " + num(kBox[i][0]) + ";" + num(kBox[i][1]) + ";" + num(kBox[i][2]) + ";" + (i + 1 < kBox.size() ? ",\n" : ";\n");
    s += " 12;\n";
    for (int t = 0; t < 12; ++t)
        s += " 3;" + std::to_string(kTris[t][0]) + "," + std::to_string(kTris[t][1]) + "," +
             std::to_string(kTris[t][2]) + ";" + (t < 11 ? ",\n" : ";\n");
    return s + "}\n";
}

std::string box_dxf() {
    std::string s = "0\nSECTION\n2\nENTITIES\n";
    for (const auto &t : kTris) {
        s += "0\n3DFACE\n8\n0\n";
        const int corner[4] = {t[0], t[1], t[2], t[2]};  // a triangle repeats its last corner
        for (int k = 0; k < 4; ++k)
            for (int a = 0; a < 3; ++a) s += std::to_string(a + 1) + std::to_string(k) + "\n" + num(kBox[corner[k]][a]) + "\n";
    }
    return s + "0\nENDSEC\n0\nEOF\n";
}

struct Seen {
    double lo[3], hi[3], com[3];
    size_t faces;
};

Seen seen(fcg_object *obj) {
    Seen s{};
    fcg_object_bounds(s.lo, s.hi, obj);
    fcg_object_center_of_mass(s.com, obj);
    fcg_object_face_count(&s.faces, obj);
    return s;
}

void expect_the_box(fcg_object *obj, const std::string &what) {
    ASSERT_NE(obj, nullptr) << what;
    const Seen s = seen(obj);
    const double lo[3] = {5, -1, 2}, hi[3] = {7, 2, 3}, com[3] = {6, 0.5, 2.5};
    EXPECT_EQ(s.faces, 6u) << what;
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(s.lo[a], lo[a], 1e-6) << what << " axis " << a;
        EXPECT_NEAR(s.hi[a], hi[a], 1e-6) << what << " axis " << a;
        EXPECT_NEAR(s.com[a], com[a], 1e-6) << what << " axis " << a;
    }
}

TEST(FileFrames, DirectXAndDxfKeepTheFilesCoordinates) {
    TempDir dir;
    for (const auto &[ext, text] : {std::pair<std::string, std::string>{"x", box_x()}, {"dxf", box_dxf()}}) {
        fcg_object *obj = nullptr;
        const std::string path = dir.write("box." + ext, text);
        ASSERT_EQ(fcg_object_load_file(&obj, path.c_str(), nullptr), FCG_OK) << ext << ": " << fcg_last_error();
        expect_the_box(obj, ext + " file");
        fcg_object_destroy(obj);
        obj = nullptr;
        ASSERT_EQ(fcg_object_load_memory(&obj, text.data(), text.size(), ext.c_str(), nullptr), FCG_OK)
            << ext << ": " << fcg_last_error();
        expect_the_box(obj, ext + " buffer");
        fcg_object_destroy(obj);
    }
}

// The same scene exported by its authors as 3DS and as XGL (whose importer
// changes nothing): the same body, where the 3DS file's own vertex data puts
// it (y from 115.3 to 615.3, z from -267.8 to 232.2), not turned.
TEST(FileFrames, ThreeDsMatchesItsXglExport) {
    const std::string models = "/usr/share/assimp/models/";
    fcg_object *a = nullptr, *b = nullptr;
    ASSERT_EQ(fcg_object_load_file(&a, (models + "3DS/cubes_with_alpha.3DS").c_str(), nullptr), FCG_OK)
        << fcg_last_error() << " (assimp-testmodels installed? tools/setup.sh installs it)";
    ASSERT_EQ(fcg_object_load_file(&b, (models + "XGL/cubes_with_alpha.zgl").c_str(), nullptr), FCG_OK)
        << fcg_last_error();
    const Seen s = seen(a), t = seen(b);
    EXPECT_EQ(s.faces, t.faces);
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(s.lo[k], t.lo[k], 1e-3) << k;
        EXPECT_NEAR(s.hi[k], t.hi[k], 1e-3) << k;
        EXPECT_NEAR(s.com[k], t.com[k], 1e-3) << k;
    }
    EXPECT_NEAR(s.lo[1], 115.341, 1e-3);
    EXPECT_NEAR(s.lo[2], -267.823, 1e-3);
    fcg_object_destroy(a);
    fcg_object_destroy(b);
}

}  // namespace

namespace {

// FBX keeps the file's numbers; the unit it declares (UnitScaleFactor, in
// centimetres) is named, as COLLADA's <unit> is.
TEST(FileFrames, FbxUnitIsNamed) {
    fcg_object *obj = nullptr;
    ASSERT_EQ(fcg_object_load_file(&obj, "/usr/share/assimp/models/FBX/box.fbx", nullptr), FCG_OK)
        << fcg_last_error() << " (assimp-testmodels installed? tools/setup.sh installs it)";
    std::string all;
    for (const std::string &w : fcg::test::warnings_of(obj)) all += w + "\n";
    EXPECT_NE(all.find("the FBX file declares a unit of 100 cm; coordinates are kept in the file's units "
                       "(multiply by 1 for metres)"),
              std::string::npos)
        << all;
    fcg_object_destroy(obj);
}

// A part stored in floats far from its file's origin is rounded by much of its
// size: the load says so (an audit saw Q move 9% at 10,000 sizes, 66% at a
// million, with nothing said); near the origin nothing is said.
TEST(FileFrames, AFloatPartFarFromItsOriginIsWarnedAbout) {
    auto warnings_at = [](double offset) {
        std::string obj;
        for (int i = 0; i < 8; ++i)
            obj += "v " + num(offset + (i & 1 ? 1.3 : 0)) + " " + num(i & 2 ? 0.7 : 0) + " " + num(i & 4 ? 0.45 : 0) + "\n";
        obj += "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
        fcg_object *o = nullptr;
        EXPECT_EQ(fcg_object_load_memory(&o, obj.data(), obj.size(), "obj", nullptr), FCG_OK) << fcg_last_error();
        std::string all;
        for (const std::string &w : fcg::test::warnings_of(o)) all += w + "\n";
        fcg_object_destroy(o);
        return all;
    };
    const std::string far = warnings_at(5000.3);
    EXPECT_NE(far.find("the part lies about 3.2e+03 times its size from its file's origin"), std::string::npos) << far;
    EXPECT_NE(far.find("move it nearer its file's origin"), std::string::npos) << far;
    EXPECT_EQ(warnings_at(0.3).find("times its size"), std::string::npos);
    EXPECT_EQ(warnings_at(1000.3).find("times its size"), std::string::npos);  // 660 sizes: within the promise
}

}  // namespace
