// Scoring four contacts through the C API: known force-closure answers,
// snapping onto an object, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

#include "test_support.h"

namespace {

// The regular tetrahedron of fcg::shapes (corners at alternate cube corners):
// face centres and inward normals.
void tetra_contacts(double points[12], double normals[12]) {
    const double c[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    for (int f = 0; f < 4; ++f)
        for (int k = 0; k < 3; ++k) {
            // The face opposite corner f has its centre at -c_f / 3 and inward normal c_f / |c_f|.
            points[3 * f + k] = -c[f][k] / 3.0 * (2 * std::sqrt(2.0) / (2 * std::sqrt(2.0)));
            normals[3 * f + k] = c[f][k] / std::sqrt(3.0);
        }
}

fcg_score_options options(double mu) {
    fcg_score_options o;
    fcg_score_options_init(&o, sizeof o);
    o.mu = mu;
    o.torque_scale = std::sqrt(3.0);  // corner distance
    return o;
}

TEST(Score, TetrahedronFaceCentresAreForceClosureWithFriction) {
    double p[12], n[12];
    tetra_contacts(p, n);
    fcg_contact_score s{};
    s.struct_size = sizeof s;
    auto o = options(0.25);
    ASSERT_EQ(fcg_score_contacts(&s, p, n, &o), FCG_OK) << fcg_last_error();
    EXPECT_EQ(s.force_closure, 1u);
    EXPECT_GT(s.epsilon, 1e-3);
    const double eps_025 = s.epsilon;
    o.mu = 0.5;
    ASSERT_EQ(fcg_score_contacts(&s, p, n, &o), FCG_OK);
    EXPECT_GT(s.epsilon, eps_025);  // more friction, a larger margin
    o.mu = 0;  // four frictionless contacts never hold an object
    ASSERT_EQ(fcg_score_contacts(&s, p, n, &o), FCG_OK);
    EXPECT_EQ(s.force_closure, 0u);
    EXPECT_LE(s.epsilon, 0.0);
}

TEST(Score, NormalsAreNormalised) {
    double p[12], n[12];
    tetra_contacts(p, n);
    fcg_contact_score a{}, b{};
    a.struct_size = b.struct_size = sizeof a;
    auto o = options(0.3);
    ASSERT_EQ(fcg_score_contacts(&a, p, n, &o), FCG_OK);
    for (double &x : n) x *= 7.5;
    ASSERT_EQ(fcg_score_contacts(&b, p, n, &o), FCG_OK);
    EXPECT_NEAR(a.epsilon, b.epsilon, 1e-12);
}

// Any finite non-zero length will do: 1e-200 and 1e200 times the normals
// score as the unit ones (their squares under- and overflow).
TEST(Score, NormalsOfAnyFiniteLengthAreNormalised) {
    double p[12], n[12], scaled[12];
    tetra_contacts(p, n);
    fcg_contact_score unit{};
    unit.struct_size = sizeof unit;
    const auto o = options(0.25);
    ASSERT_EQ(fcg_score_contacts(&unit, p, n, &o), FCG_OK);
    for (double f : {1e-300, 1e-200, 1e-160, 1e-3, 1e3, 1e155, 1e200, 1e300}) {
        for (int k = 0; k < 12; ++k) scaled[k] = n[k] * f;
        fcg_contact_score s{};
        s.struct_size = sizeof s;
        ASSERT_EQ(fcg_score_contacts(&s, p, scaled, &o), FCG_OK) << f << ": " << fcg_last_error();
        EXPECT_EQ(s.force_closure, unit.force_closure) << f;
        EXPECT_NEAR(s.epsilon, unit.epsilon, 1e-12) << f;
    }
}

TEST(Score, OnObjectSnapsPointsToFaces) {
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::tetrahedron(2 * std::sqrt(2.0)));
    ASSERT_NE(obj, nullptr);
    double p[12], n[12];
    tetra_contacts(p, n);
    // Lift the points off the surface a little (outward): snapping puts them back.
    for (int i = 0; i < 12; ++i) p[i] -= 1e-4 * n[i];
    fcg_contact_score s{};
    s.struct_size = sizeof s;
    auto o = options(0.25);
    uint32_t faces[4] = {99, 99, 99, 99};
    ASSERT_EQ(fcg_score_contacts_on_object(&s, faces, obj, p, &o), FCG_OK) << fcg_last_error();
    EXPECT_EQ(s.force_closure, 1u);
    EXPECT_NEAR(s.torque_scale, std::sqrt(3.0), 1e-12);  // corner distance from the centroid
    for (int i = 0; i < 4; ++i) {
        double nf[3];
        fcg_object_face_normal(nf, obj, faces[i]);
        EXPECT_NEAR(nf[0] * n[3 * i] + nf[1] * n[3 * i + 1] + nf[2] * n[3 * i + 2], 1.0, 1e-9) << "contact " << i;
    }
    // Against the free-standing score with the same contacts: the same epsilon.
    fcg_contact_score direct{};
    direct.struct_size = sizeof direct;
    tetra_contacts(p, n);
    ASSERT_EQ(fcg_score_contacts(&direct, p, n, &o), FCG_OK);
    EXPECT_NEAR(direct.epsilon, s.epsilon, 1e-9);
    // A point in mid-air is refused, with the distance named, and neither
    // out nor out_faces is touched (point 3 fails after 0..2 were snapped).
    p[9] = 5;
    uint32_t kept[4] = {7, 7, 7, 7};
    const fcg_contact_score before = s;
    EXPECT_EQ(fcg_score_contacts_on_object(&s, kept, obj, p, &o), FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_object_last_error(obj), "point 3 is");
    for (uint32_t f : kept) EXPECT_EQ(f, 7u);
    EXPECT_EQ(std::memcmp(&s, &before, sizeof s), 0);
    fcg_object_destroy(obj);
}

// A point on an edge two faces share: the nearest-face search takes the lower
// id, fcg_score_contacts_on_faces the face given, as the free-standing score
// with that face's normal has it. A planned grasp scored on its own faces
// gets its epsilon.
TEST(Score, OnFacesScoresEachPointOnTheFaceGiven) {
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::box({1, 1, 1}, {0, 0, 0}));
    ASSERT_NE(obj, nullptr);
    auto face_along = [&](double x, double y, double z) {  // the face whose inward normal is (x, y, z)
        for (uint32_t f = 0; f < 6; ++f) {
            double nf[3];
            fcg_object_face_normal(nf, obj, f);
            if (nf[0] * x + nf[1] * y + nf[2] * z > 0.99) return f;
        }
        return 99u;
    };
    const uint32_t xp = face_along(-1, 0, 0), xm = face_along(1, 0, 0), yp = face_along(0, -1, 0),
                   ym = face_along(0, 1, 0), zp = face_along(0, 0, -1);
    ASSERT_TRUE(xp < 6 && xm < 6 && yp < 6 && ym < 6 && zp < 6);
    // Contact 3 on the edge of y- and z+.
    const double p[12] = {0.5, 0.1, -0.2, -0.5, -0.1, 0.2, 0.15, 0.5, 0.1, 0.1, -0.5, 0.5};
    auto o = options(0.5);
    fcg_contact_score near{};
    near.struct_size = sizeof near;
    uint32_t snapped[4];
    ASSERT_EQ(fcg_score_contacts_on_object(&near, snapped, obj, p, &o), FCG_OK) << fcg_last_error();
    EXPECT_EQ(snapped[3], std::min(ym, zp));
    for (const uint32_t edge_face : {ym, zp}) {
        const uint32_t faces[4] = {xp, xm, yp, edge_face};
        fcg_contact_score s{};
        s.struct_size = sizeof s;
        ASSERT_EQ(fcg_score_contacts_on_faces(&s, obj, p, faces, &o), FCG_OK) << fcg_object_last_error(obj);
        double n[12];
        for (int i = 0; i < 4; ++i) fcg_object_face_normal(n + 3 * i, obj, faces[i]);
        auto free_o = options(0.5);
        free_o.torque_scale = s.torque_scale;  // the object's: sqrt(3)/2 about its centroid
        fcg_contact_score direct{};
        direct.struct_size = sizeof direct;
        ASSERT_EQ(fcg_score_contacts(&direct, p, n, &free_o), FCG_OK);
        EXPECT_NEAR(s.torque_scale, std::sqrt(0.75), 1e-12);
        EXPECT_EQ(s.force_closure, direct.force_closure) << "edge face " << edge_face;
        EXPECT_NEAR(s.epsilon, direct.epsilon, 1e-12) << "edge face " << edge_face;
        if (edge_face == snapped[3]) EXPECT_EQ(s.epsilon, near.epsilon);
        else EXPECT_GT(std::abs(s.epsilon - near.epsilon), 1e-3) << "the other face gives another grasp";
    }
    // A point off the face given is refused, naming both; so is a face id
    // past the object's, and no faces at all.
    fcg_contact_score s{};
    s.struct_size = sizeof s;
    const uint32_t wrong[4] = {xm, xm, yp, zp};
    EXPECT_EQ(fcg_score_contacts_on_faces(&s, obj, p, wrong, &o), FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_object_last_error(obj), "point 0 is 1 from face " + std::to_string(xm) + ", the face given for it");
    const uint32_t past[4] = {xp, 6, yp, zp};
    EXPECT_EQ(fcg_score_contacts_on_faces(&s, obj, p, past, &o), FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_object_last_error(obj), "faces[1] is 6, and the object has 6 faces");
    EXPECT_EQ(fcg_score_contacts_on_faces(&s, obj, p, nullptr, &o), FCG_E_INVALID_ARGUMENT);
    EXPECT_EQ(fcg_score_contacts_on_faces(&s, nullptr, p, wrong, &o), FCG_E_INVALID_ARGUMENT);

