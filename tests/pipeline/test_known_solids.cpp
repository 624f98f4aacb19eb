// The pipeline on solids whose answer is known.
#include <Eigen/Geometry>
#include <cstdio>

#include "helpers.h"

using namespace fcg;
using pipeline::GraspType;

namespace {
void print_stats(const char *name, const pipeline::PlanResult &r) {
    const auto &s = r.stats;
    std::printf("[%s] sets %llu examined %llu orient_ok %llu pos_ok %llu conc_ok %llu rejected %llu grasps %zu | "
                "orient %.4fs position %.4fs quality %.4fs contacts %.4fs verify %.4fs total %.4fs\n",
                name, (unsigned long long)s.face_sets_total, (unsigned long long)s.face_sets_examined,
                (unsigned long long)s.orientation_ok, (unsigned long long)s.position_ok,
                (unsigned long long)s.concurrent_ok, (unsigned long long)s.verification_rejected, r.grasps.size(),
                s.time_orientation_s, s.time_position_s, s.time_quality_s, s.time_contacts_s,
                s.time_verification_s, s.time_total_s);
}
}  // namespace

TEST(KnownSolids, CubeAllSetsPassOrientation) {
    const auto cube = test::to_polyhedron(shapes::cube(1.0));
    const auto r = pipeline::plan_grasps(cube, test::opts(0.25));
    print_stats("cube", r);
    EXPECT_EQ(r.stats.face_sets_total, 15u);
    EXPECT_EQ(r.stats.face_sets_examined, 15u);
    EXPECT_EQ(r.stats.orientation_ok, 15u);
    EXPECT_TRUE(r.stats.complete);
    ASSERT_FALSE(r.grasps.empty()) << r.stats.no_grasp_reason;
    for (const auto &g : r.grasps) test::expect_valid_grasp(cube, g, r.stats.edge_margin);
}

TEST(KnownSolids, CubeFrictionlessHasNoGrasp) {
    const auto cube = test::to_polyhedron(shapes::cube(1.0));
    const auto r = pipeline::plan_grasps(cube, test::opts(0.0));
    EXPECT_EQ(r.stats.orientation_ok, 0u);
    EXPECT_TRUE(r.grasps.empty());
    EXPECT_EQ(r.stats.no_grasp_reason, "no face set passed orientation");
}

// In floats (an STL), turned and far from the origin, the regular
// tetrahedron's one set has c_d off c_m by the rounding only, and still
// q1 = 1 and Q = 1: d_c ~1e-7 used to count, giving Q = 0.
TEST(KnownSolids, FloatTetrahedronKeepsQualityOne) {
    for (double shift : {0.0, 3.0, 300.0}) {
        shapes::Mesh m = shapes::tetrahedron(2.0);
        const Eigen::Matrix3d R = Eigen::Quaterniond(0.7, 0.2, -0.5, 0.4).normalized().toRotationMatrix();
        for (auto &v : m.vertices) {
            const Eigen::Vector3d x = R * Eigen::Vector3d(v[0], v[1], v[2]) + shift * Eigen::Vector3d(0.6, 0.64, -0.48);
            v = {shapes::round_to_float(x.x()), shapes::round_to_float(x.y()), shapes::round_to_float(x.z())};
        }
        const auto r = pipeline::plan_grasps(test::to_polyhedron(m), test::opts(0.25));
        ASSERT_FALSE(r.grasps.empty()) << "shift " << shift;
        for (const auto &g : r.grasps) {
            EXPECT_NEAR(g.q1, 1.0, 1e-12) << "shift " << shift;
            EXPECT_NEAR(g.quality, 1.0, 1e-4) << "shift " << shift;  // q3: the float normals are rounded
        }
    }
}

