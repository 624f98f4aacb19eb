#include "grasp_response_decode.h"

#include "fcgmsg_grasp_response_t.h"
#include "lcm_wire_reader.h"

namespace fcgmsg {
namespace {

bool read_contact(WireReader &in, fcgmsg_contact_t *c) {
    return in.i32(&c->face) && in.f64s(c->point, 3) && in.f64s(c->normal, 3) && in.f64s(c->force_direction, 3) &&
           in.f64(&c->cone_half_angle_rad);
}

bool read_grasp(WireReader &in, fcgmsg_grasp_t *g) {
    if (!in.i8(&g->type)) return false;
    for (int32_t &f : g->faces)
        if (!in.i32(&f)) return false;
    for (fcgmsg_contact_t &c : g->contacts)
        if (!read_contact(in, &c)) return false;
    return in.f64(&g->quality) && in.f64s(g->q, 3) && in.f64(&g->epsilon) && in.f64(&g->regulus_offset);
}

}  // namespace

GraspResponseDecode decode_grasp_response(const void *data, std::size_t size, GraspResponse *out) {
    // Computed once (lcm-gen's own lazy cache is not thread-safe).
    static const uint64_t expected = static_cast<uint64_t>(__fcgmsg_grasp_response_t_get_hash());
    GraspResponseDecode r;
    *out = GraspResponse{};
    WireReader in(static_cast<const uint8_t *>(data), data ? size : 0);
    if (!in.fingerprint(expected, "grasp_response_t", &r.error)) return r;
    if (!in.i64(&out->request_id)) {
        r.error = "malformed grasp_response_t: message ends before request_id";
        return r;
    }
    r.have_request_id = true;
    std::string why;
    auto fail = [&](const char *field) {
        r.error = in.fault("grasp_response_t", why, field);
        return r;
    };
    if (!in.i64(&out->utime)) return fail("utime");
    if (!in.str(&out->client_id, &why)) return fail("client_id");
    if (!in.str(&out->daemon_id, &why)) return fail("daemon_id");
    if (!in.i32(&out->status)) return fail("status");
    if (!in.str(&out->status_message, &why)) return fail("status_message");
    if (!in.i32(&out->num_faces)) return fail("num_faces");
    if (!in.f64s(out->center_of_mass, 3)) return fail("center_of_mass");
    if (!in.f64(&out->torque_scale)) return fail("torque_scale");
    if (!in.f64(&out->edge_margin)) return fail("edge_margin");
    int32_t ng = 0;
    if (!in.i32(&ng)) return fail("num_grasps");
    // Checked before allocating: the grasps must be in the bytes left.
    if (ng < 0 || static_cast<uint64_t>(ng) * kGraspWireBytes > in.left()) {
        why = "num_grasps " + std::to_string(ng) + " does not fit the message";
        return fail("num_grasps");
    }
    out->grasps.resize(static_cast<std::size_t>(ng));
    for (fcgmsg_grasp_t &g : out->grasps)
        if (!read_grasp(in, &g)) return fail("grasps");
    if (!in.i64(&out->face_sets_total)) return fail("face_sets_total");
    if (!in.i64(&out->face_sets_examined)) return fail("face_sets_examined");
    if (!in.i64(&out->orientation_ok)) return fail("orientation_ok");
    if (!in.i64(&out->position_ok)) return fail("position_ok");
    if (!in.i64(&out->concurrent_ok)) return fail("concurrent_ok");
    if (!in.i64(&out->verification_rejected)) return fail("verification_rejected");
    if (!in.i64(&out->faces_excluded)) return fail("faces_excluded");
    int8_t complete = 0;
    if (!in.i8(&complete)) return fail("search_complete");
    out->search_complete = complete != 0;
    if (!in.str(&out->no_grasp_reason, &why)) return fail("no_grasp_reason");
    if (!in.f64s(out->stage_time_s, 5)) return fail("stage_time_s");
    if (!in.f64(&out->compute_time_s)) return fail("compute_time_s");
    if (!in.f64(&out->mesh_time_s)) return fail("mesh_time_s");
    if (!in.i64(&out->face_sets_evaluated)) return fail("face_sets_evaluated");
    if (!in.i32(&out->symmetry_order)) return fail("symmetry_order");
    int32_t nw = 0;
    if (!in.i32(&nw)) return fail("num_warnings");
    // A string takes at least 5 bytes (its length and a NUL).
    if (nw < 0 || static_cast<uint64_t>(nw) * 5 > in.left()) {
        why = "num_warnings " + std::to_string(nw) + " does not fit the message";
        return fail("num_warnings");
    }
    out->warnings.resize(static_cast<std::size_t>(nw));
    for (std::string &w : out->warnings)
        if (!in.str(&w, &why)) return fail("warnings");
    if (in.left() != 0) {
        why = std::to_string(in.left()) + " bytes left over";
        return fail("the end");
    }
    r.ok = true;
    r.error.clear();
    return r;
}

}  // namespace fcgmsg
