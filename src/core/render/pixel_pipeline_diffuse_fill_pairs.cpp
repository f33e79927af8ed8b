#include "core/render/pixel_pipeline_diffuse_fill_pairs.h"

#if defined(__SSE2__) && defined(__GNUC__)
#define SOFT9_FILL_PAIRS 1
#include "core/render/pixel_pipeline_fill_merge.h"

#include <immintrin.h>

#include <atomic>
#else
#define SOFT9_FILL_PAIRS 0
#endif

namespace soft9 {

#if SOFT9_FILL_PAIRS

namespace {

bool CpuHasAvx2() { return __builtin_cpu_supports("avx2") != 0; }

std::atomic<bool> g_fillPairs{CpuHasAvx2()};

#define SOFT9_PAIRS_AVX2 __attribute__((target("avx2"), always_inline)) inline

SOFT9_PAIRS_AVX2 __m256 Both(__m128 low, __m128 high) { return _mm256_set_m128(high, low); }

// FillPlaneLanes over two quads of a row: (atOrigin + ddx * x) + row per
// lane, row = ddy * y (the row's, the same for both quads).
struct PlanePair {
    __m256 atOrigin, ddx, row;
};

SOFT9_PAIRS_AVX2 PlanePair MakePlanePair(const FillPlaneLanes& lanes) {
    return {Both(lanes.atOrigin, lanes.atOrigin), Both(lanes.ddx, lanes.ddx), Both(lanes.row, lanes.row)};
}

SOFT9_PAIRS_AVX2 __m256 At(const PlanePair& p, __m256 x) {
    return _mm256_add_ps(_mm256_add_ps(p.atOrigin, _mm256_mul_ps(p.ddx, x)), p.row);
}

// argb_quad_simd.h's steps on eight lanes.
SOFT9_PAIRS_AVX2 __m256 Saturate(__m256 v) {
    return _mm256_min_ps(_mm256_max_ps(v, _mm256_setzero_ps()), _mm256_set1_ps(1.0f));
}

SOFT9_PAIRS_AVX2 __m256i Unorm8(__m256 saturated) {
    return _mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(saturated, _mm256_set1_ps(255.0f)), _mm256_set1_ps(0.5f)));
}

template <bool HasAlpha>
SOFT9_PAIRS_AVX2 __m256i PackArgb(__m256i r, __m256i g, __m256i b, __m256i a) {
    if constexpr (!HasAlpha) a = _mm256_set1_epi32(0xFF);
    return _mm256_or_si256(_mm256_or_si256(_mm256_slli_epi32(a, 24), _mm256_slli_epi32(r, 16)),
                           _mm256_or_si256(_mm256_slli_epi32(g, 8), b));
}

// The destination channel byte `shift / 8` as byte * (1 / 255).
SOFT9_PAIRS_AVX2 __m256 Destination(__m256i pixels, int shift) {
    const __m256i byte = _mm256_and_si256(_mm256_srl_epi32(pixels, _mm_cvtsi32_si128(shift)), _mm256_set1_epi32(0xFF));
    return _mm256_mul_ps(_mm256_cvtepi32_ps(byte), _mm256_set1_ps(1.0f / 255.0f));
}

// round(saturate(s * As + d * (1 - As)) * 255).
SOFT9_PAIRS_AVX2 __m256i BlendChannel(__m256 s, __m256 d, __m256 a, __m256 inverse) {
    return Unorm8(Saturate(_mm256_add_ps(_mm256_mul_ps(s, a), _mm256_mul_ps(d, inverse))));
}

// BlendSourceAlphaOverLanes (SRCALPHA / INVSRCALPHA ADD) on eight lanes.
template <bool HasAlpha>
SOFT9_PAIRS_AVX2 __m256i BlendSourceAlphaOver(__m256i pixels, __m256 r, __m256 g, __m256 b, __m256 a) {
    const __m256 inverse = _mm256_sub_ps(_mm256_set1_ps(1.0f), a);
    const __m256i rb = BlendChannel(r, Destination(pixels, 16), a, inverse);
    const __m256i gb = BlendChannel(g, Destination(pixels, 8), a, inverse);
    const __m256i bb = BlendChannel(b, Destination(pixels, 0), a, inverse);
    const __m256i ab = HasAlpha ? BlendChannel(a, Destination(pixels, 24), a, inverse) : _mm256_setzero_si256();
    return PackArgb<HasAlpha>(rb, gb, bb, ab);
}

