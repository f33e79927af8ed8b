// Rasterization of one set-up triangle (triangle_setup.h) inside one screen
// tile: the covered pixels as 2x2 quads, the unit the pixel stage works on
// (design.md: "raster: tile -> block -> 2x2 quads, top-left rule").
//
// How, for a large triangle: each pixel row's covered span is exact integer
// arithmetic, walked down the rows with no division after the start
// (TriangleRowWalker); two rows' spans make a row of quads: those inside
// both spans are full with no test, the few at the ends get their coverage
// from four comparisons. For a small triangle (a few quads across) the
// per-row cost would dominate, so each quad of its bounds is tested against
// the edges instead, four pixels at once in 32-bit integers. Both are exact
// and give the same quads. No per-pixel call: the quads go to the sink in
// batches.
//
// Quads are aligned to even render-target coordinates, so a tile whose
// origin is even owns its quads whole (use tiles of even size, e.g. 64x64).
// Order: row-major by quad (y, then x), the same every run.
#pragma once

#include "core/raster/triangle_setup.h"

#include <cstdint>

namespace soft9 {

// A 2x2 block of pixels whose top-left pixel is (x, y), both even. Bit i of
// `coverage` is set when pixel (x + (i & 1), y + (i >> 1)) is covered and
// inside the clip rectangle. A quad with only some bits set still stands
// for all four pixels: the pixel stage runs the others as helper pixels
// (for derivatives) and writes only the covered ones.
struct RasterQuad {
    int32_t x, y;
    uint32_t coverage;  // 1..15
};

// The most quads one sink call receives.
constexpr unsigned kRasterQuadBatch = 64;

// Triangles at most this many pixels wide and high are rasterized by
// testing quads (RasterizeTriangleByQuadTests), larger ones by walking
// spans; the quad path is exact up to kQuadTestMaxExtent.
constexpr int32_t kSmallTriangleExtent = 16;
constexpr int32_t kQuadTestMaxExtent = 64;

// The covered pixels of one row: left <= x < right (none when left >= right).
struct PixelSpan {
    int32_t left, right;
};

// The covered span of each pixel row of a triangle within columns [x0, x1),
// from row `y` downwards, one row per NextRow(), for the rows inside
// TriangleEdges::bounds (which apply the horizontal edges). Exact: every
// span is what testing each pixel centre against the edges would give.
class TriangleRowWalker {
public:
    TriangleRowWalker(const TriangleEdges& triangle, int32_t y, int32_t x0, int32_t x1);

    PixelSpan Span() const {
        int64_t left = x0_, right = x1_;
        for (const ColumnBound& bound : lower_) left = left > bound.quotient ? left : bound.quotient;
        for (const ColumnBound& bound : upper_) {
            const int64_t end = bound.quotient + 1;  // the bound is inclusive
            right = right < end ? right : end;
        }
        if (left >= right) return {x0_, x0_};
        return {static_cast<int32_t>(left), static_cast<int32_t>(right)};
    }

    void NextRow() {
        for (ColumnBound& bound : lower_) bound.Step();
        for (ColumnBound& bound : upper_) bound.Step();
    }

private:
    // floor(M / divisor) kept as quotient and remainder while M steps.
    struct ColumnBound {
        int64_t quotient, remainder, divisor, stepQuotient, stepRemainder;
        void Step() {
            quotient += stepQuotient;
            remainder += stepRemainder;
            const bool carry = remainder >= divisor;
            quotient += carry;
            remainder -= carry ? divisor : 0;
        }
    };
    // A triangle has one or two left edges (x >= quotient) and one or two
    // right edges (x <= quotient); a missing second one is a bound that never
    // binds, so the loops have a fixed length.
    ColumnBound lower_[2], upper_[2];
    int32_t x0_, x1_;
};

// Collects quads into batches for a sink(const RasterQuad*, unsigned).
template <typename QuadSink>
class QuadBatcher {
public:
    explicit QuadBatcher(QuadSink& sink) : sink_(sink) {}
    ~QuadBatcher() {
        if (count_ != 0) sink_(static_cast<const RasterQuad*>(batch_), count_);
    }
    QuadBatcher(const QuadBatcher&) = delete;
    QuadBatcher& operator=(const QuadBatcher&) = delete;

    void Emit(int32_t x, int32_t y, uint32_t coverage) {
        batch_[count_++] = {x, y, coverage};
        if (count_ == kRasterQuadBatch) {
            sink_(static_cast<const RasterQuad*>(batch_), count_);
            count_ = 0;
        }
    }

