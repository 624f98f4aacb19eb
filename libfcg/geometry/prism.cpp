#include "geometry/prism.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/error.h"
#include "common/text.h"
#include "geometry/brep.h"
#include "geometry/validate.h"

namespace fcg::geometry {

using Eigen::Vector3d;

namespace {
constexpr double kPi = 3.14159265358979323846;

// Polygons with more edges than this are swept directly: a B-rep of the
// prism between two caps beyond the box, cut by the six box planes, instead
// of the box cut by every slab plane (6 clips instead of one per edge; the
// caps of cylinders have dozens of edges). Same set, same planes; vertices
// may differ in the last bits, so small polygons keep the box clipping.
constexpr size_t kDirectSweepEdges = 6;

// Whether every corner turns left by clearly more than eps (the distance of
// the next point from the line of the previous edge). The sweep keeps every
// side face, while clipping drops a slab plane that cuts off nothing; the
// two agree only when no corner is (nearly) straight, which validatePolygon
// allows within eps.
bool clearlyConvex(const Polygon3 &p, double eps) {
    const size_t n = p.points.size();
    for (size_t i = 0; i < n; ++i) {
        const Vector3d &a = p.points[(i + n - 1) % n], &b = p.points[i], &c = p.points[(i + 1) % n];
        const Vector3d e1 = b - a, e2 = c - b;
        if (!(p.normal.dot(e1.cross(e2)) > 16.0 * eps * e1.norm())) return false;
    }
    return true;
}

ConvexPolytope sweptPrism(const Polygon3 &p, const Vector3d &dir, const std::vector<Plane> &sides, const Box &box,
                          const Tolerance &tol) {
    // Caps at dir . x = t_lo and t_hi, farther out along dir than any corner of the box.
    const detail::Brep boxRep = detail::boxBrep(box);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Vector3d &c : boxRep.verts) {
        lo = std::min(lo, dir.dot(c));
        hi = std::max(hi, dir.dot(c));
    }
    const double reach = (box.hi - box.lo).norm();
    const double t_lo = lo - reach, t_hi = hi + reach;
    const size_t n = p.points.size();
    detail::Brep b;
    b.dim = 3;
    b.verts.reserve(2 * n);
    for (double t : {t_lo, t_hi})
        for (const Vector3d &a : p.points) b.verts.push_back(a + (t - dir.dot(a)) * dir);
    auto add = [&](IndexLoop loop, const Plane &plane) {
        detail::orientLoop(b.verts, loop, plane.normal);
        b.faces.push_back(Face{std::move(loop), plane});
    };
    const int m = static_cast<int>(n);
    for (int i = 0; i < m; ++i) {
        const int j = (i + 1) % m;
        add(IndexLoop{i, j, m + j, m + i}, sides[i]);
    }
    IndexLoop bottom, top;
    for (int i = 0; i < m; ++i) {
        bottom.push_back(i);
        top.push_back(m + i);
    }
    add(std::move(bottom), Plane{-dir, -t_lo});
    add(std::move(top), Plane{dir, t_hi});
    // The box's planes, as boxBrep() has them; both caps go.
    for (const Face &f : boxRep.faces) {
        if (b.dim < 0) break;
        detail::clipBrepInPlace(b, f.plane, tol.eps());
    }
    return detail::makePolytope(std::move(b), tol);
}

// dot > k sqrt(s2), decided on the squares when they are clearly apart (their
// rounding is far below the 1e-12 allowed), else as written: the same
// outcome, without the square root for nearly all corners.
bool leftTurnWithin(double dot, double s2, double k) {
    if (!(dot > 0)) return false;
    if (s2 > 1e-200 && s2 < 1e200 && dot < 1e100) {
        const double lhs = dot * dot, rhs = k * k * s2;
        if (lhs > rhs * (1 + 1e-12)) return true;
        if (lhs < rhs * (1 - 1e-12)) return false;
    }
    return dot > k * std::sqrt(s2);
}

}  // namespace

Polygon3 validatePolygon(const Polygon3 &poly, const Tolerance &tol) { return validatePolygon(Polygon3(poly), tol); }