// The two quads' pixels at row0 (the left quad's top-left pixel): rows of
// 16 bytes [l0 l1 r0 r1] and [l2 l3 r2 r3] into lanes [l0 l1 l2 l3 | r0 r1
// r2 r3], each quad in LoadArgbQuadAt's lane order.
SOFT9_PAIRS_AVX2 __m256i LoadPair(const uint8_t* row0, size_t pitch) {
    const __m128i top = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row0));
    const __m128i bottom = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row0 + pitch));
    return _mm256_set_m128i(_mm_unpackhi_epi64(top, bottom), _mm_unpacklo_epi64(top, bottom));
}

SOFT9_PAIRS_AVX2 void StorePair(uint8_t* row0, size_t pitch, __m256i packed) {
    const __m128i left = _mm256_castsi256_si128(packed), right = _mm256_extracti128_si256(packed, 1);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(row0), _mm_unpacklo_epi64(left, right));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(row0 + pitch), _mm_unpackhi_epi64(left, right));
}

// The loop of pixel_pipeline_diffuse_fill.cpp's ShadeRasterQuadsWith
// (without tests and extras), pairs taken where two full quads of a row
// follow each other. (A separate template from the public one: GCC takes a
// template's target attribute from its first declaration.)
template <bool HasAlpha, bool Blend, bool UnitWeight>
__attribute__((target("avx2"))) void ShadePairs(const PixelPipelineSetup& setup, const TriangleInterpolants& planes,
                                                const AttributePlane* const* diffuse, const RasterQuad* quads,
                                                unsigned count) {
    const ColorTargetView& target = setup.merger.targets[0].view;
    const size_t pitch = target.pitch;
    FillPlaneLanes color[4] = {FillPlaneLanes(*diffuse[0]), FillPlaneLanes(*diffuse[1]), FillPlaneLanes(*diffuse[2]),
                               FillPlaneLanes(*diffuse[3])};
    FillPlaneLanes weight(planes.weight);
    PlanePair colorPair[4], weightPair;
    const __m128 minimumWeight = _mm_set1_ps(planes.minimumWeight), one = _mm_set1_ps(1.0f);
    const __m256 minimumWeight8 = _mm256_set1_ps(planes.minimumWeight), one8 = _mm256_set1_ps(1.0f);
    bool haveRow = false;
    int32_t rowY = 0;
    for (unsigned q = 0; q < count; ++q) {
        const RasterQuad& quad = quads[q];
        const QuadMask live = quad.coverage & kFullQuad;
        if (!live) continue;
        if (!haveRow || quad.y != rowY) {
            haveRow = true;
            rowY = quad.y;
            const __m128 y = FillPixelY(quad.y, planes.originY);
            for (unsigned c = 0; c < 4; ++c) {
                color[c].Row(y);
                colorPair[c] = MakePlanePair(color[c]);
            }
            if constexpr (!UnitWeight) {
                weight.Row(y);
                weightPair = MakePlanePair(weight);
            }
        }
        uint8_t* const row0 = target.data + size_t(quad.y) * pitch + size_t(quad.x) * 4;
        const RasterQuad* next = q + 1 < count ? &quads[q + 1] : nullptr;
        if (live == kFullQuad && next && (next->coverage & kFullQuad) == kFullQuad && next->y == quad.y &&
            next->x == quad.x + 2) {
            // Lanes 0-3: this quad's x, lanes 4-7: the next one's, each as
            // FillPixelX gives it for that quad.
            const __m256 x = Both(FillPixelX(quad.x, planes.originX), FillPixelX(next->x, planes.originX));
            __m256 r = At(colorPair[0], x), g = At(colorPair[1], x), b = At(colorPair[2], x), a = At(colorPair[3], x);
            if constexpr (!UnitWeight) {
                const __m256 inverseQ = _mm256_div_ps(one8, _mm256_max_ps(At(weightPair, x), minimumWeight8));
                r = _mm256_mul_ps(r, inverseQ);
                g = _mm256_mul_ps(g, inverseQ);
                b = _mm256_mul_ps(b, inverseQ);
                a = _mm256_mul_ps(a, inverseQ);
            }
            r = Saturate(r);
            g = Saturate(g);
            b = Saturate(b);
            a = Saturate(a);
            __m256i packed;
            if constexpr (Blend) {
                packed = BlendSourceAlphaOver<HasAlpha>(LoadPair(row0, pitch), r, g, b, a);
            } else {
                packed = PackArgb<HasAlpha>(Unorm8(r), Unorm8(g), Unorm8(b),
                                            HasAlpha ? Unorm8(a) : _mm256_setzero_si256());
            }
            StorePair(row0, pitch, packed);
            ++q;
            continue;
        }
        // One quad: the SSE2 form's steps (MergeFillQuad without tests).
        const __m128 x = FillPixelX(quad.x, planes.originX);
        __m128 r = color[0].At(x), g = color[1].At(x), b = color[2].At(x), a = color[3].At(x);
        if constexpr (!UnitWeight) {
            const __m128 inverseQ = _mm_div_ps(one, _mm_max_ps(weight.At(x), minimumWeight));
            r = _mm_mul_ps(r, inverseQ);
            g = _mm_mul_ps(g, inverseQ);
            b = _mm_mul_ps(b, inverseQ);
            a = _mm_mul_ps(a, inverseQ);
        }
        r = SaturateLanes(r);
        g = SaturateLanes(g);
        b = SaturateLanes(b);
        a = SaturateLanes(a);
        __m128i packed;
        if constexpr (Blend) {
            packed = BlendSourceAlphaOverLanes<HasAlpha>(LoadArgbQuadAt(row0, pitch, live), r, g, b, a);
        } else {
            packed = PackSaturatedArgb<HasAlpha>(r, g, b, a);
        }
        StoreArgbQuadAt(row0, pitch, live, packed);
    }
}

}  // namespace

