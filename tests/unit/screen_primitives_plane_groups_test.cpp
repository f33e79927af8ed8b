// Which clip planes a vertex is outside of, for every user clip plane slot
// (the planes are tested four at a time, so each slot sits in a different
// lane and group): a triangle outside an enabled plane is rejected whole
// (spec partC C.14: a primitive outside a plane is not drawn), one inside
// every enabled plane passes unclipped, a disabled plane has no effect even
// with NaN coefficients, and the far plane (z <= w) rejects.
#include "core/geometry/screen_primitives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace soft9 {
namespace {

ScreenPrimitives BuildOne(const Vec4 (&positions)[3], const GeometrySettings& settings) {
    std::vector<ProcessedVertex> vertices(3);
    for (unsigned i = 0; i < 3; ++i) vertices[i].position = positions[i];
    const std::vector<uint32_t> order = {0, 1, 2};
    const std::vector<AssembledPrimitive> primitives = {{{0, 1, 2}, 0}};
    ScreenPrimitives out;
    BuildScreenPrimitives(vertices.data(), order.data(), primitives, PrimitiveClass::kTriangle, settings, &out);
    return out;
}

GeometrySettings Viewport100() {
    GeometrySettings settings;
    settings.viewport = {0, 0, 100, 100, 0.0f, 1.0f};
    return settings;
}

constexpr Vec4 kTriangle[3] = {{-0.5f, 0.5f, 0.5f, 1}, {0.5f, -0.5f, 0.5f, 1}, {-0.5f, -0.5f, 0.5f, 1}};

TEST(ScreenPrimitivesPlaneGroups, EveryUserPlaneSlotRejectsOrKeeps) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (unsigned plane = 0; plane < kUserClipPlanes; ++plane) {
        GeometrySettings settings = Viewport100();
        for (unsigned other = 0; other < kUserClipPlanes; ++other) settings.userClipPlanes[other] = {nan, nan, nan, nan};
        settings.userClipPlaneMask = 1u << plane;
        settings.userClipPlanes[plane] = {-1, 0, 0, -1};  // x <= -w: the whole triangle outside
        EXPECT_TRUE(BuildOne(kTriangle, settings).primitives.empty()) << "plane " << plane;

        settings.userClipPlanes[plane] = {1, 0, 0, 2};  // x >= -2w: the whole triangle inside
        const ScreenPrimitives kept = BuildOne(kTriangle, settings);
        ASSERT_EQ(kept.primitives.size(), 1u) << "plane " << plane;
        // Unclipped: the three corners at (1 + x) 50, (1 - y) 50.
        for (unsigned corner = 0; corner < 3; ++corner) {
            const ScreenVertex& v = kept.vertices[kept.primitives[0].vertex[corner]];
            EXPECT_EQ(v.x, (1.0f + kTriangle[corner].x) * 50.0f) << "plane " << plane;
            EXPECT_EQ(v.y, (1.0f - kTriangle[corner].y) * 50.0f) << "plane " << plane;
        }

        // Disabled (its bit clear): even the rejecting plane does nothing.
        settings.userClipPlanes[plane] = {-1, 0, 0, -1};
        settings.userClipPlaneMask = 0;
        EXPECT_EQ(BuildOne(kTriangle, settings).primitives.size(), 1u) << "plane " << plane;
    }
}

TEST(ScreenPrimitivesPlaneGroups, BeyondTheFarPlaneIsRejected) {
    const Vec4 far[3] = {{-0.5f, 0.5f, 1.5f, 1}, {0.5f, -0.5f, 1.25f, 1}, {-0.5f, -0.5f, 2.0f, 1}};
    EXPECT_TRUE(BuildOne(far, Viewport100()).primitives.empty());
}

}  // namespace
}  // namespace soft9
