// The fused fill path for textured fixed-function draws: the common states
// of textured 2D, UI and simple 3D content (one or more stages of SELECTARG
// and MODULATE of TEXTURE, DIFFUSE, CURRENT and TFACTOR) run per batch of a
// triangle's quads, straight from its planes: per quad only the planes the
// stages read are evaluated (diffuse, u, v, and w for cube and volume
// textures), each stage samples through SampleQuad and runs its two
// operations in place on one CURRENT buffer resolved once per batch, and the
// result goes in registers to the fused merge (pixel_pipeline_fill_merge.h).
//
// It applies (TextureFillApplies) when the pipeline is fixed function, the
// cascade samples at least one texture, every stage's color and alpha
// operation is SELECTARG1/2 or MODULATE of unmodified arguments whose
// sources are DIFFUSE, CURRENT, the stage's own sampled TEXTURE or a
// constant (TFACTOR, CONSTANT), no stage is a bump stage, writes TEMP or is
// PREMODULATE, no coordinates are projected, and the merger allows the
// fused merge (FillMergePathOf; fog included). ChooseFillPath decides it
// once per draw. SPECULARENABLE adds the specular color after the cascade
// (AddSpecularColor's clamp), then the merger's fog runs, as in the general
// path.
//
// The result is the general path's, bit for bit: every value is computed
// with the same IEEE operations in the same order (the plane evaluation of
// InterpolateQuad, SampleQuad itself, the cascade's ClampUnitFour and
// MultiplyClampUnitFour, the merger's saturation and pack). Operating in
// place is exact because the operations are per lane and per channel, and
// a stage's color operation writes only r, g, b while its alpha operation
// reads only a.
#pragma once

#include "core/raster/rasterize_triangle.h"
#include "core/render/pixel_pipeline.h"
#include "core/render/pixel_pipeline_fill_merge.h"

#include <cstdint>

namespace soft9 {

bool TextureFillApplies(const PixelPipelineSetup& setup);

// ShadeTriangleQuads for a setup where TextureFillApplies: false, with
// nothing drawn, when the planes do not carry what the stages read (a
// texture coordinate component that is no plane, a diffuse or specular
// color neither all planes nor all constant, vertex fog's factor a varying
// with no plane). *passed: the pixels that passed every test.
// `path` is FillMergePathOf(setup.merger), which the caller has at hand.
bool ShadeTextureFillRasterQuads(FillMergePath path, const PixelPipelineSetup& setup,
                                 const TriangleInterpolants& planes, const MergePrimitive& primitive,
                                 const RasterQuad* quads, unsigned count, uint64_t* passed);

}  // namespace soft9