bool DiffuseFillPairsEnabled() { return g_fillPairs.load(std::memory_order_relaxed); }

bool UseDiffuseFillPairs(bool enable) {
    g_fillPairs.store(enable && CpuHasAvx2(), std::memory_order_relaxed);
    return DiffuseFillPairsEnabled();
}

template <bool HasAlpha, bool Blend, bool UnitWeight>
void ShadeDiffuseFillQuadPairs(const PixelPipelineSetup& setup, const TriangleInterpolants& planes,
                               const AttributePlane* const* diffuse, const RasterQuad* quads, unsigned count) {
    ShadePairs<HasAlpha, Blend, UnitWeight>(setup, planes, diffuse, quads, count);
}

#define SOFT9_FILL_PAIRS_FORM(HasAlpha, Blend, UnitWeight)                                                          \
    template void ShadeDiffuseFillQuadPairs<HasAlpha, Blend, UnitWeight>(                                          \
        const PixelPipelineSetup&, const TriangleInterpolants&, const AttributePlane* const*, const RasterQuad*, \
        unsigned);
SOFT9_FILL_PAIRS_FORM(true, true, true)
SOFT9_FILL_PAIRS_FORM(true, true, false)
SOFT9_FILL_PAIRS_FORM(true, false, true)
SOFT9_FILL_PAIRS_FORM(true, false, false)
SOFT9_FILL_PAIRS_FORM(false, true, true)
SOFT9_FILL_PAIRS_FORM(false, true, false)
SOFT9_FILL_PAIRS_FORM(false, false, true)
SOFT9_FILL_PAIRS_FORM(false, false, false)
#undef SOFT9_FILL_PAIRS_FORM

#else  // no SSE2 or no GCC-style target attributes: the SSE2 / general forms only

bool DiffuseFillPairsEnabled() { return false; }

bool UseDiffuseFillPairs(bool) { return false; }

template <bool HasAlpha, bool Blend, bool UnitWeight>
void ShadeDiffuseFillQuadPairs(const PixelPipelineSetup&, const TriangleInterpolants&, const AttributePlane* const*,
                               const RasterQuad*, unsigned) {}

#endif

}  // namespace soft9
