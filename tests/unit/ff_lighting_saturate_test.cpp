// The final clamp of the lit colours to [0, 1] (spec partC C.35 [INTERPRET]
// on a zero attenuation denominator: +inf saturates to 1, NaN to 0; dark
// lights subtract, R-C.19.5, and the sum is clamped once at the end). The
// clamp runs four channels at once in SSE2; these are its edge values,
// worked out here from the lighting equation.
#include "core/geometry/ff_lighting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace {

using namespace soft9;

D3DCOLORVALUE Color(float r, float g, float b, float a) { return D3DCOLORVALUE{r, g, b, a}; }

// One point light one unit in front of a vertex at the origin whose normal
// faces it (N.L = 1), no specular.
LightingSetup PointLightSetup(const Vec4& lightDiffuse, float attenuation0) {
    LightingSetup setup;
    setup.colorVertex = false;
    setup.specularEnable = false;
    setup.globalAmbient = {0.0f, 0.0f, 0.0f, 0.0f};
    std::memset(&setup.material, 0, sizeof setup.material);
    setup.material.Diffuse = Color(1.0f, 1.0f, 1.0f, 0.5f);
    CameraSpaceLight light;
    light.type = D3DLIGHT_POINT;
    light.diffuse = lightDiffuse;
    light.position = {0.0f, 0.0f, -1.0f};
    light.range = 10.0f;
    light.attenuation0 = attenuation0;
    setup.lights.push_back(light);
    return setup;
}

LightingInput VertexFacingTheLight() {
    LightingInput input;
    input.position = {0.0f, 0.0f, 0.0f};
    input.normal = {0.0f, 0.0f, -1.0f};
    input.hasNormal = true;
    return input;
}

TEST(FfLightingSaturate, NegativeSumsClampToPositiveZeroAndLargeOnesToOne) {
    // Diffuse = Cd * Ld * (N.L) / a0 = (-0.5, 3, 0.25) with a0 = 1; alpha is
    // the material's 0.5.
    const LitColors lit = LightVertex(PointLightSetup({-0.5f, 3.0f, 0.25f, 0.0f}, 1.0f), VertexFacingTheLight());
    EXPECT_EQ(lit.diffuse.x, 0.0f);
    EXPECT_FALSE(std::signbit(lit.diffuse.x));  // +0, not -0
    EXPECT_EQ(lit.diffuse.y, 1.0f);
    EXPECT_EQ(lit.diffuse.z, 0.25f);
    EXPECT_EQ(lit.diffuse.w, 0.5f);
}

TEST(FfLightingSaturate, InfiniteAttenuationGivesNaNWhichClampsToZero) {
    // a0 = a1 = a2 = 0: the attenuation is 1 / 0 = +inf. The light's
    // ambient term is 0 * inf = NaN, and the material ambient times it is
    // NaN too, so ambient + diffuse + emissive is NaN in every colour
    // channel (inf + NaN included): each clamps to 0. Alpha is the
    // material's diffuse alpha.
    const LitColors lit = LightVertex(PointLightSetup({1.0f, 0.0f, 2.0f, 0.0f}, 0.0f), VertexFacingTheLight());
    EXPECT_EQ(lit.diffuse.x, 0.0f);
    EXPECT_EQ(lit.diffuse.y, 0.0f);
    EXPECT_EQ(lit.diffuse.z, 0.0f);
    EXPECT_FALSE(std::signbit(lit.diffuse.x));
    EXPECT_EQ(lit.diffuse.w, 0.5f);
}

TEST(FfLightingSaturate, UnlitColorsClampEveryChannelIncludingAlpha) {
    LightingInput input;
    input.hasDiffuse = true;
    input.diffuse = {-0.0f, 1.5f, std::numeric_limits<float>::quiet_NaN(), 0.75f};
    input.hasSpecular = true;
    input.specular = {std::numeric_limits<float>::infinity(), -2.0f, 0.5f, 7.0f};
    const LitColors colors = UnlitVertexColors(input);
    EXPECT_EQ(colors.diffuse.x, 0.0f);
    EXPECT_FALSE(std::signbit(colors.diffuse.x));
    EXPECT_EQ(colors.diffuse.y, 1.0f);
    EXPECT_EQ(colors.diffuse.z, 0.0f);
    EXPECT_EQ(colors.diffuse.w, 0.75f);
    EXPECT_EQ(colors.specular.x, 1.0f);
    EXPECT_EQ(colors.specular.y, 0.0f);
    EXPECT_EQ(colors.specular.z, 0.5f);
    EXPECT_EQ(colors.specular.w, 1.0f);
}

}  // namespace
