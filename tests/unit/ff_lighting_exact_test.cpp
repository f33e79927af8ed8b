// LightVertex bit for bit against the D3D9 lighting formulas (DirectX 8 SDK
// "Mathematics of Lighting"; spec partC Y.3 with errata Z.22-Z.24) written
// out here in scalar float, one channel at a time, in the order the
// formulas read: per light, attenuation 1 / (a0 + a1 d + a2 d^2), ambient
// La * att, diffuse Ld * (N.L * att) where N.L > 0, specular
// Ls * (max(N.H, 0)^P * att) with H = norm(L + norm(-V)) (local viewer);
// then Ca (Ga + sum) + Cd sum + Ce and Cs sum, clamped to [0, 1]. The
// vectorized color arithmetic must give these floats exactly (images must
// not change with the instruction set).
#include "core/geometry/ff_lighting.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace soft9 {
namespace {

struct Rgb {
    float c[3];
};

float Clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

D3DLIGHT9 PointLight(float x, float y, float z, Rgb diffuse) {
    D3DLIGHT9 l{};
    l.Type = D3DLIGHT_POINT;
    l.Diffuse = {diffuse.c[0], diffuse.c[1], diffuse.c[2], 1.0f};
    l.Specular = {0.9f, 0.8f, 0.7f, 1.0f};
    l.Ambient = {0.05f, 0.03f, 0.02f, 1.0f};
    l.Position = {x, y, z};
    l.Range = 100.0f;
    l.Attenuation0 = 0.3f;
    l.Attenuation1 = 0.2f;
    l.Attenuation2 = 0.1f;
    return l;
}

TEST(FfLightingExact, DirectionalAndTwoPointLightsWithSpecularMatchTheFormulasBitForBit) {
    D3DLIGHT9 directional{};
    directional.Type = D3DLIGHT_DIRECTIONAL;
    directional.Diffuse = {0.6f, 0.55f, 0.5f, 1.0f};
    directional.Specular = {0.4f, 0.4f, 0.45f, 1.0f};
    directional.Ambient = {0.1f, 0.12f, 0.08f, 1.0f};
    directional.Direction = {0.3f, -0.4f, 0.85f};
    const D3DLIGHT9 lights[3] = {directional, PointLight(-1.2f, 0.6f, 2.0f, {{1.0f, 0.4f, 0.2f}}),
                                 PointLight(1.4f, -0.5f, 2.2f, {{0.2f, 0.5f, 1.0f}})};

    D3DMATRIX identity{};
    identity._11 = identity._22 = identity._33 = identity._44 = 1.0f;
    LightingSetup setup;
    setup.globalAmbient = {0.2f, 0.15f, 0.1f, 1.0f};
    setup.material.Diffuse = {0.8f, 0.7f, 0.6f, 0.75f};
    setup.material.Ambient = {0.5f, 0.6f, 0.7f, 1.0f};
    setup.material.Specular = {1.0f, 0.9f, 0.8f, 1.0f};
    setup.material.Emissive = {0.02f, 0.01f, 0.03f, 1.0f};
    setup.material.Power = 24.0f;
    setup.specularEnable = true;
    setup.localViewer = true;
    for (const D3DLIGHT9& light : lights) setup.lights.push_back(ToCameraSpace(light, identity));

    const D3DMATERIAL9& m = setup.material;
    const float ca[3] = {m.Ambient.r, m.Ambient.g, m.Ambient.b}, cd[3] = {m.Diffuse.r, m.Diffuse.g, m.Diffuse.b};
    const float cs[3] = {m.Specular.r, m.Specular.g, m.Specular.b}, ce[3] = {m.Emissive.r, m.Emissive.g, m.Emissive.b};
    const float ga[3] = {setup.globalAmbient.x, setup.globalAmbient.y, setup.globalAmbient.z};

    unsigned vertices = 0;
    for (int j = -6; j <= 6; ++j) {
        for (int i = -8; i <= 8; ++i) {
            LightingInput input;
            input.position = {0.31f * i, 0.27f * j, 3.0f + 0.05f * i};
            // Normals toward the viewer and some away from a light (N.L <= 0).
            const float n[3] = {0.1f * i, -0.07f * j, -1.0f};
            input.normal = {n[0], n[1], n[2]};
            input.hasNormal = true;
            const float v[3] = {input.position.x, input.position.y, input.position.z};

            float ambientSum[3] = {0, 0, 0}, diffuseSum[3] = {0, 0, 0}, specularSum[3] = {0, 0, 0};
            // norm(-V): the eye at the camera-space origin.
            const float e[3] = {-v[0], -v[1], -v[2]};
            const float eLength = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
            const float eScale = 1.0f / eLength;
            const float toEye[3] = {e[0] * eScale, e[1] * eScale, e[2] * eScale};
            for (unsigned k = 0; k < 3; ++k) {
                const D3DLIGHT9& light = lights[k];
                float toLight[3];
                float attenuation = 1.0f;
                if (light.Type == D3DLIGHT_DIRECTIONAL) {
                    const float* d = &light.Direction.x;
                    const float length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                    const float s = 1.0f / length;
                    for (unsigned c = 0; c < 3; ++c) toLight[c] = -(d[c] * s);
                } else {
                    const float offset[3] = {light.Position.x - v[0], light.Position.y - v[1], light.Position.z - v[2]};
                    const float d = std::sqrt(offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2]);
                    const float s = 1.0f / d;
                    for (unsigned c = 0; c < 3; ++c) toLight[c] = offset[c] * s;
                    attenuation = 1.0f / (light.Attenuation0 + light.Attenuation1 * d + light.Attenuation2 * d * d);
                }
                const float scale = attenuation * 1.0f;  // no spot factor
                const float la[3] = {light.Ambient.r, light.Ambient.g, light.Ambient.b};
                const float ld[3] = {light.Diffuse.r, light.Diffuse.g, light.Diffuse.b};
                const float ls[3] = {light.Specular.r, light.Specular.g, light.Specular.b};
                for (unsigned c = 0; c < 3; ++c) ambientSum[c] = ambientSum[c] + la[c] * scale;
                const float nDotL = n[0] * toLight[0] + n[1] * toLight[1] + n[2] * toLight[2];
                if (!(nDotL > 0.0f)) continue;
                for (unsigned c = 0; c < 3; ++c) diffuseSum[c] = diffuseSum[c] + ld[c] * (nDotL * scale);
                const float h[3] = {toLight[0] + toEye[0], toLight[1] + toEye[1], toLight[2] + toEye[2]};
                const float hLength = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
                const float hScale = 1.0f / hLength;
                const float nDotH = std::max(n[0] * (h[0] * hScale) + n[1] * (h[1] * hScale) + n[2] * (h[2] * hScale), 0.0f);
                const float highlight = std::pow(nDotH, m.Power) * scale;
                for (unsigned c = 0; c < 3; ++c) specularSum[c] = specularSum[c] + ls[c] * highlight;
            }

            const LitColors lit = LightVertex(setup, input);
            const float gotDiffuse[4] = {lit.diffuse.x, lit.diffuse.y, lit.diffuse.z, lit.diffuse.w};
            const float gotSpecular[4] = {lit.specular.x, lit.specular.y, lit.specular.z, lit.specular.w};
            for (unsigned c = 0; c < 3; ++c) {
                const float diffuse = Clamp01(ca[c] * (ga[c] + ambientSum[c]) + cd[c] * diffuseSum[c] + ce[c]);
                const float specular = Clamp01(cs[c] * specularSum[c]);
                EXPECT_EQ(std::memcmp(&gotDiffuse[c], &diffuse, sizeof diffuse), 0)
                    << "diffuse " << c << " at " << i << "," << j << ": " << gotDiffuse[c] << " vs " << diffuse;
                EXPECT_EQ(std::memcmp(&gotSpecular[c], &specular, sizeof specular), 0)
                    << "specular " << c << " at " << i << "," << j << ": " << gotSpecular[c] << " vs " << specular;
            }
            EXPECT_EQ(gotDiffuse[3], 0.75f);  // the material diffuse alpha
            EXPECT_EQ(gotSpecular[3], 0.0f);  // no vertex specular: alpha 0
            ++vertices;
        }
    }
    EXPECT_EQ(vertices, 13u * 17u);
}

}  // namespace
}  // namespace soft9
