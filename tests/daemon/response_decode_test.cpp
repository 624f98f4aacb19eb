// The clients' decoder of grasp_response_t (lcmtypes/decode) against
// lcm-gen's encoder: every field of several responses, every truncation,
// absurd counts, bad strings, other fingerprints, and random mutations, each
// decoded with its allocations counted (and, in the ASan build, every read
// checked against the buffer's exact size). A mutation that decodes must
// re-encode, with lcm-gen's encoder, to the very bytes it came from.
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "fcgmsg_daemon_status_t.h"
#include "fcgmsg_grasp_request_t.h"
#include "fcgmsg_grasp_response_t.h"
#include "grasp_response_decode.h"

// Every operator new of this program is counted while g_counting is set, so
// that a test can bound what one decode allocates. (malloc and free behind
// new and delete are a matched pair here, whatever gcc infers once inlined.)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
bool g_counting = false;
std::size_t g_allocated = 0;
}  // namespace

void *operator new(std::size_t n) {
    if (g_counting) g_allocated += n;
    if (void *p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void *operator new[](std::size_t n) { return operator new(n); }
void operator delete(void *p) noexcept { std::free(p); }
void operator delete[](void *p) noexcept { std::free(p); }
void operator delete(void *p, std::size_t) noexcept { std::free(p); }
void operator delete[](void *p, std::size_t) noexcept { std::free(p); }

namespace {

using fcgmsg::GraspResponse;

uint64_t bits(double d) {
    uint64_t u;
    std::memcpy(&u, &d, 8);
    return u;
}

// Distinct values for every field, so that two fields read in the wrong
// order or from the wrong place cannot pass; some special doubles too (the
// decoder passes them through, judging is the client's job).
struct Values {
    int k = 0;
    double d() {
        ++k;
        switch (k % 17) {
            case 3: return std::numeric_limits<double>::quiet_NaN();
            case 7: return -std::numeric_limits<double>::infinity();
            case 11: return -0.0;
            case 13: return 4.9e-320 * k;  // subnormal
        }
        return 0.5 + k * 1.0625;
    }
    int32_t i32() { return 1000 * ++k - 77777; }
    int64_t i64() { return (int64_t{1} << 40) * ++k - 5; }
};

GraspResponse sample(int grasps, const std::string &a, const std::string &b, const std::string &c,
                     const std::string &e, int seed, const std::vector<std::string> &warnings = {}) {
    Values v;
    v.k = seed;
    GraspResponse r;
    r.request_id = v.i64();
    r.utime = v.i64();
    r.client_id = a;
    r.daemon_id = b;
    r.status = v.i32();
    r.status_message = c;
    r.num_faces = v.i32();
    for (double &x : r.center_of_mass) x = v.d();
    r.torque_scale = v.d();
    r.edge_margin = v.d();
    for (int i = 0; i < grasps; ++i) {
        fcgmsg_grasp_t g;
        std::memset(&g, 0, sizeof g);
        g.type = static_cast<int8_t>(i % 2 ? -128 + i : 1 << (i % 3));
        for (int32_t &f : g.faces) f = v.i32();
        for (fcgmsg_contact_t &ct : g.contacts) {
            ct.face = v.i32();
            for (double &x : ct.point) x = v.d();
            for (double &x : ct.normal) x = v.d();
            for (double &x : ct.force_direction) x = v.d();
            ct.cone_half_angle_rad = v.d();
        }
        g.quality = v.d();
        for (double &x : g.q) x = v.d();
        g.epsilon = v.d();
        g.regulus_offset = v.d();
        r.grasps.push_back(g);
    }
    r.face_sets_total = v.i64();
    r.face_sets_examined = v.i64();
    r.orientation_ok = v.i64();
    r.position_ok = v.i64();
    r.concurrent_ok = v.i64();
    r.verification_rejected = v.i64();
    r.faces_excluded = v.i64();
    r.search_complete = seed % 2 == 1;
    r.no_grasp_reason = e;
    for (double &x : r.stage_time_s) x = v.d();
    r.compute_time_s = v.d();
    r.mesh_time_s = v.d();
    r.face_sets_evaluated = v.i64();
    r.symmetry_order = v.i32();
    r.warnings = warnings;
    return r;
}

// lcm-gen's encoding of r.
std::vector<uint8_t> lcm_gen_encode(const GraspResponse &r) {
    fcgmsg_grasp_response_t m;
    std::memset(&m, 0, sizeof m);
    m.request_id = r.request_id;
    m.utime = r.utime;
    m.client_id = const_cast<char *>(r.client_id.c_str());
    m.daemon_id = const_cast<char *>(r.daemon_id.c_str());
    m.status = r.status;
    m.status_message = const_cast<char *>(r.status_message.c_str());
    m.num_faces = r.num_faces;
    for (int k = 0; k < 3; ++k) m.center_of_mass[k] = r.center_of_mass[k];
    m.torque_scale = r.torque_scale;
    m.edge_margin = r.edge_margin;
    m.num_grasps = static_cast<int32_t>(r.grasps.size());
    m.grasps = const_cast<fcgmsg_grasp_t *>(r.grasps.data());
    m.face_sets_total = r.face_sets_total;
    m.face_sets_examined = r.face_sets_examined;
    m.orientation_ok = r.orientation_ok;
    m.position_ok = r.position_ok;
    m.concurrent_ok = r.concurrent_ok;
    m.verification_rejected = r.verification_rejected;
    m.faces_excluded = r.faces_excluded;
    m.search_complete = r.search_complete ? 1 : 0;
    m.no_grasp_reason = const_cast<char *>(r.no_grasp_reason.c_str());
    for (int k = 0; k < 5; ++k) m.stage_time_s[k] = r.stage_time_s[k];
    m.compute_time_s = r.compute_time_s;
    m.mesh_time_s = r.mesh_time_s;
    m.face_sets_evaluated = r.face_sets_evaluated;
    m.symmetry_order = r.symmetry_order;
    std::vector<char *> warnings;
    for (const std::string &w : r.warnings) warnings.push_back(const_cast<char *>(w.c_str()));
    m.num_warnings = static_cast<int32_t>(warnings.size());
    m.warnings = warnings.data();
    std::vector<uint8_t> out(static_cast<std::size_t>(fcgmsg_grasp_response_t_encoded_size(&m)));
    const int n = fcgmsg_grasp_response_t_encode(out.data(), 0, static_cast<int>(out.size()), &m);
    EXPECT_EQ(n, static_cast<int>(out.size()));
    return out;
}

void expect_same(const GraspResponse &got, const GraspResponse &want) {
    EXPECT_EQ(got.request_id, want.request_id);
    EXPECT_EQ(got.utime, want.utime);
    EXPECT_EQ(got.client_id, want.client_id);
    EXPECT_EQ(got.daemon_id, want.daemon_id);
    EXPECT_EQ(got.status, want.status);
    EXPECT_EQ(got.status_message, want.status_message);
    EXPECT_EQ(got.num_faces, want.num_faces);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(bits(got.center_of_mass[k]), bits(want.center_of_mass[k])) << k;
    EXPECT_EQ(bits(got.torque_scale), bits(want.torque_scale));
    EXPECT_EQ(bits(got.edge_margin), bits(want.edge_margin));
    ASSERT_EQ(got.grasps.size(), want.grasps.size());
    for (std::size_t i = 0; i < got.grasps.size(); ++i) {
        const fcgmsg_grasp_t &g = got.grasps[i], &w = want.grasps[i];
        SCOPED_TRACE("grasp " + std::to_string(i));
        EXPECT_EQ(g.type, w.type);
        for (int c = 0; c < 4; ++c) {
            EXPECT_EQ(g.faces[c], w.faces[c]);
            const fcgmsg_contact_t &a = g.contacts[c], &b = w.contacts[c];
            EXPECT_EQ(a.face, b.face);
            for (int k = 0; k < 3; ++k) {
                EXPECT_EQ(bits(a.point[k]), bits(b.point[k]));
                EXPECT_EQ(bits(a.normal[k]), bits(b.normal[k]));
                EXPECT_EQ(bits(a.force_direction[k]), bits(b.force_direction[k]));
            }
            EXPECT_EQ(bits(a.cone_half_angle_rad), bits(b.cone_half_angle_rad));
        }
        EXPECT_EQ(bits(g.quality), bits(w.quality));
        for (int k = 0; k < 3; ++k) EXPECT_EQ(bits(g.q[k]), bits(w.q[k]));
        EXPECT_EQ(bits(g.epsilon), bits(w.epsilon));
        EXPECT_EQ(bits(g.regulus_offset), bits(w.regulus_offset));
    }
    EXPECT_EQ(got.face_sets_total, want.face_sets_total);
    EXPECT_EQ(got.face_sets_examined, want.face_sets_examined);
    EXPECT_EQ(got.orientation_ok, want.orientation_ok);
    EXPECT_EQ(got.position_ok, want.position_ok);
    EXPECT_EQ(got.concurrent_ok, want.concurrent_ok);
    EXPECT_EQ(got.verification_rejected, want.verification_rejected);
    EXPECT_EQ(got.faces_excluded, want.faces_excluded);
    EXPECT_EQ(got.search_complete, want.search_complete);
    EXPECT_EQ(got.no_grasp_reason, want.no_grasp_reason);
    for (int k = 0; k < 5; ++k) EXPECT_EQ(bits(got.stage_time_s[k]), bits(want.stage_time_s[k])) << k;
    EXPECT_EQ(bits(got.compute_time_s), bits(want.compute_time_s));
    EXPECT_EQ(bits(got.mesh_time_s), bits(want.mesh_time_s));
    EXPECT_EQ(got.face_sets_evaluated, want.face_sets_evaluated);
    EXPECT_EQ(got.symmetry_order, want.symmetry_order);
    EXPECT_EQ(got.warnings, want.warnings);
}

// One decode of exactly these bytes (a heap copy of their size, so that
// ASan sees any read past the end), with what it allocated.
struct Decoded {
    fcgmsg::GraspResponseDecode d;
    GraspResponse r;
    std::size_t allocated = 0;
};

Decoded decode(const std::vector<uint8_t> &bytes) {
    Decoded out;
    std::unique_ptr<uint8_t[]> copy(new uint8_t[bytes.size()]);
    if (!bytes.empty()) std::memcpy(copy.get(), bytes.data(), bytes.size());
    g_allocated = 0;
    g_counting = true;
    out.d = fcgmsg::decode_grasp_response(copy.get(), bytes.size(), &out.r);
    g_counting = false;
    out.allocated = g_allocated;
    return out;
}

// Where the variable parts of r's encoding are (the tests patch them).
struct Layout {
    std::size_t client_id, daemon_id, status_message, num_grasps, search_complete, no_grasp_reason;
    std::size_t num_warnings, first_warning;  // first_warning: where the first would be
};

Layout layout(const GraspResponse &r, std::size_t size) {
    Layout l;
    l.client_id = 8 + 8 + 8;
    l.daemon_id = l.client_id + 4 + r.client_id.size() + 1;
    l.status_message = l.daemon_id + 4 + r.daemon_id.size() + 1 + 4;
    l.num_grasps = l.status_message + 4 + r.status_message.size() + 1 + 4 + 24 + 8 + 8;
    // At the end: num_warnings and the warnings.
    std::size_t warnings = 4;
    for (const std::string &w : r.warnings) warnings += 4 + w.size() + 1;
    l.num_warnings = size - warnings;
    l.first_warning = l.num_warnings + 4;
    // Before them: 7 doubles (stage times, compute and mesh time), face_sets_evaluated, symmetry_order.
    l.no_grasp_reason = l.num_warnings - (7 * 8 + 8 + 4) - (4 + r.no_grasp_reason.size() + 1);
    l.search_complete = l.no_grasp_reason - 1;
    return l;
}

int32_t get_i32(const std::vector<uint8_t> &b, std::size_t at) {
    uint32_t x = 0;
    for (int i = 0; i < 4; ++i) x = (x << 8) | b[at + i];
    int32_t v;
    std::memcpy(&v, &x, 4);
    return v;
}

void put_i32(std::vector<uint8_t> &b, std::size_t at, int32_t v) {
    uint32_t x;
    std::memcpy(&x, &v, 4);
    for (int i = 3; i >= 0; --i, x >>= 8) b[at + i] = static_cast<uint8_t>(x);
}

std::vector<GraspResponse> samples() {
    std::string long_a(3000, 'a'), long_b;
    for (int i = 0; i < 700; ++i) long_b += "d\xc3\xa9j\xc3\xa0 ";  // UTF-8, passed through as bytes
    return {
        sample(0, "", "", "", "", 0),
        sample(1, "fcg-tool:host:42", "fcgd_T1", "", "", 1, {"the mesh holds 2 disconnected bodies", ""}),
        sample(5, "client \xc3\xa9", "d", "mesh_path names a directory", "no face set is valid", 2,
               {"repaired the winding of 3 triangles"}),
        sample(3, long_a, long_b, long_b + long_a, long_a, 3, {long_b, "x", long_a}),
    };
}

TEST(ResponseDecode, GraspWireSizeIsLcmGens) {
    fcgmsg_grasp_t g;
    std::memset(&g, 0, sizeof g);
    EXPECT_EQ(static_cast<std::size_t>(__fcgmsg_grasp_t_encoded_array_size(&g, 1)), fcgmsg::kGraspWireBytes);
}

TEST(ResponseDecode, EveryFieldAsLcmGenEncodedIt) {
    auto all = samples();
    all.push_back(sample(2, std::string(200000, 'x'), "", std::string(1, '\x7f'), "", 4));  // one large message
    for (const GraspResponse &want : all) {
        SCOPED_TRACE(std::to_string(want.grasps.size()) + " grasps, client_id of " +
                     std::to_string(want.client_id.size()));
        const auto bytes = lcm_gen_encode(want);
        const Layout l = layout(want, bytes.size());
        ASSERT_EQ(get_i32(bytes, l.num_grasps), static_cast<int32_t>(want.grasps.size()));  // the test's own map
        ASSERT_EQ(get_i32(bytes, l.no_grasp_reason), static_cast<int32_t>(want.no_grasp_reason.size() + 1));
        ASSERT_EQ(get_i32(bytes, l.num_warnings), static_cast<int32_t>(want.warnings.size()));
        const Decoded got = decode(bytes);
        ASSERT_TRUE(got.d.ok) << got.d.error;
        EXPECT_TRUE(got.d.have_request_id);
        EXPECT_TRUE(got.d.error.empty());
        expect_same(got.r, want);
        EXPECT_EQ(lcm_gen_encode(got.r), bytes);
        EXPECT_LE(got.allocated, 3 * bytes.size() + 1024);
    }
}

TEST(ResponseDecode, EveryTruncationIsRefused) {
    for (const GraspResponse &want : samples()) {
        const auto bytes = lcm_gen_encode(want);
        for (std::size_t n = 0; n < bytes.size(); ++n) {
            const Decoded got = decode(std::vector<uint8_t>(bytes.begin(), bytes.begin() + n));
            ASSERT_FALSE(got.d.ok) << n << " of " << bytes.size();
            ASSERT_FALSE(got.d.error.empty()) << n;
            ASSERT_EQ(got.d.have_request_id, n >= 16) << n;
            if (n >= 16) {
                ASSERT_EQ(got.r.request_id, want.request_id) << n;
            }
            ASSERT_LE(got.allocated, 3 * n + 1024) << n;
        }
    }
}

TEST(ResponseDecode, NothingAtAllIsRefused) {
    GraspResponse r;
    r.client_id = "left over";
    const auto d = fcgmsg::decode_grasp_response(nullptr, 100, &r);
    EXPECT_FALSE(d.ok);
    EXPECT_FALSE(d.have_request_id);
    EXPECT_NE(d.error.find("too short"), std::string::npos) << d.error;
    EXPECT_EQ(r.client_id, "");  // *out is reset
}

TEST(ResponseDecode, TrailingBytesAreRefused) {
    const GraspResponse want = samples()[2];
    auto bytes = lcm_gen_encode(want);
    bytes.push_back(0);
    const Decoded got = decode(bytes);
    EXPECT_FALSE(got.d.ok);
    EXPECT_TRUE(got.d.have_request_id);
    EXPECT_NE(got.d.error.find("1 bytes left over"), std::string::npos) << got.d.error;
}

TEST(ResponseDecode, OtherFingerprintsAreRefused) {
    std::vector<std::vector<uint8_t>> others;
    {
        fcgmsg_grasp_request_t q;
        std::memset(&q, 0, sizeof q);
        q.client_id = q.reply_channel = q.mesh_path = const_cast<char *>("");
        std::vector<uint8_t> b(static_cast<std::size_t>(fcgmsg_grasp_request_t_encoded_size(&q)));
        fcgmsg_grasp_request_t_encode(b.data(), 0, static_cast<int>(b.size()), &q);
        others.push_back(b);
    }
    {
        fcgmsg_daemon_status_t s;
        std::memset(&s, 0, sizeof s);
        s.daemon_id = s.version = const_cast<char *>("x");
        std::vector<uint8_t> b(static_cast<std::size_t>(fcgmsg_daemon_status_t_encoded_size(&s)));
        fcgmsg_daemon_status_t_encode(b.data(), 0, static_cast<int>(b.size()), &s);
        others.push_back(b);
    }
    for (int bit = 0; bit < 64; bit += 9) {
        auto b = lcm_gen_encode(samples()[1]);
        b[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
        others.push_back(b);
    }
    for (const auto &b : others) {
        const Decoded got = decode(b);
        EXPECT_FALSE(got.d.ok);
        EXPECT_FALSE(got.d.have_request_id);
        EXPECT_NE(got.d.error.find("is not fcgmsg.grasp_response_t's"), std::string::npos) << got.d.error;
    }
}

TEST(ResponseDecode, AbsurdGraspCountsAreRefusedBeforeAllocating) {
    for (const GraspResponse &want : samples()) {
        const auto bytes = lcm_gen_encode(want);
        const Layout l = layout(want, bytes.size());
        const int32_t n = static_cast<int32_t>(want.grasps.size());
        for (int32_t count : {INT32_MAX, INT32_MIN, -1, n + 1000, 1 << 24, INT32_MAX / 401}) {
            auto b = bytes;
            put_i32(b, l.num_grasps, count);
            const Decoded got = decode(b);
            EXPECT_FALSE(got.d.ok) << count;
            EXPECT_NE(got.d.error.find("num_grasps " + std::to_string(count) + " does not fit"), std::string::npos)
                << got.d.error;
            EXPECT_LE(got.allocated, 3 * b.size() + 1024) << count;
        }
        // One grasp more (may fit where long strings follow: then what follows
        // is read as a grasp and the rest does not add up), one fewer (the last
        // grasp's bytes are read as the fields after it).
        for (int32_t count : {n + 1, n - 1}) {
            if (count < 0) continue;
            auto b = bytes;
            put_i32(b, l.num_grasps, count);
            const Decoded got = decode(b);
            EXPECT_FALSE(got.d.ok) << count;
            EXPECT_LE(got.allocated, 3 * b.size() + 1024) << count;
        }
    }
}

TEST(ResponseDecode, AbsurdWarningCountsAreRefusedBeforeAllocating) {
    for (const GraspResponse &want : samples()) {
        const auto bytes = lcm_gen_encode(want);
        const Layout l = layout(want, bytes.size());
        const int32_t n = static_cast<int32_t>(want.warnings.size());
        ASSERT_EQ(get_i32(bytes, l.num_warnings), n);  // the test's own map
        // Negative, or beyond what the bytes left could hold at 5 bytes a
        // string: refused as such; a count that could fit is refused when
        // the strings run out.
        const uint64_t left = bytes.size() - (l.num_warnings + 4);
        for (int32_t count : {INT32_MAX, INT32_MIN, -1, n + 1000, 1 << 24, INT32_MAX / 5}) {
            auto b = bytes;
            put_i32(b, l.num_warnings, count);
            const Decoded got = decode(b);
            EXPECT_FALSE(got.d.ok) << count;
            const bool cannot_fit = count < 0 || uint64_t(count) * 5 > left;
            EXPECT_NE(got.d.error.find(cannot_fit ? "num_warnings " + std::to_string(count) + " does not fit"
                                                  : std::string("at warnings")),
                      std::string::npos)
                << got.d.error;
            EXPECT_LE(got.allocated, 3 * b.size() + 1024) << count;
        }
        // One more (the message ends first) and one fewer (bytes left over).
        for (int32_t count : {n + 1, n - 1}) {
            if (count < 0) continue;
            auto b = bytes;
            put_i32(b, l.num_warnings, count);
            const Decoded got = decode(b);
            EXPECT_FALSE(got.d.ok) << count;
            EXPECT_NE(got.d.error.find(count > n ? "warnings" : "left over"), std::string::npos) << got.d.error;
        }
    }
}

TEST(ResponseDecode, BadStringsAreRefused) {
    const GraspResponse want = sample(2, "client", "daemon", "message", "reason", 5, {"warned", "again"});
    const auto bytes = lcm_gen_encode(want);
    const Layout l = layout(want, bytes.size());
    struct Field {
        const char *name;
        std::size_t at;
    };
    for (const Field f : {Field{"client_id", l.client_id}, Field{"daemon_id", l.daemon_id},
                          Field{"status_message", l.status_message}, Field{"no_grasp_reason", l.no_grasp_reason},
                          Field{"warnings", l.first_warning}}) {
        SCOPED_TRACE(f.name);
        const int32_t len = get_i32(bytes, f.at);
        ASSERT_GE(len, 2);  // the test's own map: a non-empty string there
        ASSERT_EQ(bytes[f.at + 4 + len - 1], 0);
        std::vector<std::vector<uint8_t>> bad;
        auto b = bytes;
        b[f.at + 4 + len - 1] = 'x';  // no terminator
        bad.push_back(b);
        b = bytes;
        b[f.at + 4 + 1] = 0;  // a NUL inside
        bad.push_back(b);
        for (int32_t wrong : {0, -1, INT32_MIN, INT32_MAX, len + 1, len - 1,
                              static_cast<int32_t>(bytes.size() - f.at - 4 + 1)}) {
            b = bytes;
            put_i32(b, f.at, wrong);
            bad.push_back(b);
        }
        for (const auto &m : bad) {
            const Decoded got = decode(m);
            EXPECT_FALSE(got.d.ok);
            EXPECT_TRUE(got.d.have_request_id);
            EXPECT_NE(got.d.error.find(std::string(" at ") + f.name), std::string::npos) << got.d.error;
            EXPECT_LE(got.allocated, 3 * m.size() + 1024);
        }
    }
}

// Random damage to valid messages: never a crash or a read outside the
// buffer (ASan), never more than a small multiple of the size allocated, and
// whatever decodes is exactly what the bytes say: lcm-gen re-encodes it to
// the same bytes. One byte may differ, explained: a search_complete byte
// other than 0 and 1 reads as true and is encoded as 1.
TEST(ResponseDecode, RandomMutations) {
    const auto all = samples();
    std::mt19937 rng(20261215);
    int ok = 0, refused = 0, normalised = 0;
    for (int i = 0; i < 24000; ++i) {
        const GraspResponse &base = all[1 + i % 3];
        auto m = lcm_gen_encode(base);
        const Layout l = layout(base, m.size());
        switch (rng() % 6) {
            case 0:  // a few bytes anywhere but the fingerprint
            case 1:
                for (int f = 1 + static_cast<int>(rng() % 4); f > 0; --f)
                    m[8 + rng() % (m.size() - 8)] = static_cast<uint8_t>(rng());
                break;
            case 2: {  // a length or count set to something odd
                const std::size_t at[] = {l.client_id,       l.daemon_id,    l.status_message,
                                          l.num_grasps,      l.no_grasp_reason, l.num_warnings,
                                          l.first_warning};
                const std::size_t where = at[rng() % 7];
                const int32_t odd[] = {0, 1, -1, 2, INT32_MAX, INT32_MIN, static_cast<int32_t>(rng() % 4096),
                                       get_i32(m, where) + static_cast<int32_t>(rng() % 5) - 2};
                put_i32(m, where, odd[rng() % 8]);
                break;
            }
            case 3:  // cut short
                m.resize(rng() % m.size());
                break;
            case 4: {  // bytes inserted or removed in the middle
                const std::size_t at = 8 + rng() % (m.size() - 8);
                const std::size_t n = 1 + rng() % 8;
                if (rng() % 2) m.insert(m.begin() + at, n, static_cast<uint8_t>(rng() % 2 ? 0 : rng()));
                else m.erase(m.begin() + at, m.begin() + std::min(m.size(), at + n));
                break;
            }
            case 5:  // the boolean and the bytes around it
                m[l.search_complete + rng() % 3 - 1] = static_cast<uint8_t>(rng());
                break;
        }
        const Decoded got = decode(m);
        ASSERT_LE(got.allocated, 3 * m.size() + 1024) << i;
        if (!got.d.ok) {
            ASSERT_FALSE(got.d.error.empty());
            ++refused;
            continue;
        }
        ++ok;
        auto expected = m;
        const std::size_t at = layout(got.r, m.size()).search_complete;
        if (expected[at] > 1) {
            expected[at] = 1;
            ++normalised;
        }
        ASSERT_EQ(lcm_gen_encode(got.r), expected) << "mutation " << i;
    }
    std::printf("mutations: %d decoded (%d with search_complete > 1), %d refused\n", ok, normalised, refused);
    // Both outcomes are exercised, so neither check above is idle.
    EXPECT_GT(ok, 2000);
    EXPECT_GT(refused, 2000);
    EXPECT_GT(normalised, 100);
}

}  // namespace
