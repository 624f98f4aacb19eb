#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "capi/capi_common.h"
#include "capi/object_handle.h"
#include "fcg/grasp.h"
#include "pipeline/planner.h"

using fcg::capi::guarded;
using fcg::capi::require;

struct fcg_plan_result {
    fcg::pipeline::PlanResult plan;
    fcg::capi::ErrorSlots errors;
};

namespace {

fcg::pipeline::PlanOptions read_options(const fcg_plan_options *in) {
    require(in != nullptr, "fcg_plan_options is NULL: fill one with fcg_plan_options_init() and set mu");
    fcg::capi::check_struct_size(in, "fcg_plan_options");
    fcg_plan_options o;
    fcg_plan_options_init(&o, sizeof o);
    FCG_COPY_FIELD(o, in, grasp_types);
    FCG_COPY_FIELD(o, in, mu);
    FCG_COPY_FIELD(o, in, max_face_sets_returned);
    FCG_COPY_FIELD(o, in, cone_edges);
    FCG_COPY_FIELD(o, in, edge_margin);
    FCG_COPY_FIELD(o, in, has_center_of_mass);
    FCG_COPY_FIELD(o, in, threads);
    FCG_COPY_FIELD(o, in, center_of_mass);
    FCG_COPY_FIELD(o, in, time_budget_s);
    FCG_COPY_FIELD(o, in, max_face_sets);
    FCG_COPY_FIELD(o, in, progress);
    FCG_COPY_FIELD(o, in, progress_payload);
    FCG_COPY_FIELD(o, in, progress_interval_s);
    FCG_COPY_FIELD(o, in, use_symmetry);
    if (std::isnan(o.mu)) fcg::fail(FCG_E_INVALID_ARGUMENT, "fcg_plan_options.mu is not set (it has no default)");
    fcg::pipeline::PlanOptions p;
    p.mu = o.mu;
    p.grasp_types = o.grasp_types;
    p.max_face_sets_returned = o.max_face_sets_returned;
    p.cone_edges = fcg::capi::cone_edges_field(o.cone_edges, "fcg_plan_options.cone_edges");
    p.edge_margin = o.edge_margin;
    if (fcg::capi::flag_field(o.has_center_of_mass, "fcg_plan_options.has_center_of_mass"))
        p.center_of_mass = Eigen::Vector3d(o.center_of_mass[0], o.center_of_mass[1], o.center_of_mass[2]);
    p.threads = o.threads;
    p.time_budget_s = o.time_budget_s;
    p.max_face_sets = o.max_face_sets;
    p.progress_interval_s = o.progress_interval_s;
    p.use_symmetry = fcg::capi::flag_field(o.use_symmetry, "fcg_plan_options.use_symmetry");
    if (o.progress) {
        const fcg_progress_cb cb = o.progress;
        void *const payload = o.progress_payload;
        p.progress = [cb, payload](const fcg::pipeline::SearchProgress &s) {
            return cb(s.examined, s.total, s.valid, s.elapsed_s, payload) != 0;
        };
    }
    return p;
}

const fcg::pipeline::Grasp &grasp_at(const fcg_plan_result *r, size_t i) {
    if (i >= r->plan.grasps.size())
        fcg::fail(FCG_E_OUT_OF_RANGE, "grasp " + std::to_string(i) + " does not exist: the result has " +
                                          std::to_string(r->plan.grasps.size()));
    return r->plan.grasps[i];
}

}  // namespace

