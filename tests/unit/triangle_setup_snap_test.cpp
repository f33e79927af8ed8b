// Triangle set-up snaps each position to 1/256 pixel, rounding to nearest
// with ties to even (triangle_setup.h), for every coordinate in range:
// ties (odd multiples of 1/512), negative values, values near the
// +-2^21 limit, tiny and subnormal ones. The expected integers are worked
// out here with std::nearbyint on the exact double x * 256, independently
// of the set-up's own arithmetic.
#include "core/raster/triangle_setup.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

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

int64_t Snapped(float coordinate) {
    return static_cast<int64_t>(std::nearbyint(static_cast<double>(coordinate) * 256.0));
}

std::vector<float> Coordinates() {
    std::vector<float> values = {0.0f, -0.0f, 1.0f / 512.0f, 3.0f / 512.0f, -1.0f / 512.0f, -3.0f / 512.0f,
                                 0.5f / 256.0f + 7.0f, -(0.5f / 256.0f) - 7.0f, 1e-30f,
                                 std::numeric_limits<float>::denorm_min(), -std::numeric_limits<float>::denorm_min(),
                                 2097152.0f, -2097152.0f, 2097151.75f, -2097151.875f, 1234.56789f, -987.654321f};
    // Ties and near-ties at many magnitudes: k / 512 for odd k, and the
    // floats either side of them.
    for (int k = -4001; k <= 4001; k += 2) {
        const float tie = static_cast<float>(k) / 512.0f;
        values.push_back(tie);
        values.push_back(std::nextafter(tie, 1e9f));
        values.push_back(std::nextafter(tie, -1e9f));
    }
    for (float scale = 1.0f; scale < 2e6f; scale *= 3.7f) {
        values.push_back(scale * 0.123457f);
        values.push_back(-scale * 0.654321f);
    }
    return values;
}

TEST(TriangleSetupSnap, RoundsToNearestWithTiesToEven) {
    const std::vector<float> values = Coordinates();
    for (size_t i = 0; i < values.size(); ++i) {
        const float x = values[i], y = values[(i * 7 + 3) % values.size()];
        // A right angle at (x, y) with legs of 4 pixels (inside the range:
        // the legs point towards the origin).
        const float dx = x > 0.0f ? -4.0f : 4.0f, dy = y > 0.0f ? -4.0f : 4.0f;
        const ScreenVertex v[3] = {At(x, y), At(x + dx, y), At(x, y + dy)};
        TriangleEdges edges;
        if (!SetupTriangleEdgesForSamples(v[0], v[1], v[2], &edges)) {
            ADD_FAILURE() << "rejected x " << x << " y " << y;
            continue;
        }
        for (unsigned c = 0; c < 3; ++c) {
            EXPECT_EQ(edges.x[c], Snapped(v[c].x)) << "x " << v[c].x;
            EXPECT_EQ(edges.y[c], Snapped(v[c].y)) << "y " << v[c].y;
        }
    }
}

TEST(TriangleSetupSnap, CoordinatesOutOfRangeOrNotFiniteAreRejected) {
    const float bad[] = {2097152.25f, -2097152.25f, std::numeric_limits<float>::infinity(),
                         -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN()};
    for (float value : bad) {
        for (unsigned corner = 0; corner < 3; ++corner) {
            for (unsigned axis = 0; axis < 2; ++axis) {
                ScreenVertex v[3] = {At(0.0f, 0.0f), At(10.0f, 0.0f), At(0.0f, 10.0f)};
                (axis == 0 ? v[corner].x : v[corner].y) = value;
                TriangleEdges edges;
                EXPECT_FALSE(SetupTriangleEdgesForSamples(v[0], v[1], v[2], &edges))
                    << value << " at corner " << corner << " axis " << axis;
            }
        }
    }
}

}  // namespace
}  // namespace soft9
