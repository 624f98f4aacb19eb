/* libfcg: status codes and error text. */
#ifndef FCG_STATUS_H
#define FCG_STATUS_H

#include "fcg/export.h"

FCG_BEGIN_DECLS

/* Every entry point returns one of these, except the few that cannot fail:
 * fcg_status_string(), the *_last_error() functions, fcg_plan_result_reason(),
 * the version functions and the _destroy functions. The values are pinned: a
 * value is never renumbered or reused (see docs/ABI.md); new codes are only
 * appended. */
typedef enum fcg_status {
    FCG_OK = 0,
    FCG_E_INVALID_ARGUMENT = 1,   /* NULL pointer, bad size, absurd parameter */
    FCG_E_OUT_OF_RANGE = 2,       /* an index past the end */
    FCG_E_BUFFER_TOO_SMALL = 3,   /* caller's buffer too small; count returned */
    FCG_E_OUT_OF_MEMORY = 4,
    FCG_E_STRUCT_VERSION = 5,     /* options struct larger than known, with a non-zero tail */
    FCG_E_IO = 10,                /* file missing, unreadable, or a directory */
    FCG_E_FORMAT = 11,            /* format not recognised, or the file does not parse */
    FCG_E_NO_TRIANGLES = 12,      /* no surface: empty, point cloud, lines only */
    FCG_E_NON_FINITE = 13,        /* NaN or infinite coordinate of a vertex a triangle uses */
    FCG_E_OPEN_MESH = 14,         /* boundary edges: the surface does not enclose a volume */
    FCG_E_NON_MANIFOLD = 15,      /* an edge shared by more than two triangles */
    FCG_E_NON_ORIENTABLE = 16,    /* winding cannot be made consistent */
    FCG_E_MULTIPLE_BODIES = 17,   /* several disconnected bodies, and the policy rejects them */
    FCG_E_DEGENERATE = 18,        /* no volume, or all triangles degenerate */
    FCG_E_INTERNAL = 99           /* a bug in libfcg: please report it */
} fcg_status;

/* A short, static, English description of a status code. Never NULL. */
FCG_API const char *fcg_status_string(int status);

/* The message of the last call that failed on this thread, for failures that
 * have no object to hold them (e.g. a load that did not produce an object).
 * Never NULL; "" when no call on this thread has failed yet, and "out of
 * memory" when there was no memory to keep the message. Valid until the next
 * libfcg call that fails on the same thread (or the thread's end): copy it to
 * keep it. */
FCG_API const char *fcg_last_error(void);

FCG_END_DECLS

#endif /* FCG_STATUS_H */
