// The C API's contract: argument checks, status codes, error text, versions,
// options structs of other sizes, buffers, and threads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "test_support.h"

namespace {

// Four contacts on the faces of the unit cube about the origin, inward
// normals: force closure with mu 0.5.
const double kPoints[12] = {0, 0, 0.5, 0, 0, -0.5, 0.5, 0, 0, -0.5, 0.1, 0};
const double kNormals[12] = {0, 0, -1, 0, 0, 1, -1, 0, 0, 1, 0, 0};

fcg_plan_options plan_options(double mu) {
    fcg_plan_options o;
    fcg_plan_options_init(&o, sizeof o);
    o.mu = mu;
    return o;
}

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
    EXPECT_EQ(FCG_LOAD_ALLOW_RISKY_FORMATS, 1u);
    EXPECT_EQ(FCG_LOAD_FIT_FACE_PLANES, 2u);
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

// glibc gives a joined thread's std::thread::id (its pthread_t) to the next
// thread it starts, so a handle's per-thread error slots must be keyed by
// something never reused: the second thread here never failed on obj.
TEST(ApiContract, ALaterThreadDoesNotInheritAnEndedThreadsError) {
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::cube(1));
    ASSERT_NE(obj, nullptr);
    std::string first, second_obj = "unset", second_thread = "unset";
    std::thread([&] {
        double area;
        if (fcg_object_face_area(&area, obj, 12345) != FCG_E_OUT_OF_RANGE) return;
        first = fcg_object_last_error(obj);
    }).join();
    std::thread([&] {
        second_obj = fcg_object_last_error(obj);
        second_thread = fcg_last_error();
    }).join();
    EXPECT_CONTAINS(first, "face 12345");
    EXPECT_EQ(second_obj, "");
    EXPECT_EQ(second_thread, "");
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

// Old callers of the planning and scoring API: an older program's options
// struct ends earlier (here: before the fields added last), and the bytes after
// it belong to that program, not to libfcg: they are filled with 0xFF, which
// read as options would be garbage (a NaN time budget, a huge face-set cap).
std::vector<fcg_grasp> plan_all(const fcg_object *obj, const fcg_plan_options *o) {
    fcg_plan_result *r = nullptr;
    if (fcg_plan_grasps(&r, obj, o) != FCG_OK) return {};
    const auto out = fcg::test::grasps_of(r);
    fcg_plan_result_destroy(r);
    return out;
}

// An options struct that ends at old_size, the rest of its bytes 0xFF,
// plans exactly as a full one with the same settings.
void expect_old_plan_options_plan_the_same(size_t old_size) {
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::cube(2));
    ASSERT_NE(obj, nullptr);
    fcg_plan_options full;
    ASSERT_EQ(fcg_plan_options_init(&full, sizeof full), FCG_OK);
    full.mu = 0.3;
    const auto want = plan_all(obj, &full);
    ASSERT_FALSE(want.empty());

    alignas(fcg_plan_options) unsigned char buf[sizeof(fcg_plan_options)];
    std::memset(buf, 0xFF, sizeof buf);
    auto *old = reinterpret_cast<fcg_plan_options *>(buf);
    ASSERT_EQ(fcg_plan_options_init(old, old_size), FCG_OK);
    EXPECT_EQ(old->struct_size, old_size);
    EXPECT_EQ(buf[old_size], 0xFF);  // init wrote nothing past the caller's size
    old->mu = 0.3;
    fcg::test::expect_same_grasps(plan_all(obj, old), want);
    fcg_object_destroy(obj);
}

TEST(ApiContract, OlderPlanOptionsGetDefaultsForTheRest) {
    expect_old_plan_options_plan_the_same(offsetof(fcg_plan_options, time_budget_s));
}

// A caller built before the progress fields: its bytes after max_face_sets
// would be a wild function pointer if they were read.
TEST(ApiContract, PlanOptionsWithoutProgressFieldsNeverCallBack) {
    expect_old_plan_options_plan_the_same(offsetof(fcg_plan_options, progress));
}

