// fcgd's Service in-process on memq://: round trips for inline and path
// meshes checked against direct C API calls, every error a request can
// cause, malformed messages, retries, busy, heartbeat and shutdown.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <fcg/fcg.h>

#include "lru.h"
#include "memq_harness.h"
#include "test_support.h"

namespace {

using fcgd::test::MemqDaemon;
using fcgd::test::Reply;
using fcgd::test::RequestBuilder;
namespace shapes = fcg::shapes;

using fcg::test::TempDir;

// The grasps of the same plan done directly through the C API.
std::vector<fcg_grasp> direct_plan(const fcg_object *obj, double mu, uint32_t top) {
    fcg_plan_options o;
    fcg_plan_options_init(&o, sizeof o);
    o.mu = mu;
    o.max_face_sets_returned = top;
    o.threads = 1;
    fcg_plan_result *r = nullptr;
    EXPECT_EQ(fcg_plan_grasps(&r, obj, &o), FCG_OK);
    size_t n = 0;
    fcg_plan_result_grasp_count(&n, r);
    std::vector<fcg_grasp> out(n);
    for (size_t i = 0; i < n; ++i) {
        out[i].struct_size = sizeof out[i];
        fcg_plan_result_grasp(&out[i], r, i);
    }
    fcg_plan_result_destroy(r);
    return out;
}

void expect_same_grasps(const Reply &got, const std::vector<fcg_grasp> &want) {
    ASSERT_EQ(got.grasps.size(), want.size());
    for (size_t i = 0; i < want.size(); ++i) {
        const auto &g = got.grasps[i];
        const auto &w = want[i];
        EXPECT_EQ(static_cast<uint32_t>(g.type), w.type);
        EXPECT_EQ(g.quality, w.quality);
        EXPECT_EQ(g.epsilon, w.epsilon);
        for (int c = 0; c < 4; ++c) {
            EXPECT_EQ(static_cast<uint32_t>(g.faces[c]), w.faces[c]);
            EXPECT_EQ(g.contacts[c].face, g.faces[c]);
            for (int k = 0; k < 3; ++k) {
                EXPECT_EQ(g.contacts[c].point[k], w.points[c][k]);
                EXPECT_EQ(g.contacts[c].normal[k], w.normals[c][k]);
                EXPECT_EQ(g.contacts[c].force_direction[k], w.force_directions[c][k]);
            }
        }
    }
}

TEST(FcgdMemq, InlineMeshRoundTripMatchesTheCApi) {
    MemqDaemon d;
    const auto tetra = shapes::tetrahedron(1.0);
    RequestBuilder r(41);
    r.mesh(tetra);
    const Reply got = d.request(r);
    ASSERT_EQ(got.status, FCGMSG_GRASP_RESPONSE_T_OK) << got.status_message;
    EXPECT_EQ(got.client_id, "test");
    EXPECT_EQ(got.channel, "FCG_GRASP_RESPONSE");
    EXPECT_EQ(got.num_faces, 4);
    EXPECT_EQ(got.status_message, "");
    EXPECT_TRUE(got.search_complete);
    fcg_object *obj = fcg::test::from_mesh(tetra);
    expect_same_grasps(got, direct_plan(obj, 0.5, 1));
    fcg_object_destroy(obj);
}

// An inside-out cube beside a small box: two warnings on loading.
shapes::Mesh inside_out_cube_and_box() {
    shapes::Mesh m = shapes::cube(1.0);
    for (auto &t : m.triangles) std::swap(t[1], t[2]);
    const shapes::Mesh b = shapes::box({0.1, 0.1, 0.1}, {5, 0, 0});
    const uint32_t off = static_cast<uint32_t>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
    for (auto t : b.triangles) m.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
    return m;
}

// What loading the mesh warned about reaches the client: for a file, the
// loader's warnings (fcgd's object, rebuilt from the kept body, has none of
// its own), also from the cache; for an inline mesh, its object's.
TEST(FcgdMemq, TheLoadsWarningsReachTheAnswer) {
    TempDir dir;
    const shapes::Mesh two = inside_out_cube_and_box();
    ASSERT_TRUE(shapes::write_obj(two, dir.path("two.obj")));
    ASSERT_TRUE(shapes::write_obj(shapes::cube(1.0), dir.path("cube.obj")));
    fcg_object *file_obj = nullptr;
    ASSERT_EQ(fcg_object_load_file(&file_obj, dir.path("two.obj").c_str(), nullptr), FCG_OK);
    const std::vector<std::string> want = fcg::test::warnings_of(file_obj);
    fcg_object_destroy(file_obj);
    ASSERT_EQ(want.size(), 2u);
    EXPECT_CONTAINS(want[0], "2 disconnected bodies");
    EXPECT_CONTAINS(want[1], "inside out");
    MemqDaemon d;
    for (int64_t id : {1, 2}) {  // loaded, then from the cache
        RequestBuilder r(id);
        r.path(dir.path("two.obj"));
        const Reply got = d.request(r);
        ASSERT_EQ(got.status, FCGMSG_GRASP_RESPONSE_T_OK) << got.status_message;
        EXPECT_EQ(got.warnings, want) << id;
        EXPECT_EQ(got.mesh_time_s > 0, id == 1);
    }
    RequestBuilder clean(3);
    clean.path(dir.path("cube.obj"));
    const Reply none = d.request(clean);
    ASSERT_EQ(none.status, FCGMSG_GRASP_RESPONSE_T_OK) << none.status_message;
    EXPECT_TRUE(none.warnings.empty());

    fcg_object *inline_obj = fcg::test::from_mesh(two);
    ASSERT_NE(inline_obj, nullptr);
    RequestBuilder in(4);
    in.mesh(two);
    const Reply got = d.request(in);
    ASSERT_EQ(got.status, FCGMSG_GRASP_RESPONSE_T_OK) << got.status_message;
    EXPECT_EQ(got.warnings, fcg::test::warnings_of(inline_obj));
    EXPECT_EQ(got.warnings.size(), 2u);
    fcg_object_destroy(inline_obj);
}

TEST(FcgdMemq, PathMeshIsLoadedInTheChildOnceThenCached) {
    TempDir dir;
    const auto cube = shapes::cube(2.0);
    ASSERT_TRUE(shapes::write_stl_binary(cube, dir.path("cube.stl")));
    MemqDaemon d;
    RequestBuilder a(1), b(2);
    a.path(dir.path("cube.stl"));
    b.path(dir.path("cube.stl"));
    b.msg.max_grasps = 2;
    const Reply first = d.request(a);
    ASSERT_EQ(first.status, FCGMSG_GRASP_RESPONSE_T_OK) << first.status_message;
    EXPECT_GT(first.mesh_time_s, 0);
    const Reply second = d.request(b);
    ASSERT_EQ(second.status, FCGMSG_GRASP_RESPONSE_T_OK) << second.status_message;
    EXPECT_EQ(second.mesh_time_s, 0) << "second request should hit the mesh cache";
    EXPECT_EQ(second.grasps.size(), 2u);
    fcg_object *obj = nullptr;
    ASSERT_EQ(fcg_object_load_file(&obj, dir.path("cube.stl").c_str(), nullptr), FCG_OK);
    expect_same_grasps(first, direct_plan(obj, 0.5, 1));
    auto two = direct_plan(obj, 0.5, 2);
    two.resize(2);
    expect_same_grasps(second, two);
    fcg_object_destroy(obj);
    const auto s = d.wait_status([](const fcgmsg_daemon_status_t &s) { return s.answered_ok == 2; });
    EXPECT_EQ(s.mesh_cache_entries, 1);
    EXPECT_EQ(s.requests_received, 2);

    // A changed file (other size and mtime) is loaded again.
    ASSERT_TRUE(shapes::write_stl_ascii(shapes::octahedron(1.0), dir.path("cube.stl")));
    RequestBuilder c(3);
    c.path(dir.path("cube.stl"));
    const Reply third = d.request(c);
    ASSERT_EQ(third.status, FCGMSG_GRASP_RESPONSE_T_OK) << third.status_message;
    EXPECT_EQ(third.num_faces, 8);
    EXPECT_GT(third.mesh_time_s, 0);
}

struct ErrorCase {
    const char *name;
    std::function<void(RequestBuilder &, const TempDir &)> make;
    int32_t status;
    const char *message_part;
};

TEST(FcgdMemq, EveryBadRequestGetsAStatusAndAMessage) {
    TempDir dir;
    dir.write("garbage.stl", std::string("solid x\nfacet normal 0 0 nan\n\x01\x02\xff garbage", 40));
    dir.write("empty.obj", "");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    auto big = shapes::box({1, 1, 1}, {0, 0, 0});
    for (int i = 0; i < 60; ++i) big.triangles.push_back(big.triangles[0]);
    std::vector<std::array<double, 2>> ngon;
    for (int i = 0; i < 30; ++i) ngon.push_back({std::cos(i * M_PI / 15), std::sin(i * M_PI / 15)});
    ASSERT_TRUE(shapes::write_obj(shapes::prism(ngon, 0, 1), dir.path("prism30.obj")));  // 116 triangles
    const std::vector<ErrorCase> cases = {
        {"missing file", [](auto &r, auto &t) { r.path(t.path("nope.stl")); }, FCGMSG_GRASP_RESPONSE_T_MESH_ERROR,
         "No such file"},
        {"directory", [](auto &r, auto &t) { r.path(t.path("")); }, FCGMSG_GRASP_RESPONSE_T_MESH_ERROR,
         "not a regular file"},
        {"corrupt file", [](auto &r, auto &t) { r.path(t.path("garbage.stl")); }, FCGMSG_GRASP_RESPONSE_T_MESH_ERROR,
         "garbage.stl"},
        {"empty file", [](auto &r, auto &t) { r.path(t.path("empty.obj")); }, FCGMSG_GRASP_RESPONSE_T_MESH_ERROR,
         "empty.obj"},
        {"file over the triangle limit", [](auto &r, auto &t) { r.path(t.path("prism30.obj")); },
         FCGMSG_GRASP_RESPONSE_T_TOO_LARGE, "--max-request-triangles"},
        {"open inline mesh",
         [](auto &r, auto &) {
             r.mesh(shapes::tetrahedron(1.0));
             r.triangles.resize(9);
         },
         FCGMSG_GRASP_RESPONSE_T_MESH_ERROR, "inline mesh"},
        {"NaN vertex",
         [nan](auto &r, auto &) {
             r.mesh(shapes::tetrahedron(1.0));
             r.vertices[4] = nan;
         },
         FCGMSG_GRASP_RESPONSE_T_MESH_ERROR, "inline mesh"},
        {"index out of range",
         [](auto &r, auto &) {
             r.mesh(shapes::tetrahedron(1.0));
             r.triangles[5] = 4;
         },
         FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST, "triangle 1 has vertex index 4; there are 4 vertices"},
        {"negative index",
         [](auto &r, auto &) {
             r.mesh(shapes::tetrahedron(1.0));
             r.triangles[0] = -1;
         },
         FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST, "vertex index -1"},
        {"inline over the triangle limit", [big](auto &r, auto &) { r.mesh(big); }, FCGMSG_GRASP_RESPONSE_T_TOO_LARGE,
         "at most 50 triangles"},
        {"negative mu",
         [](auto &r, auto &) {
             r.mesh(shapes::tetrahedron(1.0));
             r.msg.mu = -0.1;
         },
         FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST, "mu must be"},
        {"NaN mu",
         [nan](auto &r, auto &) {
             r.mesh(shapes::tetrahedron(1.0));
             r.msg.mu = nan;
         },
         FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST, "mu must be"},
        {"no mesh", [](auto &, auto &) {}, FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST, "no mesh"},
        {"path and inline mesh",
         [](auto &r, auto &t) {
             r.mesh(shapes::tetrahedron(1.0));
             r.path(t.path("x.stl"));
         },
         FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST, "not both"},
        {"grasp types",
         [](auto &r, auto &) {
             r.mesh(shapes::tetrahedron(1.0));
             r.msg.grasp_types = 9;
         },
         FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST, "grasp_types"},
        {"max grasps",
         [](auto &r, auto &) {
             r.mesh(shapes::tetrahedron(1.0));
             r.msg.max_grasps = -2;
         },
         FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST, "max_grasps"},
        {"edge margin",
         [inf](auto &r, auto &) {
             r.mesh(shapes::tetrahedron(1.0));
             r.msg.edge_margin = inf;
         },
         FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST, "edge_margin"},
        {"centre of mass",
         [nan](auto &r, auto &) {
             r.mesh(shapes::tetrahedron(1.0));
             r.msg.has_center_of_mass = 1;
             r.msg.center_of_mass[1] = nan;
         },
         FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST, "center_of_mass"},
        {"time budget",
         [](auto &r, auto &) {
             r.mesh(shapes::tetrahedron(1.0));
             r.msg.time_budget_s = -1;
         },
         FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST, "time_budget_s"},
        {"face set cap",
         [](auto &r, auto &) {
             r.mesh(shapes::tetrahedron(1.0));
             r.msg.max_face_sets = -5;
         },
         FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST, "max_face_sets"},
        {"reply channel too long",
         [](auto &r, auto &) {
             r.mesh(shapes::tetrahedron(1.0));
             r.reply_channel = std::string(64, 'C');
         },
         FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST, "reply_channel"},
        {"reply channel is the daemon's status channel",
         [](auto &r, auto &) {
             r.mesh(shapes::tetrahedron(1.0));
             r.reply_channel = "FCG_DAEMON_STATUS";
         },
         FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST, "own channels"},
        {"no grasp without friction",
         [](auto &r, auto &) {
             r.mesh(shapes::cube(1.0));
             r.msg.mu = 0;
         },
         FCGMSG_GRASP_RESPONSE_T_NO_GRASP, "no force-closure grasp"},
    };
    auto config = MemqDaemon::default_config();
    config.max_request_triangles = 50;
    MemqDaemon d(config);
    int64_t id = 100;
    for (const auto &c : cases) {
        SCOPED_TRACE(c.name);
        RequestBuilder r(++id);
        c.make(r, dir);
        const Reply got = d.request(r);
        EXPECT_EQ(got.request_id, id);
        EXPECT_EQ(got.status, c.status);
        EXPECT_CONTAINS(got.status_message, c.message_part);
        EXPECT_TRUE(got.grasps.empty());
        EXPECT_EQ(got.channel, "FCG_GRASP_RESPONSE");  // the long reply channel falls back to the default
    }
    // Still serving after all that.
    RequestBuilder ok(++id);
    ok.mesh(shapes::tetrahedron(1.0));
    EXPECT_EQ(d.request(ok).status, FCGMSG_GRASP_RESPONSE_T_OK);
}

TEST(FcgdMemq, MalformedMessagesAreCountedAndAnsweredWhenTheIdIsReadable) {
    MemqDaemon d;
    RequestBuilder r(77, "mal");
    r.reply_channel = "MY_REPLIES";
    r.mesh(shapes::tetrahedron(1.0));
    d.listen("MY_REPLIES");
    const auto good = r.encode();
    // Truncated after the reply channel: answered there with BAD_REQUEST.
    const std::size_t cut = 8 + 8 + 8 + (4 + 4) + (4 + 11) + 10;
    d.publish(std::vector<uint8_t>(good.begin(), good.begin() + cut));
    auto replies = d.wait_replies(1);
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_EQ(replies[0].channel, "MY_REPLIES");
    EXPECT_EQ(replies[0].request_id, 77);
    EXPECT_EQ(replies[0].client_id, "mal");
    EXPECT_EQ(replies[0].status, FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST);
    EXPECT_CONTAINS(replies[0].status_message, "malformed");
    // A vertex count far beyond the message, and a string length past the end.
    auto lying = good;
    const std::size_t nv_at = 8 + 8 + 8 + (4 + 4) + (4 + 11) + (4 + 1);
    lying[nv_at] = 0x7f;
    d.publish(lying);
    auto bad_string = good;
    bad_string[8 + 8 + 8 + 3] = 0xff;  // client_id length
    d.publish(bad_string);
    auto trailing = good;
    trailing.push_back(0);
    d.publish(trailing);
    // Not requests at all: random bytes, too short, another type.
    d.publish({0x01, 0x02, 0x03});
    d.publish({});
    std::vector<uint8_t> noise(200);
    for (std::size_t i = 0; i < noise.size(); ++i) noise[i] = static_cast<uint8_t>(i * 37 + 11);
    d.publish(noise);
    fcgmsg_daemon_status_t other{};
    other.daemon_id = const_cast<char *>("x");
    other.version = const_cast<char *>("y");
    std::vector<uint8_t> other_bytes(static_cast<std::size_t>(fcgmsg_daemon_status_t_encoded_size(&other)));
    fcgmsg_daemon_status_t_encode(other_bytes.data(), 0, static_cast<int>(other_bytes.size()), &other);
    d.publish(other_bytes);
    replies = d.wait_replies(4);
    ASSERT_EQ(replies.size(), 4u);
    EXPECT_EQ(replies[1].channel, "MY_REPLIES");
    EXPECT_CONTAINS(replies[1].status_message, "num_vertices");
    EXPECT_EQ(replies[2].channel, "FCG_GRASP_RESPONSE");  // client_id unreadable: default channel
    EXPECT_CONTAINS(replies[2].status_message, "client_id");
    EXPECT_CONTAINS(replies[3].status_message, "left over");
    for (const auto &x : replies) EXPECT_EQ(x.status, FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST);
    const auto s = d.wait_status([](const fcgmsg_daemon_status_t &s) { return s.dropped_undecodable == 4; });
    EXPECT_EQ(s.dropped_undecodable, 4);
    EXPECT_EQ(s.malformed_requests, 4);
    EXPECT_EQ(s.requests_received, 0);
    // The whole message still works.
    EXPECT_EQ(d.request(r).status, FCGMSG_GRASP_RESPONSE_T_OK);
}

TEST(FcgdMemq, ARetryGetsTheSameAnswerWithoutASecondComputation) {
    MemqDaemon d;
    RequestBuilder r(5, "retry");
    r.mesh(shapes::tetrahedron(1.0));
    const Reply first = d.request(r);
    ASSERT_EQ(first.status, FCGMSG_GRASP_RESPONSE_T_OK);
    const Reply again = d.request(r);
    EXPECT_EQ(again.bytes, first.bytes);
    RequestBuilder other(5, "another-client");
    other.mesh(shapes::tetrahedron(1.0));
    EXPECT_EQ(d.request(other).client_id, "another-client");
    const auto s = d.wait_status([](const fcgmsg_daemon_status_t &s) { return s.answered_ok == 3; });
    EXPECT_EQ(s.answered_from_cache, 1);
    EXPECT_EQ(s.requests_received, 3);
}

// The reply cache is bounded in bytes as well as in answers: with 1 MiB,
// answers carrying a 200 kB client id (echoed, and kept twice) push the
// first out, and its retry is computed again; with the default 64 MiB it
// is answered from the cache. (4096 such answers took 2.4 GB before.)
TEST(FcgdMemq, TheReplyCacheIsBoundedInBytes) {
    for (const int mb : {1, 64}) {
        auto config = MemqDaemon::default_config();
        config.reply_cache_mb = mb;
        MemqDaemon d(config);
        const std::string big(200000, 'c');
        RequestBuilder first(1, "first" + big);
        first.mesh(shapes::tetrahedron(1.0));
        first.msg.mu = -1;  // refused at once: BAD_REQUEST, kept like any answer
        ASSERT_EQ(d.request(first).status, FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST);
        for (int i = 0; i < 6; ++i) {
            RequestBuilder other(10 + i, "other" + std::to_string(i) + big);
            other.mesh(shapes::tetrahedron(1.0));
            other.msg.mu = -1;
            ASSERT_EQ(d.request(other).status, FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST);
        }
        ASSERT_EQ(d.request(first).status, FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST);
        const auto s = d.wait_status([](const fcgmsg_daemon_status_t &s) { return s.requests_received == 8; });
        EXPECT_EQ(s.requests_received, 8);
        EXPECT_EQ(s.answered_from_cache, mb == 1 ? 0 : 1) << mb << " MiB";
    }
}

// The mesh cache holds at most --cache-mb MiB by its estimate (512 bytes a
// triangle): with 1 MiB, one 1,280-triangle sphere (0.63 MiB) fits, a second
// pushes it out, a 5,120-triangle one (2.5 MiB) is never kept; with the
// default all three are. mesh_time_s > 0 says a request loaded its mesh.
TEST(FcgdMemq, TheMeshCacheIsBoundedByItsSize) {
    TempDir dir;
    ASSERT_TRUE(shapes::write_stl_binary(shapes::geodesic_sphere(3, 0.2, 1), dir.path("a.stl")));
    ASSERT_TRUE(shapes::write_stl_binary(shapes::geodesic_sphere(3, 0.2, 2), dir.path("b.stl")));
    ASSERT_TRUE(shapes::write_stl_binary(shapes::geodesic_sphere(4, 0.2, 3), dir.path("c.stl")));
    for (const int mb : {1, 512}) {
        SCOPED_TRACE(std::to_string(mb) + " MiB");
        auto config = MemqDaemon::default_config();
        config.cache_mb = mb;
        MemqDaemon d(config);
        int64_t id = 0;
        auto loads = [&](const char *name) {
            RequestBuilder r(++id);
            r.path(dir.path(name));
            r.msg.max_face_sets = 20;
            const Reply got = d.request(r);
            EXPECT_TRUE(got.status == FCGMSG_GRASP_RESPONSE_T_OK || got.status == FCGMSG_GRASP_RESPONSE_T_NO_GRASP)
                << got.status_message;
            return got.mesh_time_s > 0;
        };
        const bool small = mb == 1;
        EXPECT_TRUE(loads("a.stl"));
        EXPECT_FALSE(loads("a.stl"));
        EXPECT_TRUE(loads("b.stl"));
        EXPECT_EQ(loads("a.stl"), small);  // pushed out by b
        EXPECT_TRUE(loads("c.stl"));
        EXPECT_EQ(loads("c.stl"), small);  // larger than the whole cache
        const auto s = d.wait_status([&](const fcgmsg_daemon_status_t &s) { return s.requests_received == id; });
        EXPECT_EQ(s.mesh_cache_entries, small ? 1 : 3);  // a (again), or a, b and c
    }
}

TEST(FcgdLru, CountAndCostBoundsBothHold) {
    fcgd::Lru<int, int> lru(3, 10);
    lru.put(1, 1, 4);
    lru.put(2, 2, 4);
    EXPECT_EQ(lru.size(), 2u);
    lru.put(3, 3, 4);  // 12 > 10: the least recently used (1) goes
    EXPECT_EQ(lru.find(1), nullptr);
    ASSERT_NE(lru.find(2), nullptr);  // 2 is now the most recent
    lru.put(4, 4, 4);                 // 3 goes, not 2
    EXPECT_EQ(lru.find(3), nullptr);
    EXPECT_NE(lru.find(2), nullptr);
    EXPECT_EQ(lru.cost(), 8u);
    lru.put(2, 20, 1);  // replaced: its cost with it
    EXPECT_EQ(*lru.find(2), 20);
    EXPECT_EQ(lru.cost(), 5u);
    lru.put(5, 5, 11);  // more than the whole budget: not kept, nothing else dropped
    EXPECT_EQ(lru.find(5), nullptr);
    EXPECT_EQ(lru.size(), 2u);
    lru.put(6, 6, 1);
    lru.put(7, 7, 1);  // count bound: 4 > 3, the oldest (4) goes
    EXPECT_EQ(lru.size(), 3u);
    EXPECT_EQ(lru.find(4), nullptr);
    fcgd::Lru<int, int> none(0);
    none.put(1, 1);
    EXPECT_EQ(none.size(), 0u);
}

// A request kept busy for a while: the full search of a hull of 40 random
// points (some 70 faces, no symmetry to spare sets, C(70, 4) ~ 900,000 face
// sets) takes far longer than its one-second time budget, on any machine.
shapes::Mesh slow_solid() {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<shapes::Point> pts;
    for (int i = 0; i < 40; ++i) pts.push_back({u(rng), u(rng), u(rng)});
    return shapes::convex_hull(pts);
}

RequestBuilder slow_request(int64_t id) {
    RequestBuilder r(id, "slow");
    static const shapes::Mesh solid = slow_solid();
    r.mesh(solid);
    r.msg.time_budget_s = 1.0;
    return r;
}

TEST(FcgdMemq, AFullQueueIsAnsweredBusyAndASlowRequestBlocksNoOther) {
    auto config = MemqDaemon::default_config();
    config.workers = 2;
    config.queue = 0;
    MemqDaemon d(config);
    auto slow = slow_request(1);
    d.send(slow);
    RequestBuilder fast(2, "fast");
    fast.mesh(shapes::tetrahedron(1.0));
    const Reply f = d.request(fast);  // the second worker answers while the first is busy
    EXPECT_EQ(f.status, FCGMSG_GRASP_RESPONSE_T_OK);
    auto slow2 = slow_request(3);
    auto slow3 = slow_request(4);
    d.send(slow2);  // occupies the second worker
    const Reply busy = d.request(slow3);
    EXPECT_EQ(busy.status, FCGMSG_GRASP_RESPONSE_T_BUSY);
    EXPECT_CONTAINS(busy.status_message, "queue is full");
    const auto replies = d.wait_replies(4);
    int slow_answers = 0;
    for (const auto &x : replies)
        if (x.request_id == 1 || x.request_id == 3) {
            ++slow_answers;
            EXPECT_TRUE(x.status == FCGMSG_GRASP_RESPONSE_T_OK || x.status == FCGMSG_GRASP_RESPONSE_T_NO_GRASP);
            EXPECT_FALSE(x.search_complete) << "the time budget stops the search";
        }
    EXPECT_EQ(slow_answers, 2);
    // BUSY is not remembered: the same id is computed once there is room.
    const Reply retried = d.request(slow3);
    EXPECT_NE(retried.status, FCGMSG_GRASP_RESPONSE_T_BUSY);
}

TEST(FcgdMemq, HeartbeatSaysWhoAndHowMuch) {
    MemqDaemon d;
    const auto s = d.wait_status([](const fcgmsg_daemon_status_t &s) { return s.uptime_s > 0; });
    EXPECT_STREQ(s.daemon_id, "memq-test");
    EXPECT_STREQ(s.version, fcg_version_string());
    EXPECT_EQ(s.workers, 2);
    EXPECT_EQ(s.queue_capacity, 16);
    EXPECT_EQ(s.mesh_cache_capacity, 4);
    EXPECT_GT(s.utime, 0);
}

TEST(FcgdMemq, StopAnswersQueuedRequestsAndFinishesRunningOnes) {
    auto config = MemqDaemon::default_config();
    config.workers = 1;
    config.queue = 8;
    MemqDaemon d(config);
    auto running = slow_request(1);
    d.send(running);
    d.wait_status([](const fcgmsg_daemon_status_t &s) { return s.busy_workers == 1; });
    std::vector<RequestBuilder> queued;
    for (int i = 0; i < 3; ++i) queued.push_back(slow_request(10 + i));
    for (auto &q : queued) d.send(q);
    d.wait_status([](const fcgmsg_daemon_status_t &s) { return s.queue_depth == 3; });
    EXPECT_TRUE(d.stop());  // the running one finished within the grace period
    const auto replies = d.wait_replies(4);
    ASSERT_EQ(replies.size(), 4u);
    int shutting = 0, computed = 0;
    for (const auto &x : replies) {
        if (x.status == FCGMSG_GRASP_RESPONSE_T_SHUTTING_DOWN) {
            ++shutting;
            EXPECT_GE(x.request_id, 10);
        } else {
            ++computed;
            EXPECT_EQ(x.request_id, 1);
        }
    }
    EXPECT_EQ(shutting, 3);
    EXPECT_EQ(computed, 1);
}

TEST(FcgdMemq, StopCutsRunningSearchesShortAfterTheGracePeriod) {
    auto config = MemqDaemon::default_config();
    config.workers = 1;
    config.shutdown_grace_s = 0.01;
    MemqDaemon d(config);
    auto running = slow_request(1);
    running.msg.time_budget_s = 30;  // far beyond the grace period
    d.send(running);
    d.wait_status([](const fcgmsg_daemon_status_t &s) { return s.busy_workers == 1; });
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_TRUE(d.stop());  // cut short and answered: nothing abandoned
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(took, config.shutdown_grace_s + 1.0);  // the bound daemon/README.md states
    const auto replies = d.wait_replies(1);
    ASSERT_EQ(replies.size(), 1u);
    const Reply &r = replies[0];
    EXPECT_EQ(r.request_id, 1);
    EXPECT_TRUE(r.status == FCGMSG_GRASP_RESPONSE_T_OK || r.status == FCGMSG_GRASP_RESPONSE_T_NO_GRASP)
        << r.status << " " << r.status_message;
    EXPECT_FALSE(r.search_complete);
    EXPECT_LT(r.face_sets_examined, 14950);
    for (const auto &g : r.grasps) EXPECT_GT(g.epsilon, 0);  // every grasp sent is verified
}

TEST(FcgdMemq, StopGivesUpOnRequestsStillLoadingAfterTheGracePeriod) {
    // A mesh load cannot be cut short: after the grace period and the last
    // half second the request is abandoned, and nothing half-done is published.
    TempDir dir;
    ASSERT_TRUE(shapes::write_obj(shapes::cube(1.0), dir.path("cube.obj")));
    const std::string loader = dir.write("hang.sh", "#!/bin/sh\nexec sleep 60\n");
    chmod(loader.c_str(), 0755);
    auto config = MemqDaemon::default_config();
    config.workers = 1;
    config.shutdown_grace_s = 0.01;
    config.loader = loader;
    config.load_timeout_s = 2.0;  // the test waits for the worker: keep it short
    MemqDaemon d(config);
    RequestBuilder r(1);
    r.path(dir.path("cube.obj"));
    d.send(r);
    d.wait_status([](const fcgmsg_daemon_status_t &s) { return s.busy_workers == 1; });
    EXPECT_FALSE(d.stop());  // abandoned: fcgd would _exit here; the test waits for the worker
    EXPECT_TRUE(d.wait_replies(0).empty()) << "nothing half-done is published";
}

}  // namespace

