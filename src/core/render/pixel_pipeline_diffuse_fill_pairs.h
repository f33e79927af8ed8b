// The diffuse fill path's triangle form (pixel_pipeline_diffuse_fill.h) in
// AVX2 for the batches that need no depth/stencil test, no occlusion
// count, no specular add and no fog (the 2D / UI case: large blended or
// opaque Gouraud quads): two horizontally adjacent full quads of a row go
// through one 8-lane register (fill_quad_pairs.h), every other quad
// through the SSE2 form's steps; the same bits either way.
#pragma once

#include "core/raster/rasterize_triangle.h"
#include "core/raster/triangle_interpolants.h"
#include "core/render/pixel_pipeline.h"

namespace soft9 {

// The quads of a batch whose merge is HasAlpha / Blend (FillMergePath's
// BlendArgb, BlendXrgb, WriteArgb, WriteXrgb) from the diffuse planes r, g,
// b, a; UnitWeight: the planes' weight is 1 (no perspective divide).
// Requires FillQuadPairsEnabled() (fill_quad_pairs.h). No pixel is counted.
template <bool HasAlpha, bool Blend, bool UnitWeight>
void ShadeDiffuseFillQuadPairs(const PixelPipelineSetup& setup, const TriangleInterpolants& planes,
                               const AttributePlane* const* diffuse, const RasterQuad* quads, unsigned count);

}  // namespace soft9
