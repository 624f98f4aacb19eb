#include "fcg/version.h"

extern "C" {

FCG_API const char *fcg_version_string(void) { return FCG_VERSION_STRING; }

FCG_API void fcg_version(int *major, int *minor, int *patch) {
    if (major) *major = FCG_VERSION_MAJOR;
    if (minor) *minor = FCG_VERSION_MINOR;
    if (patch) *patch = FCG_VERSION_PATCH;
}

FCG_API int fcg_abi_version(void) { return FCG_ABI_VERSION; }

}
