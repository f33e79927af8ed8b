// The A8R8G8B8 / X8R8G8B8 quad in SSE2 registers: the four pixels of a 2x2
// quad as one register of 0xAARRGGBB values, and the source-over blend and
// the UNORM8 pack on them. Shared by the output merger's fused blend
// (BlendSourceAlphaOverQuad) and the pixel pipeline's fused fill path, so
// the formula exists once. Every step is the scalar one of
// output_merger_target.cpp's LoadArgb, BlendQuad and StoreArgb on four
// lanes (int32 -> float conversion and the 1/255 product, the two products
// and the sum, MAXPS/MINPS saturation as in quad_simd.h, truncating
// conversion of x * 255 + 0.5), so the bits are the same.
#pragma once

#if defined(__SSE2__)

#include "core/raster/output_merger_quad.h"
#include "core/raster/output_merger_target.h"

#include <emmintrin.h>

#include <cstring>

namespace soft9 {

// Pixel i of the quad at (x, y); both formats have 4 bytes per pixel.
inline uint8_t* ArgbQuadPixel(const ColorTargetSetup& setup, unsigned x, unsigned y, unsigned i) {
    return setup.view.data + size_t(y + QuadPixelDy(i)) * setup.view.pitch + size_t(x + QuadPixelDx(i)) * 4;
}

// The quad's pixels (lane i: pixel i) at `row0` (its top-left pixel; the
// second row `pitch` bytes further); only live pixels are read (a quad may
// hang over the surface edge), the others read as 0.
inline __m128i LoadArgbQuadAt(const uint8_t* row0, size_t pitch, QuadMask live) {
    if (live == kFullQuad) {
        return _mm_unpacklo_epi64(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(row0)),
                                  _mm_loadl_epi64(reinterpret_cast<const __m128i*>(row0 + pitch)));
    }
    alignas(16) uint32_t v[kQuadPixels] = {0, 0, 0, 0};
    for (unsigned i = 0; i < kQuadPixels; ++i) {
        if ((live >> i) & 1u) std::memcpy(&v[i], row0 + QuadPixelDy(i) * pitch + QuadPixelDx(i) * 4, 4);
    }
    return _mm_load_si128(reinterpret_cast<const __m128i*>(v));
}

// Writes the live pixels of `packed` (every channel) at `row0`.
inline void StoreArgbQuadAt(uint8_t* row0, size_t pitch, QuadMask live, __m128i packed) {
    if (live == kFullQuad) {
        _mm_storel_epi64(reinterpret_cast<__m128i*>(row0), packed);
        _mm_storel_epi64(reinterpret_cast<__m128i*>(row0 + pitch), _mm_unpackhi_epi64(packed, packed));
        return;
    }
    alignas(16) uint32_t out[kQuadPixels];
    _mm_store_si128(reinterpret_cast<__m128i*>(out), packed);
    for (unsigned i = 0; i < kQuadPixels; ++i) {
        if ((live >> i) & 1u) std::memcpy(row0 + QuadPixelDy(i) * pitch + QuadPixelDx(i) * 4, &out[i], 4);
    }
}

inline __m128i LoadArgbQuad(const ColorTargetSetup& setup, unsigned x, unsigned y, QuadMask live) {
    return LoadArgbQuadAt(ArgbQuadPixel(setup, x, y, 0), setup.view.pitch, live);
}

inline void StoreArgbQuad(const ColorTargetSetup& setup, unsigned x, unsigned y, QuadMask live, __m128i packed) {
    StoreArgbQuadAt(ArgbQuadPixel(setup, x, y, 0), setup.view.pitch, live, packed);
}

// saturate(x): x > 0 ? (x < 1 ? x : 1) : 0 (NaN -> 0, -0 -> +0), quad_simd.h.
inline __m128 SaturateLanes(__m128 v) { return _mm_min_ps(_mm_max_ps(v, _mm_setzero_ps()), _mm_set1_ps(1.0f)); }

// round(x * 255) of a saturated x, as int32 (ToUnorm8).
inline __m128i Unorm8Lanes(__m128 saturated) {
    return _mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(saturated, _mm_set1_ps(255.0f)), _mm_set1_ps(0.5f)));
}

// Bytes (0..255 per lane) into 0xAARRGGBB; X8R8G8B8 (HasAlpha false)
// writes the X byte as ones.
template <bool HasAlpha>
inline __m128i PackArgbLanes(__m128i r, __m128i g, __m128i b, __m128i a) {
    if constexpr (!HasAlpha) a = _mm_set1_epi32(0xFF);
    return _mm_or_si128(_mm_or_si128(_mm_slli_epi32(a, 24), _mm_slli_epi32(r, 16)),
                        _mm_or_si128(_mm_slli_epi32(g, 8), b));
}

// The pixels of a saturated source color as StoreArgb writes them:
// round(saturate(x) * 255) (saturating again changes nothing).
template <bool HasAlpha>
inline __m128i PackSaturatedArgb(__m128 r, __m128 g, __m128 b, __m128 a) {
    return PackArgbLanes<HasAlpha>(Unorm8Lanes(r), Unorm8Lanes(g), Unorm8Lanes(b),
                                   HasAlpha ? Unorm8Lanes(a) : _mm_setzero_si128());
}

// BlendQuad's SRCALPHA / INVSRCALPHA ADD of a saturated source over the
// destination pixels, saturated and packed: per channel
// round(saturate(s * As + d * (1 - As)) * 255), d = byte * (1 / 255);
// X8R8G8B8's destination alpha is never read (its result byte is 0xFF).
// AlphaOne: alpha blended ONE / INVSRCALPHA instead, round(saturate(As + d *
// (1 - As)) * 255) (BlendQuad's As * 1 is As exactly).
template <bool HasAlpha, bool AlphaOne = false>
inline __m128i BlendSourceAlphaOverLanes(__m128i pixels, __m128 r, __m128 g, __m128 b, __m128 a) {
    const __m128i byteMask = _mm_set1_epi32(0xFF);
    const __m128 toUnit = _mm_set1_ps(1.0f / 255.0f);
    const auto unpack = [&](int shift) {
        return _mm_mul_ps(_mm_cvtepi32_ps(_mm_and_si128(_mm_srli_epi32(pixels, shift), byteMask)), toUnit);
    };
    const __m128 inverse = _mm_sub_ps(_mm_set1_ps(1.0f), a);
    const auto blendChannel = [&](__m128 s, __m128 d) {
        return Unorm8Lanes(SaturateLanes(_mm_add_ps(_mm_mul_ps(s, a), _mm_mul_ps(d, inverse))));
    };
    const __m128i rb = blendChannel(r, unpack(16));
    const __m128i gb = blendChannel(g, unpack(8));
    const __m128i bb = blendChannel(b, unpack(0));
    __m128i ab = _mm_setzero_si128();
    if constexpr (HasAlpha && AlphaOne) {
        ab = Unorm8Lanes(SaturateLanes(_mm_add_ps(a, _mm_mul_ps(unpack(24), inverse))));
    } else if constexpr (HasAlpha) {
        ab = blendChannel(a, unpack(24));
    }
    return PackArgbLanes<HasAlpha>(rb, gb, bb, ab);
}

}  // namespace soft9

#endif  // __SSE2__
