/* libfcg: scoring any four contacts in wrench space: force closure and the
 * Ferrari–Canny epsilon. The same check every planned grasp passes. */
#ifndef FCG_SCORE_H
#define FCG_SCORE_H

#include <stddef.h>
#include <stdint.h>

#include "fcg/export.h"
#include "fcg/object.h"
#include "fcg/status.h"

FCG_BEGIN_DECLS

/* Options of the scoring functions. Fill with fcg_score_options_init(), then
 * set mu (it has no default: _init sets NaN, and an unset mu is an error). */
typedef struct fcg_score_options {
    uint32_t struct_size;       /* sizeof(fcg_score_options), set by _init() */
    uint32_t cone_edges;        /* edges of the inscribed friction cones; 3..64, default 8.
                                   Edge k of a contact at p with normal n is
                                   n + mu (cos(2 pi k/m) u + sin(2 pi k/m) n x u), normalised,
                                   u the unit part orthogonal to n of the first of these
                                   that is longer than 1e-6 torque_scale: center_of_mass - p;
                                   the other three contacts' centroid - p (the centre on
                                   the normal line); p_j - p for the other contact j
                                   farthest off the normal line (the first in order among
                                   those within 1e-6 of it); else n x a normalised, a the
                                   axis with the smallest |n_i|. So epsilon does not change
                                   when the grasp is moved, turned or scaled with its
                                   centre, nor (but for exact ties) with the contacts' order */
    double mu;                  /* Coulomb friction coefficient, >= 0 and finite. Required */
    double center_of_mass[3];   /* torques are taken about this point; default (0, 0, 0)
                                   (fcg_score_contacts_on_object/_on_faces: see
                                   has_center_of_mass) */
    double torque_scale;        /* > 0: torques are divided by it (a length); default 1.
                                   A contact farther than 1e8 torque scales from the
                                   centre is refused: give a length near the object's
                                   size (e.g. in nm or um units, not 1) */
    uint32_t has_center_of_mass; /* fcg_score_contacts_on_object/_on_faces only: 1: torques about
                                    center_of_mass (finite, at most 1e6 times the object's
                                    size from its volume centroid), divided by the largest
                                    distance from it to a vertex, as fcg_plan_grasps does
                                    with fcg_plan_options.has_center_of_mass; 0 (default):
                                    the object's volume centroid. Other values are refused */
} fcg_score_options;

FCG_API fcg_status fcg_score_options_init(fcg_score_options *opts, size_t struct_size);

/* The verdict on four contacts; filled as far as the caller's struct_size
 * goes; bytes past this library's struct, up to struct_size, are zeroed.
 * struct_size must be 4..0xFFFF, else FCG_E_INVALID_ARGUMENT. */
typedef struct fcg_contact_score {
    uint32_t struct_size;   /* set by the caller: sizeof(fcg_contact_score) */
    uint32_t force_closure; /* 1 when the origin is inside the hull of the contact
                               wrenches by more than 1e-9 (wrenches are
                               dimensionless: forces of unit size, torques divided
                               by torque_scale) */
    double epsilon;         /* Ferrari–Canny epsilon: > 0 inside (the distance to
                               the hull boundary), < 0 outside, 0 when the wrenches
                               do not span R^6 */
    double torque_scale;    /* the torque scale used */
    double center_of_mass[3]; /* the point torques were taken about */
} fcg_contact_score;

/* Score four contacts given as points (4 x 3 doubles) and inward normals
 * (4 x 3 doubles, any finite non-zero length; normalised by the library,
 * zero normals are refused). They must point into the object: four outward
 * normals (what most mesh tools give) mirror the wrench hull through the
 * origin and get the same verdict and epsilon, as fingers that pull; this
 * function cannot tell. fcg_score_contacts_on_object takes the object's
 * inward normals itself.
 * A planned grasp's fcg_grasp.points and .normals (double[4][3]) have this
 * layout: pass them as (const double *)g.points; &g.points[0][0] names one
 * row of 3, and gcc warns (-Wstringop-overread) about reading 12 from it. */
FCG_API fcg_status fcg_score_contacts(fcg_contact_score *out, const double points[12],
                                      const double normals[12], const fcg_score_options *opts);

/* Score four points on obj: each point is snapped to the nearest point of its
 * nearest face, whose inward normal it takes; a point farther than 1e-3 of the
 * bounding-box diagonal from every face is refused (FCG_E_INVALID_ARGUMENT).
 * Torques are about obj's volume centroid (or, with opts->has_center_of_mass,
 * opts->center_of_mass) and divided by the largest distance from that point
 * to a vertex; opts->torque_scale is not used.
 * out_faces (may be NULL) receives the face id of each point (on success
 * only: on failure it is left as it was, as *out is). */
FCG_API fcg_status fcg_score_contacts_on_object(fcg_contact_score *out, uint32_t out_faces[4],
                                                const fcg_object *obj, const double points[12],
                                                const fcg_score_options *opts);

/* As fcg_score_contacts_on_object, with the face of each point given (a
 * planned grasp's fcg_grasp.faces): each point is snapped to the nearest
 * point of its own face, whose inward normal it takes, and must lie within
 * 1e-3 of the bounding-box diagonal of it. A point on an edge that two faces
 * share is so scored on the face it was planned on, as the plan verified it,
 * not on whichever face the nearest-face search meets first. A face id past
 * the object's faces is FCG_E_INVALID_ARGUMENT; faces may repeat. */
FCG_API fcg_status fcg_score_contacts_on_faces(fcg_contact_score *out, const fcg_object *obj,
                                               const double points[12], const uint32_t faces[4],
                                               const fcg_score_options *opts);

FCG_END_DECLS

#endif /* FCG_SCORE_H */
