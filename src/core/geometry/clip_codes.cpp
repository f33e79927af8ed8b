// ClipCodes: the D3DCS_* bits of one clip-space position (spec partC
// C.14; D3DCS_* values from d3d9types.h).
#include "core/geometry/screen_primitives.h"

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace soft9 {

DWORD ClipCodes(const Vec4& position, const GeometrySettings& settings) {
    const float x = position.x, y = position.y, z = position.z, w = position.w;
    // Inclusive bounds on both sides: the seed writes -w < x and 0 < z
    // (partC C.14, L3944), which its errata (partC Z.7) and hardware read
    // as -w <= x and 0 <= z. Written as "not inside" so that a NaN
    // coordinate counts as outside every plane it takes part in.
#if defined(__SSE2__)
    // The same six comparisons as the scalar form below, a >= b lane by
    // lane (x <= w is w >= x, also for NaN): lanes LEFT, RIGHT, TOP,
    // BOTTOM, then FRONT, BACK, the D3DCS_* bit order.
    static_assert(D3DCS_LEFT == 1 && D3DCS_RIGHT == 2 && D3DCS_TOP == 4 && D3DCS_BOTTOM == 8 && D3DCS_FRONT == 16 &&
                      D3DCS_BACK == 32,
                  "D3DCS_* bit order");
    const __m128 greater = _mm_setr_ps(x, w, w, y), lesser = _mm_setr_ps(-w, x, y, -w);
    const __m128 greaterDepth = _mm_setr_ps(z, w, 0.0f, 0.0f), lesserDepth = _mm_setr_ps(0.0f, z, 0.0f, 0.0f);
    const unsigned inside = static_cast<unsigned>(_mm_movemask_ps(_mm_cmpge_ps(greater, lesser))) |
                            static_cast<unsigned>(_mm_movemask_ps(_mm_cmpge_ps(greaterDepth, lesserDepth))) << 4;
    DWORD codes = ~inside & 0x3fu;
#else
    DWORD codes = 0;
    if (!(x >= -w)) codes |= D3DCS_LEFT;
    if (!(x <= w)) codes |= D3DCS_RIGHT;
    if (!(y <= w)) codes |= D3DCS_TOP;
    if (!(y >= -w)) codes |= D3DCS_BOTTOM;
    if (!(z >= 0.0f)) codes |= D3DCS_FRONT;
    if (!(z <= w)) codes |= D3DCS_BACK;
#endif
    // The enabled user planes, one set bit at a time.
    for (uint32_t enabled = settings.userClipPlaneMask & ((1u << kUserClipPlanes) - 1); enabled != 0;
         enabled &= enabled - 1) {
        const unsigned plane = static_cast<unsigned>(__builtin_ctz(enabled));
        if (!(Dot(settings.userClipPlanes[plane], position) >= 0.0f)) codes |= D3DCS_PLANE0 << plane;
    }
    return codes;
}

}  // namespace soft9
