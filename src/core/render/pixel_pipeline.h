// The fixed-function pixel pipeline of one draw, per 2x2 quad: interpolated
// attributes -> texture sampling -> texture stage cascade -> specular add ->
// output merger (fog, alpha test, depth/stencil, blend, write). Everything
// that depends on state is decided in PixelPipelineSetup, once per draw.
#pragma once

#include "core/geometry/cylindrical_wrap.h"
#include "core/geometry/point_and_fill_conversion.h"
#include "core/pixel/texture_stage_cascade.h"
#include "core/raster/output_merger.h"
#include "core/raster/rasterize_triangle.h"
#include "core/raster/sample_pattern.h"
#include "core/raster/triangle_interpolants.h"
#include "core/raster/triangle_setup.h"
#include "core/render/pixel_pipeline_fill_merge.h"
#include "core/render/pixel_shader_stage.h"
#include "core/render/stage_sampling.h"

#include <atomic>
#include <cstdint>
#include <vector>

namespace soft9 {

// Rendering into multisampled surfaces (docs/architecture.md
// "Multisampling"). The pixel stage runs once per pixel, at its centre; the
// depth/stencil test, blending and the write run per covered sample, with
// depth interpolated at the sample's position.
struct MultisampleSetup {
    unsigned samples = 1;  // of the render targets and depth buffer; 1: single-sampled
    // D3DRS_MULTISAMPLEANTIALIAS: triangles get per-sample coverage; FALSE
    // gives every sample the pixel-centre coverage and depth (single-sample
    // results in every sample).
    bool perSampleCoverage = false;
    uint32_t sampleMask = 0xFFFFFFFFu;  // D3DRS_MULTISAMPLEMASK (all ones for NONMASKABLE)
    SamplePattern pattern;
    std::vector<OutputMergerSetup> sampleMergers;  // [s] reads and writes sample plane s
};

// How depth changes over the screen in a primitive, to move the pixel-centre
// depth to a sample position: per pixel in x and y, for z and rhw.
struct SampleDepthSlopes {
    float dzdx = 0.0f, dzdy = 0.0f, drhwdx = 0.0f, drhwdy = 0.0f;
};

// Which fused fill path a draw's triangles take (ChooseFillPath), decided
// once per draw instead of per batch of quads.
enum class FillStages : uint8_t {
    None,     // the general pipeline
    Diffuse,  // pixel_pipeline_diffuse_fill: one selection of the diffuse color
    Texture,  // pixel_pipeline_texture_fill: SELECTARG / MODULATE stages that sample
    Shader,   // pixel_pipeline_shader_fill: a pixel shader's oC0, inputs from the planes
};

struct FillPathChoice {
    FillStages stages = FillStages::None;
    FillMergePath merge = FillMergePath::None;  // FillMergePathOf(merger); None with stages None
    // The diffuse path for interpolated quads (ShadeQuads: lines, points):
    // DiffuseFillPathOf, which has no specular add and no fog.
    FillMergePath interpolatedDiffuse = FillMergePath::None;
};

struct PixelPipelineSetup {
    InterpolantLayout layout;
    TextureStageSetup stages;
    StageSampling sampling[kTextureStageCount];  // for the stages in stages.textureReadMask
    bool specularEnable = false;  // D3DRS_SPECULARENABLE: add the specular color
    OutputMergerSetup merger;
    // w-buffering (D3DZB_USEW): the depth compared is w / farW.
    float farW = 1.0f;
    // Viewport, scissor rectangle (when enabled) and render target, intersected.
    RasterRect clip{0, 0, 0, 0};
    bool lastPixel = true;             // D3DRS_LASTPIXEL
    DWORD fillMode = D3DFILL_SOLID;    // D3DRS_FILLMODE
    bool antialiasedLines = false;     // D3DRS_ANTIALIASEDLINEENABLE
    PointSpriteSettings pointSprites;  // D3DRS_POINTSPRITEENABLE
    CylindricalWrap wrap;              // D3DRS_WRAP0..7
    MultisampleSetup multisample;
    // A pixel shader in place of the texture stages (program null: fixed
    // function); its samplers point into shaderSampling.
    PixelShaderSetup shader;
    StageSampling shaderSampling[16];
    // Occlusion queries: where the samples passing the tests are added
    // (null: nobody counts).
    std::atomic<uint64_t>* occlusionSamples = nullptr;
    // Set last, from the members above (ChooseFillPath); the default takes
    // the general pipeline.
    FillPathChoice fill;
};

// The fused fill path of a setup whose other members are final (the
// occlusion counter may still change: the paths test it per batch).
FillPathChoice ChooseFillPath(const PixelPipelineSetup& setup);

// The quads of one primitive: attributes at their pixels, then the whole
// pipeline. `interpolants` may be shared by many calls (one triangle).
// Whether a draw's merger reads eye w (QuadFragments::w or wDepth, from the
// interpolated rhw): table fog from w, or the w-buffer. When not, the two
// divisions per pixel and the rhw plane are skipped.
bool MergerReadsEyeW(const PixelPipelineSetup& setup);

void ShadeQuads(const PixelPipelineSetup& setup, const MergePrimitive& primitive, const QuadInterpolants* quads,
                const int32_t* quadX, const int32_t* quadY, const uint32_t* coverage, unsigned count);

// ShadeQuads without the fused fill path (pixel_pipeline_diffuse_fill.h):
// every stage as the general pipeline runs it. The same images; tests
// compare the two.
void ShadeQuadsGeneral(const PixelPipelineSetup& setup, const MergePrimitive& primitive,
                       const QuadInterpolants* quads, const int32_t* quadX, const int32_t* quadY,
                       const uint32_t* coverage, unsigned count);

// The rasterized quads of one triangle: InterpolateQuad for each, then
// ShadeQuads, or for the fused fill path's state the whole batch from the
// planes with no QuadInterpolants in between (the same images).
void ShadeTriangleQuads(const PixelPipelineSetup& setup, const TriangleInterpolants& planes,
                        const MergePrimitive& primitive, const RasterQuad* quads, unsigned count);

// The same with each pixel's alpha multiplied by alphaCoverage[q * 4 + i]
// (0..1) before the merger: antialiased lines (D3DRS_ANTIALIASEDLINEENABLE,
// seed lines 3157-3164) hand their coverage to blending as alpha.
void ShadeQuadsCoverageAlpha(const PixelPipelineSetup& setup, const MergePrimitive& primitive,
                             const QuadInterpolants* quads, const int32_t* quadX, const int32_t* quadY,
                             const uint32_t* coverage, const float* alphaCoverage, unsigned count);

// The same for a multisampled draw: coverage[q] is the quad's pixels with a
// covered sample, sampleCoverage[q] its samples (bit s * 4 + i, see
// SampleRasterQuad); `slopes` moves depth from the centre to each sample.
void ShadeQuadsMultisample(const PixelPipelineSetup& setup, const MergePrimitive& primitive,
                           const SampleDepthSlopes& slopes, const QuadInterpolants* quads, const int32_t* quadX,
                           const int32_t* quadY, const uint32_t* coverage, const uint32_t* sampleCoverage,
                           unsigned count);

}  // namespace soft9
