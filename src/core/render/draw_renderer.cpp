#include "core/render/draw_renderer.h"

#include "core/raster/rasterize_line.h"
#include "core/raster/rasterize_triangle.h"
#include "core/raster/rasterize_triangle_samples.h"
#include "core/sched/worker_pool.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace soft9 {

namespace {

// Which rasterization a draw's triangles take, decided once per draw.
enum class TriangleCoverage {
    kPixelCentres,             // single-sampled
    kPixelCentresMultisample,  // multisampled, MULTISAMPLEANTIALIAS FALSE: centre coverage in every sample
    kSamples,                  // multisampled with per-sample coverage
};

TriangleCoverage CoverageOf(const PixelPipelineSetup& setup) {
    if (setup.multisample.samples <= 1) return TriangleCoverage::kPixelCentres;
    return setup.multisample.perSampleCoverage ? TriangleCoverage::kSamples
                                               : TriangleCoverage::kPixelCentresMultisample;
}

SampleDepthSlopes SlopesOf(const TriangleInterpolants& planes) {
    return {planes.z.ddx, planes.z.ddy, planes.rhw.ddx, planes.rhw.ddy};
}

// Multisampled draws with pixel-centre coverage: every sample takes the
// pixel's coverage and the centre depth (zero slopes).
void ShadeCentreQuadsMultisample(const PixelPipelineSetup& setup, const MergePrimitive& merge,
                                 const QuadInterpolants* quads, const int32_t* xs, const int32_t* ys,
                                 const uint32_t* coverage, unsigned count) {
    uint32_t samples[kRasterQuadBatch];
    for (unsigned i = 0; i < count; ++i) samples[i] = ReplicateQuadCoverage(coverage[i], setup.multisample.samples);
    ShadeQuadsMultisample(setup, merge, SampleDepthSlopes{}, quads, xs, ys, coverage, samples, count);
}

// The planes and merge values of a set-up triangle.
struct TriangleShading {
    TriangleInterpolants interpolants;
    MergePrimitive merge;
};

// Shades a batch of raster quads of one triangle.
template <bool Multisample>
void ShadeRasterQuads(const PixelPipelineSetup& setup, const TriangleShading& triangle, const RasterQuad* quads,
                      unsigned count) {
    if constexpr (!Multisample) {
        // Interpolation and shading per batch (the fused fill paths evaluate
        // the planes in registers, with no QuadInterpolants in between).
        ShadeTriangleQuads(setup, triangle.interpolants, triangle.merge, quads, count);
        return;
    }
    QuadInterpolants interpolated[kRasterQuadBatch];
    int32_t xs[kRasterQuadBatch], ys[kRasterQuadBatch];
    uint32_t coverage[kRasterQuadBatch];
    for (unsigned i = 0; i < count; ++i) {
        InterpolateQuad(triangle.interpolants, quads[i].x, quads[i].y, &interpolated[i]);
        xs[i] = quads[i].x;
        ys[i] = quads[i].y;
        coverage[i] = quads[i].coverage;
    }
    if constexpr (Multisample) {
        ShadeCentreQuadsMultisample(setup, triangle.merge, interpolated, xs, ys, coverage, count);
    } else {
        ShadeQuads(setup, triangle.merge, interpolated, xs, ys, coverage, count);
    }
}

// Shades a batch of per-sample quads of one triangle.
void ShadeSampleQuads(const PixelPipelineSetup& setup, const TriangleShading& triangle,
                      const SampleRasterQuad* quads, unsigned count) {
    QuadInterpolants interpolated[kSampleRasterQuadBatch];
    int32_t xs[kSampleRasterQuadBatch], ys[kSampleRasterQuadBatch];
    uint32_t coverage[kSampleRasterQuadBatch], samples[kSampleRasterQuadBatch];
    for (unsigned i = 0; i < count; ++i) {
        InterpolateQuad(triangle.interpolants, quads[i].x, quads[i].y, &interpolated[i]);
        xs[i] = quads[i].x;
        ys[i] = quads[i].y;
        coverage[i] = quads[i].pixelCoverage;
        samples[i] = quads[i].sampleCoverage;
    }
    ShadeQuadsMultisample(setup, triangle.merge, SlopesOf(triangle.interpolants), interpolated, xs, ys, coverage,
                          samples, count);
}

// The tiles over the clip rectangle, aligned to the tile grid of the target
// (so a tile's origin is even).
struct TileGrid {
    int32_t x0, y0;
    unsigned columns, rows;

