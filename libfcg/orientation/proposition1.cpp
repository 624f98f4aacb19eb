#include "orientation/proposition1.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "orientation/input.h"
#include "orientation/tetra.h"

namespace fcg::orientation {
namespace {

// 0 in the 2-D interior of conv(rays), decided by the largest angular gap:
// points in a plane avoid a closed half-plane through 0 iff every gap
// between consecutive directions is < pi.
double largest_gap(const std::vector<Vec3> &rays, const Vec3 &normal) {
    if (rays.empty()) return 2 * M_PI;
    const Vec3 u = any_orthogonal(normal);
    const Vec3 w = normal.cross(u);
    std::vector<double> ang;
    for (const Vec3 &r : rays) ang.push_back(std::atan2(r.dot(w), r.dot(u)));
    std::sort(ang.begin(), ang.end());
    double gap = ang.front() + 2 * M_PI - ang.back();
    for (size_t k = 1; k < ang.size(); ++k) gap = std::max(gap, ang[k] - ang[k - 1]);
    return gap;
}

// Gaps this close to pi count as pi: the strict inequality of the paper.
constexpr double kGapTolerance = 1e-12;

}  // namespace

Proposition1 proposition1(const Quad &normals, double mu) {
    const double alpha = friction_half_angle(mu);
    const Quad n = validated_normals(normals);
    Proposition1 r;
    if (origin_inradius(n) > 0.0) {
        r.origin_in_hull = true;
        r.accepted = true;
        return r;
    }
    // Pi_l: the facet plane closest to the origin. For coplanar tips every
    // non-degenerate triple gives the same plane.
    double best = INFINITY;
    for (int j = 0; j < 4; ++j) {
        const int a = (j + 1) % 4, b = (j + 2) % 4, c = (j + 3) % 4;
        const Vec3 cr = (n[b] - n[a]).cross(n[c] - n[a]);
        if (cr.norm() < 1e-14) continue;  // coincident tips: no plane
        Vec3 m = cr.normalized();
        double d = m.dot(n[a]);
        if (d < 0) {
            m = -m;
            d = -d;
        }
        if (d < best) {
            best = d;
            r.plane_normal = m;
            r.defining = {{a, b, c}};
            std::sort(r.defining.begin(), r.defining.end());
        }
    }
    if (!std::isfinite(best)) return r;  // at most two distinct normals: reject
    r.phi = std::asin(std::min(1.0, best));

    // Pi'_l ∩ C_i: directions in the plane within alpha of n_i. With theta the
    // angle of n_i to the plane and e the unit projection of n_i on it, they
    // are cos(psi) e + sin(psi) (m x e), |psi| <= acos(cos(alpha)/cos(theta)).
    const Vec3 &m = r.plane_normal;
    std::vector<Vec3> rays;
    for (const Vec3 &ni : n) {
        const Vec3 proj = ni - m.dot(ni) * m;
        const double cos_theta = proj.norm();
        if (cos_theta == 0.0 || cos_theta < std::cos(alpha)) continue;  // theta > alpha
        const Vec3 e = proj / cos_theta;
        const double psi = std::acos(std::min(1.0, std::cos(alpha) / cos_theta));
        const Vec3 f = m.cross(e);
        rays.push_back(std::cos(psi) * e + std::sin(psi) * f);
        rays.push_back(std::cos(psi) * e - std::sin(psi) * f);
    }
    r.ray_count = static_cast<int>(rays.size());
    for (size_t k = 0; k < rays.size(); ++k) r.rays[k] = rays[k];
    r.max_gap = largest_gap(rays, m);
    r.accepted = r.phi < alpha && r.max_gap < M_PI - kGapTolerance;
    return r;
}

}  // namespace fcg::orientation
