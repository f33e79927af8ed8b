// The output merger of the fused fill paths (pixel_pipeline_diffuse_fill,
// pixel_pipeline_texture_fill): for a merger with no alpha test, no
// w-buffer and one A8R8G8B8 / X8R8G8B8 target with every channel written
// and no sRGB, blending off or SRCALPHA / INVSRCALPHA ADD, the merger's
// steps after the pixel stage on a quad whose source color is in SSE2
// registers: fog (FillFog, pixel_fog.cpp's formulas), depth/stencil as the
// merger runs it, then the blend or the store (argb_quad_simd.h, the
// formulas of output_merger_target.cpp), so the same bits as MergeQuad.
#pragma once

#include "core/geometry/ff_fog_and_point_size.h"
#include "core/raster/output_merger.h"
#include "core/raster/triangle_interpolants.h"

#include <atomic>
#include <cstdint>

#if defined(__SSE2__)
#include "core/raster/argb_quad_simd.h"
#include "core/raster/quad_simd.h"
#endif

namespace soft9 {

// BlendArgbAlphaOne: BlendSetup::sourceAlphaOverAlphaOne into A8R8G8B8 (into
// X8R8G8B8, whose alpha is not kept, it is BlendXrgb).
enum class FillMergePath : uint8_t { None, BlendArgb, BlendXrgb, WriteArgb, WriteXrgb, BlendArgbAlphaOne };

// Which of the fused merges `merger` allows (None: the general merger).
inline FillMergePath FillMergePathOf(const OutputMergerSetup& merger) {
    if (merger.alphaTest.enabled || merger.compareW || merger.targetCount != 1)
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

// InterpolatePerspective's 1 / q at the pixels: q clamped to minimumWeight
// (q > min ? q : min is MAXPS(q, min)), then 1 / q.
inline __m128 FillInverseWeight(__m128 q, __m128 minimumWeight) {
    return _mm_div_ps(_mm_set1_ps(1.0f), _mm_max_ps(q, minimumWeight));
}

// The interpolated diffuse color as ColorsFromVarying gives it: v * (1 / q)
// (not where UnitWeight: q is 1), then saturated (the one-stage
// selection's clamp leaves a saturated value as it is).
template <bool UnitWeight>
[[gnu::always_inline]] inline void FillDiffuseColor(__m128 inverseQ, __m128& r, __m128& g, __m128& b, __m128& a) {
    if constexpr (!UnitWeight) {
        r = _mm_mul_ps(r, inverseQ);
        g = _mm_mul_ps(g, inverseQ);
        b = _mm_mul_ps(b, inverseQ);
        a = _mm_mul_ps(a, inverseQ);
    }
    r = SaturateLanes(r);
    g = SaturateLanes(g);
    b = SaturateLanes(b);
    a = SaturateLanes(a);
}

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

// The merger's fog (PixelFogQuad) on a quad's color in registers, the same
// IEEE operations in the same order: the factor (FogFactor's formulas for
// table fog from z or w, the saturated interpolated factor for vertex fog),
// then fog + f * (color - fog) on r, g, b.
class FillFog {
public:
    FillFog() = default;  // no fog
    explicit FillFog(const PixelFogSetup& fog)
        : setup_(fog), on_(fog.kind != PixelFogKind::None),
          linearStep_(fog.kind == PixelFogKind::Table && fog.tableMode == D3DFOG_LINEAR && fog.end == fog.start),
          linear_(fog.kind == PixelFogKind::Table && fog.tableMode == D3DFOG_LINEAR && !linearStep_),
          end_(_mm_set1_ps(fog.end)), range_(_mm_set1_ps(fog.end - fog.start)), colorR_(_mm_set1_ps(fog.colorR)),
          colorG_(_mm_set1_ps(fog.colorG)), colorB_(_mm_set1_ps(fog.colorB)) {}

    bool on() const { return on_; }
    bool table() const { return setup_.kind == PixelFogKind::Table; }
    bool fromZ() const { return table() && !setup_.useW; }
    bool fromW() const { return table() && setup_.useW; }

    // Table fog's factor at the pixels' distance (depth-buffer z or eye w).
    __m128 TableFactor(__m128 distance) const {
        if (linear_) return SaturateLanes(_mm_div_ps(_mm_sub_ps(end_, distance), range_));
        if (linearStep_) return _mm_and_ps(_mm_cmplt_ps(distance, end_), _mm_set1_ps(1.0f));  // d < end ? 1 : 0
        // EXP and EXP2: std::exp per pixel, FogFactor itself.
        alignas(16) float d[4], f[4];
        _mm_store_ps(d, distance);
        for (unsigned i = 0; i < 4; ++i) f[i] = FogFactor(setup_.tableMode, d[i], setup_.start, setup_.end, setup_.density);
        return _mm_load_ps(f);
    }

    // Vertex fog's factor: the interpolated one saturated (NaN -> 0).
    static __m128 VertexFactor(__m128 interpolated) { return SaturateLanes(interpolated); }

    void Blend(__m128 factor, __m128& r, __m128& g, __m128& b) const {
        r = _mm_add_ps(colorR_, _mm_mul_ps(factor, _mm_sub_ps(r, colorR_)));
        g = _mm_add_ps(colorG_, _mm_mul_ps(factor, _mm_sub_ps(g, colorG_)));
        b = _mm_add_ps(colorB_, _mm_mul_ps(factor, _mm_sub_ps(b, colorB_)));
    }

private:
    PixelFogSetup setup_;
    bool on_ = false, linearStep_ = false, linear_ = false;
    __m128 end_, range_, colorR_, colorG_, colorB_;
};

// Eye w as StartFragments derives it from the interpolated rhw: 1 / rhw,
// 0 where rhw is 0.
inline __m128 FillEyeW(__m128 rhw) {
    return _mm_and_ps(_mm_div_ps(_mm_set1_ps(1.0f), rhw), _mm_cmpneq_ps(rhw, _mm_setzero_ps()));
}

// The merger's fog for a fused path's batch: FillFog and the planes it
// reads besides z: rhw (table fog from w) or the interpolated fog factor
// (vertex fog; 1 when the draw interpolates none, as StartFragments gives).
struct FillFogPlanes {
    FillFog fog;  // off until Init
    FillPlaneLanes rhw, factor;
    bool factorPlane = false;  // vertex fog with the factor interpolated

    // False when the fog factor is a varying but no plane carries it.
    bool Init(const PixelFogSetup& setup, const InterpolantLayout& layout, const TriangleInterpolants& planes) {
        fog = FillFog(setup);
        if (fog.fromW()) rhw = FillPlaneLanes(planes.rhw);
        if (setup.kind != PixelFogKind::Vertex || !((layout.activeVaryings >> kVaryingFog) & 1u)) return true;
        for (unsigned j = 0; j < planes.perspectiveCount; ++j) {
            if (planes.perspectiveComponent[j] == kVaryingFog * 4) {
                factor = FillPlaneLanes(planes.perspective[j]);
                factorPlane = true;
                return true;
            }
        }
        return false;
    }
    bool on() const { return fog.on(); }
    bool fromZ() const { return fog.fromZ(); }
    void Row(__m128 y) {
        if (fog.fromW()) rhw.Row(y);
        if (factorPlane) factor.Row(y);
    }
    // The merger's fog on r, g, b at the quad's pixels x; z: their
    // depth-buffer z (read for table fog from z); inverseQ: 1 / q (read
    // when not UnitWeight).
    template <bool UnitWeight>
    [[gnu::always_inline]] void Apply(__m128 x, __m128 z, __m128 inverseQ, __m128& r, __m128& g, __m128& b) const {
        fog.Blend(Factor<UnitWeight>(x, z, inverseQ), r, g, b);
    }

private:
    template <bool UnitWeight>
    [[gnu::always_inline]] __m128 Factor(__m128 x, __m128 z, __m128 inverseQ) const {
        if (fog.fromZ()) return fog.TableFactor(z);
        if (fog.fromW()) return fog.TableFactor(FillEyeW(rhw.At(x)));
        if (!factorPlane) return FillFog::VertexFactor(_mm_set1_ps(1.0f));
        __m128 value = factor.At(x);
        if constexpr (!UnitWeight) value = _mm_mul_ps(value, inverseQ);
        return FillFog::VertexFactor(value);
    }
};

// D3DRS_SPECULARENABLE's AddSpecularColor on a saturated color in
// registers: std::clamp(c + s, 0, 1) per channel (ClampUnitLanes).
inline void AddFillSpecular(__m128 sr, __m128 sg, __m128 sb, __m128& r, __m128& g, __m128& b) {
    r = ClampUnitLanes(_mm_add_ps(r, sr));
    g = ClampUnitLanes(_mm_add_ps(g, sg));
    b = ClampUnitLanes(_mm_add_ps(b, sb));
}

#endif  // __SSE2__

}  // namespace soft9
