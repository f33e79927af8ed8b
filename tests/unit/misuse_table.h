// The API misuse table (issue 10, point 1): rows that each call one method
// with one invalid argument and name the code the rule gives, and the check
// run after every group of rows that the device still clears and draws a
// known triangle and that the objects the rows used still work.
// docs/robustness.md ("API misuse table") says where each group's rules
// come from.
#pragma once

#include "device_test_support.h"
#include "shader_token_builder.h"

#include <d3d9.h>

#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace misuse {

using device_test::ComPtr;

// Objects every group may misuse: one of each kind, created with valid
// arguments on a windowed 64x48 A8R8G8B8 device (software vertex
// processing) with a D24S8 automatic depth stencil surface.
struct Objects {
    device_test::DeviceFixture fixture{64, 48, D3DFMT_A8R8G8B8, D3DFMT_D24S8};
    IDirect3D9* d3d = nullptr;
    IDirect3DDevice9* device = nullptr;
    ComPtr<IDirect3DTexture9> texture;             // 16x16, 2 levels, A8R8G8B8, MANAGED
    ComPtr<IDirect3DTexture9> systemTexture;       // the same in SYSTEMMEM (an UpdateTexture source)
    ComPtr<IDirect3DTexture9> defaultTexture;      // the same in DEFAULT (an UpdateTexture destination)
    ComPtr<IDirect3DCubeTexture9> cube;            // edge 8, 1 level, A8R8G8B8, MANAGED
    ComPtr<IDirect3DVolumeTexture9> volumeTexture; // 8x8x4, 1 level, A8R8G8B8, MANAGED
    ComPtr<IDirect3DVolume9> volume;               // its level 0
    ComPtr<IDirect3DSurface9> level;               // texture level 0
    ComPtr<IDirect3DSurface9> plain;               // 64x48 A8R8G8B8 SYSTEMMEM offscreen plain surface
    ComPtr<IDirect3DSurface9> renderTarget;        // 64x48 A8R8G8B8 lockable render target
    ComPtr<IDirect3DVertexBuffer9> vertices;       // 3 XYZRHW|DIFFUSE vertices, MANAGED
    ComPtr<IDirect3DIndexBuffer9> indices;         // 6 16-bit indices, MANAGED
    ComPtr<IDirect3DVertexDeclaration9> declaration;  // POSITIONT + COLOR0
    ComPtr<IDirect3DVertexShader9> vertexShader;   // vs_2_0: mov oPos, v0
    ComPtr<IDirect3DPixelShader9> pixelShader;     // ps_2_0: mov oC0, c0
    ComPtr<IDirect3DStateBlock9> stateBlock;       // D3DSBT_ALL
    ComPtr<IDirect3DQuery9> query;                 // D3DQUERYTYPE_EVENT
    ComPtr<IDirect3DSwapChain9> swapChain;         // the implicit swap chain

    Objects();
};

struct Row {
    const char* iface;     // the interface
    const char* method;    // the method
    const char* argument;  // what is invalid about the call
    HRESULT expected;      // the code the rule gives (methods without an HRESULT: see the row's argument)
    const char* rule;      // where the rule comes from
    std::function<HRESULT(Objects&)> call;
};

// One triangle in screen space, red, over a blue clear: pixel (x, y) is
// inside when its centre (x + 0.5, y + 0.5) lies below the edge from
// (0, 0) to the far corners (32, 0) and (0, 32), that is x + y < 31.
struct ScreenVertex {
    float x, y, z, rhw;
    D3DCOLOR color;
};
constexpr DWORD kScreenFvf = D3DFVF_XYZRHW | D3DFVF_DIFFUSE;
constexpr D3DCOLOR kClearColor = 0xFF0000FF;
constexpr D3DCOLOR kTriangleColor = 0xFFFF0000;

