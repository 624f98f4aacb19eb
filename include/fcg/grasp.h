/* libfcg: planning four-finger force-closure grasps on an fcg_object. */
#ifndef FCG_GRASP_H
#define FCG_GRASP_H

#include <stddef.h>
#include <stdint.h>

#include "fcg/export.h"
#include "fcg/object.h"
#include "fcg/status.h"

FCG_BEGIN_DECLS

/* Grasp types (Prado & Suárez 2005), as bits so they combine into masks. */
typedef enum fcg_grasp_type {
    FCG_GRASP_CONCURRENT = 1,  /* the four lines of action meet in one point */
    FCG_GRASP_FLAT_PENCIL = 2, /* two pairs of lines meet in two points on a line along n_I */
    FCG_GRASP_REGULUS = 4      /* the flat-pencil lines offset by +-d along each pair's normal */
} fcg_grasp_type;
#define FCG_GRASP_ALL 7u

/* Progress of a running search (fcg_plan_options.progress): face sets
 * examined so far of face_sets_total, how many of them are valid by
 * position, and wall-clock seconds since fcg_plan_grasps() started. Return 0
 * to go on, non-zero to stop the search now: it then ends as a time budget
 * would (complete = 0; grasps and Q from the sets examined): it takes effect
 * before the next face set, and the ranking, contacts and verification of the
 * sets examined still run. Called from one of the search's threads, never
 * from two at once, about every progress_interval_s while face sets are
 * examined; a search shorter than that may never call it. It must not throw
 * (C++) or longjmp out, and should return quickly. */
typedef int (*fcg_progress_cb)(uint64_t face_sets_examined, uint64_t face_sets_total,
                               uint64_t face_sets_valid, double elapsed_s, void *payload);

/* Options of fcg_plan_grasps(). Fill with fcg_plan_options_init(), then set
 * mu: it has no default (init sets it to NaN so forgetting it is an error). */
typedef struct fcg_plan_options {
    uint32_t struct_size;      /* sizeof(fcg_plan_options), set by _init() */
    uint32_t grasp_types;      /* mask of fcg_grasp_type; default FCG_GRASP_ALL */
    double mu;                 /* Coulomb friction coefficient, >= 0 and finite. Required */
    uint32_t max_face_sets_returned; /* grasps for the best K face sets; default 1 */
    uint32_t cone_edges;       /* edges of the inscribed friction cones used by the
                                  verification; 3..64, default 8 */
    double edge_margin;        /* absolute length: contacts stay this far inside
                                  their faces. < 0: default, 2% of twice the largest
                                  distance from the volume centroid to a vertex
                                  (a box's diagonal; does not change with the pose) */
    uint32_t has_center_of_mass; /* 1: use center_of_mass below instead of the volume
                                    centroid; 0 (default): do not. Other values are refused */
    uint32_t threads;          /* worker threads, at most 4096; 0: all cores. Results do
                                  not depend on it (a time budget aside) */
    double center_of_mass[3];  /* in the mesh's coordinates; finite and at most 1e6 times
                                  the object's size from its volume centroid */
    double time_budget_s;      /* stop the search after this long; 0: no limit. The
                                  contacts and verification of the best sets' grasps
                                  come after it (about a millisecond a grasp) */
    uint64_t max_face_sets;    /* stop after examining this many face sets; 0: no limit */
    fcg_progress_cb progress;  /* NULL (default): no progress reports */
    void *progress_payload;    /* passed to progress as is */
    double progress_interval_s; /* seconds between reports, finite and > 0 when progress is
                                   set; default 0.25 */
    uint32_t use_symmetry;     /* 1 (default): evaluate one face set of each orbit of the
                                  object's rotation symmetries and give the others its
                                  rotated result (same grasps, up to which of equal
                                  symmetric copies is returned); 0: evaluate every set.
                                  Other values are refused */
} fcg_plan_options;

FCG_API fcg_status fcg_plan_options_init(fcg_plan_options *opts, size_t struct_size);

/* The result of a plan: an immutable handle holding the grasps found. */
typedef struct fcg_plan_result fcg_plan_result;

/* Plan grasps on obj. *out is created even when no grasp is found (count 0;
 * the statistics say why); on failure (bad options) *out is NULL and
 * fcg_last_error() says what is wrong. */
FCG_API fcg_status fcg_plan_grasps(fcg_plan_result **out, const fcg_object *obj,
                                   const fcg_plan_options *opts);
FCG_API void fcg_plan_result_destroy(fcg_plan_result *result);
/* The message of the last call on result that failed on this thread. Never
 * NULL; "" when there was none (and when result is NULL), "out of memory"
 * when there was no memory to keep the message. Valid until the next call on
 * result that fails on this thread, or until result is destroyed (or the
 * thread ends): copy it to keep it. */