namespace {

// validatePolygon; `merged`: the points come merged (validateMergedPolygon).
Polygon3 validate(Polygon3 &&poly, const Tolerance &tol, bool merged) {
    const double eps = tol.eps();
    // (The message is built only for a point that fails: the search
    // validates thousands of polygons a second.)
    for (size_t i = 0; i < poly.points.size(); ++i)
        if (!poly.points[i].allFinite()) requireFinite(poly.points[i], "polygon point " + std::to_string(i));
    Polygon3 r;
    r.normal = unitDirection(poly.normal, "polygon normal");
    r.points = std::move(poly.points);
    if (!merged) {
        // Points within eps of the one kept before them are merged, in place.
        size_t kept = 0;
        for (size_t i = 0; i < r.points.size(); ++i)
            if (kept == 0 || (r.points[i] - r.points[kept - 1]).norm() > eps) r.points[kept++] = r.points[i];
        r.points.resize(kept);
        while (r.points.size() > 1 && (r.points.back() - r.points.front()).norm() <= eps) r.points.pop_back();
    }
    const size_t n = r.points.size();
    if (n < 3)
        fail(FCG_E_INVALID_ARGUMENT,
             "geometry: polygon has fewer than 3 distinct points (" + std::to_string(n) + " after merging within eps)");

    // Planarity about the mean offset along the given normal.
    double off = 0.0;
    for (const Vector3d &p : r.points) off += r.normal.dot(p);
    off /= static_cast<double>(n);
    for (size_t i = 0; i < n; ++i) {
        const double dev = std::abs(r.normal.dot(r.points[i]) - off);
        if (dev > tol.planarity())
            fail(FCG_E_INVALID_ARGUMENT, "geometry: polygon is not planar: point " + std::to_string(i) + " is " +
                                             number_text(dev) + " off its plane (planarity tolerance " +
                                             number_text(tol.planarity()) + ")");
    }

    // Zero area (all points on a line, within eps) cannot bound a prism, and
    // would fool the turning test below (back-and-forth adds up to 2 pi too).
    // (The largest distance is the root of the largest square, exactly: a
    // correctly rounded square root is monotonic.)
    double area2 = 0.0, diam2 = 0.0;
    for (size_t i = 0; i < n; ++i) {
        area2 += r.normal.dot((r.points[i] - r.points[0]).cross(r.points[(i + 1) % n] - r.points[0]));
        diam2 = std::max(diam2, (r.points[i] - r.points[0]).squaredNorm());
    }
    const double diam = std::sqrt(diam2);
    if (std::abs(area2) <= 2.0 * eps * diam)
        fail(FCG_E_INVALID_ARGUMENT, "geometry: polygon is degenerate (its points lie on a line within eps)");

    // Convex and counter-clockwise about the normal: the turning angles add up
    // to one full turn (a pentagram turns left everywhere but winds twice;
    // a clockwise loop adds up to minus one turn), and no turn goes right by
    // more than eps.
    //   A triangle turning left at every corner, in a plane within 1e-9
    // (1 - cos) of the normal's, turns once to far better than 1e-6: its
    // turns in its own plane add up to 2 pi, and each one measured about the
    // normal is off by at most (1 - cos) / 2. Such a triangle (most pieces
    // of a scan) skips the atan2s, with the outcome they would give.
    if (n == 3) {
        bool once = true;
        for (size_t i = 0; i < 3 && once; ++i) {
            const Vector3d e1 = r.points[i] - r.points[(i + 2) % 3], e2 = r.points[(i + 1) % 3] - r.points[i];
            const Vector3d x = e1.cross(e2);
            once = leftTurnWithin(r.normal.dot(x), x.squaredNorm(), 1 - 1e-9);
        }
        if (once) return r;
    }
    double turning = 0.0;
    size_t right_turn = n;  // the first point where the next one lies more than eps right of the edge
    for (size_t i = 0; i < n; ++i) {
        const Vector3d &a = r.points[(i + n - 1) % n], &b = r.points[i], &c = r.points[(i + 1) % n];
        const Vector3d e1 = b - a, e2 = c - b;
        const double z = r.normal.dot(e1.cross(e2));
        if (right_turn == n && z / e1.norm() < -eps) right_turn = i;
        turning += std::atan2(z, e1.dot(e2));
    }
    if (std::abs(turning + 2.0 * kPi) < 1e-6)
        fail(FCG_E_INVALID_ARGUMENT,
             "geometry: polygon is clockwise about its normal (reverse the loop or the normal)");
    if (right_turn < n)
        fail(FCG_E_INVALID_ARGUMENT,
             "geometry: polygon is not convex (right turn at point " + std::to_string(right_turn) + ")");
    if (std::abs(turning - 2.0 * kPi) > 1e-6)
        fail(FCG_E_INVALID_ARGUMENT, "geometry: polygon is degenerate or winds more than once (total turning " +
                                         number_text(turning) + " rad, expected 2 pi)");
    return r;
}

}  // namespace

