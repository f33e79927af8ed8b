// Internal to depth_stencil_test.cpp: RunDepthStencilQuad for the most
// common state, the depth test on and the stencil test off, on a
// fixed-point depth format of up to 24 bits (D16, D24S8, D24X8, D24X4S4,
// D15S1), in SSE2 registers. The steps and their operations are
// RunDepthStencilQuad's, lane by lane: the incoming depth plus the offset
// clamped to 0..1 (MAXPS / MINPS are ClampUnit's two selects, NaN -> 0),
// encoded as round(z * (2^n - 1)) in double, compared with the stored code
// (codes below 2^24, so signed compares order them), the code written where
// the test passed and ZWRITEENABLE is set; the stencil bits stay. So the
// bits are the general routine's, and the choice changes no pixel.
#pragma once

#if defined(__SSE2__)

#include "core/raster/depth_stencil_pixel.h"

#include <emmintrin.h>

#include <cstdint>
#include <cstring>

namespace soft9 {
namespace depth_only {

// Four lanes of all ones where bit i of mask is set.
inline __m128i LaneMask(QuadMask mask) {
    return _mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(int(mask)), _mm_setr_epi32(1, 2, 4, 8)),
                           _mm_setr_epi32(1, 2, 4, 8));
}

// code FUNC stored per lane (D3DCMP_*; values D3D9 does not define pass,
// as SelectQuadCompare's default).
template <DWORD Func>
inline __m128i Holds(__m128i code, __m128i stored) {
    const __m128i ones = _mm_set1_epi32(-1);
    if constexpr (Func == D3DCMP_NEVER) return _mm_setzero_si128();
    else if constexpr (Func == D3DCMP_LESS) return _mm_cmpgt_epi32(stored, code);
    else if constexpr (Func == D3DCMP_EQUAL) return _mm_cmpeq_epi32(code, stored);
    else if constexpr (Func == D3DCMP_LESSEQUAL) return _mm_xor_si128(_mm_cmpgt_epi32(code, stored), ones);
    else if constexpr (Func == D3DCMP_GREATER) return _mm_cmpgt_epi32(code, stored);
    else if constexpr (Func == D3DCMP_NOTEQUAL) return _mm_xor_si128(_mm_cmpeq_epi32(code, stored), ones);
    else if constexpr (Func == D3DCMP_GREATEREQUAL) return _mm_xor_si128(_mm_cmpgt_epi32(stored, code), ones);
    else return ones;
}

// The quad's four pixels (i: dx = i & 1, dy = i >> 1) as 32-bit lanes.
template <unsigned Bytes>
inline __m128i LoadQuad(const uint8_t* row0, const uint8_t* row1) {
    if constexpr (Bytes == 2) {
        uint32_t top, bottom;
        std::memcpy(&top, row0, 4);
        std::memcpy(&bottom, row1, 4);
        const __m128i pairs = _mm_unpacklo_epi32(_mm_cvtsi32_si128(int(top)), _mm_cvtsi32_si128(int(bottom)));
        return _mm_unpacklo_epi16(pairs, _mm_setzero_si128());
    } else {
        return _mm_unpacklo_epi64(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(row0)),
                                  _mm_loadl_epi64(reinterpret_cast<const __m128i*>(row1)));
    }
}

template <unsigned Bytes>
inline void StoreQuad(uint8_t* row0, uint8_t* row1, __m128i pixels) {
    if constexpr (Bytes == 2) {
        // 16-bit values: pack without saturation (the lanes are below 2^16).
        alignas(16) uint32_t lanes[4];
        _mm_store_si128(reinterpret_cast<__m128i*>(lanes), pixels);
        const uint32_t top = (lanes[0] & 0xFFFFu) | (lanes[1] << 16);
        const uint32_t bottom = (lanes[2] & 0xFFFFu) | (lanes[3] << 16);
        std::memcpy(row0, &top, 4);
        std::memcpy(row1, &bottom, 4);
    } else {
        _mm_storel_epi64(reinterpret_cast<__m128i*>(row0), pixels);
        _mm_storel_epi64(reinterpret_cast<__m128i*>(row1), _mm_unpackhi_epi64(pixels, pixels));
    }
}

