// A frame of a set's own, from its four directions: e1 = d_0, e2 towards the
// first of d_1..d_3 not parallel to d_0 (1e-6), e3 = e1 x e2. It turns with
// the set, so what is computed in it (the orientation stage) or bounded by it
// (the position stage's work box) does not depend on the pose.
#pragma once

#include <Eigen/Core>

#include "orientation/sphere.h"

namespace fcg::orientation {

// Columns e1, e2, e3 (a rotation). `from`: the index e2 came from, or -1
// when every direction is parallel to d_0. Then the directions say nothing
// about e2: it goes towards the first of `hints` (if given) with a part
// orthogonal to d_0 longer than 1e-6, failing that towards the first such
// of `more_hints`, and is otherwise any_orthogonal(d_0), which does not
// turn with the set.
// `parallel` replaces those 1e-6 (directions a float mesh rounds more).
Eigen::Matrix3d set_frame(const Quad &d, int &from, const Quad *hints = nullptr, const Quad *more_hints = nullptr,
                          double parallel = 1e-6);

}  // namespace fcg::orientation
