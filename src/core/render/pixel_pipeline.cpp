#include "core/render/pixel_pipeline.h"

#include "core/render/pixel_pipeline_diffuse_fill.h"
#include "core/render/pixel_pipeline_fill_merge.h"
#include "core/render/pixel_pipeline_shader_fill.h"
#include "core/render/pixel_pipeline_texture_fill.h"
#include "core/raster/quad_simd.h"

#include <algorithm>
#include <cstddef>
#include <optional>

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace soft9 {

namespace {

// A varying slot's four components at the quad's pixels, as colors
// saturated to 0..1 (NaN -> 0).
void ColorsFromVarying(const QuadInterpolants& quad, unsigned slot, StageColors* out) {
    SaturateFour(quad.varying[slot * 4 + 0], out->r);
    SaturateFour(quad.varying[slot * 4 + 1], out->g);
    SaturateFour(quad.varying[slot * 4 + 2], out->b);
    SaturateFour(quad.varying[slot * 4 + 3], out->a);
}

// Four floats, in one register where there is SSE2 (std::copy of four
// becomes a memcpy call).
inline void CopyFour(const float* in, float* out) {
#if defined(__SSE2__)
    _mm_storeu_ps(out, _mm_loadu_ps(in));
#else
    for (unsigned i = 0; i < 4; ++i) out[i] = in[i];
#endif
}

void SampleStage(const StageSampling& sampling, const QuadInterpolants& quad, unsigned stage,
                 const StageColors* perturbingTexel, const BumpEnvironment* bump, StageColors* out) {
    const unsigned slot = kVaryingTexCoord0 + stage;
    // The sampler writes StageColors' channel rows (SampleQuadChannels).
    static_assert(offsetof(StageColors, g) == kTextureStageLanes * sizeof(float) &&
                      offsetof(StageColors, a) == 3 * kTextureStageLanes * sizeof(float),
                  "StageColors is four channel rows of the quad's lanes");
    if (!sampling.projected && !perturbingTexel) {
        // The coordinates as interpolated: straight from the quad's rows.
        SampleQuadChannels(sampling.sampler, quad.varying[slot * 4 + 0], quad.varying[slot * 4 + 1],
                           quad.varying[slot * 4 + 2], out->r, kTextureStageLanes);
        return;
    }
    float u[4], v[4], w[4];
    for (unsigned i = 0; i < 4; ++i) {
        u[i] = quad.varying[slot * 4 + 0][i];
        v[i] = quad.varying[slot * 4 + 1][i];
        w[i] = quad.varying[slot * 4 + 2][i];
    }
    if (sampling.projected) {
        const float* q = quad.varying[slot * 4 + sampling.projectedComponent];
        for (unsigned i = 0; i < 4; ++i) {
            const float inverse = q[i] != 0.0f ? 1.0f / q[i] : 0.0f;
            u[i] *= inverse;
            v[i] *= inverse;
            w[i] *= inverse;
        }
    }
    if (perturbingTexel) PerturbBumpCoordinates(*bump, *perturbingTexel, u, v);
    SampleQuadChannels(sampling.sampler, u, v, w, out->r, kTextureStageLanes);
}

// The fragments of a quad before the pixel stage's color: position,
// coverage, depth, w (when readsW; 0 otherwise, never read then) and the
// fog factor.
void StartFragments(const PixelPipelineSetup& setup, const QuadInterpolants& quad, int32_t x, int32_t y,
                    uint32_t coverage, bool readsFog, bool readsW, QuadFragments* fragments) {
    fragments->x = unsigned(x);
    fragments->y = unsigned(y);
    fragments->coverage = coverage;
    const float* fog = quad.varying[kVaryingFog * 4];
    for (unsigned i = 0; i < 4; ++i) fragments->z[i] = quad.z[i];
    if (readsFog) {
        for (unsigned i = 0; i < 4; ++i) fragments->fog[i] = fog[i];
    } else {
        for (unsigned i = 0; i < 4; ++i) fragments->fog[i] = 1.0f;
    }
    if (!readsW) {
        for (unsigned i = 0; i < 4; ++i) fragments->w[i] = fragments->wDepth[i] = 0.0f;
        return;
    }
    for (unsigned i = 0; i < 4; ++i) {
        const float eyeW = quad.rhw[i] != 0.0f ? 1.0f / quad.rhw[i] : 0.0f;
        fragments->w[i] = eyeW;
        fragments->wDepth[i] = std::clamp(eyeW / setup.farW, 0.0f, 1.0f);
    }
}

// The pixel shader's form of ShadeQuadsWith: four quads per shader batch.
template <typename Merge>
void ShadeQuadsWithShader(const PixelPipelineSetup& setup, const MergePrimitive& primitive,
                          const QuadInterpolants* quads, const int32_t* quadX, const int32_t* quadY,
                          const uint32_t* coverage, unsigned count, Merge&& merge) {
    const bool readsFog = (setup.layout.activeVaryings >> kVaryingFog) & 1u;
    const bool readsW = MergerReadsEyeW(setup);
    QuadFragments fragments[4];
    for (unsigned first = 0; first < count; first += 4) {
        const unsigned n = std::min(4u, count - first);
        for (unsigned q = 0; q < n; ++q)
            StartFragments(setup, quads[first + q], quadX[first + q], quadY[first + q], coverage[first + q], readsFog,
                           readsW, &fragments[q]);
        RunPixelShaderQuads(setup.shader, quads + first, quadX + first, quadY + first, n, primitive.counterClockwise,
                            setup.merger.targetCount, fragments);
        for (unsigned q = 0; q < n; ++q) {
            if (fragments[q].coverage) merge(first + q, fragments[q]);
        }
    }
}

template <typename Merge>
void ShadeQuadsWith(const PixelPipelineSetup& setup, const MergePrimitive& primitive, const QuadInterpolants* quads,
                    const int32_t* quadX, const int32_t* quadY, const uint32_t* coverage, unsigned count,
                    Merge&& merge) {
    if (setup.shader.program) {
        ShadeQuadsWithShader(setup, primitive, quads, quadX, quadY, coverage, count, merge);
        return;
    }
    const TextureStageSetup& stages = setup.stages;
    const bool needsSpecular = stages.readsSpecular || setup.specularEnable;
    const bool readsFog = (setup.layout.activeVaryings >> kVaryingFog) & 1u;
    const bool readsW = MergerReadsEyeW(setup);
    // The cascade's inputs, at the same addresses for every quad.
    StageColors diffuse, specular, color;
    StageColors texels[kTextureStageCount];
    TextureStageQuadInputs inputs;
    inputs.diffuse = &diffuse;
    inputs.specular = &specular;
    for (unsigned mask = stages.textureReadMask; mask != 0; mask &= mask - 1)
        inputs.texture[__builtin_ctz(mask)] = &texels[__builtin_ctz(mask)];
    // A one-stage selection without the specular add: the selected colors
    // saturated straight into the fragments (what the cascade would return).
    const bool plainSelection = stages.singleSelection && !setup.specularEnable;
    const StageColors* selectedColor = plainSelection ? SelectedStageSource(stages, inputs, false) : nullptr;
    const StageColors* selectedAlpha = plainSelection ? SelectedStageSource(stages, inputs, true) : nullptr;
    // The cascade resolved once for the batch (its inputs stay put); not
    // built for a plain selection, which does not run it (one-quad batches
    // of small triangles pay for the construction per quad).
    std::optional<PreparedTextureStageCascade> cascade;
    if (!plainSelection) cascade.emplace(stages, inputs);
    for (unsigned q = 0; q < count; ++q) {
        const QuadInterpolants& quad = quads[q];
        ColorsFromVarying(quad, kVaryingDiffuse, &diffuse);
        if (needsSpecular) ColorsFromVarying(quad, kVaryingSpecular, &specular);

        // The stages that sample, in increasing order (one step per set bit).
        for (unsigned mask = stages.textureReadMask; mask != 0; mask &= mask - 1) {
            const unsigned s = unsigned(__builtin_ctz(mask));
            const bool perturbed = s > 0 && stages.stages[s].perturbedByPreviousStage;
            SampleStage(setup.sampling[s], quad, s, perturbed ? &texels[s - 1] : nullptr,
                        perturbed ? &stages.stages[s - 1].bumpEnvironment : nullptr, &texels[s]);
            if (perturbed) ApplyBumpLuminance(stages.stages[s - 1].bumpEnvironment, texels[s - 1], texels[s]);
        }

        QuadFragments fragments;
        StartFragments(setup, quad, quadX[q], quadY[q], coverage[q], readsFog, readsW, &fragments);
        QuadColor& out = fragments.color[0];
        if (plainSelection) {
            ClampUnitFour(selectedColor->r, out.r);
            ClampUnitFour(selectedColor->g, out.g);
            ClampUnitFour(selectedColor->b, out.b);
            ClampUnitFour(selectedAlpha->a, out.a);
        } else {
            const StageColors* result = &cascade->Run();
            if (setup.specularEnable) {
                color = *result;
                AddSpecularColor(specular, color);
                result = &color;
            }
            CopyFour(result->r, out.r);
            CopyFour(result->g, out.g);
            CopyFour(result->b, out.b);
            CopyFour(result->a, out.a);
        }
        // Fixed function writes the same color to every render target.
        for (unsigned t = 1; t < setup.merger.targetCount; ++t) fragments.color[t] = fragments.color[0];
        merge(q, fragments);
    }
}

// Occlusion queries: the samples that passed, added once per call (one
// atomic add for a whole batch of quads).
class OcclusionTally {
public:
    explicit OcclusionTally(const PixelPipelineSetup& setup) : counter_(setup.occlusionSamples) {}
    ~OcclusionTally() {
        if (counter_ && passed_) counter_->fetch_add(passed_, std::memory_order_relaxed);
    }
    void Add(QuadMask passed) {
        if (counter_) passed_ += unsigned(__builtin_popcount(passed));
    }

private:
    std::atomic<uint64_t>* counter_;
    uint64_t passed_ = 0;
};

}  // namespace

bool MergerReadsEyeW(const PixelPipelineSetup& setup) {
    const PixelFogSetup& fog = setup.merger.fog;
    return setup.merger.compareW || (fog.kind == PixelFogKind::Table && fog.useW);
}

FillPathChoice ChooseFillPath(const PixelPipelineSetup& setup) {
    FillPathChoice choice;
    const FillMergePath merge = FillMergePathOf(setup.merger);
    if (merge == FillMergePath::None) return choice;
    if (setup.shader.program) {
        // Lines and points with a shader (interpolatedDiffuse) take the general path.
        if (!ShaderFillApplies(setup)) return choice;
        choice.stages = FillStages::Shader;
        choice.merge = merge;
        return choice;
    }
    choice.interpolatedDiffuse = DiffuseFillPathOf(setup);
    if (merge != FillMergePath::BlendArgbAlphaOne && DiffuseFillStages(setup)) {
        choice.stages = FillStages::Diffuse;
    } else if (TextureFillApplies(setup)) {
        choice.stages = FillStages::Texture;
    } else {
        return choice;
    }
    choice.merge = merge;
    return choice;
}

void ShadeQuads(const PixelPipelineSetup& setup, const MergePrimitive& primitive, const QuadInterpolants* quads,
                const int32_t* quadX, const int32_t* quadY, const uint32_t* coverage, unsigned count) {
    const DiffuseFillPath fused = setup.fill.interpolatedDiffuse;
    if (fused != DiffuseFillPath::None) {
        const uint64_t passed = ShadeDiffuseFillQuads(fused, setup, primitive, quads, quadX, quadY, coverage, count);
        if (setup.occlusionSamples && passed) setup.occlusionSamples->fetch_add(passed, std::memory_order_relaxed);
        return;
    }
    ShadeQuadsGeneral(setup, primitive, quads, quadX, quadY, coverage, count);
}

void ShadeQuadsGeneral(const PixelPipelineSetup& setup, const MergePrimitive& primitive,
                       const QuadInterpolants* quads, const int32_t* quadX, const int32_t* quadY,
                       const uint32_t* coverage, unsigned count) {
    OcclusionTally tally(setup);
    ShadeQuadsWith(setup, primitive, quads, quadX, quadY, coverage, count, [&](unsigned, QuadFragments& fragments) {
        tally.Add(MergeQuad(setup.merger, primitive, &fragments));
    });
}

namespace {

// ShadeTriangleQuads on the general path: InterpolateQuads, then ShadeQuads.
// Out of line, so that the fused paths' calls do not set up (and probe)
// this routine's stack of QuadInterpolants.
[[gnu::noinline]] void ShadeTriangleQuadsInterpolated(const PixelPipelineSetup& setup,
                                                      const TriangleInterpolants& planes,
                                                      const MergePrimitive& primitive, const RasterQuad* quads,
                                                      unsigned count) {
    QuadInterpolants interpolated[kRasterQuadBatch];
    int32_t xs[kRasterQuadBatch], ys[kRasterQuadBatch];
    uint32_t coverage[kRasterQuadBatch];
    for (unsigned first = 0; first < count; first += kRasterQuadBatch) {
        const unsigned n = std::min(kRasterQuadBatch, count - first);
        for (unsigned i = 0; i < n; ++i) {
            const RasterQuad& quad = quads[first + i];
            xs[i] = quad.x;
            ys[i] = quad.y;
            coverage[i] = quad.coverage;
        }
        InterpolateQuads(planes, xs, ys, n, interpolated);
        ShadeQuads(setup, primitive, interpolated, xs, ys, coverage, n);
    }
}

}  // namespace

void ShadeTriangleQuads(const PixelPipelineSetup& setup, const TriangleInterpolants& planes,
                        const MergePrimitive& primitive, const RasterQuad* quads, unsigned count) {
    // The fused path chosen for the draw (ChooseFillPath); it declines a
    // triangle whose planes it cannot read (flat shading on the diffuse path).
    const FillPathChoice& fill = setup.fill;
    if (fill.stages != FillStages::None) {
        uint64_t passed = 0;
        bool shaded = false;
        switch (fill.stages) {
            case FillStages::Diffuse:
                shaded = ShadeDiffuseFillRasterQuads(fill.merge, setup, planes, primitive, quads, count, &passed);
                break;
            case FillStages::Texture:
                shaded = ShadeTextureFillRasterQuads(fill.merge, setup, planes, primitive, quads, count, &passed);
                break;
            case FillStages::Shader:
                shaded = ShadeShaderFillRasterQuads(fill.merge, setup, planes, primitive, quads, count, &passed);
                break;
            case FillStages::None: break;
        }
        if (shaded) {
            if (setup.occlusionSamples && passed)
                setup.occlusionSamples->fetch_add(passed, std::memory_order_relaxed);
            return;
        }
    }
    ShadeTriangleQuadsInterpolated(setup, planes, primitive, quads, count);
}

void ShadeQuadsCoverageAlpha(const PixelPipelineSetup& setup, const MergePrimitive& primitive,
                             const QuadInterpolants* quads, const int32_t* quadX, const int32_t* quadY,
                             const uint32_t* coverage, const float* alphaCoverage, unsigned count) {
    OcclusionTally tally(setup);
    ShadeQuadsWith(setup, primitive, quads, quadX, quadY, coverage, count, [&](unsigned q, QuadFragments& fragments) {
        for (unsigned t = 0; t < std::max(1u, setup.merger.targetCount); ++t) {
            for (unsigned i = 0; i < kQuadPixels; ++i) fragments.color[t].a[i] *= alphaCoverage[q * kQuadPixels + i];
        }
        tally.Add(MergeQuad(setup.merger, primitive, &fragments));
    });
}

void ShadeQuadsMultisample(const PixelPipelineSetup& setup, const MergePrimitive& primitive,
                           const SampleDepthSlopes& slopes, const QuadInterpolants* quads, const int32_t* quadX,
                           const int32_t* quadY, const uint32_t* coverage, const uint32_t* sampleCoverage,
                           unsigned count) {
    const MultisampleSetup& ms = setup.multisample;
    const bool compareW = setup.merger.compareW;
    OcclusionTally tally(setup);
    ShadeQuadsWith(setup, primitive, quads, quadX, quadY, coverage, count, [&](unsigned q, QuadFragments& fragments) {
        const QuadMask live = MergeQuadPixelTests(setup.merger, &fragments);
        if (!live) return;
        const QuadInterpolants& quad = quads[q];
        for (unsigned s = 0; s < ms.samples; ++s) {
            if (!((ms.sampleMask >> s) & 1u)) continue;
            const QuadMask samples = (sampleCoverage[q] >> (4 * s)) & live;
            if (!samples) continue;
            const float ox = float(ms.pattern.x[s]) * (1.0f / 16.0f);
            const float oy = float(ms.pattern.y[s]) * (1.0f / 16.0f);
            float depth[kQuadPixels];
            if (compareW) {
                // w-buffer: w from rhw at the sample, normalized as for the centre.
                for (unsigned i = 0; i < kQuadPixels; ++i) {
                    const float rhw = quad.rhw[i] + slopes.drhwdx * ox + slopes.drhwdy * oy;
                    const float eyeW = rhw != 0.0f ? 1.0f / rhw : 0.0f;
                    depth[i] = std::clamp(eyeW / setup.farW, 0.0f, 1.0f);
                }
            } else {
                for (unsigned i = 0; i < kQuadPixels; ++i) depth[i] = quad.z[i] + slopes.dzdx * ox + slopes.dzdy * oy;
            }
            tally.Add(MergeQuadSample(ms.sampleMergers[s], primitive, &fragments, samples, depth));
        }
    });
}

}  // namespace soft9
