#include "orientation/input.h"

#include <cmath>
#include <sstream>

#include "common/error.h"

namespace fcg::orientation {

Quad validated_normals(const Quad &normals) {
    Quad out;
    for (int i = 0; i < 4; ++i) {
        const Vec3 &n = normals[i];
        if (!n.allFinite()) {
            std::ostringstream msg;
            msg << "orientation: normal " << i + 1 << " has a NaN or infinite coordinate ("
                << n.x() << ", " << n.y() << ", " << n.z() << ")";
            fail(FCG_E_NON_FINITE, msg.str());
        }
        const double len = n.norm();
        if (!(std::abs(len - 1.0) <= kUnitTolerance)) {
            std::ostringstream msg;
            msg.precision(17);
            msg << "orientation: normal " << i + 1 << " is not a unit vector (length " << len
                << ", allowed deviation " << kUnitTolerance << ")";
            fail(FCG_E_INVALID_ARGUMENT, msg.str());
        }
        out[i] = n / len;
    }
    return out;
}

double friction_half_angle(double mu) {
    if (!std::isfinite(mu)) {
        std::ostringstream msg;
        msg << "orientation: friction coefficient mu must be finite (got " << mu << ")";
        fail(FCG_E_NON_FINITE, msg.str());
    }
    if (mu < 0.0) {
        std::ostringstream msg;
        msg << "orientation: friction coefficient mu must be >= 0 (got " << mu << ")";
        fail(FCG_E_INVALID_ARGUMENT, msg.str());
    }
    return std::atan(mu);
}

}  // namespace fcg::orientation
