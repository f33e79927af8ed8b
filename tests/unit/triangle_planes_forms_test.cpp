// The plane set-up of triangle_interpolants.h gives every plane exactly:
// for values a0, a1, a2 at the snapped vertex positions (x_i, y_i) in
// pixels, the gradients solve the 2x2 system of the plane through the three
// points, ddx = (da1 dy2 - da2 dy1) / det and ddy = (da2 dx1 - da1 dx2) / det
// (da_i = a_i - a0, d._i = ._i - ._0, det = dx1 dy2 - dx2 dy1), in double,
// and the value at the origin pixel is a0 + ddx (ox - x0) + ddy (oy - y0);
// each rounded to float once. The varyings' planes are those of v * q, with
// q = rhw / max(rhw) (spec partA1 2.6: perspective-correct interpolation).
// The test computes these here in double, in that order, and asks for the
// same bits from every form of the set-up (the SSE2 form and, where the CPU
// has it, the AVX form), over many triangles.
#include "core/raster/triangle_interpolants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace soft9 {
namespace {

struct Lcg {
    uint64_t state;
    uint32_t Next() {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<uint32_t>(state >> 33);
    }
    float Uniform(float low, float high) { return low + (high - low) * static_cast<float>(Next() % 1000000u) / 1e6f; }
};

struct ExpectedPlane {
    float atOrigin, ddx, ddy;
};

ExpectedPlane Plane(const TriangleEdges& edges, int32_t originX, int32_t originY, double a0, double a1, double a2) {
    const double x0 = static_cast<double>(edges.x[0]) / 256.0, y0 = static_cast<double>(edges.y[0]) / 256.0;
    const double dx1 = static_cast<double>(edges.x[1]) / 256.0 - x0, dy1 = static_cast<double>(edges.y[1]) / 256.0 - y0;
    const double dx2 = static_cast<double>(edges.x[2]) / 256.0 - x0, dy2 = static_cast<double>(edges.y[2]) / 256.0 - y0;
    const double inverse = 1.0 / (dx1 * dy2 - dx2 * dy1);
    const double da1 = a1 - a0, da2 = a2 - a0;
    const double ddx = (da1 * dy2 - da2 * dy1) * inverse;
    const double ddy = (da2 * dx1 - da1 * dx2) * inverse;
    return {static_cast<float>(a0 + ddx * (originX - x0) + ddy * (originY - y0)), static_cast<float>(ddx),
            static_cast<float>(ddy)};
}

void ExpectSameBits(const AttributePlane& got, const ExpectedPlane& want, const char* what) {
    EXPECT_EQ(std::memcmp(&got.atOrigin, &want.atOrigin, 4), 0) << what << " atOrigin " << got.atOrigin << " vs " << want.atOrigin;
    EXPECT_EQ(std::memcmp(&got.ddx, &want.ddx, 4), 0) << what << " ddx " << got.ddx << " vs " << want.ddx;
    EXPECT_EQ(std::memcmp(&got.ddy, &want.ddy, 4), 0) << what << " ddy " << got.ddy << " vs " << want.ddy;
}

void CheckTriangles(bool avx) {
    UseTrianglePlanesAvx(avx);
    Lcg random{12345};
    InterpolantLayout layout;
    layout.activeVaryings = (1u << kVaryingDiffuse) | (1u << kVaryingSpecular) | (1u << kVaryingTexCoord0) |
                            (1u << kVaryingFog);
    layout.flatVaryings = 1u << kVaryingSpecular;
    unsigned checked = 0;
    for (unsigned n = 0; n < 2000; ++n) {
        ScreenVertex v[3] = {};
        // Equal rhw (q = 1 exactly) for a third of them, different ones otherwise.
        const bool sameRhw = n % 3 == 0;
        const float rhw = random.Uniform(0.05f, 2.0f);
        for (ScreenVertex& vertex : v) {
            vertex.x = random.Uniform(-100.0f, 1400.0f);
            vertex.y = random.Uniform(-100.0f, 800.0f);
            vertex.z = random.Uniform(0.0f, 1.0f);
            vertex.rhw = sameRhw ? rhw : random.Uniform(0.05f, 2.0f);
            for (Vec4& varying : vertex.varyings) {
                varying = {random.Uniform(-2.0f, 2.0f), random.Uniform(0.0f, 1.0f), random.Uniform(-50.0f, 50.0f),
                           random.Uniform(0.0f, 1.0f)};
            }
        }
        TriangleEdges edges;
        if (!SetupTriangleEdges(v[0], v[1], v[2], &edges)) continue;
        TriangleInterpolants planes;
        SetupTriangleInterpolants(edges, v[0], v[1], v[2], v[1], layout, &planes);
        const int32_t ox = static_cast<int32_t>(std::floor((static_cast<double>(edges.x[0]) + 128.0) / 256.0));
        const int32_t oy = static_cast<int32_t>(std::floor((static_cast<double>(edges.y[0]) + 128.0) / 256.0));
        ASSERT_EQ(planes.originX, ox);
        ASSERT_EQ(planes.originY, oy);
        ExpectSameBits(planes.z, Plane(edges, ox, oy, v[0].z, v[1].z, v[2].z), "z");
        ExpectSameBits(planes.rhw, Plane(edges, ox, oy, v[0].rhw, v[1].rhw, v[2].rhw), "rhw");
        const double largest = std::max({double(v[0].rhw), double(v[1].rhw), double(v[2].rhw)});
        const double q[3] = {v[0].rhw / largest, v[1].rhw / largest, v[2].rhw / largest};
        ExpectSameBits(planes.weight, Plane(edges, ox, oy, q[0], q[1], q[2]), "weight");
        // Diffuse, texture set 0 and fog interpolated (in slot order), specular flat.
        ASSERT_EQ(planes.perspectiveCount, 12u);
        ASSERT_EQ(planes.constantCount, 4u);
        const unsigned slots[3] = {kVaryingDiffuse, kVaryingTexCoord0, kVaryingFog};
        for (unsigned k = 0; k < 3; ++k) {
            for (unsigned c = 0; c < 4; ++c) {
                const unsigned j = 4 * k + c;
                ASSERT_EQ(planes.perspectiveComponent[j], slots[k] * 4 + c);
                const float* c0 = &v[0].varyings[slots[k]].x;
                const float* c1 = &v[1].varyings[slots[k]].x;
                const float* c2 = &v[2].varyings[slots[k]].x;
                ExpectSameBits(planes.perspective[j], Plane(edges, ox, oy, c0[c] * q[0], c1[c] * q[1], c2[c] * q[2]),
                               "varying");
            }
        }
        for (unsigned c = 0; c < 4; ++c) {
            EXPECT_EQ(planes.constantComponent[c], kVaryingSpecular * 4 + c);
            EXPECT_EQ(planes.constant[c], (&v[1].varyings[kVaryingSpecular].x)[c]);
        }
        ++checked;
        if (::testing::Test::HasFailure()) break;
    }
    EXPECT_GT(checked, 1500u);
    UseTrianglePlanesAvx(true);
}

TEST(TrianglePlanesFormsTest, Sse2FormGivesThePlanesExactly) { CheckTriangles(false); }

TEST(TrianglePlanesFormsTest, AvxFormGivesThePlanesExactly) {
    if (!UseTrianglePlanesAvx(true)) GTEST_SKIP() << "no AVX on this CPU";
    CheckTriangles(true);
}

}  // namespace
}  // namespace soft9
