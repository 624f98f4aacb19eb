// PlanOptions: validation and defaults.
#include <cmath>

#include "common/error.h"
#include "common/text.h"
#include "pipeline/internal.h"
#include "polyhedron/nearest_face.h"

namespace fcg::pipeline::detail {

namespace {
[[noreturn]] void bad(const std::string &m) { fail(FCG_E_INVALID_ARGUMENT, "plan_grasps: " + m); }
// How far from the object (in its sizes) a given centre of mass may be.
constexpr double kFarthestCenterOfMass = 1e6;
}  // namespace
}  // namespace fcg::pipeline::detail

namespace fcg::pipeline {

std::string center_of_mass_problem(const polyhedron::Polyhedron &object, const Eigen::Vector3d &center) {
    if (!center.allFinite()) return "center_of_mass must be finite (got " + point_text(center) + ")";
    // Torques about a point this far are forces to double precision, and the
    // work box around it overflowed (1e153 away: "projection direction is a
    // zero direction"; 1e200: a non-finite box reported as an internal error).
    const double away = (center - object.center_of_mass).stableNorm();
    if (object.length_scale > 0 && !(away <= detail::kFarthestCenterOfMass * object.length_scale))
        return "center_of_mass is " + number_text(away) + " from the object's centroid, more than " +
               number_text(detail::kFarthestCenterOfMass) + " times its size (" + number_text(object.length_scale) +
               ")";
    return "";
}

}  // namespace fcg::pipeline

namespace fcg::pipeline::detail {

Resolved resolve_options(const polyhedron::Polyhedron &object, const PlanOptions &o) {
    Resolved r;
    if (!std::isfinite(o.mu) || o.mu < 0) bad("mu must be finite and >= 0 (got " + number_text(o.mu) + ")");
    if (o.grasp_types == 0 || (o.grasp_types & ~kAllGraspTypes) != 0)
        bad("grasp_types must be a non-zero mask of concurrent (1), flat-pencil (2), regulus (4) (got " +
            std::to_string(o.grasp_types) + ")");
    if (o.max_face_sets_returned < 1) bad("max_face_sets_returned must be >= 1 (got 0)");
    if (o.threads > kMaxThreads)
        bad("threads must be at most " + std::to_string(kMaxThreads) + " (0: all cores; got " +
            std::to_string(o.threads) + ")");
    if (o.cone_edges < 3 || o.cone_edges > 64)
        bad("cone_edges must be in 3..64 (got " + std::to_string(o.cone_edges) + ")");
    if (!std::isfinite(o.edge_margin))
        bad("edge_margin must be finite (< 0 selects the default; got " + number_text(o.edge_margin) + ")");
    if (o.center_of_mass)
        if (const std::string why = center_of_mass_problem(object, *o.center_of_mass); !why.empty()) bad(why);
    if (!std::isfinite(o.time_budget_s) || o.time_budget_s < 0)
        bad("time_budget_s must be finite and >= 0 (0: no budget; got " + number_text(o.time_budget_s) + ")");
    if (o.progress && (!std::isfinite(o.progress_interval_s) || !(o.progress_interval_s > 0)))
        bad("progress_interval_s must be finite and > 0 (seconds; got " + number_text(o.progress_interval_s) + ")");
    if (!(object.length_scale > 0) || !std::isfinite(object.length_scale))
        bad("object has no valid length scale");
    if (object.faces.size() < 4) bad("object has fewer than four faces");

    r.mu = o.mu;
    r.types = o.grasp_types;
    r.k = o.max_face_sets_returned;
    r.cone_edges = o.cone_edges;
    // The default margin is relative to a size that does not turn with the
    // pose (the bounding-box diagonal does): twice the largest distance from
    // the volume centroid to a vertex, the box diagonal again for a box.
    const double radius = polyhedron::largest_vertex_distance(object, object.center_of_mass);
    r.margin = o.edge_margin >= 0 ? o.edge_margin : 0.02 * (radius > 0 ? 2 * radius : object.length_scale);
    r.com = o.center_of_mass ? *o.center_of_mass : object.center_of_mass;
    const double ts = polyhedron::largest_vertex_distance(object, r.com);
    r.torque_scale = ts > 0 ? ts : object.length_scale;
    r.time_budget_s = o.time_budget_s;
    r.max_face_sets = o.max_face_sets;
    return r;
}

}  // namespace fcg::pipeline::detail
