#include "api/pixel_state.h"

#include <algorithm>

namespace soft9 {

namespace {

ColorTargetView ColorView(Surface& surface) {
    return {surface.Data(), surface.Pitch(), surface.Width(), surface.Desc().Height, surface.Format(),
            surface.SampleCount() > 1 ? surface.SampleStride() : 0};
}

TextureType TypeOf(D3DRESOURCETYPE type) {
    if (type == D3DRTYPE_CUBETEXTURE) return TextureType::Cube;
    if (type == D3DRTYPE_VOLUMETEXTURE) return TextureType::Volume;
    return TextureType::Texture2D;
}

void DescribeTexture(TextureBase& texture, const PALETTEENTRY* palette, TextureView* view) {
    const TextureSpec& spec = texture.Spec();
    view->format = spec.format;
    view->type = TypeOf(spec.type);
    view->levelCount = std::min<unsigned>(spec.levels, TextureView::kMaxLevels);
    view->palette = palette;
    view->shadow = texture.SamplingShadow();
    for (UINT face = 0; face < texture.Faces() && face < TextureView::kMaxFaces; ++face) {
        for (unsigned level = 0; level < view->levelCount; ++level) {
            const LevelMemory memory = texture.Level(face, level);
            view->levels[face][level] = {memory.data, memory.rowPitch, memory.slicePitch, memory.width,
                                         memory.height, memory.depth};
        }
    }
}

// Projective texturing reads the last counted component (COUNT2 -> y ...);
// without a count (pre-transformed vertices) the fourth.
unsigned ProjectedComponent(DWORD flags) {
    const DWORD count = flags & ~DWORD(D3DTTFF_PROJECTED);
    return (count >= 1 && count <= 4) ? unsigned(count - 1) : 3u;
}

RasterRect ClipRectangle(const PixelStateView& state, const Surface& target) {
    const D3DVIEWPORT9& vp = state.viewport;
    RasterRect clip{int32_t(vp.X), int32_t(vp.Y), int32_t(vp.X + vp.Width), int32_t(vp.Y + vp.Height)};
    clip = Intersect(clip, RasterRect{0, 0, int32_t(target.Width()), int32_t(target.Desc().Height)});
    if (state.renderStates[D3DRS_SCISSORTESTENABLE]) {
        const RECT& r = state.scissorRect;
        clip = Intersect(clip, RasterRect{r.left, r.top, r.right, r.bottom});
    }
    return clip;
}

// A value-initialized setup: the defaults a reused one is reset to.
const PixelPipelineSetup& PristineSetup() {
    static const PixelPipelineSetup* const pristine = new PixelPipelineSetup();
    return *pristine;
}

// Every member of PixelPipelineSetup is listed here: a member added to it
// must be reset too, or a value one draw set would leak into the next. The
// size check below fails to compile when the struct changes, as a reminder.
#if defined(__x86_64__) && defined(__linux__)
static_assert(sizeof(PixelPipelineSetup) == 100704,
              "PixelPipelineSetup changed: update ResetForReuse (pixel_state.cpp) and this size");
#endif

// Makes a setup a previous build filled equal to a new one. That build
// wrote sampling[s] only for stages in its textureReadMask and
// shaderSampling[s] only where it set shader.samplers[s], so only those are
// reset (each 4 KB); every other member is small.
void ResetForReuse(PixelPipelineSetup* setup) {
    const PixelPipelineSetup& pristine = PristineSetup();
    for (unsigned mask = setup->stages.textureReadMask; mask != 0; mask &= mask - 1) {
        const unsigned s = unsigned(__builtin_ctz(mask));
        if (s < kTextureStageCount) setup->sampling[s] = pristine.sampling[s];
    }
    for (unsigned s = 0; s < 16; ++s) {
        if (setup->shader.samplers[s]) setup->shaderSampling[s] = pristine.shaderSampling[s];
    }
    setup->layout = pristine.layout;
    setup->stages = pristine.stages;
    setup->specularEnable = pristine.specularEnable;
    setup->merger = pristine.merger;
    setup->farW = pristine.farW;
    setup->clip = pristine.clip;
    setup->lastPixel = pristine.lastPixel;
    setup->fillMode = pristine.fillMode;
    setup->antialiasedLines = pristine.antialiasedLines;
    setup->pointSprites = pristine.pointSprites;
    setup->wrap = pristine.wrap;
    setup->multisample = pristine.multisample;
    setup->shader = pristine.shader;
    setup->occlusionSamples = pristine.occlusionSamples;
    setup->fill = pristine.fill;
}

}  // namespace

bool TextureFitsSampler(const ShaderInterface& program, unsigned sampler, const TextureBase& texture) {
    if (!program.version.AtLeast(2, 0) || sampler >= 16) return true;
    const D3DRESOURCETYPE type = texture.Spec().type;
    switch (program.samplerTypes[sampler]) {
    case D3DSTT_2D: return type == D3DRTYPE_TEXTURE;
    case D3DSTT_CUBE: return type == D3DRTYPE_CUBETEXTURE;
    case D3DSTT_VOLUME: return type == D3DRTYPE_VOLUMETEXTURE;
    default: return false;
    }
}

void BuildSlotSampling(const PixelStateView& state, unsigned slot, StageSampling* sampling) {
    TextureBase& texture = *state.textures[slot];
    DescribeTexture(texture, state.palette, &sampling->texture);
    SamplerStates samplerStates = SamplerStates::FromArray(state.textureStages.samplers[slot].data());
    // A managed texture's SetLOD caps the most detailed level, as
    // MAXMIPLEVEL does (the larger of the two wins).
    samplerStates.maxMipLevel = std::max<DWORD>(samplerStates.maxMipLevel, texture.GetLODImpl());
    BuildSamplerSetup(sampling->texture, samplerStates, &sampling->sampler);
}

PixelPipelineSetup* BuildPixelPipelineSetup(const PixelStateView& state, std::shared_ptr<PixelPipelineSetup>* store) {
    const DWORD* rs = state.renderStates;
    // ps_3_0 does its own fog: fixed-function fog is not applied after it
    // (ps_3_0 has no fog input to blend by, and vs_3_0 no oFog). The render
    // states are read as if FOGENABLE were FALSE.
    DWORD withoutFog[256];
    if (state.pixelShader && InterfaceOf(*state.pixelShader).version.AtLeast(3, 0)) {
        std::copy(rs, rs + 256, withoutFog);
        withoutFog[D3DRS_FOGENABLE] = FALSE;
        rs = withoutFog;
    }
    Surface* target0 = state.renderTargets[0];
    if (!target0) return nullptr;
    if (*store) {
        ResetForReuse(store->get());
    } else {
        *store = std::make_shared<PixelPipelineSetup>();
    }
    PixelPipelineSetup* const setup = store->get();
    setup->clip = ClipRectangle(state, *target0);
    if (setup->clip.Empty()) return nullptr;

    // Every surface of a draw has the render target's sample count (D3D9:
    // the depth stencil's and the other render targets' multisample type
    // must match it, results are undefined otherwise): soft9 draws nothing
    // when they differ.
    const unsigned samples = target0->SampleCount();
    OutputMergerTargets targets;
    targets.colorCount = 0;
    for (unsigned i = 0; i < kMaxRenderTargets; ++i) {
        if (!state.renderTargets[i]) break;
        Surface& target = *state.renderTargets[i];
        if (target.SampleCount() != samples) return nullptr;
        targets.color[targets.colorCount++] = ColorView(target);
        // Targets "should have the same width and height"; a smaller one
        // bounds the pixels of all (nothing is written outside any).
        setup->clip = Intersect(setup->clip, RasterRect{0, 0, int32_t(target.Width()), int32_t(target.Height())});
    }
    DepthStencilSurfaceView depth;
    if (state.depthStencil) {
        Surface& surface = *state.depthStencil;
        if (surface.SampleCount() != samples) return nullptr;
        depth = {surface.Data(), surface.Pitch(), surface.Width(), surface.Desc().Height, surface.Format(),
                 samples > 1 ? surface.SampleStride() : 0};
        targets.depthStencil = &depth;
        // The depth buffer bounds the pixels too (it must be at least as
        // large as the render target; a smaller one is clipped, not overrun).
        setup->clip = Intersect(setup->clip, RasterRect{0, 0, int32_t(depth.width), int32_t(depth.height)});
    }

    // W-friendly projections (spec partC C.10: _34 == 1) make fog and the
    // w-buffer use eye w; the far plane's w normalizes the w-buffer.
    const D3DMATRIX& projection = state.fixedFunction.projection;
    const bool wFriendly = projection._34 == 1.0f;
    setup->farW = (wFriendly && projection._33 != 1.0f && projection._43 != 0.0f)
                      ? std::max(projection._43 / (1.0f - projection._33), 1e-6f)
                      : 1.0f;
    OutputMergerDrawInputs inputs;
    inputs.fogUsesW = wFriendly;
    // The vertex stage's fog factor (vertex fog, or specular alpha for
    // pre-transformed vertices) is blended whenever fog is on without a
    // table mode; it is 1 where no vertex fog was computed.
    inputs.vertexFog = rs[D3DRS_FOGENABLE] && rs[D3DRS_FOGTABLEMODE] == D3DFOG_NONE;
    if (!BuildOutputMergerSetup(rs, targets, inputs, &setup->merger)) return nullptr;
    if (samples > 1) {
        MultisampleSetup& ms = setup->multisample;
        ms.samples = samples;
        ms.pattern = StandardSamplePattern(samples);
        ms.perSampleCoverage = rs[D3DRS_MULTISAMPLEANTIALIAS] != FALSE;
        // D3DRS_MULTISAMPLEMASK: bit s enables the writes of sample s; a
        // non-maskable surface ignores it.
        ms.sampleMask = target0->Desc().MultiSampleType == D3DMULTISAMPLE_NONMASKABLE ? 0xFFFFFFFFu
                                                                                      : rs[D3DRS_MULTISAMPLEMASK];
        ms.sampleMergers.reserve(samples);
        for (unsigned s = 0; s < samples; ++s) ms.sampleMergers.push_back(MergerSetupForSample(setup->merger, s));
    }

    unsigned boundMask = 0;
    for (unsigned s = 0; s < kTextureStageCount; ++s) {
        if (state.textures[s]) boundMask |= 1u << s;
    }
    setup->stages = BuildTextureStageSetup(state.textureStages.stages, rs[D3DRS_TEXTUREFACTOR], boundMask);
    // Interpolate only what the pixel stages read: every varying costs a
    // plane evaluation and a divide per pixel.
    setup->specularEnable = rs[D3DRS_SPECULARENABLE] != FALSE;
    setup->layout.activeVaryings = 1u << kVaryingDiffuse;
    if (setup->specularEnable || setup->stages.readsSpecular) setup->layout.activeVaryings |= 1u << kVaryingSpecular;
    if (inputs.vertexFog) setup->layout.activeVaryings |= 1u << kVaryingFog;
    if (state.pixelShader) {
        // The shader replaces the stages: it reads the varyings it declares
        // and samples the samplers it uses (sampler states apply, stage
        // states do not).
        PixelShaderSetup& shader = setup->shader;
        LinkPixelShaderInputs(*state.pixelShader, &shader);
        shader.constants = state.pixelConstants;
        shader.cullMode = rs[D3DRS_CULLMODE];
        setup->specularEnable = false;
        setup->layout.activeVaryings = shader.readVaryings | (inputs.vertexFog ? 1u << kVaryingFog : 0u);
        const ShaderInterface& io = InterfaceOf(*state.pixelShader);
        for (unsigned s = 0; s < 16; ++s) {
            if (!((io.samplerMask >> s) & 1u) || !state.textures[s]) continue;
            if (!TextureFitsSampler(io, s, *state.textures[s])) continue;  // reads as unbound
            BuildSlotSampling(state, s, &setup->shaderSampling[s]);
            shader.samplers[s] = &setup->shaderSampling[s].sampler;
        }
    } else {
        for (unsigned s = 0; s < kTextureStageCount; ++s) {
            if (!((setup->stages.textureReadMask >> s) & 1u) || !state.textures[s]) continue;
            StageSampling& sampling = setup->sampling[s];
            BuildSlotSampling(state, s, &sampling);
            const DWORD flags = state.textureStages.stages[s][D3DTSS_TEXTURETRANSFORMFLAGS];
            sampling.projected = (flags & D3DTTFF_PROJECTED) != 0;
            sampling.projectedComponent = ProjectedComponent(flags);
            setup->layout.activeVaryings |= 1u << (kVaryingTexCoord0 + s);
        }
    }
    setup->layout.flatVaryings = rs[D3DRS_SHADEMODE] == D3DSHADE_FLAT ? kFlatShadedVaryings : 0;
    setup->lastPixel = rs[D3DRS_LASTPIXEL] != FALSE;
    // A D3DRS_FILLMODE outside D3DFILLMODE fills solid (the default; D3D9
    // leaves it undefined). The renderer treats every non-SOLID value as a
    // conversion to points or lines, and an unknown one converted to
    // triangles again without end (docs/robustness.md, finding 4).
    const DWORD fillMode = rs[D3DRS_FILLMODE];
    setup->fillMode = fillMode == D3DFILL_POINT || fillMode == D3DFILL_WIREFRAME ? fillMode : DWORD(D3DFILL_SOLID);
    setup->antialiasedLines = rs[D3DRS_ANTIALIASEDLINEENABLE] != FALSE;
    setup->pointSprites.spriteEnable = rs[D3DRS_POINTSPRITEENABLE] != FALSE;
    for (unsigned set = 0; set < kMaxTextureCoordinateSets; ++set)
        setup->wrap.wrapMasks[set] = uint8_t(rs[D3DRS_WRAP0 + set] & 0xf);
    setup->fill = ChooseFillPath(*setup);  // last: it reads the members above
    return setup;
}

}  // namespace soft9
