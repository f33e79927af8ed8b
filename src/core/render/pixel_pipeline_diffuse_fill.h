// The fused fill path of the fixed-function pipeline: the most common state
// of 2D and UI content (Gouraud-shaded or solid quads, alpha-blended or
// not) run per batch of quads with the interpolated diffuse color kept in
// SSE2 registers from the plane evaluation to the store.
//
// It applies (DiffuseFillPathOf, decided per batch from the draw's setup)
// when the pipeline is fixed function, the texture stage cascade is one
// plain selection of the diffuse color for both color and alpha (stage 0
// SELECTARG of D3DTA_DIFFUSE or CURRENT, without the specular add), there
// is no fog and no alpha test, no w-buffer, one render target, A8R8G8B8 or
// X8R8G8B8, all four channels written, no sRGB write, and blending is off or
// SRCALPHA / INVSRCALPHA ADD (BlendSetup::sourceAlphaOver). The depth and
// stencil tests run as in the merger.
//
// The result is the general path's, bit for bit: the same IEEE operations
// in the same order per pixel. The general path saturates the diffuse
// color (ColorsFromVarying), the one-stage selection clamps it to 0..1
// (which leaves a saturated value as it is), the merger saturates it again
// (the same) and blends or stores it (argb_quad_simd.h, the formulas of
// output_merger_target.cpp); here the first saturation is the only one.
#pragma once

#include "core/raster/rasterize_triangle.h"
#include "core/render/pixel_pipeline.h"
#include "core/render/pixel_pipeline_fill_merge.h"

#include <cstdint>

namespace soft9 {

// The merge the path runs (None: the path does not apply).
using DiffuseFillPath = FillMergePath;

DiffuseFillPath DiffuseFillPathOf(const PixelPipelineSetup& setup);

// The stage part of DiffuseFillPathOf: fixed function, one plain selection
// of the diffuse color, no texture, no specular add (the merge part is
// FillMergePathOf, BlendArgbAlphaOne excluded).
bool DiffuseFillStages(const PixelPipelineSetup& setup);

// ShadeQuads for a setup whose path is not None, from interpolated quads.
// Returns the pixels that passed every test (for occlusion queries).
uint64_t ShadeDiffuseFillQuads(DiffuseFillPath path, const PixelPipelineSetup& setup,
                               const MergePrimitive& primitive, const QuadInterpolants* quads, const int32_t* quadX,
                               const int32_t* quadY, const uint32_t* coverage, unsigned count);

// The same straight from the triangle's planes (no QuadInterpolants):
// false, with nothing drawn, when the planes do not carry the four diffuse
// components as interpolated planes (flat shading keeps them constant).
bool ShadeDiffuseFillRasterQuads(DiffuseFillPath path, const PixelPipelineSetup& setup,
                                 const TriangleInterpolants& planes, const MergePrimitive& primitive,
                                 const RasterQuad* quads, unsigned count, uint64_t* passed);

}  // namespace soft9
