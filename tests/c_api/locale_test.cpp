// Under a locale with a decimal comma (a host program that called
// setlocale(LC_ALL, "")), the library reads and reports numbers as in "C".
#include <gtest/gtest.h>

#include <array>
#include <cerrno>
#include <clocale>
#include <cstring>
#include <string>
#include <utility>

#include "test_support.h"

namespace {

// A cube of edge 0.5 at the origin (volume 0.125), in the formats whose
// assimp importers read numbers with strtod.
const std::array<std::array<int, 3>, 8> kCorners = {
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
const std::array<std::array<int, 3>, 12> kTriangles = {{{0, 2, 1},
                                                        {0, 3, 2},
                                                        {4, 5, 6},
                                                        {4, 6, 7},
                                                        {0, 1, 5},
                                                        {0, 5, 4},
                                                        {1, 2, 6},
                                                        {1, 6, 5},
                                                        {2, 3, 7},
                                                        {2, 7, 6},
                                                        {3, 0, 4},
                                                        {3, 4, 7}}};

const char *coordinate(int c) { return c ? "0.5" : "0"; }

std::string amf_cube() {
    std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<amf unit=\"millimeter\">\n"
                    "<object id=\"0\"><mesh><vertices>\n";
    for (const auto &v : kCorners)
        s += std::string("<vertex><coordinates><x>") + coordinate(v[0]) + "</x><y>" + coordinate(v[1]) + "</y><z>" +
             coordinate(v[2]) + "</z></coordinates></vertex>\n";
    s += "</vertices><volume>\n";
    for (const auto &t : kTriangles)
        s += "<triangle><v1>" + std::to_string(t[0]) + "</v1><v2>" + std::to_string(t[1]) + "</v2><v3>" +
             std::to_string(t[2]) + "</v3></triangle>\n";
    return s + "</volume></mesh></object></amf>\n";
}

std::string x3d_cube() {
    std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<X3D profile=\"Interchange\" version=\"3.2\">"
                    "<Scene><Shape><IndexedFaceSet solid=\"true\" coordIndex=\"";
    for (const auto &t : kTriangles)
        s += std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + " -1 ";
    s += "\"><Coordinate point=\"";
    for (const auto &v : kCorners)
        s += std::string(coordinate(v[0])) + " " + coordinate(v[1]) + " " + coordinate(v[2]) + " ";
    return s + "\"/></IndexedFaceSet></Shape></Scene></X3D>\n";
}

double loaded_volume(const std::string &data, const char *hint) {
    fcg_object *obj = nullptr;
    const fcg_status st = fcg_object_load_memory(&obj, data.data(), data.size(), hint, nullptr);
    EXPECT_EQ(st, FCG_OK) << hint << ": " << fcg_last_error();
    double volume = -1;
    if (obj) fcg_object_volume(&volume, obj);
    fcg_object_destroy(obj);
    return volume;
}

const std::pair<const char *, std::string> kMeshes[] = {{"amf", amf_cube()}, {"x3d", x3d_cube()}};

TEST(Locale, MeshesLoadTheSameUnderADecimalComma) {
    for (const auto &[hint, data] : kMeshes) EXPECT_DOUBLE_EQ(loaded_volume(data, hint), 0.125) << hint << ", C locale";
    const fcg::test::CommaLocale comma;
    ASSERT_EQ(comma.error(), "");
    for (const auto &[hint, data] : kMeshes)
        EXPECT_DOUBLE_EQ(loaded_volume(data, hint), 0.125) << hint << ", under a decimal comma";
    EXPECT_STREQ(std::localeconv()->decimal_point, ",") << "the caller's locale changed";
}

// When no thread can start for the import, it runs on the calling thread: in
// the "C" locale too, and the thread has its own locale back afterwards.
TEST(Locale, MeshesLoadTheSameUnderADecimalCommaWithoutAThreadToSpare) {
    const fcg::test::CommaLocale comma;
    ASSERT_EQ(comma.error(), "");
    fcg::test::ThreadCap cap;
    const std::string report = fcg::test::in_child_with_few_threads(0, cap, [] {
        std::string r;
        for (const auto &[hint, data] : kMeshes)
            r += std::string(hint) + (loaded_volume(data, hint) == 0.125 ? " 0.125, " : " wrong volume, ");
        return r + "decimal point " + std::localeconv()->decimal_point;
    });
    ASSERT_EQ(cap.failure, "");
    EXPECT_EQ(cap.started, 0);
    EXPECT_EQ(report, "amf 0.125, x3d 0.125, decimal point ,");
}

// The formats refused as risky are refused in a Turkish locale too, whose
// tolower('I') is not 'i' (".IFC" and ".IRR" loaded there), and a file that
// cannot be opened is reported in English, the C locale's strerror, under a
// locale whose own is German.
TEST(Locale, RiskyFormatsAndFileErrorsDoNotFollowTheLocale) {
    std::string obj = "";
    for (const auto &v : kCorners)
        obj += std::string("v ") + coordinate(v[0]) + " " + coordinate(v[1]) + " " + coordinate(v[2]) + "\n";
    for (const auto &t : kTriangles)
        obj += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
    const fcg::test::TempDir dir;
    {
        const fcg::test::CommaLocale turkish("tr_TR.UTF-8", "tr_TR");
        ASSERT_EQ(turkish.error(), "");
        for (const char *ext : {"IFC", "IRR", "IRRMESH", "Ifc", "ifc"}) {
            fcg_object *o = nullptr;
            EXPECT_EQ(fcg_object_load_memory(&o, obj.data(), obj.size(), ext, nullptr), FCG_E_FORMAT) << ext;
            EXPECT_CONTAINS(fcg_last_error(), "known memory-safety bugs");
            fcg_object_destroy(o);
            o = nullptr;
            EXPECT_EQ(fcg_object_load_file(&o, dir.write(std::string("cube.") + ext, obj).c_str(), nullptr), FCG_E_FORMAT)
                << ext;
            EXPECT_CONTAINS(fcg_last_error(), "known memory-safety bugs");
            fcg_object_destroy(o);
        }
    }
    {
        const fcg::test::CommaLocale german;
        ASSERT_EQ(german.error(), "");
        // Else this test could not fail: the locale must say it in German.
        ASSERT_STRNE(std::strerror(ENOENT), "No such file or directory")
            << "de_DE.UTF-8 has no German messages (the Debian package libc-l10n: tools/setup.sh installs it)";
        fcg_object *o = nullptr;
        EXPECT_EQ(fcg_object_load_file(&o, dir.path("missing.obj").c_str(), nullptr), FCG_E_IO);
        EXPECT_CONTAINS(fcg_last_error(), "missing.obj': No such file or directory");
        EXPECT_EQ(o, nullptr);
    }
}

// Numbers in messages are C numbers under a decimal comma, in the C and in
// the C++ global locale (std::to_string and ostringstream follow them), and
// small values keep their digits (std::to_string(-1e-9) is "-0.000000").
TEST(Locale, MessagesShowNumbersAsInC) {
    const fcg::test::CommaLocale comma;
    ASSERT_EQ(comma.error(), "");
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::cube(1));
    ASSERT_NE(obj, nullptr) << fcg_last_error();

    fcg_load_options lo;
    fcg_load_options_init(&lo, sizeof lo);
    lo.weld_tolerance = -1e-9;
    fcg_status st;
    EXPECT_EQ(fcg::test::from_mesh(fcg::shapes::cube(1), &st, &lo), nullptr);
    EXPECT_EQ(st, FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_last_error(), "got -1e-09");

    fcg_plan_options po;
    fcg_plan_options_init(&po, sizeof po);
    po.mu = -1234.5;
    fcg_plan_result *r = nullptr;
    EXPECT_EQ(fcg_plan_grasps(&r, obj, &po), FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_last_error(), "(got -1234.5)");

    fcg_score_options so;
    fcg_score_options_init(&so, sizeof so);
    so.mu = 0.5;
    so.torque_scale = -1234.5;
    fcg_contact_score cs{};
    cs.struct_size = sizeof cs;
    const double points[12] = {0.5, 0.5, 0, 0.5, 0.5, 1, 0, 0.5, 0.5, 1, 0.5, 0.5};
    const double normals[12] = {0, 0, 1, 0, 0, -1, 1, 0, 0, -1, 0, 0};
    EXPECT_EQ(fcg_score_contacts(&cs, points, normals, &so), FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_last_error(), "(got -1234.5)");

    so.torque_scale = 1;
    const double off[12] = {0, 0, -0.75, 0, 0, 0.5, -0.5, 0, 0, 0.5, 0, 0};  // the cube is [-0.5, 0.5]^3
    EXPECT_EQ(fcg_score_contacts_on_object(&cs, nullptr, obj, off, &so), FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_object_last_error(obj), "point 0 is 0.25 from the object's surface");
    EXPECT_CONTAINS(fcg_object_last_error(obj), "within 0.00173205081");
    fcg_object_destroy(obj);
}

}  // namespace
