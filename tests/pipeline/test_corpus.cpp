// Every convex solid of a small corpus has a grasp at mu = 0.25, and every
// returned grasp is force-closure with its contacts on their faces, inside
// the shrunk polygons; non-convex solids: every returned grasp verified.
#include <cstdio>
#include <random>

#include "helpers.h"

using namespace fcg;

namespace {

struct Named {
    std::string name;
    shapes::Mesh mesh;
};

std::vector<Named> convex_corpus() {
    std::vector<Named> c;
    c.push_back({"tetrahedron", shapes::tetrahedron(1.0)});
    c.push_back({"cube", shapes::cube(1.0)});
    c.push_back({"octahedron", shapes::octahedron(1.0)});
    c.push_back({"dodecahedron", shapes::dodecahedron(1.0)});
    c.push_back({"icosahedron", shapes::icosahedron(1.0)});
    c.push_back({"box_1_2_3", shapes::box({1, 2, 3}, {5, -1, 2})});
    c.push_back({"box_flat", shapes::box({4, 4, 0.5}, {0, 0, 0})});
    c.push_back({"box_long", shapes::box({0.3, 0.3, 5}, {0, 0, 0})});
    std::vector<std::array<double, 2>> hex;
    for (int i = 0; i < 6; ++i) hex.push_back({std::cos(i * M_PI / 3), std::sin(i * M_PI / 3)});
    c.push_back({"hexagonal_prism", shapes::prism(hex, 0, 1.5)});
    std::mt19937 rng(20050601);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int n : {8, 12, 20, 30, 40}) {
        std::vector<shapes::Point> pts;
        for (int i = 0; i < n; ++i) pts.push_back({u(rng), 0.6 * u(rng), 0.8 * u(rng)});
        c.push_back({"hull_" + std::to_string(n), shapes::convex_hull(pts)});
    }
    return c;
}

void run(const Named &s, bool must_find) {
    SCOPED_TRACE(s.name);
    const auto obj = test::to_polyhedron(s.mesh);
    const auto r = pipeline::plan_grasps(obj, test::opts(0.25));
    std::printf("[%s] faces %zu sets %llu orient_ok %llu pos_ok %llu conc %llu rejected %llu grasps %zu total %.3fs%s%s\n",
                s.name.c_str(), obj.faces.size(), (unsigned long long)r.stats.face_sets_total,
                (unsigned long long)r.stats.orientation_ok, (unsigned long long)r.stats.position_ok,
                (unsigned long long)r.stats.concurrent_ok, (unsigned long long)r.stats.verification_rejected,
                r.grasps.size(), r.stats.time_total_s, r.grasps.empty() ? " reason: " : "",
                r.stats.no_grasp_reason.c_str());
    if (must_find) {
        EXPECT_FALSE(r.grasps.empty()) << r.stats.no_grasp_reason;
    }
    for (const auto &g : r.grasps) test::expect_valid_grasp(obj, g, r.stats.edge_margin);
}

}  // namespace

TEST(Corpus, ConvexSolidsHaveVerifiedGrasps) {
    for (const auto &s : convex_corpus()) run(s, true);
}

TEST(Corpus, LPrismGraspsVerified) { run({"l_prism", shapes::prism(shapes::l_shape(), 0, 1)}, false); }

TEST(Corpus, FrameGraspsVerified) { run({"frame", shapes::frame()}, false); }

// T, U and star prisms: non-convex side walls and caps made of several
// convex pieces. Each of these has opposite parallel walls (or, for the
// star, five pairs of walls facing each other across the notches), so a
// grasp exists at mu = 0.25; every returned one is verified independently.
TEST(Corpus, TPrismGraspsVerified) { run({"t_prism", shapes::prism(shapes::t_shape(), 0, 1)}, true); }

TEST(Corpus, UPrismGraspsVerified) { run({"u_prism", shapes::prism(shapes::u_shape(), 0, 1)}, true); }

TEST(Corpus, StarPrismGraspsVerified) { run({"star_prism", shapes::prism(shapes::star(5, 2.0, 0.8), 0, 0.6)}, true); }
