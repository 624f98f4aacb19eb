#include "shapes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <numeric>
#include <random>

namespace fcg::shapes {
namespace {

Point sub(const Point &a, const Point &b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Point cross(const Point &a, const Point &b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Point &a, const Point &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Point &a) { return std::sqrt(dot(a, a)); }

Mesh scaled_hull(std::vector<Point> pts, double edge_now, double edge_wanted) {
    const double s = edge_wanted / edge_now;
    for (auto &p : pts)
        for (double &c : p) c *= s;
    return convex_hull(pts);
}

// All sign combinations of (a, b, c), without repeats for zero entries.
void signs(std::vector<Point> &out, double a, double b, double c) {
    for (int i = 0; i < 8; ++i) {
        Point p{i & 1 ? -a : a, i & 2 ? -b : b, i & 4 ? -c : c};
        if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
    }
}
// Even (cyclic) permutations of (a, b, c) with all signs.
void cyclic(std::vector<Point> &out, double a, double b, double c) {
    signs(out, a, b, c);
    signs(out, b, c, a);
    signs(out, c, a, b);
}

}  // namespace

Mesh convex_hull(const std::vector<Point> &pts) {
    const std::size_t n = pts.size();
    double scale = 0;
    for (const auto &p : pts) scale = std::max(scale, norm(p));
    const double eps = 1e-9 * std::max(scale, 1.0);
    Mesh m;
    m.vertices = pts;
    // Each supporting plane, found from any three points, once.
    std::vector<std::pair<Point, double>> planes;
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j)
            for (std::size_t k = j + 1; k < n; ++k) {
                Point nrm = cross(sub(pts[j], pts[i]), sub(pts[k], pts[i]));
                const double len = norm(nrm);
                if (len < eps) continue;
                for (double &c : nrm) c /= len;
                double d = dot(nrm, pts[i]);
                bool pos = false, neg = false;
                for (const auto &p : pts) {
                    const double s = dot(nrm, p) - d;
                    pos |= s > eps;
                    neg |= s < -eps;
                }
                if (pos && neg) continue;
                if (pos) { for (double &c : nrm) c = -c; d = -d; }  // outward
                bool seen = false;
                for (const auto &pl : planes)
                    seen |= dot(pl.first, nrm) > 1 - 1e-9 && std::abs(pl.second - d) < eps;
                if (!seen) planes.push_back({nrm, d});
            }
    for (const auto &[nrm, d] : planes) {
        std::vector<uint32_t> on;
        Point c{0, 0, 0};
        for (uint32_t i = 0; i < n; ++i)
            if (std::abs(dot(nrm, pts[i]) - d) < eps) {
                on.push_back(i);
                for (int k = 0; k < 3; ++k) c[k] += pts[i][k];
            }
        for (double &x : c) x /= static_cast<double>(on.size());
        // Order the facet's points counter-clockwise about the outward normal.
        Point u = sub(pts[on[0]], c);
        const double ul = norm(u);
        for (double &x : u) x /= ul;
        const Point v = cross(nrm, u);
        std::sort(on.begin(), on.end(), [&](uint32_t a, uint32_t b) {
            const Point da = sub(pts[a], c), db = sub(pts[b], c);
            return std::atan2(dot(da, v), dot(da, u)) < std::atan2(dot(db, v), dot(db, u));
        });
        for (std::size_t i = 1; i + 1 < on.size(); ++i) m.triangles.push_back({on[0], on[i], on[i + 1]});
    }
    return m;
}

Mesh tetrahedron(double edge) {
    // Alternate corners of a cube of side 2: edge 2*sqrt(2).
    return scaled_hull({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}, 2 * std::sqrt(2.0), edge);
}

Mesh cube(double edge) { return box({edge, edge, edge}, {0, 0, 0}); }

Mesh octahedron(double edge) {
    return scaled_hull({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}, std::sqrt(2.0), edge);
}

Mesh dodecahedron(double edge) {
    const double phi = (1 + std::sqrt(5.0)) / 2;
    std::vector<Point> p;
    signs(p, 1, 1, 1);
    cyclic(p, 0, 1 / phi, phi);
    return scaled_hull(p, 2 / phi, edge);
}

Mesh icosahedron(double edge) {
    const double phi = (1 + std::sqrt(5.0)) / 2;
    std::vector<Point> p;
    cyclic(p, 0, 1, phi);
    return scaled_hull(p, 2, edge);
}

Mesh rhombicuboctahedron(double edge) {
    const double a = 1 + std::sqrt(2.0);
    std::vector<Point> p;
    signs(p, 1, 1, a);
    signs(p, 1, a, 1);
    signs(p, a, 1, 1);
    return scaled_hull(p, 2, edge);
}

Mesh geodesic_sphere(int levels, double jitter, uint32_t seed) {
    Mesh m = icosahedron(1);
    auto unit = [](Point p) {
        const double r = norm(p);
        for (double &c : p) c /= r;
        return p;
    };
    for (Point &v : m.vertices) v = unit(v);
    double edge = norm(sub(m.vertices[m.triangles[0][0]], m.vertices[m.triangles[0][1]]));
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
        auto middle = [&](uint32_t a, uint32_t b) {
            const auto key = std::minmax(a, b);
            const auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            const Point &p = m.vertices[a], &q = m.vertices[b];
            m.vertices.push_back(unit({p[0] + q[0], p[1] + q[1], p[2] + q[2]}));
            return mid[key] = static_cast<uint32_t>(m.vertices.size() - 1);
        };
        std::vector<std::array<uint32_t, 3>> split;
        for (const auto &t : m.triangles) {
            const uint32_t ab = middle(t[0], t[1]), bc = middle(t[1], t[2]), ca = middle(t[2], t[0]);
            split.push_back({t[0], ab, ca});
            split.push_back({ab, t[1], bc});
            split.push_back({ca, bc, t[2]});
            split.push_back({ab, bc, ca});
        }
        m.triangles = std::move(split);
        edge /= 2;
    }
    // std::mt19937's output is fixed by the standard (its distributions are not).
    std::mt19937 rng(seed);
    for (Point &v : m.vertices) {
        Point r;
        for (double &c : r) c = 2.0 * (rng() / 4294967296.0) - 1.0;
        const double along = dot(r, v);
        Point moved;
        for (int k = 0; k < 3; ++k) moved[k] = v[k] + jitter * edge * (r[k] - along * v[k]);
        v = unit(moved);
    }
    return m;
}

