// fcgd's own decoder of grasp_request_t against lcm-gen's encoder (every
// field), and against mutations of a valid message: it never reads outside
// the buffer (ASan builds check) and classifies every message.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "fcgmsg_grasp_request_t.h"
#include "request.h"

namespace {

std::vector<uint8_t> encode(fcgmsg_grasp_request_t &m) {
    std::vector<uint8_t> out(static_cast<std::size_t>(fcgmsg_grasp_request_t_encoded_size(&m)));
    fcgmsg_grasp_request_t_encode(out.data(), 0, static_cast<int>(out.size()), &m);
    return out;
}

struct Sample {
    double v[5][3] = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {-1, -2, -3}, {0.5, 1e-300, -1e300}};
    int32_t t[2][3] = {{0, 1, 2}, {4, 3, -7}};
    double *vr[5];
    int32_t *tr[2];
    fcgmsg_grasp_request_t m{};
    Sample() {
        for (int i = 0; i < 5; ++i) vr[i] = v[i];
        for (int i = 0; i < 2; ++i) tr[i] = t[i];
        m.request_id = -1234567890123LL;
        m.utime = 42;
        m.client_id = const_cast<char *>("client \xc3\xa9");
        m.reply_channel = const_cast<char *>("REPLY");
        m.mesh_path = const_cast<char *>("");
        m.num_vertices = 5;
        m.vertices = vr;
        m.num_triangles = 2;
        m.triangles = tr;
        m.mu = 0.375;
        m.max_grasps = 7;
        m.grasp_types = 5;
        m.edge_margin = -2.5;
        m.has_center_of_mass = 1;
        m.center_of_mass[0] = 0.1;
        m.center_of_mass[1] = 0.2;
        m.center_of_mass[2] = 0.3;
        m.time_budget_s = 1.5;
        m.max_face_sets = 1LL << 40;
    }
};

TEST(RequestDecode, EveryFieldAsLcmGenEncodedIt) {
    Sample s;
    const auto bytes = encode(s.m);
    fcgd::Request r;
    const auto d = fcgd::decode_request(bytes.data(), bytes.size(), &r);
    ASSERT_EQ(d.kind, fcgd::DecodeResult::kOk) << d.error;
    EXPECT_EQ(r.request_id, s.m.request_id);
    EXPECT_EQ(r.utime, 42);
    EXPECT_EQ(r.client_id, s.m.client_id);
    EXPECT_EQ(r.reply_channel, "REPLY");
    EXPECT_EQ(r.mesh_path, "");
    ASSERT_EQ(r.vertices.size(), 15u);
    for (int i = 0; i < 15; ++i) EXPECT_EQ(r.vertices[i], s.v[i / 3][i % 3]);
    ASSERT_EQ(r.triangles.size(), 6u);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(r.triangles[i], s.t[i / 3][i % 3]);
    EXPECT_EQ(r.mu, 0.375);
    EXPECT_EQ(r.max_grasps, 7);
    EXPECT_EQ(r.grasp_types, 5);
    EXPECT_EQ(r.edge_margin, -2.5);
    EXPECT_TRUE(r.has_center_of_mass);
    EXPECT_EQ(r.center_of_mass[2], 0.3);
    EXPECT_EQ(r.time_budget_s, 1.5);
    EXPECT_EQ(r.max_face_sets, 1LL << 40);
}

TEST(RequestDecode, EveryTruncationIsClassifiedAndNoneReadsPastTheEnd) {
    Sample s;
    const auto bytes = encode(s.m);
    for (std::size_t n = 0; n < bytes.size(); ++n) {
        // A copy of exactly n bytes, so ASan sees any read past it.
        std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + n);
        fcgd::Request r;
        const auto d = fcgd::decode_request(cut.data(), cut.size(), &r);
        EXPECT_EQ(d.kind, n < 16 ? fcgd::DecodeResult::kUndecodable : fcgd::DecodeResult::kMalformed) << n;
        EXPECT_FALSE(d.error.empty());
        if (n >= 16) {
            EXPECT_EQ(r.request_id, s.m.request_id);
        }
    }
}

TEST(RequestDecode, RandomMutationsNeverCrash) {
    Sample s;
    const auto bytes = encode(s.m);
    std::mt19937 rng(7);
    int ok = 0, malformed = 0;
    for (int i = 0; i < 20000; ++i) {
        auto m = bytes;
        const int flips = 1 + static_cast<int>(rng() % 4);
        for (int f = 0; f < flips; ++f) m[8 + rng() % (m.size() - 8)] = static_cast<uint8_t>(rng());
        if (rng() % 4 == 0) m.resize(rng() % m.size());
        fcgd::Request r;
        const auto d = fcgd::decode_request(m.data(), m.size(), &r);
        if (d.kind == fcgd::DecodeResult::kOk) {
            ++ok;
            EXPECT_EQ(r.vertices.size() % 3, 0u);
            EXPECT_EQ(r.triangles.size() % 3, 0u);
        } else if (d.kind == fcgd::DecodeResult::kMalformed) {
            ++malformed;
        }
    }
    EXPECT_GT(ok, 0);
    EXPECT_GT(malformed, 0);
}

}  // namespace
