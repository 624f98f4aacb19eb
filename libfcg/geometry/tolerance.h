// Tolerances of the geometry layer.
//
// Every yes/no decision in this layer (is a vertex on a plane, are two points
// the same, is a set flat) compares a length against ONE absolute tolerance
//     eps = rel * scale,
// where `scale` is a characteristic length the caller passes (the object's
// size, e.g. its bounding-box diagonal). Coordinates are expected to be of
// the order of `scale` (bounding boxes a few times the object), so rounding
// errors are ~1e-15 * scale, far below the default rel = 1e-9.
//
// Directions are scale-free. `angle` (radians) is the smallest angle between
// a prism direction and its polygon's plane that is accepted as "not
// parallel"; below it the prism's slab planes lose about -log10(angle) digits.
//
// `planar` (relative, like rel) is how far the points of an input polygon
// may lie off its plane before it is refused as non-planar:
// planarity() = planar * scale. Its default, 1e-6, is looser than eps on
// purpose: faces merged from near-coplanar triangles (the polyhedron layer's
// default coplanar_distance is 1e-6 of the object's diagonal) must pass. A
// prism depends only on the polygon's edges and d, so such small deviations
// cost nothing in exactness of the slab planes themselves.
#pragma once

namespace fcg::geometry {

class Tolerance {
public:
    static constexpr double kDefaultRel = 1e-9;
    static constexpr double kDefaultAngle = 1e-6;
    static constexpr double kDefaultPlanar = 1e-6;

    // Throws fcg::Error(FCG_E_INVALID_ARGUMENT) unless scale > 0,
    // 0 < rel < 1e-2, 0 < angle < 0.1 and rel <= planar < 1e-2, all finite.
    explicit Tolerance(double scale, double rel = kDefaultRel, double angle = kDefaultAngle,
                       double planar = kDefaultPlanar);

    double scale() const { return scale_; }
    double rel() const { return rel_; }
    double angle() const { return angle_; }
    // The absolute length tolerance.
    double eps() const { return rel_ * scale_; }
    double planar() const { return planar_; }
    // The absolute planarity tolerance for input polygons.
    double planarity() const { return planar_ * scale_; }

    // The looser of two tolerances (used when two polytopes are combined).
    static Tolerance looser(const Tolerance &a, const Tolerance &b);

private:
    double scale_;
    double rel_;
    double angle_;
    double planar_;
};

}  // namespace fcg::geometry
