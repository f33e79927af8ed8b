// The fused fill path for pixel-shaded triangles: a triangle's raster quads
// run through the pixel shader four at a time (ShaderBatch's 16 lanes) with
// the shader's input registers evaluated straight from the planes into the
// batch's lanes (no QuadInterpolants, no copy), and oC0 handed in SSE2
// registers to the fused merge (pixel_pipeline_fill_merge.h).
//
// It applies (ShaderFillApplies, decided once per draw by ChooseFillPath)
// when a pixel shader is set, it does not write oDepth, the merger allows
// the fused merge (FillMergePathOf: no alpha test, no w-buffer, one
// A8R8G8B8 / X8R8G8B8 target, every channel written, no sRGB, blending off,
// SRCALPHA / INVSRCALPHA or its ONE / INVSRCALPHA alpha form). texkill,
// vPos, vFace and the merger's fog (table fog from z or w, vertex fog) are
// taken. Everything else (oDepth, more targets, other formats or blends,
// alpha test, the w-buffer) goes the general way, as does a triangle whose
// planes lack a component the shader declares or the vertex fog factor.
//
// The result is the general path's, bit for bit: each input component is
// InterpolateQuad's value ((atOrigin + ddx * x) + ddy * y, times 1 / q with
// q clamped below by minimumWeight where the weight is not 1; the flat
// constants as they are; 0 for inputs with no varying), the batch is the
// one RunPixelShaderQuads builds (same groups of four quads, absent lanes
// repeating the last quad, vPos, vFace, oC0 = 0 when the shader does not
// write it), the fog is FillFogPlanes' (the merger's formulas on the
// shader's color as it is) and the merge saturates oC0 as the general
// merger does. ps_1_x's saturation as the color leaves the shader
// (std::clamp to 0..1) runs only before fog: without fog the merger's
// saturation after it gives the same bits (NaN -> 0, -0 -> +0 either way).
#pragma once

#include "core/raster/rasterize_triangle.h"
#include "core/render/pixel_pipeline.h"
#include "core/render/pixel_pipeline_fill_merge.h"

#include <cstdint>

namespace soft9 {

// Whether the draw-wide conditions above hold for `setup` (the merger's
// FillMergePathOf is checked by the caller).
bool ShaderFillApplies(const PixelPipelineSetup& setup);

// ShadeTriangleQuads for a setup where ShaderFillApplies: false, with
// nothing drawn, when the planes do not carry a component the shader
// declares. *passed: the pixels that passed every test. `path` is
// FillMergePathOf(setup.merger).
bool ShadeShaderFillRasterQuads(FillMergePath path, const PixelPipelineSetup& setup,
                                const TriangleInterpolants& planes, const MergePrimitive& primitive,
                                const RasterQuad* quads, unsigned count, uint64_t* passed);

}  // namespace soft9
