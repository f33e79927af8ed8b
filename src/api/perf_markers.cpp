// D3DPERF_* are the hooks PIX-style profilers use to name events. soft9 has
// no attached profiler, so these answer as the Windows runtime does when none
// is attached: events nest (BeginEvent returns the new depth, EndEvent the
// remaining one), GetStatus is 0 and QueryRepeatFrame is FALSE.
#include <d3d9.h>

#include "api/export.h"

namespace {
thread_local int g_eventDepth = 0;
}

SOFT9_EXPORT int WINAPI D3DPERF_BeginEvent(D3DCOLOR, LPCWSTR) { return ++g_eventDepth - 1; }

SOFT9_EXPORT int WINAPI D3DPERF_EndEvent(void) {
    if (g_eventDepth == 0) return -1;
    return --g_eventDepth;
}

SOFT9_EXPORT void WINAPI D3DPERF_SetMarker(D3DCOLOR, LPCWSTR) {}
SOFT9_EXPORT void WINAPI D3DPERF_SetRegion(D3DCOLOR, LPCWSTR) {}
SOFT9_EXPORT BOOL WINAPI D3DPERF_QueryRepeatFrame(void) { return FALSE; }
SOFT9_EXPORT void WINAPI D3DPERF_SetOptions(DWORD) {}
SOFT9_EXPORT DWORD WINAPI D3DPERF_GetStatus(void) { return 0; }