extern "C" {

FCG_API fcg_status fcg_plan_options_init(fcg_plan_options *opts, size_t struct_size) {
    return guarded(nullptr, [&] {
        fcg_plan_options d{};
        d.grasp_types = FCG_GRASP_ALL;
        d.mu = std::numeric_limits<double>::quiet_NaN();  // required: no default
        d.max_face_sets_returned = 1;
        d.cone_edges = 8;
        d.edge_margin = -1;
        d.progress_interval_s = 0.25;
        d.use_symmetry = 1;
        fcg::capi::init_options(opts, struct_size, d, "fcg_plan_options_init");
        return FCG_OK;
    });
}

FCG_API fcg_status fcg_plan_grasps(fcg_plan_result **out, const fcg_object *obj, const fcg_plan_options *opts) {
    if (out) *out = nullptr;
    return guarded(obj ? &obj->errors : nullptr, [&] {
        require(out != nullptr, "fcg_plan_grasps: out is NULL");
        require(obj != nullptr, "fcg_plan_grasps: obj is NULL");
        const auto options = read_options(opts);
        *out = new fcg_plan_result{fcg::pipeline::plan_grasps(obj->poly, options), {}};
        return FCG_OK;
    });
}

FCG_API void fcg_plan_result_destroy(fcg_plan_result *result) { delete result; }

FCG_API const char *fcg_plan_result_last_error(const fcg_plan_result *result) { return result ? result->errors.get() : ""; }

FCG_API const char *fcg_plan_result_reason(const fcg_plan_result *result) {
    return result ? result->plan.stats.no_grasp_reason.c_str() : "";
}

#define FCG_RESULT_CALL(fn, r, ...) FCG_HANDLE_CALL(fn, r, "result", __VA_ARGS__)

FCG_API fcg_status fcg_plan_result_stats(fcg_plan_stats *out, const fcg_plan_result *result) {
    return FCG_RESULT_CALL("fcg_plan_result_stats", result, {
        require(out != nullptr, "fcg_plan_result_stats: out is NULL");
        const auto &s = result->plan.stats;
        fcg_plan_stats f{};
        f.struct_size = sizeof f;
        f.complete = s.complete ? 1 : 0;
        f.face_sets_total = s.face_sets_total;
        f.face_sets_examined = s.face_sets_examined;
        f.orientation_ok = s.orientation_ok;
        f.position_ok = s.position_ok;
        f.concurrent_ok = s.concurrent_ok;
        f.verification_rejected = s.verification_rejected;
        f.edge_margin = s.edge_margin;
        f.torque_scale = s.torque_scale;
        for (int k = 0; k < 3; ++k) f.center_of_mass[k] = s.center_of_mass[k];
        f.time_orientation_s = s.time_orientation_s;
        f.time_position_s = s.time_position_s;
        f.time_quality_s = s.time_quality_s;
        f.time_contacts_s = s.time_contacts_s;
        f.time_verification_s = s.time_verification_s;
        f.time_total_s = s.time_total_s;
        f.faces_excluded = s.faces_excluded;
        f.face_sets_evaluated = s.face_sets_evaluated;
        f.symmetry_order = s.symmetry_order;
        fcg::capi::copy_out(out, f);
    });
}

FCG_API fcg_status fcg_plan_result_grasp_count(size_t *out, const fcg_plan_result *result) {
    return FCG_RESULT_CALL("fcg_plan_result_grasp_count", result, {
        require(out != nullptr, "fcg_plan_result_grasp_count: out is NULL");
        *out = result->plan.grasps.size();
    });
}

FCG_API fcg_status fcg_plan_result_grasp(fcg_grasp *out, const fcg_plan_result *result, size_t index) {
    return FCG_RESULT_CALL("fcg_plan_result_grasp", result, {
        require(out != nullptr, "fcg_plan_result_grasp: out is NULL");
        const auto &g = grasp_at(result, index);
        fcg_grasp f{};
        f.struct_size = sizeof f;
        f.type = static_cast<uint32_t>(g.type);
        for (int i = 0; i < 4; ++i) {
            f.faces[i] = g.faces[i];
            for (int k = 0; k < 3; ++k) {
                f.points[i][k] = g.contacts[i].point[k];
                f.normals[i][k] = g.contacts[i].normal[k];
                f.force_directions[i][k] = g.contacts[i].force_direction[k];
            }
            f.cone_half_angles[i] = g.beta[i];
        }
        f.force_closure = g.force_closure ? 1 : 0;
        f.quality = g.quality;
        f.q1 = g.q1;
        f.q2 = g.q2;
        f.q3 = g.q3;
        f.epsilon = g.epsilon;
        f.regulus_offset = g.regulus_offset;
        fcg::capi::copy_out(out, f);
    });
}

}  // extern "C"
