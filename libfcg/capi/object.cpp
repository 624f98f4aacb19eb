#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>

#include "capi/capi_common.h"
#include "capi/object_handle.h"
#include "fcg/object.h"
#include "mesh/assimp_reader.h"

using fcg::capi::guarded;
using fcg::capi::require;

namespace {

struct LoadSettings {
    fcg::polyhedron::BuildOptions build;
    fcg::mesh::ReadOptions read;
};

LoadSettings read_options(const fcg_load_options *in) {
    fcg_load_options o;
    fcg_load_options_init(&o, sizeof o);
    if (in) {
        fcg::capi::check_struct_size(in, "fcg_load_options");
        FCG_COPY_FIELD(o, in, bodies);
        FCG_COPY_FIELD(o, in, weld_tolerance);
        FCG_COPY_FIELD(o, in, coplanar_angle_rad);
        FCG_COPY_FIELD(o, in, coplanar_distance);
        FCG_COPY_FIELD(o, in, flags);
    }
    if (o.flags & ~(FCG_LOAD_ALLOW_RISKY_FORMATS | FCG_LOAD_FIT_FACE_PLANES))
        fcg::fail(FCG_E_INVALID_ARGUMENT, "fcg_load_options.flags has unknown bits set (got " +
                                              std::to_string(o.flags) +
                                              "; known: FCG_LOAD_ALLOW_RISKY_FORMATS = 1, FCG_LOAD_FIT_FACE_PLANES = 2)");
    fcg::polyhedron::BuildOptions b;
    if (o.bodies == FCG_BODIES_LARGEST) b.bodies = fcg::mesh::BodiesPolicy::kKeepLargest;
    else if (o.bodies == FCG_BODIES_REJECT) b.bodies = fcg::mesh::BodiesPolicy::kReject;
    else fcg::fail(FCG_E_INVALID_ARGUMENT, "fcg_load_options.bodies is " + std::to_string(o.bodies) +
                                               ": use FCG_BODIES_LARGEST or FCG_BODIES_REJECT");
    b.weld_tolerance = o.weld_tolerance;
    b.coplanar_angle_rad = o.coplanar_angle_rad;
    b.coplanar_distance = o.coplanar_distance;
    b.fit_planes = (o.flags & FCG_LOAD_FIT_FACE_PLANES) != 0;
    fcg::mesh::ReadOptions r;
    r.allow_risky_formats = (o.flags & FCG_LOAD_ALLOW_RISKY_FORMATS) != 0;
    return {b, r};
}

fcg_status build(fcg_object **out, const fcg::mesh::TriangleMesh &mesh, const fcg::polyhedron::BuildOptions &b) {
    auto *obj = new fcg_object{fcg::polyhedron::build_polyhedron(mesh, b), {}};
    *out = obj;
    return FCG_OK;
}

const fcg::polyhedron::Face &face_at(const fcg_object *obj, size_t face) {
    if (face >= obj->poly.faces.size())
        fcg::fail(FCG_E_OUT_OF_RANGE, "face " + std::to_string(face) + " does not exist: the object has " +
                                          std::to_string(obj->poly.faces.size()) + " faces");
    return obj->poly.faces[face];
}

// Copy a point loop into a caller's buffer, or report the size it needs.
fcg_status copy_points(double *out_points, size_t *out_count, size_t capacity,
                       const fcg::polyhedron::Polygon3 &loop) {
    *out_count = loop.size();
    if (!out_points || capacity < loop.size())
        fcg::fail(FCG_E_BUFFER_TOO_SMALL, "the buffer holds " + std::to_string(out_points ? capacity : 0) +
                                              " points; this one needs " + std::to_string(loop.size()));
    for (size_t i = 0; i < loop.size(); ++i)
        for (int k = 0; k < 3; ++k) out_points[3 * i + k] = loop[i][k];
    return FCG_OK;
}

}  // namespace

