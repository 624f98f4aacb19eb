#include "orientation/input.h"

#include <cmath>
#include <string>

#include "common/error.h"
#include "common/text.h"

namespace fcg::orientation {

Quad validated_normals(const Quad &normals) {
    Quad out;
    for (int i = 0; i < 4; ++i) {
        const Vec3 &n = normals[i];
        if (!n.allFinite())
            fail(FCG_E_NON_FINITE, "orientation: normal " + std::to_string(i + 1) +
                                       " has a NaN or infinite coordinate " + point_text(n));
        const double len = n.norm();
        if (!(std::abs(len - 1.0) <= kUnitTolerance))
            fail(FCG_E_INVALID_ARGUMENT, "orientation: normal " + std::to_string(i + 1) + " is not a unit vector (length " +
                                             number_text(len, 17) + ", allowed deviation " +
                                             number_text(kUnitTolerance, 17) + ")");
        out[i] = n / len;
    }
    return out;
}

double friction_half_angle(double mu) {
    if (!std::isfinite(mu))
        fail(FCG_E_NON_FINITE, "orientation: friction coefficient mu must be finite (got " + number_text(mu) + ")");
    if (mu < 0.0)
        fail(FCG_E_INVALID_ARGUMENT, "orientation: friction coefficient mu must be >= 0 (got " + number_text(mu) + ")");
    return std::atan(mu);
}

}  // namespace fcg::orientation
