// The exact spanning test (smallest enclosing cap) against brute force over
// a dense set of directions, and on sets whose answer is known by hand.
#include <gtest/gtest.h>

#include <vector>

#include "common/error.h"
#include "orientation/spanning.h"
#include "orientation/tetra.h"
#include "random_sets.h"

namespace fcg::orientation {
namespace {

using testing::Rng;

// Fibonacci-lattice directions: near-uniform, deterministic.
std::vector<Vec3> fibonacci_directions(int count) {
    std::vector<Vec3> d;
    d.reserve(count);
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (int k = 0; k < count; ++k) {
        const double z = 1.0 - (2.0 * k + 1.0) / count;
        const double s = std::sqrt(1.0 - z * z);
        d.emplace_back(s * std::cos(golden * k), s * std::sin(golden * k), z);
    }
    return d;
}

constexpr int kDirections = 400000;
// Covering radius of the 400,000-point lattice (measured below): every unit
// vector is within this angle of some lattice direction.
constexpr double kCover = 0.005;

TEST(Spanning, LatticeCoveringRadiusIsBelowBound) {
    const std::vector<Vec3> d = fibonacci_directions(kDirections);
    Rng rng(7);
    double worst = 0.0;
    for (int s = 0; s < 200; ++s) {
        const Vec3 p = rng.direction();
        double best = -1.0;
        for (const Vec3 &v : d) best = std::max(best, v.dot(p));
        worst = std::max(worst, std::acos(std::min(1.0, best)));
    }
    EXPECT_LT(worst, kCover);
}

// Brute force, two ways, on the same lattice:
//  * r_bf = min over directions c of max_i angle(c, n_i) >= r*, and
//    r_bf <= r* + kCover because the max-angle function is 1-Lipschitz;
//  * the cones span iff for every direction d some cone holds a vector with
//    positive dot with d, i.e. max_i d.n_i > cos(pi/2 + alpha) = -sin(alpha).
//    Compared with the exact answer only where |margin| > 2 kCover.
TEST(Spanning, ExactTestMatchesBruteForce) {
    const std::vector<Vec3> dirs = fibonacci_directions(kDirections);
    Rng rng(2024);
    int compared = 0, spanning = 0, total = 0;
    for (double mu : {0.0, 0.25, 1.0}) {
        const double alpha = std::atan(mu);
        for (int s = 0; s < 80; ++s) {
            const Quad n = s % 4 == 0 ? testing::uniform_set(rng) : testing::near_hemisphere_set(rng, alpha);
            const SpanningTest t = exact_spanning_test(n, mu);
            double best_min_dot = -2.0;   // max over c of min_i c.n_i
            bool bf_spans = true;
            for (const Vec3 &d : dirs) {
                double lo = 2.0, hi = -2.0;
                for (const Vec3 &v : n) {
                    const double x = d.dot(v);
                    lo = std::min(lo, x);
                    hi = std::max(hi, x);
                }
                best_min_dot = std::max(best_min_dot, lo);
                if (hi <= -std::sin(alpha)) bf_spans = false;
            }
            const double r_bf = std::acos(std::clamp(best_min_dot, -1.0, 1.0));
            EXPECT_GE(r_bf, t.r_star - 1e-9) << "set " << s << " mu " << mu;
            EXPECT_LE(r_bf, t.r_star + kCover) << "set " << s << " mu " << mu;
            // r* > pi/2 exactly when 0 is strictly inside conv(n).
            if (std::abs(t.r_star - M_PI / 2) > 1e-9) {
                EXPECT_EQ(t.r_star > M_PI / 2, origin_inradius(n) > 0.0);
            }
            ++total;
            if (std::abs(t.margin) > 2 * kCover) {
                ++compared;
                spanning += t.spans;
                EXPECT_EQ(t.spans, bf_spans) << "set " << s << " mu " << mu << " margin " << t.margin;
            }
        }
    }
    EXPECT_GT(compared, total / 2);
    EXPECT_GT(spanning, compared / 5);            // both answers well represented
    EXPECT_LT(spanning, compared - compared / 5);
    std::printf("brute force: %d sets, %d compared (%d spanning)\n", total, compared, spanning);
}

TEST(Spanning, CubeSideFacesSpanOnlyWithFriction) {
    const Quad n{Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0)};
    const SpanningTest with = exact_spanning_test(n, 0.25);
    EXPECT_NEAR(with.r_star, M_PI / 2, 1e-12);  // a closed, not an open, hemisphere
    EXPECT_NEAR(with.margin, std::atan(0.25), 1e-12);
    EXPECT_TRUE(with.spans);
    const SpanningTest without = exact_spanning_test(n, 0.0);
    EXPECT_NEAR(without.margin, 0.0, 1e-12);
    EXPECT_FALSE(without.spans);  // tangent half-space: strict inequality fails
}

TEST(Spanning, RegularTetrahedronNeedsNoFriction) {
    const Quad n{Vec3(1, 1, 1).normalized(), Vec3(1, -1, -1).normalized(), Vec3(-1, 1, -1).normalized(),
                 Vec3(-1, -1, 1).normalized()};
    const SpanningTest t = exact_spanning_test(n, 0.0);
    EXPECT_NEAR(t.r_star, M_PI - std::acos(1.0 / 3.0), 1e-12);
    EXPECT_TRUE(t.spans);
}

TEST(Spanning, NormalsInASmallCapDoNotSpan) {
    // All within 25 degrees of z; pi/2 - atan(0.5) = 63.4 degrees.
    const Vec3 z = Vec3::UnitZ();
    const double r = 25 * M_PI / 180;
    const Quad n{Rng::at(z, r, 0.0), Rng::at(z, r, 2.0), Rng::at(z, r, 4.0), Rng::at(z, 0.1, 1.0)};
    const SpanningTest t = exact_spanning_test(n, 0.5);
    EXPECT_NEAR(t.r_star, r, 1e-12);  // the three rim normals fix the cap
    EXPECT_NEAR(t.cap.centre.dot(z), 1.0, 1e-12);
    EXPECT_FALSE(t.spans);
    EXPECT_LT(t.margin, 0.0);
}

TEST(Spanning, DegenerateInputsAreHandled) {
    const Vec3 x = Vec3::UnitX(), y = Vec3::UnitY();
    // All equal: r* = 0.
    EXPECT_NEAR(exact_spanning_test({x, x, x, x}, 0.3).r_star, 0.0, 1e-15);
    // Two antipodal pairs on one great circle: a closed hemisphere.
    EXPECT_NEAR(exact_spanning_test({x, -x, x, -x}, 0.3).r_star, M_PI / 2, 1e-12);
    // Pair midpoint case: two normals 100 degrees apart, two in between.
    const double a = 50 * M_PI / 180;
    const Quad n{std::cos(a) * y + std::sin(a) * x, std::cos(a) * y - std::sin(a) * x, y,
                 Rng::at(y, 0.2, 1.0)};
    EXPECT_NEAR(exact_spanning_test(n, 0.0).r_star, a, 1e-12);
}

TEST(Spanning, BadInputThrows) {
    const Quad good{Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY()};
    Quad nan = good;
    nan[2].y() = NAN;
    Quad longer = good;
    longer[1] *= 1.01;
    EXPECT_THROW(exact_spanning_test(nan, 0.2), Error);
    EXPECT_THROW(exact_spanning_test(longer, 0.2), Error);
    EXPECT_THROW(exact_spanning_test(good, -0.1), Error);
    EXPECT_THROW(exact_spanning_test(good, NAN), Error);
}

}  // namespace
}  // namespace fcg::orientation
