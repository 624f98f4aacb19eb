// Contact points (ALGORITHM.md section 4) of the three grasp types.
#include <algorithm>

#include "pipeline/internal.h"

namespace fcg::pipeline::detail {

Eigen::Vector3d line_plane(const Eigen::Vector3d &x, const Eigen::Vector3d &dir,
                           const polyhedron::Face &face) {
    // n_f lies inside the friction cone of the face (angle < 90 deg), so n . dir > 0.
    const double t = (face.offset - face.normal.dot(x)) / face.normal.dot(dir);
    return x + t * dir;
}

namespace {

// P_I of the paper: the point of `region` on the segment from its centroid
// c to c_m closest to c_m. When c_m lies outside, that point is on the
// region's boundary, where the lines of action through it graze the prisms
// (the contacts land on the edge of the shrunk faces, and L_n of a
// flat-pencil grasp may miss a part) and rounding decides what is built. So
// it is pulled towards c by kInward of the way: every point strictly
// between the boundary and the centroid of a solid is interior, also in
// projection.
constexpr double kInward = 1e-5;

std::optional<Eigen::Vector3d> construction_point(const geometry::ConvexPolytope &region, const Eigen::Vector3d &com) {
    const Eigen::Vector3d c = region.centroid();
    const auto p = region.closestOnSegment(c, com);
    if (!p || *p == com) return p;
    return Eigen::Vector3d(*p + kInward * (c - *p));
}

Grasp base(GraspType type, const Candidate &c, const std::array<const polyhedron::Face *, 4> &faces,
           const std::array<Eigen::Vector3d, 4> &through) {
    Grasp g;
    g.type = type;
    for (int i = 0; i < 4; ++i) {
        g.contacts[i].normal = faces[i]->normal;
        g.contacts[i].force_direction = c.n_f[i];
        g.contacts[i].point = line_plane(through[i], c.n_f[i], *faces[i]);
        g.beta[i] = c.beta[i];
    }
    g.quality = c.Q;
    g.q1 = c.q1;
    g.q2 = c.q2;
    g.q3 = c.q3;
    return g;
}

// The two meeting points of a flat pencil through `at` (a point of C_D):
// L_n through it along n_I crosses both parts, which share their projection
// along n_I (so does C_D), and the points are the crossings' mid-points.
bool pencil_points(const SetGeometry &s, const Eigen::Vector3d &at, Eigen::Vector3d &p1, Eigen::Vector3d &p2) {
    const auto ia = s.part_a->intersectLine(at, s.n_I);
    const auto ib = s.part_b->intersectLine(at, s.n_I);
    if (!ia || !ib) return false;
    p1 = at + 0.5 * (ia->t0 + ia->t1) * s.n_I;
    p2 = at + 0.5 * (ib->t0 + ib->t1) * s.n_I;
    return true;
}

}  // namespace

std::optional<Grasp> concurrent_grasp(const SetGeometry &s, const Candidate &c,
                                      const std::array<const polyhedron::Face *, 4> &faces,
                                      const Geometry &g) {
    if (!s.DT) return std::nullopt;
    const auto pi = construction_point(*s.DT, g.com);
    if (!pi) return std::nullopt;
    return base(GraspType::kConcurrent, c, faces, {*pi, *pi, *pi, *pi});
}

std::optional<Grasp> flat_pencil_grasp(const SetGeometry &s, const Candidate &c,
                                       const std::array<const polyhedron::Face *, 4> &faces,
                                       const Geometry &g, Eigen::Vector3d &p1, Eigen::Vector3d &p2) {
    if (s.pairing < 0 || !s.CD || !s.part_a || !s.part_b) return std::nullopt;
    const auto pi = construction_point(*s.CD, g.com);
    if (!pi || !pencil_points(s, *pi, p1, p2)) return std::nullopt;
    const auto &q = kPairings[s.pairing];
    std::array<Eigen::Vector3d, 4> through;
    through[q[0]] = through[q[1]] = p1;
    through[q[2]] = through[q[3]] = p2;
    return base(GraspType::kFlatPencil, c, faces, through);
}

double regulus_room(const SetGeometry &s, const Candidate &c, const Eigen::Vector3d &p1,
                    const Eigen::Vector3d &p2) {
    const auto &q = kPairings[c.pairing];
    const Eigen::Vector3d u = c.n_f[q[0]].cross(c.n_f[q[1]]).normalized();
    const Eigen::Vector3d w = c.n_f[q[2]].cross(c.n_f[q[3]]).normalized();
    const auto s1 = s.pair[pair_index(q[0], q[1])]->intersectLine(p1, u);
    const auto s2 = s.pair[pair_index(q[2], q[3])]->intersectLine(p2, w);
    if (!s1 || !s2) return 0.0;
    const double dm = std::min({s1->t1, -s1->t0, s2->t1, -s2->t0});
    return std::max(dm, 0.0);
}

double regulus_base(const SetGeometry &s, const Candidate &c, const Geometry &g, double min_room,
                    Eigen::Vector3d &p1, Eigen::Vector3d &p2) {
    const double room = regulus_room(s, c, p1, p2);
    if (room > min_room || !s.CD) return room;
    const auto pi = construction_point(*s.CD, g.com);
    if (!pi) return room;
    const Eigen::Vector3d centre = s.CD->centroid();
    for (double k : {0.25, 0.5, 1.0}) {
        Eigen::Vector3d q1, q2;
        if (!pencil_points(s, *pi + k * (centre - *pi), q1, q2)) continue;
        const double r = regulus_room(s, c, q1, q2);
        if (r > min_room) {
            p1 = q1, p2 = q2;
            return r;
        }
    }
    return room;
}

Grasp regulus_grasp(const Candidate &c, const std::array<const polyhedron::Face *, 4> &faces,
                    const Eigen::Vector3d &p1, const Eigen::Vector3d &p2, double d) {
    const auto &q = kPairings[c.pairing];
    const Eigen::Vector3d u = c.n_f[q[0]].cross(c.n_f[q[1]]).normalized();
    const Eigen::Vector3d w = c.n_f[q[2]].cross(c.n_f[q[3]]).normalized();
    std::array<Eigen::Vector3d, 4> through;
    through[q[0]] = p1 + d * u;
    through[q[1]] = p1 - d * u;
    through[q[2]] = p2 + d * w;
    through[q[3]] = p2 - d * w;
    Grasp g = base(GraspType::kRegulus, c, faces, through);
    g.regulus_offset = d;
    return g;
}

}  // namespace fcg::pipeline::detail
