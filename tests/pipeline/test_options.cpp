// Bad options are refused with fcg::Error (FCG_E_INVALID_ARGUMENT).
#include <atomic>
#include <limits>
#include <stdexcept>

#include "common/error.h"
#include "helpers.h"

using namespace fcg;

namespace {
void expect_bad(const pipeline::PlanOptions &o, const char *what) {
    static const polyhedron::Polyhedron cube = test::to_polyhedron(shapes::cube(1.0));
    try {
        pipeline::plan_grasps(cube, o);
        ADD_FAILURE() << "accepted bad " << what;
    } catch (const fcg::Error &e) {
        EXPECT_EQ(e.code(), FCG_E_INVALID_ARGUMENT) << what;
        EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
}
}  // namespace

TEST(PlanOptions, BadValuesThrow) {
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    pipeline::PlanOptions o;  // mu = -1 by default: required
    expect_bad(o, "mu");
    o.mu = nan; expect_bad(o, "mu");
    o.mu = inf; expect_bad(o, "mu");
    o = test::opts(0.25); o.grasp_types = 0; expect_bad(o, "grasp_types");
    o = test::opts(0.25); o.grasp_types = 8; expect_bad(o, "grasp_types");
    o = test::opts(0.25); o.cone_edges = 2; expect_bad(o, "cone_edges");
    o = test::opts(0.25); o.cone_edges = 65; expect_bad(o, "cone_edges");
    o = test::opts(0.25); o.max_face_sets_returned = 0; expect_bad(o, "max_face_sets_returned");
    o = test::opts(0.25); o.edge_margin = nan; expect_bad(o, "edge_margin");
    o = test::opts(0.25); o.center_of_mass = Eigen::Vector3d(0, nan, 0); expect_bad(o, "center_of_mass");
    // Far away: 1e153 gave "projection direction is a zero direction", 1e200
    // a non-finite work box reported as an internal error.
    for (double far : {1e153, 1e200, 1e300}) {
        o = test::opts(0.25); o.center_of_mass = Eigen::Vector3d(far, 0, 0); expect_bad(o, "more than 1000000 times");
    }
    o = test::opts(0.25); o.time_budget_s = -1; expect_bad(o, "time_budget_s");
    o = test::opts(0.25); o.time_budget_s = nan; expect_bad(o, "time_budget_s");
}

TEST(PlanOptions, DefaultsReported) {
    const auto cube = test::to_polyhedron(shapes::cube(2.0));
    const auto r = pipeline::plan_grasps(cube, test::opts(0.25));
    EXPECT_NEAR(r.stats.edge_margin, 0.02 * cube.length_scale, 1e-15);  // a cube: 2R is its diagonal
    // Elsewhere the two differ: the default follows twice the largest
    // centroid-vertex distance, not the bounding-box diagonal.
    // A right prism over the triangle (0,0) (3,0) (0,3), height 1: centroid
    // (1, 1, 0.5), farthest vertices (3,0,*) and (0,3,*) at sqrt(5.25); its
    // bounding-box diagonal is sqrt(19).
    const auto tri = test::to_polyhedron(shapes::prism({{0, 0}, {3, 0}, {0, 3}}, 0, 1));
    const auto rt = pipeline::plan_grasps(tri, test::opts(0.25));
    EXPECT_NEAR(rt.stats.edge_margin, 0.02 * 2 * std::sqrt(5.25), 1e-12);
    EXPECT_NEAR(tri.length_scale, std::sqrt(19.0), 1e-12);
    EXPECT_NEAR(r.stats.torque_scale, std::sqrt(3.0), 1e-12);  // half-diagonal of the 2-cube
    EXPECT_TRUE(r.stats.center_of_mass.isApprox(cube.center_of_mass));
    EXPECT_TRUE(r.stats.complete);
}

TEST(PlanOptions, HugeMarginExcludesEveryFace) {
    const auto cube = test::to_polyhedron(shapes::cube(1.0));
    auto o = test::opts(0.25);
    o.edge_margin = 0.6;  // more than half the edge: nothing left of any face
    const auto r = pipeline::plan_grasps(cube, o);
    EXPECT_TRUE(r.grasps.empty());
    EXPECT_EQ(r.stats.faces_excluded, 6u);
    EXPECT_EQ(r.stats.face_sets_total, 0u);
    EXPECT_FALSE(r.stats.no_grasp_reason.empty());
}

// A finely tessellated object whose every face is too small for the default
// margin: the reason names the margin and a margin that works, and that
// margin does work while a slightly larger one does not.
TEST(PlanOptions, TooSmallFacesGetAWorkableMargin) {
    const auto sphere = test::to_polyhedron(shapes::uv_sphere(25, 40));  // 1,000 faces
    const uint64_t faces = sphere.faces.size();
    auto o = test::opts(0.25);
    o.max_face_sets = 1;  // should faces be left, the search stays short
    o.edge_margin = 0.07;  // 3.5% of the diameter: wider than any face of this sphere
    const auto r = pipeline::plan_grasps(sphere, o);
    ASSERT_TRUE(r.grasps.empty());
    ASSERT_GT(r.stats.faces_excluded, faces - 4);
    const std::string &why = r.stats.no_grasp_reason;
    EXPECT_EQ(why.rfind("fewer than four faces can hold a finger after the edge margin of ", 0), 0u) << why;
    EXPECT_NE(why.find("(" + std::to_string(r.stats.faces_excluded) + " of " + std::to_string(faces) + " faces excluded)"),
              std::string::npos)
        << why;
    const std::string key = "an edge_margin of at most ";
    const size_t at = why.find(key);
    ASSERT_NE(at, std::string::npos) << why;
    const double fits = std::stod(why.substr(at + key.size()));
    ASSERT_GT(fits, 0.0);
    ASSERT_LT(fits, r.stats.edge_margin);

    o.edge_margin = fits;
    const auto ok = pipeline::plan_grasps(sphere, o);
    EXPECT_LE(ok.stats.faces_excluded, faces - 4) << "the suggested margin leaves fewer than four faces";
    EXPECT_GE(ok.stats.face_sets_total, 1u);
    o.edge_margin = fits * 1.001;
    const auto too_big = pipeline::plan_grasps(sphere, o);
    EXPECT_GT(too_big.stats.faces_excluded, faces - 4) << "the suggestion is not the largest margin that works";
    EXPECT_TRUE(too_big.grasps.empty());
}

// The margin of a reason's "at an edge_margin of Z, K of the N faces keep
// room", with K and N; false when the reason has none.
bool most_faces_hint(const std::string &why, double &margin, uint64_t &kept, uint64_t &faces) {
    const std::string key = "at an edge_margin of ";
    const size_t at = why.find(key);
    if (at == std::string::npos) return false;
    unsigned long long k = 0, n = 0;
    int end = -1;  // set only when the whole phrase matched
    if (std::sscanf(why.c_str() + at + key.size(), "%lf, %llu of the %llu faces keep room%n", &margin, &k, &n, &end) < 3 ||
        end < 0)
        return false;
    kept = k, faces = n;
    return true;
}

// A scan's triangles are smaller than the default margin (2% of its size):
// it excludes them all, and the four faces the largest workable margin
// leaves seldom hold a grasp. The reason also names a margin that keeps
// nine tenths of them room, and that margin does. (Room, not a grasp: on
// 60 scan-like meshes a search of 2 s found one at such a margin on 57.)
TEST(PlanOptions, AScanTheDefaultMarginEmptiesGetsAMarginThatKeepsMostFaces) {
    for (uint32_t seed : {1u, 2u}) {
        const auto scan = test::to_polyhedron(shapes::scanned_box(10, 0.01, seed));
        const uint64_t faces = scan.faces.size();
        auto o = test::opts(0.25);
        o.max_face_sets = 64;
        const auto r = pipeline::plan_grasps(scan, o);
        ASSERT_TRUE(r.grasps.empty());
        ASSERT_GT(r.stats.faces_excluded, faces - 4);
        double margin = 0;
        uint64_t kept = 0, of = 0;
        ASSERT_TRUE(most_faces_hint(r.stats.no_grasp_reason, margin, kept, of)) << r.stats.no_grasp_reason;
        EXPECT_EQ(of, faces);
        EXPECT_GE(10 * kept, 9 * faces);
        EXPECT_LT(margin, r.stats.edge_margin);
        o.edge_margin = margin;
        const auto at = pipeline::plan_grasps(scan, o);
        EXPECT_EQ(at.stats.faces_excluded, faces - kept) << "the hint's count is not the planner's";
        // A little more excludes more: the hint is within a fifth of the
        // largest margin that keeps nine tenths.
        o.edge_margin = 1.25 * margin;
        EXPECT_GT(10 * pipeline::plan_grasps(scan, o).stats.faces_excluded, faces);
    }
}

// With four faces or more left but most excluded, the reason says so after
// why no grasp came, and names the margin that keeps most of them.
TEST(PlanOptions, AMarginThatExcludesMostFacesIsNamedAfterTheReason) {
    const auto sphere = test::to_polyhedron(shapes::uv_sphere(25, 40));  // 1,000 faces
    const uint64_t faces = sphere.faces.size();
    auto o = test::opts(0.0);  // frictionless: never a grasp
    o.max_face_sets = 100;
    o.edge_margin = 0.06;
    const auto r = pipeline::plan_grasps(sphere, o);
    ASSERT_TRUE(r.grasps.empty());
    ASSERT_GT(2 * r.stats.faces_excluded, faces);
    ASSERT_LE(r.stats.faces_excluded, faces - 4);
    const std::string &why = r.stats.no_grasp_reason;
    const std::string excluded = "; the edge margin of 0.06 excluded " + std::to_string(r.stats.faces_excluded) +
                                 " of the " + std::to_string(faces) + " faces, and ";
    EXPECT_NE(why.find(excluded), std::string::npos) << why;
    double margin = 0;
    uint64_t kept = 0, of = 0;
    ASSERT_TRUE(most_faces_hint(why, margin, kept, of)) << why;
    EXPECT_EQ(of, faces);
    EXPECT_GE(10 * kept, 9 * faces);
    o.edge_margin = margin;
    EXPECT_EQ(pipeline::plan_grasps(sphere, o).stats.faces_excluded, faces - kept);
    // Fewer than half excluded: no such hint.
    o.edge_margin = 0.001;
    const auto few = pipeline::plan_grasps(sphere, o);
    ASSERT_LT(2 * few.stats.faces_excluded, faces);
    EXPECT_EQ(few.stats.no_grasp_reason.find("at an edge_margin of"), std::string::npos) << few.stats.no_grasp_reason;
}

TEST(PlanOptions, CubeMarginSuggestionIsHalfTheEdge) {
    // Huge margin on the unit cube: every face excluded; 0.5 (half the edge) is the bound.
    const auto cube = test::to_polyhedron(shapes::cube(1.0));
    auto o = test::opts(0.25);
    o.edge_margin = 0.6;
    const auto r = pipeline::plan_grasps(cube, o);
    const std::string key = "an edge_margin of at most ";
    const size_t at = r.stats.no_grasp_reason.find(key);
    ASSERT_NE(at, std::string::npos) << r.stats.no_grasp_reason;
    const double fits = std::stod(r.stats.no_grasp_reason.substr(at + key.size()));
    EXPECT_LE(fits, 0.5);
    EXPECT_GT(fits, 0.499);
}

TEST(PlanOptions, MaxFaceSetsStopsEarly) {
    const auto cube = test::to_polyhedron(shapes::cube(1.0));
    auto o = test::opts(0.25);
    o.max_face_sets = 3;
    const auto r = pipeline::plan_grasps(cube, o);
    EXPECT_FALSE(r.stats.complete);
    EXPECT_EQ(r.stats.face_sets_examined, 3u);
}

// A search stopped early says so in its reason: how far it got, or that the
// time budget went before the first set (preparing 1,000 faces takes longer
// than a microsecond).
TEST(PlanOptions, AStoppedSearchSaysHowFarItGot) {
    const auto cube = test::to_polyhedron(shapes::cube(1.0));
    auto o = test::opts(0.0);
    o.max_face_sets = 3;
    EXPECT_EQ(pipeline::plan_grasps(cube, o).stats.no_grasp_reason,
              "no face set passed orientation (the search stopped after 3 of 15 face sets)");
    const auto sphere = test::to_polyhedron(shapes::uv_sphere(20, 52));
    auto b = test::opts(0.25);
    b.edge_margin = 0;
    b.time_budget_s = 1e-6;
    const auto r = pipeline::plan_grasps(sphere, b);
    ASSERT_EQ(r.stats.face_sets_examined, 0u);
    EXPECT_EQ(r.stats.no_grasp_reason,
              "the search stopped before it examined a face set: the time budget went on preparing the faces (or "
              "the progress callback stopped it)");
}

// A progress callback's exception comes out of plan_grasps, and the other
// worker stops at its next face set rather than running the search to its
// end. The callback throws on its 20th call, when both workers are well into
// the search; the other worker calls it before each of its sets, so without
// the stop it would call it some 2,000 more times (a few calls may slip in
// while the exception unwinds).
TEST(PlanOptions, AThrowingProgressCallbackStopsEveryWorker) {
    const auto sphere = test::to_polyhedron(shapes::uv_sphere(8, 12));
    auto o = test::opts(0.25);
    o.threads = 2;
    o.max_face_sets = 4000;
    o.use_symmetry = false;
    o.progress_interval_s = 1e-9;
    std::atomic<int> calls{0}, calls_after{0};
    std::atomic<bool> thrown{false};
    o.progress = [&](const pipeline::SearchProgress &) {
        if (++calls < 20) return false;
        if (thrown.exchange(true)) {
            ++calls_after;
            return false;
        }
        throw std::runtime_error("stop here");
    };
    try {
        (void)pipeline::plan_grasps(sphere, o);
        ADD_FAILURE() << "nothing thrown";
    } catch (const std::runtime_error &e) {
        EXPECT_STREQ(e.what(), "stop here");
    }
    EXPECT_GE(calls.load(), 20);
    EXPECT_LT(calls_after.load(), 200) << "the other worker kept searching";
}

// Frictionless contacts: the regular tetrahedron's normals span R^3 without
// friction, so its one face set passes orientation and position, but four
// frictionless contacts give four wrenches, which cannot span R^6: every
// constructed grasp fails verification and none is returned.
TEST(PlanOptions, FrictionlessGraspsAllFailVerification) {
    const auto tetra = test::to_polyhedron(shapes::tetrahedron(1.0));
    const auto r = pipeline::plan_grasps(tetra, test::opts(0.0));
    EXPECT_EQ(r.stats.orientation_ok, 1u);
    EXPECT_EQ(r.stats.position_ok, 1u);
    EXPECT_TRUE(r.grasps.empty());
    EXPECT_GE(r.stats.verification_rejected, 1u);
    EXPECT_EQ(r.stats.no_grasp_reason, "every constructed grasp failed verification");
}

// The search takes faces in farthest-point order of their normals, so even
// the first few sets of a 160-face sphere have spread normals: a search
// capped at 10 sets finds grasps (in face-id order all of the first sets
// would share three neighbouring faces at the pole, with normals in one
// small cap, and fail orientation).
TEST(PlanOptions, CappedSearchMeetsSpreadSetsFirst) {
    const auto sphere = test::to_polyhedron(shapes::uv_sphere(10, 16));
    ASSERT_EQ(sphere.faces.size(), 160u);
    auto o = test::opts(0.25);
    o.max_face_sets = 10;
    const auto r = pipeline::plan_grasps(sphere, o);
    EXPECT_EQ(r.stats.face_sets_examined, 10u);
    EXPECT_GE(r.stats.orientation_ok, 5u);
    ASSERT_FALSE(r.grasps.empty()) << r.stats.no_grasp_reason;
    for (const auto &g : r.grasps) test::expect_valid_grasp(sphere, g, r.stats.edge_margin);
}

// A regulus needs room beside the flat-pencil points for its offset. On the
// unit cube at an edge margin of 0.499999 every face keeps a square of side
// 2e-6, too small for an offset of at least 1e-6 of the object's size: with
// only the regulus asked for, the valid sets give no grasp to verify, and
// the reason says the regulus had no room. The same sets give a flat pencil,
// and at 0.49999, which leaves squares ten times as wide, a regulus.
TEST(PlanOptions, ARegulusWithNoRoomSaysSo) {
    const auto cube = test::to_polyhedron(shapes::cube(1.0));
    auto o = test::opts(0.25);
    o.grasp_types = unsigned(pipeline::GraspType::kRegulus);
    o.edge_margin = 0.499999;
    const auto r = pipeline::plan_grasps(cube, o);
    EXPECT_TRUE(r.grasps.empty());
    EXPECT_GT(r.stats.position_ok, 0u);
    EXPECT_EQ(r.stats.verification_rejected, 0u);
    const std::string head = "no grasp could be constructed on the valid face sets taken (on ";
    const std::string &why = r.stats.no_grasp_reason;
    ASSERT_EQ(why.rfind(head, 0), 0u) << why;
    const unsigned long sets = std::stoul(why.substr(head.size()));
    EXPECT_GE(sets, 1u);
    EXPECT_LE(sets, r.stats.position_ok);
    EXPECT_NE(why.find(" of them the shrunk faces left a regulus no room for its offset; a smaller edge_margin "
                       "leaves more)"),
              std::string::npos)
        << why;

    auto pencil = o;
    pencil.grasp_types = unsigned(pipeline::GraspType::kFlatPencil);
    const auto p = pipeline::plan_grasps(cube, pencil);
    ASSERT_FALSE(p.grasps.empty()) << p.stats.no_grasp_reason;
    EXPECT_EQ(p.grasps[0].type, pipeline::GraspType::kFlatPencil);

    auto roomier = o;
    roomier.edge_margin = 0.49999;
    const auto q = pipeline::plan_grasps(cube, roomier);
    ASSERT_FALSE(q.grasps.empty()) << q.stats.no_grasp_reason;
    EXPECT_EQ(q.grasps[0].type, pipeline::GraspType::kRegulus);
}
