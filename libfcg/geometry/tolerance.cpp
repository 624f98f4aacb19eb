#include "geometry/tolerance.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"
#include "common/text.h"

namespace fcg::geometry {

Tolerance::Tolerance(double scale, double rel, double angle, double planar)
    : scale_(scale), rel_(rel), angle_(angle), planar_(planar) {
    if (!std::isfinite(scale) || !std::isfinite(rel) || !std::isfinite(angle) || !std::isfinite(planar))
        fail(FCG_E_NON_FINITE, "geometry: tolerance parameters must be finite");
    if (!(scale > 0.0)) fail(FCG_E_INVALID_ARGUMENT, "geometry: tolerance scale must be > 0, got " + number_text(scale));
    if (!(rel > 0.0 && rel < 1e-2))
        fail(FCG_E_INVALID_ARGUMENT, "geometry: relative tolerance must be in (0, 1e-2), got " + number_text(rel));
    if (!(angle > 0.0 && angle < 0.1))
        fail(FCG_E_INVALID_ARGUMENT, "geometry: angle tolerance must be in (0, 0.1) rad, got " + number_text(angle));
    if (!(planar >= rel && planar < 1e-2))
        fail(FCG_E_INVALID_ARGUMENT,
             "geometry: planarity tolerance must be in [rel, 1e-2), got " + number_text(planar));
}

Tolerance Tolerance::looser(const Tolerance &a, const Tolerance &b) {
    const Tolerance &l = a.eps() >= b.eps() ? a : b;
    // The planarity tolerance is carried over in absolute terms.
    const double planar = std::max(a.planarity(), b.planarity()) / l.scale();
    return Tolerance(l.scale(), l.rel(), std::max(a.angle(), b.angle()), std::clamp(planar, l.rel(), 0.99e-2));
}

}  // namespace fcg::geometry
