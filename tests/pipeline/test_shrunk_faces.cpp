// Shrinking faces by the edge margin on several threads gives the list one
// thread gives, bit for bit (the planner shrinks a scan's faces on its
// threads before the first set).
#include <gtest/gtest.h>

#include <cstring>

#include "helpers.h"
#include "pipeline/face_axis.h"
#include "pipeline/internal.h"

namespace {

using fcg::pipeline::detail::ShrunkFace;

bool same_bits(const Eigen::Vector3d &a, const Eigen::Vector3d &b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

void expect_same(const std::vector<ShrunkFace> &a, const std::vector<ShrunkFace> &b) {
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].face, b[i].face) << i;
        ASSERT_EQ(a[i].areas, b[i].areas) << i;
        ASSERT_TRUE(same_bits(a[i].centroid, b[i].centroid)) << i;
        ASSERT_TRUE(same_bits(fcg::pipeline::detail::face_axis(a[i]), fcg::pipeline::detail::face_axis(b[i]))) << i;
        ASSERT_EQ(a[i].pieces.size(), b[i].pieces.size()) << i;
        for (size_t p = 0; p < a[i].pieces.size(); ++p) {
            ASSERT_EQ(a[i].pieces[p].points.size(), b[i].pieces[p].points.size());
            for (size_t q = 0; q < a[i].pieces[p].points.size(); ++q)
                ASSERT_TRUE(same_bits(a[i].pieces[p].points[q], b[i].pieces[p].points[q])) << i;
        }
    }
}

TEST(ShrinkFaces, AnyThreadCountGivesTheSameList) {
    // 10,800 faces (five workers' worth), some of them excluded by the
    // larger margins: the polar caps' thin triangles, then all.
    const fcg::polyhedron::Polyhedron obj = fcg::test::to_polyhedron(fcg::shapes::uv_sphere(90, 120));
    ASSERT_GT(obj.faces.size(), 10000u);
    const fcg::geometry::Tolerance tol(obj.length_scale);
    for (double margin : {0.0, 0.004, 0.012}) {
        uint64_t ex1 = 0;
        const auto one = fcg::pipeline::detail::shrink_faces(obj, margin, tol, ex1, 1);
        if (margin > 0.01) {
            EXPECT_GT(ex1, 0u);
        }
        for (unsigned threads : {2u, 3u, 8u}) {
            uint64_t ex = 0;
            const auto many = fcg::pipeline::detail::shrink_faces(obj, margin, tol, ex, threads);
            EXPECT_EQ(ex, ex1) << threads << " threads, margin " << margin;
            expect_same(one, many);
        }
    }
}

}  // namespace
