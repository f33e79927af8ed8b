// Two quads per AVX2 register for the fused fill paths
// (pixel_pipeline_diffuse_fill_pairs, the textured fill path): the first
// quad's four pixels in lanes 0-3, the second's in lanes 4-7. Each helper
// is the SSE2 step it names (argb_quad_simd.h, quad_simd.h,
// pixel_pipeline_fill_merge.h) on eight lanes, the same IEEE operations in
// the same operand order, so a pixel gets the same bits through either
// form; what the pairs save is half the instructions.
//
// Only where the CPU has AVX2 (checked at run time) and GCC-style target
// attributes exist (SOFT9_FILL_PAIRS), so the library runs on any x86-64.
#pragma once

#include "core/raster/output_merger_target.h"
#include "core/render/pixel_pipeline_fill_merge.h"

#include <cstddef>
#include <cstdint>

#if defined(__SSE2__) && defined(__GNUC__)
#define SOFT9_FILL_PAIRS 1
#include <immintrin.h>
#else
#define SOFT9_FILL_PAIRS 0
#endif

namespace soft9 {

// Whether the pair forms run (the CPU has AVX2 and no test turned them off).
bool FillQuadPairsEnabled();

// Tests: on (where the CPU allows) or off; returns whether they are on.
bool UseFillQuadPairs(bool enable);

#if SOFT9_FILL_PAIRS
namespace fill_pairs {

#define SOFT9_FILL_PAIRS_INLINE __attribute__((target("avx2"), always_inline)) inline

SOFT9_FILL_PAIRS_INLINE __m256 Both(__m128 first, __m128 second) { return _mm256_set_m128(second, first); }

// FillPlaneLanes over two quads of a row: (atOrigin + ddx * x) + row per
// lane, row = ddy * y (the row's, the same for both quads).
struct PlanePair {
    __m256 atOrigin, ddx, row;
};

SOFT9_FILL_PAIRS_INLINE PlanePair MakePlanePair(const FillPlaneLanes& lanes) {
    return {Both(lanes.atOrigin, lanes.atOrigin), Both(lanes.ddx, lanes.ddx), Both(lanes.row, lanes.row)};
}

SOFT9_FILL_PAIRS_INLINE __m256 At(const PlanePair& p, __m256 x) {
    return _mm256_add_ps(_mm256_add_ps(p.atOrigin, _mm256_mul_ps(p.ddx, x)), p.row);
}

// SaturateLanes: MINPS(MAXPS(v, 0), 1) (NaN -> 0, -0 -> +0).
SOFT9_FILL_PAIRS_INLINE __m256 Saturate(__m256 v) {
    return _mm256_min_ps(_mm256_max_ps(v, _mm256_setzero_ps()), _mm256_set1_ps(1.0f));
}

// ClampUnitLanes: MINPS(1, MAXPS(0, x)) (the constants first: NaN stays).
SOFT9_FILL_PAIRS_INLINE __m256 ClampUnit(__m256 x) {
    return _mm256_min_ps(_mm256_set1_ps(1.0f), _mm256_max_ps(_mm256_setzero_ps(), x));
}

// Unorm8Lanes: truncation of x * 255 + 0.5.
SOFT9_FILL_PAIRS_INLINE __m256i Unorm8(__m256 saturated) {
    return _mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(saturated, _mm256_set1_ps(255.0f)), _mm256_set1_ps(0.5f)));
}

template <bool HasAlpha>
SOFT9_FILL_PAIRS_INLINE __m256i PackArgb(__m256i r, __m256i g, __m256i b, __m256i a) {
    if constexpr (!HasAlpha) a = _mm256_set1_epi32(0xFF);
    return _mm256_or_si256(_mm256_or_si256(_mm256_slli_epi32(a, 24), _mm256_slli_epi32(r, 16)),
                           _mm256_or_si256(_mm256_slli_epi32(g, 8), b));
}

// PackSaturatedArgb.
template <bool HasAlpha>
SOFT9_FILL_PAIRS_INLINE __m256i PackSaturated(__m256 r, __m256 g, __m256 b, __m256 a) {
    return PackArgb<HasAlpha>(Unorm8(r), Unorm8(g), Unorm8(b), HasAlpha ? Unorm8(a) : _mm256_setzero_si256());
}