// L: depth_stencil_test.cpp's Layout (fixed point, kDepthMax < 2^24 + 1).
template <class L, DWORD Func, bool Write>
QuadMask RunDepthOnlyQuad(const DepthStencilSetup& setup, unsigned x, unsigned y, QuadMask live,
                          const float* depth, float depthOffset, bool /*counterClockwise*/) {
    static_assert(L::kDepthMax <= 0xFFFFFFu, "codes must fit a signed 32-bit compare");
    uint8_t* const row0 = setup.surface.data + size_t(y) * setup.surface.pitch + size_t(x) * L::kBytes;
    uint8_t* const row1 = row0 + setup.surface.pitch;
    // Every pixel of the quad inside the surface: read (and write back) the
    // whole quad; otherwise only the live pixels, as the general routine.
    const bool inside = x + 1 < setup.surface.width && y + 1 < setup.surface.height;
    __m128i pixel;
    if (inside) {
        pixel = LoadQuad<L::kBytes>(row0, row1);
    } else {
        alignas(16) uint32_t lanes[4];
        uint8_t* const rows[2] = {row0, row1};
        for (unsigned i = 0; i < kQuadPixels; ++i)
            lanes[i] = ((live >> i) & 1u) ? depth_stencil_pixel::Load<L::kBytes>(rows[i >> 1] + (i & 1) * L::kBytes) : 0u;
        pixel = _mm_load_si128(reinterpret_cast<const __m128i*>(lanes));
    }
    const __m128 z = _mm_min_ps(_mm_max_ps(_mm_add_ps(_mm_loadu_ps(depth), _mm_set1_ps(depthOffset)),
                                           _mm_setzero_ps()),
                                _mm_set1_ps(1.0f));
    // int32(double(z) * (2^n - 1) + 0.5), two lanes per double operation.
    const __m128d scale = _mm_set1_pd(double(L::kDepthMax)), half = _mm_set1_pd(0.5);
    const __m128i low = _mm_cvttpd_epi32(_mm_add_pd(_mm_mul_pd(_mm_cvtps_pd(z), scale), half));
    const __m128i high = _mm_cvttpd_epi32(_mm_add_pd(_mm_mul_pd(_mm_cvtps_pd(_mm_movehl_ps(z, z)), scale), half));
    const __m128i code = _mm_unpacklo_epi64(low, high);
    const __m128i depthMax = _mm_set1_epi32(int(L::kDepthMax));
    const __m128i stored = _mm_and_si128(_mm_srli_epi32(pixel, L::kDepthShift), depthMax);
    const QuadMask passed = QuadMask(_mm_movemask_ps(_mm_castsi128_ps(Holds<Func>(code, stored)))) & live;
    if (Write && passed) {
        const __m128i field = _mm_set1_epi32(int(L::kDepthField));
        const __m128i withDepth =
            _mm_or_si128(_mm_andnot_si128(field, pixel), _mm_and_si128(_mm_slli_epi32(code, L::kDepthShift), field));
        const __m128i select = LaneMask(passed);
        const __m128i updated = _mm_or_si128(_mm_and_si128(select, withDepth), _mm_andnot_si128(select, pixel));
        if (inside) {
            StoreQuad<L::kBytes>(row0, row1, updated);
        } else {
            alignas(16) uint32_t lanes[4];
            _mm_store_si128(reinterpret_cast<__m128i*>(lanes), updated);
            uint8_t* const rows[2] = {row0, row1};
            for (unsigned i = 0; i < kQuadPixels; ++i) {
                if ((passed >> i) & 1u) depth_stencil_pixel::Store<L::kBytes>(rows[i >> 1] + (i & 1) * L::kBytes, lanes[i]);
            }
        }
    }
    return passed;
}

// The routine for ZFUNC `func` and ZWRITEENABLE `write`.
template <class L, bool Write>
DepthStencilQuadFn SelectForFunc(DWORD func) {
    switch (func) {
        case D3DCMP_NEVER: return RunDepthOnlyQuad<L, D3DCMP_NEVER, Write>;
        case D3DCMP_LESS: return RunDepthOnlyQuad<L, D3DCMP_LESS, Write>;
        case D3DCMP_EQUAL: return RunDepthOnlyQuad<L, D3DCMP_EQUAL, Write>;
        case D3DCMP_LESSEQUAL: return RunDepthOnlyQuad<L, D3DCMP_LESSEQUAL, Write>;
        case D3DCMP_GREATER: return RunDepthOnlyQuad<L, D3DCMP_GREATER, Write>;
        case D3DCMP_NOTEQUAL: return RunDepthOnlyQuad<L, D3DCMP_NOTEQUAL, Write>;
        case D3DCMP_GREATEREQUAL: return RunDepthOnlyQuad<L, D3DCMP_GREATEREQUAL, Write>;
        default: return RunDepthOnlyQuad<L, D3DCMP_ALWAYS, Write>;
    }
}

template <class L>
DepthStencilQuadFn Select(DWORD func, bool write) {
    return write ? SelectForFunc<L, true>(func) : SelectForFunc<L, false>(func);
}

}  // namespace depth_only
}  // namespace soft9

#endif  // __SSE2__