    // Emit(x, y, 15) for x = from, from + 2, ... below `to`: the count in a
    // local, which the stores into batch_ cannot alias.
    void EmitFull(int32_t from, int32_t to, int32_t y) {
        unsigned count = count_;
        for (int32_t x = from; x < to; x += 2) {
            batch_[count++] = {x, y, 15u};
            if (count == kRasterQuadBatch) {
                sink_(static_cast<const RasterQuad*>(batch_), count);
                count = 0;
            }
        }
        count_ = count;
    }

private:
    QuadSink& sink_;
    RasterQuad batch_[kRasterQuadBatch];
    unsigned count_ = 0;
};

// The span path, for any triangle: `area` is a non-empty rectangle inside
// the triangle's bounds (bounds ∩ clip ∩ tile).
template <typename QuadSink>
void RasterizeTriangleBySpans(const TriangleEdges& triangle, const RasterRect& area, QuadSink&& sink) {
    QuadBatcher<QuadSink> out(sink);
    // Bit 0/1 for pixels x and x + 1 of a span.
    const auto rowBits = [](int32_t x, const PixelSpan& span) {
        return static_cast<uint32_t>(x >= span.left && x < span.right) |
               static_cast<uint32_t>(x + 1 >= span.left && x + 1 < span.right) << 1;
    };
    TriangleRowWalker rows(triangle, area.y0, area.x0, area.x1);
    for (int32_t quadY = area.y0 & ~1; quadY < area.y1; quadY += 2) {
        PixelSpan top{0, 0}, bottom{0, 0};
        if (quadY >= area.y0) {
            top = rows.Span();
            rows.NextRow();
        }
        if (quadY + 1 < area.y1) {
            bottom = rows.Span();
            rows.NextRow();
        }
        const bool topEmpty = top.left >= top.right, bottomEmpty = bottom.left >= bottom.right;
        if (topEmpty && bottomEmpty) continue;
        if (topEmpty) top = {bottom.left, bottom.left};
        if (bottomEmpty) bottom = {top.left, top.left};
        const int32_t from = (top.left < bottom.left ? top.left : bottom.left) & ~1;
        const int32_t to = top.right > bottom.right ? top.right : bottom.right;
        // Quads both spans cover whole: [fullFrom, fullTo), even bounds.
        int32_t fullFrom = ((top.left > bottom.left ? top.left : bottom.left) + 1) & ~1;
        int32_t fullTo = (top.right < bottom.right ? top.right : bottom.right) & ~1;
        if (topEmpty || bottomEmpty || fullFrom > fullTo) fullFrom = fullTo = to;
        int32_t quadX = from;
        for (; quadX < fullFrom; quadX += 2) {
            const uint32_t coverage = rowBits(quadX, top) | rowBits(quadX, bottom) << 2;
            if (coverage != 0) out.Emit(quadX, quadY, coverage);  // 0: between two rows' spans of a sliver
        }
        if (quadX < fullTo) {
            out.EmitFull(quadX, fullTo, quadY);
            quadX = fullTo;
        }
        for (; quadX < to; quadX += 2) {
            const uint32_t coverage = rowBits(quadX, top) | rowBits(quadX, bottom) << 2;
            if (coverage != 0) out.Emit(quadX, quadY, coverage);
        }
    }
}

// The quad path, for triangles with extent <= kQuadTestMaxExtent: every
// quad of the area's bounding quads is tested against the three edges, four
// pixels at once, in 32-bit integers relative to the edges' own vertices
// (exact: a coefficient takes at most 15 bits and an offset 16, so an edge
// value stays below 2^30). Cheaper than walking spans when the triangle is
// a few quads across, since the span walk pays per row and per edge.
template <typename QuadSink>
void RasterizeTriangleByQuadTests(const TriangleEdges& triangle, const RasterRect& area, QuadSink&& sink) {
    if (triangle.extent > kQuadTestMaxExtent) return RasterizeTriangleBySpans(triangle, area, sink);
    QuadBatcher<QuadSink> out(sink);
    const int32_t firstX = area.x0 & ~1, firstY = area.y0 & ~1;
    // Per edge: the value at pixel (firstX, firstY) less the bias, its steps
    // by one quad right and down, and its offsets at the four pixels.
    int32_t rowStart[3], quadStepX[3], quadStepY[3], pixelOffset[3][4];
    for (unsigned e = 0; e < 3; ++e) {
        const EdgeFunction& edge = triangle.edge[e];
        rowStart[e] = static_cast<int32_t>(edge.a * (firstX * kSubPixelScale - edge.originX) +
                                           edge.b * (firstY * kSubPixelScale - edge.originY) - edge.bias);
        const int32_t stepX = static_cast<int32_t>(edge.a * kSubPixelScale);
        const int32_t stepY = static_cast<int32_t>(edge.b * kSubPixelScale);
        quadStepX[e] = 2 * stepX;
        quadStepY[e] = 2 * stepY;
        pixelOffset[e][0] = 0;
        pixelOffset[e][1] = stepX;
        pixelOffset[e][2] = stepY;
        pixelOffset[e][3] = stepX + stepY;
    }
    for (int32_t quadY = firstY; quadY < area.y1; quadY += 2) {
        // Pixel rows outside the area (its first row may be odd, its end too).
        const uint32_t rowMask = (quadY >= area.y0 ? 0x3u : 0u) | (quadY + 1 < area.y1 ? 0xCu : 0u);
        int32_t value[3] = {rowStart[0], rowStart[1], rowStart[2]};
        for (int32_t quadX = firstX; quadX < area.x1; quadX += 2) {
            // A pixel is inside when no edge value is negative: the sign bit
            // of the three values OR-ed together is clear.
            uint32_t outside[4];
            for (unsigned i = 0; i < 4; ++i) {
                outside[i] = static_cast<uint32_t>((value[0] + pixelOffset[0][i]) | (value[1] + pixelOffset[1][i]) |
                                                   (value[2] + pixelOffset[2][i])) >> 31;
            }
            uint32_t coverage = ~(outside[0] | outside[1] << 1 | outside[2] << 2 | outside[3] << 3);
            const uint32_t columnMask = (quadX >= area.x0 ? 0x5u : 0u) | (quadX + 1 < area.x1 ? 0xAu : 0u);
            coverage &= rowMask & columnMask;
            if (coverage != 0) out.Emit(quadX, quadY, coverage);
            for (unsigned e = 0; e < 3; ++e) value[e] += quadStepX[e];
        }
        for (unsigned e = 0; e < 3; ++e) rowStart[e] += quadStepY[e];
    }
}

// Whether the pixels of the non-empty `area` all lie in one quad (one 2x2
// block at even coordinates): the usual case for the pixel-sized triangles
// of a dense mesh.
inline bool InOneQuad(const RasterRect& area) {
    return (area.x0 & ~1) == ((area.x1 - 1) & ~1) && (area.y0 & ~1) == ((area.y1 - 1) & ~1);
}

// For a non-empty `area` inside the triangle's bounds that InOneQuad
// accepts: the coverage of its quad (top-left pixel (area.x0 & ~1,
// area.y0 & ~1)), the pixels inside both the triangle and the area, 0 when
// none is. That is the one quad the rasterizer emits for the triangle in
// that area, or none. Exact for any triangle the setup accepts: the edge
// values are 64-bit, as TriangleEdges allows; no path choice, no batch.
inline uint32_t OneQuadCoverage(const TriangleEdges& triangle, const RasterRect& area) {
    const int64_t quadX = area.x0 & ~1, quadY = area.y0 & ~1;
    // Per pixel i (quadX + (i & 1), quadY + (i >> 1)) the three edge values
    // OR-ed together: negative (outside) when any of them is.
    int64_t any[4] = {0, 0, 0, 0};
    for (const EdgeFunction& edge : triangle.edge) {
        const int64_t value = edge.a * (quadX * kSubPixelScale - edge.originX) +
                              edge.b * (quadY * kSubPixelScale - edge.originY) - edge.bias;
        const int64_t stepX = edge.a * kSubPixelScale, stepY = edge.b * kSubPixelScale;
        any[0] |= value;
        any[1] |= value + stepX;
        any[2] |= value + stepY;
        any[3] |= value + stepX + stepY;
    }
    const uint32_t outside = static_cast<uint32_t>(static_cast<uint64_t>(any[0]) >> 63) |
                             static_cast<uint32_t>(static_cast<uint64_t>(any[1]) >> 63) << 1 |
                             static_cast<uint32_t>(static_cast<uint64_t>(any[2]) >> 63) << 2 |
                             static_cast<uint32_t>(static_cast<uint64_t>(any[3]) >> 63) << 3;
    // Pixel rows and columns of the quad outside the area.
    const uint32_t rowMask = (quadY >= area.y0 ? 0x3u : 0u) | (quadY + 1 < area.y1 ? 0xCu : 0u);
    const uint32_t columnMask = (quadX >= area.x0 ? 0x5u : 0u) | (quadX + 1 < area.x1 ? 0xAu : 0u);
    return ~outside & rowMask & columnMask & 15u;
}

// Emits the quads of `triangle` that have a covered pixel inside
// clip ∩ tile, calling sink(const RasterQuad* quads, unsigned count) with
// up to kRasterQuadBatch quads at a time, in row-major order. `clip` is the
// intersection of viewport, scissor rectangle and render target; `tile` the
// screen tile the calling worker owns (even origin). Both paths give the
// same quads; the choice is only speed.
template <typename QuadSink>
void RasterizeTriangle(const TriangleEdges& triangle, const RasterRect& clip, const RasterRect& tile,
                       QuadSink&& sink) {
    const RasterRect area = Intersect(Intersect(triangle.bounds, clip), tile);
    if (area.Empty()) return;
    if (triangle.extent <= kSmallTriangleExtent) {
        RasterizeTriangleByQuadTests(triangle, area, sink);
    } else {
        RasterizeTriangleBySpans(triangle, area, sink);
    }
}

}  // namespace soft9
