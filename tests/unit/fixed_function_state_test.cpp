// Transforms, material, lights, clip planes and clip status: defaults after
// CreateDevice and Reset, round trips, and every invalid call the D3D9
// reference and the seed (partC) name. Expected values are written out from
// the D3D9 definitions.
#include "device_test_support.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <vector>

namespace {

using namespace device_test;

D3DMATRIX IdentityMatrix() {
    D3DMATRIX m;
    std::memset(&m, 0, sizeof m);
    m._11 = m._22 = m._33 = m._44 = 1.0f;
    return m;
}

// A matrix whose entries all differ: m[i][j] = base + 4i + j.
D3DMATRIX Numbered(float base) {
    D3DMATRIX m;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) m.m[i][j] = base + static_cast<float>(4 * i + j);
    return m;
}

bool SameMatrix(const D3DMATRIX& a, const D3DMATRIX& b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool SameLight(const D3DLIGHT9& a, const D3DLIGHT9& b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool SameMaterial(const D3DMATERIAL9& a, const D3DMATERIAL9& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every transform state D3D9 defines.
std::vector<D3DTRANSFORMSTATETYPE> ValidTransformStates() {
    std::vector<D3DTRANSFORMSTATETYPE> states = {D3DTS_VIEW, D3DTS_PROJECTION};
    for (int i = 0; i < 8; ++i) states.push_back(static_cast<D3DTRANSFORMSTATETYPE>(D3DTS_TEXTURE0 + i));
    for (int i = 0; i < 256; ++i) states.push_back(D3DTS_WORLDMATRIX(i));
    return states;
}

const D3DTRANSFORMSTATETYPE kInvalidTransformStates[] = {
    static_cast<D3DTRANSFORMSTATETYPE>(0),   static_cast<D3DTRANSFORMSTATETYPE>(1),
    static_cast<D3DTRANSFORMSTATETYPE>(4),   static_cast<D3DTRANSFORMSTATETYPE>(15),
    static_cast<D3DTRANSFORMSTATETYPE>(24),  static_cast<D3DTRANSFORMSTATETYPE>(255),
    static_cast<D3DTRANSFORMSTATETYPE>(512), static_cast<D3DTRANSFORMSTATETYPE>(0x7fffffff),
};

D3DLIGHT9 PointLight() {
    D3DLIGHT9 light;
    std::memset(&light, 0, sizeof light);
    light.Type = D3DLIGHT_POINT;
    light.Diffuse = {1.0f, 0.5f, 0.25f, 1.0f};
    light.Position = {1.0f, 2.0f, 3.0f};
    light.Range = 100.0f;
    light.Attenuation1 = 1.0f;
    return light;
}

D3DLIGHT9 SpotLight() {
    D3DLIGHT9 light = PointLight();
    light.Type = D3DLIGHT_SPOT;
    light.Direction = {0.0f, 0.0f, 1.0f};
    light.Theta = 0.5f;
    light.Phi = 1.0f;
    light.Falloff = 1.0f;
    return light;
}

// Seed L4400-L4413: the light LightEnable creates.
D3DLIGHT9 SeedDefaultLight() {
    D3DLIGHT9 light;
    std::memset(&light, 0, sizeof light);
    light.Type = D3DLIGHT_DIRECTIONAL;
    light.Diffuse.r = light.Diffuse.g = light.Diffuse.b = 1.0f;
    light.Direction.z = 1.0f;
    return light;
}

// Seed L4998-L5005: the material after CreateDevice.
D3DMATERIAL9 SeedDefaultMaterial() {
    D3DMATERIAL9 material;
    std::memset(&material, 0, sizeof material);
    material.Diffuse.r = material.Diffuse.g = material.Diffuse.b = 1.0f;
    return material;
}

class FixedFunctionStateTest : public ::testing::Test {
protected:
    DeviceFixture f;
    IDirect3DDevice9* device = f.device.get();
};

TEST_F(FixedFunctionStateTest, EveryTransformStartsAsIdentity) {
    for (D3DTRANSFORMSTATETYPE state : ValidTransformStates()) {
        D3DMATRIX m = Numbered(7.0f);
        ASSERT_EQ(device->GetTransform(state, &m), D3D_OK) << state;
        EXPECT_TRUE(SameMatrix(m, IdentityMatrix())) << state;
    }
    D3DMATRIX world;
    ASSERT_EQ(device->GetTransform(D3DTS_WORLD, &world), D3D_OK);  // D3DTS_WORLD == WORLDMATRIX(0) == 256
    EXPECT_TRUE(SameMatrix(world, IdentityMatrix()));
}

TEST_F(FixedFunctionStateTest, SetTransformRoundTripsEachStateSeparately) {
    const auto states = ValidTransformStates();
    for (size_t i = 0; i < states.size(); ++i) {
        const D3DMATRIX m = Numbered(static_cast<float>(i) * 100.0f);
        ASSERT_EQ(device->SetTransform(states[i], &m), D3D_OK) << states[i];
    }
    for (size_t i = 0; i < states.size(); ++i) {
        D3DMATRIX got;
        ASSERT_EQ(device->GetTransform(states[i], &got), D3D_OK);
        EXPECT_TRUE(SameMatrix(got, Numbered(static_cast<float>(i) * 100.0f))) << states[i];
    }
}

TEST_F(FixedFunctionStateTest, InvalidTransformStatesAndNullMatricesFail) {
    const D3DMATRIX m = Numbered(1.0f);
    D3DMATRIX got;
    for (D3DTRANSFORMSTATETYPE state : kInvalidTransformStates) {
        EXPECT_EQ(device->SetTransform(state, &m), D3DERR_INVALIDCALL) << state;
        EXPECT_EQ(device->GetTransform(state, &got), D3DERR_INVALIDCALL) << state;
        EXPECT_EQ(device->MultiplyTransform(state, &m), D3DERR_INVALIDCALL) << state;
    }
    EXPECT_EQ(device->SetTransform(D3DTS_VIEW, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->GetTransform(D3DTS_VIEW, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->MultiplyTransform(D3DTS_VIEW, nullptr), D3DERR_INVALIDCALL);
    ASSERT_EQ(device->GetTransform(D3DTS_VIEW, &got), D3D_OK);
    EXPECT_TRUE(SameMatrix(got, IdentityMatrix()));
}

// "The multiplication order is pMatrix times State": M' = pMatrix * M.
TEST_F(FixedFunctionStateTest, MultiplyTransformIsArgumentTimesCurrent) {
    // Current: translation by (10, 20, 30). Argument: scale by (2, 3, 4).
    D3DMATRIX translate = IdentityMatrix();
    translate._41 = 10.0f;
    translate._42 = 20.0f;
    translate._43 = 30.0f;
    D3DMATRIX scale = IdentityMatrix();
    scale._11 = 2.0f;
    scale._22 = 3.0f;
    scale._33 = 4.0f;
    ASSERT_EQ(device->SetTransform(D3DTS_WORLD, &translate), D3D_OK);
    ASSERT_EQ(device->MultiplyTransform(D3DTS_WORLD, &scale), D3D_OK);
    // scale * translate: scale first, then translate; the translation row is unscaled.
    D3DMATRIX expected = IdentityMatrix();
    expected._11 = 2.0f;
    expected._22 = 3.0f;
    expected._33 = 4.0f;
    expected._41 = 10.0f;
    expected._42 = 20.0f;
    expected._43 = 30.0f;
    D3DMATRIX got;
    ASSERT_EQ(device->GetTransform(D3DTS_WORLD, &got), D3D_OK);
    EXPECT_TRUE(SameMatrix(got, expected));
}

TEST_F(FixedFunctionStateTest, MultiplyTransformGeneralMatricesOnTextureState) {
    const D3DMATRIX a = Numbered(1.0f);   // argument
    const D3DMATRIX b = Numbered(-5.0f);  // current
    ASSERT_EQ(device->SetTransform(D3DTS_TEXTURE3, &b), D3D_OK);
    ASSERT_EQ(device->MultiplyTransform(D3DTS_TEXTURE3, &a), D3D_OK);
    D3DMATRIX got;
    ASSERT_EQ(device->GetTransform(D3DTS_TEXTURE3, &got), D3D_OK);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            // (a*b)[i][j] = sum_k (1+4i+k) * (-5+4k+j), small integers: exact in float.
            float expected = 0.0f;
            for (int k = 0; k < 4; ++k)
                expected += static_cast<float>(1 + 4 * i + k) * static_cast<float>(-5 + 4 * k + j);
            EXPECT_EQ(got.m[i][j], expected) << i << "," << j;
        }
    D3DMATRIX other;
    ASSERT_EQ(device->GetTransform(D3DTS_TEXTURE2, &other), D3D_OK);
    EXPECT_TRUE(SameMatrix(other, IdentityMatrix()));
}

TEST_F(FixedFunctionStateTest, DefaultMaterialIsTheSeedTable) {
    D3DMATERIAL9 material;
    std::memset(&material, 0x55, sizeof material);
    ASSERT_EQ(device->GetMaterial(&material), D3D_OK);
    EXPECT_TRUE(SameMaterial(material, SeedDefaultMaterial()));
    EXPECT_EQ(material.Diffuse.a, 0.0f);
    EXPECT_EQ(material.Power, 0.0f);
}

// Seed L4932-L4981: the purple material.
TEST_F(FixedFunctionStateTest, SeedL4932PurpleMaterialRoundTrips) {
    D3DMATERIAL9 mat;
    std::memset(&mat, 0, sizeof mat);
    mat.Diffuse = {0.5f, 0.0f, 0.5f, 1.0f};
    mat.Ambient = {0.5f, 0.0f, 0.5f, 1.0f};
    mat.Specular = {1.0f, 1.0f, 1.0f, 1.0f};
    mat.Power = 50.0f;
    ASSERT_EQ(device->SetMaterial(&mat), D3D_OK);
    D3DMATERIAL9 got;
    ASSERT_EQ(device->GetMaterial(&got), D3D_OK);
    EXPECT_TRUE(SameMaterial(got, mat));
    EXPECT_EQ(device->SetMaterial(nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->GetMaterial(nullptr), D3DERR_INVALIDCALL);
    ASSERT_EQ(device->GetMaterial(&got), D3D_OK);
    EXPECT_TRUE(SameMaterial(got, mat));
}

TEST_F(FixedFunctionStateTest, GetLightOfUnsetIndexFails) {
    D3DLIGHT9 light;
    BOOL enabled = 5;
    EXPECT_EQ(device->GetLight(0, &light), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->GetLightEnable(0, &enabled), D3DERR_INVALIDCALL);
    const D3DLIGHT9 point = PointLight();
    ASSERT_EQ(device->SetLight(5, &point), D3D_OK);
    EXPECT_EQ(device->GetLight(3, &light), D3DERR_INVALIDCALL);
    ASSERT_EQ(device->GetLight(5, &light), D3D_OK);
    EXPECT_TRUE(SameLight(light, point));
    // Setting a light does not enable it (seed L4350).
    ASSERT_EQ(device->GetLightEnable(5, &enabled), D3D_OK);
    EXPECT_EQ(enabled, FALSE);
    EXPECT_EQ(device->GetLight(5, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->GetLightEnable(5, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->SetLight(6, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->GetLight(6, &light), D3DERR_INVALIDCALL);
}

// Seed L4249: any DWORD index.
TEST_F(FixedFunctionStateTest, SparseLightIndices) {
    const D3DLIGHT9 spot = SpotLight();
    ASSERT_EQ(device->SetLight(1000000, &spot), D3D_OK);
    ASSERT_EQ(device->SetLight(0xFFFFFFFFu, &spot), D3D_OK);
    D3DLIGHT9 got;
    ASSERT_EQ(device->GetLight(1000000, &got), D3D_OK);
    EXPECT_TRUE(SameLight(got, spot));
    ASSERT_EQ(device->GetLight(0xFFFFFFFFu, &got), D3D_OK);
    EXPECT_TRUE(SameLight(got, spot));
    EXPECT_EQ(device->GetLight(999999, &got), D3DERR_INVALIDCALL);
}

// Seed L4253-L4346: the sample point light.
TEST_F(FixedFunctionStateTest, SeedL4253SamplePointLightRoundTrips) {
    D3DLIGHT9 d3dLight;
    std::memset(&d3dLight, 0, sizeof d3dLight);
    d3dLight.Type = D3DLIGHT_POINT;
    d3dLight.Diffuse.r = d3dLight.Diffuse.g = d3dLight.Diffuse.b = 1.0f;
    d3dLight.Ambient.r = d3dLight.Ambient.g = d3dLight.Ambient.b = 1.0f;
    d3dLight.Specular.r = d3dLight.Specular.g = d3dLight.Specular.b = 1.0f;
    d3dLight.Position = {0.0f, 1000.0f, -100.0f};
    d3dLight.Attenuation0 = 1.0f;
    d3dLight.Range = 1000.0f;
    ASSERT_EQ(device->SetLight(0, &d3dLight), D3D_OK);
    D3DLIGHT9 got;
    ASSERT_EQ(device->GetLight(0, &got), D3D_OK);
    EXPECT_TRUE(SameLight(got, d3dLight));
}

// Seed L4398-L4413: LightEnable on an unset index creates the default light.
TEST_F(FixedFunctionStateTest, SeedL4398LightEnableCreatesTheDefaultLight) {
    ASSERT_EQ(device->LightEnable(7, TRUE), D3D_OK);
    D3DLIGHT9 got;
    ASSERT_EQ(device->GetLight(7, &got), D3D_OK);
    EXPECT_TRUE(SameLight(got, SeedDefaultLight()));
    BOOL enabled = FALSE;
    ASSERT_EQ(device->GetLightEnable(7, &enabled), D3D_OK);
    EXPECT_NE(enabled, FALSE);

    ASSERT_EQ(device->LightEnable(8, FALSE), D3D_OK);
    ASSERT_EQ(device->GetLight(8, &got), D3D_OK);
    EXPECT_TRUE(SameLight(got, SeedDefaultLight()));
    ASSERT_EQ(device->GetLightEnable(8, &enabled), D3D_OK);
    EXPECT_EQ(enabled, FALSE);
}

TEST_F(FixedFunctionStateTest, LightEnableKeepsPropertiesAndSetLightKeepsEnable) {
    const D3DLIGHT9 point = PointLight();
    ASSERT_EQ(device->SetLight(2, &point), D3D_OK);
    ASSERT_EQ(device->LightEnable(2, TRUE), D3D_OK);
    D3DLIGHT9 got;
    ASSERT_EQ(device->GetLight(2, &got), D3D_OK);
    EXPECT_TRUE(SameLight(got, point));
    const D3DLIGHT9 spot = SpotLight();
    ASSERT_EQ(device->SetLight(2, &spot), D3D_OK);
    BOOL enabled = FALSE;
    ASSERT_EQ(device->GetLightEnable(2, &enabled), D3D_OK);
    EXPECT_NE(enabled, FALSE);
    ASSERT_EQ(device->LightEnable(2, FALSE), D3D_OK);
    ASSERT_EQ(device->GetLightEnable(2, &enabled), D3D_OK);
    EXPECT_EQ(enabled, FALSE);
    ASSERT_EQ(device->GetLight(2, &got), D3D_OK);
    EXPECT_TRUE(SameLight(got, spot));
    // Any non-zero BOOL enables.
    ASSERT_EQ(device->LightEnable(2, 128), D3D_OK);
    ASSERT_EQ(device->GetLightEnable(2, &enabled), D3D_OK);
    EXPECT_NE(enabled, FALSE);
}

// Each broken D3DLIGHT9 rule is refused and leaves the stored light as it was.
TEST_F(FixedFunctionStateTest, InvalidLightsAreRefusedAndChangeNothing) {
    const D3DLIGHT9 good = SpotLight();
    ASSERT_EQ(device->SetLight(1, &good), D3D_OK);
    std::vector<D3DLIGHT9> bad;
    auto with = [&](auto change) {
        D3DLIGHT9 light = SpotLight();
        change(light);
        bad.push_back(light);
    };
    with([](D3DLIGHT9& l) { l.Type = static_cast<D3DLIGHTTYPE>(0); });
    with([](D3DLIGHT9& l) { l.Type = static_cast<D3DLIGHTTYPE>(4); });
    for (D3DLIGHTTYPE type : {D3DLIGHT_POINT, D3DLIGHT_SPOT}) {
        with([type](D3DLIGHT9& l) { l.Type = type; l.Range = -1.0f; });
        with([type](D3DLIGHT9& l) { l.Type = type; l.Range = std::sqrt(FLT_MAX) * 2.0f; });
        with([type](D3DLIGHT9& l) { l.Type = type; l.Range = NAN; });
        with([type](D3DLIGHT9& l) { l.Type = type; l.Attenuation0 = -1.0f; });
        with([type](D3DLIGHT9& l) { l.Type = type; l.Attenuation1 = -0.5f; });
        with([type](D3DLIGHT9& l) { l.Type = type; l.Attenuation2 = -1e-6f; });
        with([type](D3DLIGHT9& l) { l.Type = type; l.Attenuation0 = NAN; });
    }
    with([](D3DLIGHT9& l) { l.Phi = 3.2f; });             // Phi > pi
    with([](D3DLIGHT9& l) { l.Phi = -0.1f; l.Theta = -0.2f; });
    with([](D3DLIGHT9& l) { l.Theta = -0.1f; });
    with([](D3DLIGHT9& l) { l.Theta = 1.5f; l.Phi = 1.0f; });  // Theta > Phi
    for (const D3DLIGHT9& light : bad) {
        EXPECT_EQ(device->SetLight(1, &light), D3DERR_INVALIDCALL);
        EXPECT_EQ(device->SetLight(50, &light), D3DERR_INVALIDCALL);
    }
    D3DLIGHT9 got;
    ASSERT_EQ(device->GetLight(1, &got), D3D_OK);
    EXPECT_TRUE(SameLight(got, good));
    EXPECT_EQ(device->GetLight(50, &got), D3DERR_INVALIDCALL);  // a refused SetLight allocates nothing
}

TEST_F(FixedFunctionStateTest, BoundaryLightsAreAccepted) {
    D3DLIGHT9 light = SpotLight();
    light.Range = std::sqrt(FLT_MAX);
    light.Theta = light.Phi = 3.14159265f;
    light.Falloff = -3.0f;  // Falloff has no documented limit
    EXPECT_EQ(device->SetLight(0, &light), D3D_OK);
    light.Theta = light.Phi = 0.0f;
    light.Range = 0.0f;
    EXPECT_EQ(device->SetLight(0, &light), D3D_OK);
    // Directional lights use neither range nor attenuation nor the cone.
    D3DLIGHT9 directional = SeedDefaultLight();
    directional.Range = -5.0f;
    directional.Attenuation0 = -1.0f;
    directional.Theta = 3.0f;
    directional.Phi = -1.0f;
    EXPECT_EQ(device->SetLight(1, &directional), D3D_OK);
    D3DLIGHT9 got;
    ASSERT_EQ(device->GetLight(1, &got), D3D_OK);
    EXPECT_TRUE(SameLight(got, directional));
}

// D3D9: Index < D3DCAPS9::MaxUserClipPlanes, whatever the caps report.
TEST_F(FixedFunctionStateTest, ClipPlanesFollowMaxUserClipPlanes) {
    const DWORD count = f.Caps().MaxUserClipPlanes;
    for (DWORD i = 0; i < count; ++i) {
        float plane[4] = {9.0f, 9.0f, 9.0f, 9.0f};
        ASSERT_EQ(device->GetClipPlane(i, plane), D3D_OK);
        for (float v : plane) EXPECT_EQ(v, 0.0f);
        const float set[4] = {1.0f + i, -2.0f, 3.5f, -4.25f};
        ASSERT_EQ(device->SetClipPlane(i, set), D3D_OK);
        ASSERT_EQ(device->GetClipPlane(i, plane), D3D_OK);
        for (int k = 0; k < 4; ++k) EXPECT_EQ(plane[k], set[k]);
        EXPECT_EQ(device->SetClipPlane(i, nullptr), D3DERR_INVALIDCALL);
        EXPECT_EQ(device->GetClipPlane(i, nullptr), D3DERR_INVALIDCALL);
    }
    const float set[4] = {1.0f, 2.0f, 3.0f, 4.0f};
    float got[4];
    for (DWORD i : {count, count + 1, 31u, 32u, 0xFFFFFFFFu}) {
        if (i < count) continue;
        EXPECT_EQ(device->SetClipPlane(i, set), D3DERR_INVALIDCALL) << i;
        EXPECT_EQ(device->GetClipPlane(i, got), D3DERR_INVALIDCALL) << i;
    }
}

TEST_F(FixedFunctionStateTest, ClipStatusStartsZeroAndIsStored) {
    D3DCLIPSTATUS9 status = {123, 456};
    ASSERT_EQ(device->GetClipStatus(&status), D3D_OK);
    EXPECT_EQ(status.ClipUnion, 0u);
    EXPECT_EQ(status.ClipIntersection, 0u);
    const D3DCLIPSTATUS9 set = {D3DCS_LEFT | D3DCS_PLANE5, 0xFFFFFFFFu};
    ASSERT_EQ(device->SetClipStatus(&set), D3D_OK);
    ASSERT_EQ(device->GetClipStatus(&status), D3D_OK);
    EXPECT_EQ(status.ClipUnion, set.ClipUnion);
    EXPECT_EQ(status.ClipIntersection, set.ClipIntersection);
    EXPECT_EQ(device->SetClipStatus(nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->GetClipStatus(nullptr), D3DERR_INVALIDCALL);
}

TEST_F(FixedFunctionStateTest, ResetRestoresEveryDefault) {
    const D3DMATRIX m = Numbered(3.0f);
    ASSERT_EQ(device->SetTransform(D3DTS_VIEW, &m), D3D_OK);
    ASSERT_EQ(device->SetTransform(D3DTS_WORLDMATRIX(255), &m), D3D_OK);
    ASSERT_EQ(device->SetTransform(D3DTS_TEXTURE7, &m), D3D_OK);
    D3DMATERIAL9 mat = SeedDefaultMaterial();
    mat.Power = 9.0f;
    ASSERT_EQ(device->SetMaterial(&mat), D3D_OK);
    ASSERT_EQ(device->LightEnable(3, TRUE), D3D_OK);
    const D3DCLIPSTATUS9 status = {1, 2};
    ASSERT_EQ(device->SetClipStatus(&status), D3D_OK);

    ASSERT_EQ(f.ResetWindowed(), D3D_OK);

    D3DMATRIX got;
    for (D3DTRANSFORMSTATETYPE state : {D3DTS_VIEW, D3DTS_WORLDMATRIX(255), D3DTS_TEXTURE7}) {
        ASSERT_EQ(device->GetTransform(state, &got), D3D_OK);
        EXPECT_TRUE(SameMatrix(got, IdentityMatrix())) << state;
    }
    ASSERT_EQ(device->GetMaterial(&mat), D3D_OK);
    EXPECT_TRUE(SameMaterial(mat, SeedDefaultMaterial()));
    D3DLIGHT9 light;
    EXPECT_EQ(device->GetLight(3, &light), D3DERR_INVALIDCALL);
    D3DCLIPSTATUS9 gotStatus;
    ASSERT_EQ(device->GetClipStatus(&gotStatus), D3D_OK);
    EXPECT_EQ(gotStatus.ClipUnion, 0u);
    EXPECT_EQ(gotStatus.ClipIntersection, 0u);
}

}  // namespace
