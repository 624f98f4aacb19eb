/* libfcg: fcg_object, a loaded polyhedron (immutable once created). */
#ifndef FCG_OBJECT_H
#define FCG_OBJECT_H

#include <stddef.h>
#include <stdint.h>

#include "fcg/export.h"
#include "fcg/status.h"

FCG_BEGIN_DECLS

typedef struct fcg_object fcg_object;

/* What to do when the mesh holds several disconnected bodies (a shell inside
 * another counts as a body of its own). */
typedef enum fcg_bodies_policy {
    FCG_BODIES_LARGEST = 0, /* keep the body of largest volume, warn about the others */
    FCG_BODIES_REJECT = 1   /* fail with FCG_E_MULTIPLE_BODIES */
} fcg_bodies_policy;

/* Options for building an object. Fill with fcg_load_options_init(). Lengths
 * marked "relative" are fractions of the diagonal of the mesh's bounding box,
 * so the defaults work in any unit; once other bodies are dropped
 * (FCG_BODIES_LARGEST), of the kept body's own box, so that they do not
 * change its faces (welding comes first, on the whole mesh's). */
typedef struct fcg_load_options {
    uint32_t struct_size;       /* sizeof(fcg_load_options), set by _init() */
    uint32_t bodies;            /* fcg_bodies_policy; default FCG_BODIES_LARGEST */
    double weld_tolerance;      /* relative; vertices closer than this are one.
                                   Default 1e-9; 0 welds exact duplicates only */
    double coplanar_angle_rad;  /* triangles whose normals differ by less than
                                   this may form one face. Default 1e-3 rad,
                                   at most 0.1 (1 with FCG_LOAD_FIT_FACE_PLANES) */
    double coplanar_distance;   /* relative; largest distance of a vertex from
                                   its face's plane. Default 1e-6. At least
                                   8 roundings of the largest coordinate are
                                   allowed whatever this says: 8 * 2^-24 of it
                                   for float coordinates (every file),
                                   8 * 2^-53 for doubles (fcg_object_create) */
    uint32_t flags;             /* FCG_LOAD_* bits; default 0 */
} fcg_load_options;

/* fcg_load_options.flags */
/* Load formats whose assimp importers have known memory-safety bugs on
 * malformed files (LWS/LWO, MD2/MD3/MD5, MDL, HMP, SMD, IRR, OpenGEX, ASE,
 * CSM, Blender, IFC, ...): only for files you trust. */
#define FCG_LOAD_ALLOW_RISKY_FORMATS 1u
/* Judge each triangle against a fitted plane rather than against the plane
 * of the face's first, largest triangle: for a scanned part, whose small
 * triangles tilt by tens of degrees while its flat sides stay within
 * coplanar_distance of a plane. The plane is fitted (area-weighted normal
 * through the area-weighted centroid) to the triangles grown around the
 * first one, then held while the face is grown; a first triangle off it
 * keeps its own plane (as do the rest, with a warning, should fitting take
 * more than 8 triangles' work per triangle). Every corner of a face lies
 * within coplanar_distance of the face's plane, each triangle's normal
 * within coplanar_angle_rad of its normal (which may then be up to 1 rad,
 * 57 degrees), and the face's outer loop is straightened within
 * coplanar_distance. Raise both for a scan: coplanar_distance above the
 * scan's noise, the angle above its triangles' tilt. */
#define FCG_LOAD_FIT_FACE_PLANES 2u

/* Fill *opts with the defaults. struct_size is sizeof(*opts) as the caller
 * was compiled: older, smaller structs are filled only as far as they go. */
FCG_API fcg_status fcg_load_options_init(fcg_load_options *opts, size_t struct_size);

/* What loading found and did; filled by fcg_object_report(). */
typedef struct fcg_mesh_report {
    uint32_t struct_size;          /* set by the caller: sizeof(fcg_mesh_report) */
    uint32_t bodies_found;         /* connected bodies in the input */
    uint64_t input_vertices;       /* vertices as read */
    uint64_t input_triangles;      /* triangles as read (after triangulation) */
    uint64_t vertices;             /* distinct vertices of the kept body */
    uint64_t triangles;            /* triangles of the kept body */
    uint64_t degenerate_triangles; /* zero-area triangles dropped */
    uint64_t reoriented_triangles; /* triangles whose winding was repaired */
    uint64_t dropped_triangles;    /* triangles of bodies not kept */
    uint32_t inside_out;           /* 1 when the whole surface was flipped */
    uint32_t bodies_dropped;       /* bodies not kept (FCG_BODIES_LARGEST) */
    uint64_t faces;                /* polyhedron faces */
    uint64_t convex_pieces;        /* convex pieces over all faces */
} fcg_mesh_report;

/* Load a mesh file in any format assimp reads (STL, OBJ, PLY, OFF, glTF 2,
 * COLLADA, ...). Node transforms are applied; coordinates stay in the file's
 * own units. opts may be NULL for the defaults. On failure *out is NULL and
 * fcg_last_error() says what is wrong. */
