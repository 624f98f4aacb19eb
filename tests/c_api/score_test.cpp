// Scoring four contacts through the C API: known force-closure answers,
// snapping onto an object, and bad input.
#include <gtest/gtest.h>

#include <cmath>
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
    // A point in mid-air is refused, with the distance named.
    p[0] = 5;
    EXPECT_EQ(fcg_score_contacts_on_object(&s, faces, obj, p, &o), FCG_E_INVALID_ARGUMENT);
    EXPECT_CONTAINS(fcg_object_last_error(obj), "point 0 is");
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
}

}  // namespace
