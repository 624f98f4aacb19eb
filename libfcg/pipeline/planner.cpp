// The search: every 4-subset of the faces that can hold a finger, by its
// last face in the faces' search order (search_order.cpp), then the one
// before, and so on (colexicographic: the sets of the first k faces come
// before any set with a later face, so that a capped search has tried every
// set of the faces it reached), through orientation and position; the
// valid sets ranked by Q; contacts for the best K sets; verification; stats.
//
// Faces with several shrunk convex pieces: D_i is not convex, so instead of
// the union of prisms each combination of one piece per face is tried when
// there are at most kMaxPieceCombos combinations (the combination with a
// valid pairing, then concurrency, then the largest V_c wins); beyond that
// only the largest pieces of each face, as many as the cap allows
// (piece_counts). Both are conservative (they may miss sets the union would
// accept), never unsound: the contacts lie in the chosen pieces.
//
// Faces with one normal in a set (a non-convex solid's parallel sides) are
// placed in their slots every way (equal_normal_placements), since the
// orientation result cannot tell them apart; the better placement wins as
// a piece combination does. Convex solids never have such sets.
//
// Symmetry: on an object with rotation symmetries (symmetry.cpp) only the
// set of lowest number in each orbit is evaluated; the other sets of the
// orbit below the cap count as examined and get its candidate, rotated.
//
// Threads: the face sets are shared out by their number in that order and
// the candidates merged back in that order, so any thread count gives the
// same grasps (a time budget or a progress callback that stops it aside).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

#include "common/text.h"
#include "orientation/canonical_order.h"
#include "pipeline/face_axis.h"
#include "pipeline/internal.h"
#include "pipeline/lazy_per_face.h"
#include "pipeline/planner.h"

