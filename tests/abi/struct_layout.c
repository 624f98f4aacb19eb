/* Prints the size of every transparent public struct and the offset and size
 * of each of its fields, one per line. check_layout.sh compares the output
 * with the committed struct_layout.txt: a layout change is an ABI change, made
 * on purpose only (fields are only appended: docs/ABI.md). Built as C and as
 * C++, so both languages must see the same layout. */
#include <fcg/fcg.h>

#include <stddef.h>
#include <stdio.h>

#define STRUCT(T) printf("%s size %u align %u\n", #T, (unsigned)sizeof(T), (unsigned)offsetof(struct { char c; T t; }, t))
#define FIELD(T, f) printf("%s.%s offset %u size %u\n", #T, #f, (unsigned)offsetof(T, f), (unsigned)sizeof(((T *)0)->f))

#ifdef __cplusplus
/* C++ forbids defining a type inside offsetof; use alignof there. */
#undef STRUCT
#define STRUCT(T) printf("%s size %u align %u\n", #T, (unsigned)sizeof(T), (unsigned)alignof(T))
#endif

int main(void) {
    STRUCT(fcg_load_options);
    FIELD(fcg_load_options, struct_size);
    FIELD(fcg_load_options, bodies);
    FIELD(fcg_load_options, weld_tolerance);
    FIELD(fcg_load_options, coplanar_angle_rad);
    FIELD(fcg_load_options, coplanar_distance);
    FIELD(fcg_load_options, flags);

    STRUCT(fcg_mesh_report);
    FIELD(fcg_mesh_report, struct_size);
    FIELD(fcg_mesh_report, bodies_found);
    FIELD(fcg_mesh_report, input_vertices);
    FIELD(fcg_mesh_report, input_triangles);
    FIELD(fcg_mesh_report, vertices);
    FIELD(fcg_mesh_report, triangles);
    FIELD(fcg_mesh_report, degenerate_triangles);
    FIELD(fcg_mesh_report, reoriented_triangles);
    FIELD(fcg_mesh_report, dropped_triangles);
    FIELD(fcg_mesh_report, inside_out);
    FIELD(fcg_mesh_report, bodies_dropped);
    FIELD(fcg_mesh_report, faces);
    FIELD(fcg_mesh_report, convex_pieces);

    STRUCT(fcg_score_options);
    FIELD(fcg_score_options, struct_size);
    FIELD(fcg_score_options, cone_edges);
    FIELD(fcg_score_options, mu);
    FIELD(fcg_score_options, center_of_mass);
    FIELD(fcg_score_options, torque_scale);
    FIELD(fcg_score_options, has_center_of_mass);

    STRUCT(fcg_contact_score);
    FIELD(fcg_contact_score, struct_size);
    FIELD(fcg_contact_score, force_closure);
    FIELD(fcg_contact_score, epsilon);
    FIELD(fcg_contact_score, torque_scale);
    FIELD(fcg_contact_score, center_of_mass);

    STRUCT(fcg_plan_options);
    FIELD(fcg_plan_options, struct_size);
    FIELD(fcg_plan_options, grasp_types);
    FIELD(fcg_plan_options, mu);
    FIELD(fcg_plan_options, max_face_sets_returned);
    FIELD(fcg_plan_options, cone_edges);
    FIELD(fcg_plan_options, edge_margin);
    FIELD(fcg_plan_options, has_center_of_mass);
    FIELD(fcg_plan_options, threads);
    FIELD(fcg_plan_options, center_of_mass);
    FIELD(fcg_plan_options, time_budget_s);
    FIELD(fcg_plan_options, max_face_sets);
    FIELD(fcg_plan_options, progress);
    FIELD(fcg_plan_options, progress_payload);
    FIELD(fcg_plan_options, progress_interval_s);
    FIELD(fcg_plan_options, use_symmetry);

    STRUCT(fcg_plan_stats);
    FIELD(fcg_plan_stats, struct_size);
    FIELD(fcg_plan_stats, complete);
    FIELD(fcg_plan_stats, face_sets_total);
    FIELD(fcg_plan_stats, face_sets_examined);
    FIELD(fcg_plan_stats, orientation_ok);
    FIELD(fcg_plan_stats, position_ok);
    FIELD(fcg_plan_stats, concurrent_ok);
    FIELD(fcg_plan_stats, verification_rejected);
    FIELD(fcg_plan_stats, edge_margin);
    FIELD(fcg_plan_stats, torque_scale);
    FIELD(fcg_plan_stats, center_of_mass);
    FIELD(fcg_plan_stats, time_orientation_s);
    FIELD(fcg_plan_stats, time_position_s);
    FIELD(fcg_plan_stats, time_quality_s);
    FIELD(fcg_plan_stats, time_contacts_s);
    FIELD(fcg_plan_stats, time_verification_s);
    FIELD(fcg_plan_stats, time_total_s);
    FIELD(fcg_plan_stats, faces_excluded);
    FIELD(fcg_plan_stats, face_sets_evaluated);
    FIELD(fcg_plan_stats, symmetry_order);

    STRUCT(fcg_grasp);
    FIELD(fcg_grasp, struct_size);
    FIELD(fcg_grasp, type);
    FIELD(fcg_grasp, faces);
    FIELD(fcg_grasp, force_closure);
    FIELD(fcg_grasp, reserved0);
    FIELD(fcg_grasp, points);
    FIELD(fcg_grasp, normals);
    FIELD(fcg_grasp, force_directions);
    FIELD(fcg_grasp, cone_half_angles);
    FIELD(fcg_grasp, quality);
    FIELD(fcg_grasp, q1);
    FIELD(fcg_grasp, q2);
    FIELD(fcg_grasp, q3);
    FIELD(fcg_grasp, epsilon);
    FIELD(fcg_grasp, regulus_offset);

    /* Enums cross the ABI as ints: their size is part of it too. */
    printf("fcg_status size %u\n", (unsigned)sizeof(fcg_status));
    printf("fcg_bodies_policy size %u\n", (unsigned)sizeof(fcg_bodies_policy));
    printf("fcg_grasp_type size %u\n", (unsigned)sizeof(fcg_grasp_type));
    return 0;
}
