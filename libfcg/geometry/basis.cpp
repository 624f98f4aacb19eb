#include "geometry/basis.h"

#include <cmath>

#include "geometry/validate.h"

namespace fcg::geometry {

PlaneBasis basisNormalTo(const Eigen::Vector3d &dir) {
    PlaneBasis b;
    b.n = unitDirection(dir, "projection direction");
    // The least aligned axis keeps |n x e| >= sqrt(2/3): no cancellation.
    int k = 0;
    for (int i = 1; i < 3; ++i)
        if (std::abs(b.n[i]) < std::abs(b.n[k])) k = i;
    b.u = b.n.cross(Eigen::Vector3d::Unit(k)).normalized();
    b.v = b.n.cross(b.u);
    return b;
}

}  // namespace fcg::geometry