namespace fcg::pipeline {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

constexpr int kMaxPieceCombos = 16;
// Candidates a worker makes room for at the start (about 2 MB).
constexpr uint64_t kCandidateReserve = 8192;
constexpr int kRegulusHalvings = 12;
// Symmetries are looked for when the search may examine at least this many
// face sets per F^2 (F: faces that can hold a finger).
constexpr uint64_t kSymmetryMinSetsPerFace2 = 16;
constexpr uint32_t kSymmetrySmallFaces = 64;
constexpr double kSymmetryMinBudget_s = 1.0;
// Points the search for rotations may compare: kSymmetryWorkPerSet per face
// set the search may examine, within [kSymmetryMinWork, kSymmetryMaxWork]
// (a few nanoseconds each: up to ~0.1 s).
constexpr uint64_t kSymmetryWorkPerSet = 50, kSymmetryMinWork = 100000, kSymmetryMaxWork = 10000000;

// The end of the run of pieces from `k` on whose areas are equal within
// 1e-6 (pieces come largest first): a symmetric face's equal pieces (a star
// cap's tips) differ in area by rounding only, which must not choose among
// them.
int equal_area_run_end(const detail::ShrunkFace &f, int k) {
    const int n = static_cast<int>(f.areas.size());
    int end = k + 1;
    while (end < n && f.areas[end] >= f.areas[k] * (1 - 1e-6)) ++end;
    return end;
}

// How many pieces of each face (the largest first) to combine: all of them
// when there are at most kMaxPieceCombos combinations, otherwise from each
// face's largest pieces (its first run of equal ones when those fit, else
// its largest piece) one more run at a time, round robin over the faces,
// while the product stays within the cap.
std::array<int, 4> piece_counts(const detail::ShrunkFaces &shrunk, const std::array<uint32_t, 4> &slots) {
    std::array<int, 4> counts{1, 1, 1, 1};
    // Products saturate just above the cap: faces may have hundreds of pieces.
    auto times = [](int64_t a, int64_t b) { return std::min<int64_t>(a * b, kMaxPieceCombos + 1); };
    int64_t all = 1, first_runs = 1;
    for (int i = 0; i < 4; ++i) {
        all = times(all, static_cast<int64_t>(shrunk[slots[i]].pieces.size()));
        first_runs = times(first_runs, equal_area_run_end(shrunk[slots[i]], 0));
    }
    if (all <= kMaxPieceCombos) {
        for (int i = 0; i < 4; ++i) counts[i] = static_cast<int>(shrunk[slots[i]].pieces.size());
        return counts;
    }
    int product = 1;
    if (first_runs <= kMaxPieceCombos) {
        for (int i = 0; i < 4; ++i) counts[i] = equal_area_run_end(shrunk[slots[i]], 0);
        product = static_cast<int>(first_runs);
    }
    for (bool grew = true; grew;) {
        grew = false;
        for (int i = 0; i < 4; ++i) {
            const detail::ShrunkFace &f = shrunk[slots[i]];
            if (counts[i] >= static_cast<int>(f.pieces.size())) continue;
            const int next = equal_area_run_end(f, counts[i]);
            if (product / counts[i] * next <= kMaxPieceCombos) {
                product = product / counts[i] * next;
                counts[i] = next;
                grew = true;
            }
        }
    }
    return counts;
}

// PlanOptions::progress: whichever worker finds a report due makes it, one
// at a time (the others skip rather than wait), from counts every worker
// publishes as it goes; a callback asking to stop raises a flag that every
// worker checks before its next set.
class ProgressGate {
public:
    ProgressGate(const PlanOptions &o, Clock::time_point start, uint64_t total, unsigned workers)
        : fn_(o.progress), interval_(o.progress_interval_s), start_(start), total_(total), counts_(workers) {
        next_due_ns_.store(ticks(start) + nanos(interval_), std::memory_order_relaxed);
    }
    bool stop_requested() const { return stop_.load(std::memory_order_relaxed); }
    // Worker w has examined `examined` sets, `valid` of them valid.
    void poll(unsigned w, uint64_t examined, uint64_t valid) {
        if (!fn_ || stop_requested()) return;  // once told to stop, never called again
        counts_[w].examined.store(examined, std::memory_order_relaxed);
        counts_[w].valid.store(valid, std::memory_order_relaxed);
        const Clock::time_point now = Clock::now();
        if (ticks(now) < next_due_ns_.load(std::memory_order_relaxed)) return;
        std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
        if (!lock.owns_lock() || stop_requested() || ticks(now) < next_due_ns_.load(std::memory_order_relaxed))
            return;
        next_due_ns_.store(ticks(now) + nanos(interval_), std::memory_order_relaxed);
        SearchProgress p;
        p.total = total_;
        for (const Counts &c : counts_) {
            p.examined += c.examined.load(std::memory_order_relaxed);
            p.valid += c.valid.load(std::memory_order_relaxed);
        }
        p.elapsed_s = std::chrono::duration<double>(now - start_).count();
        if (fn_(p)) stop_.store(true, std::memory_order_relaxed);
    }

private:
    struct Counts {
        std::atomic<uint64_t> examined{0}, valid{0};
    };
    static int64_t ticks(Clock::time_point t) {
        return std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
    }
    static int64_t nanos(double s) { return static_cast<int64_t>(std::min(s, 1e9) * 1e9); }
    const std::function<bool(const SearchProgress &)> &fn_;
    const double interval_;
    const Clock::time_point start_;
    const uint64_t total_;
    std::vector<Counts> counts_;
    std::atomic<int64_t> next_due_ns_{0};
    std::atomic<bool> stop_{false};
    std::mutex mutex_;
};

// Better combination of pieces for one face set.
bool better(const detail::SetGeometry &a, const detail::SetGeometry &b) {
    if ((a.pairing >= 0) != (b.pairing >= 0)) return a.pairing >= 0;
    if (a.concurrent != b.concurrent) return a.concurrent;
    return a.V_c > b.V_c;
}

// One way to place a set's faces in the slots of an orientation result:
// the candidate it makes (all but its search order) and its geometry.
struct SetChoice {
    detail::Candidate cand;
    detail::SetGeometry geometry;
};

// The position stage over the piece combinations of the faces in `slots`
// (piece_counts), with the force directions of `o`: the best combination
// (better()), or nothing when none is valid.
std::optional<SetChoice> best_pieces(const detail::ShrunkFaces &shrunk, const std::array<uint32_t, 4> &slots,
                                     const orientation::OrientationResult &o, const detail::Geometry &g, double &tq) {
    const std::array<int, 4> counts = piece_counts(shrunk, slots);
    const int combos = counts[0] * counts[1] * counts[2] * counts[3];
    std::optional<SetChoice> best;
    for (int k = 0; k < combos; ++k) {
        std::array<int, 4> piece;
        int rest = k;
        for (int i = 3; i >= 0; --i) piece[i] = rest % counts[i], rest /= counts[i];
        std::array<const geometry::Polygon3 *, 4> polys;
        for (int i = 0; i < 4; ++i) polys[i] = &shrunk[slots[i]].pieces[piece[i]];
        detail::SetGeometry sg;
        if (!detail::evaluate_position(polys, o.n_f, g, sg, tq, false)) continue;
        if (best && !better(sg, best->geometry)) continue;
        best.emplace();
        detail::Candidate &c = best->cand;
        c.slots = slots;
        c.piece = piece;
        c.n_f = o.n_f;
        c.beta = o.beta;
        c.q3 = o.q3;
        c.concurrent = sg.concurrent;
        c.pairing = sg.pairing;
        c.V_c = sg.V_c;
        c.d_c = sg.d_c;
        best->geometry = std::move(sg);
    }
    return best;
}

// The rotations worth looking for before a search that may examine `limit`
// face sets (none: just the identity). Finding them costs O(F^2) and more:
// beyond kSymmetrySmallFaces faces they are not looked for in a search
// capped at few sets (the first grasp comes sooner without) or given less
// than kSymmetryMinBudget_s, and the points the search for them may compare
// grow with `limit`. All of it depends on the options only, never the clock.
std::vector<detail::Rotation> search_rotations(const polyhedron::Polyhedron &object,
                                               const detail::ShrunkFaces &shrunk,
                                               const detail::Resolved &opt, uint64_t limit,
                                               double largest_coordinate) {
    const uint64_t n = shrunk.size();
    const bool worth_it = n <= kSymmetrySmallFaces ||
                          (limit >= kSymmetryMinSetsPerFace2 * n * n &&
                           (opt.time_budget_s == 0 || opt.time_budget_s >= kSymmetryMinBudget_s));
    if (!worth_it) return {};
    const uint64_t sets = std::clamp<uint64_t>(limit, kSymmetryMinWork / kSymmetryWorkPerSet,
                                               kSymmetryMaxWork / kSymmetryWorkPerSet);
    return detail::rotation_symmetries(object, shrunk, opt.com, largest_coordinate, sets * kSymmetryWorkPerSet);
}

// How far a face's normal may be off by its mesh's rounding. Each
// coordinate is rounded by up to `rounding` of itself (half a unit in the last
// place), a vertex by up to sqrt(3) times that of the largest coordinate, and
// the normal of the outline (the sum of its triangles', a sum over all its
// loops) tilts by at most that times perimeter / area: 2 sqrt(3) = 3.5 in
// the units below, so 4 covers the worst case. `rounding` is the object's
// coordinate_rounding (2^-24 for floats, as every mesh file is; 2^-53 for
// doubles).
double normal_rounding(const polyhedron::Face &f, double rounding) {
    double largest = 0, perimeter = 0;
    for (const auto &loop : f.loops)
        for (size_t k = 0; k < loop.size(); ++k) {
            largest = std::max(largest, loop[k].cwiseAbs().maxCoeff());
            perimeter += (loop[(k + 1) % loop.size()] - loop[k]).norm();
        }
    return f.area > 0 ? 4.0 * rounding * largest * perimeter / (2.0 * f.area) : 0.0;
}

// A set's tie window for directions: twice its faces' largest normal
// rounding (its frame comes from two of them), from 1e-6 up to 1e-4 rad.
double set_rounding(const detail::LazyPerFace<double> &face_rounding, const std::array<uint32_t, 4> &slots) {
    double r = 0;
    for (uint32_t s : slots) r = std::max(r, face_rounding[s]);
    return std::clamp(2.0 * r, 1e-6, 1e-4);
}

// The placements of a set's faces to try: `slots` first, then those that
// permute faces of one normal among their slots (two or three faces of one
// normal, or two such pairs: at most 6 placements).
struct Placements {
    std::array<std::array<uint32_t, 4>, 6> slots;
    int count = 1;
};
Placements equal_normal_placements(const std::array<uint32_t, 4> &slots, const orientation::Quad &normals,
                                   double same_normal) {
    Placements p;
    p.slots[0] = slots;
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
            if (!((normals[i] - normals[j]).norm() < same_normal)) continue;
            const int have = p.count;  // swap i, j in every placement so far
            for (int k = 0; k < have && p.count < 6; ++k) {
                std::array<uint32_t, 4> a = p.slots[k];
                std::swap(a[i], a[j]);
                if (std::find(p.slots.begin(), p.slots.begin() + p.count, a) == p.slots.begin() + p.count)
                    p.slots[p.count++] = a;
            }
        }
    return p;
}

