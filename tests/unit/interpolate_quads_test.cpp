// InterpolateQuads (a batch of quads, plane by plane) must give exactly
// InterpolateQuad's values for every quad: the same plane evaluation
// (atOrigin + ddx * x) + ddy * y and perspective division per pixel, spec
// partA1 2.6 (seed lines 250-259). Compared bit for bit over perspective and
// q = 1 planes, constant (flat) components, helper pixels where q falls
// below the clamp, quads far from the origin and batches longer than one
// chunk.
#include "core/raster/triangle_interpolants.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace soft9 {
namespace {

TriangleInterpolants Planes(bool unitWeight, bool readsRhw) {
    TriangleInterpolants planes{};
    planes.originX = 7;
    planes.originY = -3;
    planes.z = {0.31f, 0.0013f, -0.0007f};
    planes.rhw = {0.8f, -0.0021f, 0.0011f};
    planes.weight = unitWeight ? AttributePlane{1.0f, 0.0f, 0.0f} : AttributePlane{0.7f, -0.013f, 0.009f};
    planes.minimumWeight = unitWeight ? 0.5f : 0.05f;
    planes.unitWeight = unitWeight;
    planes.readsRhw = readsRhw;
    planes.perspectiveCount = 6;
    for (unsigned j = 0; j < 6; ++j) {
        planes.perspective[j] = {0.1f * float(j) - 0.2f, 0.0137f * float(j + 1), -0.0091f * float(j % 3)};
        planes.perspectiveComponent[j] = uint8_t(kVaryingTexCoord0 * 4 + j);
    }
    planes.constantCount = 4;
    for (unsigned j = 0; j < 4; ++j) {
        planes.constant[j] = j == 1 ? -0.0f : 0.25f * float(j);
        planes.constantComponent[j] = uint8_t(kVaryingDiffuse * 4 + j);
    }
    return planes;
}

TEST(InterpolateQuads, SameBitsAsInterpolateQuad) {
    for (bool unitWeight : {true, false}) {
        for (bool readsRhw : {true, false}) {
            const TriangleInterpolants planes = Planes(unitWeight, readsRhw);
            std::vector<int32_t> xs, ys;
            for (int32_t y = -40; y < 120; y += 10)
                for (int32_t x = -60; x < 140; x += 6) {
                    xs.push_back(x & ~1);
                    ys.push_back(y & ~1);
                }
            ASSERT_GT(xs.size(), 64u);  // more than one chunk
            const unsigned count = unsigned(xs.size());
            std::vector<QuadInterpolants> batch(count), single(count);
            std::memset(batch.data(), 0, count * sizeof(QuadInterpolants));
            std::memset(single.data(), 0, count * sizeof(QuadInterpolants));
            InterpolateQuads(planes, xs.data(), ys.data(), count, batch.data());
            for (unsigned q = 0; q < count; ++q) InterpolateQuad(planes, xs[q], ys[q], &single[q]);
            for (unsigned q = 0; q < count; ++q)
                EXPECT_EQ(0, std::memcmp(&batch[q], &single[q], sizeof(QuadInterpolants)))
                    << "quad " << xs[q] << "," << ys[q] << " unitWeight " << unitWeight;
        }
    }
}

}  // namespace
}  // namespace soft9
