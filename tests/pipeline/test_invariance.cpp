// The grasps of an object do not depend on how its mesh numbers the faces,
// nor (for exact coordinates) on its pose: each set goes through the
// pipeline in an order of its own geometry, the orientation stage works in
// a frame of the set's own, the work box turns with the set's force
// directions, and rounding never breaks a tie. Checked on convex solids
// whose face sets are the hard case, the symmetric ones with many equal LP
// optima (cube, box, hexagonal prism, octahedron, flat box), the regular
// tetrahedron, and on a generic hull.
//
// Also on an L prism, whose two parallel sides give sets with two equal
// normals (only a non-convex solid has such faces): their equal LP tips
// used to leave a facet plane of rounding noise, and the orientation moves
// ended elsewhere in some poses (Q moved by up to 7%; tetra.cpp kNoPlane).
//
// A T prism renumbered: faces of one normal in a set (the undersides of its
// bar and of its stem, its two walls facing -x) take any of their slots'
// force directions, and which face took which went by the set's order, for
// the bar's two undersides (equal in size) by face number: Q moved by 0.03,
// through the largest V_c. Now every placement is tried.
//
// A U prism, rotated: its four walls facing +-x (normals on one line, two
// pairs equal) are its best set, and normals on one line fit any rotation
// about it, so the orientation stage's frame followed an axis rule of the
// pose (Q moved by 0.016, the set was the best in one pose of four). The
// faces' positions now turn the frame (set_frame).
//
// Renumbered, faces that the normals, sizes and offsets do not tell apart
// (mirror images in a set: a hexagonal prism's top and bottom with two of
// its sides) went through the set in face-id order, and mirror-image
// orders end a little apart (the LP's tie-breaking reward, fixed per
// position, is not mirror-symmetric): Q moved by up to 1e-3. The faces'
// positions now choose among such orders (canonical_order).
//
// A regular tetrahedron's one set has c_d at c_m up to rounding, and q1 =
// (d_max - d_c) / d_max was 0 or 1 by the pose; such distances are 0 now.
//
// The T prism in its axis-aligned pose also lost 0.5% of its largest V_c:
// a pair region projected along n_I exactly, its vertical edges' points
// within eps of each other in x, and the 2-D hull dropped a corner
// (polygon2.cpp, hullIndices).
//
// A 7-point star prism had sets of two caps and two sides whose canonical
// orders tied even on the positions' signed volume (swapping caps and sides
// in pairs keeps it) and went by index; the faces' normals' products with
// the positions now choose (canonical_order), and a cap's equal pieces are
// combined as a whole (planner.cpp piece_counts).
//
// A square frame rotated: four of its walls face +-y with their centroids
// on one line through c_m, so neither the normals nor the positions fix the
// frame about that line, and it followed an axis rule of the pose (Q by up
// to 0.013 of 0.20). The faces' major axes of area (face_axis) now
// turn it.
//
// Not checked, because it does not hold yet: a 5-point star prism
// renumbered (ear clipping starts its caps' split at a loop's first corner,
// and a set gains or loses a grasp type; turned, it now passes), the best
// epsilon of an icosahedron
// renumbered (0.4%: two kinds of face set, one of them four faces whose
// normals form a regular tetrahedron, tie in Q to 12 digits and differ in
// epsilon, concurrent 0.1335 against 0.1310; which kind is among the best
// six follows the search order, and so the face numbers).
#include <algorithm>
#include <random>

#include <Eigen/Geometry>

#include "helpers.h"
#include "pipeline/face_axis.h"
#include "pipeline/internal.h"

using namespace fcg;

