/* A plain C99 program (built with -std=c99 -pedantic -Werror) that includes
 * only <fcg/fcg.h> and uses the API as a user would. Exit 0 when all is well. */
#include <fcg/fcg.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

static int failures = 0;
#define CHECK(cond)                                                      \
    do {                                                                 \
        if (!(cond)) {                                                   \
            fprintf(stderr, "c99_consumer: check failed: %s (line %d): %s\n", #cond, __LINE__, fcg_last_error()); \
            ++failures;                                                  \
        }                                                                \
    } while (0)

int main(void) {
    /* A unit cube, corners at 0 and 1, wound counter-clockwise from outside. */
    static const double vertices[8 * 3] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0,
                                           0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
    static const uint32_t triangles[12 * 3] = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                               1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
    fcg_load_options opts;
    fcg_object *obj = NULL;
    fcg_mesh_report report;
    double volume = 0, com[3], lo[3], hi[3], normal[3], area = 0, loop[3 * 8];
    size_t faces = 0, f, count = 0;

    printf("libfcg %s (ABI %d)\n", fcg_version_string(), fcg_abi_version());
    CHECK(strcmp(fcg_version_string(), FCG_VERSION_STRING) == 0);
    CHECK(fcg_load_options_init(&opts, sizeof opts) == FCG_OK);
    opts.bodies = FCG_BODIES_REJECT;
    CHECK(fcg_object_create(&obj, vertices, 8, triangles, 12, &opts) == FCG_OK);
    if (!obj) return 1;

    CHECK(fcg_object_face_count(&faces, obj) == FCG_OK && faces == 6);
    CHECK(fcg_object_volume(&volume, obj) == FCG_OK && fabs(volume - 1.0) < 1e-12);
    CHECK(fcg_object_center_of_mass(com, obj) == FCG_OK && fabs(com[0] - 0.5) < 1e-12 && fabs(com[2] - 0.5) < 1e-12);
    CHECK(fcg_object_bounds(lo, hi, obj) == FCG_OK && lo[1] == 0.0 && hi[1] == 1.0);
    report.struct_size = sizeof report;
    CHECK(fcg_object_report(&report, obj) == FCG_OK && report.faces == 6 && report.triangles == 12);
    for (f = 0; f < faces; ++f) {
        CHECK(fcg_object_face_normal(normal, obj, f) == FCG_OK);
        CHECK(fcg_object_face_area(&area, obj, f) == FCG_OK && fabs(area - 1.0) < 1e-12);
        CHECK(fcg_object_face_loop(loop, &count, obj, f, 0, 8) == FCG_OK && count == 4);
        printf("face %u: inward normal (%g, %g, %g), area %g\n", (unsigned)f, normal[0], normal[1], normal[2], area);
    }
    {
        /* Plan, then score the first grasp again with fcg_score_contacts,
         * passing its points and normals as score.h says (-Werror here). */
        fcg_plan_options po;
        fcg_plan_result *result = NULL;
        fcg_plan_stats stats;
        fcg_grasp g;
        fcg_score_options so;
        fcg_contact_score score;
        size_t grasps = 0;
        CHECK(fcg_plan_options_init(&po, sizeof po) == FCG_OK);
        po.mu = 0.25;
        CHECK(fcg_plan_grasps(&result, obj, &po) == FCG_OK && result != NULL);
        stats.struct_size = sizeof stats;
        CHECK(fcg_plan_result_stats(&stats, result) == FCG_OK);
        CHECK(fcg_plan_result_grasp_count(&grasps, result) == FCG_OK && grasps > 0);
        g.struct_size = sizeof g;
        if (grasps > 0 && fcg_plan_result_grasp(&g, result, 0) == FCG_OK) {
            CHECK(fcg_score_options_init(&so, sizeof so) == FCG_OK);
            so.mu = 0.25;
            so.torque_scale = stats.torque_scale;
            memcpy(so.center_of_mass, stats.center_of_mass, sizeof so.center_of_mass);
            score.struct_size = sizeof score;
            CHECK(fcg_score_contacts(&score, (const double *)g.points, (const double *)g.normals, &so) == FCG_OK);
            CHECK(score.force_closure == 1 && fabs(score.epsilon - g.epsilon) < 1e-12);
            printf("grasp 0 rescored: epsilon %g (planned %g)\n", score.epsilon, g.epsilon);
        }
        fcg_plan_result_destroy(result);
    }
    CHECK(fcg_object_face_normal(normal, obj, 6) == FCG_E_OUT_OF_RANGE);
    CHECK(strlen(fcg_object_last_error(obj)) > 0);
    printf("expected error: %s (%s)\n", fcg_object_last_error(obj), fcg_status_string(FCG_E_OUT_OF_RANGE));
    fcg_object_destroy(obj);
    fcg_object_destroy(NULL);

    CHECK(fcg_object_load_file(&obj, "/nonexistent.stl", NULL) == FCG_E_IO && obj == NULL);
    printf("expected error: %s\n", fcg_last_error());
    if (failures) fprintf(stderr, "c99_consumer: %d checks failed\n", failures);
    return failures ? 1 : 0;
}