// Faces whose normals are closer than the set's rounding (set_rounding)
// count as having one normal: far below the 1e-3 within which the mesh
// reader merges coplanar triangles into one face, so a convex solid has no
// two such faces.
//
// Faces of one normal (parallel sides of a non-convex solid) take the
// force directions of their slots in whatever order they came; the normals
// cannot say which face should take which, so every placement is tried: the
// position stage for a set that passed orientation (`o`, on the faces in
// `slots`), the best placement (better()), or nothing when none is valid.
// Stage times are added to t_orient, t_pos, t_qual.
std::optional<SetChoice> best_placement(const polyhedron::Polyhedron &object,
                                        const detail::ShrunkFaces &shrunk,
                                        const std::array<uint32_t, 4> &slots, const orientation::Quad &normals,
                                        const orientation::Quad &positions, const orientation::Quad &axes,
                                        const orientation::OrientationResult &o,
                                        const orientation::RepresentativeOptions &ro, double mu,
                                        const detail::Geometry &g, double &t_orient, double &t_pos, double &t_qual) {
    std::optional<SetChoice> best;
    const Placements placements = equal_normal_placements(slots, normals, ro.rounding);
    for (int pi = 0; pi < placements.count; ++pi) {
        const std::array<uint32_t, 4> &alt = placements.slots[pi];
        std::optional<orientation::OrientationResult> o_alt;
        const orientation::OrientationResult *oa = &o;
        if (alt != slots) {
            // Bit-equal normals give the same orientation result. Otherwise
            // it is computed again, with the positions and axes in the first
            // placement's order: normals on one line then get its frame, as
            // bit-equal ones do.
            orientation::Quad na;
            for (int i = 0; i < 4; ++i) na[i] = object.faces[shrunk.face(alt[i])].normal;
            if (na != normals) {
                const auto t0 = Clock::now();
                o_alt = orientation::evaluate_orientation(na, mu, ro, &positions, &axes);
                t_orient += since(t0);
                if (!o_alt->accepted) continue;
                oa = &*o_alt;
            }
        }
        const auto t0 = Clock::now();
        double tq = 0;
        std::optional<SetChoice> c = best_pieces(shrunk, alt, *oa, g, tq);
        t_pos += since(t0) - tq;
        t_qual += tq;
        if (c && (!best || better(c->geometry, best->geometry))) best = std::move(c);
    }
    return best;
}

