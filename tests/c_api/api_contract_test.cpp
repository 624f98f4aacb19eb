// The C API's contract: argument checks, status codes, error text, versions,
// options structs of other sizes, buffers, and threads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <thread>
#include <vector>

#include "test_support.h"

namespace {

TEST(ApiContract, StatusStringsAreNeverNull) {
    const int codes[] = {FCG_OK, FCG_E_INVALID_ARGUMENT, FCG_E_OUT_OF_RANGE, FCG_E_BUFFER_TOO_SMALL,
                         FCG_E_OUT_OF_MEMORY, FCG_E_STRUCT_VERSION, FCG_E_IO, FCG_E_FORMAT, FCG_E_NO_TRIANGLES,
                         FCG_E_NON_FINITE, FCG_E_OPEN_MESH, FCG_E_NON_MANIFOLD, FCG_E_NON_ORIENTABLE,
                         FCG_E_MULTIPLE_BODIES, FCG_E_DEGENERATE, FCG_E_INTERNAL};
    for (int c : codes) {
        ASSERT_NE(fcg_status_string(c), nullptr);
        EXPECT_STRNE(fcg_status_string(c), "unknown status code") << c;
    }
    EXPECT_STREQ(fcg_status_string(12345), "unknown status code");
    EXPECT_STREQ(fcg_status_string(-1), "unknown status code");
}

TEST(ApiContract, PinnedStatusValues) {
    // These numbers are ABI: they must never change (docs/ABI.md).
    EXPECT_EQ(FCG_OK, 0);
    EXPECT_EQ(FCG_E_INVALID_ARGUMENT, 1);
    EXPECT_EQ(FCG_E_OUT_OF_RANGE, 2);
    EXPECT_EQ(FCG_E_BUFFER_TOO_SMALL, 3);
    EXPECT_EQ(FCG_E_OUT_OF_MEMORY, 4);
    EXPECT_EQ(FCG_E_STRUCT_VERSION, 5);
    EXPECT_EQ(FCG_E_IO, 10);
    EXPECT_EQ(FCG_E_FORMAT, 11);
    EXPECT_EQ(FCG_E_NO_TRIANGLES, 12);
    EXPECT_EQ(FCG_E_NON_FINITE, 13);
    EXPECT_EQ(FCG_E_OPEN_MESH, 14);
    EXPECT_EQ(FCG_E_NON_MANIFOLD, 15);
    EXPECT_EQ(FCG_E_NON_ORIENTABLE, 16);
    EXPECT_EQ(FCG_E_MULTIPLE_BODIES, 17);
    EXPECT_EQ(FCG_E_DEGENERATE, 18);
    EXPECT_EQ(FCG_E_INTERNAL, 99);
    EXPECT_EQ(FCG_BODIES_LARGEST, 0);
    EXPECT_EQ(FCG_BODIES_REJECT, 1);
}

TEST(ApiContract, VersionMatchesHeader) {
    EXPECT_STREQ(fcg_version_string(), FCG_VERSION_STRING);
    int a = -1, b = -1, c = -1;
    fcg_version(&a, &b, &c);
    EXPECT_EQ(a, FCG_VERSION_MAJOR);
    EXPECT_EQ(b, FCG_VERSION_MINOR);
    EXPECT_EQ(c, FCG_VERSION_PATCH);
    fcg_version(nullptr, nullptr, nullptr);  // any pointer may be NULL
    EXPECT_EQ(fcg_abi_version(), FCG_ABI_VERSION);
}

TEST(ApiContract, NullArgumentsAreRejectedWithMessages) {
    fcg_object *obj = nullptr;
    EXPECT_EQ(fcg_object_load_file(nullptr, "x.stl", nullptr), FCG_E_INVALID_ARGUMENT);
    EXPECT_EQ(fcg_object_load_file(&obj, nullptr, nullptr), FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_last_error(), "path is NULL");
    EXPECT_EQ(fcg_object_load_memory(&obj, nullptr, 10, "stl", nullptr), FCG_E_INVALID_ARGUMENT);
    EXPECT_EQ(fcg_object_create(&obj, nullptr, 3, nullptr, 1, nullptr), FCG_E_INVALID_ARGUMENT);
    EXPECT_EQ(obj, nullptr);
    size_t n;
    double v[3];
    EXPECT_EQ(fcg_object_face_count(&n, nullptr), FCG_E_INVALID_ARGUMENT);
    EXPECT_EQ(fcg_object_volume(nullptr, nullptr), FCG_E_INVALID_ARGUMENT);
    EXPECT_EQ(fcg_object_center_of_mass(v, nullptr), FCG_E_INVALID_ARGUMENT);
    EXPECT_EQ(fcg_load_options_init(nullptr, sizeof(fcg_load_options)), FCG_E_INVALID_ARGUMENT);
    fcg_object_destroy(nullptr);  // a no-op
    EXPECT_STREQ(fcg_object_last_error(nullptr), "");
    ASSERT_NE(fcg_last_error(), nullptr);
}

TEST(ApiContract, IndicesAndBuffers) {
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::cube(1));
    ASSERT_NE(obj, nullptr);
    EXPECT_STREQ(fcg_object_last_error(obj), "");
    double n[3];
    EXPECT_EQ(fcg_object_face_normal(n, obj, 6), FCG_E_OUT_OF_RANGE);
    EXPECT_CONTAINS(fcg_object_last_error(obj), "face 6 does not exist: the object has 6 faces");
    EXPECT_CONTAINS(fcg_last_error(), "face 6");
    size_t count = 0;
    double pts[12];
    EXPECT_EQ(fcg_object_face_loop(pts, &count, obj, 0, 1, 4), FCG_E_OUT_OF_RANGE);
    EXPECT_EQ(fcg_object_face_loop(pts, &count, obj, 0, 0, 3), FCG_E_BUFFER_TOO_SMALL);
    EXPECT_EQ(count, 4u);
    EXPECT_EQ(fcg_object_face_loop(pts, &count, obj, 0, 0, 4), FCG_OK);
    EXPECT_EQ(fcg_object_face_piece(nullptr, &count, obj, 0, 0, 0), FCG_E_BUFFER_TOO_SMALL);
    EXPECT_EQ(count, 4u);
    uint32_t ids[2];
    EXPECT_EQ(fcg_object_face_triangles(ids, &count, obj, 0, 2), FCG_OK);
    EXPECT_EQ(count, 2u);
    const char *w = nullptr;
    EXPECT_EQ(fcg_object_warning(&w, obj, 0), FCG_E_OUT_OF_RANGE);
    fcg_object_destroy(obj);
}

