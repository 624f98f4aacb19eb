// The search over one face set per orbit of the object's rotations
// (symmetry.cpp): the rotations found are those of the solid, checked on its
// vertices; the set ranks are the enumeration's; and the reduced search
// gives what the search over every set gives: the same counts, the same Q
// and factors, the same epsilon, on faces that are an image of the full
// search's faces.
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <set>

#include "helpers.h"
#include "pipeline/internal.h"

using namespace fcg;

namespace {

struct Solid {
    std::string name;
    shapes::Mesh mesh;
    size_t rotations;  // of the solid's proper symmetry group
};

std::vector<Solid> solids() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<shapes::Point> pts;
    for (int i = 0; i < 14; ++i) pts.push_back({u(rng), u(rng), u(rng)});
    return {
        {"tetrahedron", shapes::tetrahedron(1), 12},
        {"cube", shapes::cube(1), 24},
        {"octahedron", shapes::octahedron(1), 24},
        {"dodecahedron", shapes::dodecahedron(1), 60},
        {"icosahedron", shapes::icosahedron(1), 60},
        {"rhombicuboctahedron", shapes::rhombicuboctahedron(1), 24},
        {"box", shapes::box({1, 2, 3}, {0.5, -1, 2}), 4},
        {"prism-5", shapes::prism(shapes::regular_polygon(5), 0, 0.7), 10},
        {"prism-6", shapes::prism(shapes::regular_polygon(6), -1, 1), 12},
        {"L prism", shapes::prism(shapes::l_shape(), 0, 1), 2},
        {"T prism", shapes::prism(shapes::t_shape(), 0, 1), 2},
        {"U prism", shapes::prism(shapes::u_shape(), 0, 1), 2},
        {"random hull", shapes::convex_hull(pts), 1},
    };
}

// The object stays where it was built however Prepared moves: the shrunk
// faces refer to it.
struct Prepared {
    std::shared_ptr<const polyhedron::Polyhedron> held;
    const polyhedron::Polyhedron &object;
    pipeline::detail::Resolved opt;
    pipeline::detail::ShrunkFaces shrunk;
};

Prepared prepare(const shapes::Mesh &m) {
    auto held = std::make_shared<const polyhedron::Polyhedron>(test::to_polyhedron(m));
    const pipeline::detail::Resolved opt = pipeline::detail::resolve_options(*held, test::opts(0.25));
    uint64_t excluded = 0;
    pipeline::detail::ShrunkFaces shrunk =
        pipeline::detail::shrink_faces(*held, opt.margin, geometry::Tolerance(held->length_scale), excluded);
    const polyhedron::Polyhedron &object = *held;
    return Prepared{std::move(held), object, opt, std::move(shrunk)};
}

