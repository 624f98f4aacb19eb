#include "geometry/projection.h"

namespace fcg::geometry {

Projection project(const ConvexPolytope &p, const Eigen::Vector3d &dir) {
    Projection r{basisNormalTo(dir), ConvexPolygon2()};
    std::vector<Eigen::Vector2d> q;
    q.reserve(p.vertices().size());
    for (const Eigen::Vector3d &v : p.vertices()) q.push_back(r.basis.project(v));
    r.polygon = ConvexPolygon2::hull(q, p.tolerance());
    return r;
}

Overlap overlapAlong(const ConvexPolytope &a, const ConvexPolytope &b, const Eigen::Vector3d &dir) {
    return overlap(project(a, dir).polygon, project(b, dir).polygon,
                   Tolerance::looser(a.tolerance(), b.tolerance()));
}

std::vector<Plane> sweepHalfspaces(const ConvexPolytope &p, const Eigen::Vector3d &dir) {
    return sweepHalfspaces(project(p, dir));
}

std::vector<Plane> sweepHalfspaces(const Projection &pr) {
    std::vector<Plane> h;
    // A 2-D half-plane m . (u.x, v.x) <= c is the 3-D half-space
    // (m_u u + m_v v) . x <= c, whose normal is unit and orthogonal to dir.
    for (const HalfPlane &hp : pr.polygon.halfplanes()) h.push_back(Plane{pr.basis.lift(hp.normal), hp.offset});
    return h;
}

ConvexPolytope sweep(const ConvexPolytope &p, const Eigen::Vector3d &dir, const Box &box) {
    return ConvexPolytope::fromHalfspaces(sweepHalfspaces(p, dir), box, p.tolerance());
}

}  // namespace fcg::geometry
