#include "orientation/set_frame.h"

namespace fcg::orientation {

Eigen::Matrix3d set_frame(const Quad &d, int &from) {
    Eigen::Matrix3d f;
    f.col(0) = d[0];
    Vec3 e2 = Vec3::Zero();
    from = -1;
    for (int i = 1; i < 4 && e2.isZero(); ++i) {
        const Vec3 t = d[i] - d[i].dot(d[0]) * d[0];
        if (t.norm() > 1e-6) e2 = t.normalized(), from = i;
    }
    if (e2.isZero()) e2 = any_orthogonal(d[0]);
    f.col(1) = e2;
    f.col(2) = d[0].cross(e2);
    return f;
}

}  // namespace fcg::orientation