    // Every grasp of a plan with no edge margin, on its own faces: its epsilon.
    fcg_plan_options po;
    fcg_plan_options_init(&po, sizeof po);
    po.mu = 0.5;
    po.edge_margin = 0;
    po.max_face_sets_returned = 15;
    fcg_plan_result *r = nullptr;
    ASSERT_EQ(fcg_plan_grasps(&r, obj, &po), FCG_OK) << fcg_last_error();
    size_t count = 0;
    fcg_plan_result_grasp_count(&count, r);
    ASSERT_GT(count, 0u);
    for (size_t i = 0; i < count; ++i) {
        fcg_grasp g{};
        g.struct_size = sizeof g;
        ASSERT_EQ(fcg_plan_result_grasp(&g, r, i), FCG_OK);
        ASSERT_EQ(fcg_score_contacts_on_faces(&s, obj, (const double *)g.points, g.faces, &o), FCG_OK);
        EXPECT_EQ(s.force_closure, 1u) << "grasp " << i;
        EXPECT_NEAR(s.epsilon, g.epsilon, 1e-9) << "grasp " << i;
    }
    fcg_plan_result_destroy(r);
    fcg_object_destroy(obj);
}

// A plan with a centre of mass of its own, scored back on the object about
// that centre: the plan's epsilon, torques divided by the largest distance
// from that centre to a vertex; without has_center_of_mass (or from a caller
// whose struct ends before it) the volume centroid, as before.
TEST(Score, OnObjectTakesTheCentreOfMassAPlanWasGiven) {
    const fcg::shapes::Mesh box = fcg::shapes::box({2, 1, 0.5}, {0, 0, 0});
    fcg_object *obj = fcg::test::from_mesh(box);
    ASSERT_NE(obj, nullptr);
    const double com[3] = {0.3, -0.1, 0.05};
    fcg_plan_options po;
    fcg_plan_options_init(&po, sizeof po);
    po.mu = 0.5;
    po.has_center_of_mass = 1;
    for (int k = 0; k < 3; ++k) po.center_of_mass[k] = com[k];
    fcg_plan_result *r = nullptr;
    ASSERT_EQ(fcg_plan_grasps(&r, obj, &po), FCG_OK) << fcg_last_error();
    size_t count = 0;
    fcg_plan_result_grasp_count(&count, r);
    ASSERT_GT(count, 0u);
    double farthest = 0;
    for (const auto &v : box.vertices)
        farthest = std::max(farthest, std::hypot(v[0] - com[0], v[1] - com[1], v[2] - com[2]));
    for (size_t i = 0; i < count; ++i) {
        fcg_grasp g{};
        g.struct_size = sizeof g;
        ASSERT_EQ(fcg_plan_result_grasp(&g, r, i), FCG_OK);
        fcg_score_options o;
        fcg_score_options_init(&o, sizeof o);
        EXPECT_EQ(o.has_center_of_mass, 0u);
        o.mu = 0.5;
        o.has_center_of_mass = 1;
        for (int k = 0; k < 3; ++k) o.center_of_mass[k] = com[k];
        fcg_contact_score s{};
        s.struct_size = sizeof s;
        ASSERT_EQ(fcg_score_contacts_on_object(&s, nullptr, obj, (const double *)g.points, &o), FCG_OK)
            << fcg_object_last_error(obj);
        EXPECT_EQ(s.force_closure, 1u) << "grasp " << i;
        EXPECT_NEAR(s.epsilon, g.epsilon, 1e-9) << "grasp " << i;
        EXPECT_NEAR(s.torque_scale, farthest, 1e-12);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(s.center_of_mass[k], com[k]);
        // About the centroid instead: another torque scale and epsilon.
        fcg_contact_score c{};
        c.struct_size = sizeof c;
        o.has_center_of_mass = 0;
        ASSERT_EQ(fcg_score_contacts_on_object(&c, nullptr, obj, (const double *)g.points, &o), FCG_OK);
        EXPECT_NEAR(c.torque_scale, std::hypot(1.0, 0.5, 0.25), 1e-12);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(c.center_of_mass[k], 0, 1e-12);
        EXPECT_GT(std::abs(c.epsilon - s.epsilon), 1e-6) << "grasp " << i;
        // A caller whose struct ends before the field: the centroid, whatever lies beyond.
        fcg_contact_score old{};
        old.struct_size = sizeof old;
        o.has_center_of_mass = 1;
        o.struct_size = offsetof(fcg_score_options, has_center_of_mass);
        ASSERT_EQ(fcg_score_contacts_on_object(&old, nullptr, obj, (const double *)g.points, &o), FCG_OK);
        EXPECT_EQ(old.epsilon, c.epsilon);
    }
    fcg_plan_result_destroy(r);
    fcg_object_destroy(obj);
}