namespace {
// A draw in [-1, 1) from std::mt19937, whose output the standard fixes.
double unit_draw(std::mt19937 &rng) { return 2.0 * (rng() / 4294967296.0) - 1.0; }
}  // namespace

Mesh scanned_box(int cells, double jitter, uint32_t seed) {
    std::mt19937 rng(seed);
    Mesh m;
    const int n = cells;
    std::map<std::array<int, 3>, uint32_t> ids;  // grid point -> vertex, shared by the sides that meet there
    auto vertex = [&](const std::array<int, 3> &c) {
        if (auto it = ids.find(c); it != ids.end()) return it->second;
        Point p;
        int boundary = 0, axis = 0;
        for (int k = 0; k < 3; ++k) {
            p[k] = -1 + 2.0 * c[k] / n;
            if (c[k] == 0 || c[k] == n) ++boundary, axis = k;
        }
        if (boundary == 1) p[axis] *= 1 + jitter * unit_draw(rng);  // inside a side: off its plane
        m.vertices.push_back(p);
        return ids[c] = static_cast<uint32_t>(m.vertices.size() - 1);
    };
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side)
            for (int a = 0; a < n; ++a)
                for (int b = 0; b < n; ++b) {
                    auto at = [&](int s, int t) {
                        std::array<int, 3> c;
                        c[axis] = side ? n : 0;
                        c[(axis + 1) % 3] = s;
                        c[(axis + 2) % 3] = t;
                        return vertex(c);
                    };
                    uint32_t q[4] = {at(a, b), at(a + 1, b), at(a + 1, b + 1), at(a, b + 1)};
                    if (side == 0) std::swap(q[1], q[3]);  // counter-clockwise seen from outside
                    m.triangles.push_back({q[0], q[1], q[2]});
                    m.triangles.push_back({q[0], q[2], q[3]});
                }
    return m;
}

