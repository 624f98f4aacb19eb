#include "orientation/set_frame.h"

namespace fcg::orientation {

Eigen::Matrix3d set_frame(const Quad &d, int &from, const Quad *hints, const Quad *more_hints, double parallel) {
    Eigen::Matrix3d f;
    f.col(0) = d[0];
    Vec3 e2;
    from = -1;
    for (int i = 1; i < 4 && from < 0; ++i)
        if (tangent_towards(d[0], d[i], e2, parallel)) from = i;
    bool hinted = false;
    for (const Quad *h : {hints, more_hints})
        if (from < 0 && h)
            for (int i = 0; i < 4 && !hinted; ++i) hinted = tangent_towards(d[0], (*h)[i], e2, parallel);
    if (from < 0 && !hinted) e2 = any_orthogonal(d[0]);
    f.col(1) = e2;
    f.col(2) = d[0].cross(e2);
    return f;
}

}  // namespace fcg::orientation