extern "C" {

FCG_API fcg_status fcg_load_options_init(fcg_load_options *opts, size_t struct_size) {
    return guarded(nullptr, [&] {
        fcg_load_options d{};
        d.bodies = FCG_BODIES_LARGEST;
        d.weld_tolerance = 1e-9;
        d.coplanar_angle_rad = 1e-3;
        d.coplanar_distance = 1e-6;
        d.flags = 0;
        fcg::capi::init_options(opts, struct_size, d, "fcg_load_options_init");
        return FCG_OK;
    });
}

FCG_API fcg_status fcg_object_load_file(fcg_object **out, const char *path, const fcg_load_options *opts) {
    if (out) *out = nullptr;
    return guarded(nullptr, [&] {
        require(out != nullptr, "fcg_object_load_file: out is NULL");
        require(path != nullptr, "fcg_object_load_file: path is NULL");
        const auto s = read_options(opts);
        return build(out, fcg::mesh::read_mesh_file(path, s.read), s.build);
    });
}

FCG_API fcg_status fcg_object_load_memory(fcg_object **out, const void *data, size_t size, const char *format_hint,
                                          const fcg_load_options *opts) {
    if (out) *out = nullptr;
    return guarded(nullptr, [&] {
        require(out != nullptr, "fcg_object_load_memory: out is NULL");
        require(data != nullptr || size == 0, "fcg_object_load_memory: data is NULL");
        require(!format_hint || std::strlen(format_hint) < 16,
                "fcg_object_load_memory: format_hint must be a file extension such as \"stl\"");
        const auto s = read_options(opts);
        return build(out, fcg::mesh::read_mesh_memory(data, size, format_hint ? format_hint : "", s.read), s.build);
    });
}

FCG_API fcg_status fcg_object_create(fcg_object **out, const double *vertices, size_t num_vertices,
                                     const uint32_t *triangles, size_t num_triangles, const fcg_load_options *opts) {
    if (out) *out = nullptr;
    return guarded(nullptr, [&] {
        require(out != nullptr, "fcg_object_create: out is NULL");
        require(vertices != nullptr || num_vertices == 0, "fcg_object_create: vertices is NULL");
        require(triangles != nullptr || num_triangles == 0, "fcg_object_create: triangles is NULL");
        require(num_vertices <= 0xFFFFFFFFull, "fcg_object_create: more than 2^32 vertices");
        require(num_triangles <= (size_t{1} << 31), "fcg_object_create: more than 2^31 triangles");
        const auto b = read_options(opts).build;
        fcg::mesh::TriangleMesh m;
        m.vertices.reserve(num_vertices);
        for (size_t i = 0; i < num_vertices; ++i)
            m.vertices.emplace_back(vertices[3 * i], vertices[3 * i + 1], vertices[3 * i + 2]);
        m.triangles.reserve(num_triangles);
        for (size_t t = 0; t < num_triangles; ++t)
            m.triangles.push_back({triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]});
        return build(out, m, b);
    });
}

FCG_API void fcg_object_destroy(fcg_object *obj) { delete obj; }

FCG_API const char *fcg_object_last_error(const fcg_object *obj) { return obj ? obj->errors.get() : ""; }

#define FCG_OBJ_CALL(fn, obj, ...) FCG_HANDLE_CALL(fn, obj, "obj", __VA_ARGS__)

FCG_API fcg_status fcg_object_report(fcg_mesh_report *out, const fcg_object *obj) {
    return FCG_OBJ_CALL("fcg_object_report", obj, {
        require(out != nullptr, "fcg_object_report: out is NULL");
        const auto &r = obj->poly.report;
        fcg_mesh_report full{};
        full.struct_size = sizeof full;
        full.bodies_found = static_cast<uint32_t>(r.repair.bodies_found);
        full.input_vertices = r.input_vertices;
        full.input_triangles = r.input_triangles;
        full.vertices = r.vertices;
        full.triangles = r.triangles;
        full.degenerate_triangles = r.repair.degenerate_triangles;
        full.reoriented_triangles = r.repair.reoriented_triangles;
        full.dropped_triangles = r.repair.dropped_triangles;
        full.inside_out = r.repair.inside_out ? 1 : 0;
        full.bodies_dropped = static_cast<uint32_t>(r.repair.bodies_dropped);
        full.faces = obj->poly.faces.size();
        full.convex_pieces = r.convex_pieces;
        fcg::capi::copy_out(out, full);
    });
}

