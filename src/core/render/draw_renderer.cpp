#include "core/render/draw_renderer.h"

#include "core/raster/rasterize_line.h"
#include "core/raster/rasterize_triangle.h"
#include "core/raster/rasterize_triangle_samples.h"
#include "core/sched/worker_pool.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace soft9 {

namespace {

struct PreparedTriangle {
    TriangleEdges edges;
    TriangleInterpolants interpolants;
    MergePrimitive merge;
};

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

// Shades a batch of raster quads of one triangle.
template <bool Multisample>
void ShadeRasterQuads(const PixelPipelineSetup& setup, const PreparedTriangle& triangle, const RasterQuad* quads,
                      unsigned count) {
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
void ShadeSampleQuads(const PixelPipelineSetup& setup, const PreparedTriangle& triangle,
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

// Sets up one primitive's edges and planes; false when it covers nothing
// (degenerate, culled by the fill rules, or outside the clip rectangle).
bool PrepareTriangle(const ScreenPrimitives& primitives, const ScreenPrimitive& p, const PixelPipelineSetup& setup,
                     bool perSample, bool readsRhw, PreparedTriangle* t) {
    ScreenVertex wrapped[3];
    const ScreenVertex* corners[3] = {&primitives.vertices[p.vertex[0]], &primitives.vertices[p.vertex[1]],
                                      &primitives.vertices[p.vertex[2]]};
    if (setup.wrap.Any()) {
        for (unsigned i = 0; i < 3; ++i) wrapped[i] = *corners[i];
        ApplyCylindricalWrap(setup.wrap, wrapped, 3);
        for (unsigned i = 0; i < 3; ++i) corners[i] = &wrapped[i];
    }
    const ScreenVertex& v0 = *corners[0];
    const ScreenVertex& v1 = *corners[1];
    const ScreenVertex& v2 = *corners[2];
    if (perSample) {
        if (!SetupTriangleEdgesForSamples(v0, v1, v2, &t->edges)) return false;
        if (!TriangleSamplesMayCoverRect(t->edges, setup.clip)) return false;
    } else {
        if (!SetupTriangleEdges(v0, v1, v2, &t->edges)) return false;
        if (!TriangleMayCoverRect(t->edges, setup.clip)) return false;
    }
    SetupTriangleInterpolants(t->edges, v0, v1, v2, primitives.vertices[p.provoking], setup.layout, &t->interpolants);
    t->interpolants.readsRhw = readsRhw;
    const float slope = std::max(std::fabs(t->interpolants.z.ddx), std::fabs(t->interpolants.z.ddy));
    t->merge.depthOffset = DepthBiasOffset(setup.merger.depthStencil, slope);
    t->merge.counterClockwise = !t->edges.clockwise;
    return true;
}

// A draw's triangles go through the tiles in chunks of this many: set up,
// binned and rasterized one chunk after the other. A prepared triangle is
// about 1 KB (its planes), so a chunk stays in the caches where a whole
// draw of a million triangles would stream a gigabyte through memory. Each
// tile still draws its triangles in submission order (chunk by chunk), so
// the image is the same as in one pass.
constexpr size_t kTriangleChunk = 4096;
// Triangles per set-up task: the workers prepare a chunk's parts at once.
constexpr size_t kPreparePart = 512;

// The prepared triangles of the chunk being drawn and its tile bins, kept
// between draws on the drawing thread (so nothing is allocated per draw: a
// UI's small draws paid more for the vectors than for their pixels).
struct PreparedChunk {
    std::vector<PreparedTriangle> triangles;
    std::vector<uint8_t> accepted;  // slot i holds a triangle that may cover pixels
    // Per tile, the chunk's triangles in submission order; every bin is
    // empty between chunks (only the busy ones are cleared).
    std::vector<std::vector<uint32_t>> bins;
    std::vector<unsigned> busy;  // the tiles with triangles, in first-binned order
};

void PrepareChunk(const ScreenPrimitives& primitives, const PixelPipelineSetup& setup, bool perSample, size_t first,
                  size_t count, PreparedChunk* chunk) {
    if (chunk->triangles.size() < count) {
        chunk->triangles.resize(count);
        chunk->accepted.resize(count);
    }
    const bool readsRhw = MergerReadsEyeW(setup);
    const auto preparePart = [&](unsigned part) {
        const size_t begin = size_t(part) * kPreparePart;
        const size_t stop = std::min(count, begin + kPreparePart);
        for (size_t i = begin; i < stop; ++i) {
            chunk->accepted[i] = PrepareTriangle(primitives, primitives.primitives[first + i], setup, perSample,
                                                 readsRhw, &chunk->triangles[i]);
        }
    };
    WorkerPool::Instance().ParallelFor(unsigned((count + kPreparePart - 1) / kPreparePart), preparePart);
}

// Bins the chunk's first triangleCount slots to tiles and draws the tiles.
void RenderTriangleChunk(const PixelPipelineSetup& setup, TriangleCoverage mode, PreparedChunk& chunk,
                         size_t triangleCount) {
    const bool perSample = mode == TriangleCoverage::kSamples;
    const std::vector<PreparedTriangle>& triangles = chunk.triangles;
    // Tiles over the clip rectangle, aligned to the tile grid of the target
    // (so a tile's origin is even).
    const RasterRect& clip = setup.clip;
    const int32_t tileX0 = clip.x0 - ((clip.x0 % kRenderTileSize) + kRenderTileSize) % kRenderTileSize;
    const int32_t tileY0 = clip.y0 - ((clip.y0 % kRenderTileSize) + kRenderTileSize) % kRenderTileSize;
    const unsigned columns = unsigned((clip.x1 - tileX0 + kRenderTileSize - 1) / kRenderTileSize);
    const unsigned rows = unsigned((clip.y1 - tileY0 + kRenderTileSize - 1) / kRenderTileSize);
    const auto tileRect = [&](unsigned tile) {
        const int32_t x = tileX0 + int32_t(tile % columns) * kRenderTileSize;
        const int32_t y = tileY0 + int32_t(tile / columns) * kRenderTileSize;
        return RasterRect{x, y, x + kRenderTileSize, y + kRenderTileSize};
    };
    // Bin: each tile's triangles in submission order.
    std::vector<std::vector<uint32_t>>& bins = chunk.bins;
    std::vector<unsigned>& busy = chunk.busy;
    if (bins.size() < size_t(columns) * rows) bins.resize(size_t(columns) * rows);
    for (uint32_t i = 0; i < triangleCount; ++i) {
        if (!chunk.accepted[i]) continue;
        const RasterRect area = Intersect(triangles[i].edges.bounds, clip);
        if (area.Empty()) continue;
        const unsigned c0 = unsigned((area.x0 - tileX0) / kRenderTileSize);
        const unsigned c1 = unsigned((area.x1 - 1 - tileX0) / kRenderTileSize);
        const unsigned r0 = unsigned((area.y0 - tileY0) / kRenderTileSize);
        const unsigned r1 = unsigned((area.y1 - 1 - tileY0) / kRenderTileSize);
        for (unsigned r = r0; r <= r1; ++r) {
            for (unsigned c = c0; c <= c1; ++c) {
                const unsigned tile = r * columns + c;
                if (c0 != c1 || r0 != r1) {
                    const RasterRect part = Intersect(tileRect(tile), clip);
                    if (perSample ? !TriangleSamplesMayCoverRect(triangles[i].edges, part)
                                  : !TriangleMayCoverRect(triangles[i].edges, part)) {
                        continue;
                    }
                }
                if (bins[tile].empty()) busy.push_back(tile);
                bins[tile].push_back(i);
            }
        }
    }
    const auto drawTile = [&](unsigned index) {
        const unsigned tile = busy[index];
        const RasterRect rect = tileRect(tile);
        for (uint32_t i : bins[tile]) {
            const PreparedTriangle& triangle = triangles[i];
            switch (mode) {
            case TriangleCoverage::kPixelCentres:
                RasterizeTriangle(triangle.edges, clip, rect, [&](const RasterQuad* quads, unsigned count) {
                    ShadeRasterQuads<false>(setup, triangle, quads, count);
                });
                break;
            case TriangleCoverage::kPixelCentresMultisample:
                RasterizeTriangle(triangle.edges, clip, rect, [&](const RasterQuad* quads, unsigned count) {
                    ShadeRasterQuads<true>(setup, triangle, quads, count);
                });
                break;
            case TriangleCoverage::kSamples:
                RasterizeTriangleSamples(triangle.edges, setup.multisample.pattern, clip, rect,
                                         [&](const SampleRasterQuad* quads, unsigned count) {
                                             ShadeSampleQuads(setup, triangle, quads, count);
                                         });
                break;
            }
        }
    };
    // Handing tiles to the workers costs a few microseconds; small draws (a
    // UI's quads) are cheaper on the calling thread. The order inside each
    // tile is the same either way, so the image does not change.
    uint64_t area = 0;
    for (uint32_t i = 0; i < triangleCount; ++i) {
        if (!chunk.accepted[i]) continue;
        const RasterRect box = Intersect(triangles[i].edges.bounds, clip);
        if (!box.Empty()) area += uint64_t(box.x1 - box.x0) * uint64_t(box.y1 - box.y0);
    }
    constexpr uint64_t kParallelArea = 16384;  // pixels of bounding boxes
    if (busy.size() == 1 || area < kParallelArea) {
        for (unsigned index = 0; index < busy.size(); ++index) drawTile(index);
    } else {
        WorkerPool::Instance().ParallelFor(unsigned(busy.size()), drawTile);
    }
    for (unsigned tile : busy) bins[tile].clear();
    busy.clear();
}

void RenderTriangles(const ScreenPrimitives& primitives, const PixelPipelineSetup& setup) {
    const TriangleCoverage mode = CoverageOf(setup);
    const bool perSample = mode == TriangleCoverage::kSamples;
    thread_local PreparedChunk chunk;
    const size_t total = primitives.primitives.size();
    for (size_t first = 0; first < total; first += kTriangleChunk) {
        const size_t count = std::min(kTriangleChunk, total - first);
        PrepareChunk(primitives, setup, perSample, first, count, &chunk);
        RenderTriangleChunk(setup, mode, chunk, count);
    }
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
