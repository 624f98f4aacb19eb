#include "test_support.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fcg::test {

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