FCG_API fcg_status fcg_object_warning_count(size_t *out, const fcg_object *obj) {
    return FCG_OBJ_CALL("fcg_object_warning_count", obj, {
        require(out != nullptr, "fcg_object_warning_count: out is NULL");
        *out = obj->poly.warnings.size();
    });
}

FCG_API fcg_status fcg_object_warning(const char **out, const fcg_object *obj, size_t index) {
    return FCG_OBJ_CALL("fcg_object_warning", obj, {
        require(out != nullptr, "fcg_object_warning: out is NULL");
        if (index >= obj->poly.warnings.size())
            fcg::fail(FCG_E_OUT_OF_RANGE, "warning " + std::to_string(index) + " does not exist: there are " +
                                              std::to_string(obj->poly.warnings.size()));
        *out = obj->poly.warnings[index].c_str();
    });
}

FCG_API fcg_status fcg_object_volume(double *out, const fcg_object *obj) {
    return FCG_OBJ_CALL("fcg_object_volume", obj, {
        require(out != nullptr, "fcg_object_volume: out is NULL");
        *out = obj->poly.volume;
    });
}

FCG_API fcg_status fcg_object_center_of_mass(double out[3], const fcg_object *obj) {
    return FCG_OBJ_CALL("fcg_object_center_of_mass", obj, {
        require(out != nullptr, "fcg_object_center_of_mass: out is NULL");
        for (int k = 0; k < 3; ++k) out[k] = obj->poly.center_of_mass[k];
    });
}

FCG_API fcg_status fcg_object_bounds(double out_min[3], double out_max[3], const fcg_object *obj) {
    return FCG_OBJ_CALL("fcg_object_bounds", obj, {
        require(out_min != nullptr && out_max != nullptr, "fcg_object_bounds: out_min or out_max is NULL");
        for (int k = 0; k < 3; ++k) {
            out_min[k] = obj->poly.bounds_min[k];
            out_max[k] = obj->poly.bounds_max[k];
        }
    });
}

FCG_API fcg_status fcg_object_face_count(size_t *out, const fcg_object *obj) {
    return FCG_OBJ_CALL("fcg_object_face_count", obj, {
        require(out != nullptr, "fcg_object_face_count: out is NULL");
        *out = obj->poly.faces.size();
    });
}

FCG_API fcg_status fcg_object_face_normal(double out[3], const fcg_object *obj, size_t face) {
    return FCG_OBJ_CALL("fcg_object_face_normal", obj, {
        require(out != nullptr, "fcg_object_face_normal: out is NULL");
        const auto &f = face_at(obj, face);
        for (int k = 0; k < 3; ++k) out[k] = f.normal[k];
    });
}

FCG_API fcg_status fcg_object_face_area(double *out, const fcg_object *obj, size_t face) {
    return FCG_OBJ_CALL("fcg_object_face_area", obj, {
        require(out != nullptr, "fcg_object_face_area: out is NULL");
        *out = face_at(obj, face).area;
    });
}

FCG_API fcg_status fcg_object_face_loop_count(size_t *out, const fcg_object *obj, size_t face) {
    return FCG_OBJ_CALL("fcg_object_face_loop_count", obj, {
        require(out != nullptr, "fcg_object_face_loop_count: out is NULL");
        *out = face_at(obj, face).loops.size();
    });
}

