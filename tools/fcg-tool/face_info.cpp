#include "face_info.h"

namespace fcg::tool {
namespace {

std::vector<double> fetch_points(fcg_status (*get)(double *, size_t *, const fcg_object *, size_t, size_t, size_t),
                                 const fcg_object *obj, size_t face, size_t which) {
    size_t n = 0;
    get(nullptr, &n, obj, face, which, 0);  // asks for the size
    std::vector<double> pts(3 * n);
    get(pts.data(), &n, obj, face, which, n);
    return pts;
}

}  // namespace

FaceInfo face_info(const fcg_object *obj, size_t f) {
    FaceInfo info{};
    fcg_object_face_normal(info.normal, obj, f);
    fcg_object_face_area(&info.area, obj, f);
    size_t loops = 0, pieces = 0, ntri = 0;
    fcg_object_face_loop_count(&loops, obj, f);
    for (size_t l = 0; l < loops; ++l) info.loops.push_back(fetch_points(fcg_object_face_loop, obj, f, l));
    fcg_object_face_piece_count(&pieces, obj, f);
    for (size_t p = 0; p < pieces; ++p) info.pieces.push_back(fetch_points(fcg_object_face_piece, obj, f, p));
    fcg_object_face_triangles(nullptr, &ntri, obj, f, 0);
    info.triangles.resize(ntri);
    fcg_object_face_triangles(info.triangles.data(), &ntri, obj, f, ntri);
    return info;
}

}  // namespace fcg::tool