// Puts the state the check draws with (the rows may have left valid state
// behind: they only promise that invalid calls change nothing).
inline void SetDrawState(IDirect3DDevice9* device, IDirect3DSurface9* backBuffer) {
    EXPECT_EQ(device->SetRenderTarget(0, backBuffer), D3D_OK);
    for (DWORD i = 1; i < 4; ++i) device->SetRenderTarget(i, nullptr);
    const D3DVIEWPORT9 viewport = {0, 0, 64, 48, 0.0f, 1.0f};
    EXPECT_EQ(device->SetViewport(&viewport), D3D_OK);
    EXPECT_EQ(device->SetVertexShader(nullptr), D3D_OK);
    EXPECT_EQ(device->SetPixelShader(nullptr), D3D_OK);
    EXPECT_EQ(device->SetFVF(kScreenFvf), D3D_OK);
    EXPECT_EQ(device->SetTexture(0, nullptr), D3D_OK);
    EXPECT_EQ(device->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1), D3D_OK);
    EXPECT_EQ(device->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_DIFFUSE), D3D_OK);
    EXPECT_EQ(device->SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1), D3D_OK);
    EXPECT_EQ(device->SetTextureStageState(0, D3DTSS_ALPHAARG1, D3DTA_DIFFUSE), D3D_OK);
    EXPECT_EQ(device->SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_DISABLE), D3D_OK);
    EXPECT_EQ(device->SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE), D3D_OK);
    EXPECT_EQ(device->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE), D3D_OK);
    EXPECT_EQ(device->SetRenderState(D3DRS_LIGHTING, FALSE), D3D_OK);
    EXPECT_EQ(device->SetRenderState(D3DRS_ALPHABLENDENABLE, FALSE), D3D_OK);
    EXPECT_EQ(device->SetRenderState(D3DRS_ALPHATESTENABLE, FALSE), D3D_OK);
    EXPECT_EQ(device->SetRenderState(D3DRS_STENCILENABLE, FALSE), D3D_OK);
    EXPECT_EQ(device->SetRenderState(D3DRS_SCISSORTESTENABLE, FALSE), D3D_OK);
    EXPECT_EQ(device->SetRenderState(D3DRS_FILLMODE, D3DFILL_SOLID), D3D_OK);
    EXPECT_EQ(device->SetRenderState(D3DRS_COLORWRITEENABLE, 0xF), D3D_OK);
    EXPECT_EQ(device->SetRenderState(D3DRS_FOGENABLE, FALSE), D3D_OK);
    EXPECT_EQ(device->SetRenderState(D3DRS_CLIPPLANEENABLE, 0), D3D_OK);
    EXPECT_EQ(device->SetRenderState(D3DRS_SRGBWRITEENABLE, FALSE), D3D_OK);
}

// The device clears to blue and draws the red triangle; pixels well inside
// and well outside it read back as computed above.
inline void ExpectDeviceRenders(IDirect3DDevice9* device) {
    EXPECT_EQ(device->TestCooperativeLevel(), D3D_OK);
    IDirect3DSurface9* raw = nullptr;
    ASSERT_EQ(device->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &raw), D3D_OK);
    ComPtr<IDirect3DSurface9> backBuffer(raw);
    SetDrawState(device, backBuffer.get());
    EXPECT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, kClearColor, 1.0f, 0), D3D_OK);
    const ScreenVertex triangle[3] = {{0.0f, 0.0f, 0.5f, 1.0f, kTriangleColor},
                                      {32.0f, 0.0f, 0.5f, 1.0f, kTriangleColor},
                                      {0.0f, 32.0f, 0.5f, 1.0f, kTriangleColor}};
    EXPECT_EQ(device->BeginScene(), D3D_OK);
    EXPECT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, triangle, sizeof(ScreenVertex)), D3D_OK);
    EXPECT_EQ(device->EndScene(), D3D_OK);
    device_test::RenderTargetReader reader(device, backBuffer.get(), 4);
    reader.Update();
    // Inside: x + y < 31 (well inside: <= 26); outside: x + y >= 31.
    for (const auto& p : {std::pair<UINT, UINT>{1, 1}, {10, 10}, {25, 1}, {1, 25}}) {
        EXPECT_EQ(reader.At(p.first, p.second), uint64_t(kTriangleColor)) << "inside at " << p.first << "," << p.second;
    }
    for (const auto& p : {std::pair<UINT, UINT>{20, 20}, {40, 5}, {63, 47}, {5, 40}}) {
        EXPECT_EQ(reader.At(p.first, p.second), uint64_t(kClearColor)) << "outside at " << p.first << "," << p.second;
    }
}