Mesh scanned_cylinder(int slices, int stacks, int rings, double jitter, uint32_t seed, double top_radius) {
    std::mt19937 rng(seed);
    const double pi = std::acos(-1.0);
    Mesh m;
    auto add = [&](double r, double angle, double z) {
        m.vertices.push_back({r * std::cos(angle), r * std::sin(angle), z});
        return static_cast<uint32_t>(m.vertices.size() - 1);
    };
    const uint32_t s = static_cast<uint32_t>(slices);
    // side[k][j]: ring k (z = -1 + 2 k / stacks) at angle j; the rims k = 0
    // and k = stacks are the caps' outer rings too.
    std::vector<std::vector<uint32_t>> side(stacks + 1, std::vector<uint32_t>(s));
    for (int k = 0; k <= stacks; ++k)
        for (uint32_t j = 0; j < s; ++j) {
            const bool rim = k == 0 || k == stacks;
            const double r = 1 + (top_radius - 1) * k / stacks;
            side[k][j] = add(rim ? r : r + jitter * unit_draw(rng), 2 * pi * j / s, -1 + 2.0 * k / stacks);
        }
    auto quad = [&](uint32_t a, uint32_t b, uint32_t c, uint32_t d) {  // counter-clockwise seen from outside
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
    };
    for (int k = 0; k < stacks; ++k)
        for (uint32_t j = 0; j < s; ++j) {
            const uint32_t j1 = (j + 1) % s;
            quad(side[k][j], side[k][j1], side[k + 1][j1], side[k + 1][j]);
        }
    for (int top = 0; top < 2; ++top) {
        const double z = top ? 1.0 : -1.0;
        // ring i at radius i / rings; ring `rings` is the rim.
        std::vector<std::vector<uint32_t>> ring(rings + 1);
        ring[rings] = side[top ? stacks : 0];
        for (int i = 1; i < rings; ++i)
            for (uint32_t j = 0; j < s; ++j)
                ring[i].push_back(add((top ? top_radius : 1.0) * i / rings, 2 * pi * j / s, z * (1 + jitter * unit_draw(rng))));
        const uint32_t centre = add(0, 0, z * (1 + jitter * unit_draw(rng)));
        for (uint32_t j = 0; j < s; ++j) {
            const uint32_t j1 = (j + 1) % s;
            // Seen from outside, the top runs counter-clockwise about +z, the bottom about -z.
            if (top)
                m.triangles.push_back({centre, ring[1][j], ring[1][j1]});
            else
                m.triangles.push_back({centre, ring[1][j1], ring[1][j]});
            for (int i = 1; i < rings; ++i) {
                if (top)
                    quad(ring[i][j], ring[i + 1][j], ring[i + 1][j1], ring[i][j1]);
                else
                    quad(ring[i][j], ring[i][j1], ring[i + 1][j1], ring[i + 1][j]);
            }
        }
    }
    return m;
}

Mesh box(Point size, Point center) {
    std::vector<Point> p;
    for (int i = 0; i < 8; ++i)
        p.push_back({center[0] + (i & 1 ? 0.5 : -0.5) * size[0], center[1] + (i & 2 ? 0.5 : -0.5) * size[1],
                     center[2] + (i & 4 ? 0.5 : -0.5) * size[2]});
    return convex_hull(p);
}

Mesh prism(const std::vector<std::array<double, 2>> &poly, double z0, double z1) {
    const uint32_t n = static_cast<uint32_t>(poly.size());
    Mesh m;
    for (const auto &q : poly) m.vertices.push_back({q[0], q[1], z0});
    for (const auto &q : poly) m.vertices.push_back({q[0], q[1], z1});
    for (uint32_t i = 0; i < n; ++i) {
        const uint32_t j = (i + 1) % n;
        m.triangles.push_back({i, j, n + j});
        m.triangles.push_back({i, n + j, n + i});
    }
    // Caps by ear clipping the (simple, counter-clockwise) polygon.
    std::vector<uint32_t> idx(n);
    std::iota(idx.begin(), idx.end(), 0u);
    auto orient = [&](uint32_t a, uint32_t b, uint32_t c) {
        return (poly[b][0] - poly[a][0]) * (poly[c][1] - poly[a][1]) -
               (poly[b][1] - poly[a][1]) * (poly[c][0] - poly[a][0]);
    };
    while (idx.size() > 2) {
        bool clipped = false;
        for (std::size_t i = 0; i < idx.size() && !clipped; ++i) {
            const uint32_t a = idx[(i + idx.size() - 1) % idx.size()], b = idx[i], c = idx[(i + 1) % idx.size()];
            if (orient(a, b, c) <= 0) continue;
            bool empty = true;
            for (uint32_t j : idx)
                if (j != a && j != b && j != c && orient(a, b, j) >= 0 && orient(b, c, j) >= 0 && orient(c, a, j) >= 0)
                    empty = false;
            if (!empty) continue;
            m.triangles.push_back({n + a, n + b, n + c});  // top, seen from +z: counter-clockwise
            m.triangles.push_back({a, c, b});              // bottom, seen from -z
            idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(i));
            clipped = true;
        }
        if (!clipped) break;
    }
    return m;
}