    explicit TileGrid(const RasterRect& clip)
        : x0(clip.x0 - ((clip.x0 % kRenderTileSize) + kRenderTileSize) % kRenderTileSize),
          y0(clip.y0 - ((clip.y0 % kRenderTileSize) + kRenderTileSize) % kRenderTileSize),
          columns(unsigned((clip.x1 - x0 + kRenderTileSize - 1) / kRenderTileSize)),
          rows(unsigned((clip.y1 - y0 + kRenderTileSize - 1) / kRenderTileSize)) {}

    unsigned Count() const { return columns * rows; }
    RasterRect Rect(unsigned tile) const {
        const int32_t x = x0 + int32_t(tile % columns) * kRenderTileSize;
        const int32_t y = y0 + int32_t(tile / columns) * kRenderTileSize;
        return RasterRect{x, y, x + kRenderTileSize, y + kRenderTileSize};
    }
};

// A draw's triangles are set up and binned in pieces of this many, one
// piece per task, and drawn in groups of kPiecesPerGroup pieces: every
// piece of a group is set up (on all threads), then every tile the group
// touches is drawn (on all threads), the tile's triangles piece by piece,
// each piece's in submission order. So each pixel sees the draw's triangles
// in submission order, whatever the thread count. The planes of a triangle
// (about 1 KB) are built where its tile draws it, on the stack, instead of
// being stored between the two passes (a triangle in several tiles builds
// them in each, with the same result).
constexpr size_t kTrianglePiece = kScreenTrianglePiece;
constexpr unsigned kPiecesPerGroup = 16;

// A piece's screen triangles: `count` primitives of `screen` from `first`,
// whose vertex indices from kSharedScreenVertex on name `shared` vertices.
struct TriangleSlice {
    const ScreenPrimitives* screen = nullptr;
    size_t first = 0, count = 0;
    const ScreenVertex* shared = nullptr;