TEST(ApiContract, NewerPlanOptionsNeedZeroTail) {
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::cube(2));
    struct Newer {
        fcg_plan_options known;
        uint64_t future_field;
    } o;
    std::memset(&o, 0xAB, sizeof o);
    ASSERT_EQ(fcg_plan_options_init(&o.known, sizeof o), FCG_OK);
    EXPECT_EQ(o.future_field, 0u);
    o.known.mu = 0.3;
    EXPECT_FALSE(plan_all(obj, &o.known).empty()) << fcg_last_error();
    o.future_field = 1;
    fcg_plan_result *r = nullptr;
    EXPECT_EQ(fcg_plan_grasps(&r, obj, &o.known), FCG_E_STRUCT_VERSION);
    EXPECT_EQ(r, nullptr);
    EXPECT_CONTAINS(fcg_last_error(), "newer libfcg");
    fcg_object_destroy(obj);
}

TEST(ApiContract, OlderAndNewerScoreOptions) {
    fcg_score_options full;
    fcg_score_options_init(&full, sizeof full);
    full.mu = 0.5;
    fcg_contact_score want{}, got{};
    want.struct_size = got.struct_size = sizeof want;
    ASSERT_EQ(fcg_score_contacts(&want, kPoints, kNormals, &full), FCG_OK) << fcg_last_error();

    // An older caller without torque_scale: the default (1) is used.
    const size_t old_size = offsetof(fcg_score_options, torque_scale);
    alignas(fcg_score_options) unsigned char buf[sizeof(fcg_score_options)];
    std::memset(buf, 0xFF, sizeof buf);
    auto *old = reinterpret_cast<fcg_score_options *>(buf);
    ASSERT_EQ(fcg_score_options_init(old, old_size), FCG_OK);
    old->mu = 0.5;
    ASSERT_EQ(fcg_score_contacts(&got, kPoints, kNormals, old), FCG_OK) << fcg_last_error();
    EXPECT_EQ(got.torque_scale, 1.0);
    EXPECT_EQ(std::memcmp(&got, &want, sizeof got), 0);

    struct Newer {
        fcg_score_options known;
        double future_field;
    } n;
    ASSERT_EQ(fcg_score_options_init(&n.known, sizeof n), FCG_OK);
    n.known.mu = 0.5;
    n.future_field = 2.0;
    EXPECT_EQ(fcg_score_contacts(&got, kPoints, kNormals, &n.known), FCG_E_STRUCT_VERSION);
    EXPECT_CONTAINS(fcg_last_error(), "newer libfcg");
}

TEST(ApiContract, OlderOutputStructsAreFilledOnlyAsFarAsTheyGo) {
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::cube(2));
    fcg_plan_options o;
    fcg_plan_options_init(&o, sizeof o);
    o.mu = 0.3;
    fcg_plan_result *r = nullptr;
    ASSERT_EQ(fcg_plan_grasps(&r, obj, &o), FCG_OK);
    fcg_grasp full;
    std::memset(&full, 0, sizeof full);
    full.struct_size = sizeof full;
    ASSERT_EQ(fcg_plan_result_grasp(&full, r, 0), FCG_OK);
    // A caller from before epsilon and regulus_offset existed.
    alignas(fcg_grasp) unsigned char gbuf[sizeof(fcg_grasp)];
    std::memset(gbuf, 0xCD, sizeof gbuf);
    const size_t gsize = offsetof(fcg_grasp, epsilon);
    reinterpret_cast<fcg_grasp *>(gbuf)->struct_size = static_cast<uint32_t>(gsize);
    ASSERT_EQ(fcg_plan_result_grasp(reinterpret_cast<fcg_grasp *>(gbuf), r, 0), FCG_OK);
    EXPECT_EQ(std::memcmp(gbuf + 4, reinterpret_cast<const unsigned char *>(&full) + 4, gsize - 4), 0);
    for (size_t i = gsize; i < sizeof gbuf; ++i) ASSERT_EQ(gbuf[i], 0xCD) << "byte " << i << " written";
    // A caller from before faces_excluded was appended to the statistics.
    alignas(fcg_plan_stats) unsigned char sbuf[sizeof(fcg_plan_stats)];
    std::memset(sbuf, 0xCD, sizeof sbuf);
    const size_t ssize = offsetof(fcg_plan_stats, faces_excluded);
    reinterpret_cast<fcg_plan_stats *>(sbuf)->struct_size = static_cast<uint32_t>(ssize);
    ASSERT_EQ(fcg_plan_result_stats(reinterpret_cast<fcg_plan_stats *>(sbuf), r), FCG_OK);
    EXPECT_EQ(reinterpret_cast<fcg_plan_stats *>(sbuf)->face_sets_total, 15u);
    for (size_t i = ssize; i < sizeof sbuf; ++i) ASSERT_EQ(sbuf[i], 0xCD) << "byte " << i << " written";
    fcg_plan_result_destroy(r);
    fcg_object_destroy(obj);
}

