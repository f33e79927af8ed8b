// Soft9GetVersion / Soft9GetVersionString: the library's own version, from
// the CMake project version (the header's SOFT9_VERSION is the header's).
#include <soft9/soft9.h>

#include "api/export.h"

#define SOFT9_STRINGIFY_(x) #x
#define SOFT9_STRINGIFY(x) SOFT9_STRINGIFY_(x)

SOFT9_EXPORT DWORD Soft9GetVersion(void) {
    return SOFT9_MAKE_VERSION(SOFT9_LIBRARY_VERSION_MAJOR, SOFT9_LIBRARY_VERSION_MINOR,
                              SOFT9_LIBRARY_VERSION_PATCH);
}

SOFT9_EXPORT const char *Soft9GetVersionString(void) {
    return SOFT9_STRINGIFY(SOFT9_LIBRARY_VERSION_MAJOR) "." SOFT9_STRINGIFY(
        SOFT9_LIBRARY_VERSION_MINOR) "." SOFT9_STRINGIFY(SOFT9_LIBRARY_VERSION_PATCH);
}
