// The diffuse fill path's triangle form (pixel_pipeline_diffuse_fill.h) in
// AVX2 for the batches that need no depth/stencil test, no occlusion
// count, no specular add and no fog (the 2D / UI case: large blended or
// opaque Gouraud quads): two horizontally adjacent full quads of a row go
// through one 8-lane register (the left quad's pixels in lanes 0-3, the
// right one's in lanes 4-7), every other quad through the SSE2 form. Each
// lane runs the SSE2 form's IEEE operations in the same order (plane
// evaluation, the perspective divide, saturation, the blend or the pack of
// argb_quad_simd.h), so the bits are the same; what the pairs save is half
// the instructions per pixel.
//
// Only where the CPU has AVX2 (checked at run time, __builtin_cpu_supports),
// so the library still runs on any x86-64.
#pragma once

#include "core/raster/rasterize_triangle.h"
#include "core/raster/triangle_interpolants.h"
#include "core/render/pixel_pipeline.h"

#include <cstdint>

namespace soft9 {

// Whether ShadeDiffuseFillQuadPairs runs (the CPU has AVX2 and no test
// turned it off).
bool DiffuseFillPairsEnabled();

// Tests: on (where the CPU allows) or off; returns whether it is on.
bool UseDiffuseFillPairs(bool enable);

// The quads of a batch whose merge is HasAlpha / Blend (FillMergePath's
// BlendArgb, BlendXrgb, WriteArgb, WriteXrgb) from the diffuse planes r, g,
// b, a; UnitWeight: the planes' weight is 1 (no perspective divide).
// Requires DiffuseFillPairsEnabled(). Returns nothing: no pixel is counted.
template <bool HasAlpha, bool Blend, bool UnitWeight>
void ShadeDiffuseFillQuadPairs(const PixelPipelineSetup& setup, const TriangleInterpolants& planes,
                               const AttributePlane* const* diffuse, const RasterQuad* quads, unsigned count);

}  // namespace soft9