// A newer caller's output struct: what this library does not know is zeroed
// (as _init() zeroes the unknown tail of options), so the caller never reads
// stale bytes as fields; a struct_size above 0xFFFF is refused, and nothing
// is written then.
template <class Out, class Fill>
void expect_newer_output_struct_zeroed(Fill fill) {
    alignas(Out) unsigned char buf[sizeof(Out) + 24];
    std::memset(buf, 0xCD, sizeof buf);
    reinterpret_cast<Out *>(buf)->struct_size = sizeof(Out) + 16;
    ASSERT_EQ(fill(reinterpret_cast<Out *>(buf)), FCG_OK) << fcg_last_error();
    EXPECT_EQ(reinterpret_cast<Out *>(buf)->struct_size, sizeof(Out) + 16);
    for (size_t i = sizeof(Out); i < sizeof(Out) + 16; ++i) EXPECT_EQ(buf[i], 0) << "byte " << i;
    for (size_t i = sizeof(Out) + 16; i < sizeof buf; ++i) EXPECT_EQ(buf[i], 0xCD) << "byte " << i << " written";
    std::memset(buf, 0xCD, sizeof buf);
    reinterpret_cast<Out *>(buf)->struct_size = 0x10000;
    EXPECT_EQ(fill(reinterpret_cast<Out *>(buf)), FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_last_error(), "struct_size is 65536: set it to sizeof the struct");
    for (size_t i = sizeof(uint32_t); i < sizeof buf; ++i) ASSERT_EQ(buf[i], 0xCD) << "byte " << i << " written";
}

TEST(ApiContract, NewerOutputStructsGetTheirUnknownTailZeroed) {
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::cube(2));
    ASSERT_NE(obj, nullptr);
    const fcg_plan_options o = plan_options(0.3);
    fcg_plan_result *r = nullptr;
    ASSERT_EQ(fcg_plan_grasps(&r, obj, &o), FCG_OK);
    expect_newer_output_struct_zeroed<fcg_grasp>([&](fcg_grasp *g) { return fcg_plan_result_grasp(g, r, 0); });
    expect_newer_output_struct_zeroed<fcg_plan_stats>([&](fcg_plan_stats *s) { return fcg_plan_result_stats(s, r); });
    expect_newer_output_struct_zeroed<fcg_mesh_report>([&](fcg_mesh_report *m) { return fcg_object_report(m, obj); });
    const double pts[12] = {0, 0, 1, 0, 0, -1, 1, 0, 0, -1, 0.2, 0};
    fcg_score_options so;
    fcg_score_options_init(&so, sizeof so);
    so.mu = 0.5;
    expect_newer_output_struct_zeroed<fcg_contact_score>(
        [&](fcg_contact_score *c) { return fcg_score_contacts_on_object(c, nullptr, obj, pts, &so); });
    fcg_plan_result_destroy(r);
    fcg_object_destroy(obj);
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

