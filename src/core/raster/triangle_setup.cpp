#include "core/raster/triangle_setup.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace soft9 {
namespace {

#if !defined(__SSE2__)
bool InRasterRange(float coordinate) { return std::fabs(coordinate) <= kMaxRasterCoordinate; }  // false for NaN
#endif

// floor(n / 256) and ceil(n / 256) for any sign of n: an arithmetic shift
// right by kSubPixelBits is the floor (GCC, Clang and MSVC shift signed
// values arithmetically), the same integers FloorDivide gives without its
// division and remainder fix-up.
static_assert((int64_t{-1} >> 1) == -1, "arithmetic right shift of negative values");
int64_t FloorToPixel(int64_t n) { return n >> kSubPixelBits; }
int64_t CeilToPixel(int64_t n) { return (n + kSubPixelScale - 1) >> kSubPixelBits; }

// The edge from (ax, ay) to (bx, by) of a triangle whose interior is on the
// side where E > 0. Top-left classification (seed line 190): the edge is a
// left edge when E grows with x (the interior lies to its right), and a
// top edge when it is horizontal (a == 0) and E grows with y (the interior
// lies below it, y down). Every other edge is a right or bottom edge.
EdgeFunction MakeEdge(int64_t ax, int64_t ay, int64_t bx, int64_t by) {
    EdgeFunction edge;
    edge.a = ay - by;
    edge.b = bx - ax;
    edge.originX = ax;
    edge.originY = ay;
    // Non-short-circuit & and |: no branches (set-up runs per triangle).
    const bool topOrLeft = (edge.a > 0) | ((edge.a == 0) & (edge.b > 0));
    edge.bias = topOrLeft ? 0 : 1;
    return edge;
}

}  // namespace

int64_t SnapToSubPixel(float pixels) {
    // Scaling by a power of two is exact; the rounding to an integer is the
    // only rounding, to nearest with ties to even: adding and taking away
    // 1.5 * 2^52 leaves a double of magnitude below 2^51 rounded to an
    // integer in the default rounding mode (cheaper than a call to nearbyint;
    // exact with SSE2 doubles and without -ffast-math, which soft9 builds use).
    constexpr double kRoundingBias = 6755399441055744.0;  // 1.5 * 2^52
    const double scaled = static_cast<double>(pixels) * static_cast<double>(kSubPixelScale);
    return static_cast<int64_t>((scaled + kRoundingBias) - kRoundingBias);
}