// Every object the rows misused still answers valid calls.
inline void ExpectObjectsUsable(Objects& o) {
    D3DLOCKED_RECT locked;
    EXPECT_EQ(o.texture->LockRect(0, &locked, nullptr, 0), D3D_OK);
    EXPECT_EQ(o.texture->UnlockRect(0), D3D_OK);
    EXPECT_EQ(o.cube->LockRect(D3DCUBEMAP_FACE_NEGATIVE_Z, 0, &locked, nullptr, 0), D3D_OK);
    EXPECT_EQ(o.cube->UnlockRect(D3DCUBEMAP_FACE_NEGATIVE_Z, 0), D3D_OK);
    D3DLOCKED_BOX box;
    EXPECT_EQ(o.volumeTexture->LockBox(0, &box, nullptr, 0), D3D_OK);
    EXPECT_EQ(o.volumeTexture->UnlockBox(0), D3D_OK);
    EXPECT_EQ(o.volume->LockBox(&box, nullptr, 0), D3D_OK);
    EXPECT_EQ(o.volume->UnlockBox(), D3D_OK);
    EXPECT_EQ(o.plain->LockRect(&locked, nullptr, 0), D3D_OK);
    EXPECT_EQ(o.plain->UnlockRect(), D3D_OK);
    EXPECT_EQ(o.level->LockRect(&locked, nullptr, 0), D3D_OK);
    EXPECT_EQ(o.level->UnlockRect(), D3D_OK);
    void* data = nullptr;
    EXPECT_EQ(o.vertices->Lock(0, 0, &data, 0), D3D_OK);
    EXPECT_EQ(o.vertices->Unlock(), D3D_OK);
    EXPECT_EQ(o.indices->Lock(0, 0, &data, 0), D3D_OK);
    EXPECT_EQ(o.indices->Unlock(), D3D_OK);
    UINT count = 0;
    EXPECT_EQ(o.declaration->GetDeclaration(nullptr, &count), D3D_OK);
    EXPECT_EQ(count, 3u);  // two elements and D3DDECL_END
    UINT size = 0;
    EXPECT_EQ(o.vertexShader->GetFunction(nullptr, &size), D3D_OK);
    EXPECT_GT(size, 0u);
    EXPECT_EQ(o.pixelShader->GetFunction(nullptr, &size), D3D_OK);
    EXPECT_GT(size, 0u);
    EXPECT_EQ(o.query->Issue(D3DISSUE_END), D3D_OK);
    EXPECT_EQ(o.stateBlock->Capture(), D3D_OK);
    D3DPRESENT_PARAMETERS pp;
    EXPECT_EQ(o.swapChain->GetPresentParameters(&pp), D3D_OK);
    EXPECT_EQ(pp.BackBufferWidth, 64u);
}

// Runs `rows` in order, each as its own trace, then the two checks.
inline void RunRows(Objects& o, const std::vector<Row>& rows) {
    for (const Row& row : rows) {
        SCOPED_TRACE(std::string(row.iface) + "::" + row.method + " (" + row.argument + "; " + row.rule + ")");
        EXPECT_EQ(row.call(o), row.expected);
    }
    ExpectObjectsUsable(o);
    ExpectDeviceRenders(o.device);
}

