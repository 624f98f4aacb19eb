#include "geometry/polytope.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"
#include "geometry/basis.h"
#include "geometry/brep.h"
#include "geometry/validate.h"

namespace fcg::geometry {

using Eigen::Vector3d;

namespace {

// The H-representation handed out by halfspaces(); see polytope.h.
std::vector<Plane> hrep(int dim, const std::vector<Vector3d> &verts, const std::vector<Face> &faces) {
    std::vector<Plane> h;
    auto add = [&h](const Vector3d &n, const Vector3d &p) { h.push_back(Plane{n, n.dot(p)}); };
    switch (dim) {
        case -1:
            h.push_back(Plane{Vector3d::UnitX(), -1.0});
            h.push_back(Plane{-Vector3d::UnitX(), -1.0});
            break;
        case 0:
            for (int k = 0; k < 3; ++k) {
                add(Vector3d::Unit(k), verts[0]);
                add(-Vector3d::Unit(k), verts[0]);
            }
            break;
        case 1: {
            const Vector3d t = (verts[1] - verts[0]).normalized();
            const PlaneBasis b = basisNormalTo(t);
            add(b.u, verts[0]);
            add(-b.u, verts[0]);
            add(b.v, verts[0]);
            add(-b.v, verts[0]);
            add(t, verts[1]);
            add(-t, verts[0]);
            break;
        }
        case 2: {
            const Plane &pl = faces[0].plane;
            h.push_back(pl);
            h.push_back(Plane{-pl.normal, -pl.offset});
            const size_t m = verts.size();
            for (size_t i = 0; i < m; ++i)
                add((verts[(i + 1) % m] - verts[i]).cross(pl.normal).normalized(), verts[i]);
            break;
        }
        default:
            // Facet planes; a cut can leave several coplanar cap pieces, so
            // drop exact repeats.
            for (const Face &f : faces) {
                const bool seen = std::any_of(h.begin(), h.end(), [&f](const Plane &q) {
                    return q.offset == f.plane.offset && q.normal == f.plane.normal;
                });
                if (!seen) h.push_back(f.plane);
            }
    }
    return h;
}

}  // namespace

namespace detail {

ConvexPolytope makePolytope(Brep &&b, const Tolerance &tol) {
    ConvexPolytope p(tol);
    p.dim_ = b.dim;
    p.verts_ = std::move(b.verts);
    p.faces_ = std::move(b.faces);
    p.planes_ = hrep(p.dim_, p.verts_, p.faces_);
    if (p.dim_ < 0) return p;
    // Reference point for the fans: the vertex mean (inside a convex set).
    // Working relative to it keeps the rounding of far-away boxes small.
    Vector3d c = Vector3d::Zero();
    for (const Vector3d &v : p.verts_) c += v;
    c /= static_cast<double>(p.verts_.size());
    if (p.dim_ == 0) {
        p.centroid_ = p.verts_[0];
    } else if (p.dim_ == 1) {
        p.centroid_ = 0.5 * (p.verts_[0] + p.verts_[1]);
    } else if (p.dim_ == 2) {
        // Fan of triangles from c, areas signed about the polygon's normal.
        const Vector3d n = p.faces_[0].plane.normal;
        const size_t m = p.verts_.size();
        double a = 0.0;
        Vector3d g = Vector3d::Zero();
        for (size_t i = 0; i < m; ++i) {
            const Vector3d x = p.verts_[i] - c, y = p.verts_[(i + 1) % m] - c;
            const double w = 0.5 * n.dot(x.cross(y));
            a += w;
            g += w * (x + y) / 3.0;
        }
        p.area_ = a;
        p.centroid_ = a > 0.0 ? Vector3d(c + g / a) : c;
    } else {
        // A pyramid from c over every face: volume A_f h_f / 3 with h_f the
        // height of c below the face, centroid c + 3/4 (G_f - c). Unlike
        // summing triple products of vertex vectors, every term is >= 0 and
        // thin shapes (a needle of width 1e-8 and length 1) keep their
        // volume to ~1e-8 relative instead of drowning in rounding.
        double vol = 0.0, area = 0.0;
        Vector3d g = Vector3d::Zero();
        for (const Face &f : p.faces_) {
            const Vector3d &n = f.plane.normal;
            const Vector3d v0 = p.verts_[f.loop[0]];
            double af = 0.0;
            Vector3d gf = Vector3d::Zero();  // area-weighted, relative to v0
            for (size_t i = 1; i + 1 < f.loop.size(); ++i) {
                const Vector3d a1 = p.verts_[f.loop[i]] - v0, a2 = p.verts_[f.loop[i + 1]] - v0;
                const double w = 0.5 * n.dot(a1.cross(a2));
                af += w;
                gf += w * (a1 + a2) / 3.0;
            }
            area += af;
            if (!(af > 0.0)) continue;
            const Vector3d rel = (v0 - c) + gf / af;  // face centroid - c
            const double h = std::max(0.0, n.dot(rel));
            const double vf = af * h / 3.0;
            vol += vf;
            g += vf * 0.75 * rel;
        }
        p.volume_ = vol;
        p.area_ = area;
        p.centroid_ = vol > 0.0 ? Vector3d(c + g / vol) : c;
    }
    return p;
}

}  // namespace detail

ConvexPolytope::ConvexPolytope(const Tolerance &tol) : tol_(tol), planes_(hrep(-1, {}, {})) {}

ConvexPolytope ConvexPolytope::fromBox(const Box &box, const Tolerance &tol) {
    validateBox(box, tol);
    return detail::makePolytope(detail::boxBrep(box), tol);
}

ConvexPolytope ConvexPolytope::fromHalfspaces(const std::vector<Plane> &planes, const Box &box, const Tolerance &tol) {
    validateBox(box, tol);
    std::vector<Plane> unit;
    unit.reserve(planes.size());
    for (const Plane &p : planes) unit.push_back(p.normalized());  // validate all before any work
    detail::Brep b = detail::boxBrep(box);
    for (const Plane &p : unit) {
        if (b.dim < 0) break;
        detail::clipBrepInPlace(b, p, tol.eps());
    }
    return detail::makePolytope(std::move(b), tol);
}

ConvexPolytope ConvexPolytope::clipped(const Plane &plane) const { return clipped(std::vector<Plane>{plane}); }

ConvexPolytope ConvexPolytope::clipped(const std::vector<Plane> &planes) const {
    std::vector<Plane> unit;
    unit.reserve(planes.size());
    for (const Plane &p : planes) unit.push_back(p.normalized());
    detail::Brep b{dim_, verts_, faces_};
    for (const Plane &p : unit) {
        if (b.dim < 0) break;
        detail::clipBrepInPlace(b, p, tol_.eps());
    }
    return detail::makePolytope(std::move(b), tol_);
}

Vector3d ConvexPolytope::centroid() const {
    if (empty()) fail(FCG_E_DEGENERATE, "geometry: centroid of an empty polytope");
    return centroid_;
}

bool ConvexPolytope::contains(const Vector3d &x) const {
    requireFinite(x, "query point");
    if (empty()) return false;
    for (const Plane &p : halfspaces())
        if (p.distance(x) > tol_.eps()) return false;
    return true;
}

std::optional<Interval> ConvexPolytope::intersectLine(const Vector3d &p, const Vector3d &d) const {
    requireFinite(p, "line point");
    requireFinite(d, "line direction");
    if (!(d.squaredNorm() > 0.0)) fail(FCG_E_INVALID_ARGUMENT, "geometry: line direction is zero");
    if (empty()) return std::nullopt;
    // Cyrus-Beck / Liang-Barsky on the relaxed half-spaces.
    double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
    for (const Plane &pl : halfspaces()) {
        const double den = pl.normal.dot(d);
        const double num = pl.offset + tol_.eps() - pl.normal.dot(p);
        if (den == 0.0) {
            if (num < 0.0) return std::nullopt;
            continue;
        }
        const double t = num / den;
        if (den > 0.0)
            t1 = std::min(t1, t);
        else
            t0 = std::max(t0, t);
        if (t0 > t1) return std::nullopt;
    }
    // A bounded set bounds every line; infinities here mean an overflowed
    // division (d tiny against a far plane): report no usable crossing.
    if (!std::isfinite(t0) || !std::isfinite(t1)) return std::nullopt;
    return Interval{t0, t1};
}

std::optional<Vector3d> ConvexPolytope::closestOnSegment(const Vector3d &from, const Vector3d &to) const {
    requireFinite(from, "segment start");
    requireFinite(to, "segment end");
    if (empty()) return std::nullopt;
    const Vector3d d = to - from;
    if (d.norm() <= tol_.eps()) {
        if (contains(to)) return to;
        return std::nullopt;
    }
    const auto iv = intersectLine(from, d);
    if (!iv || iv->t1 < 0.0 || iv->t0 > 1.0) return std::nullopt;
    if (iv->t1 >= 1.0) return to;  // `to` is inside: return it exactly
    return Vector3d(from + iv->t1 * d);
}

ConvexPolytope intersect(const ConvexPolytope &a, const ConvexPolytope &b) {
    const Tolerance tol = Tolerance::looser(a.tolerance(), b.tolerance());
    if (a.empty() || b.empty()) return ConvexPolytope(tol);
    detail::Brep r{a.dimension(), a.vertices(), a.faces()};
    for (const Plane &p : b.halfspaces()) {
        if (r.dim < 0) break;
        detail::clipBrepInPlace(r, p, tol.eps());
    }
    return detail::makePolytope(std::move(r), tol);
}

ConvexPolytope intersect(const std::vector<ConvexPolytope> &ps) {
    if (ps.empty()) fail(FCG_E_INVALID_ARGUMENT, "geometry: intersection of an empty list of polytopes");
    ConvexPolytope r = ps.front();
    for (size_t i = 1; i < ps.size() && !r.empty(); ++i) r = intersect(r, ps[i]);
    return r;
}

}  // namespace fcg::geometry
