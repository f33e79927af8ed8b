#include "core/render/pixel_pipeline_diffuse_fill_pairs.h"

#include "core/raster/depth_stencil_test.h"
#include "core/render/fill_quad_pairs.h"

namespace soft9 {

#if SOFT9_FILL_PAIRS

namespace {

using namespace fill_pairs;

// The depth / stencil test of one quad as MergeFillQuad runs it (z from
// the plane at the quad's pixels when readsZ); returns the pixels that
// passed.
[[gnu::always_inline]] inline QuadMask TestQuad(const PixelPipelineSetup& setup, const MergePrimitive& primitive,
                                                const FillPlaneLanes& z, bool readsZ, const RasterQuad& quad,
                                                QuadMask live, __m128 x) {
    alignas(16) float depth[kQuadPixels];
    if (readsZ) _mm_store_ps(depth, z.At(x));
    return DepthStencilQuad(setup.merger.depthStencil, unsigned(quad.x), unsigned(quad.y), live, depth,
                            primitive.depthOffset, primitive.counterClockwise);
}

// The loop of pixel_pipeline_diffuse_fill.cpp's ShadeRasterQuadsWith
// (without the specular add and fog), pairs taken where two full quads of
// a row follow each other: the tests per quad (Tests), the pair's merge
// where every pixel of both passed, else each quad's. (A separate template
// from the public one: GCC takes a template's target attribute from its
// first declaration.)
template <bool HasAlpha, bool Blend, bool UnitWeight, bool Tests>
__attribute__((target("avx2"))) uint64_t ShadePairs(const PixelPipelineSetup& setup, const TriangleInterpolants& planes,
                                                    const MergePrimitive& primitive,
                                                    const AttributePlane* const* diffuse, const RasterQuad* quads,
                                                    unsigned count) {
    const ColorTargetView& target = setup.merger.targets[0].view;
    const size_t pitch = target.pitch;
    const bool counting = Tests && setup.occlusionSamples != nullptr;
    const bool readsZ = Tests && setup.merger.depthStencil.run != nullptr;
    FillPlaneLanes color[4] = {FillPlaneLanes(*diffuse[0]), FillPlaneLanes(*diffuse[1]), FillPlaneLanes(*diffuse[2]),
                               FillPlaneLanes(*diffuse[3])};
    FillPlaneLanes weight(planes.weight), z(planes.z);
    PlanePair colorPair[4], weightPair;
    const __m128 minimumWeight = _mm_set1_ps(planes.minimumWeight), one = _mm_set1_ps(1.0f);
    const __m256 minimumWeight8 = _mm256_set1_ps(planes.minimumWeight), one8 = _mm256_set1_ps(1.0f);
    uint64_t passed = 0;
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
            if (readsZ) z.Row(y);
        }
        uint8_t* const row0 = target.data + size_t(quad.y) * pitch + size_t(quad.x) * 4;
        const RasterQuad* next = q + 1 < count ? &quads[q + 1] : nullptr;
        if (live == kFullQuad && next && (next->coverage & kFullQuad) == kFullQuad && next->y == quad.y &&
            next->x == quad.x + 2) {
            // Lanes 0-3: this quad's x, lanes 4-7: the next one's, each as
            // FillPixelX gives it for that quad.
            const __m128 x0 = FillPixelX(quad.x, planes.originX), x1 = FillPixelX(next->x, planes.originX);
            const __m256 x = Both(x0, x1);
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
            ++q;
            QuadMask first = kFullQuad, second = kFullQuad;
            if constexpr (Tests) {
                // Distinct pixels: the two quads' tests are independent.
                first = TestQuad(setup, primitive, z, readsZ, quad, kFullQuad, x0);
                second = TestQuad(setup, primitive, z, readsZ, *next, kFullQuad, x1);
            }
            if (first == kFullQuad && second == kFullQuad) {
                MergePair<HasAlpha, Blend, false>(row0, pitch, r, g, b, a);
                passed += 2 * kQuadPixels;
                continue;
            }
            if (first) {
                MergeOne<HasAlpha, Blend, false>(row0, pitch, first, _mm256_castps256_ps128(r),
                                                 _mm256_castps256_ps128(g), _mm256_castps256_ps128(b),
                                                 _mm256_castps256_ps128(a));
            }
            if (second) {
                MergeOne<HasAlpha, Blend, false>(row0 + 8, pitch, second, _mm256_extractf128_ps(r, 1),
                                                 _mm256_extractf128_ps(g, 1), _mm256_extractf128_ps(b, 1),
                                                 _mm256_extractf128_ps(a, 1));
            }
            passed += unsigned(__builtin_popcount(first) + __builtin_popcount(second));
            continue;
        }
        // One quad: the SSE2 form's steps (MergeFillQuad).
        const __m128 x = FillPixelX(quad.x, planes.originX);
        __m128 r = color[0].At(x), g = color[1].At(x), b = color[2].At(x), a = color[3].At(x);
        FillDiffuseColor<UnitWeight>(UnitWeight ? one : FillInverseWeight(weight.At(x), minimumWeight), r, g, b, a);
        QuadMask written = live;
        if constexpr (Tests) {
            written = TestQuad(setup, primitive, z, readsZ, quad, live, x);
            if (!written) continue;
        }
        MergeOne<HasAlpha, Blend, false>(row0, pitch, written, r, g, b, a);
        passed += unsigned(__builtin_popcount(written));
    }
    return counting ? passed : 0;
}

}  // namespace

template <bool HasAlpha, bool Blend, bool UnitWeight, bool Tests>
uint64_t ShadeDiffuseFillQuadPairs(const PixelPipelineSetup& setup, const TriangleInterpolants& planes,
                                   const MergePrimitive& primitive, const AttributePlane* const* diffuse,
                                   const RasterQuad* quads, unsigned count) {
    return ShadePairs<HasAlpha, Blend, UnitWeight, Tests>(setup, planes, primitive, diffuse, quads, count);
}

#else  // no pair form: never called (FillQuadPairsEnabled() is false)

template <bool HasAlpha, bool Blend, bool UnitWeight, bool Tests>
uint64_t ShadeDiffuseFillQuadPairs(const PixelPipelineSetup&, const TriangleInterpolants&, const MergePrimitive&,
                                   const AttributePlane* const*, const RasterQuad*, unsigned) {
    return 0;
}

#endif

#define SOFT9_FILL_PAIRS_FORM(HasAlpha, Blend, UnitWeight, Tests)                                                \
    template uint64_t ShadeDiffuseFillQuadPairs<HasAlpha, Blend, UnitWeight, Tests>(                            \
        const PixelPipelineSetup&, const TriangleInterpolants&, const MergePrimitive&, const AttributePlane* const*, \
        const RasterQuad*, unsigned);
#define SOFT9_FILL_PAIRS_FORMS(HasAlpha, Blend)          \
    SOFT9_FILL_PAIRS_FORM(HasAlpha, Blend, true, true)   \
    SOFT9_FILL_PAIRS_FORM(HasAlpha, Blend, true, false)  \
    SOFT9_FILL_PAIRS_FORM(HasAlpha, Blend, false, true)  \
    SOFT9_FILL_PAIRS_FORM(HasAlpha, Blend, false, false)
SOFT9_FILL_PAIRS_FORMS(true, true)
SOFT9_FILL_PAIRS_FORMS(true, false)
SOFT9_FILL_PAIRS_FORMS(false, true)
SOFT9_FILL_PAIRS_FORMS(false, false)
#undef SOFT9_FILL_PAIRS_FORMS
#undef SOFT9_FILL_PAIRS_FORM

}  // namespace soft9
