// The diffuse fill path's triangle form (pixel_pipeline_diffuse_fill.h) in
// AVX2 for the batches without the specular add and fog (the 2D / UI case
// and z-buffered Gouraud triangles): two horizontally adjacent full quads
// of a row go through one 8-lane register (fill_quad_pairs.h), every other
// quad through the SSE2 form's steps; the depth / stencil test per quad in
// quad order; the same bits either way.
#pragma once

#include "core/raster/rasterize_triangle.h"
#include "core/raster/triangle_interpolants.h"
#include "core/render/pixel_pipeline.h"

namespace soft9 {

// The quads of a batch whose merge is HasAlpha / Blend (FillMergePath's
// BlendArgb, BlendXrgb, WriteArgb, WriteXrgb) from the diffuse planes r, g,
// b, a; UnitWeight: the planes' weight is 1 (no perspective divide); Tests:
// the depth / stencil test runs or pixels are counted. Requires
// FillQuadPairsEnabled() (fill_quad_pairs.h). Returns the pixels written
// when an occlusion query counts them (else 0).
template <bool HasAlpha, bool Blend, bool UnitWeight, bool Tests>
uint64_t ShadeDiffuseFillQuadPairs(const PixelPipelineSetup& setup, const TriangleInterpolants& planes,
                                   const MergePrimitive& primitive, const AttributePlane* const* diffuse,
                                   const RasterQuad* quads, unsigned count);

}  // namespace soft9
