// fcg-tool grasp: plan four-finger force-closure grasps and print them.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <fcg/fcg.h>

#include "commands.h"
#include "json_writer.h"
#include "object_source.h"

namespace fcg::tool {
namespace {

const char *type_name(uint32_t t) {
    switch (t) {
        case FCG_GRASP_CONCURRENT: return "concurrent";
        case FCG_GRASP_FLAT_PENCIL: return "flat-pencil";
        case FCG_GRASP_REGULUS: return "regulus";
    }
    return "unknown";
}

bool parse_number(const std::string &flag, const std::string &text, double &out) {
    char *end = nullptr;
    errno = 0;
    out = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(out)) {
        std::fprintf(stderr, "fcg-tool grasp: %s needs a number, got '%s'\n", flag.c_str(), text.c_str());
        return false;
    }
    return true;
}

bool parse_count(const std::string &flag, const std::string &text, double max, uint64_t &out) {
    double v;
    if (!parse_number(flag, text, v)) return false;
    if (v < 0 || v > max || v != std::floor(v)) {
        std::fprintf(stderr, "fcg-tool grasp: %s needs a whole number from 0 to %.0f, got '%s'\n", flag.c_str(), max,
                     text.c_str());
        return false;
    }
    out = static_cast<uint64_t>(v);
    return true;
}

bool parse_types(const std::string &text, uint32_t &mask) {
    mask = 0;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = text.find(',', start);
        const std::string t = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (t == "concurrent") mask |= FCG_GRASP_CONCURRENT;
        else if (t == "flat-pencil") mask |= FCG_GRASP_FLAT_PENCIL;
        else if (t == "regulus") mask |= FCG_GRASP_REGULUS;
        else if (t == "all") mask |= FCG_GRASP_ALL;
        else {
            std::fprintf(stderr, "fcg-tool grasp: unknown grasp type '%s' (concurrent, flat-pencil, regulus)\n",
                         t.c_str());
            return false;
        }
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return true;
}

void print_json(const ObjectSource &src, double mu, const fcg_plan_result *r, const fcg_plan_stats &s) {
    size_t nf = 0, ng = 0;
    fcg_object_face_count(&nf, src.object);
    fcg_plan_result_grasp_count(&ng, r);
    JsonWriter j;
    j.begin_object();
    j.key("fcg_version").value(fcg_version_string());
    j.key("mesh").value(src.name);
    j.key("mu").value(mu);
    j.key("faces").value(static_cast<uint64_t>(nf));
    j.key("center_of_mass").vec3(s.center_of_mass);
    j.key("torque_scale").value(s.torque_scale);
    j.key("edge_margin").value(s.edge_margin);
    j.key("search").begin_object();
    j.key("complete").value(s.complete != 0);
    j.key("face_sets_total").value(static_cast<uint64_t>(s.face_sets_total));
    j.key("face_sets").value(static_cast<uint64_t>(s.face_sets_examined));
    j.key("orientation_ok").value(static_cast<uint64_t>(s.orientation_ok));
    j.key("valid").value(static_cast<uint64_t>(s.position_ok));
    j.key("concurrent_ok").value(static_cast<uint64_t>(s.concurrent_ok));
    j.key("verification_rejected").value(static_cast<uint64_t>(s.verification_rejected));
    j.key("faces_excluded").value(static_cast<uint64_t>(s.faces_excluded));
    j.key("reason").value(fcg_plan_result_reason(r));
    j.key("time_s").begin_object();
    j.key("orientation").value(s.time_orientation_s);
    j.key("position").value(s.time_position_s);
    j.key("quality").value(s.time_quality_s);
    j.key("contacts").value(s.time_contacts_s);
    j.key("verification").value(s.time_verification_s);
    j.key("total").value(s.time_total_s);
    j.end_object();
    j.end_object();
    j.key("grasps").begin_array();
    for (size_t i = 0; i < ng; ++i) {
        fcg_grasp g{};
        g.struct_size = sizeof g;
        fcg_plan_result_grasp(&g, r, i);
        j.begin_object();
        j.key("type").value(type_name(g.type));
        j.key("faces").begin_array();
        for (uint32_t f : g.faces) j.value(static_cast<uint64_t>(f));
        j.end_array();
        j.key("quality").value(g.quality);
        j.key("q").begin_array().value(g.q1).value(g.q2).value(g.q3).end_array();
        j.key("epsilon").value(g.epsilon);
        j.key("force_closure").value(g.force_closure != 0);
        if (g.type == FCG_GRASP_REGULUS) j.key("regulus_offset").value(g.regulus_offset);
        j.key("contacts").begin_array();
        for (int c = 0; c < 4; ++c) {
            j.begin_object();
            j.key("face").value(static_cast<uint64_t>(g.faces[c]));
            j.key("point").vec3(g.points[c]);
            j.key("normal").vec3(g.normals[c]);
            j.key("force_direction").vec3(g.force_directions[c]);
            j.key("cone_half_angle").value(g.cone_half_angles[c]);
            j.end_object();
        }
        j.end_array();
        j.end_object();
    }
    j.end_array();
    j.end_object();
    std::fputs(j.str().c_str(), stdout);
}

void print_human(const ObjectSource &src, double mu, const fcg_plan_result *r, const fcg_plan_stats &s) {
    size_t nf = 0, ng = 0;
    fcg_object_face_count(&nf, src.object);
    fcg_plan_result_grasp_count(&ng, r);
    std::printf("mesh:        %s (%zu faces)\n", src.name.c_str(), nf);
    std::printf("mu:          %g\n", mu);
    std::printf("search:      %llu of %llu face sets%s; %llu pass orientation, %llu valid by position (%llu concurrent)\n",
                static_cast<unsigned long long>(s.face_sets_examined),
                static_cast<unsigned long long>(s.face_sets_total), s.complete ? "" : " (stopped early)",
                static_cast<unsigned long long>(s.orientation_ok), static_cast<unsigned long long>(s.position_ok),
                static_cast<unsigned long long>(s.concurrent_ok));
    std::printf("time:        %.3f s (orientation %.3f, position %.3f, quality %.3f, contacts %.3f, verification %.3f)\n",
                s.time_total_s, s.time_orientation_s, s.time_position_s, s.time_quality_s, s.time_contacts_s,
                s.time_verification_s);
    if (ng == 0) {
        std::printf("no force-closure grasp: %s\n", fcg_plan_result_reason(r));
        return;
    }
    std::printf("\n%-12s %-18s %9s %9s   contacts (point on face)\n", "type", "faces", "Q", "epsilon");
    for (size_t i = 0; i < ng; ++i) {
        fcg_grasp g{};
        g.struct_size = sizeof g;
        fcg_plan_result_grasp(&g, r, i);
        char faces[64];
        std::snprintf(faces, sizeof faces, "%u %u %u %u", g.faces[0], g.faces[1], g.faces[2], g.faces[3]);
        std::printf("%-12s %-18s %9.4f %9.5f  ", type_name(g.type), faces, g.quality, g.epsilon);
        for (int c = 0; c < 4; ++c)
            std::printf(" (%.4g, %.4g, %.4g)", g.points[c][0], g.points[c][1], g.points[c][2]);
        std::printf("\n");
    }
}

}  // namespace

