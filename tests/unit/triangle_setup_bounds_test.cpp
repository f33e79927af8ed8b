// The integer rounding of triangle set-up on negative and fractional
// fixed-point positions: the bounding box holds the pixel centres
// ceil(min / 256) .. floor(max / 256) (pixel centres at integer
// coordinates in soft9's fixed-point space), a bottom edge on a row of
// centres keeps that row out (seed line 194), the extent is the spread in
// whole pixels rounded up, and the interpolants' origin is the pixel
// nearest the first vertex. Expected values are worked out here in double
// with std::floor / std::ceil, independently of the shifts the set-up uses.
#include "core/raster/triangle_interpolants.h"
#include "core/raster/triangle_setup.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace soft9 {
namespace {

ScreenVertex At(float x, float y) {
    ScreenVertex v{};
    v.x = x;
    v.y = y;
    v.z = 0.5f;
    v.rhw = 1.0f;
    return v;
}

struct Expected {
    int32_t x0, y0, x1, y1, extent;
};

// Positions are multiples of 1/256 pixel, so snapping leaves them exact.
Expected FromDefinition(const ScreenVertex* v) {
    const double minX = std::min({v[0].x, v[1].x, v[2].x}), maxX = std::max({v[0].x, v[1].x, v[2].x});
    const double minY = std::min({v[0].y, v[1].y, v[2].y}), maxY = std::max({v[0].y, v[1].y, v[2].y});
    Expected e;
    e.x0 = static_cast<int32_t>(std::ceil(minX));
    e.y0 = static_cast<int32_t>(std::ceil(minY));
    e.x1 = static_cast<int32_t>(std::floor(maxX)) + 1;
    e.y1 = static_cast<int32_t>(std::floor(maxY)) + 1;
    e.extent = static_cast<int32_t>(std::ceil(std::max(maxX - minX, maxY - minY)));
    // A horizontal edge at the largest y is a bottom edge: on a row of
    // centres (integer y) that row is not drawn.
    for (unsigned i = 0; i < 3; ++i) {
        const ScreenVertex& a = v[i];
        const ScreenVertex& b = v[(i + 1) % 3];
        if (a.y == b.y && a.y == maxY && maxY == std::floor(maxY)) --e.y1;
    }
    return e;
}

void ExpectBounds(const ScreenVertex* v) {
    const double area2 = (double(v[1].x) - v[0].x) * (double(v[2].y) - v[0].y) -
                         (double(v[2].x) - v[0].x) * (double(v[1].y) - v[0].y);
    const Expected e = FromDefinition(v);
    TriangleEdges edges;
    const bool drawn = SetupTriangleEdges(v[0], v[1], v[2], &edges);
    // Zero area, or no pixel centre in the box: nothing to draw.
    if (area2 == 0.0 || e.x0 >= e.x1 || e.y0 >= e.y1) {
        EXPECT_FALSE(drawn);
        return;
    }
    ASSERT_TRUE(drawn);
    EXPECT_EQ(edges.bounds.x0, e.x0);
    EXPECT_EQ(edges.bounds.y0, e.y0);
    EXPECT_EQ(edges.bounds.x1, e.x1);
    EXPECT_EQ(edges.bounds.y1, e.y1);
    EXPECT_EQ(edges.extent, e.extent);

    TriangleInterpolants planes;
    SetupTriangleInterpolants(edges, v[0], v[1], v[2], v[0], InterpolantLayout{}, &planes);
    // floor(x + 1/2): the nearest pixel, ties up.
    EXPECT_EQ(planes.originX, static_cast<int32_t>(std::floor(double(v[0].x) + 0.5)));
    EXPECT_EQ(planes.originY, static_cast<int32_t>(std::floor(double(v[0].y) + 0.5)));
}

TEST(TriangleSetupBounds, NegativeAndFractionalPositionsBothWindings) {
    const float coordinates[] = {-7.0f, -6.5f, -3.99609375f, -3.00390625f, -1.0f, -0.5f, -0.00390625f,
                                 0.0f,  0.00390625f, 0.5f, 2.0f, 2.99609375f, 5.25f};
    unsigned checked = 0;
    for (float ax : coordinates) {
        for (float by : coordinates) {
            for (float cx : coordinates) {
                // Clockwise and counterclockwise, with a horizontal edge
                // at the bottom (larger y) or the top.
                const ScreenVertex bottomEdge[3] = {At(ax, by - 4.0f), At(cx + 6.0f, by), At(cx - 6.0f, by)};
                const ScreenVertex bottomEdgeReversed[3] = {bottomEdge[0], bottomEdge[2], bottomEdge[1]};
                const ScreenVertex topEdge[3] = {At(ax, by + 4.0f), At(cx - 6.0f, by), At(cx + 6.0f, by)};
                const ScreenVertex slanted[3] = {At(ax, by), At(cx, by + 3.5f), At(ax + 2.75f, cx)};
                for (const ScreenVertex* triangle : {bottomEdge, bottomEdgeReversed, topEdge, slanted}) {
                    ExpectBounds(triangle);
                    ++checked;
                }
            }
        }
    }
    EXPECT_GT(checked, 1000u);
}


// Every one of the six coordinates is range-checked: |c| <= 2^21 pixels
// (kMaxRasterCoordinate) is accepted, beyond it, infinite or NaN rejects
// the triangle.
TEST(TriangleSetupBounds, EachCoordinateIsRangeChecked) {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    const float limit = 2097152.0f, beyond = std::nextafter(limit, inf);
    for (unsigned coordinate = 0; coordinate < 6; ++coordinate) {
        for (float bad : {beyond, -beyond, inf, -inf, nan}) {
            ScreenVertex v[3] = {At(1.0f, 1.0f), At(9.0f, 1.0f), At(1.0f, 9.0f)};
            float* c = coordinate % 2 == 0 ? &v[coordinate / 2].x : &v[coordinate / 2].y;
            *c = bad;
            TriangleEdges edges;
            EXPECT_FALSE(SetupTriangleEdgesForSamples(v[0], v[1], v[2], &edges)) << coordinate << " " << bad;
            // At the limit itself the triangle is kept (it has area).
            *c = bad < 0.0f ? -limit : limit;
            EXPECT_TRUE(SetupTriangleEdgesForSamples(v[0], v[1], v[2], &edges)) << coordinate << " " << *c;
        }
    }
}

// Snapping to 1/256 pixel rounds to nearest, ties to even, for every
// coordinate: the snapped positions are nearbyint(c * 256) in the default
// rounding mode.
TEST(TriangleSetupBounds, SnappingRoundsToNearestEven) {
    const float offsets[] = {0.5f / 256, 1.5f / 256, 2.5f / 256, -0.5f / 256, -1.5f / 256, 0.3f / 256, -0.7f / 256};
    for (float a : offsets) {
        for (float b : offsets) {
            const ScreenVertex v[3] = {At(3.0f + a, 2.0f + b), At(20.0f + b, 4.0f - a), At(5.0f - a, 30.0f + b)};
            TriangleEdges edges;
            ASSERT_TRUE(SetupTriangleEdgesForSamples(v[0], v[1], v[2], &edges));
            for (unsigned i = 0; i < 3; ++i) {
                EXPECT_EQ(edges.x[i], static_cast<int64_t>(std::nearbyint(double(v[i].x) * 256.0))) << i;
                EXPECT_EQ(edges.y[i], static_cast<int64_t>(std::nearbyint(double(v[i].y) * 256.0))) << i;
            }
        }
    }
}

}  // namespace
}  // namespace soft9