TEST(ApiContract, ObjectErrorsArePerThread) {
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::cube(1));
    ASSERT_NE(obj, nullptr);
    double n[3];
    ASSERT_EQ(fcg_object_face_normal(n, obj, 42), FCG_E_OUT_OF_RANGE);
    std::string other_obj, other_thread;
    std::thread t([&] {
        other_obj = fcg_object_last_error(obj);
        other_thread = fcg_last_error();
    });
    t.join();
    EXPECT_EQ(other_obj, "");     // that thread made no failing call on obj
    EXPECT_EQ(other_thread, "");  // nor any failing call at all
    EXPECT_CONTAINS(fcg_object_last_error(obj), "face 42");
    fcg_object_destroy(obj);
}

// An "older program": its options struct ends after `bodies`.
struct OldLoadOptions {
    uint32_t struct_size;
    uint32_t bodies;
};

fcg::shapes::Mesh two_cubes() {
    auto m = fcg::shapes::cube(1);
    auto b = fcg::shapes::box({1, 1, 1}, {5, 0, 0});
    const uint32_t off = static_cast<uint32_t>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
    for (auto t : b.triangles) m.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
    return m;
}

TEST(ApiContract, SmallerOptionsStructGetsDefaultsForTheRest) {
    static_assert(offsetof(fcg_load_options, weld_tolerance) == sizeof(OldLoadOptions), "layout");
    OldLoadOptions old;
    std::memset(&old, 0xAB, sizeof old);
    ASSERT_EQ(fcg_load_options_init(reinterpret_cast<fcg_load_options *>(&old), sizeof old), FCG_OK);
    EXPECT_EQ(old.struct_size, sizeof old);
    EXPECT_EQ(old.bodies, static_cast<uint32_t>(FCG_BODIES_LARGEST));
    old.bodies = FCG_BODIES_REJECT;
    fcg_status st;
    fcg_object *obj = fcg::test::from_mesh(two_cubes(), &st, reinterpret_cast<const fcg_load_options *>(&old));
    EXPECT_EQ(st, FCG_E_MULTIPLE_BODIES);  // the field it has is honoured
    EXPECT_EQ(obj, nullptr);
    old.bodies = FCG_BODIES_LARGEST;
    obj = fcg::test::from_mesh(fcg::shapes::cube(1), &st, reinterpret_cast<const fcg_load_options *>(&old));
    EXPECT_EQ(st, FCG_OK) << fcg_last_error();  // and the rest are defaults
    size_t nf = 0;
    fcg_object_face_count(&nf, obj);
    EXPECT_EQ(nf, 6u);
    fcg_object_destroy(obj);
}

struct NewerLoadOptions {
    fcg_load_options known;
    double future_field;
};

