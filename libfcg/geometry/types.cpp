#include "geometry/types.h"

#include <cmath>

#include "common/error.h"
#include "geometry/validate.h"

namespace fcg::geometry {

Plane Plane::normalized() const {
    requireFinite(normal, "plane normal");
    if (!std::isfinite(offset)) fail(FCG_E_NON_FINITE, "geometry: plane offset is not finite");
    const double n = normal.norm();
    // Planes, unlike directions, may come with any scale (a . x <= b), so
    // only an exactly-zero normal (or one whose norm underflows) is refused.
    if (!(n > 0.0) || !std::isfinite(1.0 / n)) fail(FCG_E_INVALID_ARGUMENT, "geometry: plane normal is zero");
    return Plane{normal / n, offset / n};
}

Plane Plane::through(const Eigen::Vector3d &point, const Eigen::Vector3d &normal) {
    requireFinite(point, "plane point");
    const Eigen::Vector3d n = unitDirection(normal, "plane normal");
    return Plane{n, n.dot(point)};
}

Box Box::cube(const Eigen::Vector3d &centre, double half, const Eigen::Matrix3d &axes) {
    const Eigen::Vector3d h = Eigen::Vector3d::Constant(half);
    const Eigen::Vector3d c = axes.transpose() * centre;
    return Box{c - h, c + h, axes};
}

}  // namespace fcg::geometry
