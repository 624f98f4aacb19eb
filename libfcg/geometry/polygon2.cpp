#include "geometry/polygon2.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "common/error.h"

namespace fcg::geometry {

namespace {

using V2 = Eigen::Vector2d;

double cross(const V2 &o, const V2 &a, const V2 &b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Whether a is not to the left of the directed line o -> b (so a can be
// dropped from a counter-clockwise chain o, a, b).
bool notLeft(const V2 &o, const V2 &a, const V2 &b) { return cross(o, a, b) <= 0.0; }

double pointSegmentDistance(const V2 &p, const V2 &a, const V2 &b) {
    const V2 ab = b - a;
    const double len2 = ab.squaredNorm();
    double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    return (a + t * ab - p).norm();
}

// Candidate separating axes of a convex polygon: edge normals, and for a
// segment also its direction (needed when the other set is a point or a
// parallel segment).
void addAxes(const std::vector<V2> &v, std::vector<V2> &axes) {
    const size_t n = v.size();
    if (n < 2) return;
    const size_t edges = n == 2 ? 1 : n;
    for (size_t i = 0; i < edges; ++i) {
        const V2 e = v[(i + 1) % n] - v[i];
        const double len = e.norm();
        if (!(len > 0.0)) continue;
        axes.emplace_back(e.y() / len, -e.x() / len);
        if (n == 2) axes.push_back(e / len);
    }
}

void extent(const std::vector<V2> &v, const V2 &axis, double &lo, double &hi) {
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    for (const V2 &p : v) {
        const double s = axis.dot(p);
        lo = std::min(lo, s);
        hi = std::max(hi, s);
    }
}

// Euclidean distance between disjoint convex polygons: some closest pair has a
// vertex of one of them, so vertex-to-edge distances suffice.
double polygonDistance(const std::vector<V2> &a, const std::vector<V2> &b) {
    double best = std::numeric_limits<double>::infinity();
    auto pass = [&best](const std::vector<V2> &pts, const std::vector<V2> &poly) {
        const size_t n = poly.size();
        for (const V2 &p : pts) {
            if (n == 1) {
                best = std::min(best, (p - poly[0]).norm());
                continue;
            }
            const size_t edges = n == 2 ? 1 : n;
            for (size_t i = 0; i < edges; ++i) best = std::min(best, pointSegmentDistance(p, poly[i], poly[(i + 1) % n]));
        }
    };
    pass(a, b);
    pass(b, a);
    return best;
}

}  // namespace

std::vector<int> hullIndices(const std::vector<V2> &points, double eps) {
    const int n = static_cast<int>(points.size());
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    // Lexicographic order with the input index as the last key: the chain,
    // and so the output, is independent of how ties were presented.
    std::sort(order.begin(), order.end(), [&points](int i, int j) {
        if (points[i].x() != points[j].x()) return points[i].x() < points[j].x();
        if (points[i].y() != points[j].y()) return points[i].y() < points[j].y();
        return i < j;
    });
    if (n == 0) return {};
    // The chains test turns without tolerance: with one, a point within eps
    // of the line through its neighbours in the sort is dropped, and along a
    // nearly vertical edge the sort (by x) visits the points out of order
    // along the edge, so the dropped one can be the edge's far end, a corner
    // (a long edge's end then moved inwards by far more than eps). Points
    // within eps of the hull's edges go in the cyclic pass below, which sees
    // them in order along the boundary.
    std::vector<int> h;
    h.reserve(2 * n);
    for (int k = 0; k < n; ++k) {  // lower chain
        const int i = order[k];
        while (h.size() >= 2 && notLeft(points[h[h.size() - 2]], points[h.back()], points[i])) h.pop_back();
        h.push_back(i);
    }
    const size_t lower = h.size() + 1;
    for (int k = n - 2; k >= 0; --k) {  // upper chain
        const int i = order[k];
        while (h.size() >= lower && notLeft(points[h[h.size() - 2]], points[h.back()], points[i])) h.pop_back();
        h.push_back(i);
    }
    if (h.size() > 1) h.pop_back();  // the first point again
    // Drop vertices closer than eps to their predecessor (cyclically); the
    // chains can leave such pairs at the extreme points.
    std::vector<int> out;
    for (int i : h) {
        if (!out.empty() && (points[i] - points[out.back()]).norm() <= eps) continue;
        out.push_back(i);
    }
    while (out.size() > 1 && (points[out.back()] - points[out.front()]).norm() <= eps) out.pop_back();
    // Vertices within eps of the segment between their neighbours go, until
    // none is left (the segment, not its line: a needle's tip lies on the
    // line through its neighbours, and is its end).
    bool changed = out.size() >= 3;
    while (changed && out.size() >= 3) {
        changed = false;
        for (size_t k = 0; k < out.size() && out.size() >= 3; ++k) {
            const size_t m = out.size();
            const V2 &o = points[out[(k + m - 1) % m]];
            const V2 &a = points[out[k]];
            const V2 &b = points[out[(k + 1) % m]];
            if (pointSegmentDistance(a, o, b) <= eps) {
                out.erase(out.begin() + static_cast<long>(k));
                changed = true;
                break;
            }
        }
    }
    return out;
}

ConvexPolygon2 ConvexPolygon2::hull(const std::vector<V2> &points, const Tolerance &tol) {
    for (const V2 &p : points)
        if (!p.allFinite()) fail(FCG_E_NON_FINITE, "geometry: 2-D hull input point is not finite");
    ConvexPolygon2 r;
    for (int i : hullIndices(points, tol.eps())) r.v_.push_back(points[i]);
    return r;
}

double ConvexPolygon2::area() const {
    if (v_.size() < 3) return 0.0;
    double a = 0.0;
    for (size_t i = 1; i + 1 < v_.size(); ++i) a += cross(v_[0], v_[i], v_[i + 1]);
    return 0.5 * a;
}

Eigen::Vector2d ConvexPolygon2::centroid() const {
    if (v_.empty()) fail(FCG_E_DEGENERATE, "geometry: centroid of an empty polygon");
    if (v_.size() == 1) return v_[0];
    if (v_.size() == 2) return 0.5 * (v_[0] + v_[1]);
    // Fan from v_[0], coordinates relative to it to keep rounding small.
    double a = 0.0;
    V2 c = V2::Zero();
    for (size_t i = 1; i + 1 < v_.size(); ++i) {
        const double w = cross(v_[0], v_[i], v_[i + 1]);
        a += w;
        c += w * ((v_[i] - v_[0]) + (v_[i + 1] - v_[0])) / 3.0;
    }
    return v_[0] + c / a;
}

std::vector<HalfPlane> ConvexPolygon2::halfplanes() const {
    std::vector<HalfPlane> h;
    auto add = [&h](const V2 &n, const V2 &p) { h.push_back(HalfPlane{n, n.dot(p)}); };
    if (v_.empty()) {
        h.push_back(HalfPlane{V2(1, 0), -1.0});
        h.push_back(HalfPlane{V2(-1, 0), -1.0});
    } else if (v_.size() == 1) {
        add(V2(1, 0), v_[0]);
        add(V2(-1, 0), v_[0]);
        add(V2(0, 1), v_[0]);
        add(V2(0, -1), v_[0]);
    } else if (v_.size() == 2) {
        const V2 t = (v_[1] - v_[0]).normalized();
        const V2 m(t.y(), -t.x());
        add(m, v_[0]);
        add(-m, v_[0]);
        add(t, v_[1]);
        add(-t, v_[0]);
    } else {
        for (size_t i = 0; i < v_.size(); ++i) {
            const V2 t = (v_[(i + 1) % v_.size()] - v_[i]).normalized();
            add(V2(t.y(), -t.x()), v_[i]);
        }
    }
    return h;
}

bool ConvexPolygon2::contains(const V2 &y, const Tolerance &tol) const {
    if (v_.empty()) return false;
    for (const HalfPlane &h : halfplanes())
        if (h.distance(y) > tol.eps()) return false;
    return true;
}

double separation(const ConvexPolygon2 &a, const ConvexPolygon2 &b) {
    if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
    const auto &va = a.vertices();
    const auto &vb = b.vertices();
    std::vector<V2> axes;
    addAxes(va, axes);
    addAxes(vb, axes);
    if (va.size() == 1 && vb.size() == 1) return (va[0] - vb[0]).norm();
    // Separating-axis theorem: over the edge normals of both, the largest gap
    // is positive iff they are disjoint, and when they overlap its negative is
    // the penetration depth (the Minkowski difference's facet normals are
    // among these axes).
    double best = -std::numeric_limits<double>::infinity();
    for (const V2 &ax : axes) {
        double alo, ahi, blo, bhi;
        extent(va, ax, alo, ahi);
        extent(vb, ax, blo, bhi);
        best = std::max(best, std::max(blo - ahi, alo - bhi));
    }
    if (best > 0.0) return polygonDistance(va, vb);
    return best;
}

Overlap overlap(const ConvexPolygon2 &a, const ConvexPolygon2 &b, const Tolerance &tol) {
    const double s = separation(a, b);
    if (s > tol.eps()) return Overlap::Disjoint;
    if (s < -tol.eps()) return Overlap::Overlapping;
    return Overlap::Touching;
}

ConvexPolygon2 intersection(const ConvexPolygon2 &a, const ConvexPolygon2 &b, const Tolerance &tol) {
    if (a.empty() || b.empty()) return ConvexPolygon2();
    const double eps = tol.eps();
    std::vector<V2> pts = a.vertices();
    for (const HalfPlane &h : b.halfplanes()) {
        const size_t n = pts.size();
        std::vector<double> d(n);
        bool anyIn = false, anyOut = false;
        for (size_t i = 0; i < n; ++i) {
            d[i] = h.distance(pts[i]);
            anyIn |= d[i] < -eps;
            anyOut |= d[i] > eps;
        }
        if (!anyOut) continue;
        std::vector<V2> next;
        if (!anyIn) {
            // Nothing strictly inside: what is left is what lies on the line.
            for (size_t i = 0; i < n; ++i)
                if (d[i] <= eps) next.push_back(pts[i]);
        } else {
            // Sutherland-Hodgman step; crossings are computed from the inside
            // end so both traversal directions give the same point.
            for (size_t i = 0; i < n; ++i) {
                const size_t j = (i + 1) % n;
                if (d[i] <= eps) next.push_back(pts[i]);
                const bool inOut = d[i] < -eps && d[j] > eps;
                const bool outIn = d[i] > eps && d[j] < -eps;
                if (inOut || outIn) {
                    const size_t in = inOut ? i : j, out = inOut ? j : i;
                    const double t = d[in] / (d[in] - d[out]);
                    next.push_back(pts[in] + t * (pts[out] - pts[in]));
                }
            }
        }
        if (next.empty()) return ConvexPolygon2();
        // Re-hull so the loop stays convex, counter-clockwise and free of
        // near-duplicates even after a degenerate step.
        std::vector<V2> loop;
        for (int i : hullIndices(next, eps)) loop.push_back(next[i]);
        pts = std::move(loop);
    }
    return ConvexPolygon2::hull(pts, tol);
}

}  // namespace fcg::geometry