TEST(Score, OnObjectRefusesABadCentreOfMass) {
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::tetrahedron(2 * std::sqrt(2.0)));
    ASSERT_NE(obj, nullptr);
    double p[12], n[12];
    tetra_contacts(p, n);
    fcg_contact_score s{};
    s.struct_size = sizeof s;
    auto o = options(0.25);
    o.has_center_of_mass = 2;
    EXPECT_EQ(fcg_score_contacts_on_object(&s, nullptr, obj, p, &o), FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_object_last_error(obj), "has_center_of_mass is 2: it must be 0 or 1");
    o.has_center_of_mass = 1;
    o.center_of_mass[1] = NAN;
    EXPECT_EQ(fcg_score_contacts_on_object(&s, nullptr, obj, p, &o), FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_object_last_error(obj), "center_of_mass must be finite");
    o.center_of_mass[1] = 1e9;
    EXPECT_EQ(fcg_score_contacts_on_object(&s, nullptr, obj, p, &o), FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_object_last_error(obj), "more than 1000000 times its size");
    // The same point the planner takes is refused by it the same way.
    fcg_plan_options po;
    fcg_plan_options_init(&po, sizeof po);
    po.mu = 0.25;
    po.has_center_of_mass = 1;
    po.center_of_mass[1] = 1e9;
    fcg_plan_result *r = nullptr;
    EXPECT_EQ(fcg_plan_grasps(&r, obj, &po), FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_object_last_error(obj), "more than 1000000 times its size");
    fcg_object_destroy(obj);
}