    const ScreenVertex& Vertex(uint32_t index) const {
        return index >= kSharedScreenVertex ? shared[index - kSharedScreenVertex] : screen->vertices[index];
    }
};

// Piece `piece` of a draw, built into `storage` if it must be built.
using TrianglePieceSource = std::function<TriangleSlice(unsigned piece, ScreenPrimitives* storage)>;

struct SetUpTriangle {
    TriangleEdges edges;
    // Its corners in the order given and its provoking vertex, found once
    // at set-up for the tile pass (in the piece's or the shared vertices,
    // which stay put until the group is drawn).
    const ScreenVertex* corner[3];
    const ScreenVertex* provoking;
    // Pixel-centre coverage only: when the triangle's pixels within the clip
    // rectangle lie in one quad (InOneQuad), that quad's coverage (never 0:
    // such a triangle without any is dropped at set-up); 0 otherwise. The
    // quad is the one RasterizeTriangle would emit, so it is drawn without.
    uint32_t quadCoverage;
};

// The triangles one piece draws in one tile: binned[begin, end).
struct TileBin {
    uint32_t tile, begin, end;
};

// One piece, set up and binned: its triangles that may cover pixels, and
// per tile the ones it draws there (a counting sort by tile, stable, so in
// submission order, over the tiles the piece touches only: a small draw
// must not pay for every tile of the target).
struct BinnedPiece {
    ScreenPrimitives storage;
    TriangleSlice slice;
    // The first triangleCount entries; the vector only grows (emplacing
    // each triangle zeroed its 300 bytes first).
    std::vector<SetUpTriangle> triangles;
    size_t triangleCount = 0;
    std::vector<uint32_t> entryTile, entryTriangle;  // (tile, triangle) in submission order
    std::vector<uint32_t> binned;                    // indices into `triangles`, grouped by tile
    std::vector<TileBin> bins;                       // the tiles with triangles, in tile order
    uint64_t area = 0;                               // pixels of the triangles' clipped bounding boxes
};

struct TriangleDrawContext {
    const PixelPipelineSetup& setup;
    TriangleCoverage mode;
    TileGrid grid;
    bool wrap;      // setup.wrap.Any()
    bool readsRhw;  // MergerReadsEyeW(setup)
};

// Edges, area and bins of one piece.
void SetUpAndBinPiece(const TriangleDrawContext& context, BinnedPiece* piece) {
    const PixelPipelineSetup& setup = context.setup;
    const bool perSample = context.mode == TriangleCoverage::kSamples;
    const RasterRect& clip = setup.clip;
    const TileGrid& grid = context.grid;
    const ScreenPrimitives& screen = *piece->slice.screen;
    if (piece->triangles.size() < piece->slice.count) piece->triangles.resize(piece->slice.count);
    piece->triangleCount = 0;
    piece->entryTile.clear();
    piece->entryTriangle.clear();
    piece->bins.clear();
    piece->area = 0;
    for (size_t n = 0; n < piece->slice.count; ++n) {
        const uint32_t primitive = uint32_t(piece->slice.first + n);
        const ScreenPrimitive& p = screen.primitives[primitive];
        // Cylindrical wrapping changes texture coordinates only, not
        // positions: the edges take the vertices as they are.
        const ScreenVertex& v0 = piece->slice.Vertex(p.vertex[0]);
        const ScreenVertex& v1 = piece->slice.Vertex(p.vertex[1]);
        const ScreenVertex& v2 = piece->slice.Vertex(p.vertex[2]);
        SetUpTriangle& triangle = piece->triangles[piece->triangleCount];
        TriangleEdges& edges = triangle.edges;
        triangle.quadCoverage = 0;
        RasterRect box;
        if (perSample) {
            if (!SetupTriangleEdgesForSamples(v0, v1, v2, &edges) || !TriangleSamplesMayCoverRect(edges, clip)) continue;
            box = Intersect(edges.bounds, clip);
            if (box.Empty()) continue;
        } else {
            if (!SetupTriangleEdges(v0, v1, v2, &edges)) continue;
            box = Intersect(edges.bounds, clip);
            if (box.Empty()) continue;
            // A pixel-sized triangle: its one quad's exact coverage instead
            // of the conservative test (dropping one that covers nothing
            // changes no pixel: it would have emitted no quad).
            if (InOneQuad(box)) {
                triangle.quadCoverage = OneQuadCoverage(edges, box);
                if (triangle.quadCoverage == 0) continue;
            } else if (!TriangleMayCoverRect(edges, clip)) {
                continue;
            }
        }
        triangle.corner[0] = &v0;
        triangle.corner[1] = &v1;
        triangle.corner[2] = &v2;
        triangle.provoking = &piece->slice.Vertex(p.provoking);
        const uint32_t index = uint32_t(piece->triangleCount++);
        piece->area += uint64_t(box.x1 - box.x0) * uint64_t(box.y1 - box.y0);
        // The box lies in the clip rectangle, so at or right of and below the
        // grid's origin: unsigned quotients (shifts) are the tile numbers.
        const unsigned c0 = unsigned(box.x0 - grid.x0) / unsigned(kRenderTileSize);
        const unsigned c1 = unsigned(box.x1 - 1 - grid.x0) / unsigned(kRenderTileSize);
        const unsigned r0 = unsigned(box.y0 - grid.y0) / unsigned(kRenderTileSize);
        const unsigned r1 = unsigned(box.y1 - 1 - grid.y0) / unsigned(kRenderTileSize);
        if (c0 == c1 && r0 == r1) {
            // In one tile (nearly every small triangle): no per-tile test.
            piece->entryTile.push_back(r0 * grid.columns + c0);
            piece->entryTriangle.push_back(index);
            continue;
        }
        for (unsigned r = r0; r <= r1; ++r) {
            for (unsigned c = c0; c <= c1; ++c) {
                const unsigned tile = r * grid.columns + c;
                const RasterRect part = Intersect(grid.Rect(tile), clip);
                if (perSample ? !TriangleSamplesMayCoverRect(edges, part) : !TriangleMayCoverRect(edges, part))
                    continue;
                piece->entryTile.push_back(tile);
                piece->entryTriangle.push_back(index);
            }
        }
    }
    // Counting sort by tile over the touched tiles; entries of a tile keep
    // their order. The per-thread counters are all zero between pieces.
    thread_local std::vector<uint32_t> counters;
    if (counters.size() < grid.Count()) counters.resize(grid.Count(), 0);
    for (uint32_t tile : piece->entryTile) {
        if (counters[tile]++ == 0) piece->bins.push_back({tile, 0, 0});
    }
    std::sort(piece->bins.begin(), piece->bins.end(),
              [](const TileBin& a, const TileBin& b) { return a.tile < b.tile; });
    uint32_t at = 0;
    for (TileBin& bin : piece->bins) {
        bin.begin = at;
        at += counters[bin.tile];
        counters[bin.tile] = bin.begin;  // now the tile's next slot
    }
    piece->binned.resize(piece->entryTile.size());
    for (size_t e = 0; e < piece->entryTile.size(); ++e)
        piece->binned[counters[piece->entryTile[e]]++] = piece->entryTriangle[e];
    for (TileBin& bin : piece->bins) {
        bin.end = counters[bin.tile];
        counters[bin.tile] = 0;
    }
}

// The parts of TriangleShading that are the same for every triangle of
// the draw, once per tile.
void PrepareShading(const TriangleDrawContext& context, TriangleShading* out) {
    PrepareInterpolantTables(context.setup.layout, &out->interpolants);
    out->interpolants.readsRhw = context.readsRhw;
}

// The planes and merge values of a set-up triangle, into a TriangleShading
// that PrepareShading prepared.
void SetUpShading(const TriangleDrawContext& context, const SetUpTriangle& triangle,
                  TriangleShading* out) {
    const PixelPipelineSetup& setup = context.setup;
    const ScreenVertex* corners[3] = {triangle.corner[0], triangle.corner[1], triangle.corner[2]};
    ScreenVertex wrapped[3];
    if (context.wrap) {
        for (unsigned i = 0; i < 3; ++i) wrapped[i] = *corners[i];
        ApplyCylindricalWrap(setup.wrap, wrapped, 3);
        for (unsigned i = 0; i < 3; ++i) corners[i] = &wrapped[i];
    }
    SetupTrianglePlanes(triangle.edges, *corners[0], *corners[1], *corners[2], *triangle.provoking,
                        &out->interpolants);
    const float slope = std::max(std::fabs(out->interpolants.z.ddx), std::fabs(out->interpolants.z.ddy));
    out->merge.depthOffset = DepthBiasOffset(setup.merger.depthStencil, slope);
    out->merge.counterClockwise = !triangle.edges.clockwise;
}

void DrawTriangleInTile(const TriangleDrawContext& context, const SetUpTriangle& triangle,
                        const TriangleShading& shading, const RasterRect& rect) {
    const PixelPipelineSetup& setup = context.setup;
    const TriangleEdges& edges = triangle.edges;
    if (triangle.quadCoverage != 0) {
        // The one quad, inside one tile (tiles hold whole quads): the batch
        // of one RasterizeTriangle would have given the sink.
        const RasterRect box = Intersect(edges.bounds, setup.clip);
        const RasterQuad quad{box.x0 & ~1, box.y0 & ~1, triangle.quadCoverage};
        if (context.mode == TriangleCoverage::kPixelCentres) {
            ShadeRasterQuads<false>(setup, shading, &quad, 1);
        } else {
            ShadeRasterQuads<true>(setup, shading, &quad, 1);
        }
        return;
    }
    switch (context.mode) {
    case TriangleCoverage::kPixelCentres:
        RasterizeTriangle(edges, setup.clip, rect, [&](const RasterQuad* quads, unsigned count) {
            ShadeRasterQuads<false>(setup, shading, quads, count);
        });
        break;
    case TriangleCoverage::kPixelCentresMultisample:
        RasterizeTriangle(edges, setup.clip, rect, [&](const RasterQuad* quads, unsigned count) {
            ShadeRasterQuads<true>(setup, shading, quads, count);
        });
        break;
    case TriangleCoverage::kSamples:
        RasterizeTriangleSamples(edges, setup.multisample.pattern, setup.clip, rect,
                                 [&](const SampleRasterQuad* quads, unsigned count) {
                                     ShadeSampleQuads(setup, shading, quads, count);
                                 });
        break;
    }
}

// What the drawing thread keeps between draws (so nothing is allocated per
// draw: a UI's small draws paid more for the vectors than for their pixels).
struct TriangleGroupScratch {
    std::vector<BinnedPiece> pieces;
    std::vector<uint8_t> tileBusy;
    std::vector<unsigned> busy;
};

// Draws pieces [firstPiece, firstPiece + count) of a draw: set-up and
// binning on the workers, then the tiles on the workers.
void RenderTriangleGroup(const TriangleDrawContext& context, const TrianglePieceSource& source, unsigned firstPiece,
                         unsigned count, TriangleGroupScratch& scratch) {
    if (scratch.pieces.size() < count) scratch.pieces.resize(count);
    WorkerPool& pool = WorkerPool::Instance();
    pool.ParallelFor(count, [&](unsigned k) {
        BinnedPiece& piece = scratch.pieces[k];
        piece.slice = source(firstPiece + k, &piece.storage);
        SetUpAndBinPiece(context, &piece);
    });
    // The tiles any piece draws in, and the pixels to draw.
    scratch.tileBusy.resize(context.grid.Count());
    scratch.busy.clear();
    uint64_t area = 0;
    for (unsigned k = 0; k < count; ++k) {
        area += scratch.pieces[k].area;
        for (const TileBin& bin : scratch.pieces[k].bins) {
            const unsigned tile = bin.tile;
            if (scratch.tileBusy[tile]) continue;
            scratch.tileBusy[tile] = 1;
            scratch.busy.push_back(tile);
        }
    }
    for (unsigned tile : scratch.busy) scratch.tileBusy[tile] = 0;
    const auto drawTile = [&](unsigned index) {
        const unsigned tile = scratch.busy[index];
        const RasterRect rect = context.grid.Rect(tile);
        TriangleShading shading;
        PrepareShading(context, &shading);
        for (unsigned k = 0; k < count; ++k) {
            const BinnedPiece& piece = scratch.pieces[k];
            const auto bin = std::lower_bound(piece.bins.begin(), piece.bins.end(), tile,
                                              [](const TileBin& b, unsigned t) { return b.tile < t; });
            if (bin == piece.bins.end() || bin->tile != tile) continue;
            for (uint32_t e = bin->begin; e < bin->end; ++e) {
                const SetUpTriangle& triangle = piece.triangles[piece.binned[e]];
                SetUpShading(context, triangle, &shading);
                DrawTriangleInTile(context, triangle, shading, rect);
            }
        }
    };
    // Handing tiles to the workers costs a few microseconds; small draws (a
    // UI's quads) are cheaper on the calling thread. The work counts the
    // pixels of the bounding boxes and, for each triangle, its set-up (about
    // as much as 32 pixels): a group of a thousand one-pixel triangles is
    // worth spreading too. The order inside each tile is the same either
    // way, so the image does not change.
    constexpr uint64_t kParallelWork = 16384;  // pixels
    constexpr uint64_t kTriangleWork = 32;     // pixels per triangle
    uint64_t work = area;
    for (unsigned k = 0; k < count; ++k) work += kTriangleWork * scratch.pieces[k].triangleCount;
    if (scratch.busy.size() == 1 || work < kParallelWork) {
        for (unsigned index = 0; index < scratch.busy.size(); ++index) drawTile(index);
    } else {
        pool.ParallelFor(unsigned(scratch.busy.size()), drawTile);
    }
}

void RenderTrianglePieces(unsigned pieceCount, const TrianglePieceSource& source, const PixelPipelineSetup& setup) {
    thread_local TriangleGroupScratch scratch;
    const TriangleDrawContext context{setup, CoverageOf(setup), TileGrid(setup.clip), setup.wrap.Any(),
                                      MergerReadsEyeW(setup)};
    for (unsigned first = 0; first < pieceCount; first += kPiecesPerGroup)
        RenderTriangleGroup(context, source, first, std::min(kPiecesPerGroup, pieceCount - first), scratch);
}

void RenderTriangles(const ScreenPrimitives& primitives, const PixelPipelineSetup& setup) {
    const size_t total = primitives.primitives.size();
    const unsigned pieces = unsigned((total + kTrianglePiece - 1) / kTrianglePiece);
    RenderTrianglePieces(pieces, [&](unsigned piece, ScreenPrimitives*) {
        const size_t first = size_t(piece) * kTrianglePiece;
        return TriangleSlice{&primitives, first, std::min(kTrianglePiece, total - first)};
    }, setup);
}

// Perspective-correct interpolation along a line: v * rhw and rhw linear in t.
void InterpolateLinePixel(const ScreenVertex& a, const ScreenVertex& b, float t, const InterpolantLayout& layout,
                          QuadInterpolants* out) {
    const bool perspective = a.rhw > 0.0f && b.rhw > 0.0f && std::isfinite(a.rhw) && std::isfinite(b.rhw);
    const float qa = perspective ? a.rhw : 1.0f, qb = perspective ? b.rhw : 1.0f;
    const float q = qa + (qb - qa) * t;
    const float z = a.z + (b.z - a.z) * t;
    const float rhw = a.rhw + (b.rhw - a.rhw) * t;
    for (unsigned i = 0; i < 4; ++i) {
        out->z[i] = z;
        out->rhw[i] = rhw;
    }
    for (unsigned slot = 0; slot < kVaryingCount; ++slot) {
        if (!((layout.activeVaryings >> slot) & 1u)) continue;
        const float* va = &a.varyings[slot].x;
        const float* vb = &b.varyings[slot].x;
        for (unsigned c = 0; c < 4; ++c) {
            const float value = (va[c] * qa + (vb[c] * qb - va[c] * qa) * t) / q;
            for (unsigned i = 0; i < 4; ++i) out->varying[slot * 4 + c][i] = value;
        }
    }
}

// The interpolants of one line pixel: perspective-correct along the line,
// flat slots from the provoking vertex. The quad's other pixels repeat it
// (zero derivatives), so the one pixel samples as a line's pixel should.
void LinePixelQuad(const PixelPipelineSetup& setup, const ScreenVertex& a, const ScreenVertex& b,
                   const ScreenVertex& provoking, float t, QuadInterpolants* quad) {
    InterpolateLinePixel(a, b, t, setup.layout, quad);
    for (unsigned slot = 0; slot < kVaryingCount; ++slot) {
        if (!((setup.layout.flatVaryings >> slot) & 1u)) continue;
        const float* value = &provoking.varyings[slot].x;
        for (unsigned c = 0; c < 4; ++c) {
            for (unsigned i = 0; i < 4; ++i) quad->varying[slot * 4 + c][i] = value[c];
        }
    }
}

uint32_t QuadPixelBit(int x, int y) { return 1u << ((x & 1) | ((y & 1) << 1)); }

void RenderLines(const ScreenPrimitives& primitives, const PixelPipelineSetup& setup) {
    std::vector<LinePixel> pixels;
    std::vector<CoveredLinePixel> coveredPixels;
    const MergePrimitive merge{};  // no depth bias for lines (D3D9 "Depth Bias")
    const bool multisample = setup.multisample.samples > 1;
    // ANTIALIASEDLINEENABLE "only applies to non-multisampled render
    // targets" (seed lines 3157-3164): on a multisampled one lines stay
    // aliased and the samples do the antialiasing.
    const bool antialiased = setup.antialiasedLines && !multisample;
    for (const ScreenPrimitive& p : primitives.primitives) {
        ScreenVertex ends[2] = {primitives.vertices[p.vertex[0]], primitives.vertices[p.vertex[1]]};
        ApplyCylindricalWrap(setup.wrap, ends, 2);
        const ScreenVertex& a = ends[0];
        const ScreenVertex& b = ends[1];
        const ScreenVertex& provoking = primitives.vertices[p.provoking];
        if (antialiased) {
            coveredPixels.clear();
            RasterizeAntialiasedLine(a.x, a.y, b.x, b.y, setup.clip.x0, setup.clip.y0, setup.clip.x1, setup.clip.y1,
                                     &coveredPixels);
            for (const CoveredLinePixel& pixel : coveredPixels) {
                QuadInterpolants quad;
                LinePixelQuad(setup, a, b, provoking, pixel.t, &quad);
                const int32_t qx = pixel.x & ~1, qy = pixel.y & ~1;
                const uint32_t bit = QuadPixelBit(pixel.x, pixel.y);
                float alpha[kQuadPixels];
                for (float& value : alpha) value = pixel.coverage;
                ShadeQuadsCoverageAlpha(setup, merge, &quad, &qx, &qy, &bit, alpha, 1);
            }
            continue;
        }
        pixels.clear();
        RasterizeLine(a.x, a.y, b.x, b.y, setup.lastPixel, setup.clip.x0, setup.clip.y0, setup.clip.x1, setup.clip.y1,
                      &pixels);
        for (const LinePixel& pixel : pixels) {
            QuadInterpolants quad;
            LinePixelQuad(setup, a, b, provoking, pixel.t, &quad);
            const int32_t qx = pixel.x & ~1, qy = pixel.y & ~1;
            const uint32_t bit = QuadPixelBit(pixel.x, pixel.y);
            if (multisample) {
                // Lines cover whole pixels: every sample of a drawn pixel.
                ShadeCentreQuadsMultisample(setup, merge, &quad, &qx, &qy, &bit, 1);
            } else {
                ShadeQuads(setup, merge, &quad, &qx, &qy, &bit, 1);
            }
        }
    }
}

}  // namespace

