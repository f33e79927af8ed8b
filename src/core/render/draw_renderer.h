// Drawing a draw's screen primitives into its render targets: the
// rasterizer and the pixel pipeline driven over screen tiles (design.md
// "binning into screen tiles ... tiles owned by one worker at a time").
//
// Triangles are set up (edges) and binned to 64x64 tiles in pieces of 512,
// the pieces on all the workers at once, and each tile draws its triangles
// in submission order on one worker (their planes built there), so the
// image is the same for every thread count. Lines and points are drawn by the calling thread:
// points become squares (point sprites) and go the triangle way; lines
// follow the GDI rule (rasterize_line.h). D3DRS_FILLMODE turns triangles
// into lines or points first. Multisampled render targets (setup.multisample)
// take per-sample coverage for triangles (rasterize_triangle_samples.h) and
// whole-pixel coverage for lines; the choice is made once per draw.
#pragma once

#include "core/geometry/screen_primitives.h"
#include "core/render/pixel_pipeline.h"

#include <functional>

namespace soft9 {

constexpr int32_t kRenderTileSize = 64;  // even, so tiles own whole 2x2 quads

void RenderScreenPrimitives(const ScreenPrimitives& primitives, const PixelPipelineSetup& setup);

// Triangles per piece of RenderScreenTrianglePieces (and of the renderer's
// own set-up tasks).
constexpr size_t kScreenTrianglePiece = 512;

// Draws a draw's triangles that the caller builds in pieces while they are
// set up: build(piece, out) fills *out with the screen triangles of piece
// `piece` (pieces 0 .. pieceCount - 1 in submission order), called once per
// piece, on any thread, several at once. The image is the one
// RenderScreenPrimitives gives for all the pieces' triangles in order.
// Vertex indices from kSharedScreenVertex on name `shared` vertices
// (BuildScreenTrianglePiece); not with point or wireframe fill, whose
// conversion reads the pieces' own vertices only.
void RenderScreenTrianglePieces(unsigned pieceCount, const std::function<void(unsigned, ScreenPrimitives*)>& build,
                                const ScreenVertex* shared, const PixelPipelineSetup& setup);

}  // namespace soft9