Mesh uv_sphere(int stacks, int slices) {
    Mesh m;
    const double pi = 3.14159265358979323846;
    m.vertices.push_back({0, 0, -1});  // south pole: 0
    for (int i = 1; i < stacks; ++i) {
        const double th = -pi / 2 + pi * i / stacks;
        for (int j = 0; j < slices; ++j) {
            const double ph = 2 * pi * j / slices;
            m.vertices.push_back({std::cos(th) * std::cos(ph), std::cos(th) * std::sin(ph), std::sin(th)});
        }
    }
    const uint32_t north = static_cast<uint32_t>(m.vertices.size());
    m.vertices.push_back({0, 0, 1});
    auto ring = [&](int i, int j) { return static_cast<uint32_t>(1 + (i - 1) * slices + (j % slices)); };
    for (int j = 0; j < slices; ++j) {
        m.triangles.push_back({0, ring(1, j + 1), ring(1, j)});  // outward: counter-clockwise seen from outside
        m.triangles.push_back({north, ring(stacks - 1, j), ring(stacks - 1, j + 1)});
    }
    for (int i = 1; i + 1 < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            m.triangles.push_back({ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)});
            m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)});
        }
    return m;
}

std::vector<std::array<double, 2>> l_shape() { return {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}; }

std::vector<std::array<double, 2>> t_shape() {
    return {{1, 0}, {2, 0}, {2, 2}, {3, 2}, {3, 3}, {0, 3}, {0, 2}, {1, 2}};
}

