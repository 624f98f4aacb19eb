// The in-plane axis of a shrunk face (face_axis.h), from its moments.
#include "pipeline/face_axis.h"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace fcg::pipeline::detail {

namespace {

// The axis of convex pieces about `c`, by fans of triangles: over a
// triangle (a, b, d) from c the integral of x x^T is
// A/12 (aa^T + bb^T + dd^T + ss^T) with s = a + b + d, and that of
// (w . x)^3 is A/10 times the sum of all degree-3 monomials of the corners'
// w-coordinates; the vector integral of |x|^2 x follows from the latter by
// polarisation, (u.x)^2 (w.x) = (((u+w).x)^3 - ((u-w).x)^3 - 2 (w.x)^3) / 6.
Eigen::Vector3d principal_axis(const std::vector<geometry::Polygon3> &pieces, const Eigen::Vector3d &c) {
    struct Tri {
        Eigen::Vector3d a, b, d;
        double area;
    };
    static thread_local std::vector<Tri> tris;
    tris.clear();
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
    double area = 0;
    for (const auto &piece : pieces)
        for (size_t k = 1; k + 1 < piece.points.size(); ++k) {
            const Eigen::Vector3d a = piece.points[0] - c, b = piece.points[k] - c, d = piece.points[k + 1] - c;
            const double A = 0.5 * (b - a).cross(d - a).norm();
            const Eigen::Vector3d s = a + b + d;
            second += A / 12 * (a * a.transpose() + b * b.transpose() + d * d.transpose() + s * s.transpose());
            area += A;
            tris.push_back({a, b, d, A});
        }
    if (!(area > 0)) return Eigen::Vector3d::Zero();
    auto cubic = [](const Eigen::Vector3d &w) {  // the integral of (w . x)^3 (tris: this thread's, above)
        double sum = 0;
        for (const Tri &t : tris) {
            const double x = w.dot(t.a), y = w.dot(t.b), z = w.dot(t.d);
            sum += t.area / 10 *
                   (x * x * x + y * y * y + z * z * z + x * x * (y + z) + y * y * (x + z) + z * z * (x + y) + x * y * z);
        }
        return sum;
    };
    // First choice, a direction with a sign of its own (a trapezoid's
    // towards its wider side): the integral of |x|^2 x.
    Eigen::Vector3d v;
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    for (int k = 0; k < 3; ++k) {
        v[k] = 0;
        for (int e = 0; e < 3; ++e)
            v[k] += (cubic(I.col(e) + I.col(k)) - cubic(I.col(e) - I.col(k)) - 2 * cubic(I.col(k))) / 6;
    }
    // Moments below 1e-4 of their scale are taken as zero: a float mesh's
    // rounding (~1e-7 of its coordinates, which may be far larger than the
    // face) must not make them. The scale needs the largest eigenvalue,
    // which is at most the trace (the matrix is positive semidefinite): a v
    // above the trace's scale (with 1% to spare for rounding) passes without
    // it, as it does for most faces of a scan.
    if (v.norm() > 1.01e-4 * area * std::pow(second.trace() / area, 1.5)) return v.normalized();
    // Eigenvalues only, then: the QR steps give them bit for bit as when
    // the eigenvectors are accumulated too, and few faces need those.
    const Eigen::Vector3d lambda =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(second, Eigen::EigenvaluesOnly).eigenvalues();  // ascending: ~0 along the normal
    const double scale = area * std::pow(lambda[2] / area, 1.5);
    if (v.norm() > 1e-4 * scale) return v.normalized();
    // Then the major axis, signed by the third moment along it.
    if (!(lambda[2] - lambda[1] > 1e-4 * lambda[2])) return Eigen::Vector3d::Zero();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(second);
    Eigen::Vector3d w = eig.eigenvectors().col(2).normalized();
    if (cubic(w) < -1e-4 * scale) w = -w;
    return w;
}

}  // namespace

Eigen::Vector3d face_axis(const ShrunkFace &face) { return principal_axis(face.pieces, face.centroid); }

}  // namespace fcg::pipeline::detail
