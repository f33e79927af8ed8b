// Triangle setup for the rasterizer: the vertex positions snapped to fixed
// point, the three edge functions with the top-left fill rule, and the
// pixel bounds the renderer bins triangles by (spec partA1 2.4.1, seed
// lines 184-204).
//
// The rules, as D3D9 defines them:
// - A pixel belongs to the triangle when its centre is inside; the centre
//   of pixel (px, py) is the point (px, py) itself, integer coordinates, not
//   (px + 0.5, py + 0.5) (seed line 184: 像素中心用整数坐标表示).
// - A centre exactly on an edge belongs to the triangle when that edge is a
//   top edge (horizontal, the triangle below it) or a left edge (the
//   triangle to its right), and not on a right or bottom edge (seed lines
//   184, 190, 194: the top-left filling convention). So two triangles that
//   share an edge never both draw a pixel, and leave no gap between them.
// - Culling happened before (core/geometry/screen_primitives): clockwise and
//   counterclockwise triangles are rasterized alike.
//
// Sub-pixel precision: x and y are snapped to 1/256 pixel (8 fractional
// bits, round to nearest). The edge functions are then evaluated in exact
// 64-bit integer arithmetic: with |x|, |y| <= kMaxRasterCoordinate (2^21
// pixels, 2^29 fixed-point units) a coordinate difference takes 31 bits and
// an edge function value at most 2^61, so there is no overflow and no
// rounding, and a shared edge is decided the same way by both triangles.
// That range holds the whole guard band (+-8192 pixels, what the geometry
// stage clips to) with room to spare; a triangle with a vertex outside it
// (only pre-transformed vertices with clipping off can have one), or with
// a NaN or infinite coordinate, is rejected by the setup and draws nothing.
#pragma once

#include "core/geometry/screen_primitives.h"

#include <cstdint>

namespace soft9 {

constexpr int kSubPixelBits = 8;
constexpr int64_t kSubPixelScale = int64_t{1} << kSubPixelBits;  // fixed-point units per pixel
constexpr float kMaxRasterCoordinate = 2097152.0f;               // 2^21 pixels

// A rectangle of pixels, [x0, x1) x [y0, y1) (right and bottom exclusive,
// like RECT: spec partA1 2.5). Rectangles given to the rasterizer must lie
// within +-kMaxRasterCoordinate.
struct RasterRect {
    int32_t x0, y0, x1, y1;
    bool Empty() const { return x0 >= x1 || y0 >= y1; }
};

inline RasterRect Intersect(const RasterRect& a, const RasterRect& b) {
    return {a.x0 > b.x0 ? a.x0 : b.x0, a.y0 > b.y0 ? a.y0 : b.y0, a.x1 < b.x1 ? a.x1 : b.x1,
            a.y1 < b.y1 ? a.y1 : b.y1};
}

// One edge, from vertex `origin` to the next. At a point P in fixed-point
// units, E(P) = a * (P.x - originX) + b * (P.y - originY); the triangle's
// interior is where E > 0 (the setup orders the edges so). A pixel centre
// is inside the edge when E(P) - bias >= 0: bias 0 for a top or left edge
// (a centre on it is drawn), 1 for a bottom or right edge (it is not).
struct EdgeFunction {
    int64_t a, b;
    int64_t originX, originY;
    int64_t bias;
    // What walking the edge down the rows needs (its divisor |a| * 256 and
    // its step per row) is worked out by TriangleRowWalker
    // (rasterize_triangle.h) from a and b: only triangles that take the span
    // path pay for its division, not every triangle set up.
};

struct TriangleEdges {
    EdgeFunction edge[3];
    int64_t x[3], y[3];  // the snapped positions, in the order the vertices were given
    // The pixels whose centres lie in the triangle's bounding box (before any
    // clip rectangle), less a bottom edge's row: what the renderer bins by.
    // Rows outside it hold no covered pixel; the rows inside are bounded by
    // the edges that are not horizontal.
    RasterRect bounds;
    // The larger of the vertices' spread in x and in y, in whole pixels
    // (rounded up): what picks the rasterization path.
    int32_t extent;
    // The winding on screen (y down) of the vertices as given, after
    // snapping: true for clockwise (D3D9's front face under D3DCULL_CCW).
    bool clockwise;
};

// floor(n / d) for d > 0 and any sign of n (C++ division truncates).
inline int64_t FloorDivide(int64_t n, int64_t d) {
    const int64_t q = n / d;
    return (n % d != 0 && n < 0) ? q - 1 : q;
}

// floor(n / d) and n - floor(n / d) * d (in [0, d)), exactly, for d > 0 and
// |n| < 2^62. A double division estimates the quotient (within a few
// units: |n / d| < 2^62 / 256 here, relative error 2^-52) and integer steps
// correct it: cheaper than a 64-bit integer division, which takes tens of
// cycles and is paid per edge per triangle and tile.
struct FloorQuotient {
    int64_t quotient, remainder;
};
inline FloorQuotient FloorDivideExactly(int64_t n, int64_t d) {
    int64_t quotient = static_cast<int64_t>(static_cast<double>(n) / static_cast<double>(d));
    int64_t remainder = n - quotient * d;
    while (remainder < 0) {
        --quotient;
        remainder += d;
    }
    while (remainder >= d) {
        ++quotient;
        remainder -= d;
    }
    return {quotient, remainder};
}

// Converts a coordinate in pixels to fixed point (1/256 pixel, round to
// nearest, ties to even). The caller has checked the range.
int64_t SnapToSubPixel(float pixels);

// Snaps the three positions and builds the edge functions. Returns false,
// leaving `out` unspecified, when the triangle covers no pixel centre for
// sure: zero area after snapping, a coordinate outside
// +-kMaxRasterCoordinate, or one that is NaN or infinite.
bool SetupTriangleEdges(const ScreenVertex& v0, const ScreenVertex& v1, const ScreenVertex& v2,
                        TriangleEdges* out);

// SetupTriangleEdges for multisampled rendering (rasterize_triangle_samples.h):
// the same edges, with `bounds` grown by one pixel on every side so that it
// holds every pixel that has a sample (within a pixel of its centre) in the
// triangle; a triangle that covers no pixel centre is kept. Returns false
// only for zero snapped area or a coordinate out of range.
bool SetupTriangleEdgesForSamples(const ScreenVertex& v0, const ScreenVertex& v1, const ScreenVertex& v2,
                                  TriangleEdges* out);

// Whether the triangle may cover a pixel centre of `rect`: false only when
// it surely covers none (its bounds miss the rectangle, or one edge has the
// whole rectangle outside). For binning triangles to screen tiles.
bool TriangleMayCoverRect(const TriangleEdges& triangle, const RasterRect& rect);

// The same for the samples of the pixels of `rect` (a triangle from
// SetupTriangleEdgesForSamples): the test on `rect` grown by one pixel,
// whose centres enclose every sample of `rect`.
inline bool TriangleSamplesMayCoverRect(const TriangleEdges& triangle, const RasterRect& rect) {
    return TriangleMayCoverRect(triangle, RasterRect{rect.x0 - 1, rect.y0 - 1, rect.x1 + 1, rect.y1 + 1});
}

}  // namespace soft9
