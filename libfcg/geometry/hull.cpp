#include "geometry/hull.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include <libqhull_r/qhull_ra.h>

#include "common/c_locale.h"
#include "common/error.h"
#include "geometry/brep.h"
#include "geometry/validate.h"

namespace fcg::geometry {

namespace {

// Qhull reports through a FILE*; give it a memory stream so its messages end
// up in our exception instead of on the process's stderr.
struct MemStream {
    char *buf = nullptr;
    size_t len = 0;
    FILE *f = nullptr;
    MemStream() { f = open_memstream(&buf, &len); }
    ~MemStream() {
        if (f) std::fclose(f);
        std::free(buf);
    }
    std::string text() {
        if (f) std::fflush(f);
        return buf ? std::string(buf, len) : std::string();
    }
};

// The hull of a full-dimensional point set as a B-rep straight from Qhull:
// the vertices are input points (bit for bit), the faces Qhull's facets with
// its unit outward normals. Default options ("qhull"): facets that Qhull
// cannot tell apart at its precision (~1e-15 relative, far below eps) are
// merged into one polygon, so a cube gives 6 faces, not 12 triangles.
// (Clipping a box by the facet planes would also work, but where many facets
// meet at one point the eps-snapping of the clipper moves vertices by up to
// eps / sin(dihedral angle); reading Qhull's topology avoids that.)
detail::Brep qhullBrep(const std::vector<Eigen::Vector3d> &pts) {
    std::vector<coordT> coords;
    coords.reserve(3 * pts.size());
    for (const auto &p : pts) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
    MemStream err;
    auto qh = std::make_unique<qhT>();
    qhT *q = qh.get();
    qh_zero(q, err.f);
    char cmd[] = "qhull";
    const ScopedCLocale c_numbers;  // qhull prints its messages' numbers with fprintf
    const int code =
        qh_new_qhull(q, 3, static_cast<int>(pts.size()), coords.data(), False, cmd, nullptr, err.f ? err.f : stderr);
    std::vector<Face> faces;
    if (code == 0) {
        for (facetT *facet = q->facet_list; facet && facet->next; facet = facet->next) {
            Face f;
            // Qhull: normal . x + offset <= 0 inside, normal outward and unit.
            f.plane = Plane{Eigen::Vector3d(facet->normal[0], facet->normal[1], facet->normal[2]), -facet->offset};
            setT *vs = qh_facet3vertex(q, facet);  // vertices in cyclic order
            const int m = qh_setsize(q, vs);
            for (int i = 0; i < m; ++i)
                f.loop.push_back(qh_pointid(q, static_cast<vertexT *>(vs->e[i].p)->point));
            qh_settempfree(q, &vs);
            // Make the loop counter-clockwise about the outward normal.
            detail::orientLoop(pts, f.loop, f.plane.normal);
            faces.push_back(std::move(f));
        }
    }
    qh_freeqhull(q, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(q, &curlong, &totlong);
    if (code != 0) fail(FCG_E_INTERNAL, "geometry: qhull failed (code " + std::to_string(code) + "): " + err.text());

    // Keep the points that are vertices, in input order.
    detail::Brep b;
    b.dim = 3;
    std::vector<int> id(pts.size(), -1);
    for (const Face &f : faces)
        for (int v : f.loop) id[v] = 0;
    for (size_t i = 0; i < pts.size(); ++i)
        if (id[i] == 0) {
            id[i] = static_cast<int>(b.verts.size());
            b.verts.push_back(pts[i]);
        }
    for (Face &f : faces) {
        for (int &v : f.loop) v = id[v];
        b.faces.push_back(std::move(f));
    }
    return b;
}

}  // namespace

std::vector<Eigen::Vector3d> mergeClosePoints(const std::vector<Eigen::Vector3d> &points, double eps) {
    std::vector<Eigen::Vector3d> unique;
    unique.reserve(points.size());
    for (const auto &p : points) {
        bool dup = false;
        for (const auto &u : unique)
            if ((p - u).norm() <= eps) {
                dup = true;
                break;
            }
        if (!dup) unique.push_back(p);
    }
    return unique;
}

ConvexPolytope convexHull(const std::vector<Eigen::Vector3d> &points, const Tolerance &tol) {
    for (size_t i = 0; i < points.size(); ++i) requireFinite(points[i], "hull point " + std::to_string(i));
    if (points.empty()) return ConvexPolytope(tol);
    const double eps = tol.eps();
    const detail::AffineFrame f = detail::affineFrame(points, eps);
    if (f.dim < 3) return detail::makePolytope(detail::flatBrep(points, f.dim == 2 ? &f.n : nullptr, eps), tol);

    // No two vertices of the result within eps, as in the clipper's output.
    const std::vector<Eigen::Vector3d> unique = mergeClosePoints(points, eps);
    return detail::makePolytope(qhullBrep(unique), tol);
}

ConvexPolytope convexHull(const ConvexPolytope &a, const ConvexPolytope &b) {
    std::vector<Eigen::Vector3d> pts = a.vertices();
    pts.insert(pts.end(), b.vertices().begin(), b.vertices().end());
    return convexHull(pts, Tolerance::looser(a.tolerance(), b.tolerance()));
}

}  // namespace fcg::geometry
