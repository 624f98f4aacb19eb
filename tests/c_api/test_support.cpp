#include "test_support.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fcg::test {

std::vector<fcg_grasp> grasps_of(const fcg_plan_result *r) {
    size_t n = 0;
    fcg_plan_result_grasp_count(&n, r);
    std::vector<fcg_grasp> out(n);
    for (size_t i = 0; i < n; ++i) {
        std::memset(&out[i], 0, sizeof out[i]);
        out[i].struct_size = sizeof out[i];
        fcg_plan_result_grasp(&out[i], r, i);
    }
    return out;
}

void expect_same_grasps(const std::vector<fcg_grasp> &got, const std::vector<fcg_grasp> &want) {
    ASSERT_EQ(got.size(), want.size()) << fcg_last_error();
    for (size_t i = 0; i < got.size(); ++i) EXPECT_EQ(std::memcmp(&got[i], &want[i], sizeof got[i]), 0) << i;
}

fcg_object *from_mesh(const fcg::shapes::Mesh &m, fcg_status *status, const fcg_load_options *opts) {
    std::vector<double> v;
    std::vector<uint32_t> t;
    for (const auto &p : m.vertices) v.insert(v.end(), p.begin(), p.end());
    for (const auto &tri : m.triangles) t.insert(t.end(), tri.begin(), tri.end());
    fcg_object *obj = nullptr;
    const fcg_status st = fcg_object_create(&obj, v.data(), m.vertices.size(), t.data(), m.triangles.size(), opts);
    if (status) *status = st;
    return obj;
}

TempDir::TempDir() {
    char tmpl[] = "/tmp/fcg-test-XXXXXX";
    const char *d = mkdtemp(tmpl);
    dir_ = d ? d : "/tmp";
}

TempDir::~TempDir() {
    std::error_code ec;
    if (dir_ != "/tmp") std::filesystem::remove_all(dir_, ec);
}

std::string TempDir::write(const std::string &name, const std::string &content) const {
    const std::string p = path(name);
    std::ofstream(p, std::ios::binary) << content;
    return p;
}

FaceData face_data(const fcg_object *obj, size_t f) {
    FaceData d{};
    fcg_object_face_normal(d.normal, obj, f);
    fcg_object_face_area(&d.area, obj, f);
    size_t nl = 0, np = 0, n = 0;
    fcg_object_face_loop_count(&nl, obj, f);
    for (size_t l = 0; l < nl; ++l) {
        fcg_object_face_loop(nullptr, &n, obj, f, l, 0);
        std::vector<double> pts(3 * n);
        fcg_object_face_loop(pts.data(), &n, obj, f, l, n);
        d.loops.push_back(pts);
    }
    fcg_object_face_piece_count(&np, obj, f);
    for (size_t p = 0; p < np; ++p) {
        fcg_object_face_piece(nullptr, &n, obj, f, p, 0);
        std::vector<double> pts(3 * n);
        fcg_object_face_piece(pts.data(), &n, obj, f, p, n);
        d.pieces.push_back(pts);
    }
    return d;
}

}  // namespace fcg::test
