#include "geometry/validate.h"

#include <cmath>

#include <Eigen/LU>

#include "common/error.h"
#include "common/text.h"

namespace fcg::geometry {

namespace {
std::string show(const Eigen::Vector3d &v) { return point_text(v, 17); }
}  // namespace

void requireFinite(const Eigen::Vector3d &v, const std::string &what) {
    if (!v.allFinite()) fail(FCG_E_NON_FINITE, "geometry: " + what + " is not finite: " + show(v));
}

Eigen::Vector3d unitDirection(const Eigen::Vector3d &d, const std::string &what) {
    requireFinite(d, what);
    const double n = d.norm();
    if (!(n >= 1e-12)) fail(FCG_E_INVALID_ARGUMENT, "geometry: " + what + " is a zero direction: " + show(d));
    return d / n;
}

void validateBox(const Box &box, const Tolerance &tol) {
    requireFinite(box.lo, "box.lo");
    requireFinite(box.hi, "box.hi");
    if (!box.axes.allFinite() || !(box.axes.transpose() * box.axes).isIdentity(1e-9) || !(box.axes.determinant() > 0))
        fail(FCG_E_INVALID_ARGUMENT, "geometry: box axes are not a rotation");
    for (int k = 0; k < 3; ++k) {
        if (!(box.hi[k] - box.lo[k] > tol.eps()))
            fail(FCG_E_INVALID_ARGUMENT, "geometry: box is empty or thinner than the tolerance along axis " +
                                             std::to_string(k) + ": lo = " + show(box.lo) + ", hi = " + show(box.hi));
    }
}

}  // namespace fcg::geometry
