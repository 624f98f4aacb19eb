#include "fcg/status.h"

extern "C" FCG_API const char *fcg_status_string(int status) {
    switch (status) {
        case FCG_OK: return "success";
        case FCG_E_INVALID_ARGUMENT: return "invalid argument";
        case FCG_E_OUT_OF_RANGE: return "index out of range";
        case FCG_E_BUFFER_TOO_SMALL: return "buffer too small";
        case FCG_E_OUT_OF_MEMORY: return "out of memory";
        case FCG_E_STRUCT_VERSION: return "options struct from a newer libfcg";
        case FCG_E_IO: return "file missing or unreadable";
        case FCG_E_FORMAT: return "mesh format not recognised or file does not parse";
        case FCG_E_NO_TRIANGLES: return "mesh has no triangles";
        case FCG_E_NON_FINITE: return "mesh has a non-finite coordinate";
        case FCG_E_OPEN_MESH: return "mesh is open (has boundary edges)";
        case FCG_E_NON_MANIFOLD: return "mesh is not manifold";
        case FCG_E_NON_ORIENTABLE: return "mesh is not orientable";
        case FCG_E_MULTIPLE_BODIES: return "mesh has several disconnected bodies";
        case FCG_E_DEGENERATE: return "mesh is degenerate (no volume)";
        case FCG_E_INTERNAL: return "internal error";
        default: return "unknown status code";
    }
}
