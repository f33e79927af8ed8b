// ClipCodes against the D3DCS_* definition (spec partC C.14 with erratum
// Z.7: inside is -w <= x <= w, -w <= y <= w, 0 <= z <= w, and
// plane . position >= 0 for an enabled user plane; a NaN coordinate is
// outside every plane it takes part in), over positions on, just inside and
// just outside each bound, signed zeros, infinities and NaN.
#include "core/geometry/screen_primitives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace soft9 {
namespace {

DWORD Definition(const Vec4& p, const GeometrySettings& settings) {
    DWORD codes = 0;
    if (!(-p.w <= p.x)) codes |= D3DCS_LEFT;
    if (!(p.x <= p.w)) codes |= D3DCS_RIGHT;
    if (!(p.y <= p.w)) codes |= D3DCS_TOP;
    if (!(-p.w <= p.y)) codes |= D3DCS_BOTTOM;
    if (!(0.0f <= p.z)) codes |= D3DCS_FRONT;
    if (!(p.z <= p.w)) codes |= D3DCS_BACK;
    const DWORD planeBits[6] = {D3DCS_PLANE0, D3DCS_PLANE1, D3DCS_PLANE2, D3DCS_PLANE3, D3DCS_PLANE4, D3DCS_PLANE5};
    for (unsigned i = 0; i < 6; ++i) {
        if (!(settings.userClipPlaneMask & (1u << i))) continue;
        const Vec4& c = settings.userClipPlanes[i];
        if (!(c.x * p.x + c.y * p.y + c.z * p.z + c.w * p.w >= 0.0f)) codes |= planeBits[i];
    }
    return codes;
}

TEST(ClipCodesLanes, EveryBoundAndSpecialValueMatchesTheDefinition) {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    const std::vector<float> values = {0.0f, -0.0f, 1.0f, -1.0f, 0.999999f, 1.000001f, -0.999999f, -1.000001f,
                                       0.5f, -2.0f, 2.0f, inf, -inf, nan};
    GeometrySettings settings;
    settings.userClipPlanes[1] = {1, 0, 0, 0};    // x >= 0
    settings.userClipPlanes[4] = {0, -1, 0, 0.5f};  // y <= 0.5 w
    settings.userClipPlanes[5] = {nan, nan, nan, nan};  // disabled below
    unsigned checked = 0;
    for (DWORD mask : {0u, (1u << 1) | (1u << 4), 0xffffffc0u | (1u << 4)}) {
        settings.userClipPlaneMask = mask;
        for (float x : values)
            for (float y : values)
                for (float z : values)
                    for (float w : {1.0f, 0.0f, -0.0f, -1.0f, 2.0f, inf, nan}) {
                        const Vec4 p{x, y, z, w};
                        ASSERT_EQ(ClipCodes(p, settings), Definition(p, settings))
                            << x << " " << y << " " << z << " " << w << " mask " << mask;
                        ++checked;
                    }
    }
    EXPECT_EQ(checked, 3u * 14u * 14u * 14u * 7u);
}

}  // namespace
}  // namespace soft9