FCG_API fcg_status fcg_object_face_loop(double *out_points, size_t *out_count, const fcg_object *obj, size_t face,
                                        size_t loop, size_t capacity) {
    return FCG_OBJ_CALL("fcg_object_face_loop", obj, {
        require(out_count != nullptr, "fcg_object_face_loop: out_count is NULL");
        const auto &f = face_at(obj, face);
        if (loop >= f.loops.size())
            fcg::fail(FCG_E_OUT_OF_RANGE, "loop " + std::to_string(loop) + " does not exist: face " +
                                              std::to_string(face) + " has " + std::to_string(f.loops.size()));
        return copy_points(out_points, out_count, capacity, f.loops[loop]);
    });
}

FCG_API fcg_status fcg_object_face_piece_count(size_t *out, const fcg_object *obj, size_t face) {
    return FCG_OBJ_CALL("fcg_object_face_piece_count", obj, {
        require(out != nullptr, "fcg_object_face_piece_count: out is NULL");
        *out = face_at(obj, face).pieces.size();
    });
}

FCG_API fcg_status fcg_object_face_piece(double *out_points, size_t *out_count, const fcg_object *obj, size_t face,
                                         size_t piece, size_t capacity) {
    return FCG_OBJ_CALL("fcg_object_face_piece", obj, {
        require(out_count != nullptr, "fcg_object_face_piece: out_count is NULL");
        const auto &f = face_at(obj, face);
        if (piece >= f.pieces.size())
            fcg::fail(FCG_E_OUT_OF_RANGE, "piece " + std::to_string(piece) + " does not exist: face " +
                                              std::to_string(face) + " has " + std::to_string(f.pieces.size()));
        return copy_points(out_points, out_count, capacity, f.pieces[piece]);
    });
}

FCG_API fcg_status fcg_object_face_triangles(uint32_t *out_ids, size_t *out_count, const fcg_object *obj,
                                             size_t face, size_t capacity) {
    return FCG_OBJ_CALL("fcg_object_face_triangles", obj, {
        require(out_count != nullptr, "fcg_object_face_triangles: out_count is NULL");
        const auto &ids = face_at(obj, face).triangle_ids;
        *out_count = ids.size();
        if (!out_ids || capacity < ids.size())
            fcg::fail(FCG_E_BUFFER_TOO_SMALL, "the buffer holds " + std::to_string(out_ids ? capacity : 0) +
                                                  " ids; this face has " + std::to_string(ids.size()));
        std::copy(ids.begin(), ids.end(), out_ids);
    });
}

FCG_API fcg_status fcg_object_mesh_vertices(double *out_points, size_t *out_count, const fcg_object *obj,
                                            size_t capacity) {
    return FCG_OBJ_CALL("fcg_object_mesh_vertices", obj, {
        require(out_count != nullptr, "fcg_object_mesh_vertices: out_count is NULL");
        const auto &v = obj->poly.vertices;
        return copy_points(out_points, out_count, capacity, fcg::polyhedron::Polygon3(v.begin(), v.end()));
    });
}

FCG_API fcg_status fcg_object_mesh_triangles(uint32_t *out_indices, size_t *out_count, const fcg_object *obj,
                                             size_t capacity) {
    return FCG_OBJ_CALL("fcg_object_mesh_triangles", obj, {
        require(out_count != nullptr, "fcg_object_mesh_triangles: out_count is NULL");
        const auto &t = obj->poly.triangles;
        *out_count = t.size();
        if (!out_indices || capacity < t.size())
            fcg::fail(FCG_E_BUFFER_TOO_SMALL, "the buffer holds " + std::to_string(out_indices ? capacity : 0) +
                                                  " triangles; this mesh has " + std::to_string(t.size()));
        for (size_t i = 0; i < t.size(); ++i)
            for (int k = 0; k < 3; ++k) out_indices[3 * i + k] = t[i][k];
    });
}

}  // extern "C"