namespace {

// Q of every grasp of the best `k` face sets, epsilon of the concurrent
// and flat-pencil ones, each sorted; the largest epsilon of all.
struct Answer {
    std::vector<double> q, eps;
    double best_eps = 0;
};

// check: re-check every grasp's geometry (test::expect_valid_grasp, to 1e-8
// of the size, which points 1e7 or more from the origin round by more).
Answer plan(const shapes::Mesh &m, unsigned k, bool check = true) {
    const auto obj = test::to_polyhedron(m);
    // The default edge margin too (2% of a pose-free size).
    const auto r = pipeline::plan_grasps(obj, test::opts(0.25, k));
    Answer a;
    for (const auto &g : r.grasps) {
        if (check) test::expect_valid_grasp(obj, g, r.stats.edge_margin);
        a.q.push_back(g.quality);
        if (g.type != pipeline::GraspType::kRegulus) a.eps.push_back(g.epsilon);
        a.best_eps = std::max(a.best_eps, g.epsilon);
    }
    std::sort(a.q.begin(), a.q.end());
    std::sort(a.eps.begin(), a.eps.end());
    return a;
}

// q_tol: absolute on Q.
void expect_same(const Answer &a, const Answer &b, const std::string &what, double q_tol = 1e-9) {
    ASSERT_EQ(a.q.size(), b.q.size()) << what;
    ASSERT_FALSE(a.q.empty()) << what;
    ASSERT_EQ(a.eps.size(), b.eps.size()) << what;
    double dq = 0, de = 0;
    for (size_t i = 0; i < a.q.size(); ++i) dq = std::max(dq, std::abs(a.q[i] - b.q[i]));
    for (size_t i = 0; i < a.eps.size(); ++i) de = std::max(de, std::abs(a.eps[i] - b.eps[i]) / a.eps[i]);
    EXPECT_LT(dq, q_tol) << what << ": Q differs by " << dq << " (best " << a.q.back() << ")";
    // The best epsilon too: the friction cones' polygons are turned towards
    // the centre of mass (verify::contact_tangent_basis), not by the axes.
    EXPECT_NEAR(a.best_eps, b.best_eps, q_tol) << what << ": best epsilon";
    // The others to 10%: a contact straight in front of c_m has no direction
    // towards it, and its cone falls back to the axes. (Regulus grasps are
    // left out: among symmetric copies of a set the offset that first passes
    // the check can differ, and epsilon with it.)
    EXPECT_LT(de, 0.1) << what << ": an epsilon differs by this fraction";
}

// The triangles in another order (and each triangle's vertices rotated):
// the same solid with its faces numbered differently.
shapes::Mesh shuffled(shapes::Mesh m, uint32_t seed) {
    std::mt19937 rng(seed);
    std::shuffle(m.triangles.begin(), m.triangles.end(), rng);
    for (auto &t : m.triangles) std::rotate(t.begin(), t.begin() + rng() % 3, t.end());
    return m;
}

// The turn rotated() applies for `seed` (from a random unit quaternion).
Eigen::Matrix3d pose_rotation(uint32_t seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> gauss;
    Eigen::Quaterniond q(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
    q.normalize();
    return q.toRotationMatrix();
}

shapes::Mesh rotated(shapes::Mesh m, uint32_t seed) {
    const Eigen::Matrix3d R = pose_rotation(seed);
    for (auto &v : m.vertices) {
        const Eigen::Vector3d x = R * Eigen::Vector3d(v[0], v[1], v[2]) + Eigen::Vector3d(0.3, -1.2, 2.5);
        v = {x.x(), x.y(), x.z()};
    }
    return m;
}

std::vector<std::pair<std::string, shapes::Mesh>> solids() {
    std::vector<std::array<double, 2>> hexagon;
    for (int i = 0; i < 6; ++i) hexagon.push_back({std::cos(i * M_PI / 3), std::sin(i * M_PI / 3)});
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<shapes::Point> pts;
    for (int i = 0; i < 12; ++i) pts.push_back({u(rng), 0.7 * u(rng), 1.3 * u(rng)});
    return {{"cube", shapes::cube(1)},
            {"box", shapes::box({1, 2, 3}, {0, 0, 0})},
            {"hexagonal prism", shapes::prism(hexagon, 0, 1.5)},
            {"random hull", shapes::convex_hull(pts)},
            {"L prism", shapes::prism(shapes::l_shape(), 0, 1)},
            {"U prism", shapes::prism(shapes::u_shape(), 0, 1)},
            {"T prism", shapes::prism(shapes::t_shape(), 0, 1)},
            {"7-point star prism", shapes::prism(shapes::star(7, 1.0, 0.45), 0, 0.5)},
            {"square frame", shapes::frame()},
            {"regular tetrahedron", shapes::tetrahedron(1)},
            {"octahedron", shapes::octahedron(1)},
            {"flat box", shapes::box({4, 4, 0.5}, {0, 0, 0})}};
}

}  // namespace

TEST(Invariance, FaceNumberingDoesNotChangeTheGrasps) {
    for (const auto &[name, m] : solids()) {
        const Answer base = plan(m, 6);
        for (uint32_t seed : {1u, 2u, 3u}) expect_same(base, plan(shuffled(m, seed), 6), name + " renumbered");
    }
}

// Rotated as well, the normals of parallel faces differ in their last bits,
// and each placement gets its own orientation result.
TEST(Invariance, FacesOfOneNormalTakeEitherSlot) {
    const shapes::Mesh m = shapes::prism(shapes::t_shape(), 0, 1);
    const Answer base = plan(m, 6);
    for (uint32_t seed : {1u, 2u, 3u}) {
        expect_same(base, plan(shuffled(m, seed), 6), "T prism renumbered", 1e-9);
        expect_same(base, plan(rotated(shuffled(m, seed), seed + 3), 6), "T prism renumbered and rotated", 1e-9);
    }
}

TEST(Invariance, PoseDoesNotChangeTheGrasps) {
    for (const auto &[name, m] : solids()) {
        const Answer base = plan(m, 6);
        for (uint32_t seed : {4u, 5u, 6u}) expect_same(base, plan(rotated(m, seed), 6), name + " rotated");
    }
}

namespace {

// Extrusions whose sets of side faces have normals in one plane or at right
// angles.
std::vector<std::pair<std::string, shapes::Mesh>> extrusions() {
    std::vector<std::array<double, 2>> hexagon;
    for (int i = 0; i < 6; ++i) hexagon.push_back({std::cos(i * M_PI / 3), std::sin(i * M_PI / 3)});
    // A Z whose slanted bar has two parallel sides.
    const std::vector<std::array<double, 2>> zigzag = {{0, 0}, {4, 0}, {4, 1}, {1.5, 1}, {3, 3}, {4, 3},
                                                       {4, 4}, {0, 4}, {0, 3}, {2.5, 3}, {1, 1}, {0, 1}};
    return {{"box", shapes::box({1, 2, 3}, {0, 0, 0})},
            {"flat box", shapes::box({2, 1, 0.3}, {0, 0, 0})},
            {"hexagonal prism", shapes::prism(hexagon, 0, 1.5)},
            {"L prism", shapes::prism(shapes::l_shape(), 0, 1)},
            {"cube", shapes::cube(1)},
            {"U prism", shapes::prism(shapes::u_shape(), 0, 1)},
            {"zigzag prism", shapes::prism(zigzag, 0, 1)}};
}

// Each mesh turned by the poses 10..15 and moved by `shift`, then rounded
// to floats: its best epsilon and best Q are its exact mesh's to `tol`.
void expect_float_poses_keep_the_grasp(const std::vector<std::pair<std::string, shapes::Mesh>> &cases,
                                       const Eigen::Vector3d &shift, double tol) {
    for (const auto &[name, mesh] : cases) {
        const Answer exact = plan(mesh, 1);
        ASSERT_FALSE(exact.q.empty()) << name;
        for (uint32_t seed = 10; seed < 16; ++seed) {
            const Eigen::Matrix3d R = pose_rotation(seed);
            shapes::Mesh m = mesh;
            for (auto &v : m.vertices) {
                const Eigen::Vector3d x = R * Eigen::Vector3d(v[0], v[1], v[2]) + shift;
                v = {shapes::round_to_float(x.x()), shapes::round_to_float(x.y()), shapes::round_to_float(x.z())};
            }
            const Answer a = plan(m, 1);
            const std::string what = name + " in floats, pose " + std::to_string(seed);
            ASSERT_FALSE(a.q.empty()) << what;
            EXPECT_NEAR(a.best_eps / exact.best_eps, 1.0, tol)
                << what << ": best epsilon " << a.best_eps << ", exact and unturned " << exact.best_eps;
            EXPECT_NEAR(a.q.back() / exact.q.back(), 1.0, tol)
                << what << ": best Q " << a.q.back() << ", exact and unturned " << exact.q.back();
        }
    }
}

}  // namespace

// A mesh stored in 32-bit floats (STL always is; assimp reads floats) is
// only a cube to ~1e-7, and those errors must not choose the grasp. Before
// the LP got its tie-breaking reward and degenerate sets their moves, the
// best Q of one cube over these poses spread from 0.11 to 0.33. Normals in
// one plane (four sides of an extrusion) or at right angles are so only to
// ~1e-7 too, and which way such a set's representative directions broke
// its symmetry went by those errors until the orientation stage made the
// near-zero coordinates of the set's normals in its own frame exact: the
// best epsilon of a turned float box spread 1.9x, of a flat one 3x, of a U
// prism 2x, of a zigzag prism 1.3x, and the best Q of a hexagonal prism
// 21%, of an L prism 5%.
TEST(Invariance, FloatRoundingDoesNotChooseTheGrasp) {
    expect_float_poses_keep_the_grasp(extrusions(), Eigen::Vector3d(0.3, -1.2, 2.5), 1e-3);
}

// A part far from its file's origin (assembly coordinates): a float's
// rounding goes with the coordinate, so at ~150 times the part's size its
// normals are off by ~1e-5 rad, beyond the fixed 1e-6 the orientation stage
// judged ties to; each set's tie window now follows its faces' rounding
// (planner.cpp set_rounding). Before, over these poses, an L prism's best Q
// moved by up to 5% and its best epsilon by 6%, a hexagonal prism's Q by 15%
// (and 64 times further out than the float test's poses, a box's best Q by
// 1.4x, a flat box's 17x).
TEST(Invariance, FloatRoundingFarFromTheOriginDoesNotChooseTheGrasp) {
    expect_float_poses_keep_the_grasp(extrusions(), Eigen::Vector3d(40, -90, 120), 5e-3);
}

// The direction in each face's plane that turns the orientation frame when
// normals and positions cannot (face_axis): a trapezoid's points to
// its wider side and turns with the face; a rectangle's lies along its long
// side (its sign is the eigen-solver's); a square has none.
TEST(Invariance, DoubleMeshesFarFromTheOriginKeepTheirGrasps) {
    // Given as doubles far from the origin (map coordinates): the search's
    // distances to eps = 1e-9 of the size rounded by more than eps (1e8
    // away every face of a unit box was excluded), and doubles that fit in
    // floats (integers and halves 1e6 away) got windows as wide as a
    // float's rounding there (a box's best Q 17% off). The planner now moves
    // the object near the origin, and such doubles keep a double's windows.
    // Beyond 1e6 the returned points' own rounding exceeds what the grasp
    // checks here allow, so only Q and epsilon are compared there.
    for (const auto &[name, m] : extrusions()) {
        const Answer base = plan(m, 3);
        for (double off : {1e6, 1e8, 1e10}) {
            const Answer far = plan(shapes::transformed(m, 1.0, {off, -0.7 * off, 0.3 * off}), 3, off <= 1e6);
            expect_same(base, far, name + " at " + std::to_string(off), 1e-5);
        }
    }
}

TEST(Invariance, FaceAxesTurnWithTheirFaces) {
    auto axes = [](const shapes::Mesh &m, std::vector<Eigen::Vector3d> &normals) {
        const auto obj = test::to_polyhedron(m);
        uint64_t excluded = 0;
        const auto shrunk = pipeline::detail::shrink_faces(obj, 0.01, geometry::Tolerance(obj.length_scale), excluded);
        std::vector<Eigen::Vector3d> a;
        normals.clear();
        for (size_t i = 0; i < shrunk.size(); ++i)
            a.push_back(pipeline::detail::face_axis(shrunk[i])), normals.push_back(obj.faces[shrunk.face(i)].normal);
        return a;
    };
    const shapes::Mesh trapezoid = shapes::prism({{-2, 0}, {2, 0}, {1, 1}, {-1, 1}}, 0, 0.8);
    std::vector<Eigen::Vector3d> n0, n1;
    const auto a0 = axes(trapezoid, n0);
    int caps = 0, rectangles = 0;
    for (size_t i = 0; i < a0.size(); ++i) {
        if (std::abs(n0[i].z()) > 0.99) {
            ++caps;
            EXPECT_LT((a0[i] - Eigen::Vector3d(0, -1, 0)).norm(), 1e-9) << "a cap's axis: towards its wider side";
        } else {
            ++rectangles;
            EXPECT_NEAR(a0[i].norm(), 1.0, 1e-12);
            EXPECT_LT(std::abs(a0[i].z()), 1e-9) << "a side's axis: along its long edge, not the height 0.8";
        }
    }
    EXPECT_EQ(caps, 2);
    EXPECT_EQ(rectangles, 4);
    for (uint32_t seed : {4u, 5u, 6u}) {
        const Eigen::Matrix3d R = pose_rotation(seed);
        const auto a1 = axes(rotated(trapezoid, seed), n1);
        ASSERT_EQ(a1.size(), a0.size());
        for (size_t i = 0; i < a0.size(); ++i) {
            // The same face: the one whose normal is the turned one.
            size_t j = 0;
            while (j < n1.size() && (n1[j] - R * n0[i]).norm() > 1e-9) ++j;
            ASSERT_LT(j, n1.size());
            if (std::abs(n0[i].z()) > 0.99)
                EXPECT_LT((a1[j] - R * a0[i]).norm(), 1e-9) << "seed " << seed << ": a cap's axis did not turn with it";
            else
                EXPECT_NEAR(std::abs(a1[j].dot(R * a0[i])), 1.0, 1e-9) << "seed " << seed;
        }
    }
    for (const auto &a : axes(shapes::cube(1), n0)) EXPECT_EQ(a.norm(), 0.0) << "a square has no axis";
}
