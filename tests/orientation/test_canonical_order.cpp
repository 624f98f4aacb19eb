// canonical_order: the same geometric order of a set's four faces whatever
// order they come in and however the set is turned; ties between faces with
// equal normals' cosines go to their sizes, then to their offsets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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

// Faces 0 and 1 tie (a half turn about z swaps them, and 2 with 3), but 2
// and 3 differ in size: taking 0 first brings one of them next, taking 1 the
// other. Which comes first must not follow the index: the order with the
// larger face second, whatever the input order.
TEST(CanonicalOrder, ATieDecidedLaterIsNotDecidedByIndex) {
    const Quad n{Vec3(1, 0.2, 0.3).normalized(), Vec3(-1, -0.2, 0.3).normalized(), Vec3(0.3, -1, -0.5).normalized(),
                 Vec3(-0.3, 1, -0.5).normalized()};
    const std::array<double, 4> size{1, 1, 2, 3}, offset{0, 0, 0, 0};
    std::vector<double> first_sizes;
    std::array<int, 4> p{0, 1, 2, 3};
    do {
        Quad m;
        std::array<double, 4> sz, off;
        for (int i = 0; i < 4; ++i) m[i] = n[p[i]], sz[i] = size[p[i]], off[i] = offset[p[i]];
        const std::array<int, 4> o = canonical_order(m, sz, off);
        std::vector<double> seq;
        for (int i = 0; i < 4; ++i) seq.push_back(sz[o[i]]);
        if (first_sizes.empty()) first_sizes = seq;
        EXPECT_EQ(seq, first_sizes) << "input order " << p[0] << p[1] << p[2] << p[3];
    } while (std::next_permutation(p.begin(), p.end()));
}

// A hexagonal prism's top and bottom with two sides 120 degrees apart: the
// normals, sizes and offsets cannot tell top from bottom nor one side from
// the other, and the orders they leave are mirror images of each other in
// pairs. The positions choose the same physical order (of the two orders
// that are turned copies of each other, either) for every input order and
// pose; by index alone, mirror images come out.
TEST(CanonicalOrder, PositionsChooseAmongMirrorImageOrders) {
    const double c = std::cos(2 * M_PI / 3), sn = std::sin(2 * M_PI / 3);
    const Quad n{Vec3(0, 0, 1), Vec3(0, 0, -1), Vec3(0, 1, 0), Vec3(c, sn, 0)};
    Quad pos;
    pos[0] = Vec3(0, 0, -0.5);
    pos[1] = Vec3(0, 0, 0.5);
    pos[2] = -0.87 * n[2] + Vec3(0, 0, 0.02);  // a little off the mid-plane: a generic place
    pos[3] = -0.87 * n[3] + Vec3(0, 0, 0.02);
    const std::array<double, 4> size{2.6, 2.6, 1.5, 1.5}, offset{0.75, 0.75, 0.87, 0.87};
    auto volume = [&pos](const std::array<int, 4> &o) {
        return (pos[o[1]] - pos[o[0]]).dot((pos[o[2]] - pos[o[0]]).cross(pos[o[3]] - pos[o[0]]));
    };
    testing::Rng rng(3);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(rng.uniform(0, 6.3), rng.direction()).toRotationMatrix();
    double chosen_volume = 0;
    bool index_gave_a_mirror_image = false;
    std::array<int, 4> p{0, 1, 2, 3};
    do {
        Quad m, mp;
        std::array<double, 4> sz, off;
        for (int i = 0; i < 4; ++i) m[i] = R * n[p[i]], mp[i] = R * pos[p[i]], sz[i] = size[p[i]], off[i] = offset[p[i]];
        std::array<int, 4> got = canonical_order(m, sz, off, 1.0, &mp), by_index = canonical_order(m, sz, off);
        for (int i = 0; i < 4; ++i) got[i] = p[got[i]], by_index[i] = p[by_index[i]];  // back to the faces
        const double v = volume(got);
        EXPECT_GT(v, 0.1);
        if (chosen_volume == 0) chosen_volume = v;
        EXPECT_NEAR(v, chosen_volume, 1e-12) << "the same order up to a turn";
        index_gave_a_mirror_image |= volume(by_index) < 0;
    } while (std::next_permutation(p.begin(), p.end()));
    EXPECT_TRUE(index_gave_a_mirror_image) << "the index alone should leave mirror images, or this shows nothing";
}

// A star prism's two caps and two sides that face the way round the star
// alike (each a left flank, so no half-turn swaps them): swapping the caps
// and the sides together is an even permutation, which keeps the positions'
// signed volume, so the volume left the two orders tied and the index chose.
// Their normals' products with the positions tell them apart.
TEST(CanonicalOrder, PositionsChooseAmongOrdersOfEqualVolume) {
    const double c = std::cos(2 * M_PI / 3), sn = std::sin(2 * M_PI / 3);
    const Quad n{Vec3(0, 0, -1), Vec3(0, 0, 1), Vec3(0, 1, 0), Vec3(c, sn, 0)};
    Quad pos;
    pos[0] = Vec3(0, 0, 0.5);
    pos[1] = Vec3(0, 0, -0.5);
    for (int i : {2, 3}) pos[i] = -0.87 * n[i] + 0.3 * Vec3(0, 0, 1).cross(n[i]);
    const std::array<double, 4> size{2.6, 2.6, 1.5, 1.5}, offset{0.5, 0.5, 0.87, 0.87};
    testing::Rng rng(4);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(rng.uniform(0, 6.3), rng.direction()).toRotationMatrix();
    std::array<int, 4> first{}, p{0, 1, 2, 3};
    bool any = false;
    do {
        Quad m, mp;
        std::array<double, 4> sz, off;
        for (int i = 0; i < 4; ++i) m[i] = R * n[p[i]], mp[i] = R * pos[p[i]], sz[i] = size[p[i]], off[i] = offset[p[i]];
        std::array<int, 4> got = canonical_order(m, sz, off, 1.0, &mp);
        for (int i = 0; i < 4; ++i) got[i] = p[got[i]];  // back to the faces
        if (!any) first = got, any = true;
        EXPECT_EQ(got, first) << "input order " << p[0] << p[1] << p[2] << p[3];
    } while (std::next_permutation(p.begin(), p.end()));
}

}  // namespace
}  // namespace fcg::orientation
