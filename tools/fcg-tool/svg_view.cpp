#include "svg_view.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fcg::tool {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 cross(const Vec3 &a, const Vec3 &b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec3 outward(const double inward_normal[3]) { return {-inward_normal[0], -inward_normal[1], -inward_normal[2]}; }

View view_at(double azimuth_deg, double elevation_deg) {
    const double az = azimuth_deg * kPi / 180, el = elevation_deg * kPi / 180;
    View v;
    v.toward = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    v.right = {-std::sin(az), std::cos(az), 0};  // (0, 0, 1) x toward, normalised
    v.up = cross(v.toward, v.right);
    v.azimuth_deg = azimuth_deg;
    v.elevation_deg = elevation_deg;
    return v;
}

}  // namespace

View candidate_view(size_t k) {
    return view_at(35.0 + 60.0 * static_cast<double>(k % 6), k < 6 ? 30.0 : -30.0);
}

View choose_view(const double points[4][3], const double inward_normals[4][3]) {
    View best = candidate_view(0);
    int best_clear = -1;
    double best_spread = -1;
    for (size_t k = 0; k < kViewCount; ++k) {
        const View v = candidate_view(k);
        int clear = 0;
        double spread = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 4; ++i) {
            if (dot(outward(inward_normals[i]), v.toward) > 0.1) ++clear;
            for (int j = i + 1; j < 4; ++j) {
                const Vec3 d = {points[i][0] - points[j][0], points[i][1] - points[j][1], points[i][2] - points[j][2]};
                spread = std::min(spread, std::hypot(dot(d, v.right), dot(d, v.up)));
            }
        }
        // A spread within 1% of the best is a tie, kept by the earlier view (rounding noise never decides).
        if (clear > best_clear || (clear == best_clear && spread > 1.01 * best_spread)) {
            best = v;
            best_clear = clear;
            best_spread = spread;
        }
    }
    return best;
}

bool faces_viewer(const View &v, const double inward_normal[3]) {
    return dot(outward(inward_normal), v.toward) > 1e-9;
}

double brightness(const View &v, const double inward_normal[3]) {
    // The light, in view coordinates (-0.5 right, 0.8 up, 0.4 toward), normalised.
    const double len = std::sqrt(0.5 * 0.5 + 0.8 * 0.8 + 0.4 * 0.4);
    const Vec3 n = outward(inward_normal);
    const double lambert = (-0.5 * dot(n, v.right) + 0.8 * dot(n, v.up) + 0.4 * dot(n, v.toward)) / len;
    return 0.5 + 0.5 * std::max(0.0, lambert);
}

Projection fit_view(const View &v, const std::vector<Vec3> &points, double x, double y, double width, double height) {
    double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    double hi[2] = {-lo[0], -lo[1]};
    for (const Vec3 &p : points) {
        const double u[2] = {dot(p, v.right), dot(p, v.up)};
        for (int k = 0; k < 2; ++k) {
            lo[k] = std::min(lo[k], u[k]);
            hi[k] = std::max(hi[k], u[k]);
        }
    }
    Projection pr;
    pr.view = v;
    if (points.empty()) return pr;
    const double w = hi[0] - lo[0], h = hi[1] - lo[1];
    const double s = std::min(w > 0 ? width / w : 1e300, h > 0 ? height / h : 1e300);
    pr.scale = s < 1e300 ? s : 1;
    pr.origin_x = x + width / 2 - pr.scale * (lo[0] + hi[0]) / 2;
    pr.origin_y = y + height / 2 + pr.scale * (lo[1] + hi[1]) / 2;
    return pr;
}

std::vector<size_t> drawing_order(const View &v, const std::vector<FaceInfo> &faces) {
    std::vector<std::pair<double, size_t>> keyed;
    for (size_t f = 0; f < faces.size(); ++f) {
        if (!faces_viewer(v, faces[f].normal) || faces[f].loops.empty()) continue;
        const std::vector<double> &outer = faces[f].loops[0];
        double depth = 0;
        for (size_t i = 0; i + 2 < outer.size(); i += 3) depth += dot(vec3(&outer[i]), v.toward);
        keyed.emplace_back(outer.empty() ? 0 : depth / static_cast<double>(outer.size() / 3), f);
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<size_t> order;
    for (const auto &k : keyed) order.push_back(k.second);
    return order;
}

double polygon_area(const std::vector<double> &pts) {
    Vec3 sum = {0, 0, 0};  // Newell: twice the vector area
    for (size_t i = 0, n = pts.size() / 3; i < n; ++i) {
        const Vec3 c = cross(vec3(&pts[3 * i]), vec3(&pts[3 * ((i + 1) % n)]));
        for (int k = 0; k < 3; ++k) sum[k] += c[k];
    }
    return std::sqrt(dot(sum, sum)) / 2;
}

double exit_distance(const Vec3 &p, const Vec3 &d, const std::vector<FaceInfo> &faces) {
    double t = std::numeric_limits<double>::infinity();
    for (const FaceInfo &f : faces) {
        const Vec3 n = outward(f.normal);
        const double towards = dot(n, d);
        if (towards <= 1e-12 || f.loops.empty() || f.loops[0].size() < 3) continue;
        t = std::min(t, std::max(0.0, (dot(n, vec3(&f.loops[0][0])) - dot(n, p)) / towards));
    }
    return std::isfinite(t) ? t : 0;
}

Vec3 polygon_centroid(const std::vector<double> &pts) {
    const size_t n = pts.size() / 3;
    Vec3 c = {0, 0, 0}, mean = {0, 0, 0};
    if (n == 0) return c;
    for (size_t i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k) mean[k] += pts[3 * i + k] / static_cast<double>(n);
    // Fan triangles from the first corner, weighted by their (vector) area
    // projected on the polygon's own normal.
    const Vec3 a = vec3(&pts[0]);
    Vec3 normal = {0, 0, 0};
    std::vector<std::pair<Vec3, Vec3>> tris;  // (centroid, area vector)
    for (size_t i = 1; i + 1 < n; ++i) {
        const Vec3 b = vec3(&pts[3 * i]), d = vec3(&pts[3 * i + 3]);
        const Vec3 area = cross({b[0] - a[0], b[1] - a[1], b[2] - a[2]}, {d[0] - a[0], d[1] - a[1], d[2] - a[2]});
        for (int k = 0; k < 3; ++k) normal[k] += area[k];
        tris.push_back({{(a[0] + b[0] + d[0]) / 3, (a[1] + b[1] + d[1]) / 3, (a[2] + b[2] + d[2]) / 3}, area});
    }
    double total = 0;
    for (const auto &t : tris) {
        const double w = dot(t.second, normal);
        total += w;
        for (int k = 0; k < 3; ++k) c[k] += w * t.first[k];
    }
    if (!(std::fabs(total) > 0)) return mean;  // degenerate: the corners' mean
    for (int k = 0; k < 3; ++k) c[k] /= total;
    return c;
}

}  // namespace fcg::tool