TEST(Symmetry, FindsTheRotationsOfTheSolidAndEachMapsItsVertices) {
    for (const Solid &solid : solids()) {
        SCOPED_TRACE(solid.name);
        const Prepared s = prepare(solid.mesh);
        const auto rot = pipeline::detail::rotation_symmetries(s.object, s.shrunk, s.opt.com, polyhedron::largest_coordinate(s.object));
        ASSERT_EQ(rot.size(), solid.rotations);
        EXPECT_TRUE(rot[0].R.isIdentity(0));
        std::set<std::vector<uint32_t>> maps;
        for (const auto &r : rot) {
            EXPECT_NEAR((r.R * r.R.transpose() - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
            EXPECT_NEAR(r.R.determinant(), 1, 1e-12);
            maps.insert(r.face);
            // Independently of how it was found: every vertex of every face
            // goes to a vertex of its image face, and normals to normals.
            for (size_t i = 0; i < s.shrunk.size(); ++i) {
                const auto &f = s.object.faces[s.shrunk.face(i)], &g = s.object.faces[s.shrunk.face(r.face[i])];
                EXPECT_NEAR((r.R * f.normal - g.normal).norm(), 0, 1e-9);
                for (const Eigen::Vector3d &v : f.loops.front()) {
                    const Eigen::Vector3d x = r.R * (v - s.opt.com) + s.opt.com;
                    double nearest = 1e300;
                    for (const Eigen::Vector3d &w : g.loops.front()) nearest = std::min(nearest, (w - x).norm());
                    EXPECT_LT(nearest, 1e-9);
                }
                // And each shrunk piece onto the piece the map names.
                const auto &from = s.shrunk[i].pieces, &to = s.shrunk[r.face[i]].pieces;
                ASSERT_EQ(r.piece[i].size(), from.size());
                for (size_t k = 0; k < from.size(); ++k) {
                    const auto &image = to.at(static_cast<size_t>(r.piece[i][k])).points;
                    ASSERT_EQ(image.size(), from[k].points.size());
                    for (const Eigen::Vector3d &v : from[k].points) {
                        const Eigen::Vector3d x = r.R * (v - s.opt.com) + s.opt.com;
                        double nearest = 1e300;
                        for (const Eigen::Vector3d &w : image) nearest = std::min(nearest, (w - x).norm());
                        EXPECT_LT(nearest, 1e-9);
                    }
                }
            }
        }
        EXPECT_EQ(maps.size(), rot.size());  // distinct
    }
}

shapes::Mesh float_rounded(shapes::Mesh m) {
    for (auto &v : m.vertices)
        for (double &x : v) x = shapes::round_to_float(x);
    return m;
}

// A cube with one corner cut off: of its 24 rotations the 3 about that
// corner's diagonal are left.
shapes::Mesh cube_with_a_cut_corner() {
    std::vector<shapes::Point> pts;
    for (int i = 0; i < 8; ++i)
        if (i != 7) pts.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
    pts.push_back({0.7, 1, 1});
    pts.push_back({1, 0.7, 1});
    pts.push_back({1, 1, 0.7});
    return shapes::convex_hull(pts);
}

TEST(Symmetry, RanksAreTheEnumerationsNumbersAndImagesCoverEverySetOnce) {
    const Prepared s = prepare(shapes::prism(shapes::regular_polygon(7), 0, 1));  // 9 faces, 14 rotations
    const auto rot = pipeline::detail::rotation_symmetries(s.object, s.shrunk, s.opt.com, polyhedron::largest_coordinate(s.object));
    ASSERT_EQ(rot.size(), 14u);
    std::vector<uint32_t> order(s.shrunk.size());
    for (uint32_t i = 0; i < order.size(); ++i) order[i] = (i * 4) % order.size();  // any permutation
    const pipeline::detail::SetOrbits orbits(rot, order);
    const uint32_t n = static_cast<uint32_t>(order.size());
    uint64_t r = 0, covered = 0, leaders = 0;
    std::vector<pipeline::detail::SetOrbits::Image> images;
    std::set<uint64_t> seen;
    // The search's enumeration: by the last position, then the one before, ...
    for (uint32_t d = 3; d < n; ++d)
        for (uint32_t c = 2; c < d; ++c)
            for (uint32_t b = 1; b < c; ++b)
                for (uint32_t a = 0; a < b; ++a, ++r) {
                    const std::array<uint32_t, 4> at{a, b, c, d};
                    ASSERT_EQ(pipeline::detail::SetOrbits::rank(at), r);
                    if (!orbits.leads(at, r)) continue;
                    ++leaders;
                    orbits.images(at, 1000, images);
                    EXPECT_EQ(images.front().rank, r);  // the leader is its orbit's first
                    for (const auto &im : images) EXPECT_TRUE(seen.insert(im.rank).second);
                    covered += images.size();
                    // Below a limit: the images of rank below it, in order.
                    std::vector<pipeline::detail::SetOrbits::Image> below;
                    orbits.images(at, 60, below);
                    std::vector<uint64_t> want, got;
                    for (const auto &im : images)
                        if (im.rank < 60) want.push_back(im.rank);
                    for (const auto &im : below) got.push_back(im.rank);
                    EXPECT_EQ(got, want);
                }
    EXPECT_EQ(covered, r);  // every set in exactly one orbit
    EXPECT_LT(leaders, r / 5);
}

// The face sets of a grasp, as a sorted tuple.
std::array<uint32_t, 4> sorted_faces(const pipeline::Grasp &g) {
    std::array<uint32_t, 4> f = g.faces;
    std::sort(f.begin(), f.end());
    return f;
}

// ties_across_orbits: the solid has face sets of different orbits whose Q
// ties to rounding (the icosahedron: ALGORITHM.md's Q does not tell them
// apart, their epsilons differ), so which of them comes first follows the
// rounding; there only the types and Q are compared.
// The search over every set and the reduced one, with their counts compared.
struct BothWays {
    pipeline::PlanResult full, sym;
};
BothWays both_ways(const polyhedron::Polyhedron &object, pipeline::PlanOptions o) {
    BothWays r;
    o.use_symmetry = false;
    r.full = pipeline::plan_grasps(object, o);
    o.use_symmetry = true;
    r.sym = pipeline::plan_grasps(object, o);
    const pipeline::PlanStats &f = r.full.stats, &s = r.sym.stats;
    EXPECT_EQ(f.symmetry_order, 1u);
    EXPECT_EQ(f.face_sets_evaluated, f.face_sets_examined);
    EXPECT_EQ(s.complete, f.complete);
    EXPECT_EQ(s.face_sets_examined, f.face_sets_examined);
    EXPECT_EQ(s.orientation_ok, f.orientation_ok);
    EXPECT_EQ(s.position_ok, f.position_ok);
    EXPECT_EQ(s.concurrent_ok, f.concurrent_ok);
    EXPECT_EQ(s.verification_rejected, f.verification_rejected);
    return r;
}

void expect_same_search(const Prepared &s, pipeline::PlanOptions o, const std::string &what,
                        bool ties_across_orbits = false) {
    SCOPED_TRACE(what);
    const polyhedron::Polyhedron &object = s.object;
    const BothWays both = both_ways(object, o);
    const pipeline::PlanResult &full = both.full, &sym = both.sym;
    if (sym.stats.symmetry_order > 1 && full.stats.face_sets_examined >= sym.stats.symmetry_order) {
        EXPECT_LT(sym.stats.face_sets_evaluated, full.stats.face_sets_evaluated);
    }
    ASSERT_EQ(sym.grasps.size(), full.grasps.size());
    // The face sets are images of each other under the solid's rotations.
    const auto rot = pipeline::detail::rotation_symmetries(object, s.shrunk, s.opt.com, polyhedron::largest_coordinate(object));
    std::map<uint32_t, uint32_t> shrunk_of;
    for (uint32_t i = 0; i < s.shrunk.size(); ++i) shrunk_of[s.shrunk.face(i)] = i;
    auto image = [&](const pipeline::detail::Rotation &r, std::array<uint32_t, 4> f) {
        for (uint32_t &x : f) x = s.shrunk[r.face[shrunk_of.at(x)]].face;
        std::sort(f.begin(), f.end());
        return f;
    };
    // Symmetric copies tie in Q exactly here and to rounding there, so the
    // grasps of tied sets may come in another order: match each grasp of the
    // full search to one of the reduced search's.
    std::vector<char> used(sym.grasps.size(), 0);
    for (const pipeline::Grasp &a : full.grasps) {
        bool found = false;
        for (size_t j = 0; j < sym.grasps.size() && !found; ++j) {
            const pipeline::Grasp &b = sym.grasps[j];
            if (used[j] || a.type != b.type || std::abs(a.quality - b.quality) > 1e-9 ||
                std::abs(a.q1 - b.q1) > 1e-9 || std::abs(a.q2 - b.q2) > 1e-9 || std::abs(a.q3 - b.q3) > 1e-9 ||
                !b.force_closure)
                continue;
            if (!ties_across_orbits && std::abs(a.epsilon - b.epsilon) > 1e-9) continue;
            if (!ties_across_orbits && std::none_of(rot.begin(), rot.end(),
                             [&](const auto &r) { return image(r, sorted_faces(a)) == sorted_faces(b); }))
                continue;
            used[j] = 1;
            found = true;
        }
        EXPECT_TRUE(found) << "no match for a grasp of type " << unsigned(a.type) << ", Q " << a.quality
                           << ", epsilon " << a.epsilon;
    }
}

TEST(Symmetry, TheReducedSearchGivesTheFullSearchsGrasps) {
    for (const Solid &solid : solids()) {
        expect_same_search(prepare(solid.mesh), test::opts(0.25, 3), solid.name, solid.name == "icosahedron");
    }
}

TEST(Symmetry, CappedSearchesAndThreadCountsToo) {
    const Prepared object = prepare(shapes::dodecahedron(1));  // 495 sets
    for (uint64_t cap : {1, 7, 50, 200, 400}) {
        pipeline::PlanOptions o = test::opts(0.25, 2);
        o.max_face_sets = cap;
        expect_same_search(object, o, "cap " + std::to_string(cap));
    }
    pipeline::PlanOptions o = test::opts(0.25, 2);
    for (unsigned t : {1u, 3u}) {
        o.threads = t;
        expect_same_search(object, o, "threads " + std::to_string(t));
        o.max_face_sets = 200;
        expect_same_search(object, o, "threads " + std::to_string(t) + ", cap 200");
        o.max_face_sets = 0;
    }
}

// The hull of 17 random points on a sphere and their images under a half
// turn about z: 2 rotations, 64 triangles, some 318,000 orbits of face sets
// (a minute or so).
shapes::Mesh half_turn_hull() {
    std::mt19937 rng(5);
    std::normal_distribution<double> u(0, 1);
    std::vector<shapes::Point> pts;
    for (int i = 0; i < 17; ++i) {
        const Eigen::Vector3d p = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
        pts.push_back({p.x(), p.y(), p.z()});
        pts.push_back({-p.x(), -p.y(), p.z()});
    }
    return shapes::convex_hull(pts);
}

TEST(Symmetry, ATimeBudgetStopsTheReducedSearch) {
    // A 0.5 s budget stops the reduced search, whatever the machine (a
    // sanitizer build included), with what it has seen, verified.
    const polyhedron::Polyhedron object = test::to_polyhedron(half_turn_hull());
    ASSERT_LE(object.faces.size(), 64u);  // rotations are looked for whatever the budget
    pipeline::PlanOptions o = test::opts(0.25, 1);
    o.time_budget_s = 0.5;
    o.threads = 2;
    const pipeline::PlanResult s = pipeline::plan_grasps(object, o);
    EXPECT_EQ(s.stats.symmetry_order, 2u);
    EXPECT_FALSE(s.stats.complete);
    EXPECT_LT(s.stats.face_sets_examined, s.stats.face_sets_total);
    EXPECT_LT(s.stats.face_sets_evaluated, s.stats.face_sets_examined);
    ASSERT_FALSE(s.grasps.empty());
    for (const auto &g : s.grasps) EXPECT_TRUE(g.force_closure);
}

TEST(Symmetry, FloatMeshesKeepTheirRotationsAndABrokenSymmetryLosesThem) {
    // A mesh stored in floats (an STL) is symmetric to ~1e-7 of its size;
    // each rotation is fitted to all faces, not only the reference's.
    const std::vector<Solid> cases = {
        {"icosahedron in floats", float_rounded(shapes::transformed(shapes::icosahedron(1), 37, {3, -8, 100})), 60},
        {"rhombicuboctahedron in floats",
         float_rounded(shapes::transformed(shapes::rhombicuboctahedron(1), 0.013, {0.4, 0.1, -2})), 24},
        {"uv sphere in floats", float_rounded(shapes::uv_sphere(8, 16)), 32},
        {"cube with a cut corner", cube_with_a_cut_corner(), 3},
        // A box whose two sides differ by 1e-4 of its size: not a square prism.
        {"nearly square box", shapes::box({1, 1.0001, 1.3}, {0, 0, 0}), 4},
        // Far from its origin (a million sizes away) nothing is looked for.
        {"box far away", shapes::box({1, 2, 3}, {1e6, 0, 0}), 1},
    };
    for (const Solid &solid : cases) {
        SCOPED_TRACE(solid.name);
        const Prepared s = prepare(solid.mesh);
        EXPECT_EQ(pipeline::detail::rotation_symmetries(s.object, s.shrunk, s.opt.com, polyhedron::largest_coordinate(s.object))
                      .size(),
                  solid.rotations);
    }
    expect_same_search(prepare(cube_with_a_cut_corner()), test::opts(0.25, 2), "cube with a cut corner");
    // In floats the symmetric copies of a set are evaluated alike here (the
    // leader's result), while a search over every set sees their rounding.
    // One copy of the dodecahedron's got a V_c 3% larger than the others,
    // which lowered every q2, until the orientation stage made the zero
    // coordinates of normals in its own frame exact (orientation.cpp); now
    // the copies agree, and both searches' Q and epsilon to 1e-6.
    const polyhedron::Polyhedron f = test::to_polyhedron(
        float_rounded(shapes::transformed(shapes::dodecahedron(1), 7, {2, 3, -50})));
    const BothWays both = both_ways(f, test::opts(0.25, 1));
    const pipeline::PlanResult &full = both.full, &sym = both.sym;
    EXPECT_EQ(sym.stats.symmetry_order, 60u);
    ASSERT_EQ(sym.grasps.size(), full.grasps.size());
    for (size_t i = 0; i < sym.grasps.size(); ++i) {
        EXPECT_NEAR(sym.grasps[i].quality, full.grasps[i].quality, 1e-6 * full.grasps[i].quality);
        EXPECT_TRUE(sym.grasps[i].force_closure);
    }
    EXPECT_NEAR(sym.grasps[0].epsilon, full.grasps[0].epsilon, 1e-6 * full.grasps[0].epsilon);
}

}  // namespace
