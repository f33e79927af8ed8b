#include "core/render/pixel_pipeline_diffuse_fill_pairs.h"

#include "core/render/fill_quad_pairs.h"

namespace soft9 {

#if SOFT9_FILL_PAIRS

namespace {

using namespace fill_pairs;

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
            MergePair<HasAlpha, Blend, false>(row0, pitch, Saturate(r), Saturate(g), Saturate(b), Saturate(a));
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
        MergeOne<HasAlpha, Blend, false>(row0, pitch, live, SaturateLanes(r), SaturateLanes(g), SaturateLanes(b),
                                         SaturateLanes(a));
    }
}

}  // namespace

template <bool HasAlpha, bool Blend, bool UnitWeight>
void ShadeDiffuseFillQuadPairs(const PixelPipelineSetup& setup, const TriangleInterpolants& planes,
                               const AttributePlane* const* diffuse, const RasterQuad* quads, unsigned count) {
    ShadePairs<HasAlpha, Blend, UnitWeight>(setup, planes, diffuse, quads, count);
}

#else  // no pair form: never called (FillQuadPairsEnabled() is false)

template <bool HasAlpha, bool Blend, bool UnitWeight>
void ShadeDiffuseFillQuadPairs(const PixelPipelineSetup&, const TriangleInterpolants&, const AttributePlane* const*,
                               const RasterQuad*, unsigned) {}

#endif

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

}  // namespace soft9