// The destination channel byte `shift / 8` as byte * (1 / 255).
SOFT9_FILL_PAIRS_INLINE __m256 Destination(__m256i pixels, int shift) {
    const __m256i byte = _mm256_and_si256(_mm256_srl_epi32(pixels, _mm_cvtsi32_si128(shift)), _mm256_set1_epi32(0xFF));
    return _mm256_mul_ps(_mm256_cvtepi32_ps(byte), _mm256_set1_ps(1.0f / 255.0f));
}

// round(saturate(s * As + d * (1 - As)) * 255).
SOFT9_FILL_PAIRS_INLINE __m256i BlendChannel(__m256 s, __m256 d, __m256 a, __m256 inverse) {
    return Unorm8(Saturate(_mm256_add_ps(_mm256_mul_ps(s, a), _mm256_mul_ps(d, inverse))));
}

// BlendSourceAlphaOverLanes<HasAlpha, AlphaOne>.
template <bool HasAlpha, bool AlphaOne>
SOFT9_FILL_PAIRS_INLINE __m256i BlendSourceAlphaOver(__m256i pixels, __m256 r, __m256 g, __m256 b, __m256 a) {
    const __m256 inverse = _mm256_sub_ps(_mm256_set1_ps(1.0f), a);
    const __m256i rb = BlendChannel(r, Destination(pixels, 16), a, inverse);
    const __m256i gb = BlendChannel(g, Destination(pixels, 8), a, inverse);
    const __m256i bb = BlendChannel(b, Destination(pixels, 0), a, inverse);
    __m256i ab = _mm256_setzero_si256();
    if constexpr (HasAlpha && AlphaOne) {
        ab = Unorm8(Saturate(_mm256_add_ps(a, _mm256_mul_ps(Destination(pixels, 24), inverse))));
    } else if constexpr (HasAlpha) {
        ab = BlendChannel(a, Destination(pixels, 24), a, inverse);
    }
    return PackArgb<HasAlpha>(rb, gb, bb, ab);
}

// Two adjacent full quads' pixels at row0 (the first quad's top-left
// pixel): rows of 16 bytes [a0 a1 b0 b1] and [a2 a3 b2 b3] into lanes [a0
// a1 a2 a3 | b0 b1 b2 b3], each quad in LoadArgbQuadAt's lane order.
SOFT9_FILL_PAIRS_INLINE __m256i LoadPair(const uint8_t* row0, size_t pitch) {
    const __m128i top = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row0));
    const __m128i bottom = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row0 + pitch));
    return _mm256_set_m128i(_mm_unpackhi_epi64(top, bottom), _mm_unpacklo_epi64(top, bottom));
}

SOFT9_FILL_PAIRS_INLINE void StorePair(uint8_t* row0, size_t pitch, __m256i packed) {
    const __m128i first = _mm256_castsi256_si128(packed), second = _mm256_extracti128_si256(packed, 1);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(row0), _mm_unpacklo_epi64(first, second));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(row0 + pitch), _mm_unpackhi_epi64(first, second));
}

// MergeFillQuad without tests for two adjacent full quads whose saturated
// source color is r, g, b, a, the first quad's top-left pixel at row0.
template <bool HasAlpha, bool Blend, bool AlphaOne>
SOFT9_FILL_PAIRS_INLINE void MergePair(uint8_t* row0, size_t pitch, __m256 r, __m256 g, __m256 b, __m256 a) {
    __m256i packed;
    if constexpr (Blend) {
        packed = BlendSourceAlphaOver<HasAlpha, AlphaOne>(LoadPair(row0, pitch), r, g, b, a);
    } else {
        packed = PackSaturated<HasAlpha>(r, g, b, a);
    }
    StorePair(row0, pitch, packed);
}

// The same for one quad with its live mask (the SSE2 steps).
template <bool HasAlpha, bool Blend, bool AlphaOne>
[[gnu::always_inline]] inline void MergeOne(uint8_t* row0, size_t pitch, QuadMask live, __m128 r, __m128 g, __m128 b,
                                            __m128 a) {
    __m128i packed;
    if constexpr (Blend) {
        packed = BlendSourceAlphaOverLanes<HasAlpha, AlphaOne>(LoadArgbQuadAt(row0, pitch, live), r, g, b, a);
    } else {
        packed = PackSaturatedArgb<HasAlpha>(r, g, b, a);
    }
    StoreArgbQuadAt(row0, pitch, live, packed);
}

}  // namespace fill_pairs
#endif  // SOFT9_FILL_PAIRS

}  // namespace soft9