std::vector<std::array<double, 2>> u_shape() {
    return {{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
}

std::vector<std::array<double, 2>> regular_polygon(int n) {
    const double pi = std::acos(-1.0);
    std::vector<std::array<double, 2>> p;
    for (int i = 0; i < n; ++i) p.push_back({std::cos(2 * pi * i / n), std::sin(2 * pi * i / n)});
    return p;
}

std::vector<std::array<double, 2>> star(int points, double r_out, double r_in) {
    std::vector<std::array<double, 2>> p;
    const double pi = 3.14159265358979323846;
    for (int i = 0; i < 2 * points; ++i) {
        const double r = i % 2 ? r_in : r_out, a = pi / 2 + i * pi / points;
        p.push_back({r * std::cos(a), r * std::sin(a)});
    }
    return p;
}

Mesh frame() {
    Mesh m;
    const double o[4][2] = {{0, 0}, {3, 0}, {3, 3}, {0, 3}}, in[4][2] = {{1, 1}, {2, 1}, {2, 2}, {1, 2}};
    for (double z : {0.0, 1.0}) {
        for (auto &p : o) m.vertices.push_back({p[0], p[1], z});
        for (auto &p : in) m.vertices.push_back({p[0], p[1], z});
    }
    // Vertex ids: bottom outer 0-3, bottom inner 4-7, top outer 8-11, top inner 12-15.
    for (uint32_t i = 0; i < 4; ++i) {
        const uint32_t j = (i + 1) % 4;
        m.triangles.push_back({8 + i, 8 + j, 12 + j});  // top ring, counter-clockwise from +z
        m.triangles.push_back({8 + i, 12 + j, 12 + i});
        m.triangles.push_back({i, 4 + j, j});            // bottom ring, seen from -z
        m.triangles.push_back({i, 4 + i, 4 + j});
        m.triangles.push_back({i, j, 8 + j});            // outer sides
        m.triangles.push_back({i, 8 + j, 8 + i});
        m.triangles.push_back({4 + i, 12 + j, 4 + j});   // inner sides, facing the hole
        m.triangles.push_back({4 + i, 12 + i, 12 + j});
    }
    return m;
}

Mesh transformed(Mesh m, double scale, Point t) {
    for (auto &p : m.vertices)
        for (int k = 0; k < 3; ++k) p[k] = scale * p[k] + t[k];
    return m;
}

namespace {
struct File {
    std::FILE *f;
    explicit File(const std::string &path, const char *mode) : f(std::fopen(path.c_str(), mode)) {}
    ~File() { if (f) std::fclose(f); }
};
Point tri_normal(const Mesh &m, const std::array<uint32_t, 3> &t) {
    Point n = cross(sub(m.vertices[t[1]], m.vertices[t[0]]), sub(m.vertices[t[2]], m.vertices[t[0]]));
    const double l = norm(n);
    if (l > 0) for (double &c : n) c /= l;
    return n;
}
}  // namespace

bool write_stl_ascii(const Mesh &m, const std::string &path) {
    File f(path, "w");
    if (!f.f) return false;
    std::fprintf(f.f, "solid fcg\n");
    for (const auto &t : m.triangles) {
        const Point n = tri_normal(m, t);
        std::fprintf(f.f, "facet normal %.17g %.17g %.17g\nouter loop\n", n[0], n[1], n[2]);
        for (uint32_t v : t)
            std::fprintf(f.f, "vertex %.17g %.17g %.17g\n", m.vertices[v][0], m.vertices[v][1], m.vertices[v][2]);
        std::fprintf(f.f, "endloop\nendfacet\n");
    }
    std::fprintf(f.f, "endsolid fcg\n");
    return std::ferror(f.f) == 0;
}

bool write_stl_binary(const Mesh &m, const std::string &path) {
    File f(path, "wb");
    if (!f.f) return false;
    char header[80] = {0};
    std::snprintf(header, sizeof header, "fcg binary stl");
    std::fwrite(header, 1, 80, f.f);
    const uint32_t count = static_cast<uint32_t>(m.triangles.size());
    std::fwrite(&count, 4, 1, f.f);
    for (const auto &t : m.triangles) {
        float buf[12];
        const Point n = tri_normal(m, t);
        for (int k = 0; k < 3; ++k) buf[k] = static_cast<float>(n[k]);
        for (int v = 0; v < 3; ++v)
            for (int k = 0; k < 3; ++k) buf[3 + 3 * v + k] = static_cast<float>(m.vertices[t[v]][k]);
        std::fwrite(buf, 4, 12, f.f);
        const uint16_t attr = 0;
        std::fwrite(&attr, 2, 1, f.f);
    }
    return std::ferror(f.f) == 0;
}

bool write_obj(const Mesh &m, const std::string &path) {
    File f(path, "w");
    if (!f.f) return false;
    for (const auto &p : m.vertices) std::fprintf(f.f, "v %.17g %.17g %.17g\n", p[0], p[1], p[2]);
    for (const auto &t : m.triangles) std::fprintf(f.f, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
    return std::ferror(f.f) == 0;
}

bool write_ply_ascii(const Mesh &m, const std::string &path) {
    File f(path, "w");
    if (!f.f) return false;
    std::fprintf(f.f, "ply\nformat ascii 1.0\nelement vertex %zu\nproperty double x\nproperty double y\n"
                      "property double z\nelement face %zu\nproperty list uchar int vertex_indices\nend_header\n",
                 m.vertices.size(), m.triangles.size());
    for (const auto &p : m.vertices) std::fprintf(f.f, "%.17g %.17g %.17g\n", p[0], p[1], p[2]);
    for (const auto &t : m.triangles) std::fprintf(f.f, "3 %u %u %u\n", t[0], t[1], t[2]);
    return std::ferror(f.f) == 0;
}

bool write_off(const Mesh &m, const std::string &path) {
    File f(path, "w");
    if (!f.f) return false;
    std::fprintf(f.f, "OFF\n%zu %zu 0\n", m.vertices.size(), m.triangles.size());
    for (const auto &p : m.vertices) std::fprintf(f.f, "%.17g %.17g %.17g\n", p[0], p[1], p[2]);
    for (const auto &t : m.triangles) std::fprintf(f.f, "3 %u %u %u\n", t[0], t[1], t[2]);
    return std::ferror(f.f) == 0;
}

}  // namespace fcg::shapes