TEST(KnownSolids, TetrahedronConcurrentAtFaceCentroids) {
    const auto tet = test::to_polyhedron(shapes::transformed(shapes::tetrahedron(2.0), 1.0, {0.3, -0.2, 0.5}));
    const auto r = pipeline::plan_grasps(tet, test::opts(0.25));
    print_stats("tetrahedron", r);
    EXPECT_EQ(r.stats.face_sets_total, 1u);
    EXPECT_EQ(r.stats.concurrent_ok, 1u);
    const pipeline::Grasp *conc = nullptr;
    for (const auto &g : r.grasps) {
        test::expect_valid_grasp(tet, g, r.stats.edge_margin);
        if (g.type == GraspType::kConcurrent) conc = &g;
    }
    ASSERT_NE(conc, nullptr);
    // By symmetry n_f = n and c_m is inside D_T, so P_I = c_m and the contacts
    // are the face centroids (tolerance 1e-6 x size: n_f comes from an LP).
    const double tol = 1e-6 * tet.length_scale;
    std::array<Eigen::Vector3d, 4> p, d;
    for (int i = 0; i < 4; ++i) {
        const auto &f = tet.faces[conc->contacts[i].face];
        Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
        for (const auto &v : f.loops[0]) centroid += v;
        centroid /= double(f.loops[0].size());
        EXPECT_LT((conc->contacts[i].point - centroid).norm(), tol) << "face " << conc->contacts[i].face;
        p[i] = conc->contacts[i].point;
        d[i] = conc->contacts[i].force_direction;
    }
    Eigen::Vector3d meet;
    EXPECT_LT(test::lines_meet(p, d, {0, 1, 2, 3}, &meet), tol);
    EXPECT_LT((meet - tet.center_of_mass).norm(), tol);
    // All three types on the one set.
    std::set<GraspType> types;
    for (const auto &g : r.grasps) types.insert(g.type);
    EXPECT_EQ(types.size(), 3u);
    // The one set is its own d_max and V_max, and its c_d is c_m by
    // symmetry: q1 = q2 = 1 (q1 is not (d_max - d_c) / d_max of rounding
    // noise), Q = q3; and n_f = n gives V_e = 1/3, q3 = 1. Also where the
    // solid is not moved (its c_d then missed c_m by more, and Q was 0).
    const auto plain = test::to_polyhedron(shapes::tetrahedron(1.0));
    for (const auto &res : {r, pipeline::plan_grasps(plain, test::opts(0.25))}) {
        ASSERT_FALSE(res.grasps.empty());
        for (const auto &g : res.grasps) {
            EXPECT_EQ(g.q1, 1.0);
            EXPECT_EQ(g.q2, 1.0);
            EXPECT_NEAR(g.q3, 1.0, 1e-6);
            EXPECT_EQ(g.quality, g.q1 * g.q2 * g.q3);
        }
    }
}

TEST(KnownSolids, TypesMaskAndBestK) {
    const auto obj = test::to_polyhedron(shapes::box({1.0, 2.0, 3.0}, {0, 0, 0}));
    auto o = test::opts(0.25, 3);
    o.grasp_types = unsigned(GraspType::kFlatPencil);
    const auto r = pipeline::plan_grasps(obj, o);
    ASSERT_FALSE(r.grasps.empty()) << r.stats.no_grasp_reason;
    std::set<std::array<uint32_t, 4>> sets;
    for (const auto &g : r.grasps) {
        EXPECT_EQ(g.type, GraspType::kFlatPencil);
        test::expect_valid_grasp(obj, g, r.stats.edge_margin);
        sets.insert(g.faces);
    }
    EXPECT_LE(sets.size(), 3u);
    for (size_t i = 1; i < r.grasps.size(); ++i) EXPECT_GE(r.grasps[i - 1].quality, r.grasps[i].quality);
}

TEST(KnownSolids, RhombicuboctahedronDeterministic) {
    const auto obj = test::to_polyhedron(shapes::rhombicuboctahedron(1.0));
    ASSERT_EQ(obj.faces.size(), 26u);
    auto o = test::opts(0.25, 2);
    const auto a = pipeline::plan_grasps(obj, o);
    print_stats("rhombicuboctahedron", a);
    o.threads = 1;
    const auto b = pipeline::plan_grasps(obj, o);
    ASSERT_FALSE(a.grasps.empty()) << a.stats.no_grasp_reason;
    ASSERT_EQ(a.grasps.size(), b.grasps.size());
    EXPECT_EQ(a.stats.orientation_ok, b.stats.orientation_ok);
    EXPECT_EQ(a.stats.position_ok, b.stats.position_ok);
    for (size_t i = 0; i < a.grasps.size(); ++i) {
        const auto &x = a.grasps[i], &y = b.grasps[i];
        EXPECT_EQ(x.type, y.type);
        EXPECT_EQ(x.faces, y.faces);
        EXPECT_EQ(x.quality, y.quality);
        EXPECT_EQ(x.epsilon, y.epsilon);
        EXPECT_EQ(x.regulus_offset, y.regulus_offset);
        for (int k = 0; k < 4; ++k) EXPECT_EQ(x.contacts[k].point, y.contacts[k].point);
        test::expect_valid_grasp(obj, x, a.stats.edge_margin);
    }
}
