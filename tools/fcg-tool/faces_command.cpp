// fcg-tool faces: what libfcg made of a mesh, as a summary and a face table.
#include <cstdio>
#include <string>
#include <vector>

#include <fcg/fcg.h>

#include "commands.h"
#include "face_info.h"
#include "json_writer.h"
#include "load_args.h"
#include "object_source.h"
#include "output_file.h"
#include "plan_args.h"
#include "svg_writer.h"
#include "utf8.h"

namespace fcg::tool {
namespace {

void points_json(JsonWriter &j, const std::vector<double> &pts) {
    j.begin_array();
    for (size_t i = 0; i + 2 < pts.size(); i += 3) j.vec3(&pts[i]);
    j.end_array();
}

// The object-level figures both outputs print.
struct Summary {
    fcg_mesh_report rep{};
    double volume = 0, com[3] = {0, 0, 0}, lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    size_t nf = 0;
};

Summary summary(const fcg_object *obj) {
    Summary m;
    m.rep.struct_size = sizeof m.rep;
    fcg_object_report(&m.rep, obj);
    fcg_object_volume(&m.volume, obj);
    fcg_object_center_of_mass(m.com, obj);
    fcg_object_bounds(m.lo, m.hi, obj);
    fcg_object_face_count(&m.nf, obj);
    return m;
}

void print_json(const ObjectSource &src, const fcg_load_options &load) {
    const fcg_object *obj = src.object;
    const Summary m = summary(obj);
    const auto &rep = m.rep;
    const double volume = m.volume, *com = m.com, *lo = m.lo, *hi = m.hi;
    const size_t nf = m.nf;

    JsonWriter j;
    j.begin_object();
    j.key("fcg_version").value(fcg_version_string());
    j.key("mesh").value(src.name);
    j.key("load");
    write_load_object(j, load);
    j.key("triangles").value(static_cast<uint64_t>(rep.input_triangles));
    j.key("faces").value(static_cast<uint64_t>(nf));
    j.key("volume").value(volume);
    j.key("center_of_mass").vec3(com);
    j.key("bounds").begin_array().vec3(lo).vec3(hi).end_array();
    j.key("warnings").begin_array();
    for (const auto &w : object_warnings(obj)) j.value(w);
    j.end_array();
    j.key("report").begin_object();
    j.key("input_vertices").value(static_cast<uint64_t>(rep.input_vertices));
    j.key("input_triangles").value(static_cast<uint64_t>(rep.input_triangles));
    j.key("vertices").value(static_cast<uint64_t>(rep.vertices));
    j.key("triangles").value(static_cast<uint64_t>(rep.triangles));
    j.key("degenerate_triangles").value(static_cast<uint64_t>(rep.degenerate_triangles));
    j.key("reoriented_triangles").value(static_cast<uint64_t>(rep.reoriented_triangles));
    j.key("inside_out").value(rep.inside_out != 0);
    j.key("bodies_found").value(static_cast<uint64_t>(rep.bodies_found));
    j.key("bodies_dropped").value(static_cast<uint64_t>(rep.bodies_dropped));
    j.key("dropped_triangles").value(static_cast<uint64_t>(rep.dropped_triangles));
    j.key("convex_pieces").value(static_cast<uint64_t>(rep.convex_pieces));
    j.end_object();
    j.key("face_table").begin_array();
    for (size_t f = 0; f < nf; ++f) {
        const FaceInfo info = face_info(obj, f);
        j.begin_object();
        j.key("id").value(static_cast<uint64_t>(f));
        j.key("area").value(info.area);
        j.key("normal").vec3(info.normal);
        j.key("polygon");
        points_json(j, info.loops[0]);
        j.key("holes").begin_array();
        for (size_t l = 1; l < info.loops.size(); ++l) points_json(j, info.loops[l]);
        j.end_array();
        j.key("convex_pieces").begin_array();
        for (const auto &p : info.pieces) points_json(j, p);
        j.end_array();
        j.key("triangles").begin_array();
        for (uint32_t t : info.triangles) j.value(static_cast<uint64_t>(t));
        j.end_array();
        j.end_object();
    }
    j.end_array();
    j.end_object();
    std::fputs(j.str().c_str(), stdout);
}

void print_human(const ObjectSource &src) {
    const fcg_object *obj = src.object;
    const Summary m = summary(obj);
    const auto &rep = m.rep;
    const double volume = m.volume, *com = m.com, *lo = m.lo, *hi = m.hi;
    const size_t nf = m.nf;
    std::printf("mesh:           %s\n", terminal_text(src.name).c_str());
    std::printf("triangles:      %llu in, %llu used\n", static_cast<unsigned long long>(rep.input_triangles),
                static_cast<unsigned long long>(rep.triangles));
    std::printf("faces:          %zu (%llu convex pieces)\n", nf, static_cast<unsigned long long>(rep.convex_pieces));
    std::printf("volume:         %.10g\n", volume);
    std::printf("center of mass: (%.10g, %.10g, %.10g)\n", com[0], com[1], com[2]);
    std::printf("bounds:         (%.10g, %.10g, %.10g) to (%.10g, %.10g, %.10g)\n", lo[0], lo[1], lo[2], hi[0], hi[1],
                hi[2]);
    const auto w = object_warnings(obj);
    if (w.empty()) std::printf("warnings:       none\n");
    for (const auto &s : w) std::printf("warning:        %s\n", s.c_str());
    std::printf("\n%5s %14s  %-33s %8s %5s %6s\n", "face", "area", "inward normal", "vertices", "holes", "pieces");
    for (size_t f = 0; f < nf; ++f) {
        const FaceInfo info = face_info(obj, f);
        char normal[64];
        const auto z = [](double x) { return x == 0 ? 0.0 : x; };  // no "-0.000000"
        std::snprintf(normal, sizeof normal, "(%.6f, %.6f, %.6f)", z(info.normal[0]), z(info.normal[1]), z(info.normal[2]));
        std::printf("%5zu %14.8g  %-33s %8zu %5zu %6zu\n", f, info.area, normal, info.loops[0].size() / 3,
                    info.loops.size() - 1, info.pieces.size());
    }
}

}  // namespace

void faces_usage() {
    std::puts("usage: fcg-tool faces [MESH] [--json] [--svg FILE] [load options]\n"
              "  Load MESH (any format assimp reads; default: the built-in example) and print\n"
              "  what libfcg made of it: triangles in, faces out, volume, centre of mass,\n"
              "  bounds, warnings and a table of faces (inward normals, polygons).\n"
              "  --json       one JSON document instead of the human summary\n"
              "  --svg FILE   also write a picture of the object with the id of each face seen,\n"
              "               from two opposite orthographic views (azimuth 35 deg about +z,\n"
              "               elevation 30 deg, and azimuth 215, elevation -30): the ids that\n"
              "               fcg-tool grasp prints. Written to a new temporary file beside FILE, then\n"
              "               renamed; '-' is refused.");
    std::fputs(kLoadOptionsHelp, stdout);
}

int faces_command(const std::vector<std::string> &args) {
    std::string mesh, svg;
    bool json = false, want_svg = false;
    LoadArgs load;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string &a = args[i];
        auto value = [&](std::string &v) { return take_value("faces", args, i, v); };
        if (const int taken = parse_load_option("faces", a, value, load)) {
            if (taken < 0) return kExitBadInput;
        } else if (a == "--json") json = true;
        else if (a == "--svg") {
            if (i + 1 >= args.size()) {
                std::fprintf(stderr, "fcg-tool faces: --svg needs a value\n");
                return kExitBadInput;
            }
            want_svg = true;
            svg = args[++i];
        }
        else if (a == "--help" || a == "-h") { faces_usage(); return kExitOk; }
        else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "fcg-tool faces: unknown option '%s' (see fcg-tool faces --help)\n", a.c_str());
            return kExitBadInput;
        } else if (mesh.empty()) mesh = a;
        else {
            std::fprintf(stderr, "fcg-tool faces: one mesh at a time (got '%s' and '%s')\n", mesh.c_str(), a.c_str());
            return kExitBadInput;
        }
    }
    if (want_svg && !probe_output_file("faces", svg)) return kExitBadInput;
    ObjectSource src;
    if (!load_object(mesh, src, &load.options)) return kExitBadInput;
    if (want_svg && !write_output_file("faces", svg, faces_svg(svg_object(src.name, src.object)))) {
        fcg_object_destroy(src.object);
        return kExitBadInput;
    }
    if (json) print_json(src, load.options);
    else print_human(src);
    fcg_object_destroy(src.object);
    return kExitOk;
}

}  // namespace fcg::tool