FCG_API fcg_status fcg_object_load_file(fcg_object **out, const char *path,
                                        const fcg_load_options *opts);

/* As fcg_object_load_file, from a buffer. format_hint is a file extension
 * ("stl", "obj", ...) or NULL to let the content decide. The buffer is not
 * kept. */
FCG_API fcg_status fcg_object_load_memory(fcg_object **out, const void *data, size_t size,
                                          const char *format_hint,
                                          const fcg_load_options *opts);

/* Build an object from arrays: vertices is num_vertices * 3 doubles (x, y, z),
 * triangles is num_triangles * 3 vertex indices. Arrays are copied. */
FCG_API fcg_status fcg_object_create(fcg_object **out, const double *vertices,
                                     size_t num_vertices, const uint32_t *triangles,
                                     size_t num_triangles, const fcg_load_options *opts);

/* Destroy an object; NULL is a no-op. */
FCG_API void fcg_object_destroy(fcg_object *obj);

/* The message of the last call on obj that failed on this thread. Never NULL:
 * "" when there was none (and when obj is NULL), "out of memory" when there
 * was no memory to keep the message. Valid until the next call on obj that
 * fails on this thread, or until obj is destroyed (or the thread ends):
 * copy it to keep it. */
FCG_API const char *fcg_object_last_error(const fcg_object *obj);

/* Fill *out (whose struct_size the caller sets, 4..0xFFFF) with the load
 * report, as far as struct_size goes; bytes past this library's struct, up
 * to struct_size, are zeroed. */
FCG_API fcg_status fcg_object_report(fcg_mesh_report *out, const fcg_object *obj);

/* Warnings of the load (repairs made, triangles dropped...), in English. */
FCG_API fcg_status fcg_object_warning_count(size_t *out, const fcg_object *obj);
FCG_API fcg_status fcg_object_warning(const char **out, const fcg_object *obj, size_t index);

/* Mass properties of the closed polyhedron, computed from its surface by the
 * divergence theorem (uniform density): volume, volume centroid, and the
 * axis-aligned bounding box of the kept body. */
FCG_API fcg_status fcg_object_volume(double *out, const fcg_object *obj);
FCG_API fcg_status fcg_object_center_of_mass(double out[3], const fcg_object *obj);
FCG_API fcg_status fcg_object_bounds(double out_min[3], double out_max[3], const fcg_object *obj);

/* Faces: maximal edge-connected sets of coplanar triangles, numbered 0..n-1. */
FCG_API fcg_status fcg_object_face_count(size_t *out, const fcg_object *obj);
/* Unit normal of the face, pointing into the object. */
FCG_API fcg_status fcg_object_face_normal(double out[3], const fcg_object *obj, size_t face);
FCG_API fcg_status fcg_object_face_area(double *out, const fcg_object *obj, size_t face);

/* The face's polygon as boundary loops: loop 0 is the outer boundary, any
 * further loops are holes. Outer loops run counter-clockwise seen from outside
 * the object, holes clockwise; collinear vertices are removed.
 * fcg_object_face_loop writes up to capacity points (3 doubles each) to
 * out_points and the loop's point count to *out_count; when capacity is too
 * small (or out_points NULL) it writes only the count and returns
 * FCG_E_BUFFER_TOO_SMALL. */
FCG_API fcg_status fcg_object_face_loop_count(size_t *out, const fcg_object *obj, size_t face);
FCG_API fcg_status fcg_object_face_loop(double *out_points, size_t *out_count,
                                        const fcg_object *obj, size_t face, size_t loop,
                                        size_t capacity);

/* The face split into convex pieces (one piece when the face is convex), each
 * a counter-clockwise loop seen from outside; same buffer rules as above. */
FCG_API fcg_status fcg_object_face_piece_count(size_t *out, const fcg_object *obj, size_t face);
FCG_API fcg_status fcg_object_face_piece(double *out_points, size_t *out_count,
                                         const fcg_object *obj, size_t face, size_t piece,
                                         size_t capacity);

/* Ids of the input triangles that form the face (ids count the triangles as
 * read, from 0), same buffer rules as above. */
FCG_API fcg_status fcg_object_face_triangles(uint32_t *out_ids, size_t *out_count,
                                             const fcg_object *obj, size_t face,
                                             size_t capacity);

/* The triangle mesh of the kept body: its distinct vertices (3 doubles each)
 * and its triangles (3 vertex indices each, wound counter-clockwise seen from
 * outside), same buffer rules as above (capacity counts vertices, or
 * triangles). fcg_object_create() on these arrays builds the same faces, in
 * the same order: how an object crosses a process boundary. */
FCG_API fcg_status fcg_object_mesh_vertices(double *out_points, size_t *out_count,
                                            const fcg_object *obj, size_t capacity);
FCG_API fcg_status fcg_object_mesh_triangles(uint32_t *out_indices, size_t *out_count,
                                             const fcg_object *obj, size_t capacity);

FCG_END_DECLS

#endif /* FCG_OBJECT_H */
