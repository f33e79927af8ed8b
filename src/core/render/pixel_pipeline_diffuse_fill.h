// The fused fill path of the fixed-function pipeline: the most common state
// of 2D and UI content (Gouraud-shaded or solid quads, alpha-blended or
// not) run per batch of quads with the interpolated diffuse color kept in
// SSE2 registers from the plane evaluation to the store.
//
// The triangle form (ShadeDiffuseFillRasterQuads, from the planes) applies
// when ChooseFillPath picks it for the draw (DiffuseFillStages and
// FillMergePathOf, decided once per draw): the pipeline is fixed function,
// the texture stage cascade is one plain selection of the diffuse color for
// both color and alpha (stage 0 SELECTARG of D3DTA_DIFFUSE or CURRENT), with
// or without the specular add (D3DRS_SPECULARENABLE), any fog (table fog
// LINEAR, EXP, EXP2 from z or w, vertex fog), no alpha test, no w-buffer,
// one render target, A8R8G8B8 or X8R8G8B8, all four channels written, no
// sRGB write, and blending is off or SRCALPHA / INVSRCALPHA ADD
// (BlendSetup::sourceAlphaOver). The depth and stencil tests run as in the
// merger. The interpolated-quad form (ShadeDiffuseFillQuads, for lines and
// points: DiffuseFillPathOf) has neither the specular add nor fog.
//
// The result is the general path's, bit for bit: the same IEEE operations
// in the same order per pixel. The general path saturates the diffuse
// color (ColorsFromVarying), the one-stage selection clamps it to 0..1
// (which leaves a saturated value as it is), AddSpecularColor adds the
// saturated specular color and clamps, the merger blends fog (fog + f *
// (color - fog)), saturates and blends or stores (argb_quad_simd.h, the
// formulas of output_merger_target.cpp); here the selection's clamp is the
// one step left out, and without specular and fog the merger's saturation
// too (both change nothing on a saturated value).
#pragma once

#include "core/raster/rasterize_triangle.h"
#include "core/render/pixel_pipeline.h"
#include "core/render/pixel_pipeline_fill_merge.h"

#include <cstdint>

namespace soft9 {

// The merge the path runs (None: the path does not apply).
using DiffuseFillPath = FillMergePath;

DiffuseFillPath DiffuseFillPathOf(const PixelPipelineSetup& setup);

// The stage part of the triangle form: fixed function, one plain selection
// of the diffuse color, no texture (the merge part is FillMergePathOf,
// BlendArgbAlphaOne excluded). DiffuseFillPathOf also excludes the specular
// add and fog.
bool DiffuseFillStages(const PixelPipelineSetup& setup);

// ShadeQuads for a setup whose path is not None, from interpolated quads.
// Returns the pixels that passed every test (for occlusion queries).
uint64_t ShadeDiffuseFillQuads(DiffuseFillPath path, const PixelPipelineSetup& setup,
                               const MergePrimitive& primitive, const QuadInterpolants* quads, const int32_t* quadX,
                               const int32_t* quadY, const uint32_t* coverage, unsigned count);

// The same straight from the triangle's planes (no QuadInterpolants), with
// the specular add and fog: false, with nothing drawn, when the planes do
// not carry the four diffuse components (and with SPECULARENABLE the
// specular r, g, b) as interpolated planes (flat shading keeps them
// constant), or vertex fog's factor is a varying with no plane.
bool ShadeDiffuseFillRasterQuads(DiffuseFillPath path, const PixelPipelineSetup& setup,
                                 const TriangleInterpolants& planes, const MergePrimitive& primitive,
                                 const RasterQuad* quads, unsigned count, uint64_t* passed);

}  // namespace soft9
