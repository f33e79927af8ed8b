#include "core/raster/output_merger.h"

namespace soft9 {
namespace {

float StateFloat(const DWORD* states, D3DRENDERSTATETYPE state) { return __builtin_bit_cast(float, states[state]); }
bool StateBool(const DWORD* states, D3DRENDERSTATETYPE state) { return states[state] != 0; }

}  // namespace

bool BuildOutputMergerSetup(const DWORD* rs, const OutputMergerTargets& targets, const OutputMergerDrawInputs& inputs,
                            OutputMergerSetup* setup) {
    *setup = OutputMergerSetup{};

    PixelFogState fog;
    fog.fogEnable = StateBool(rs, D3DRS_FOGENABLE);
    fog.tableMode = rs[D3DRS_FOGTABLEMODE];
    fog.vertexFog = inputs.vertexFog;
    fog.color = rs[D3DRS_FOGCOLOR];
    fog.start = StateFloat(rs, D3DRS_FOGSTART);
    fog.end = StateFloat(rs, D3DRS_FOGEND);
    fog.density = StateFloat(rs, D3DRS_FOGDENSITY);
    fog.useW = inputs.fogUsesW;
    setup->fog = MakePixelFogSetup(fog);

    setup->alphaTest =
        MakeAlphaTestSetup(StateBool(rs, D3DRS_ALPHATESTENABLE), rs[D3DRS_ALPHAFUNC], rs[D3DRS_ALPHAREF]);

    DepthStencilState ds;
    ds.zEnable = rs[D3DRS_ZENABLE];
    ds.zFunc = rs[D3DRS_ZFUNC];
    ds.zWriteEnable = StateBool(rs, D3DRS_ZWRITEENABLE);
    ds.depthBias = StateFloat(rs, D3DRS_DEPTHBIAS);
    ds.slopeScaleDepthBias = StateFloat(rs, D3DRS_SLOPESCALEDEPTHBIAS);
    ds.stencilEnable = StateBool(rs, D3DRS_STENCILENABLE);
    ds.twoSidedStencil = StateBool(rs, D3DRS_TWOSIDEDSTENCILMODE);
    ds.clockwise = {rs[D3DRS_STENCILFUNC], rs[D3DRS_STENCILFAIL], rs[D3DRS_STENCILZFAIL], rs[D3DRS_STENCILPASS]};
    ds.counterClockwise = {rs[D3DRS_CCW_STENCILFUNC], rs[D3DRS_CCW_STENCILFAIL], rs[D3DRS_CCW_STENCILZFAIL],
                           rs[D3DRS_CCW_STENCILPASS]};
    ds.stencilRef = rs[D3DRS_STENCILREF];
    ds.stencilMask = rs[D3DRS_STENCILMASK];
    ds.stencilWriteMask = rs[D3DRS_STENCILWRITEMASK];
    if (!MakeDepthStencilSetup(ds, targets.depthStencil, &setup->depthStencil)) return false;
    setup->compareW = ds.zEnable == D3DZB_USEW;

    BlendState blend;
    blend.enable = StateBool(rs, D3DRS_ALPHABLENDENABLE);
    blend.srcBlend = rs[D3DRS_SRCBLEND];
    blend.destBlend = rs[D3DRS_DESTBLEND];
    blend.blendOp = rs[D3DRS_BLENDOP];
    blend.separateAlpha = StateBool(rs, D3DRS_SEPARATEALPHABLENDENABLE);
    blend.srcBlendAlpha = rs[D3DRS_SRCBLENDALPHA];
    blend.destBlendAlpha = rs[D3DRS_DESTBLENDALPHA];
    blend.blendOpAlpha = rs[D3DRS_BLENDOPALPHA];
    blend.blendFactor = rs[D3DRS_BLENDFACTOR];

    static constexpr D3DRENDERSTATETYPE kWriteMaskStates[kMaxRenderTargets] = {
        D3DRS_COLORWRITEENABLE, D3DRS_COLORWRITEENABLE1, D3DRS_COLORWRITEENABLE2, D3DRS_COLORWRITEENABLE3};
    const bool srgb = StateBool(rs, D3DRS_SRGBWRITEENABLE);
    const unsigned count = targets.colorCount < kMaxRenderTargets ? targets.colorCount : kMaxRenderTargets;
    for (unsigned t = 0; t < count; ++t) {
        if (!MakeColorTargetSetup(targets.color[t], rs[kWriteMaskStates[t]], srgb, &setup->targets[t])) return false;
        setup->blend[t] = MakeBlendSetup(blend, !setup->targets[t].isFloat);
    }
    setup->targetCount = count;
    return true;
}

namespace {

// The two parts of MergeQuad, forced inline so that the single-sample
// MergeQuad compiles to one routine as before the split.
[[gnu::always_inline]] inline QuadMask PixelTests(const OutputMergerSetup& setup, QuadFragments* fragments) {
    const QuadMask live = fragments->coverage & kFullQuad;
    if (!live) return 0;
    QuadColor& color0 = fragments->color[0];
    PixelFogQuad(setup.fog, fragments->z, fragments->w, fragments->fog, &color0);
    return AlphaTestQuad(setup.alphaTest, color0.a, live);
}

[[gnu::always_inline]] inline QuadMask SampleTestsAndWrites(const OutputMergerSetup& setup,
                                                           const MergePrimitive& primitive,
                                                           QuadFragments* fragments, QuadMask live,
                                                           const float* depth) {
    live = DepthStencilQuad(setup.depthStencil, fragments->x, fragments->y, live, depth, primitive.depthOffset,
                            primitive.counterClockwise);
    if (!live) return 0;
    for (unsigned t = 0; t < setup.targetCount; ++t) {
        const ColorTargetSetup& target = setup.targets[t];
        if ((target.writeMask & 0xFu) == 0) continue;
        const BlendSetup& blend = setup.blend[t];
        QuadColor& source = fragments->color[t];
        if (blend.sourceAlphaOver && CanBlendSourceAlphaOver(target)) {
            // Clamps, loads, blends and stores in one pass.
            BlendSourceAlphaOverQuad(target, fragments->x, fragments->y, live, source);
            continue;
        }
        if (!blend.enabled && blend.clampToUnit && CanBlendSourceAlphaOver(target)) {
            WriteSourceQuad(target, fragments->x, fragments->y, live, source);  // clamps and stores in one pass
            continue;
        }
        ClampSourceQuad(blend, &source);  // idempotent: a second sample clamps again harmlessly
        if (blend.enabled) {
            QuadColor destination = source;  // defined values in the lanes not loaded
            LoadColorQuad(target, fragments->x, fragments->y, live, &destination);
            QuadColor result;
            BlendQuad(blend, source, destination, &result);
            StoreColorQuad(target, fragments->x, fragments->y, live, result);
        } else {
            StoreColorQuad(target, fragments->x, fragments->y, live, source);
        }
    }
    return live;
}

}  // namespace

QuadMask MergeQuadPixelTests(const OutputMergerSetup& setup, QuadFragments* fragments) {
    return PixelTests(setup, fragments);
}

QuadMask MergeQuadSample(const OutputMergerSetup& setup, const MergePrimitive& primitive, QuadFragments* fragments,
                         QuadMask live, const float* depth) {
    return SampleTestsAndWrites(setup, primitive, fragments, live, depth);
}

QuadMask MergeQuad(const OutputMergerSetup& setup, const MergePrimitive& primitive, QuadFragments* fragments) {
    const QuadMask live = PixelTests(setup, fragments);
    if (!live) return 0;
    return SampleTestsAndWrites(setup, primitive, fragments, live,
                                setup.compareW ? fragments->wDepth : fragments->z);
}

OutputMergerSetup MergerSetupForSample(const OutputMergerSetup& setup, unsigned sample) {
    OutputMergerSetup copy = setup;
    for (unsigned t = 0; t < copy.targetCount; ++t) {
        ColorTargetView& view = copy.targets[t].view;
        if (view.data) view.data += size_t(sample) * view.sampleStride;
    }
    DepthStencilSurfaceView& depth = copy.depthStencil.surface;
    if (depth.data) depth.data += size_t(sample) * depth.sampleStride;
    return copy;
}

}  // namespace soft9
