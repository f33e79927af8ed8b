// LightFourVertices (ff_lighting_four.h) promises LightVertex's colors bit
// for bit, lane by lane: the four-vertex form must not change an image. The
// test lights random vertices (some beyond a light's range, some facing
// away, some exactly at a light, zero normals) both ways, for directional
// and point lights, specular on and off, local and non-local viewer, and
// compares the bits; it also checks which draws CanLightFourVertices takes.
#include "core/geometry/ff_lighting_four.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace soft9 {
namespace {

D3DCOLORVALUE Color(float r, float g, float b, float a) { return D3DCOLORVALUE{r, g, b, a}; }

LightingSetup MakeSetup(std::mt19937& random, bool specular, bool localViewer) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f), signedUnit(-1.0f, 1.0f), far(-6.0f, 6.0f);
    LightingSetup setup;
    setup.globalAmbient = {unit(random), unit(random), unit(random), 1.0f};
    setup.material.Diffuse = Color(unit(random), unit(random), unit(random), unit(random));
    setup.material.Ambient = Color(unit(random), unit(random), unit(random), 1.0f);
    setup.material.Specular = Color(unit(random), unit(random), unit(random), 1.0f);
    setup.material.Emissive = Color(0.1f * unit(random), 0.0f, 0.05f, 0.0f);
    setup.material.Power = 1.0f + 40.0f * unit(random);
    setup.specularEnable = specular;
    setup.localViewer = localViewer;
    setup.diffuseSource = D3DMCS_COLOR1;   // no vertex colors: the material
    setup.specularSource = D3DMCS_COLOR2;
    for (int i = 0; i < 4; ++i) {
        CameraSpaceLight light;
        light.type = i % 2 == 0 ? D3DLIGHT_POINT : D3DLIGHT_DIRECTIONAL;
        light.diffuse = {unit(random), unit(random), unit(random), 1.0f};
        light.specular = {unit(random), unit(random), unit(random), 1.0f};
        light.ambient = {0.2f * unit(random), 0.2f * unit(random), 0.2f * unit(random), 1.0f};
        light.position = {far(random), far(random), far(random)};
        light.direction = Normalize({signedUnit(random), signedUnit(random), signedUnit(random)});
        light.range = 2.0f + 6.0f * unit(random);
        light.attenuation0 = unit(random);
        light.attenuation1 = 0.5f * unit(random);
        light.attenuation2 = 0.1f * unit(random);
        setup.lights.push_back(light);
    }
    return setup;
}

bool SameBits(const Vec4& a, const Vec4& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(FfLightingFourTest, FourAtOnceGiveLightVertexBits) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> coordinate(-6.0f, 6.0f), signedUnit(-1.0f, 1.0f);
    unsigned compared = 0;
    for (int draw = 0; draw < 40; ++draw) {
        const LightingSetup setup = MakeSetup(random, draw % 2 == 0, draw % 4 < 2);
        ASSERT_TRUE(CanLightFourVertices(setup, true, false, false));
        for (int group = 0; group < 50; ++group) {
            LightingInput inputs[4];
            for (int i = 0; i < 4; ++i) {
                LightingInput& input = inputs[i];
                input.hasNormal = true;
                input.position = {coordinate(random), coordinate(random), coordinate(random)};
                input.normal = {signedUnit(random), signedUnit(random), signedUnit(random)};
                if ((group + i) % 11 == 0) input.normal = {0.0f, 0.0f, 0.0f};
                if ((group + i) % 13 == 0) input.position = setup.lights[0].position;  // distance 0
                if ((group + i) % 17 == 0) input.position = {0.0f, 0.0f, 0.0f};       // at the eye
            }
            LitColors four[4];
            LightFourVertices(setup, inputs, four);
            for (int i = 0; i < 4; ++i) {
                const LitColors one = LightVertex(setup, inputs[i]);
                EXPECT_TRUE(SameBits(four[i].diffuse, one.diffuse))
                    << "draw " << draw << " vertex " << group * 4 + i << " diffuse " << four[i].diffuse.x << " vs "
                    << one.diffuse.x;
                EXPECT_TRUE(SameBits(four[i].specular, one.specular))
                    << "draw " << draw << " vertex " << group * 4 + i << " specular " << four[i].specular.x << " vs "
                    << one.specular.x;
                ++compared;
            }
            if (::testing::Test::HasFailure()) return;
        }
    }
    EXPECT_EQ(compared, 40u * 50u * 4u);
}

TEST(FfLightingFourTest, OnlyMaterialColorsDirectionalAndPointLightsWithANormal) {
    LightingSetup setup;
    setup.lights.push_back(CameraSpaceLight{});
    EXPECT_TRUE(CanLightFourVertices(setup, true, false, false));
    EXPECT_FALSE(CanLightFourVertices(setup, false, false, false));  // no normal
    EXPECT_FALSE(CanLightFourVertices(setup, true, true, false));    // COLOR1 is the diffuse source
    EXPECT_FALSE(CanLightFourVertices(setup, true, false, true));    // vertex specular (its alpha rides through)
    setup.colorVertex = false;
    EXPECT_TRUE(CanLightFourVertices(setup, true, true, false));     // COLORVERTEX FALSE: the material
    setup.lights[0].type = D3DLIGHT_SPOT;
    EXPECT_FALSE(CanLightFourVertices(setup, true, false, false));
}

}  // namespace
}  // namespace soft9
