// The geometry of fcg-tool's SVG pictures: orthographic views, the choice of
// a view for a grasp, the projection into a panel, flat shading and the
// drawing order of faces. No SVG text here (svg_writer does that).
//
// A view is three orthonormal vectors in the object's (the file's)
// coordinates: `right` and `up` span the picture plane and
// `toward = right x up` points from the object to the viewer. The views come
// from a fixed set of 12, with +z of the file as the up direction:
// azimuths 35 + 60k degrees (k = 0..5, about +z from +x) at elevations +30
// then -30 degrees; view 0 (azimuth 35, elevation +30) is the default. A
// projection puts a point p at
//     svg x = origin_x + scale * (p . right)
//     svg y = origin_y - scale * (p . up)
// (svg y grows downwards), and p . toward is its depth (larger: nearer).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "face_info.h"

namespace fcg::tool {

using Vec3 = std::array<double, 3>;

inline Vec3 vec3(const double v[3]) { return {v[0], v[1], v[2]}; }
inline double dot(const Vec3 &a, const Vec3 &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 along(const Vec3 &p, double t, const Vec3 &d) {  // p + t d
    return {p[0] + t * d[0], p[1] + t * d[1], p[2] + t * d[2]};
}

struct View {
    Vec3 right, up, toward;
    double azimuth_deg = 0, elevation_deg = 0;  // where toward points, for captions
};

constexpr size_t kViewCount = 12;
View candidate_view(size_t k);  // k < kViewCount; 0 is the default view

// The candidate view (first of the fixed order on ties) that shows the most
// contacts clearly (their face turned more than ~6 degrees towards the
// viewer: outward normal . toward > 0.1), then, among those, spreads the four
// projected contacts most (largest smallest distance between two of them;
// within 1% counts as a tie).
View choose_view(const double points[4][3], const double inward_normals[4][3]);

// A face is drawn when its outward normal points to the viewer (back faces
// are culled): -inward . toward > 1e-9.
bool faces_viewer(const View &v, const double inward_normal[3]);

// Lambert shading against a light fixed relative to the view (from the upper
// left, a little in front): a brightness from 0.5 (unlit) to 1.
double brightness(const View &v, const double inward_normal[3]);

struct Point2 {
    double x, y;
};

struct Projection {
    View view;
    double scale = 1, origin_x = 0, origin_y = 0;
    Point2 at(const Vec3 &p) const {
        return {origin_x + scale * dot(p, view.right), origin_y - scale * dot(p, view.up)};
    }
};

// The projection that fits every point into the box (x, y, width, height),
// centred, keeping the aspect ratio.
Projection fit_view(const View &v, const std::vector<Vec3> &points, double x, double y, double width, double height);

// The faces that face the viewer, farthest first (by the depth of the
// centroid of their outer loop; ties by id). Back-face culling alone makes
// this exact for a convex object, whose front faces never overlap in the
// picture; for a non-convex one the painter's order by centroid depth is an
// approximation (a far face may cover a nearer one).
std::vector<size_t> drawing_order(const View &v, const std::vector<FaceInfo> &faces);

// The area and the area centroid of a planar polygon (3n doubles); a face's
// id is written at the centroid of its largest convex piece (always inside
// the face).
double polygon_area(const std::vector<double> &pts);
Vec3 polygon_centroid(const std::vector<double> &pts);

// How far the line p + t d (t >= 0, d pointing into the object) runs before
// it leaves the object: the nearest plane of a face that d points out of.
// Exact for a convex object; for a non-convex one it may stop short.
double exit_distance(const Vec3 &p, const Vec3 &d, const std::vector<FaceInfo> &faces);

}  // namespace fcg::tool