TEST(ApiContract, LargerOptionsStructNeedsZeroTail) {
    NewerLoadOptions o;
    std::memset(&o, 0xAB, sizeof o);
    ASSERT_EQ(fcg_load_options_init(&o.known, sizeof o), FCG_OK);
    EXPECT_EQ(o.known.struct_size, sizeof o);
    EXPECT_EQ(o.future_field, 0.0);  // init zeroes what it does not know
    fcg_status st;
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::cube(1), &st, &o.known);
    EXPECT_EQ(st, FCG_OK) << fcg_last_error();
    fcg_object_destroy(obj);
    o.future_field = 1.0;
    obj = fcg::test::from_mesh(fcg::shapes::cube(1), &st, &o.known);
    EXPECT_EQ(st, FCG_E_STRUCT_VERSION);
    EXPECT_CONTAINS(fcg_last_error(), "newer libfcg");
    EXPECT_EQ(obj, nullptr);
}

TEST(ApiContract, ZeroStructSizeAndBadOptionValues) {
    fcg_load_options o;
    std::memset(&o, 0, sizeof o);
    fcg_status st;
    fcg::test::from_mesh(fcg::shapes::cube(1), &st, &o);
    EXPECT_EQ(st, FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_last_error(), "_init()");
    fcg_load_options_init(&o, sizeof o);
    o.coplanar_angle_rad = std::nan("");
    fcg::test::from_mesh(fcg::shapes::cube(1), &st, &o);
    EXPECT_EQ(st, FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_last_error(), "coplanar_angle_rad");
    fcg_load_options_init(&o, sizeof o);
    o.bodies = 7;
    fcg::test::from_mesh(fcg::shapes::cube(1), &st, &o);
    EXPECT_EQ(st, FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_last_error(), "bodies");
}

TEST(ApiContract, ReportFillsOnlyWhatTheCallerSized) {
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::cube(1));
    unsigned char buf[sizeof(fcg_mesh_report) + 8];
    std::memset(buf, 0xCD, sizeof buf);
    fcg_mesh_report *r = reinterpret_cast<fcg_mesh_report *>(buf);
    r->struct_size = offsetof(fcg_mesh_report, vertices);
    ASSERT_EQ(fcg_object_report(r, obj), FCG_OK);
    EXPECT_EQ(r->bodies_found, 1u);
    EXPECT_EQ(r->input_triangles, 12u);
    EXPECT_EQ(buf[offsetof(fcg_mesh_report, vertices)], 0xCD);  // untouched beyond its size
    r->struct_size = 0;
    EXPECT_EQ(fcg_object_report(r, obj), FCG_E_INVALID_ARGUMENT);
    fcg_object_destroy(obj);
}

TEST(ApiContract, LoadFromMemory) {
    fcg::test::TempDir dir;
    fcg::shapes::write_stl_binary(fcg::shapes::cube(2), dir.path("c.stl"));
    std::FILE *f = std::fopen(dir.path("c.stl").c_str(), "rb");
    std::vector<char> data(100000);
    data.resize(std::fread(data.data(), 1, data.size(), f));
    std::fclose(f);
    fcg_object *obj = nullptr;
    ASSERT_EQ(fcg_object_load_memory(&obj, data.data(), data.size(), "stl", nullptr), FCG_OK) << fcg_last_error();
    double v = 0;
    fcg_object_volume(&v, obj);
    EXPECT_NEAR(v, 8.0, 1e-6);
    fcg_object_destroy(obj);
    const char junk[] = "\x01\x02 definitely not a mesh";
    EXPECT_EQ(fcg_object_load_memory(&obj, junk, sizeof junk, nullptr, nullptr), FCG_E_FORMAT);
    EXPECT_EQ(fcg_object_load_memory(&obj, junk, 0, "stl", nullptr), FCG_E_FORMAT);
    EXPECT_CONTAINS(fcg_last_error(), "empty");
}

TEST(ApiContract, ConcurrentLoadsGiveIdenticalResults) {
    fcg::test::TempDir dir;
    fcg::shapes::write_obj(fcg::shapes::rhombicuboctahedron(1.3), dir.path("r.obj"));
    const std::string path = dir.path("r.obj");
    auto summary = [&] {
        fcg_object *obj = nullptr;
        if (fcg_object_load_file(&obj, path.c_str(), nullptr) != FCG_OK) return std::vector<double>{};
        std::vector<double> s;
        size_t nf = 0;
        fcg_object_face_count(&nf, obj);
        double v, c[3];
        fcg_object_volume(&v, obj);
        fcg_object_center_of_mass(c, obj);
        s = {static_cast<double>(nf), v, c[0], c[1], c[2]};
        for (size_t f = 0; f < nf; ++f) {
            double n[3];
            fcg_object_face_normal(n, obj, f);
            s.insert(s.end(), n, n + 3);
        }
        fcg_object_destroy(obj);
        return s;
    };
    const auto reference = summary();
    ASSERT_FALSE(reference.empty());
    std::vector<std::vector<double>> results(4);
    std::vector<std::thread> threads;
    for (int i = 0; i < 4; ++i)
        threads.emplace_back([&, i] {
            for (int k = 0; k < 5; ++k) results[i] = summary();
        });
    for (auto &t : threads) t.join();
    for (const auto &r : results) EXPECT_EQ(r, reference);  // bit-identical
}

}  // namespace
