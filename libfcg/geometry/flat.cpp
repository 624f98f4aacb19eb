// Lower-dimensional results: the affine dimension of a point set, and the
// convex hull of a flat point set as a point, segment or polygon B-rep.
#include <cmath>

#include "geometry/basis.h"
#include "geometry/brep.h"
#include "geometry/polygon2.h"

namespace fcg::geometry::detail {

namespace {

// Index of the first point of largest f(p) (first on ties: deterministic).
template <class F>
size_t argmax(const std::vector<Eigen::Vector3d> &pts, F f, double &best) {
    size_t k = 0;
    best = -1.0;
    for (size_t i = 0; i < pts.size(); ++i) {
        const double v = f(pts[i]);
        if (v > best) {
            best = v;
            k = i;
        }
    }
    return k;
}

}  // namespace

AffineFrame affineFrame(const std::vector<Eigen::Vector3d> &pts, double eps) {
    // Farthest-point rule: p1 farthest from p0, p2 farthest from the line
    // p0 p1, p3 farthest from the plane p0 p1 p2. Each distance is at least
    // half the set's extent in that many dimensions, so "within eps" here
    // means "flat to within about 2 eps".
    AffineFrame f;
    f.origin = pts.front();
    const Eigen::Vector3d o = f.origin;
    double d1;
    const size_t i1 = argmax(pts, [&](const Eigen::Vector3d &p) { return (p - o).norm(); }, d1);
    if (d1 <= eps) return f;
    f.dim = 1;
    f.u = (pts[i1] - o) / d1;
    const Eigen::Vector3d u = f.u;
    double d2;
    const size_t i2 = argmax(
        pts, [&](const Eigen::Vector3d &p) { return ((p - o) - (p - o).dot(u) * u).norm(); }, d2);
    if (d2 <= eps) return f;
    f.dim = 2;
    f.n = u.cross(pts[i2] - o).normalized();
    const Eigen::Vector3d n = f.n;
    double d3;
    argmax(pts, [&](const Eigen::Vector3d &p) { return std::abs(n.dot(p - o)); }, d3);
    if (d3 > eps) f.dim = 3;
    return f;
}

Brep flatBrep(const std::vector<Eigen::Vector3d> &pts, const Eigen::Vector3d *normal, double eps) {
    Brep r;
    if (pts.empty()) return r;
    const AffineFrame f = affineFrame(pts, eps);
    if (f.dim == 0) {
        r.dim = 0;
        r.verts = {pts.front()};
        return r;
    }
    if (f.dim == 1 && !normal) {
        // Extreme points along the line (first on ties).
        size_t lo = 0, hi = 0;
        for (size_t i = 1; i < pts.size(); ++i) {
            const double s = f.u.dot(pts[i] - f.origin);
            if (s < f.u.dot(pts[lo] - f.origin)) lo = i;
            if (s > f.u.dot(pts[hi] - f.origin)) hi = i;
        }
        r.dim = 1;
        r.verts = {pts[lo], pts[hi]};
        return r;
    }
    // A plane: the caller's, or the one the frame found. Hull in 2-D, keep
    // the original 3-D coordinates of the hull's vertices.
    const Eigen::Vector3d n = normal ? *normal : f.n;
    const PlaneBasis b = basisNormalTo(n);
    std::vector<Eigen::Vector2d> q;
    q.reserve(pts.size());
    for (const auto &p : pts) q.push_back(b.project(p - f.origin));
    const std::vector<int> h = hullIndices(q, eps);
    for (int i : h) r.verts.push_back(pts[i]);
    r.dim = h.size() >= 3 ? 2 : static_cast<int>(h.size()) - 1;
    if (r.dim == 2) {
        Face face;
        double off = 0.0;
        for (size_t i = 0; i < r.verts.size(); ++i) {
            face.loop.push_back(static_cast<int>(i));
            off += b.n.dot(r.verts[i]);
        }
        face.plane = Plane{b.n, off / static_cast<double>(r.verts.size())};
        r.faces.push_back(std::move(face));
    }
    return r;
}

}  // namespace fcg::geometry::detail