Polygon3 validatePolygon(Polygon3 &&poly, const Tolerance &tol) { return validate(std::move(poly), tol, false); }

Polygon3 validateMergedPolygon(Polygon3 &&poly, const Tolerance &tol) { return validate(std::move(poly), tol, true); }

namespace {

struct PrismSides {
    Polygon3 polygon;  // validated
    Vector3d dir;      // unit
    std::vector<Plane> planes;
};

PrismSides prismSides(const Polygon3 &polygon, const Vector3d &d, const Tolerance &tol) {
    PrismSides out;
    out.polygon = validatePolygon(polygon, tol);
    out.dir = unitDirection(d, "prism direction");
    const Polygon3 &p = out.polygon;
    const Vector3d &dir = out.dir;
    const double c = dir.dot(p.normal);
    // |cos(angle to the normal)| = sin(angle to the plane).
    if (std::abs(c) < std::sin(tol.angle()))
        fail(FCG_E_INVALID_ARGUMENT, "geometry: prism direction is parallel to the polygon's plane (sin of angle " +
                                         number_text(std::abs(c)) + " < " + number_text(std::sin(tol.angle())) +
                                         ")");
    // The slab plane of edge (a, b) has normal along (b - a) x d. For a
    // planar counter-clockwise loop, sign(d . n) (e x d) points outward,
    // since (e x d) . (e x n) = |e|^2 (d . n) when e . n = 0. Points may sit
    // up to planarity() off the plane, so the sign is confirmed against the
    // vertex mean, which a convex polygon holds strictly inside every edge.
    const double sign = c > 0.0 ? 1.0 : -1.0;
    Vector3d mean = Vector3d::Zero();
    for (const Vector3d &q : p.points) mean += q;
    mean /= static_cast<double>(p.points.size());
    std::vector<Plane> &h = out.planes;
    const size_t n = p.points.size();
    for (size_t i = 0; i < n; ++i) {
        const Vector3d &a = p.points[i], &b = p.points[(i + 1) % n];
        Vector3d m = (sign * (b - a).cross(dir)).normalized();
        if (m.dot(mean - a) > 0.0) m = -m;
        h.push_back(Plane{m, m.dot(a)});
    }
    return out;
}

}  // namespace

std::vector<Plane> prismHalfspaces(const Polygon3 &polygon, const Vector3d &d, const Tolerance &tol) {
    return prismSides(polygon, d, tol).planes;
}

ConvexPolytope prism(const Polygon3 &polygon, const Vector3d &d, const Box &box, const Tolerance &tol) {
    PrismSides s = prismSides(polygon, d, tol);
    if (s.planes.size() <= kDirectSweepEdges || !clearlyConvex(s.polygon, tol.eps()))
        return ConvexPolytope::fromHalfspaces(s.planes, box, tol);
    validateBox(box, tol);
    for (Plane &pl : s.planes) pl = pl.normalized();  // as fromHalfspaces() takes them
    return sweptPrism(s.polygon, s.dir, s.planes, box, tol);
}

}  // namespace fcg::geometry