inline Objects::Objects() {
    d3d = fixture.d3d.get();
    device = fixture.device.get();
    IDirect3DTexture9* t = nullptr;
    EXPECT_EQ(device->CreateTexture(16, 16, 2, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t, nullptr), D3D_OK);
    texture.reset(t);
    EXPECT_EQ(device->CreateTexture(16, 16, 2, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &t, nullptr), D3D_OK);
    systemTexture.reset(t);
    EXPECT_EQ(device->CreateTexture(16, 16, 2, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &t, nullptr), D3D_OK);
    defaultTexture.reset(t);
    IDirect3DCubeTexture9* c = nullptr;
    EXPECT_EQ(device->CreateCubeTexture(8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &c, nullptr), D3D_OK);
    cube.reset(c);
    IDirect3DVolumeTexture9* v = nullptr;
    EXPECT_EQ(device->CreateVolumeTexture(8, 8, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &v, nullptr), D3D_OK);
    volumeTexture.reset(v);
    IDirect3DVolume9* vol = nullptr;
    EXPECT_EQ(volumeTexture->GetVolumeLevel(0, &vol), D3D_OK);
    volume.reset(vol);
    IDirect3DSurface9* s = nullptr;
    EXPECT_EQ(texture->GetSurfaceLevel(0, &s), D3D_OK);
    level.reset(s);
    EXPECT_EQ(device->CreateOffscreenPlainSurface(64, 48, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &s, nullptr), D3D_OK);
    plain.reset(s);
    EXPECT_EQ(device->CreateRenderTarget(64, 48, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, TRUE, &s, nullptr),
              D3D_OK);
    renderTarget.reset(s);
    IDirect3DVertexBuffer9* vb = nullptr;
    EXPECT_EQ(device->CreateVertexBuffer(3 * sizeof(ScreenVertex), 0, kScreenFvf, D3DPOOL_MANAGED, &vb, nullptr),
              D3D_OK);
    vertices.reset(vb);
    IDirect3DIndexBuffer9* ib = nullptr;
    EXPECT_EQ(device->CreateIndexBuffer(12, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED, &ib, nullptr), D3D_OK);
    indices.reset(ib);
    const D3DVERTEXELEMENT9 elements[] = {
        {0, 0, D3DDECLTYPE_FLOAT4, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_POSITIONT, 0},
        {0, 16, D3DDECLTYPE_D3DCOLOR, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_COLOR, 0},
        D3DDECL_END()};
    IDirect3DVertexDeclaration9* decl = nullptr;
    EXPECT_EQ(device->CreateVertexDeclaration(elements, &decl), D3D_OK);
    declaration.reset(decl);
    using namespace shader_tokens;
    ShaderTokens vs(D3DVS_VERSION(2, 0));
    vs.Op(D3DSIO_DCL, {DclUsage(D3DDECLUSAGE_POSITION), Dst(D3DSPR_INPUT, 0)});
    vs.Op(D3DSIO_MOV, {Dst(D3DSPR_RASTOUT, 0), Src(D3DSPR_INPUT, 0)});
    const std::vector<DWORD> vsTokens = vs.Build();
    IDirect3DVertexShader9* vsObject = nullptr;
    EXPECT_EQ(device->CreateVertexShader(vsTokens.data(), &vsObject), D3D_OK);
    vertexShader.reset(vsObject);
    ShaderTokens ps(D3DPS_VERSION(2, 0));
    ps.Op(D3DSIO_MOV, {Dst(D3DSPR_COLOROUT, 0), Src(D3DSPR_CONST, 0)});
    const std::vector<DWORD> psTokens = ps.Build();
    IDirect3DPixelShader9* psObject = nullptr;
    EXPECT_EQ(device->CreatePixelShader(psTokens.data(), &psObject), D3D_OK);
    pixelShader.reset(psObject);
    IDirect3DStateBlock9* sb = nullptr;
    EXPECT_EQ(device->CreateStateBlock(D3DSBT_ALL, &sb), D3D_OK);
    stateBlock.reset(sb);
    IDirect3DQuery9* q = nullptr;
    EXPECT_EQ(device->CreateQuery(D3DQUERYTYPE_EVENT, &q), D3D_OK);
    query.reset(q);
    IDirect3DSwapChain9* chain = nullptr;
    EXPECT_EQ(device->GetSwapChain(0, &chain), D3D_OK);
    swapChain.reset(chain);
}

// Rules that several rows cite.
constexpr const char* kBadPointer = "MS reference: the method's pointer parameter; D3DERR_INVALIDCALL for invalid parameters";

// A surface rectangle.
inline RECT Rect(LONG left, LONG top, LONG right, LONG bottom) { return RECT{left, top, right, bottom}; }

}  // namespace misuse