void RenderScreenTrianglePieces(unsigned pieceCount, const std::function<void(unsigned, ScreenPrimitives*)>& build,
                                const ScreenVertex* shared, const PixelPipelineSetup& setup) {
    if (pieceCount == 0 || setup.clip.Empty()) return;
    if (setup.fillMode == D3DFILL_POINT || setup.fillMode == D3DFILL_WIREFRAME) {
        // Converted piece by piece, in order (lines and points are drawn by
        // the calling thread anyway). The pieces must not name shared
        // vertices here: ApplyFillMode reads their own only.
        ScreenPrimitives piece;
        for (unsigned k = 0; k < pieceCount; ++k) {
            build(k, &piece);
            RenderScreenPrimitives(piece, setup);
        }
        return;
    }
    RenderTrianglePieces(pieceCount, [&](unsigned k, ScreenPrimitives* storage) {
        build(k, storage);
        return TriangleSlice{storage, 0, storage->primitives.size(), shared};
    }, setup);
}

void RenderScreenPrimitives(const ScreenPrimitives& primitives, const PixelPipelineSetup& setup) {
    if (primitives.primitives.empty() || setup.clip.Empty()) return;
    switch (primitives.primitiveClass) {
    case PrimitiveClass::kPoint:
        RenderTriangles(ExpandPoints(primitives, setup.pointSprites), setup);
        break;
    case PrimitiveClass::kLine:
        RenderLines(primitives, setup);
        break;
    case PrimitiveClass::kTriangle:
        // Any D3DRS_FILLMODE but point and wireframe fills: SetRenderState
        // takes other values unchecked, and converting only those two
        // keeps the recursion finite (state_sequence fuzzer).
        if (setup.fillMode == D3DFILL_POINT || setup.fillMode == D3DFILL_WIREFRAME) {
            RenderScreenPrimitives(ApplyFillMode(primitives, setup.fillMode), setup);
        } else {
            RenderTriangles(primitives, setup);
        }
        break;
    }
}

}  // namespace soft9
