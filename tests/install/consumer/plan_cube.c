/* An out-of-tree libfcg user: built against an installed prefix only (by
 * pkg-config or by find_package(fcg)), it plans grasps on a 2 x 2 x 2 box and
 * checks each one independently of the planner: the contacts lie on the faces
 * named, the normals are those faces' normals, and the public scoring entry
 * point agrees that the four contacts are in force closure. Exit 0 when all
 * is well. */
#include <fcg/fcg.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

static int failures = 0;
#define CHECK(cond)                                                                      \
    do {                                                                                 \
        if (!(cond)) {                                                                   \
            fprintf(stderr, "plan_cube: check failed (line %d): %s [%s]\n", __LINE__, #cond, \
                    fcg_last_error());                                                   \
            ++failures;                                                                  \
        }                                                                                \
    } while (0)

int main(void) {
    /* A box from (0,0,0) to (2,2,2), wound counter-clockwise seen from outside. */
    static const double v[8 * 3] = {0, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2, 0,
                                    0, 0, 2, 2, 0, 2, 2, 2, 2, 0, 2, 2};
    static const uint32_t t[12 * 3] = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                       1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
    fcg_object *obj = NULL;
    fcg_plan_options po;
    fcg_plan_result *res = NULL;
    fcg_score_options so;
    size_t n = 0, i;
    int k;

#ifdef FCG_STATIC
    printf("plan_cube: compiled with FCG_STATIC\n");
#endif
    printf("plan_cube: libfcg %s, ABI %d (header %s, ABI %d)\n", fcg_version_string(),
           fcg_abi_version(), FCG_VERSION_STRING, FCG_ABI_VERSION);
    CHECK(fcg_abi_version() == FCG_ABI_VERSION);
    CHECK(strcmp(fcg_version_string(), FCG_VERSION_STRING) == 0);

    CHECK(fcg_object_create(&obj, v, 8, t, 12, NULL) == FCG_OK);
    if (!obj) return 1;
    CHECK(fcg_plan_options_init(&po, sizeof po) == FCG_OK);
    po.mu = 0.25;
    CHECK(fcg_plan_grasps(&res, obj, &po) == FCG_OK);
    if (!res) return 1;
    CHECK(fcg_plan_result_grasp_count(&n, res) == FCG_OK);
    CHECK(n > 0);
    CHECK(fcg_score_options_init(&so, sizeof so) == FCG_OK);
    so.mu = po.mu;

    for (i = 0; i < n; ++i) {
        fcg_grasp g;
        fcg_contact_score sc;
        uint32_t faces[4];
        double points[12]; /* the score functions take the four points flat */
        memset(&g, 0, sizeof g);
        g.struct_size = sizeof g;
        CHECK(fcg_plan_result_grasp(&g, res, i) == FCG_OK);
        CHECK(g.force_closure == 1 && g.epsilon > 0);
        for (k = 0; k < 4; ++k) {
            double nrm[3], loop[3 * 8], offset;
            size_t cnt = 0;
            const double *p = g.points[k];
            CHECK(fcg_object_face_normal(nrm, obj, g.faces[k]) == FCG_OK);
            CHECK(fcg_object_face_loop(loop, &cnt, obj, g.faces[k], 0, 8) == FCG_OK);
            /* On the face's plane, inside the box, with the face's normal. */
            offset = nrm[0] * loop[0] + nrm[1] * loop[1] + nrm[2] * loop[2];
            CHECK(fabs(nrm[0] * p[0] + nrm[1] * p[1] + nrm[2] * p[2] - offset) < 1e-9);
            CHECK(p[0] > -1e-9 && p[0] < 2 + 1e-9 && p[1] > -1e-9 && p[1] < 2 + 1e-9 &&
                  p[2] > -1e-9 && p[2] < 2 + 1e-9);
            memcpy(points + 3 * k, p, sizeof(double) * 3);
            CHECK(fabs(g.normals[k][0] - nrm[0]) < 1e-12 && fabs(g.normals[k][1] - nrm[1]) < 1e-12 &&
                  fabs(g.normals[k][2] - nrm[2]) < 1e-12);
        }
        memset(&sc, 0, sizeof sc);
        sc.struct_size = sizeof sc;
        CHECK(fcg_score_contacts_on_object(&sc, faces, obj, points, &so) == FCG_OK);
        CHECK(memcmp(faces, g.faces, sizeof faces) == 0);
        CHECK(sc.force_closure == 1);
        CHECK(fabs(sc.epsilon - g.epsilon) < 1e-9);
        printf("plan_cube: grasp %u type %u faces %u %u %u %u Q %.6f epsilon %.6f\n", (unsigned)i,
               (unsigned)g.type, (unsigned)g.faces[0], (unsigned)g.faces[1], (unsigned)g.faces[2],
               (unsigned)g.faces[3], g.quality, g.epsilon);
    }
    fcg_plan_result_destroy(res);
    fcg_object_destroy(obj);
    if (failures) fprintf(stderr, "plan_cube: %d checks failed\n", failures);
    else printf("plan_cube: %u grasps, all checked\n", (unsigned)n);
    return failures ? 1 : 0;
}
