// The output merger of the fused fill paths (pixel_pipeline_diffuse_fill,
// pixel_pipeline_texture_fill): for a merger with no fog, no alpha test, no
// w-buffer and one A8R8G8B8 / X8R8G8B8 target with every channel written
// and no sRGB, blending off or SRCALPHA / INVSRCALPHA ADD, the merger's
// steps after the pixel stage on a quad whose source color is in SSE2
// registers: depth/stencil as the merger runs it, then the blend or the
// store (argb_quad_simd.h, the formulas of output_merger_target.cpp), so the
// same bits as MergeQuad.
#pragma once

#include "core/raster/output_merger.h"
#include "core/raster/triangle_interpolants.h"

#include <atomic>
#include <cstdint>

#if defined(__SSE2__)
#include "core/raster/argb_quad_simd.h"
#endif

namespace soft9 {

// BlendArgbAlphaOne: BlendSetup::sourceAlphaOverAlphaOne into A8R8G8B8 (into
// X8R8G8B8, whose alpha is not kept, it is BlendXrgb).
enum class FillMergePath : uint8_t { None, BlendArgb, BlendXrgb, WriteArgb, WriteXrgb, BlendArgbAlphaOne };

// Which of the fused merges `merger` allows (None: the general merger).
inline FillMergePath FillMergePathOf(const OutputMergerSetup& merger) {
    if (merger.fog.kind != PixelFogKind::None || merger.alphaTest.enabled || merger.compareW ||
        merger.targetCount != 1)
        return FillMergePath::None;
    const ColorTargetSetup& target = merger.targets[0];
    if (!CanBlendSourceAlphaOver(target)) return FillMergePath::None;  // A/X8R8G8B8, all channels, no sRGB
    const BlendSetup& blend = merger.blend[0];
    const bool hasAlpha = target.path == ColorTargetPath::Argb8888;
    if (blend.sourceAlphaOver) return hasAlpha ? FillMergePath::BlendArgb : FillMergePath::BlendXrgb;
    if (blend.sourceAlphaOverAlphaOne) return hasAlpha ? FillMergePath::BlendArgbAlphaOne : FillMergePath::BlendXrgb;
    if (!blend.enabled && blend.clampToUnit) return hasAlpha ? FillMergePath::WriteArgb : FillMergePath::WriteXrgb;
    return FillMergePath::None;
}

// Whether the fused loops need their per-quad depth/stencil test and counting.
inline bool FillNeedsTests(const OutputMergerSetup& merger, const std::atomic<uint64_t>* occlusionSamples) {
    return merger.depthStencil.run != nullptr || occlusionSamples != nullptr;
}

#if defined(__SSE2__)

// One quad whose saturated source color is r, g, b, a: depth/stencil (when
// Tests), then the blend (AlphaOne: BlendArgbAlphaOne's) or the store.
// Returns the pixels written.
template <bool HasAlpha, bool Blend, bool Tests, bool AlphaOne = false>
[[gnu::always_inline]] inline QuadMask MergeFillQuad(const OutputMergerSetup& merger, const MergePrimitive& primitive,
                                                     unsigned x, unsigned y, QuadMask live, const float* z, __m128 r,
                                                     __m128 g, __m128 b, __m128 a) {
    if constexpr (Tests) {
        live = DepthStencilQuad(merger.depthStencil, x, y, live, z, primitive.depthOffset, primitive.counterClockwise);
        if (!live) return 0;
    }
    const ColorTargetView& target = merger.targets[0].view;
    uint8_t* const row0 = target.data + size_t(y) * target.pitch + size_t(x) * 4;
    __m128i packed;
    if constexpr (Blend) {
        packed = BlendSourceAlphaOverLanes<HasAlpha, AlphaOne>(LoadArgbQuadAt(row0, target.pitch, live), r, g, b, a);
    } else {
        packed = PackSaturatedArgb<HasAlpha>(r, g, b, a);
    }
    StoreArgbQuadAt(row0, target.pitch, live, packed);
    return live;
}

// A plane's values at the four pixels, (atOrigin + ddx * x) + ddy * y as
// InterpolateQuad's EvaluateInto computes them; ddy * y is the same for
// every quad of a row (Row), so it is computed when the row changes.
struct FillPlaneLanes {
    __m128 atOrigin, ddx, ddy, row;
    FillPlaneLanes() = default;
    explicit FillPlaneLanes(const AttributePlane& plane)
        : atOrigin(_mm_set1_ps(plane.atOrigin)), ddx(_mm_set1_ps(plane.ddx)), ddy(_mm_set1_ps(plane.ddy)),
          row(_mm_setzero_ps()) {}
    void Row(__m128 y) { row = _mm_mul_ps(ddy, y); }
    __m128 At(__m128 x) const { return _mm_add_ps(_mm_add_ps(atOrigin, _mm_mul_ps(ddx, x)), row); }
};

// Pixel i of a quad is (x + (i & 1), y + (i >> 1)) relative to the planes'
// origin: dx + 0 is dx bit for bit (a converted integer is never -0), so
// these are InterpolateQuad's {dx, dx + 1, dx, dx + 1} and {dy, dy, dy + 1,
// dy + 1}.
inline __m128 FillPixelX(int32_t quadX, int32_t originX) {
    return _mm_add_ps(_mm_set1_ps(static_cast<float>(quadX - originX)), _mm_setr_ps(0.0f, 1.0f, 0.0f, 1.0f));
}
inline __m128 FillPixelY(int32_t quadY, int32_t originY) {
    return _mm_add_ps(_mm_set1_ps(static_cast<float>(quadY - originY)), _mm_setr_ps(0.0f, 0.0f, 1.0f, 1.0f));
}

#endif  // __SSE2__

}  // namespace soft9
