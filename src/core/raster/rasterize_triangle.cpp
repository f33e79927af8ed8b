#include "core/raster/rasterize_triangle.h"

namespace soft9 {

TriangleRowWalker::TriangleRowWalker(const TriangleEdges& triangle, int32_t y, int32_t x0, int32_t x1)
    : x0_(x0), x1_(x1) {
    // Far beyond any column (|x| <= 2^21) and never moving.
    constexpr int64_t kUnbounded = int64_t{1} << 40;
    const ColumnBound noLowerBound{-kUnbounded, 0, 1, 0, 0}, noUpperBound{kUnbounded, 0, 1, 0, 0};
    lower_[0] = lower_[1] = noLowerBound;
    upper_[0] = upper_[1] = noUpperBound;
    unsigned leftCount = 0, rightCount = 0;
    for (const EdgeFunction& edge : triangle.edge) {
        if (edge.a == 0) continue;  // horizontal: TriangleEdges::bounds applies it
        // The bound this edge puts on a row's covered x is floor(M / D) for a
        // number M that changes by a fixed step from one row to the next:
        // one row down, E grows by b * 256. A left edge (a > 0) bounds x
        // from below by ceil(-R / D) = floor((D - 1 - R) / D), where R is
        // E - bias at x = 0 and D = a * 256, so its M falls by b * 256 per
        // row; a right edge bounds x from above by floor(R / D) with
        // D = -a * 256, so its M grows.
        const int64_t divisor = (edge.a > 0 ? edge.a : -edge.a) * kSubPixelScale;
        const FloorQuotient step = FloorDivideExactly((edge.a > 0 ? -edge.b : edge.b) * kSubPixelScale, divisor);
        // E - bias at pixel (0, y); at pixel (x, y) it is this + a * 256 * x.
        const int64_t rowValue = edge.a * (0 - edge.originX) +
                                 edge.b * (static_cast<int64_t>(y) * kSubPixelScale - edge.originY) - edge.bias;
        // Left edge (a > 0): x >= ceil(-rowValue / D) = floor((D - 1 - rowValue) / D).
        // Right edge (a < 0): x <= floor(rowValue / D). D = |a| * 256.
        const int64_t numerator = edge.a > 0 ? divisor - 1 - rowValue : rowValue;
        ColumnBound bound;
        bound.divisor = divisor;
        const FloorQuotient division = FloorDivideExactly(numerator, divisor);
        bound.quotient = division.quotient;
        bound.remainder = division.remainder;
        bound.stepQuotient = step.quotient;
        bound.stepRemainder = step.remainder;
        // At most two of either kind: the a of the three edges sum to zero.
        if (edge.a > 0) {
            lower_[leftCount++] = bound;
        } else {
            upper_[rightCount++] = bound;
        }
    }
}

}  // namespace soft9