// A struct_size above 0xFFFF is an uninitialised field, not a struct from a
// newer libfcg: refused before any byte past the known struct is read (it
// used to scan up to 4 GiB for a non-zero byte). 0xFFFF itself, with a zero
// tail, is a newer struct.
TEST(ApiContract, ImplausibleOptionsStructSizeIsRefused) {
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::cube(1));
    ASSERT_NE(obj, nullptr);
    std::vector<unsigned char> buf(0x10000, 0);  // all of it readable, and zero
    auto *lo = reinterpret_cast<fcg_load_options *>(buf.data());
    auto *po = reinterpret_cast<fcg_plan_options *>(buf.data());
    auto *so = reinterpret_cast<fcg_score_options *>(buf.data());
    fcg_contact_score cs{};
    cs.struct_size = sizeof cs;
    fcg_plan_result *r = nullptr;
    fcg_status st;
    for (uint32_t size : {0xFFFFu, 0x10000u, 0xFFFFFFFFu}) {
        SCOPED_TRACE(size);
        const fcg_status want = size == 0xFFFF ? FCG_OK : FCG_E_INVALID_ARGUMENT;
        ASSERT_EQ(fcg_load_options_init(lo, 0xFFFF), FCG_OK);
        lo->struct_size = size;
        fcg_object_destroy(fcg::test::from_mesh(fcg::shapes::cube(1), &st, lo));
        EXPECT_EQ(st, want);
        auto says_why = [&](const std::string &name) {
            if (want != FCG_OK) {
                EXPECT_CONTAINS(fcg_last_error(), name + ".struct_size is " + std::to_string(size) +
                                                      ": fill the struct with its _init() function first");
            }
        };
        says_why("fcg_load_options");
        ASSERT_EQ(fcg_plan_options_init(po, 0xFFFF), FCG_OK);
        po->mu = 0.3;
        po->struct_size = size;
        EXPECT_EQ(fcg_plan_grasps(&r, obj, po), want);
        fcg_plan_result_destroy(r);
        says_why("fcg_plan_options");
        ASSERT_EQ(fcg_score_options_init(so, 0xFFFF), FCG_OK);
        so->mu = 0.5;
        so->struct_size = size;
        EXPECT_EQ(fcg_score_contacts(&cs, kPoints, kNormals, so), want);
        says_why("fcg_score_options");
    }
    fcg_object_destroy(obj);
}