// plan_grasps on `object`, an exact translate of `original` (the mesh as
// built, whose coordinates carry the rounding the tie windows must cover).
// t_start: when plan_grasps began (the time budget counts from it, also
// for a second run).
PlanResult plan_moved(const polyhedron::Polyhedron &object, const polyhedron::Polyhedron &original,
                      const PlanOptions &options, Clock::time_point t_start) {
    const detail::Resolved opt = detail::resolve_options(object, options);
    PlanResult result;
    PlanStats &st = result.stats;
    st.edge_margin = opt.margin;
    st.torque_scale = opt.torque_scale;
    st.center_of_mass = opt.com;

    const geometry::Tolerance tol(object.length_scale);
    // Every set's box: around c_m, 3 times the largest distance from c_m to a
    // vertex (the object's circumradius about it, which does not turn with the pose).
    const detail::Geometry g{3.0 * opt.torque_scale, tol, opt.com};

    const unsigned threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
    const detail::ShrunkFaces shrunk = detail::shrink_faces(object, opt.margin, tol, st.faces_excluded, threads);
    const uint32_t n = static_cast<uint32_t>(shrunk.size());
    // Per face, its shrunk area: it picks the search order's first faces and
    // orders each set's faces.
    const std::vector<double> &face_area = shrunk.areas();
    // Computed as far as the search reads it (a capped search reads a few
    // faces): the faces facing c_m first (search_order.cpp).
    const std::unique_ptr<detail::SearchOrder> order_of =
        detail::search_order(object, shrunk, face_area, opt.com, tol.eps(), threads);
    const detail::SearchOrder &face_order = *order_of;
    // Also computed as the search reads them: the faces' axes and how far
    // their normals may be off by the mesh's rounding.
    const detail::LazyPerFace<Eigen::Vector3d> face_axes(n, [&](size_t i) { return detail::face_axis(shrunk[i]); });
    const detail::LazyPerFace<double> face_rounding(n, [&](size_t i) {
        return normal_rounding(original.faces[shrunk.face(i)], original.coordinate_rounding);
    });
    // Per face, for the order of each set's faces beside the area: plane
    // offset from c_m, and where the face lies (its centroid from c_m, over
    // the object's size), which also turns the frame of a set whose normals
    // lie on one line.
    std::vector<double> face_offset(n);
    std::vector<Eigen::Vector3d> face_position(n);
    for (uint32_t i = 0; i < n; ++i) {
        const polyhedron::Face &f = object.faces[shrunk.face(i)];
        face_offset[i] = f.offset - f.normal.dot(opt.com);
        face_position[i] = (shrunk.centroid(i) - opt.com) / opt.torque_scale;
    }
    st.face_sets_total = detail::choose(n, 4);
    // c_d within the rounding of the mesh's coordinates of c_m is at c_m
    // (score_and_rank): in floats, a regular tetrahedron's one set had
    // d_c ~1e-7, not 0, and Q = 0 for q1 = (d_max - d_c) / d_max.
    const double d_eps =
        std::max(tol.eps(), 16.0 * original.coordinate_rounding * polyhedron::largest_coordinate(original));
    const size_t drop_at = options.candidate_drop_at;

    // ---- search, on `threads` workers: worker w takes the face sets whose
    // number (SetOrbits::rank) is w modulo the worker count; candidates are
    // merged back in that order, so the result does not depend on the count
    // (only a time budget, by its nature, can make it differ).
    const uint64_t limit = opt.max_face_sets ? std::min(opt.max_face_sets, st.face_sets_total) : st.face_sets_total;
    const unsigned workers = static_cast<unsigned>(std::min<uint64_t>(threads, std::max<uint64_t>(limit / 64, 1)));
    struct Local {
        std::vector<detail::Candidate> candidates;
        uint64_t examined = 0, evaluated = 0, orientation_ok = 0, position_ok = 0, concurrent_ok = 0;
        double t_orient = 0, t_pos = 0, t_qual = 0;
        double d_max = 0, v_max = 0;  // over every candidate, dropped or not
        size_t drop_at = 0, dropped = 0;  // drop_at 0: not set yet
        bool stopped = false;
        bool interrupted = false;  // by the time budget or the progress callback
    };
    // A valid set's candidate: its d_c and V_c count in the maxima; it is
    // kept if it allows a grasp type asked for. A worker drops those that
    // can no longer reach the best K + candidate_slack
    // (drop_beaten_candidates) when it holds candidate_drop_at of them, or
    // twice what its last drop kept.
    auto keep_candidate = [&](Local &L, detail::Candidate &&c) {
        L.d_max = std::max(L.d_max, detail::ranking_distance(c, d_eps));
        L.v_max = std::max(L.v_max, c.V_c);
        if (!detail::admits_types(c, opt.types)) return;
        L.candidates.push_back(std::move(c));
        if (drop_at == 0 || L.candidates.size() < std::max(drop_at, L.drop_at)) return;
        L.dropped += detail::drop_beaten_candidates(L.candidates, d_eps, L.d_max, uint64_t{opt.k} + options.candidate_slack);
        L.drop_at = 2 * L.candidates.size();
    };
    std::vector<Local> locals(workers);
    // One face set, given by its positions in the search order: its faces in
    // an order of their own geometry, orientation, then the position stage
    // over the placements; `oriented` says whether it passed orientation.
    auto evaluate_set = [&](const std::array<uint32_t, 4> &at, Local &L, bool &oriented) -> std::optional<SetChoice> {
        std::array<uint32_t, 4> slots{face_order[at[0]], face_order[at[1]], face_order[at[2]], face_order[at[3]]};
        std::sort(slots.begin(), slots.end());  // face order on ties of the canonical order
        orientation::Quad normals, positions, axes;
        for (int i = 0; i < 4; ++i) normals[i] = object.faces[shrunk.face(slots[i])].normal;
        // Every tie over directions and positions in this set is judged to
        // its faces' rounding (orientation::RepresentativeOptions::rounding).
        orientation::RepresentativeOptions ro;
        ro.rounding = set_rounding(face_rounding, slots);
        {
            std::array<double, 4> area, offset;
            orientation::Quad where;
            for (int i = 0; i < 4; ++i) {
                area[i] = face_area[slots[i]], offset[i] = face_offset[slots[i]];
                where[i] = face_position[slots[i]];
            }
            const std::array<int, 4> perm =
                orientation::canonical_order(normals, area, offset, opt.torque_scale, &where, ro.rounding);
            const std::array<uint32_t, 4> s0 = slots;
            for (int i = 0; i < 4; ++i) {
                slots[i] = s0[perm[i]];
                normals[i] = object.faces[shrunk.face(slots[i])].normal;
                positions[i] = where[perm[i]];
                axes[i] = face_axes[slots[i]];
            }
        }
        const auto t0 = Clock::now();
        const orientation::OrientationResult o =
            orientation::evaluate_orientation(normals, opt.mu, ro, &positions, &axes);
        L.t_orient += since(t0);
        oriented = o.accepted;
        if (!o.accepted) return std::nullopt;
        return best_placement(object, shrunk, slots, normals, positions, axes, o, ro, opt.mu, g, L.t_orient,
                              L.t_pos, L.t_qual);
    };
    ProgressGate progress(options, t_start, st.face_sets_total, workers);
    // The object's rotations: one set per orbit is evaluated, its images
    // get the rotated candidate and count as examined (symmetry.cpp).
    const std::vector<detail::Rotation> rotations =
        options.use_symmetry ? search_rotations(object, shrunk, opt, limit, polyhedron::largest_coordinate(original))
                             : std::vector<detail::Rotation>{};
    std::optional<detail::SetOrbits> orbits;
    if (rotations.size() > 1) orbits.emplace(rotations, face_order.all());
    st.symmetry_order = orbits ? static_cast<uint32_t>(orbits->order()) : 1;
    // Set when a worker throws (bad_alloc, a progress callback's exception):
    // the others stop at their next set, since the search's result is lost.
    std::atomic<bool> worker_failed{false};
    auto work = [&](unsigned w) {
        Local &L = locals[w];
        // Room for this worker's share of the sets, up to what a drop keeps
        // about (growing by doubling copied and page-faulted every candidate
        // of an icosahedron's search a few times over).
        const uint64_t room = drop_at > 0 ? std::min<uint64_t>(drop_at, kCandidateReserve) : kCandidateReserve;
        L.candidates.reserve(static_cast<size_t>(std::min<uint64_t>(limit / workers + 1, room)));
        uint64_t order = 0;
        std::vector<detail::SetOrbits::Image> images;
        for (uint32_t d = 3; d < n && !L.stopped; ++d)
            for (uint32_t c = 2; c < d && !L.stopped; ++c)
                for (uint32_t b = 1; b < c && !L.stopped; ++b)
                    for (uint32_t a = 0; a < b; ++a, ++order) {
                        if (order >= limit) {
                            L.stopped = limit < st.face_sets_total;
                            goto done;
                        }
                        if (order % workers != w) continue;
                        const std::array<uint32_t, 4> at{a, b, c, d};
                        if (orbits && !orbits->leads(at, order)) continue;  // its leader counts it
                        if (worker_failed.load(std::memory_order_relaxed)) goto done;
                        progress.poll(w, L.examined, L.position_ok);
                        if ((opt.time_budget_s > 0 && since(t_start) > opt.time_budget_s) ||
                            progress.stop_requested()) {
                            L.stopped = L.interrupted = true;
                            break;
                        }
                        uint64_t copies = 1;
                        if (orbits) {
                            orbits->images(at, limit, images);
                            copies = images.size();
                        }
                        L.examined += copies;
                        ++L.evaluated;
                        bool oriented = false;
                        const std::optional<SetChoice> best = evaluate_set(at, L, oriented);
                        if (!oriented) continue;
                        L.orientation_ok += copies;
                        if (!best) continue;
                        L.position_ok += copies;
                        if (best->geometry.concurrent) L.concurrent_ok += copies;
                        if (!orbits) {
                            detail::Candidate c = best->cand;
                            c.order = order;
                            keep_candidate(L, std::move(c));
                        } else {
                            for (const auto &im : images)
                                keep_candidate(L, detail::rotated(best->cand, rotations[im.rotation], im.rank));
                        }
                    }
    done:;
    };
    // Worker w's sets, counts and candidates are its own (locals[w]), and
    // the candidates are merged by their search order below, so a worker
    // run on this thread, after others, changes nothing.
    detail::run_workers(workers, work, &worker_failed);
    std::vector<detail::Candidate> candidates;
    bool stopped = false, interrupted = false;
    double t_orient = 0, t_pos = 0, t_qual = 0, d_max = 0, v_max = 0;
    size_t dropped = 0;
    for (Local &L : locals) {
        candidates.insert(candidates.end(), L.candidates.begin(), L.candidates.end());
        d_max = std::max(d_max, L.d_max);
        v_max = std::max(v_max, L.v_max);
        dropped += L.dropped;
        st.face_sets_examined += L.examined;
        st.face_sets_evaluated += L.evaluated;
        st.orientation_ok += L.orientation_ok;
        st.position_ok += L.position_ok;
        st.concurrent_ok += L.concurrent_ok;
        // Stage times are summed over workers (CPU time, not wall time).
        t_orient += L.t_orient;
        t_pos += L.t_pos;
        t_qual += L.t_qual;
        stopped = stopped || L.stopped;
        interrupted = interrupted || L.interrupted;
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const detail::Candidate &x, const detail::Candidate &y) { return x.order < y.order; });
    st.complete = !stopped;
    {
        const auto t0 = Clock::now();
        detail::score_and_rank(candidates, d_eps, d_max, v_max);
        t_qual += since(t0);
    }
    st.time_orientation_s = t_orient;
    st.time_position_s = t_pos;
    st.time_quality_s = t_qual;

    // ---- contacts and verification for the best K sets that yield a grasp;
    // each set's verifications run side by side on the threads allowed.
    double t_cont = 0, t_ver = 0;
    unsigned sets_done = 0;
    uint64_t sets_failed = 0;  // candidates taken that gave no grasp
    uint64_t regulus_no_room = 0;  // sets on which a wanted regulus had no room for its offset
    bool any_type_available = false;
    for (const auto &cand : candidates) {
        if (sets_done >= opt.k) break;
        const bool want_c = cand.concurrent && (opt.types & unsigned(GraspType::kConcurrent));
        const bool want_f = cand.pairing >= 0 && (opt.types & unsigned(GraspType::kFlatPencil));
        const bool want_r = cand.pairing >= 0 && (opt.types & unsigned(GraspType::kRegulus));
        if (!want_c && !want_f && !want_r) continue;
        any_type_available = true;
        auto t0 = Clock::now();
        std::array<const geometry::Polygon3 *, 4> polys;
        std::array<const polyhedron::Face *, 4> faces;
        std::array<uint32_t, 4> ids;
        for (int i = 0; i < 4; ++i) {
            polys[i] = &shrunk[cand.slots[i]].pieces[cand.piece[i]];
            ids[i] = shrunk.face(cand.slots[i]);
            faces[i] = &object.faces[ids[i]];
        }
        detail::SetGeometry sg;
        double tq = 0;
        const bool ok = detail::evaluate_position(polys, cand.n_f, g, sg, tq, true, cand.pairing);
        t_cont += since(t0);
        // Same input as in the search; only Qhull failing where the search's
        // hull measure did not could make the pairing vanish here.
        if (!ok || sg.pairing != cand.pairing) {
            ++sets_failed;
            continue;
        }

        // The set's grasps, in the order one thread would verify them:
        // concurrent, flat-pencil, then the regulus offsets d, d/2, ...
        // (one chain: the first offset that passes is kept).
        enum Kind { kConcurrentTask, kFlatPencilTask, kRegulusTask };
        std::vector<detail::VerifyTask> tasks;
        auto add_task = [&](Grasp gr, int kind, int chain) {
            for (int i = 0; i < 4; ++i) gr.contacts[i].face = ids[i];
            gr.faces = ids;
            detail::VerifyTask t;
            t.grasp = std::move(gr);
            t.kind = kind;
            t.chain = chain;
            tasks.push_back(std::move(t));
        };
        if (want_c) {
            t0 = Clock::now();
            auto gr = detail::concurrent_grasp(sg, cand, faces, g);
            t_cont += since(t0);
            if (gr) add_task(std::move(*gr), kConcurrentTask, -1);
        }
        if (want_f || want_r) {
            t0 = Clock::now();
            Eigen::Vector3d p1, p2;
            auto gr = detail::flat_pencil_grasp(sg, cand, faces, g, p1, p2);
            t_cont += since(t0);
            if (gr && want_f) add_task(*gr, kFlatPencilTask, -1);
            if (gr && want_r) {
                t0 = Clock::now();
                const double min_d = 1e-6 * object.length_scale;
                double d = 0.5 * detail::regulus_base(sg, cand, g, 2 * min_d, p1, p2);
                if (!(d > min_d)) ++regulus_no_room;
                for (int h = 0; h < kRegulusHalvings && d > min_d; ++h, d *= 0.5)
                    add_task(detail::regulus_grasp(cand, faces, p1, p2, d), kRegulusTask, 0);
                t_cont += since(t0);
            }
        }
        detail::verify_batch(tasks, threads, [&](Grasp &gr) {
            return detail::verify_grasp(gr, object, shrunk, cand.slots, opt, tol);
        });
        std::array<bool, 3> kept{}, built{};
        for (const detail::VerifyTask &t : tasks) {
            t_ver += t.time_s;  // CPU time, summed as for the search's stages
            built[t.kind] = true;
            if (t.passed && !kept[t.kind]) {
                kept[t.kind] = true;
                result.grasps.push_back(t.grasp);
            }
        }
        const unsigned produced = unsigned(kept[0]) + unsigned(kept[1]) + unsigned(kept[2]);
        // A type the set allows but whose contacts could not be built (no
        // room for a regulus offset) was never verified.
        for (int k = 0; k < 3; ++k) st.verification_rejected += unsigned(built[k] && !kept[k]);
        if (produced) ++sets_done;
        else ++sets_failed;
    }
    // The candidates kept hold the best K + candidate_slack sets of the
    // full list; more failures than the slack reach past them, and the
    // search runs again keeping all (below). Not after a time budget or a
    // callback stopped it: what such a search examines depends on the clock
    // anyway, and its grasps are the best of those kept.
    const bool run_again = dropped > 0 && sets_failed > options.candidate_slack && !interrupted;
    st.candidates_dropped = dropped;
    st.time_contacts_s = t_cont;
    st.time_verification_s = t_ver;

    // Contacts in ascending face id, whatever order the set was evaluated in.
    for (Grasp &gr : result.grasps) {
        const std::array<int, 4> by_face = detail::ascending_face_order(gr.faces);
        const Grasp g0 = gr;
        for (int i = 0; i < 4; ++i) {
            gr.faces[i] = g0.faces[by_face[i]];
            gr.contacts[i] = g0.contacts[by_face[i]];
            gr.beta[i] = g0.beta[by_face[i]];
        }
    }
    std::stable_sort(result.grasps.begin(), result.grasps.end(), [](const Grasp &x, const Grasp &y) {
        if (x.quality != y.quality) return x.quality > y.quality;
        return unsigned(x.type) < unsigned(y.type);
    });
    // Why no grasp came, for the result returned only: a search that runs
    // again explains its own (the margin hint shrinks every face again).
    auto explain_no_grasp = [&] {
        if (result.grasps.empty()) {
            // When the margin excluded most faces (the default one on a scan,
            // whose triangles are small), a margin that leaves nine tenths.
            std::string most_faces;
            if (st.faces_excluded * 2 > object.faces.size()) {
                uint64_t kept = 0;
                if (const auto most = detail::margin_keeping_most_faces(object, tol, kept))
                    most_faces = "at an edge_margin of " + number_text(*most, 6) + ", " + std::to_string(kept) +
                                 " of the " + std::to_string(object.faces.size()) + " faces keep room";
            }
            if (n < 4) {
                st.no_grasp_reason = "fewer than four faces can hold a finger after the edge margin of " +
                                     number_text(opt.margin) + " (" + std::to_string(st.faces_excluded) + " of " +
                                     std::to_string(object.faces.size()) + " faces excluded)";
                if (const auto fits = detail::largest_margin_for_four_faces(object, tol))
                    st.no_grasp_reason +=
                        "; an edge_margin of at most " + number_text(*fits, 6) + " leaves four faces room for a finger";
                if (!most_faces.empty()) st.no_grasp_reason += "; " + most_faces;
            }
            else if (st.face_sets_examined == 0 && !st.complete)
                st.no_grasp_reason = "the search stopped before it examined a face set: the time budget went on "
                                     "preparing the faces (or the progress callback stopped it)";
            else if (st.orientation_ok == 0)
                st.no_grasp_reason = "no face set passed orientation";
            else if (st.position_ok == 0)
                st.no_grasp_reason = "no face set passed position";
            else if (!any_type_available)
                st.no_grasp_reason = "no valid face set admits the requested grasp types";
            else if (st.verification_rejected == 0) {
                st.no_grasp_reason = "no grasp could be constructed on the valid face sets taken";
                if (regulus_no_room > 0)
                    st.no_grasp_reason += " (on " + std::to_string(regulus_no_room) +
                                          " of them the shrunk faces left a regulus no room for its offset; a "
                                          "smaller edge_margin leaves more)";
            }
            else
                st.no_grasp_reason = "every constructed grasp failed verification";
            if (!st.complete && st.face_sets_examined > 0 && n >= 4)
                st.no_grasp_reason += " (the search stopped after " + std::to_string(st.face_sets_examined) + " of " +
                                      std::to_string(st.face_sets_total) + " face sets)";
            if (n >= 4 && !most_faces.empty())
                st.no_grasp_reason += "; the edge margin of " + number_text(opt.margin) + " excluded " +
                                      std::to_string(st.faces_excluded) + " of the " +
                                      std::to_string(object.faces.size()) + " faces, and " + most_faces;
        }
    };
    if (run_again && !(options.time_budget_s > 0 && since(t_start) >= options.time_budget_s)) {
        // The same options (so the same choices, symmetry included), the
        // same start (so what is left of the time budget); should the budget
        // stop it short of the sets this run examined, this run's grasps stand.
        PlanOptions keep_all = options;
        keep_all.candidate_drop_at = 0;
        PlanResult again = plan_moved(object, original, keep_all, t_start);
        if (again.stats.face_sets_examined >= st.face_sets_examined) return again;
    }
    explain_no_grasp();
    st.time_total_s = since(t_start);
    return result;
}