void grasp_usage() {
    std::puts("usage: fcg-tool grasp [MESH] [--mu 0.25] [--types concurrent,flat-pencil,regulus] [--top K]\n"
              "                      [--edge-margin L] [--time-budget S] [--max-face-sets N] [--threads N] [--json]\n"
              "  Plan four-finger force-closure grasps (Prado & Suarez 2005) on MESH (default: the\n"
              "  built-in example). Every grasp printed passed a wrench-space force-closure check.\n"
              "  --mu             friction coefficient (default 0.25)\n"
              "  --types          grasp types wanted (default all)\n"
              "  --top K          grasps for the best K face sets (default 1)\n"
              "  --edge-margin L  contacts stay L inside their faces (default 2% of the bounding-box diagonal)\n"
              "  --time-budget S  stop searching after S seconds; --max-face-sets N after N face sets\n"
              "  --json           one JSON document\n"
              "  Exit codes: 0 grasps found, 3 no force-closure grasp (the reason is printed), 2 bad input.");
}

int grasp_command(const std::vector<std::string> &args) {
    std::string mesh;
    bool json = false;
    double mu = 0.25, margin = -1, budget = 0;
    uint64_t top = 1, threads = 0, max_sets = 0;
    uint32_t types = FCG_GRASP_ALL;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string &a = args[i];
        auto value = [&](std::string &out) {
            if (i + 1 >= args.size()) {
                std::fprintf(stderr, "fcg-tool grasp: %s needs a value\n", a.c_str());
                return false;
            }
            out = args[++i];
            return true;
        };
        std::string v;
        if (a == "--json") json = true;
        else if (a == "--help" || a == "-h") { grasp_usage(); return kExitOk; }
        else if (a == "--mu") { if (!value(v) || !parse_number(a, v, mu)) return kExitBadInput; }
        else if (a == "--edge-margin") { if (!value(v) || !parse_number(a, v, margin)) return kExitBadInput; }
        else if (a == "--time-budget") { if (!value(v) || !parse_number(a, v, budget)) return kExitBadInput; }
        else if (a == "--top") { if (!value(v) || !parse_count(a, v, 1e6, top)) return kExitBadInput; }
        else if (a == "--threads") { if (!value(v) || !parse_count(a, v, 4096, threads)) return kExitBadInput; }
        else if (a == "--max-face-sets") { if (!value(v) || !parse_count(a, v, 1e18, max_sets)) return kExitBadInput; }
        else if (a == "--types") { if (!value(v) || !parse_types(v, types)) return kExitBadInput; }
        else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "fcg-tool grasp: unknown option '%s' (see fcg-tool grasp --help)\n", a.c_str());
            return kExitBadInput;
        } else if (mesh.empty()) mesh = a;
        else {
            std::fprintf(stderr, "fcg-tool grasp: one mesh at a time (got '%s' and '%s')\n", mesh.c_str(), a.c_str());
            return kExitBadInput;
        }
    }
    ObjectSource src;
    if (!load_object(mesh, src)) return kExitBadInput;
    fcg_plan_options o;
    fcg_plan_options_init(&o, sizeof o);
    o.mu = mu;
    o.grasp_types = types;
    o.max_face_sets_returned = static_cast<uint32_t>(top);
    o.edge_margin = margin;
    o.time_budget_s = budget;
    o.threads = static_cast<uint32_t>(threads);
    o.max_face_sets = max_sets;
    fcg_plan_result *r = nullptr;
    if (fcg_plan_grasps(&r, src.object, &o) != FCG_OK) {
        std::fprintf(stderr, "fcg-tool grasp: %s\n", fcg_last_error());
        fcg_object_destroy(src.object);
        return kExitBadInput;
    }
    fcg_plan_stats s{};
    s.struct_size = sizeof s;
    fcg_plan_result_stats(&s, r);
    if (json) print_json(src, mu, r, s);
    else print_human(src, mu, r, s);
    size_t ng = 0;
    fcg_plan_result_grasp_count(&ng, r);
    if (ng == 0 && json) std::fprintf(stderr, "fcg-tool grasp: no force-closure grasp: %s\n", fcg_plan_result_reason(r));
    fcg_plan_result_destroy(r);
    fcg_object_destroy(src.object);
    return ng ? kExitOk : kExitNoGrasp;
}

}  // namespace fcg::tool
