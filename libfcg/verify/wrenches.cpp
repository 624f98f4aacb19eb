#include "verify/wrenches.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace fcg::verify {

void tangent_basis(const Eigen::Vector3d &n, Eigen::Vector3d &u, Eigen::Vector3d &v) {
    // The axis least aligned with n is at least ~55 degrees away from it, so
    // n x a is never near zero.
    int axis = 0;
    for (int i = 1; i < 3; ++i)
        if (std::abs(n[i]) < std::abs(n[axis])) axis = i;
    u = n.cross(Eigen::Vector3d::Unit(axis)).normalized();
    v = n.cross(u);
}

namespace {

// u along the part of `towards` orthogonal to n, when that is longer than
// min_length; false (u, v untouched) otherwise.
bool tangent_towards(const Eigen::Vector3d &n, const Eigen::Vector3d &towards, double min_length, Eigen::Vector3d &u,
                     Eigen::Vector3d &v) {
    const Eigen::Vector3d t = towards - towards.dot(n) * n;
    const double len = t.norm();
    if (!(len > min_length)) return false;
    u = t / len;
    v = n.cross(u);
    return true;
}

}  // namespace

void contact_tangent_basis(const std::vector<Contact> &contacts, size_t i, const Eigen::Vector3d &n,
                           const Eigen::Vector3d &center, double min_length, Eigen::Vector3d &u, Eigen::Vector3d &v) {
    const Eigen::Vector3d &p = contacts[i].point;
    if (tangent_towards(n, center - p, min_length, u, v)) return;
    const size_t m = contacts.size();
    if (m < 2) {
        tangent_basis(n, u, v);
        return;
    }
    // Towards the other contacts' centroid: it does not depend on their order.
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (size_t j = 0; j < m; ++j)
        if (j != i) sum += contacts[j].point - p;
    if (tangent_towards(n, sum / static_cast<double>(m - 1), min_length, u, v)) return;
    // The centroid on the normal line too (a symmetric grasp: a regular
    // tetrahedron's face centres): towards the other contact farthest off the
    // line, the first in order among those within kTieRelative of it.
    auto off_line = [&](size_t j) {
        const Eigen::Vector3d d = contacts[j].point - p;
        return (d - d.dot(n) * n).norm();
    };
    double farthest = 0;
    for (size_t j = 0; j < m; ++j)
        if (j != i) farthest = std::max(farthest, off_line(j));
    for (size_t j = 0; j < m; ++j)
        if (j != i && off_line(j) >= (1 - kTieRelative) * farthest &&
            tangent_towards(n, contacts[j].point - p, min_length, u, v))
            return;
    tangent_basis(n, u, v);
}

Eigen::Matrix3Xd cone_edges(const Eigen::Vector3d &n, double mu, int m) {
    Eigen::Vector3d u, v;
    tangent_basis(n, u, v);
    return cone_edges(n, mu, m, u, v);
}

Eigen::Matrix3Xd cone_edges(const Eigen::Vector3d &n, double mu, int m, const Eigen::Vector3d &u,
                            const Eigen::Vector3d &v) {
    if (mu == 0.0) return n;
    Eigen::Matrix3Xd edges(3, m);
    const double pi = std::acos(-1.0);
    // Beyond ~1.3e154 the squared norm of n + mu t overflows and every edge
    // came out zero (no grasp passed at mu = 1e155); scaling n by 1 / mu
    // gives the same direction. Below the switch the edges are as they were.
    const bool huge = mu > 1e100;
    for (int k = 0; k < m; ++k) {
        const double t = 2.0 * pi * k / m;
        const Eigen::Vector3d tangent = std::cos(t) * u + std::sin(t) * v;
        edges.col(k) = (huge ? Eigen::Vector3d(n / mu + tangent) : Eigen::Vector3d(n + mu * tangent)).normalized();
    }
    return edges;
}

WrenchMatrix contact_wrenches(const std::vector<Contact> &contacts, const WrenchOptions &options) {
    validate(contacts, options);
    const int per_contact = options.mu == 0.0 ? 1 : options.cone_edges;
    WrenchMatrix w(6, static_cast<Eigen::Index>(contacts.size()) * per_contact);
    Eigen::Index col = 0;
    for (size_t i = 0; i < contacts.size(); ++i) {
        const Contact &c = contacts[i];
        // Re-normalise: validate() allowed a slack of kNormalUnitSlack.
        const Eigen::Vector3d n = c.normal.normalized();
        Eigen::Vector3d u, v;
        contact_tangent_basis(contacts, i, n, options.center, kTowardsCentreMin * options.torque_scale, u, v);
        const Eigen::Matrix3Xd e = cone_edges(n, options.mu, per_contact, u, v);
        const Eigen::Vector3d arm = (c.point - options.center) / options.torque_scale;
        for (Eigen::Index k = 0; k < e.cols(); ++k, ++col) {
            w.col(col).head<3>() = e.col(k);
            w.col(col).tail<3>() = arm.cross(e.col(k));
        }
    }
    return w;
}

}  // namespace fcg::verify
