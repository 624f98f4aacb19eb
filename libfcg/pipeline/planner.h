// The grasp pipeline of Prado & Suárez (2005) over a polyhedron: orientation,
// position, quality, contact points, verification. This header is the
// contract between the pipeline (libfcg/pipeline/) and the C API
// (libfcg/capi/grasp.cpp); see /work/shared/ALGORITHM.md for the method.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "polyhedron/polyhedron.h"

namespace fcg::pipeline {

enum class GraspType : unsigned { kConcurrent = 1, kFlatPencil = 2, kRegulus = 4 };
constexpr unsigned kAllGraspTypes = 7;
// More worker threads than this are refused (each is a real thread).
constexpr unsigned kMaxThreads = 4096;

// What a running search has done so far (PlanOptions::progress).
struct SearchProgress {
    uint64_t examined = 0;  // face sets examined
    uint64_t total = 0;     // C(F, 4) over the faces that can hold a finger
    uint64_t valid = 0;     // of those examined, valid by position
    double elapsed_s = 0;   // wall-clock time since plan_grasps started
};

struct PlanOptions {
    double mu = -1;                       // required: >= 0 and finite, else fcg::Error
    unsigned grasp_types = kAllGraspTypes;  // mask of GraspType; 0 or unknown bits: fcg::Error
    unsigned max_face_sets_returned = 1;  // grasps for the best K face sets (>= 1)
    int cone_edges = 8;                   // verification cone edges, 3..64
    double edge_margin = -1;              // absolute; < 0: 2% of the object's diameter about its centroid
    std::optional<Eigen::Vector3d> center_of_mass;  // default: the volume centroid
    unsigned threads = 0;                 // 0: all cores; at most kMaxThreads; results identical for any count
    double time_budget_s = 0;             // 0: none
    uint64_t max_face_sets = 0;           // 0: no cap
    // Called about every progress_interval_s (wall clock, > 0 when set) while face
    // sets are examined, by one worker at a time; returning true stops the
    // search as a time budget would (incomplete, ranked over what was seen).
    std::function<bool(const SearchProgress &)> progress;
    double progress_interval_s = 0.25;
    // Evaluate one face set per orbit of the object's rotation symmetries
    // and give the others its rotated result (the same grasps up to ties
    // between symmetric copies); false: evaluate every set.
    bool use_symmetry = true;
    // Memory: once a worker holds this many valid sets it drops those that
    // can no longer be among the best K + candidate_slack (so memory follows
    // the best sets, not the sets examined; the grasps are the same). The
    // slack covers best sets that yield no grasp; when more fail, a search
    // that ran to its end (or its max_face_sets) runs again keeping every
    // set, with the same options and within what is left of its time budget
    // (if that runs out first, the first run's grasps stand); one stopped by
    // its time budget or callback keeps what it has. 0: keep every one.
    size_t candidate_drop_at = 8192;
    uint32_t candidate_slack = 256;
};

struct Contact {
    uint32_t face = 0;
    Eigen::Vector3d point{0, 0, 0};
    Eigen::Vector3d normal{0, 0, 0};           // unit, inward
    Eigen::Vector3d force_direction{0, 0, 0};  // n_f
};

struct Grasp {
    GraspType type = GraspType::kConcurrent;
    std::array<uint32_t, 4> faces{};
    std::array<Contact, 4> contacts;
    std::array<double, 4> beta{};  // cone half-angles around n_f
    double quality = 0, q1 = 0, q2 = 0, q3 = 0;
    double epsilon = 0;            // Ferrari–Canny, torques / torque_scale
    bool force_closure = false;    // always true for returned grasps
    double regulus_offset = 0;     // d actually used (regulus only)
};

struct PlanStats {
    bool complete = false;
    uint64_t face_sets_total = 0;
    uint64_t face_sets_examined = 0;
    uint64_t orientation_ok = 0;
    uint64_t position_ok = 0;
    uint64_t concurrent_ok = 0;
    uint64_t verification_rejected = 0;
    double edge_margin = 0;
    double torque_scale = 0;
    Eigen::Vector3d center_of_mass{0, 0, 0};
    double time_orientation_s = 0, time_position_s = 0, time_quality_s = 0;
    double time_contacts_s = 0, time_verification_s = 0, time_total_s = 0;
    std::string no_grasp_reason;  // when grasps is empty: "no face set passed orientation", ...
    // Added: faces left without any convex piece after the edge margin
    // (excluded from the search). When !complete, q1 and q2 (hence Q) are
    // relative to the maxima over the sets examined, not over all sets.
    uint64_t faces_excluded = 0;
    // Added: sets actually evaluated (the others of face_sets_examined are
    // images of these under the object's symmetries), and the number of
    // rotations used (1: none).
    uint64_t face_sets_evaluated = 0;
    uint32_t symmetry_order = 1;
    // Valid sets dropped as unable to reach the best (PlanOptions::candidate_drop_at).
    uint64_t candidates_dropped = 0;
};

struct PlanResult {
    std::vector<Grasp> grasps;  // best first: by Q, then type (concurrent, flat-pencil, regulus)
    PlanStats stats;
};

// Throws fcg::Error (FCG_E_INVALID_ARGUMENT) for bad options.
PlanResult plan_grasps(const polyhedron::Polyhedron &object, const PlanOptions &options);

// What is wrong with `center` as a given centre of mass of `object` (not
// finite, or more than 1e6 times its size from its volume centroid: torques
// about such a point are forces to double precision), "" when nothing.
// plan_grasps and fcg_score_contacts_on_object accept the same points.
std::string center_of_mass_problem(const polyhedron::Polyhedron &object, const Eigen::Vector3d &center);

}  // namespace fcg::pipeline