// How far plan_grasps moves the object: its bounding-box centre rounded to
// a multiple of a power of two no smaller than its size. That is 0 for an
// object within about its size of the origin (nothing changes), and for one
// two sizes or more away every x - shift is exact (Sterbenz: x and the
// shift are within a factor 2), so the moved object is the same shape.
Eigen::Vector3d centring_shift(const polyhedron::Polyhedron &P) {
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();
    if (!(P.length_scale > 0)) return shift;
    const double unit = std::exp2(std::ceil(std::log2(P.length_scale)));
    for (int k = 0; k < 3; ++k) shift[k] = std::round(0.5 * (P.bounds_min[k] + P.bounds_max[k]) / unit) * unit;
    return shift;
}

polyhedron::Polyhedron moved_by(const polyhedron::Polyhedron &P, const Eigen::Vector3d &shift) {
    polyhedron::Polyhedron m = P;
    for (Eigen::Vector3d &v : m.vertices) v -= shift;
    for (polyhedron::Face &f : m.faces) {
        f.offset -= f.normal.dot(shift);
        for (auto *polys : {&f.loops, &f.pieces})
            for (polyhedron::Polygon3 &poly : *polys)
                for (Eigen::Vector3d &p : poly) p -= shift;
    }
    m.center_of_mass -= shift;
    m.bounds_min -= shift;
    m.bounds_max -= shift;
    return m;
}

}  // namespace

// The search runs on the object moved near the origin. Its clipping and
// projections compare distances to eps = 1e-9 of the object's size, which
// a coordinate of 1e8 rounds by more than (a unit cube given in doubles 1e8
// from the origin had every face excluded, and 1e6 away its best Q was
// 17% off the one at the origin). Results go back to the mesh's coordinates.
PlanResult plan_grasps(const polyhedron::Polyhedron &object, const PlanOptions &options) {
    const auto t_start = Clock::now();
    const Eigen::Vector3d shift = centring_shift(object);
    if (shift.isZero()) return plan_moved(object, object, options, t_start);
    PlanOptions moved_options = options;
    if (moved_options.center_of_mass) *moved_options.center_of_mass -= shift;
    PlanResult r = plan_moved(moved_by(object, shift), object, moved_options, t_start);
    for (Grasp &g : r.grasps)
        for (Contact &c : g.contacts) c.point += shift;
    r.stats.center_of_mass += shift;
    return r;
}

}  // namespace fcg::pipeline
