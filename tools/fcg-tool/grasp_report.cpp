#include "grasp_report.h"

#include <cstdio>

#include "json_writer.h"
#include "load_args.h"
#include "object_source.h"
#include "utf8.h"

namespace fcg::tool {

const char *grasp_type_name(uint32_t t) {
    switch (t) {
        case FCG_GRASP_CONCURRENT: return "concurrent";
        case FCG_GRASP_FLAT_PENCIL: return "flat-pencil";
        case FCG_GRASP_REGULUS: return "regulus";
    }
    return "unknown";
}

GraspReport report_of_plan(const std::string &mesh, const fcg_load_options &load, const fcg_plan_options &plan,
                           const fcg_object *obj, const fcg_plan_result *r) {
    GraspReport rep;
    rep.mesh = mesh;
    rep.mu = plan.mu;
    rep.options_known = true;
    rep.load = load;
    rep.cone_edges = plan.cone_edges;
    size_t nf = 0, ng = 0;
    fcg_object_face_count(&nf, obj);
    rep.faces = nf;
    rep.warnings_known = true;
    rep.warnings = object_warnings(obj);
    rep.stats.struct_size = sizeof rep.stats;
    fcg_plan_result_stats(&rep.stats, r);
    rep.reason = fcg_plan_result_reason(r);
    fcg_plan_result_grasp_count(&ng, r);
    rep.grasps.resize(ng);
    for (size_t i = 0; i < ng; ++i) {
        rep.grasps[i].struct_size = sizeof(fcg_grasp);
        fcg_plan_result_grasp(&rep.grasps[i], r, i);
    }
    return rep;
}

void print_report_json(const GraspReport &rep) {
    const fcg_plan_stats &s = rep.stats;
    const size_t nf = rep.faces, ng = rep.grasps.size();
    JsonWriter j;
    j.begin_object();
    j.key("fcg_version").value(fcg_version_string());
    j.key("mesh").value(rep.mesh);
    j.key("mu").value(rep.mu);
    j.key("faces").value(static_cast<uint64_t>(nf));
    if (rep.warnings_known) {
        j.key("warnings").begin_array();
        for (const std::string &w : rep.warnings) j.value(w);
        j.end_array();
    }
    if (rep.options_known) {
        j.key("load");
        write_load_object(j, rep.load);
    }
    j.key("center_of_mass").vec3(s.center_of_mass);
    j.key("torque_scale").value(s.torque_scale);
    j.key("edge_margin").value(s.edge_margin);
    if (rep.options_known) j.key("cone_edges").value(static_cast<uint64_t>(rep.cone_edges));
    j.key("search").begin_object();
    j.key("complete").value(s.complete != 0);
    j.key("face_sets_total").value(static_cast<uint64_t>(s.face_sets_total));
    j.key("face_sets").value(static_cast<uint64_t>(s.face_sets_examined));
    j.key("orientation_ok").value(static_cast<uint64_t>(s.orientation_ok));
    j.key("valid").value(static_cast<uint64_t>(s.position_ok));
    j.key("concurrent_ok").value(static_cast<uint64_t>(s.concurrent_ok));
    j.key("verification_rejected").value(static_cast<uint64_t>(s.verification_rejected));
    j.key("faces_excluded").value(static_cast<uint64_t>(s.faces_excluded));
    if (s.symmetry_order > 0) {  // 0: not filled in by whoever built the report
        j.key("face_sets_evaluated").value(static_cast<uint64_t>(s.face_sets_evaluated));
        j.key("symmetry_order").value(static_cast<uint64_t>(s.symmetry_order));
    }
    j.key("reason").value(rep.reason);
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
        const fcg_grasp &g = rep.grasps[i];
        j.begin_object();
        j.key("type").value(grasp_type_name(g.type));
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

void print_report_human(const GraspReport &rep) {
    const fcg_plan_stats &s = rep.stats;
    const size_t nf = rep.faces, ng = rep.grasps.size();
    std::printf("mesh:        %s (%zu faces)\n", terminal_text(rep.mesh).c_str(), nf);
    // Warnings and reasons may come from fcgd, over the network: no control
    // characters reach the terminal.
    for (const std::string &w : rep.warnings) std::printf("warning:     %s\n", terminal_text(w).c_str());
    std::printf("mu:          %g\n", rep.mu);
    std::printf("search:      %llu of %llu face sets%s; %llu pass orientation, %llu valid by position (%llu concurrent)\n",
                static_cast<unsigned long long>(s.face_sets_examined),
                static_cast<unsigned long long>(s.face_sets_total), s.complete ? "" : " (stopped early)",
                static_cast<unsigned long long>(s.orientation_ok), static_cast<unsigned long long>(s.position_ok),
                static_cast<unsigned long long>(s.concurrent_ok));
    if (s.symmetry_order > 1)
        std::printf("symmetry:    %u rotations map the object onto itself: %llu face sets evaluated, the others are their images\n",
                    s.symmetry_order, static_cast<unsigned long long>(s.face_sets_evaluated));
    std::printf("time:        %.3f s (orientation %.3f, position %.3f, quality %.3f, contacts %.3f, verification %.3f)\n",
                s.time_total_s, s.time_orientation_s, s.time_position_s, s.time_quality_s, s.time_contacts_s,
                s.time_verification_s);
    if (ng == 0) {
        std::printf("no force-closure grasp: %s\n", terminal_text(rep.reason).c_str());
        return;
    }
    std::printf("\n%-12s %-18s %9s %9s   contacts (point on face)\n", "type", "faces", "Q", "epsilon");
    for (size_t i = 0; i < ng; ++i) {
        const fcg_grasp &g = rep.grasps[i];
        char faces[64];
        std::snprintf(faces, sizeof faces, "%u %u %u %u", g.faces[0], g.faces[1], g.faces[2], g.faces[3]);
        std::printf("%-12s %-18s %9.4f %9.5f  ", grasp_type_name(g.type), faces, g.quality, g.epsilon);
        for (int c = 0; c < 4; ++c)
            std::printf(" (%.4g, %.4g, %.4g)", g.points[c][0], g.points[c][1], g.points[c][2]);
        std::printf("\n");
    }
}

}  // namespace fcg::tool
