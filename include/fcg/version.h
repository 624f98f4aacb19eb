/* libfcg: release and ABI version. */
#ifndef FCG_VERSION_H
#define FCG_VERSION_H

#include "fcg/export.h"

#define FCG_VERSION_MAJOR 0
#define FCG_VERSION_MINOR 1
#define FCG_VERSION_PATCH 0
#define FCG_VERSION_STRING "0.1.0"
/* The ABI version is the SONAME number (libfcg.so.FCG_ABI_VERSION). It moves
 * only on an incompatible change, independently of the release number. */
#define FCG_ABI_VERSION 1

FCG_BEGIN_DECLS

/* The release of the library actually loaded, e.g. "0.1.0". Never NULL. */
FCG_API const char *fcg_version_string(void);
/* The numbers of the library actually loaded; any pointer may be NULL. */
FCG_API void fcg_version(int *major, int *minor, int *patch);
/* The ABI version of the library actually loaded. */
FCG_API int fcg_abi_version(void);

FCG_END_DECLS

#endif /* FCG_VERSION_H */