TEST(Score, BadInput) {
    double p[12], n[12];
    tetra_contacts(p, n);
    fcg_contact_score s{};
    s.struct_size = sizeof s;
    fcg_score_options o;
    fcg_score_options_init(&o, sizeof o);
    EXPECT_EQ(fcg_score_contacts(&s, p, n, &o), FCG_E_INVALID_ARGUMENT);  // mu not set
    EXPECT_CONTAINS(fcg_last_error(), "mu is not set");
    o.mu = -0.1;
    EXPECT_EQ(fcg_score_contacts(&s, p, n, &o), FCG_E_INVALID_ARGUMENT);
    o.mu = INFINITY;
    EXPECT_EQ(fcg_score_contacts(&s, p, n, &o), FCG_E_INVALID_ARGUMENT);
    o.mu = 0.25;
    o.cone_edges = 2;
    EXPECT_EQ(fcg_score_contacts(&s, p, n, &o), FCG_E_INVALID_ARGUMENT);
    o.cone_edges = 8;
    o.torque_scale = 0;
    EXPECT_EQ(fcg_score_contacts(&s, p, n, &o), FCG_E_INVALID_ARGUMENT);
    o.torque_scale = 1;
    n[4] = NAN;
    EXPECT_EQ(fcg_score_contacts(&s, p, n, &o), FCG_E_INVALID_ARGUMENT);
    tetra_contacts(p, n);
    n[3] = n[4] = n[5] = 0;
    EXPECT_EQ(fcg_score_contacts(&s, p, n, &o), FCG_E_INVALID_ARGUMENT);
    EXPECT_EQ(fcg_score_contacts(&s, nullptr, n, &o), FCG_E_INVALID_ARGUMENT);
    EXPECT_EQ(fcg_score_contacts(&s, p, n, nullptr), FCG_E_INVALID_ARGUMENT);
    // Lever arms of more than 1e8 torque scales (or none finite) are refused, not scored 0.
    tetra_contacts(p, n);
    for (const auto &[scale, centre] : {std::pair<double, double>{1e-300, 0}, {1e-9, 0}, {1, 1e300}, {1, 1e9}}) {
        o.torque_scale = scale;
        o.center_of_mass[0] = centre;
        EXPECT_EQ(fcg_score_contacts(&s, p, n, &o), FCG_E_INVALID_ARGUMENT) << scale << " " << centre;
        EXPECT_CONTAINS(fcg_last_error(), "torque_scales (at most 100000000)");
    }
    o.torque_scale = 1e-3;  // arms of ~600: fine
    o.center_of_mass[0] = 0;
    EXPECT_EQ(fcg_score_contacts(&s, p, n, &o), FCG_OK) << fcg_last_error();
}

}  // namespace
