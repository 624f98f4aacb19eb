// The regulus on sets of small faces. Its lines pass d either side of the
// meeting points of a flat pencil; the flat-pencil grasp's lie next to
// C_D's boundary when c_m is outside C_D, and on scans, whose pair regions
// are thin, often on a side of a pair region along its force plane's
// normal, where no offset fits: 41 of the 84 scans below returned a
// flat-pencil grasp and no regulus for their best set, and counted the
// regulus as rejected by verification though none was built.
#include <gtest/gtest.h>

#include "helpers.h"
#include "pipeline/planner.h"

namespace {

using fcg::pipeline::GraspType;

void expect_every_type_of_the_best_set(const fcg::polyhedron::Polyhedron &object) {
    auto o = fcg::test::opts(0.25);
    o.edge_margin = 0.001;
    o.max_face_sets = 64;
    o.threads = 1;
    const auto r = fcg::pipeline::plan_grasps(object, o);
    ASSERT_FALSE(r.grasps.empty()) << r.stats.no_grasp_reason;
    bool flat_pencil = false, regulus = false;
    for (const auto &g : r.grasps) {
        EXPECT_EQ(g.faces, r.grasps.front().faces) << "one face set asked for";
        flat_pencil |= g.type == GraspType::kFlatPencil;
        regulus |= g.type == GraspType::kRegulus;
        // Pairs 2d apart, contacts inside their faces by the margin, force
        // closure: checked again here, independently of the planner.
        fcg::test::expect_valid_grasp(object, g, o.edge_margin);
    }
    EXPECT_TRUE(flat_pencil);
    // A set that allows a flat-pencil grasp allows a regulus (Ponce et
    // al., the paper's section 3).
    EXPECT_TRUE(regulus);
    EXPECT_EQ(r.stats.verification_rejected, 0u);
}

TEST(Regulus, ScannedBoxesGetOneBesideTheFlatPencil) {
    for (int cells : {10, 11, 20})
        for (double jitter : {0.01, 0.001})
            for (uint32_t seed = 1; seed <= 8; ++seed) {
                SCOPED_TRACE(::testing::Message() << cells << " cells, jitter " << jitter << ", seed " << seed);
                expect_every_type_of_the_best_set(fcg::test::to_polyhedron(fcg::shapes::scanned_box(cells, jitter, seed)));
            }
}

TEST(Regulus, ScannedConesGetOneBesideTheFlatPencil) {
    for (double top : {0.0, 0.05, 0.2})
        for (double jitter : {0.003, 0.01})
            for (uint32_t seed = 1; seed <= 6; ++seed) {
                SCOPED_TRACE(::testing::Message() << "top " << top << ", jitter " << jitter << ", seed " << seed);
                expect_every_type_of_the_best_set(
                    fcg::test::to_polyhedron(fcg::shapes::scanned_cylinder(48, 16, 16, jitter, seed, top)));
            }
}

}  // namespace
