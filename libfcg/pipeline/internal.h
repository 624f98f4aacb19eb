// Internal building blocks of the grasp pipeline (not part of the contract in
// planner.h). One job per source file:
//   options.cpp       validation and defaults of PlanOptions
//   shrunk_faces.cpp  convex pieces shrunk by the edge margin
//   face_axis.cpp     the in-plane axis of a shrunk face
//   lazy_per_face.h   per-face values the planner computes on first use
//   position.cpp      prisms D_i, pair intersections, pairings, D_T
//   quality.cpp       C_D per pairing, and q1 q2 q3 over all valid sets
//   contacts.cpp      contact points of concurrent / flat-pencil / regulus grasps
//   check.cpp         verification of a constructed grasp
//   verify_batch.cpp  one set's verifications side by side on threads; run_workers
//   planner.cpp       the search and the stats
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "geometry/polytope.h"
#include "geometry/prism.h"
#include "geometry/projection.h"
#include "geometry/tolerance.h"
#include "geometry/types.h"
#include "orientation/orientation.h"
#include "pipeline/planner.h"
#include "pipeline/search_order.h"
#include "pipeline/spread_order.h"
#include "polyhedron/polyhedron.h"

namespace fcg::pipeline::detail {

// ---- options.cpp
struct Resolved {
    double mu = 0;
    unsigned types = kAllGraspTypes;
    unsigned k = 1;
    int cone_edges = 8;
    double margin = 0;
    Eigen::Vector3d com{0, 0, 0};
    double torque_scale = 1;
    double time_budget_s = 0;
    uint64_t max_face_sets = 0;
};
// Throws fcg::Error(FCG_E_INVALID_ARGUMENT) naming the bad field.
Resolved resolve_options(const polyhedron::Polyhedron &object, const PlanOptions &options);

// ---- shrunk_faces.cpp
// A face that can hold a finger: its convex pieces shrunk by the margin
// (validated Polygon3, loop CCW about the OUTWARD normal), largest first.
struct ShrunkFace {
    uint32_t face = 0;
    std::vector<geometry::Polygon3> pieces;
    std::vector<double> areas;
    Eigen::Vector3d centroid{0, 0, 0};  // of the pieces together (area centroid)
    // (Its in-plane axis is face_axis.h's, computed when the search needs it.)
};
// The faces that can hold a finger, in face order. Each one's id, area and
// centroid are known from the start; its pieces are made the first time they
// are asked for: a capped search on a scan reads a few dozen faces of
// 100,000, and making every face's pieces (three allocations each) was half
// its time to the first grasp. Refers to the object, which must stay alive
// and in place (not moved) while it is used.
class ShrunkFaces {
public:
    ShrunkFaces() = default;
    size_t size() const { return face_.size(); }
    bool empty() const { return face_.empty(); }
    uint32_t face(size_t i) const { return face_[i]; }
    // The sum of (*this)[i].areas, in their order, from 0.
    double area(size_t i) const { return area_[i]; }
    const std::vector<double> &areas() const { return area_; }  // area(i) for every i
    const Eigen::Vector3d &centroid(size_t i) const { return centroid_[i]; }
    // Safe to call from several threads; the same face as one made up front.
    const ShrunkFace &operator[](size_t i) const;

private:
    friend ShrunkFaces shrink_faces(const polyhedron::Polyhedron &, double, const geometry::Tolerance &, uint64_t &,
                                    unsigned);
    const polyhedron::Polyhedron *object_ = nullptr;
    double margin_ = 0;
    geometry::Tolerance tol_{1.0};
    std::vector<uint32_t> face_;
    std::vector<double> area_;
    std::vector<Eigen::Vector3d> centroid_;
    std::unique_ptr<ShrunkFace[]> made_;
    std::unique_ptr<std::once_flag[]> once_;
};
// Pieces that vanish are dropped; faces left without a piece are not listed
// (excluded counts them).
// On up to `threads` threads; the same list for any count.
ShrunkFaces shrink_faces(const polyhedron::Polyhedron &object, double margin, const geometry::Tolerance &tol,
                         uint64_t &excluded, unsigned threads = 1);
ShrunkFaces shrink_faces(polyhedron::Polyhedron &&, double, const geometry::Tolerance &, uint64_t &,
                         unsigned = 1) = delete;  // it would refer to a temporary
// The largest edge margin (to 1e-5 relative, rounded down to 6 digits) at
// which four faces still keep room for a finger, checked at that value;
// nullopt when no margin is found to leave four: what the planner suggests
// when all but three faces are excluded.
std::optional<double> largest_margin_for_four_faces(const polyhedron::Polyhedron &object,
                                                    const geometry::Tolerance &tol);
// An edge margin at which at least nine tenths of the object's faces keep
// room for a finger, and how many do (`kept`), checked at the value a
// reason shows (6 significant digits): what the planner suggests when the
// margin excluded most faces (a scan's small triangles; with half of them
// kept, 8 of 60 scan-like meshes still gave no grasp within 2 s, with nine
// tenths 3). Not the largest such margin, but within a fifth of it;
// nullopt for fewer than 8 faces or when none is found.
std::optional<double> margin_keeping_most_faces(const polyhedron::Polyhedron &object, const geometry::Tolerance &tol,
                                                uint64_t &kept);
// A triangle's inward offset by `margin` (>= 0) in closed form: every edge
// moved in by the margin gives the copy of the triangle scaled about its
// incentre by (r - margin) / r (r: the inradius), nothing when margin >= r.
// Applies only when no corner comes within 4 eps of another (none would
// merge) and the triangle's plane is the one normal to `outward` (unit) to
// 1e-12 (1 - cos): shrink_polygon's clips have half-planes normal to
// `outward`, so a tilted piece of a merged face is offset by slightly more
// than the margin in its own plane, which the homothety would not
// reproduce. False when it does not apply (shrink_polygon then clips);
// otherwise `result` (nullopt when nothing of area, 1e6 eps^2, is left) and
// its `area` (loop_area of the points as rounded).
bool shrink_triangle(const std::vector<Eigen::Vector3d> &loop, const Eigen::Vector3d &outward, double margin,
                     double eps, std::optional<std::vector<Eigen::Vector3d>> &result, double &area);
// One convex polygon (CCW about outward) shrunk by `margin` in its plane;
// nullopt when nothing of area is left. Its points come merged within eps
// exactly as geometry::validatePolygon merges them (each more than eps from
// the last one kept, the last more than eps from the first), which
// shrink_faces relies on to validate them without merging again
// (geometry::validateMergedPolygon).
std::optional<std::vector<Eigen::Vector3d>> shrink_polygon(const std::vector<Eigen::Vector3d> &loop,
                                                           const Eigen::Vector3d &outward, double margin,
                                                           double eps);
// Whether p (in the plane) lies inside the convex loop (CCW about outward), within tol.
bool inside_polygon(const std::vector<Eigen::Vector3d> &loop, const Eigen::Vector3d &outward,
                    const Eigen::Vector3d &p, double tol);

// ---- position.cpp / quality.cpp
// The pairings {jk | rh} of the four fingers 0..3.
constexpr std::array<std::array<int, 4>, 3> kPairings{{{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}}};

struct Geometry {
    double box_half;  // half-width of every set's work box (set_box)
    geometry::Tolerance tol;
    Eigen::Vector3d com;
};
// The box that bounds a set's prisms D_i: a cube of half-width box_half
// around c_m with its edges along a frame of the set's own force directions
// (n_f0; n_f1 made orthogonal to it; their cross product). Where pair
// regions are unbounded (near-parallel n_f) the box shapes them, and so
// V_c, d_c and every Q through V_cmax and d_cmax: a box fixed to the
// coordinate axes made the grasps depend on the mesh's pose.
geometry::Box set_box(const orientation::Quad &n_f, const Geometry &g);

// Everything the position and quality stages build for one face set with a
// chosen piece per face. Polytopes are optional only because they have no
// default constructor.
struct SetGeometry {
    std::array<std::optional<geometry::ConvexPolytope>, 4> D;
    std::array<std::optional<geometry::ConvexPolytope>, 6> pair;  // index pair_index(a, b)
    std::optional<geometry::ConvexPolytope> DT;                  // when 3-D
    bool concurrent = false;
    int pairing = -1;            // best valid pairing (largest V_c, ties: lowest index), -1 none
    Eigen::Vector3d n_I{0, 0, 0};
    // Quality region of the chosen pairing (or D_T for a concurrent-only set).
    std::optional<geometry::ConvexPolytope> part_a, part_b, CD;
    double V_c = 0, d_c = 0;
};
int pair_index(int a, int b);

// Position stage: prisms, pair intersections, pairings (projection overlap),
// D_T. Returns false (set invalid) when no pairing and no D_T. With
// keep_regions false (the search) only pairing, concurrent, V_c and d_c are
// filled, not part_a, part_b and CD. The contacts stage asks for them, with
// the pairing the search chose (`only_pairing`, -1 for none), since its
// volumes may differ from the search's in the last bits and so break a tie
// between pairings the other way.
bool evaluate_position(const std::array<const geometry::Polygon3 *, 4> &pieces,
                       const orientation::Quad &n_f, const Geometry &g, SetGeometry &out,
                       double &time_quality_s, bool keep_regions,
                       std::optional<int> only_pairing = std::nullopt);

// C_D of one pairing: part_a = D'∩D''∩D_j∩D_k, part_b = D'∩D''∩D_r∩D_h,
// C_D = conv(part_a ∪ part_b), its volume and centroid. False when a part
// is empty. With keep_regions the three polytopes are returned too;
// without, C_D is only measured (geometry::hullMeasure, Qhull as fallback).
struct QualityRegion {
    std::optional<geometry::ConvexPolytope> part_a, part_b, cd;
    double volume = 0;
    Eigen::Vector3d centroid{0, 0, 0};
};
// proj_jk, proj_rh: the two pair regions projected along n_I (geometry::project).
bool quality_region(const geometry::ConvexPolytope &pjk, const geometry::ConvexPolytope &prh,
                    const geometry::Projection &proj_jk, const geometry::Projection &proj_rh, const Geometry &g,
                    bool keep_regions, QualityRegion &out);

// A valid set as the search keeps it (scalars only; the geometry is rebuilt
// for the sets that get contacts).
struct Candidate {
    std::array<uint32_t, 4> slots{};   // indices into the ShrunkFaces list
    std::array<int, 4> piece{};
    orientation::Quad n_f;
    std::array<double, 4> beta{};
    double q3 = 0;
    bool concurrent = false;
    int pairing = -1;
    double V_c = 0, d_c = 0;
    double q1 = 0, q2 = 0, Q = 0;
    uint64_t order = 0;  // rank of the set in the search order (tie-break)
};
// q1, q2, Q from d_max and V_max, the maxima of ranking_distance() and V_c
// over every valid set the search saw (also those no longer in
// `candidates`); sorts best first (Q, then order).
// eps: the length below which every d_c counts as 0 (q1 = 1): the planner
// passes the rounding of the mesh's coordinates, at least the geometry's eps.
void score_and_rank(std::vector<Candidate> &candidates, double eps, double d_max, double v_max);

// ---- search_order.cpp
// The search order of the faces (indices into `shrunk`): those whose
// polygon holds the foot of `com` on their plane (to within eps) first,
// then in tiers by how far the foot falls off them, each tier in
// farthest-point order of its normals from its largest shrunk face (area:
// each one's, as summed from its pieces), computed as far as it is read
// (search_order.h).
// The faces' tiers are found on up to `threads` threads; the same order
// for any count.
std::unique_ptr<SearchOrder> search_order(const polyhedron::Polyhedron &object, const ShrunkFaces &shrunk,
                                          const std::vector<double> &area, const Eigen::Vector3d &com, double eps,
                                          unsigned threads = 1);

// ---- spread_order.cpp
// The whole farthest-point order of unit vectors from `first` by 1 - cos,
// ties to the lower index.
std::vector<uint32_t> farthest_point_order(const std::vector<Eigen::Vector3d> &normals, size_t first);

// ---- candidate_bound.cpp
// The d_c that q1 uses: 0 within eps of c_m.
double ranking_distance(const Candidate &c, double eps);
// Whether the set allows a grasp of one of `types` (GraspType bits); the
// others are never returned.
bool admits_types(const Candidate &c, unsigned types);
// Drops the candidates that at least `levels` others beat by a margin for
// every d_max >= d0 (the largest ranking_distance so far) and every V_max:
// none of them can be among the best `levels` at the end, and those kept
// rank as in the full list. Returns how many were dropped.
size_t drop_beaten_candidates(std::vector<Candidate> &candidates, double eps, double d0, uint64_t levels);

// ---- symmetry.cpp
// A rotation about c_m that maps the faces that can hold a finger onto one
// another, shrunk pieces onto pieces: x -> R (x - c_m) + c_m. A face set and
// its image then get the same orientation, position and quality results,
// rotated (for exact coordinates to 1e-9, as the invariance tests show; a
// float mesh's rounding can move a copy's V_c by a few percent), so the
// search evaluates one set of each orbit and gives its images the rotated
// candidate. Mirror symmetries are not used: the orientation stage's
// tie-breaking is not mirror-symmetric, so a set and its mirror image may
// differ slightly. Faces whose convex split does not turn with the object
// (holes, concave outlines: polygon2d.cpp) usually lose the symmetry.
struct Rotation {
    Eigen::Matrix3d R;
    std::vector<uint32_t> face;               // shrunk index -> shrunk index of its image
    std::vector<std::vector<int>> piece;      // per face: piece -> piece of the image face
};
// The object's rotation symmetries, the identity first. A face outline's
// point matches its image within 1e-6 of the object's size or of `largest`,
// the largest |coordinate| of the mesh as built (a mesh stored in floats far
// from its origin is symmetric only to that; the planner may have moved it
// since), whichever is larger, a shrunk piece's within 100 times that. Just
// the identity when there are none, when the ones found do not form a
// group, beyond 1000 faces or 256 rotations, when `largest` is more than
// 100 sizes, or when the search has compared more than `max_work` points
// (the cost is bounded by the input, not the clock).
std::vector<Rotation> rotation_symmetries(const polyhedron::Polyhedron &object, const ShrunkFaces &shrunk,
                                          const Eigen::Vector3d &com, double largest, uint64_t max_work = 10000000);

// C(n, k), exactly (each partial product is a binomial coefficient).
inline uint64_t choose(uint64_t n, int k) {
    if (n < static_cast<uint64_t>(k)) return 0;
    uint64_t r = 1;
    for (int i = 0; i < k; ++i) r = r * (n - i) / (i + 1);
    return r;
}

// Face sets as sorted positions in the search order, and the group's action
// on them. A set's rank is its number in the search's enumeration: by its
// last position, then the one before, and so on (colexicographic, so the
// sets of the first k positions come before any set with a later one); the
// leader of an orbit is its set of lowest rank.
class SetOrbits {
public:
    SetOrbits(const std::vector<Rotation> &rotations, const std::vector<uint32_t> &search_order);
    size_t order() const { return maps_.size(); }  // of the group
    // C(p0, 1) + C(p1, 2) + C(p2, 3) + C(p3, 4): the combinatorial number system.
    static uint64_t rank(const std::array<uint32_t, 4> &sorted_positions);
    bool leads(const std::array<uint32_t, 4> &sorted_positions, uint64_t rank) const;
    struct Image {
        uint64_t rank;
        size_t rotation;  // the first one that gives it
    };
    // The distinct images of the set of rank below `limit`, by rank (the set itself among them).
    void images(const std::array<uint32_t, 4> &sorted_positions, uint64_t limit, std::vector<Image> &out) const;

private:
    std::array<uint32_t, 4> image(size_t g, const std::array<uint32_t, 4> &p) const;
    std::vector<std::vector<uint32_t>> maps_;  // per rotation: position -> position
};
// The candidate of the image of c's set under r, of rank `rank`.
Candidate rotated(const Candidate &c, const Rotation &r, uint64_t rank);

// ---- contacts.cpp
struct Built {
    Grasp grasp;
};
// Contact points on the face planes: the line x + t n_f meets n . x = offset.
Eigen::Vector3d line_plane(const Eigen::Vector3d &x, const Eigen::Vector3d &dir,
                           const polyhedron::Face &face);
std::optional<Grasp> concurrent_grasp(const SetGeometry &s, const Candidate &c,
                                      const std::array<const polyhedron::Face *, 4> &faces,
                                      const Geometry &g);
// Flat-pencil contacts, plus the two meeting points (for the regulus).
std::optional<Grasp> flat_pencil_grasp(const SetGeometry &s, const Candidate &c,
                                       const std::array<const polyhedron::Face *, 4> &faces,
                                       const Geometry &g, Eigen::Vector3d &p1, Eigen::Vector3d &p2);
// Where a regulus offsets its lines from: the flat-pencil points p1, p2
// (flat_pencil_grasp's), unless regulus_room leaves at most min_room there.
// P_I lies next to C_D's boundary when c_m is outside C_D, and where that
// boundary is a side of a pair region along its force plane's normal (thin
// regions of small faces), no offset fits; then the meeting points of the
// flat pencils through the points a quarter and half of the way from P_I
// to C_D's centroid, and through the centroid, are tried in turn, and the
// first with more room replaces p1, p2. Returns the room at the points left
// in p1, p2.
double regulus_base(const SetGeometry &s, const Candidate &c, const Geometry &g, double min_room,
                    Eigen::Vector3d &p1, Eigen::Vector3d &p2);
// Regulus with offset d (<= d_m).
Grasp regulus_grasp(const Candidate &c, const std::array<const polyhedron::Face *, 4> &faces,
                    const Eigen::Vector3d &p1, const Eigen::Vector3d &p2, double d);
// d_m: the room around p1 along n_fj x n_fk inside D_j ∩ D_k, and around p2
// along n_fr x n_fh inside D_r ∩ D_h.
double regulus_room(const SetGeometry &s, const Candidate &c, const Eigen::Vector3d &p1,
                    const Eigen::Vector3d &p2);

// ---- check.cpp
// The order of a grasp's contacts by ascending face id, the order it is
// returned in (the four are distinct in every grasp verified).
std::array<int, 4> ascending_face_order(const std::array<uint32_t, 4> &faces);
// Wrench-space test plus the geometric checks (on the plane, inside a shrunk
// piece, four different faces), the contacts scored in ascending_face_order.
// Fills epsilon and force_closure.
bool verify_grasp(Grasp &grasp, const polyhedron::Polyhedron &object,
                  const ShrunkFaces &shrunk, const std::array<uint32_t, 4> &slots,
                  const Resolved &opt, const geometry::Tolerance &tol);

// ---- verify_batch.cpp
// One grasp to verify. Tasks of one `chain` (>= 0) are the tries of a
// sequence of which only the first that passes is wanted (the regulus
// offsets d, d/2, ...); -1: verified on its own.
struct VerifyTask {
    Grasp grasp;
    int kind = 0;   // the caller's label (which grasp type)
    int chain = -1;
    bool ran = false, passed = false;
    double time_s = 0;
};
// verify(task.grasp) for every task, on up to `threads` threads (this one
// included). A chain's tries after its first passing one may be skipped;
// every try before it runs. So which tasks pass, and which try of a chain
// passes first, is what one thread going through the list in order would
// find; only how many later tries ran (and were wasted) depends on the
// thread count. An exception from verify is rethrown after all threads
// have stopped (the one a single thread would have met first).
void verify_batch(std::vector<VerifyTask> &tasks, unsigned threads, const std::function<bool(Grasp &)> &verify);

// work(w) once for every w in [0, workers): w = 0 on this thread, the others
// each on a thread of its own. Those whose thread cannot start (no threads
// or memory left: std::system_error, std::bad_alloc) run on this thread
// after w = 0, in order, and no thread is left unjoined. So work must give
// the same results whatever thread runs it and in whatever order. When
// workers throw, every worker still runs to its end (or stops early, below),
// and the exception of the lowest w among those that threw is rethrown here.
// `failed`, when given, is set as soon as a worker throws, so that the
// others can stop early (what they would still compute is thrown away with
// the rethrow); which exception comes out may then depend on the timing.
void run_workers(unsigned workers, const std::function<void(unsigned)> &work, std::atomic<bool> *failed = nullptr);
// Workers for a pass over n faces on up to `threads` threads: one per 2,048
// faces at most (below that, more threads do not pay), at least one.
unsigned face_workers(size_t n, unsigned threads);

}  // namespace fcg::pipeline::detail
