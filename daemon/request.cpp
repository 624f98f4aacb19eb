#include "request.h"

#include <cstring>

#include "fcgmsg_grasp_request_t.h"

namespace fcgd {
namespace {

// Big-endian reader over a bounded buffer (LCM's wire format).
class Reader {
public:
    Reader(const uint8_t *p, std::size_t n) : p_(p), n_(n) {}
    std::size_t left() const { return n_ - pos_; }
    std::size_t pos() const { return pos_; }
    bool u64(uint64_t *v) {
        if (left() < 8) return false;
        uint64_t x = 0;
        for (int i = 0; i < 8; ++i) x = (x << 8) | p_[pos_ + i];
        pos_ += 8;
        *v = x;
        return true;
    }
    bool i64(int64_t *v) {
        uint64_t x;
        if (!u64(&x)) return false;
        std::memcpy(v, &x, 8);
        return true;
    }
    bool f64(double *v) {
        uint64_t x;
        if (!u64(&x)) return false;
        std::memcpy(v, &x, 8);
        return true;
    }
    bool i32(int32_t *v) {
        if (left() < 4) return false;
        uint32_t x = 0;
        for (int i = 0; i < 4; ++i) x = (x << 8) | p_[pos_ + i];
        pos_ += 4;
        std::memcpy(v, &x, 4);
        return true;
    }
    bool i8(int8_t *v) {
        if (left() < 1) return false;
        std::memcpy(v, p_ + pos_++, 1);
        return true;
    }
    // LCM string: int32 length counting a terminating NUL, the bytes, the NUL.
    bool str(std::string *s, std::string *why) {
        int32_t len;
        if (!i32(&len)) return false;
        if (len < 1 || static_cast<std::size_t>(len) > left()) {
            *why = "string length " + std::to_string(len) + " does not fit the message";
            return false;
        }
        const char *c = reinterpret_cast<const char *>(p_ + pos_);
        if (c[len - 1] != '\0' || std::memchr(c, '\0', len - 1) != nullptr) {
            *why = "string is not terminated where its length says";
            return false;
        }
        s->assign(c, len - 1);
        pos_ += len;
        return true;
    }

private:
    const uint8_t *p_;
    std::size_t n_;
    std::size_t pos_ = 0;
};

}  // namespace

DecodeResult decode_request(const void *data, std::size_t size, Request *out) {
    DecodeResult r;
    *out = Request{};
    Reader in(static_cast<const uint8_t *>(data), data ? size : 0);
    uint64_t hash = 0;
    if (!in.u64(&hash)) {
        r.error = "message of " + std::to_string(size) + " bytes is too short for an LCM fingerprint";
        return r;
    }
    if (hash != static_cast<uint64_t>(__fcgmsg_grasp_request_t_get_hash())) {
        r.error = "fingerprint does not match fcgmsg.grasp_request_t";
        return r;
    }
    if (!in.i64(&out->request_id)) {
        r.error = "message ends before request_id";
        return r;
    }
    r.kind = DecodeResult::kMalformed;
    std::string why;
    auto fail = [&](const char *field) {
        r.error = "malformed grasp_request_t: " + (why.empty() ? std::string("message ends") : why) + " at " +
                  field + " (byte " + std::to_string(in.pos()) + " of " + std::to_string(size) + ")";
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
