// canonical_order: the same geometric order of a set's four faces whatever
// order they come in and however the set is turned; ties between faces with
// equal normals' cosines go to their sizes, then to their offsets.
#include <gtest/gtest.h>

#include <algorithm>

#include <Eigen/Geometry>

#include "orientation/canonical_order.h"
#include "random_sets.h"

namespace fcg::orientation {
namespace {

Quad ordered(const Quad &n, const std::array<int, 4> &perm) {
    Quad out;
    for (int i = 0; i < 4; ++i) out[i] = n[perm[i]];
    return out;
}

TEST(CanonicalOrder, SameSequenceForEveryInputOrderAndPose) {
    testing::Rng rng(99);
    for (int s = 0; s < 500; ++s) {
        const Quad n{rng.direction(), rng.direction(), rng.direction(), rng.direction()};
        const std::array<double, 4> size{rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()};
        const std::array<double, 4> offset{rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()};
        const Quad base = ordered(n, canonical_order(n, size, offset));
        std::array<int, 4> p{0, 1, 2, 3};
        const Eigen::Matrix3d R = Eigen::AngleAxisd(rng.uniform(0, 6.3), rng.direction()).toRotationMatrix();
        do {
            Quad m;
            std::array<double, 4> sz, off;
            for (int i = 0; i < 4; ++i) m[i] = R * n[p[i]], sz[i] = size[p[i]], off[i] = offset[p[i]];
            const Quad got = ordered(m, canonical_order(m, sz, off));
            for (int i = 0; i < 4; ++i) ASSERT_LT((got[i] - R * base[i]).norm(), 1e-12) << "set " << s;
        } while (std::next_permutation(p.begin(), p.end()));
    }
}

TEST(CanonicalOrder, EqualCosinesGoBySizeThenOffset) {
    // A box's four side normals: every normal has cosines (-1, 0, 0) to the
    // others, so only the faces' sizes (then offsets) can order them.
    const Quad n{Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0)};
    const auto o = canonical_order(n, {2, 6, 2, 6}, {0, 0, 0, 0});
    EXPECT_TRUE(o[0] == 1 || o[0] == 3) << "the larger face first";
    EXPECT_EQ(o[1], o[0] == 1 ? 3 : 1) << "then the one opposite it (cosine -1)";
    const auto by_offset = canonical_order(n, {2, 2, 2, 2}, {0.5, 0.5, 0.2, 0.5});
    EXPECT_EQ(by_offset[0], 2) << "equal sizes: the nearer plane first";
    // Nothing tells them apart: the lower index.
    EXPECT_EQ(canonical_order(n)[0], 0);
    // Rounding-level differences do not count as differences.
    Quad m = n;
    m[3] = Vec3(1e-15, -1, 0).normalized();
    EXPECT_EQ(canonical_order(m)[0], 0);
}

}  // namespace
}  // namespace fcg::orientation
