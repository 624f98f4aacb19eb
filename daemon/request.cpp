#include "request.h"

#include "fcgmsg_grasp_request_t.h"
#include "lcm_wire_reader.h"

namespace fcgd {

DecodeResult decode_request(const void *data, std::size_t size, Request *out) {
    DecodeResult r;
    *out = Request{};
    fcgmsg::WireReader in(static_cast<const uint8_t *>(data), data ? size : 0);
    if (!in.fingerprint(static_cast<uint64_t>(__fcgmsg_grasp_request_t_get_hash()), "grasp_request_t", &r.error))
        return r;
    if (!in.i64(&out->request_id)) {
        r.error = "message ends before request_id";
        return r;
    }
    r.kind = DecodeResult::kMalformed;
    std::string why;
    auto fail = [&](const char *field) {
        r.error = in.fault("grasp_request_t", why, field);
        return r;
    };
    if (!in.i64(&out->utime)) return fail("utime");
    if (!in.str(&out->client_id, &why)) return fail("client_id");
    r.have_client_id = true;
    if (!in.str(&out->reply_channel, &why)) return fail("reply_channel");
    r.have_reply_channel = true;
    if (!in.str(&out->mesh_path, &why)) return fail("mesh_path");
    int32_t nv = 0, nt = 0;
    if (!in.i32(&nv)) return fail("num_vertices");
    if (nv < 0 || static_cast<uint64_t>(nv) * 24 > in.left()) {
        why = "num_vertices " + std::to_string(nv) + " does not fit the message";
        return fail("num_vertices");
    }
    out->vertices.resize(static_cast<std::size_t>(nv) * 3);
    for (double &v : out->vertices) in.f64(&v);
    if (!in.i32(&nt)) return fail("num_triangles");
    if (nt < 0 || static_cast<uint64_t>(nt) * 12 > in.left()) {
        why = "num_triangles " + std::to_string(nt) + " does not fit the message";
        return fail("num_triangles");
    }
    out->triangles.resize(static_cast<std::size_t>(nt) * 3);
    for (int32_t &t : out->triangles) in.i32(&t);
    int8_t has_com = 0;
    if (!in.f64(&out->mu)) return fail("mu");
    if (!in.i32(&out->max_grasps)) return fail("max_grasps");
    if (!in.i32(&out->grasp_types)) return fail("grasp_types");
    if (!in.f64(&out->edge_margin)) return fail("edge_margin");
    if (!in.i8(&has_com)) return fail("has_center_of_mass");
    out->has_center_of_mass = has_com != 0;
    for (double &c : out->center_of_mass)
        if (!in.f64(&c)) return fail("center_of_mass");
    if (!in.f64(&out->time_budget_s)) return fail("time_budget_s");
    if (!in.i64(&out->max_face_sets)) return fail("max_face_sets");
    if (in.left() != 0) {
        why = std::to_string(in.left()) + " bytes left over";
        return fail("the end");
    }
    r.kind = DecodeResult::kOk;
    r.error.clear();
    return r;
}

}  // namespace fcgd
