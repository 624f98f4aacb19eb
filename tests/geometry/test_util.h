// Helpers for the geometry tests: independent reference computations that do
// not go through the clipper (brute-force vertex enumeration, Qhull volume).
#pragma once

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <libqhull_r/qhull_ra.h>

#include "geometry/polytope.h"

namespace fcg::geometry::test {

inline std::vector<Plane> boxPlanes(const Box &b) {
    std::vector<Plane> h;
    for (int k = 0; k < 3; ++k) {
        h.push_back(Plane{Eigen::Vector3d::Unit(k), b.hi[k]});
        h.push_back(Plane{-Eigen::Vector3d::Unit(k), -b.lo[k]});
    }
    return h;
}

// Every intersection point of three planes that satisfies all planes within
// `slack`, de-duplicated within `merge`. Exact vertex set of the polytope.
inline std::vector<Eigen::Vector3d> bruteVertices(std::vector<Plane> planes, const Box &box, double slack = 1e-9,
                                                  double merge = 1e-7) {
    for (auto &p : planes) {
        const double n = p.normal.norm();
        p.normal /= n;
        p.offset /= n;
    }
    for (const auto &p : boxPlanes(box)) planes.push_back(p);
    std::vector<Eigen::Vector3d> out;
    const size_t n = planes.size();
    for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j)
            for (size_t k = j + 1; k < n; ++k) {
                Eigen::Matrix3d A;
                A.row(0) = planes[i].normal;
                A.row(1) = planes[j].normal;
                A.row(2) = planes[k].normal;
                if (std::abs(A.determinant()) < 1e-9) continue;
                const Eigen::Vector3d x = A.partialPivLu().solve(
                    Eigen::Vector3d(planes[i].offset, planes[j].offset, planes[k].offset));
                bool ok = true;
                for (const auto &p : planes)
                    if (p.distance(x) > slack) {
                        ok = false;
                        break;
                    }
                if (!ok) continue;
                bool dup = false;
                for (const auto &y : out)
                    if ((x - y).norm() < merge) dup = true;
                if (!dup) out.push_back(x);
            }
    return out;
}

// Volume of conv(points) by Qhull's own 'FA' computation; 0 when Qhull finds
// the set flat or too small.
inline double qhullVolume(const std::vector<Eigen::Vector3d> &pts) {
    if (pts.size() < 4) return 0.0;
    std::vector<coordT> c;
    for (const auto &p : pts) c.insert(c.end(), {p.x(), p.y(), p.z()});
    auto qh = std::make_unique<qhT>();
    FILE *devnull = std::fopen("/dev/null", "w");
    qh_zero(qh.get(), devnull);
    char cmd[] = "qhull FA";
    const int code = qh_new_qhull(qh.get(), 3, static_cast<int>(pts.size()), c.data(), False, cmd, nullptr, devnull);
    double vol = 0.0;
    if (code == 0) {
        qh_getarea(qh.get(), qh->facet_list);
        vol = qh->totvol;
    }
    qh_freeqhull(qh.get(), !qh_ALL);
    int a = 0, b = 0;
    qh_memfreeshort(qh.get(), &a, &b);
    std::fclose(devnull);
    return vol;
}

// Volume and centroid of conv(points) from Qhull's triangulated hull ('Qt'),
// by tetrahedra from the point mean; false if Qhull fails.
inline bool qhullVolumeCentroid(const std::vector<Eigen::Vector3d> &pts, double &vol, Eigen::Vector3d &centroid) {
    if (pts.size() < 4) return false;
    std::vector<coordT> c;
    Eigen::Vector3d c0 = Eigen::Vector3d::Zero();
    for (const auto &p : pts) {
        c.insert(c.end(), {p.x(), p.y(), p.z()});
        c0 += p;
    }
    c0 /= static_cast<double>(pts.size());
    auto qh = std::make_unique<qhT>();
    FILE *devnull = std::fopen("/dev/null", "w");
    qh_zero(qh.get(), devnull);
    char cmd[] = "qhull Qt";
    const int code = qh_new_qhull(qh.get(), 3, static_cast<int>(pts.size()), c.data(), False, cmd, nullptr, devnull);
    vol = 0.0;
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    if (code == 0) {
        for (facetT *f = qh->facet_list; f && f->next; f = f->next) {
            Eigen::Vector3d v[3];
            for (int i = 0; i < 3; ++i) {
                const coordT *x = static_cast<vertexT *>(f->vertices->e[i].p)->point;
                v[i] = Eigen::Vector3d(x[0], x[1], x[2]) - c0;
            }
            const Eigen::Vector3d nrm(f->normal[0], f->normal[1], f->normal[2]);
            if ((v[1] - v[0]).cross(v[2] - v[0]).dot(nrm) < 0) std::swap(v[1], v[2]);
            const double w = v[0].dot(v[1].cross(v[2])) / 6.0;
            vol += w;
            g += w * (v[0] + v[1] + v[2]) / 4.0;
        }
        centroid = c0 + g / vol;
    }
    qh_freeqhull(qh.get(), !qh_ALL);
    int a = 0, b = 0;
    qh_memfreeshort(qh.get(), &a, &b);
    std::fclose(devnull);
    return code == 0;
}

inline void expectNear(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double tol) {
    EXPECT_LE((a - b).norm(), tol) << "got (" << a.transpose() << "), expected (" << b.transpose() << ")";
}

// Every vertex satisfies every plane within `slack`.
inline void expectInside(const ConvexPolytope &p, const std::vector<Plane> &planes, double slack) {
    for (const auto &v : p.vertices())
        for (const auto &pl : planes) {
            const Plane u = pl.normalized();
            EXPECT_LE(u.distance(v), slack);
        }
}

// Faces are closed and consistent: every directed edge has its reverse.
inline bool closedSurface(const ConvexPolytope &p) {
    std::vector<std::pair<int, int>> e;
    for (const auto &f : p.faces())
        for (size_t k = 0; k < f.loop.size(); ++k) e.emplace_back(f.loop[k], f.loop[(k + 1) % f.loop.size()]);
    for (const auto &[a, b] : e) {
        int fwd = 0, rev = 0;
        for (const auto &[c, d] : e) {
            fwd += (c == a && d == b);
            rev += (c == b && d == a);
        }
        if (fwd != 1 || rev != 1) return false;
    }
    return true;
}

}  // namespace fcg::geometry::test