// 0/1 fields accept 0 and 1 only, and an out-of-range count is reported
// with the value the caller gave (it was clamped to 1000 before the check).
TEST(ApiContract, FlagAndCountFieldsAreCheckedWithTheCallersValue) {
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::cube(1));
    ASSERT_NE(obj, nullptr);
    fcg_plan_options po = plan_options(0.5);
    fcg_plan_result *r = nullptr;
    po.has_center_of_mass = 2;
    EXPECT_EQ(fcg_plan_grasps(&r, obj, &po), FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_last_error(), "fcg_plan_options.has_center_of_mass is 2: it must be 0 or 1");
    po.has_center_of_mass = 1;
    ASSERT_EQ(fcg_plan_grasps(&r, obj, &po), FCG_OK) << fcg_last_error();  // centre_of_mass (0, 0, 0)
    fcg_plan_result_destroy(r);
    po.has_center_of_mass = 0;
    po.use_symmetry = 2;
    EXPECT_EQ(fcg_plan_grasps(&r, obj, &po), FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_last_error(), "fcg_plan_options.use_symmetry is 2: it must be 0 or 1");
    po.use_symmetry = 1;
    // Every refused number is named in the message (ABI.md).
    struct Bad {
        std::function<void(fcg_plan_options &)> set;
        std::string says;
    };
    const Bad bad[] = {
        {[](fcg_plan_options &o) { o.max_face_sets_returned = 0; }, "max_face_sets_returned must be >= 1 (got 0)"},
        {[](fcg_plan_options &o) { o.threads = 4097; }, "threads must be at most 4096 (0: all cores; got 4097)"},
        {[](fcg_plan_options &o) { o.threads = 0xFFFFFFFFu; }, "got 4294967295)"},
        {[](fcg_plan_options &o) { o.edge_margin = NAN; }, "edge_margin must be finite (< 0 selects the default; got nan)"},
        {[](fcg_plan_options &o) { o.time_budget_s = -1; }, "time_budget_s must be finite and >= 0 (0: no budget; got -1)"},
        {[](fcg_plan_options &o) { o.time_budget_s = INFINITY; }, "(0: no budget; got inf)"},
        {[](fcg_plan_options &o) { o.has_center_of_mass = 1, o.center_of_mass[2] = NAN; },
         "center_of_mass must be finite (got (0, 0, nan))"},
    };
    for (const Bad &b : bad) {
        fcg_plan_options o = plan_options(0.5);
        b.set(o);
        EXPECT_EQ(fcg_plan_grasps(&r, obj, &o), FCG_E_INVALID_ARGUMENT) << b.says;
        EXPECT_CONTAINS(fcg_last_error(), b.says);
    }
    po.threads = 4096;  // the most, accepted
    ASSERT_EQ(fcg_plan_grasps(&r, obj, &po), FCG_OK) << fcg_last_error();
    fcg_plan_result_destroy(r);
    po.threads = 0;
    fcg_load_options lo;
    fcg_load_options_init(&lo, sizeof lo);
    lo.flags = 6;
    fcg_status refused = FCG_OK;
    EXPECT_EQ(fcg::test::from_mesh(fcg::shapes::cube(1), &refused, &lo), nullptr);
    EXPECT_EQ(refused, FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_last_error(), "fcg_load_options.flags has unknown bits set (got 6;");
    // An angle beyond 0.1 rad only with FCG_LOAD_FIT_FACE_PLANES, and never beyond 1.
    lo.flags = 0;
    lo.coplanar_angle_rad = 0.5;
    EXPECT_EQ(fcg::test::from_mesh(fcg::shapes::cube(1), &refused, &lo), nullptr);
    EXPECT_EQ(refused, FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_last_error(), "up to 1 with FCG_LOAD_FIT_FACE_PLANES");
    lo.flags = FCG_LOAD_FIT_FACE_PLANES;
    fcg_object *fitted = fcg::test::from_mesh(fcg::shapes::cube(1), &refused, &lo);
    ASSERT_NE(fitted, nullptr) << fcg_last_error();
    size_t faces = 0;
    EXPECT_EQ(fcg_object_face_count(&faces, fitted), FCG_OK);
    EXPECT_EQ(faces, 6u);
    fcg_object_destroy(fitted);
    lo.coplanar_angle_rad = 1.5;
    EXPECT_EQ(fcg::test::from_mesh(fcg::shapes::cube(1), &refused, &lo), nullptr);
    EXPECT_EQ(refused, FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_last_error(), "got 1.5");
    lo = fcg_load_options{};
    fcg_load_options_init(&lo, sizeof lo);
    for (uint32_t edges : {2u, 65u, 70000u, 0xFFFFFFFFu}) {
        po.cone_edges = edges;
        EXPECT_EQ(fcg_plan_grasps(&r, obj, &po), FCG_E_INVALID_ARGUMENT) << edges;
        EXPECT_CONTAINS(fcg_last_error(), "cone_edges is " + std::to_string(edges) + ": it must be in 3..64");
    }

    fcg_score_options so;
    fcg_score_options_init(&so, sizeof so);
    so.mu = 0.5;
    fcg_contact_score cs{};
    cs.struct_size = sizeof cs;
    so.cone_edges = 5000;
    EXPECT_EQ(fcg_score_contacts(&cs, kPoints, kNormals, &so), FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_last_error(), "fcg_score_options.cone_edges is 5000: it must be in 3..64");
    so.cone_edges = 64;
    EXPECT_EQ(fcg_score_contacts(&cs, kPoints, kNormals, &so), FCG_OK) << fcg_last_error();
    fcg_object_destroy(obj);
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