namespace {

// The edges and bounds of SetupTriangleEdges; false only for a triangle of
// zero snapped area or with a coordinate out of range (the bounds may be
// empty: no pixel centre inside).
bool SetupEdgesAndBounds(const ScreenVertex& v0, const ScreenVertex& v1, const ScreenVertex& v2,
                         TriangleEdges* out) {
#if defined(__SSE2__)
    // InRasterRange and SnapToSubPixel on four coordinates per register:
    // |c| <= 2^21 by clearing the sign (false for NaN, as fabs's compare).
    // SnapToSubPixel rounds the exact c * 256 to an integer in the current
    // rounding mode (to nearest, ties to even, by default); c * 256 is exact
    // in float too (a power of two, |c * 256| <= 2^29), and CVTPS2DQ rounds
    // it to an integer in the same mode: the same integers, without the
    // conversions to double.
    static_assert(offsetof(ScreenVertex, y) == offsetof(ScreenVertex, x) + sizeof(float), "x, y adjacent");
    const auto loadXy = [](const ScreenVertex& v) {
        return _mm_loadl_pi(_mm_setzero_ps(), reinterpret_cast<const __m64*>(&v.x));
    };
    const __m128 xy01 = _mm_movelh_ps(loadXy(v0), loadXy(v1)), xy2 = loadXy(v2);
    const __m128 signBit = _mm_set1_ps(-0.0f), limit = _mm_set1_ps(kMaxRasterCoordinate);
    const int inRange01 = _mm_movemask_ps(_mm_cmple_ps(_mm_andnot_ps(signBit, xy01), limit));
    const int inRange2 = _mm_movemask_ps(_mm_cmple_ps(_mm_andnot_ps(signBit, xy2), limit));
    if (inRange01 != 0xf || (inRange2 & 3) != 3) return false;
    const __m128 scale = _mm_set1_ps(static_cast<float>(kSubPixelScale));
    alignas(16) int32_t snapped[8];
    _mm_store_si128(reinterpret_cast<__m128i*>(snapped), _mm_cvtps_epi32(_mm_mul_ps(xy01, scale)));
    _mm_store_si128(reinterpret_cast<__m128i*>(snapped + 4), _mm_cvtps_epi32(_mm_mul_ps(xy2, scale)));
    // In locals (registers) for the arithmetic below, which would otherwise
    // reload them from *out after every store through it.
    const int64_t x[3] = {snapped[0], snapped[2], snapped[4]};
    const int64_t y[3] = {snapped[1], snapped[3], snapped[5]};
#else
    const ScreenVertex* vertices[3] = {&v0, &v1, &v2};
    int64_t x[3], y[3];
    for (unsigned i = 0; i < 3; ++i) {
        if (!InRasterRange(vertices[i]->x) || !InRasterRange(vertices[i]->y)) return false;
        x[i] = SnapToSubPixel(vertices[i]->x);
        y[i] = SnapToSubPixel(vertices[i]->y);
    }
#endif
    for (unsigned i = 0; i < 3; ++i) {
        out->x[i] = x[i];
        out->y[i] = y[i];
    }
    // Twice the signed area; positive when clockwise on screen (y down), the
    // convention of screen_primitives' culling.
    const int64_t area2 = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
    if (area2 == 0) return false;
    const bool clockwise = area2 > 0;
    out->clockwise = clockwise;
    // The edges in the order that puts the interior on the E > 0 side: the
    // given order for a clockwise triangle, reversed otherwise.
    // Clockwise: 0->1, 1->2, 2->0; counterclockwise: 0->2, 2->1, 1->0,
    // which is the clockwise order with vertices 1 and 2 swapped: two
    // selects per coordinate (a table lookup per corner cost more).
    const int64_t x1 = clockwise ? x[1] : x[2], y1 = clockwise ? y[1] : y[2];
    const int64_t x2 = clockwise ? x[2] : x[1], y2 = clockwise ? y[2] : y[1];
    out->edge[0] = MakeEdge(x[0], y[0], x1, y1);
    out->edge[1] = MakeEdge(x1, y1, x2, y2);
    out->edge[2] = MakeEdge(x2, y2, x[0], y[0]);
    const int64_t minX = std::min({x[0], x[1], x[2]}), maxX = std::max({x[0], x[1], x[2]});
    const int64_t minY = std::min({y[0], y[1], y[2]}), maxY = std::max({y[0], y[1], y[2]});
    const int64_t spread = std::max(maxX - minX, maxY - minY);
    out->extent = static_cast<int32_t>(CeilToPixel(spread));
    // Pixel centres px * 256 in [minX, maxX]: ceil(minX / 256) .. floor(maxX / 256).
    out->bounds.x0 = static_cast<int32_t>(CeilToPixel(minX));
    out->bounds.y0 = static_cast<int32_t>(CeilToPixel(minY));
    out->bounds.x1 = static_cast<int32_t>(FloorToPixel(maxX) + 1);
    out->bounds.y1 = static_cast<int32_t>(FloorToPixel(maxY) + 1);
    // A horizontal edge bounds rows, and the bounds already say the same for
    // a top edge (its row is the first). A bottom edge on a row of pixel
    // centres keeps that row out (seed line 194: the bottom edge is not
    // drawn); the row touches the triangle nowhere else. So the rasterizer
    // needs to walk only the edges that bound columns.
    if ((maxY & (kSubPixelScale - 1)) == 0) {  // maxY % 256 == 0, for either sign
        for (const EdgeFunction& edge : out->edge) {
            if (edge.a == 0 && edge.b < 0 && edge.originY == maxY) --out->bounds.y1;
        }
    }
    return true;
}

}  // namespace

bool SetupTriangleEdges(const ScreenVertex& v0, const ScreenVertex& v1, const ScreenVertex& v2,
                        TriangleEdges* out) {
    return SetupEdgesAndBounds(v0, v1, v2, out) && !out->bounds.Empty();
}

bool SetupTriangleEdgesForSamples(const ScreenVertex& v0, const ScreenVertex& v1, const ScreenVertex& v2,
                                  TriangleEdges* out) {
    if (!SetupEdgesAndBounds(v0, v1, v2, out)) return false;
    // Samples lie less than a pixel from their centre: one more pixel on
    // every side holds every pixel with a sample in the triangle's box.
    out->bounds = {out->bounds.x0 - 1, out->bounds.y0 - 1, out->bounds.x1 + 1, out->bounds.y1 + 1};
    return true;
}

bool TriangleMayCoverRect(const TriangleEdges& triangle, const RasterRect& rect) {
    const RasterRect overlap = Intersect(triangle.bounds, rect);
    if (overlap.Empty()) return false;
    for (const EdgeFunction& edge : triangle.edge) {
        // The pixel centre of the overlap where this edge's function is
        // largest: if even it is outside, every centre is.
        const int64_t px = (edge.a > 0 ? overlap.x1 - 1 : overlap.x0) * kSubPixelScale;
        const int64_t py = (edge.b > 0 ? overlap.y1 - 1 : overlap.y0) * kSubPixelScale;
        if (edge.a * (px - edge.originX) + edge.b * (py - edge.originY) - edge.bias < 0) return false;
    }
    return true;
}

}  // namespace soft9
