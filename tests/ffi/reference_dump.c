/* The C API's answers, the reference the FFI bindings (ctypes, Rust) must
 * reproduce exactly: load a mesh file, read the object, plan grasps, read every
 * field of every grasp and of the statistics, score the first grasp's contacts
 * both ways. One "key values..." line each; doubles as the 16 hex digits of
 * their IEEE bits, so "equal" means bit-identical. Stage times are left out
 * (they vary from run to run); every binding still reads them.
 * usage: reference_dump MESH MU */
#include <fcg/fcg.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void put_doubles(const char *key, const double *v, size_t n) {
    size_t i;
    printf("%s", key);
    for (i = 0; i < n; ++i) {
        unsigned long long bits;
        memcpy(&bits, &v[i], sizeof bits);
        printf(" %016llx", bits);
    }
    printf("\n");
}

static void put_u64(const char *key, unsigned long long v) { printf("%s %llu\n", key, v); }

static int fail(const char *what, fcg_status st) {
    fprintf(stderr, "reference_dump: %s: %s (%s)\n", what, fcg_status_string(st), fcg_last_error());
    return 1;
}

int main(int argc, char **argv) {
    fcg_object *obj = NULL;
    fcg_plan_result *res = NULL;
    fcg_plan_options po;
    fcg_plan_stats st;
    fcg_mesh_report rep;
    fcg_score_options so;
    fcg_contact_score sc;
    fcg_status s;
    double d, v3[3], lo[3], hi[3];
    size_t faces = 0, f, n = 0, i;
    uint32_t snapped[4];

    if (argc != 3) { fprintf(stderr, "usage: reference_dump MESH MU\n"); return 2; }
    if ((s = fcg_object_load_file(&obj, argv[1], NULL)) != FCG_OK) return fail("load", s);

    fcg_object_face_count(&faces, obj);
    put_u64("faces", faces);
    fcg_object_volume(&d, obj);
    put_doubles("volume", &d, 1);
    fcg_object_center_of_mass(v3, obj);
    put_doubles("center_of_mass", v3, 3);
    fcg_object_bounds(lo, hi, obj);
    put_doubles("bounds_min", lo, 3);
    put_doubles("bounds_max", hi, 3);
    for (f = 0; f < faces; ++f) {
        fcg_object_face_normal(v3, obj, f);
        fcg_object_face_area(&d, obj, f);
        printf("face %u\n", (unsigned)f);
        put_doubles("normal", v3, 3);
        put_doubles("area", &d, 1);
    }
    memset(&rep, 0, sizeof rep);
    rep.struct_size = sizeof rep;
    fcg_object_report(&rep, obj);
    printf("report %u %llu %llu %llu %llu %llu %llu %llu %u %u %llu %llu\n", rep.bodies_found,
           (unsigned long long)rep.input_vertices, (unsigned long long)rep.input_triangles,
           (unsigned long long)rep.vertices, (unsigned long long)rep.triangles,
           (unsigned long long)rep.degenerate_triangles, (unsigned long long)rep.reoriented_triangles,
           (unsigned long long)rep.dropped_triangles, rep.inside_out, rep.bodies_dropped,
           (unsigned long long)rep.faces, (unsigned long long)rep.convex_pieces);

    fcg_plan_options_init(&po, sizeof po);
    po.mu = strtod(argv[2], NULL);
    if ((s = fcg_plan_grasps(&res, obj, &po)) != FCG_OK) return fail("plan", s);
    fcg_plan_result_grasp_count(&n, res);
    put_u64("grasps", n);
    printf("reason %s\n", fcg_plan_result_reason(res));
    for (i = 0; i < n; ++i) {
        fcg_grasp g;
        memset(&g, 0, sizeof g);
        g.struct_size = sizeof g;
        if ((s = fcg_plan_result_grasp(&g, res, i)) != FCG_OK) return fail("grasp", s);
        printf("grasp %u type %u faces %u %u %u %u force_closure %u reserved0 %u\n", (unsigned)i, g.type,
               g.faces[0], g.faces[1], g.faces[2], g.faces[3], g.force_closure, g.reserved0);
        put_doubles("points", &g.points[0][0], 12);
        put_doubles("normals", &g.normals[0][0], 12);
        put_doubles("force_directions", &g.force_directions[0][0], 12);
        put_doubles("cone_half_angles", g.cone_half_angles, 4);
        put_doubles("quality", &g.quality, 1);
        put_doubles("q1", &g.q1, 1);
        put_doubles("q2", &g.q2, 1);
        put_doubles("q3", &g.q3, 1);
        put_doubles("epsilon", &g.epsilon, 1);
        put_doubles("regulus_offset", &g.regulus_offset, 1);
    }
    memset(&st, 0, sizeof st);
    st.struct_size = sizeof st;
    fcg_plan_result_stats(&st, res);
    printf("stats %u %llu %llu %llu %llu %llu %llu %llu %llu %u\n", st.complete,
           (unsigned long long)st.face_sets_total, (unsigned long long)st.face_sets_examined,
           (unsigned long long)st.orientation_ok, (unsigned long long)st.position_ok,
           (unsigned long long)st.concurrent_ok, (unsigned long long)st.verification_rejected,
           (unsigned long long)st.faces_excluded, (unsigned long long)st.face_sets_evaluated, st.symmetry_order);
    put_doubles("edge_margin", &st.edge_margin, 1);
    put_doubles("torque_scale", &st.torque_scale, 1);
    put_doubles("stats_center_of_mass", st.center_of_mass, 3);

    if (n > 0) {
        fcg_grasp g;
        double pts[12], nrm[12];
        memset(&g, 0, sizeof g);
        g.struct_size = sizeof g;
        fcg_plan_result_grasp(&g, res, 0);
        memcpy(pts, g.points, sizeof pts);
        memcpy(nrm, g.normals, sizeof nrm);
        fcg_score_options_init(&so, sizeof so);
        so.mu = po.mu;
        memcpy(so.center_of_mass, st.center_of_mass, sizeof so.center_of_mass);
        so.torque_scale = st.torque_scale;
        memset(&sc, 0, sizeof sc);
        sc.struct_size = sizeof sc;
        if ((s = fcg_score_contacts(&sc, pts, nrm, &so)) != FCG_OK) return fail("score", s);
        printf("score force_closure %u\n", sc.force_closure);
        put_doubles("score_epsilon", &sc.epsilon, 1);
        put_doubles("score_torque_scale", &sc.torque_scale, 1);
        put_doubles("score_center_of_mass", sc.center_of_mass, 3);
        memset(&sc, 0, sizeof sc);
        sc.struct_size = sizeof sc;
        if ((s = fcg_score_contacts_on_object(&sc, snapped, obj, pts, &so)) != FCG_OK) return fail("score on object", s);
        printf("score_on_object force_closure %u faces %u %u %u %u\n", sc.force_closure, snapped[0], snapped[1],
               snapped[2], snapped[3]);
        put_doubles("score_on_object_epsilon", &sc.epsilon, 1);
    }
    fcg_plan_result_destroy(res);
    fcg_object_destroy(obj);

    s = fcg_object_load_file(&obj, "/nonexistent/mesh.stl", NULL);
    printf("missing_file status %d %s\n", (int)s, fcg_status_string(s));
    return 0;
}