namespace {

// The loader process dying, hanging or talking nonsense costs one MESH_ERROR
// (or INTERNAL) answer, never the daemon. Stand-in loaders play the part of
// an importer that crashes, loops, or writes garbage.
TEST(FcgdMemq, ALoaderThatCrashesHangsOrLiesCostsOneAnswer) {
    TempDir dir;
    ASSERT_TRUE(shapes::write_obj(shapes::cube(1.0), dir.path("cube.obj")));
    struct Case {
        const char *script;
        int32_t status;
        const char *part;
    };
    const Case cases[] = {
        {"#!/bin/sh\nkill -SEGV $$\n", FCGMSG_GRASP_RESPONSE_T_MESH_ERROR, "killed by signal 11"},
        {"#!/bin/sh\nexec sleep 60\n", FCGMSG_GRASP_RESPONSE_T_MESH_ERROR, "took longer than 0.5 s"},
        {"#!/bin/sh\nprintf 'FCGLOAD2\\000\\000\\000\\000\\000\\000\\000\\000\\000\\000\\000\\000\\377\\377\\377\\377\\377\\377\\377\\377'\n",
         FCGMSG_GRASP_RESPONSE_T_TOO_LARGE, "--max-request-triangles"},
        {"#!/bin/sh\necho nonsense\nexit 3\n", FCGMSG_GRASP_RESPONSE_T_MESH_ERROR, "exited with status 3"},
    };
    int n = 0;
    for (const auto &c : cases) {
        SCOPED_TRACE(c.script);
        const std::string loader = dir.write("loader" + std::to_string(n++) + ".sh", c.script);
        chmod(loader.c_str(), 0755);
        auto config = MemqDaemon::default_config();
        config.loader = loader;
        config.load_timeout_s = 0.5;
        MemqDaemon d(config);
        RequestBuilder r(1);
        r.path(dir.path("cube.obj"));
        const Reply got = d.request(r);
        EXPECT_EQ(got.status, c.status);
        EXPECT_CONTAINS(got.status_message, c.part);
        RequestBuilder inline_ok(2);
        inline_ok.mesh(shapes::tetrahedron(1.0));
        EXPECT_EQ(d.request(inline_ok).status, FCGMSG_GRASP_RESPONSE_T_OK);
    }
}


// A loader's answer as daemon/loader_protocol.h lays it out: a tetrahedron,
// then `count` and the warnings given, then `extra` bytes.
std::string loader_answer(const char *magic, uint32_t count, const std::vector<std::string> &warnings,
                          bool with_count = true, const std::string &extra = "") {
    const shapes::Mesh t = shapes::tetrahedron(1.0);
    std::string b(magic, 8);
    auto put = [&b](const void *p, size_t n) { b.append(static_cast<const char *>(p), n); };
    const uint32_t ok = FCG_OK;
    const uint64_t counts[2] = {t.vertices.size(), t.triangles.size()};
    put(&ok, 4);
    put(counts, 16);
    for (const auto &v : t.vertices) put(v.data(), 24);
    for (const auto &tr : t.triangles) put(tr.data(), 12);
    if (with_count) put(&count, 4);
    for (const std::string &w : warnings) {
        const uint32_t len = static_cast<uint32_t>(w.size());
        put(&len, 4);
        b += w;
    }
    return b + extra;
}

// The loader's warnings are read as the protocol says, and an answer that
// does not add up, or one of the older protocol (no warnings), is refused.
TEST(FcgdMemq, ALoadersWarningsAreReadAsTheProtocolSays) {
    TempDir dir;
    ASSERT_TRUE(shapes::write_obj(shapes::cube(1.0), dir.path("cube.obj")));
    struct Case {
        std::string answer;
        int32_t status;
        const char *part;
    };
    const std::string long_warning(3000, 'w');
    const Case cases[] = {
        {loader_answer("FCGLOAD2", 2, {"hello", "\xc3\xa9t\xc3\xa9"}), FCGMSG_GRASP_RESPONSE_T_OK, ""},
        {loader_answer("FCGLOAD2", 0, {}), FCGMSG_GRASP_RESPONSE_T_OK, ""},
        {loader_answer("FCGLOAD2", 33, {}), FCGMSG_GRASP_RESPONSE_T_INTERNAL, "inconsistent"},
        {loader_answer("FCGLOAD2", 1, {long_warning}), FCGMSG_GRASP_RESPONSE_T_INTERNAL, "inconsistent"},
        {loader_answer("FCGLOAD2", 2, {"one"}), FCGMSG_GRASP_RESPONSE_T_INTERNAL, "inconsistent"},
        {loader_answer("FCGLOAD2", 1, {"one"}, true, "x"), FCGMSG_GRASP_RESPONSE_T_INTERNAL, "inconsistent"},
        {loader_answer("FCGLOAD2", 0, {}, false), FCGMSG_GRASP_RESPONSE_T_INTERNAL, "inconsistent"},
        {loader_answer("FCGLOAD1", 0, {}, false), FCGMSG_GRASP_RESPONSE_T_MESH_ERROR, "without an answer"},
    };
    int n = 0;
    for (const auto &c : cases) {
        SCOPED_TRACE("case " + std::to_string(n));
        const std::string answer = dir.write("answer" + std::to_string(n) + ".bin", c.answer);
        const std::string loader = dir.write("loader" + std::to_string(n) + ".sh", "#!/bin/sh\nexec cat " + answer + "\n");
        ++n;
        chmod(loader.c_str(), 0755);
        auto config = MemqDaemon::default_config();
        config.loader = loader;
        MemqDaemon d(config);
        RequestBuilder r(1);
        r.path(dir.path("cube.obj"));
        const Reply got = d.request(r);
        EXPECT_EQ(got.status, c.status) << got.status_message;
        EXPECT_CONTAINS(got.status_message, c.part);
        if (c.status == FCGMSG_GRASP_RESPONSE_T_OK) {
            EXPECT_EQ(got.num_faces, 4);  // the loader's tetrahedron, not the file's cube
            EXPECT_EQ(got.warnings.size(), n == 1 ? 2u : 0u);
            if (n == 1) {
                EXPECT_EQ(got.warnings[0], "hello");
                EXPECT_EQ(got.warnings[1], "\xc3\xa9t\xc3\xa9");
            }
        }
    }
}

}  // namespace