FCG_API const char *fcg_plan_result_last_error(const fcg_plan_result *result);

/* What the search did. Filled as far as the caller's struct_size goes; bytes
 * past this library's struct, up to struct_size, are zeroed. struct_size
 * must be 4..0xFFFF, else FCG_E_INVALID_ARGUMENT and nothing is written. */
typedef struct fcg_plan_stats {
    uint32_t struct_size;         /* set by the caller */
    uint32_t complete;            /* 1 when every face set was examined */
    uint64_t face_sets_total;     /* C(F - faces_excluded, 4): the sets of faces that keep
                                     room for a finger inside the edge margin */
    uint64_t face_sets_examined;
    uint64_t orientation_ok;      /* sets whose friction cones span R^3 */
    uint64_t position_ok;         /* sets also valid by position (flat-pencil at least) */
    uint64_t concurrent_ok;       /* of those, sets that allow concurrent grasps */
    uint64_t verification_rejected; /* constructed grasps that failed the wrench-space check
                                     * (one per type and set; a type whose contacts could
                                     * not be built is not counted) */
    double edge_margin;           /* the margin used (absolute length) */
    double torque_scale;          /* largest distance from the centre of mass to a vertex */
    double center_of_mass[3];     /* the one used */
    double time_orientation_s;    /* stage times: CPU seconds summed over the workers */
    double time_position_s;
    double time_quality_s;
    double time_contacts_s;
    double time_verification_s;
    double time_total_s;
    uint64_t faces_excluded;      /* faces too small to hold a finger inside the margin */
    uint64_t face_sets_evaluated; /* of face_sets_examined, those computed; the others are
                                     images of these under the object's rotations */
    uint32_t symmetry_order;      /* rotations of the object used (1: none) */
} fcg_plan_stats;

/* Why no grasp was found ("" when some were): e.g. "no face set passed
 * orientation". Never NULL; owned by result. */
FCG_API const char *fcg_plan_result_reason(const fcg_plan_result *result);

FCG_API fcg_status fcg_plan_result_stats(fcg_plan_stats *out, const fcg_plan_result *result);

/* Grasps, best first (by Q, then type: concurrent, flat-pencil, regulus). For
 * the best face sets every type the set allows (and the options ask for) is
 * returned. Q is relative to the face sets examined (q1 and q2 divide by
 * maxima over them; see fcg_grasp). */
FCG_API fcg_status fcg_plan_result_grasp_count(size_t *out, const fcg_plan_result *result);

/* One grasp, filled as far as the caller's struct_size goes, as
 * fcg_plan_stats (the bytes past this library's struct are zeroed). All
 * points and directions are in the object's (the file's) coordinates. */
typedef struct fcg_grasp {
    uint32_t struct_size;         /* set by the caller */
    uint32_t type;                /* one fcg_grasp_type */
    uint32_t faces[4];            /* four different face ids */
    uint32_t force_closure;       /* 1: passed the wrench-space check (always, for returned grasps) */
    uint32_t reserved0;
    double points[4][3];          /* contact points */
    double normals[4][3];         /* unit inward face normals */
    double force_directions[4][3];/* n_fi: axes of the independent cones */
    double cone_half_angles[4];   /* beta_i, radians */
    double quality;               /* Q = q1 q2 q3, in [0, 1] */
    /* q1 = (d_cmax - d_c) / d_cmax: d_c is the distance from the centre of
     * mass to the centroid of the set's region C_D, d_cmax the largest over
     * the valid sets examined, so the farthest set has q1 = 0, and when every
     * valid set is as far (a cube at mu >= 3 has only symmetric copies left)
     * every Q is 0 and epsilon is what tells the grasps apart; q2 = V_c /
     * V_cmax (C_D's volume); q3 = V_e / (1/3) (the inradius of the force
     * directions' hull over its largest value, 1/3, not the paper's 0.5). */
    double q1, q2, q3;
    double epsilon;               /* Ferrari–Canny epsilon (dimensionless: torques / torque_scale) */
    double regulus_offset;        /* d used for a regulus grasp (length); 0 otherwise. Its
                                   * lines pass d either side of the meeting points of a
                                   * flat pencil on the set: the flat-pencil grasp's, or
                                   * those of one nearer the centre of C_D when these
                                   * leave no room inside the pair regions */
} fcg_grasp;

FCG_API fcg_status fcg_plan_result_grasp(fcg_grasp *out, const fcg_plan_result *result, size_t index);

FCG_END_DECLS

#endif /* FCG_GRASP_H */
