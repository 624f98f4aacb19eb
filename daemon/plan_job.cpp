#include "plan_job.h"

#include <chrono>
#include <cmath>
#include <new>

#include "number_text.h"

namespace fcgd {
namespace {

using Clock = std::chrono::steady_clock;

struct Failure {
    int32_t status;
    std::string message;
};

// The first field that is out of range, if any.
bool check_fields(const Request &q, const Config &c, Failure *f) {
    auto bad = [&](const std::string &m) {
        *f = {FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST, m};
        return false;
    };
    const bool inline_mesh = !q.vertices.empty() || !q.triangles.empty();
    if (!q.mesh_path.empty() && inline_mesh) return bad("give mesh_path or an inline mesh, not both");
    if (q.mesh_path.empty() && !inline_mesh) return bad("no mesh: set mesh_path, or vertices and triangles");
    if (!std::isfinite(q.mu) || q.mu < 0) return bad("mu must be a finite number >= 0, got " + number_text(q.mu));
    if (q.max_grasps < 0 || q.max_grasps > 10000)
        return bad("max_grasps must be 0 (default) to 10000, got " + std::to_string(q.max_grasps));
    if (q.grasp_types < 0 || q.grasp_types > 7)
        return bad("grasp_types is a mask of 1 (concurrent), 2 (flat-pencil), 4 (regulus); got " +
                   std::to_string(q.grasp_types));
    if (!std::isfinite(q.edge_margin)) return bad("edge_margin must be finite (< 0 for the default)");
    if (q.has_center_of_mass)
        for (double x : q.center_of_mass)
            if (!std::isfinite(x)) return bad("center_of_mass must be finite");
    if (!std::isfinite(q.time_budget_s) || q.time_budget_s < 0)
        return bad("time_budget_s must be a finite number >= 0, got " + number_text(q.time_budget_s));
    if (q.max_face_sets < 0) return bad("max_face_sets must be >= 0, got " + std::to_string(q.max_face_sets));
    const std::size_t nt = q.triangles.size() / 3, nv = q.vertices.size() / 3;
    if (nt > static_cast<std::size_t>(c.max_request_triangles) ||
        nv > 3 * static_cast<std::size_t>(c.max_request_triangles)) {
        *f = {FCGMSG_GRASP_RESPONSE_T_TOO_LARGE, "the inline mesh has " + std::to_string(nv) + " vertices and " +
                                                     std::to_string(nt) + " triangles; this daemon takes at most " +
                                                     std::to_string(c.max_request_triangles) +
                                                     " triangles (--max-request-triangles)"};
        return false;
    }
    for (std::size_t i = 0; i < q.triangles.size(); ++i)
        if (q.triangles[i] < 0 || static_cast<std::size_t>(q.triangles[i]) >= nv)
            return bad("triangle " + std::to_string(i / 3) + " has vertex index " + std::to_string(q.triangles[i]) +
                       "; there are " + std::to_string(nv) + " vertices");
    return true;
}

ObjectPtr inline_object(const Request &q, Failure *f) {
    std::vector<uint32_t> t(q.triangles.begin(), q.triangles.end());
    fcg_object *obj = nullptr;
    const fcg_status st =
        fcg_object_create(&obj, q.vertices.data(), q.vertices.size() / 3, t.data(), t.size() / 3, nullptr);
    if (st != FCG_OK) {
        *f = {st == FCG_E_INVALID_ARGUMENT ? FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST : FCGMSG_GRASP_RESPONSE_T_MESH_ERROR,
              std::string("inline mesh: ") + fcg_last_error() + " (" + fcg_status_string(st) + ")"};
        return nullptr;
    }
    return adopt_object(obj);
}

void copy3(double out[3], const double in[3]) {
    for (int k = 0; k < 3; ++k) out[k] = in[k];
}

void fill_result(Response &r, const fcg_plan_result *res, int32_t max_grasps) {
    fcg_plan_stats s{};
    s.struct_size = sizeof s;
    fcg_plan_result_stats(&s, res);
    auto &m = r.msg;
    copy3(m.center_of_mass, s.center_of_mass);
    m.torque_scale = s.torque_scale;
    m.edge_margin = s.edge_margin;
    m.face_sets_total = static_cast<int64_t>(s.face_sets_total);
    m.face_sets_examined = static_cast<int64_t>(s.face_sets_examined);
    m.orientation_ok = static_cast<int64_t>(s.orientation_ok);
    m.position_ok = static_cast<int64_t>(s.position_ok);
    m.concurrent_ok = static_cast<int64_t>(s.concurrent_ok);
    m.verification_rejected = static_cast<int64_t>(s.verification_rejected);
    m.faces_excluded = static_cast<int64_t>(s.faces_excluded);
    m.search_complete = s.complete ? 1 : 0;
    const double stages[5] = {s.time_orientation_s, s.time_position_s, s.time_quality_s, s.time_contacts_s,
                              s.time_verification_s};
    for (int k = 0; k < 5; ++k) m.stage_time_s[k] = stages[k];
    m.compute_time_s = s.time_total_s;
    m.face_sets_evaluated = static_cast<int64_t>(s.face_sets_evaluated);
    m.symmetry_order = static_cast<int32_t>(s.symmetry_order);
    size_t n = 0;
    fcg_plan_result_grasp_count(&n, res);
    if (max_grasps > 0 && n > static_cast<size_t>(max_grasps)) n = static_cast<size_t>(max_grasps);
    r.grasps.resize(n);
    for (size_t i = 0; i < n; ++i) {
        fcg_grasp g{};
        g.struct_size = sizeof g;
        fcg_plan_result_grasp(&g, res, i);
        fcgmsg_grasp_t &o = r.grasps[i];
        o = fcgmsg_grasp_t{};
        o.type = static_cast<int8_t>(g.type);
        for (int c = 0; c < 4; ++c) {
            o.faces[c] = static_cast<int32_t>(g.faces[c]);
            fcgmsg_contact_t &k = o.contacts[c];
            k.face = o.faces[c];
            copy3(k.point, g.points[c]);
            copy3(k.normal, g.normals[c]);
            copy3(k.force_direction, g.force_directions[c]);
            k.cone_half_angle_rad = g.cone_half_angles[c];
        }
        o.quality = g.quality;
        o.q[0] = g.q1;
        o.q[1] = g.q2;
        o.q[2] = g.q3;
        o.epsilon = g.epsilon;
        o.regulus_offset = g.regulus_offset;
    }
    if (n > 0) {
        m.status = FCGMSG_GRASP_RESPONSE_T_OK;
    } else {
        m.status = FCGMSG_GRASP_RESPONSE_T_NO_GRASP;
        r.no_grasp_reason = fcg_plan_result_reason(res);
        r.status_message = "no force-closure grasp: " + r.no_grasp_reason;
    }
}

Response plan_checked(const Request &q, const PlanContext &ctx) {
    const Config &c = *ctx.config;
    Failure f{};
    if (!check_fields(q, c, &f)) return Response::error(q.request_id, q.client_id, ctx.daemon_id, f.status, f.message);
    const auto t0 = Clock::now();
    ObjectPtr obj;
    std::vector<std::string> warnings;
    bool loaded = true;
    if (!q.mesh_path.empty()) {
        LoadFailure lf;
        const std::shared_ptr<const LoadedMesh> mesh = ctx.meshes->get(q.mesh_path, &loaded, &lf);
        if (!mesh) return Response::error(q.request_id, q.client_id, ctx.daemon_id, lf.status, lf.message);
        obj = mesh->object;
        warnings = mesh->warnings;
    } else {
        obj = inline_object(q, &f);
        if (!obj) return Response::error(q.request_id, q.client_id, ctx.daemon_id, f.status, f.message);
        size_t nw = 0;
        fcg_object_warning_count(&nw, obj.get());
        for (size_t i = 0; i < nw; ++i) {
            const char *w = "";
            fcg_object_warning(&w, obj.get(), i);
            warnings.emplace_back(w);
        }
    }
    const double mesh_time = loaded ? std::chrono::duration<double>(Clock::now() - t0).count() : 0.0;

    fcg_plan_options o;
    fcg_plan_options_init(&o, sizeof o);
    o.mu = q.mu;
    o.grasp_types = q.grasp_types == 0 ? FCG_GRASP_ALL : static_cast<uint32_t>(q.grasp_types);
    o.max_face_sets_returned = q.max_grasps > 0 ? static_cast<uint32_t>(q.max_grasps) : 1;
    o.edge_margin = q.edge_margin;
    o.has_center_of_mass = q.has_center_of_mass ? 1 : 0;
    copy3(o.center_of_mass, q.center_of_mass);
    o.time_budget_s = q.time_budget_s > 0 ? std::min(q.time_budget_s, c.max_time_budget_s) : c.max_time_budget_s;
    o.max_face_sets = static_cast<uint64_t>(q.max_face_sets);
    o.threads = 1;  // the worker pool is the parallelism
    if (ctx.cut_searches) {
        o.progress = [](uint64_t, uint64_t, uint64_t, double, void *cut) -> int {
            return static_cast<const std::atomic<bool> *>(cut)->load() ? 1 : 0;
        };
        o.progress_payload = const_cast<std::atomic<bool> *>(ctx.cut_searches);
        o.progress_interval_s = 0.05;
    }
    fcg_plan_result *res = nullptr;
    const fcg_status st = fcg_plan_grasps(&res, obj.get(), &o);
    if (st != FCG_OK) {
        const int32_t status = st == FCG_E_INVALID_ARGUMENT ? FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST
                                                            : FCGMSG_GRASP_RESPONSE_T_INTERNAL;
        return Response::error(q.request_id, q.client_id, ctx.daemon_id, status,
                               std::string(fcg_last_error()) + " (" + fcg_status_string(st) + ")");
    }
    Response r;
    r.msg.request_id = q.request_id;
    r.client_id = q.client_id;
    r.daemon_id = ctx.daemon_id;
    size_t nf = 0;
    fcg_object_face_count(&nf, obj.get());
    r.msg.num_faces = static_cast<int32_t>(nf);
    r.msg.mesh_time_s = mesh_time;
    r.warnings = std::move(warnings);
    fill_result(r, res, q.max_grasps);
    fcg_plan_result_destroy(res);
    return r;
}

}  // namespace

Response plan_request(const Request &req, const PlanContext &ctx) {
    try {
        return plan_checked(req, ctx);
    } catch (const std::bad_alloc &) {
        return Response::error(req.request_id, req.client_id, ctx.daemon_id, FCGMSG_GRASP_RESPONSE_T_TOO_LARGE,
                               "out of memory while handling the request");
    } catch (const std::exception &e) {
        return Response::error(req.request_id, req.client_id, ctx.daemon_id, FCGMSG_GRASP_RESPONSE_T_INTERNAL,
                               std::string("internal error: ") + e.what());
    }
}

}  // namespace fcgd
