// Shared checks of the pipeline tests: solids as Polyhedron, and independent
// re-checks of returned grasps (geometry of the lines of action, contacts on
// their faces and away from the edges).
#pragma once

#include <algorithm>
#include <cmath>
#include <set>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "pipeline/planner.h"
#include "polyhedron/polyhedron.h"
#include "shapes.h"

namespace fcg::test {

inline polyhedron::Polyhedron to_polyhedron(const shapes::Mesh &m) {
    mesh::TriangleMesh t;
    for (const auto &v : m.vertices) t.vertices.emplace_back(v[0], v[1], v[2]);
    for (const auto &f : m.triangles) t.triangles.push_back({f[0], f[1], f[2]});
    return polyhedron::build_polyhedron(t, {});
}

inline pipeline::PlanOptions opts(double mu, unsigned k = 1) {
    pipeline::PlanOptions o;
    o.mu = mu;
    o.max_face_sets_returned = k;
    return o;
}

// Point nearest (least squares) to four lines p_i + t d_i, and the largest
// distance from it to a line.
inline double lines_meet(const std::array<Eigen::Vector3d, 4> &p, const std::array<Eigen::Vector3d, 4> &d,
                         const std::vector<int> &which, Eigen::Vector3d *at = nullptr) {
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (int i : which) {
        const Eigen::Vector3d u = d[i].normalized();
        const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - u * u.transpose();
        A += P;
        b += P * p[i];
    }
    const Eigen::Vector3d x = A.colPivHouseholderQr().solve(b);
    double worst = 0;
    for (int i : which) {
        const Eigen::Vector3d u = d[i].normalized();
        const Eigen::Vector3d r = (x - p[i]) - u.dot(x - p[i]) * u;
        worst = std::max(worst, r.norm());
    }
    if (at) *at = x;
    return worst;
}

// Distance between two lines (assumed not parallel).
inline double line_distance(const Eigen::Vector3d &p1, const Eigen::Vector3d &d1, const Eigen::Vector3d &p2,
                            const Eigen::Vector3d &d2) {
    const Eigen::Vector3d n = d1.cross(d2);
    return std::abs((p2 - p1).dot(n.normalized()));
}

// Is p inside the face (even-odd over all loops, in the face plane) and at
// least `margin` from every boundary edge? Returns the smallest edge distance
// (negative when outside).
inline double inside_face_depth(const polyhedron::Face &face, const Eigen::Vector3d &p) {
    const Eigen::Vector3d n = face.normal;
    Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
    auto to2 = [&](const Eigen::Vector3d &x) { return Eigen::Vector2d(u.dot(x), v.dot(x)); };
    const Eigen::Vector2d q = to2(p);
    bool in = false;
    double dmin = 1e300;
    for (const auto &loop : face.loops)
        for (size_t i = 0; i < loop.size(); ++i) {
            const Eigen::Vector2d a = to2(loop[i]), b = to2(loop[(i + 1) % loop.size()]);
            if ((a.y() > q.y()) != (b.y() > q.y())) {
                const double x = a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
                if (x > q.x()) in = !in;
            }
            const Eigen::Vector2d e = b - a;
            const double t = std::clamp((q - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
            dmin = std::min(dmin, (a + t * e - q).norm());
        }
    return in ? dmin : -dmin;
}

// Everything a returned grasp must satisfy, re-checked independently.
inline void expect_valid_grasp(const polyhedron::Polyhedron &obj, const pipeline::Grasp &g, double margin) {
    const double tol = 1e-8 * obj.length_scale;
    EXPECT_TRUE(g.force_closure);
    EXPECT_GT(g.epsilon, 0.0);
    EXPECT_TRUE(std::is_sorted(g.faces.begin(), g.faces.end())) << "contacts are returned in ascending face id";
    std::set<uint32_t> faces;
    std::array<Eigen::Vector3d, 4> p, d;
    for (int i = 0; i < 4; ++i) {
        const auto &c = g.contacts[i];
        faces.insert(c.face);
        EXPECT_EQ(c.face, g.faces[i]);
        const auto &f = obj.faces.at(c.face);
        EXPECT_NEAR(f.normal.dot(c.point), f.offset, 1e-9 * obj.length_scale) << "contact off its face plane";
        EXPECT_GE(inside_face_depth(f, c.point), margin - tol) << "contact within the edge margin";
        EXPECT_NEAR(c.force_direction.norm(), 1.0, 1e-9);
        EXPECT_GT(c.force_direction.dot(f.normal), 0.0);
        p[i] = c.point;
        d[i] = c.force_direction;
    }
    EXPECT_EQ(faces.size(), 4u);
    EXPECT_GE(g.quality, 0.0);
    EXPECT_LE(g.quality, 1.0 + 1e-12);
    const int pairings[3][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}};
    if (g.type == pipeline::GraspType::kConcurrent) {
        EXPECT_LT(lines_meet(p, d, {0, 1, 2, 3}), tol) << "concurrent lines do not meet in one point";
    } else if (g.type == pipeline::GraspType::kFlatPencil) {
        // Some pairing: lines meet pairwise, the meeting points on a line parallel to n_I.
        bool found = false;
        for (const auto &q : pairings) {
            Eigen::Vector3d m1, m2;
            if (lines_meet(p, d, {q[0], q[1]}, &m1) > tol || lines_meet(p, d, {q[2], q[3]}, &m2) > tol) continue;
            const Eigen::Vector3d nI = d[q[0]].cross(d[q[1]]).cross(d[q[2]].cross(d[q[3]])).normalized();
            if ((m2 - m1).cross(nI).norm() <= tol) found = true;
        }
        EXPECT_TRUE(found) << "flat-pencil lines do not meet pairwise on a line parallel to n_I";
    } else {
        EXPECT_GT(g.regulus_offset, 0.0);
        bool found = false;
        for (const auto &q : pairings) {
            const double d1 = line_distance(p[q[0]], d[q[0]], p[q[1]], d[q[1]]);
            const double d2 = line_distance(p[q[2]], d[q[2]], p[q[3]], d[q[3]]);
            if (std::abs(d1 - 2 * g.regulus_offset) < tol && std::abs(d2 - 2 * g.regulus_offset) < tol) found = true;
        }
        EXPECT_TRUE(found) << "regulus pairs are not 2d apart";
    }
}

}  // namespace fcg::test
