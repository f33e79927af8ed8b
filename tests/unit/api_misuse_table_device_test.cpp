// API misuse table (issue 10, point 1): IDirect3DDevice9's own methods
// (presentation, targets, fixed-function and sampler state, state blocks),
// IDirect3DDevice9Ex's, and IDirect3DSwapChain9(Ex). Each row calls one
// method with one invalid argument; after each group the device still
// clears and draws and the objects still work (misuse_table.h). The rules:
// docs/robustness.md, "API misuse table".
#include "misuse_table.h"

#include <climits>
#include <cmath>
#include <limits>

namespace {

using namespace misuse;

constexpr const char* kInvalid = "MS reference: D3DERR_INVALIDCALL if a parameter is invalid";

// The stage and sampler a row names as past the device's: 8 texture
// stages (MaxTextureBlendStages), samplers 0-15 and
// D3DVERTEXTEXTURESAMPLER0-3 (MaxSimultaneousTextures, "Sampler").
constexpr DWORD kBadStage = 8;
constexpr DWORD kBadSampler = 16;

std::vector<Row> PresentationRows() {
    return {
        {"IDirect3DDevice9", "GetDirect3D", "NULL ppD3D9", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetDirect3D(nullptr); }},
        {"IDirect3DDevice9", "GetDeviceCaps", "NULL pCaps", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetDeviceCaps(nullptr); }},
        {"IDirect3DDevice9", "GetDisplayMode", "iSwapChain 1 (one swap chain)", D3DERR_INVALIDCALL, kInvalid,
         [](Objects& o) {
             D3DDISPLAYMODE mode;
             return o.device->GetDisplayMode(1, &mode);
         }},
        {"IDirect3DDevice9", "GetDisplayMode", "NULL pMode", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetDisplayMode(0, nullptr); }},
        {"IDirect3DDevice9", "GetCreationParameters", "NULL pParameters", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetCreationParameters(nullptr); }},
        {"IDirect3DDevice9", "SetCursorProperties", "NULL pCursorBitmap", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->SetCursorProperties(0, 0, nullptr); }},
        {"IDirect3DDevice9", "SetCursorProperties", "an X8R8G8B8 bitmap", D3DERR_INVALIDCALL,
         "MS reference SetCursorProperties: the cursor surface must be D3DFMT_A8R8G8B8",
         [](Objects& o) {
             IDirect3DSurface9* s = nullptr;
             EXPECT_EQ(o.device->CreateOffscreenPlainSurface(16, 16, D3DFMT_X8R8G8B8, D3DPOOL_SCRATCH, &s, nullptr),
                       D3D_OK);
             ComPtr<IDirect3DSurface9> bitmap(s);
             return o.device->SetCursorProperties(0, 0, bitmap.get());
         }},
        {"IDirect3DDevice9", "SetCursorProperties", "hot spot (16, 0) outside a 16x16 bitmap", D3DERR_INVALIDCALL,
         "MS reference SetCursorProperties: the hot spot is a position in the bitmap",
         [](Objects& o) {
             IDirect3DSurface9* s = nullptr;
             EXPECT_EQ(o.device->CreateOffscreenPlainSurface(16, 16, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH, &s, nullptr),
                       D3D_OK);
             ComPtr<IDirect3DSurface9> bitmap(s);
             return o.device->SetCursorProperties(16, 0, bitmap.get());
         }},
        {"IDirect3DDevice9", "SetCursorProperties", "a 12x12 bitmap (not a power of two)", D3DERR_INVALIDCALL,
         "MS reference SetCursorProperties: dimensions must be powers of two",
         [](Objects& o) {
             IDirect3DSurface9* s = nullptr;
             EXPECT_EQ(o.device->CreateOffscreenPlainSurface(12, 12, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH, &s, nullptr),
                       D3D_OK);
             ComPtr<IDirect3DSurface9> bitmap(s);
             return o.device->SetCursorProperties(0, 0, bitmap.get());
         }},
        {"IDirect3DDevice9", "SetCursorPosition", "far outside the screen (no HRESULT: must not crash)", D3D_OK,
         "MS reference SetCursorPosition (void)",
         [](Objects& o) {
             o.device->SetCursorPosition(INT_MIN, INT_MAX, 0xFFFFFFFF);
             return D3D_OK;
         }},
        {"IDirect3DDevice9", "CreateAdditionalSwapChain", "NULL pPresentationParameters", D3DERR_INVALIDCALL,
         kBadPointer,
         [](Objects& o) {
             IDirect3DSwapChain9* chain = nullptr;
             return o.device->CreateAdditionalSwapChain(nullptr, &chain);
         }},
        {"IDirect3DDevice9", "CreateAdditionalSwapChain", "NULL pSwapChain", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             D3DPRESENT_PARAMETERS pp = device_test::WindowedParams(o.fixture.window.get());
             return o.device->CreateAdditionalSwapChain(&pp, nullptr);
         }},
        {"IDirect3DDevice9", "CreateAdditionalSwapChain", "SwapEffect 0", D3DERR_INVALIDCALL,
         "MS reference D3DSWAPEFFECT: the values 1 to 5",
         [](Objects& o) {
             D3DPRESENT_PARAMETERS pp = device_test::WindowedParams(o.fixture.window.get());
             pp.SwapEffect = D3DSWAPEFFECT(0);
             IDirect3DSwapChain9* chain = nullptr;
             return o.device->CreateAdditionalSwapChain(&pp, &chain);
         }},
        {"IDirect3DDevice9", "GetSwapChain", "iSwapChain 1", D3DERR_INVALIDCALL, kInvalid,
         [](Objects& o) {
             IDirect3DSwapChain9* chain = reinterpret_cast<IDirect3DSwapChain9*>(0x1);
             const HRESULT hr = o.device->GetSwapChain(1, &chain);
             EXPECT_EQ(chain, nullptr);
             return hr;
         }},
        {"IDirect3DDevice9", "GetSwapChain", "NULL pSwapChain", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetSwapChain(0, nullptr); }},
        {"IDirect3DDevice9", "Present", "pSourceRect past the back buffer, windowed DISCARD: clipped, succeeds",
         D3D_OK,
         "MS reference Present says the rects 'must be NULL unless' COPY; windowed presents honour them on "
         "Windows (src/api/swap_chain_present.cpp), and soft9 clips them to the buffer",
         [](Objects& o) {
             const RECT r = Rect(-100, -100, 1000, 1000);
             return o.device->Present(&r, nullptr, nullptr, nullptr);
         }},
        {"IDirect3DDevice9", "Present", "inside BeginScene/EndScene", D3DERR_INVALIDCALL,
         "docs/api-behaviour.md Device basics (Present inside a scene onto its own back buffer)",
         [](Objects& o) -> HRESULT {
             EXPECT_EQ(o.device->BeginScene(), D3D_OK);
             const HRESULT hr = o.device->Present(nullptr, nullptr, nullptr, nullptr);
             EXPECT_EQ(o.device->EndScene(), D3D_OK);
             return hr;
         }},
        {"IDirect3DDevice9", "GetBackBuffer", "iBackBuffer 1 (one back buffer)", D3DERR_INVALIDCALL, kInvalid,
         [](Objects& o) {
             IDirect3DSurface9* s = reinterpret_cast<IDirect3DSurface9*>(0x1);
             const HRESULT hr = o.device->GetBackBuffer(0, 1, D3DBACKBUFFER_TYPE_MONO, &s);
             EXPECT_EQ(s, nullptr);
             return hr;
         }},
        {"IDirect3DDevice9", "GetBackBuffer", "iSwapChain 1", D3DERR_INVALIDCALL, kInvalid,
         [](Objects& o) {
             IDirect3DSurface9* s = nullptr;
             return o.device->GetBackBuffer(1, 0, D3DBACKBUFFER_TYPE_MONO, &s);
         }},
        {"IDirect3DDevice9", "GetBackBuffer", "Type D3DBACKBUFFER_TYPE_LEFT", D3DERR_INVALIDCALL,
         "MS reference GetBackBuffer: stereo is not supported, the only valid Type is MONO",
         [](Objects& o) {
             IDirect3DSurface9* s = nullptr;
             return o.device->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_LEFT, &s);
         }},
        {"IDirect3DDevice9", "GetBackBuffer", "NULL ppBackBuffer", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, nullptr); }},
        {"IDirect3DDevice9", "GetRasterStatus", "iSwapChain 1", D3DERR_INVALIDCALL, kInvalid,
         [](Objects& o) {
             D3DRASTER_STATUS status;
             return o.device->GetRasterStatus(1, &status);
         }},
        {"IDirect3DDevice9", "GetRasterStatus", "NULL pRasterStatus", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetRasterStatus(0, nullptr); }},
        {"IDirect3DDevice9", "SetDialogBoxMode", "TRUE without D3DPRESENTFLAG_LOCKABLE_BACKBUFFER",
         D3DERR_INVALIDCALL, "MS reference SetDialogBoxMode: needs a lockable back buffer (and more)",
         [](Objects& o) { return o.device->SetDialogBoxMode(TRUE); }},
        {"IDirect3DDevice9", "SetGammaRamp", "iSwapChain 1 and NULL pRamp (void: must not crash or change ramp 0)",
         D3D_OK, "MS reference SetGammaRamp (void)",
         [](Objects& o) {
             D3DGAMMARAMP before, after;
             o.device->GetGammaRamp(0, &before);
             D3DGAMMARAMP ramp{};
             o.device->SetGammaRamp(1, 0, &ramp);
             o.device->SetGammaRamp(0, 0, nullptr);
             o.device->GetGammaRamp(0, &after);
             return std::memcmp(&before, &after, sizeof before) == 0 ? D3D_OK : E_FAIL;
         }},
        {"IDirect3DDevice9", "GetGammaRamp", "iSwapChain 1 and NULL pRamp (void: must not crash)", D3D_OK,
         "MS reference GetGammaRamp (void)",
         [](Objects& o) {
             D3DGAMMARAMP ramp;
             o.device->GetGammaRamp(1, &ramp);
             o.device->GetGammaRamp(0, nullptr);
             return D3D_OK;
         }},
        {"IDirect3DDevice9", "GetFrontBufferData", "iSwapChain 1", D3DERR_INVALIDCALL, kInvalid,
         [](Objects& o) { return o.device->GetFrontBufferData(1, o.plain.get()); }},
        {"IDirect3DDevice9", "GetFrontBufferData", "NULL pDestSurface", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetFrontBufferData(0, nullptr); }},
        {"IDirect3DDevice9", "GetFrontBufferData", "a D3DPOOL_DEFAULT render target", D3DERR_INVALIDCALL,
         "MS reference GetFrontBufferData: the destination is a D3DPOOL_SYSTEMMEM A8R8G8B8 surface",
         [](Objects& o) { return o.device->GetFrontBufferData(0, o.renderTarget.get()); }},
        {"IDirect3DDevice9", "EndScene", "without BeginScene", D3DERR_INVALIDCALL,
         "MS reference EndScene: fails if not paired with BeginScene",
         [](Objects& o) { return o.device->EndScene(); }},
        {"IDirect3DDevice9", "BeginScene", "twice", D3DERR_INVALIDCALL,
         "MS reference BeginScene: fails inside a BeginScene/EndScene pair",
         [](Objects& o) -> HRESULT {
             EXPECT_EQ(o.device->BeginScene(), D3D_OK);
             const HRESULT hr = o.device->BeginScene();
             EXPECT_EQ(o.device->EndScene(), D3D_OK);
             return hr;
         }},
        {"IDirect3DDevice9", "Clear", "Flags 0", D3DERR_INVALIDCALL,
         "docs/api-behaviour.md Device basics (Clear); MS reference Clear: at least one flag",
         [](Objects& o) { return o.device->Clear(0, nullptr, 0, 0, 1.0f, 0); }},
        {"IDirect3DDevice9", "Clear", "Z 2.0", D3DERR_INVALIDCALL, "MS reference Clear: Z between 0 and 1",
         [](Objects& o) { return o.device->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, 2.0f, 0); }},
        {"IDirect3DDevice9", "Clear", "Z NaN", D3DERR_INVALIDCALL, "as above; docs/api-behaviour.md",
         [](Objects& o) {
             return o.device->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, std::numeric_limits<float>::quiet_NaN(), 0);
         }},
        {"IDirect3DDevice9", "Clear", "undefined flag bit 0x100", D3DERR_INVALIDCALL,
         "docs/api-behaviour.md Device basics (Clear)",
         [](Objects& o) { return o.device->Clear(0, nullptr, D3DCLEAR_TARGET | 0x100, 0, 1.0f, 0); }},
        {"IDirect3DDevice9", "Clear", "D3DCLEAR_ZBUFFER with no depth surface bound", D3DERR_INVALIDCALL,
         "MS reference Clear: D3DCLEAR_ZBUFFER/STENCIL without a depth stencil buffer",
         [](Objects& o) -> HRESULT {
             IDirect3DSurface9* ds = nullptr;
             EXPECT_EQ(o.device->GetDepthStencilSurface(&ds), D3D_OK);
             ComPtr<IDirect3DSurface9> depth(ds);
             EXPECT_EQ(o.device->SetDepthStencilSurface(nullptr), D3D_OK);
             const HRESULT hr = o.device->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, 1.0f, 0);
             EXPECT_EQ(o.device->SetDepthStencilSurface(depth.get()), D3D_OK);
             return hr;
         }},
    };
}

TEST(ApiMisuseTable, DevicePresentationAndScenes) {
    Objects o;
    RunRows(o, PresentationRows());
}

std::vector<Row> TargetRows() {
    return {
        {"IDirect3DDevice9", "SetRenderTarget", "RenderTargetIndex 4 (NumSimultaneousRTs is 4)",
         D3DERR_INVALIDCALL, "MS reference SetRenderTarget: index below NumSimultaneousRTs",
         [](Objects& o) { return o.device->SetRenderTarget(4, o.renderTarget.get()); }},
        {"IDirect3DDevice9", "SetRenderTarget", "NULL for index 0", D3DERR_INVALIDCALL,
         "MS reference SetRenderTarget: render target 0 cannot be NULL",
         [](Objects& o) { return o.device->SetRenderTarget(0, nullptr); }},
        {"IDirect3DDevice9", "SetRenderTarget", "an offscreen plain surface (no D3DUSAGE_RENDERTARGET)",
         D3DERR_INVALIDCALL, "MS reference SetRenderTarget: the surface must have D3DUSAGE_RENDERTARGET",
         [](Objects& o) { return o.device->SetRenderTarget(0, o.plain.get()); }},
        {"IDirect3DDevice9", "SetRenderTarget", "a managed texture's level", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) { return o.device->SetRenderTarget(1, o.level.get()); }},
        {"IDirect3DDevice9", "GetRenderTarget", "RenderTargetIndex 4", D3DERR_INVALIDCALL,
         "MS reference GetRenderTarget: D3DERR_INVALIDCALL if an argument is invalid",
         [](Objects& o) {
             IDirect3DSurface9* s = nullptr;
             return o.device->GetRenderTarget(4, &s);
         }},
        {"IDirect3DDevice9", "GetRenderTarget", "index 1 with nothing bound", D3DERR_NOTFOUND,
         "MS reference GetRenderTarget: D3DERR_NOTFOUND if no render target is available for the index",
         [](Objects& o) {
             IDirect3DSurface9* s = reinterpret_cast<IDirect3DSurface9*>(0x1);
             const HRESULT hr = o.device->GetRenderTarget(1, &s);
             EXPECT_EQ(s, nullptr);
             return hr;
         }},
        {"IDirect3DDevice9", "GetRenderTarget", "NULL ppRenderTarget", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetRenderTarget(0, nullptr); }},
        {"IDirect3DDevice9", "SetDepthStencilSurface", "a render target (no D3DUSAGE_DEPTHSTENCIL)",
         D3DERR_INVALIDCALL, "MS reference SetDepthStencilSurface: the surface must have D3DUSAGE_DEPTHSTENCIL",
         [](Objects& o) { return o.device->SetDepthStencilSurface(o.renderTarget.get()); }},
        {"IDirect3DDevice9", "GetDepthStencilSurface", "NULL ppZStencilSurface", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetDepthStencilSurface(nullptr); }},
        {"IDirect3DDevice9", "GetDepthStencilSurface", "none bound", D3DERR_NOTFOUND,
         "MS reference GetDepthStencilSurface: D3DERR_NOTFOUND if there is no depth stencil buffer",
         [](Objects& o) -> HRESULT {
             IDirect3DSurface9* ds = nullptr;
             EXPECT_EQ(o.device->GetDepthStencilSurface(&ds), D3D_OK);
             ComPtr<IDirect3DSurface9> depth(ds);
             EXPECT_EQ(o.device->SetDepthStencilSurface(nullptr), D3D_OK);
             IDirect3DSurface9* none = reinterpret_cast<IDirect3DSurface9*>(0x1);
             const HRESULT hr = o.device->GetDepthStencilSurface(&none);
             EXPECT_EQ(none, nullptr);
             EXPECT_EQ(o.device->SetDepthStencilSurface(depth.get()), D3D_OK);
             return hr;
         }},
        {"IDirect3DDevice9", "SetViewport", "NULL pViewport", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->SetViewport(nullptr); }},
        {"IDirect3DDevice9", "SetViewport", "X + Width past the render target (60 + 8 > 64)", D3DERR_INVALIDCALL,
         "MS reference D3DVIEWPORT9 / docs/api-behaviour.md: the viewport lies inside render target 0",
         [](Objects& o) {
             const D3DVIEWPORT9 v = {60, 0, 8, 8, 0.0f, 1.0f};
             return o.device->SetViewport(&v);
         }},
        {"IDirect3DDevice9", "SetViewport", "Width UINT_MAX (X + Width wraps)", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) {
             const D3DVIEWPORT9 v = {8, 0, 0xFFFFFFFFu, 8, 0.0f, 1.0f};
             return o.device->SetViewport(&v);
         }},
        {"IDirect3DDevice9", "SetViewport", "MaxZ 2.0", D3DERR_INVALIDCALL,
         "docs/api-behaviour.md Device basics: MinZ/MaxZ in [0,1]",
         [](Objects& o) {
             const D3DVIEWPORT9 v = {0, 0, 8, 8, 0.0f, 2.0f};
             return o.device->SetViewport(&v);
         }},
        {"IDirect3DDevice9", "GetViewport", "NULL pViewport", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetViewport(nullptr); }},
        {"IDirect3DDevice9", "SetScissorRect", "NULL pRect", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->SetScissorRect(nullptr); }},
        {"IDirect3DDevice9", "GetScissorRect", "NULL pRect", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetScissorRect(nullptr); }},
    };
}

TEST(ApiMisuseTable, DeviceTargets) {
    Objects o;
    RunRows(o, TargetRows());
}

std::vector<Row> FixedFunctionRows() {
    return {
        {"IDirect3DDevice9", "SetTransform", "NULL pMatrix", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->SetTransform(D3DTS_WORLD, nullptr); }},
        {"IDirect3DDevice9", "GetTransform", "NULL pMatrix", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetTransform(D3DTS_VIEW, nullptr); }},
        {"IDirect3DDevice9", "MultiplyTransform", "NULL pMatrix", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->MultiplyTransform(D3DTS_PROJECTION, nullptr); }},
        {"IDirect3DDevice9", "SetMaterial", "NULL pMaterial", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->SetMaterial(nullptr); }},
        {"IDirect3DDevice9", "GetMaterial", "NULL pMaterial", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetMaterial(nullptr); }},
        {"IDirect3DDevice9", "SetLight", "NULL pLight", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->SetLight(0, nullptr); }},
        {"IDirect3DDevice9", "SetLight", "Type 0 (not a D3DLIGHTTYPE)", D3DERR_INVALIDCALL,
         "MS reference D3DLIGHT9 / SetLight: D3DERR_INVALIDCALL for an invalid light",
         [](Objects& o) {
             D3DLIGHT9 light{};
             light.Type = D3DLIGHTTYPE(0);
             return o.device->SetLight(0, &light);
         }},
        {"IDirect3DDevice9", "SetLight", "a spot light with Range -1", D3DERR_INVALIDCALL,
         "MS reference D3DLIGHT9: Range 0 to sqrt(FLT_MAX)",
         [](Objects& o) {
             D3DLIGHT9 light{};
             light.Type = D3DLIGHT_POINT;
             light.Range = -1.0f;
             return o.device->SetLight(1, &light);
         }},
        {"IDirect3DDevice9", "GetLight", "an index never set (99)", D3DERR_INVALIDCALL,
         "MS reference GetLight: D3DERR_INVALIDCALL for a light that was never set",
         [](Objects& o) {
             D3DLIGHT9 light;
             return o.device->GetLight(99, &light);
         }},
        {"IDirect3DDevice9", "GetLight", "NULL pLight", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) -> HRESULT {
             D3DLIGHT9 light{};
             light.Type = D3DLIGHT_DIRECTIONAL;
             light.Direction.z = 1.0f;
             EXPECT_EQ(o.device->SetLight(0, &light), D3D_OK);
             return o.device->GetLight(0, nullptr);
         }},
        {"IDirect3DDevice9", "GetLightEnable", "an index never set (99)", D3DERR_INVALIDCALL,
         "MS reference GetLightEnable: D3DERR_INVALIDCALL",
         [](Objects& o) {
             BOOL enabled;
             return o.device->GetLightEnable(99, &enabled);
         }},
        {"IDirect3DDevice9", "GetLightEnable", "NULL pEnable", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetLightEnable(0, nullptr); }},
        {"IDirect3DDevice9", "LightEnable", "index 1000 never set: a default light is made", D3D_OK,
         "MS reference LightEnable: an index with no light gets the default light and succeeds",
         [](Objects& o) -> HRESULT {
             const HRESULT hr = o.device->LightEnable(1000, FALSE);
             D3DLIGHT9 light;
             EXPECT_EQ(o.device->GetLight(1000, &light), D3D_OK);
             EXPECT_EQ(light.Type, D3DLIGHT_DIRECTIONAL);
             return hr;
         }},
        {"IDirect3DDevice9", "SetClipPlane", "Index 6 (MaxUserClipPlanes is 6)", D3DERR_INVALIDCALL,
         "MS reference SetClipPlane: Index below MaxUserClipPlanes",
         [](Objects& o) {
             const float plane[4] = {0, 0, 1, 0};
             return o.device->SetClipPlane(6, plane);
         }},
        {"IDirect3DDevice9", "SetClipPlane", "NULL pPlane", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->SetClipPlane(0, nullptr); }},
        {"IDirect3DDevice9", "GetClipPlane", "Index 6", D3DERR_INVALIDCALL, "as SetClipPlane",
         [](Objects& o) {
             float plane[4];
             return o.device->GetClipPlane(6, plane);
         }},
        {"IDirect3DDevice9", "GetClipPlane", "NULL pPlane", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetClipPlane(0, nullptr); }},
        {"IDirect3DDevice9", "SetTransform", "State 100 (between D3DTS_TEXTURE7 and D3DTS_WORLD)", D3DERR_INVALIDCALL,
         "MS reference D3DTRANSFORMSTATETYPE: VIEW, PROJECTION, TEXTURE0-7, WORLDMATRIX(0-255)",
         [](Objects& o) {
             const D3DMATRIX m{};
             return o.device->SetTransform(D3DTRANSFORMSTATETYPE(100), &m);
         }},
        {"IDirect3DDevice9", "SetTransform", "State 512 (past D3DTS_WORLDMATRIX(255))", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) {
             const D3DMATRIX m{};
             return o.device->SetTransform(D3DTRANSFORMSTATETYPE(512), &m);
         }},
        {"IDirect3DDevice9", "GetTransform", "State 100", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) {
             D3DMATRIX m;
             return o.device->GetTransform(D3DTRANSFORMSTATETYPE(100), &m);
         }},
        {"IDirect3DDevice9", "MultiplyTransform", "State 0xFFFFFFFF", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) {
             const D3DMATRIX m{};
             return o.device->MultiplyTransform(D3DTRANSFORMSTATETYPE(0xFFFFFFFF), &m);
         }},
        {"IDirect3DDevice9", "SetRenderState", "State 0 (no such state)", D3DERR_INVALIDCALL,
         "MS reference D3DRENDERSTATETYPE / SetRenderState: D3DERR_INVALIDCALL for an invalid parameter; Wine: D3D_OK",
         [](Objects& o) { return o.device->SetRenderState(D3DRENDERSTATETYPE(0), 1); }},
        {"IDirect3DDevice9", "SetRenderState", "State 1000", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) { return o.device->SetRenderState(D3DRENDERSTATETYPE(1000), 1); }},
        {"IDirect3DDevice9", "GetRenderState", "State 0xFFFFFFFF", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) {
             DWORD v;
             return o.device->GetRenderState(D3DRENDERSTATETYPE(0xFFFFFFFF), &v);
         }},
        {"IDirect3DDevice9", "SetRenderState", "D3DRS_FILLMODE 0 (outside D3DFILLMODE): stored, fills solid", D3D_OK,
         "MS reference SetRenderState documents no error for a value; robust access (docs/robustness.md)",
         [](Objects& o) -> HRESULT {
             const HRESULT hr = o.device->SetRenderState(D3DRS_FILLMODE, 0);
             DWORD v = 99;
             EXPECT_EQ(o.device->GetRenderState(D3DRS_FILLMODE, &v), D3D_OK);
             EXPECT_EQ(v, 0u);
             return hr;
         }},
        {"IDirect3DDevice9", "GetRenderState", "NULL pValue", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetRenderState(D3DRS_ZENABLE, nullptr); }},
        {"IDirect3DDevice9", "SetClipStatus", "NULL pClipStatus", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->SetClipStatus(nullptr); }},
        {"IDirect3DDevice9", "GetClipStatus", "NULL pClipStatus", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetClipStatus(nullptr); }},
        {"IDirect3DDevice9", "SetTexture", "Stage 16 (between the pixel and vertex samplers)", D3DERR_INVALIDCALL,
         "MS reference SetTexture: samplers 0-15 and D3DVERTEXTEXTURESAMPLER0-3",
         [](Objects& o) { return o.device->SetTexture(kBadSampler, o.texture.get()); }},
        {"IDirect3DDevice9", "SetTexture", "Stage D3DVERTEXTEXTURESAMPLER3 + 1", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) { return o.device->SetTexture(D3DVERTEXTEXTURESAMPLER3 + 1, o.texture.get()); }},
        {"IDirect3DDevice9", "GetTexture", "Stage 16", D3DERR_INVALIDCALL, "as SetTexture",
         [](Objects& o) {
             IDirect3DBaseTexture9* t = nullptr;
             return o.device->GetTexture(kBadSampler, &t);
         }},
        {"IDirect3DDevice9", "GetTexture", "NULL ppTexture", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetTexture(0, nullptr); }},
        {"IDirect3DDevice9", "SetTextureStageState", "Stage 8 (MaxTextureBlendStages is 8)", D3DERR_INVALIDCALL,
         "MS reference SetTextureStageState: Stage 0 to 7",
         [](Objects& o) { return o.device->SetTextureStageState(kBadStage, D3DTSS_COLOROP, D3DTOP_DISABLE); }},
        {"IDirect3DDevice9", "SetTextureStageState", "Type 0 (no such state)", D3DERR_INVALIDCALL,
         "MS reference D3DTEXTURESTAGESTATETYPE: 1 to 32 (with gaps)",
         [](Objects& o) { return o.device->SetTextureStageState(0, D3DTEXTURESTAGESTATETYPE(0), 0); }},
        {"IDirect3DDevice9", "SetTextureStageState", "Type 33", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) { return o.device->SetTextureStageState(0, D3DTEXTURESTAGESTATETYPE(33), 0); }},
        {"IDirect3DDevice9", "GetTextureStageState", "Stage 8", D3DERR_INVALIDCALL, "as SetTextureStageState",
         [](Objects& o) {
             DWORD v;
             return o.device->GetTextureStageState(kBadStage, D3DTSS_COLOROP, &v);
         }},
        {"IDirect3DDevice9", "GetTextureStageState", "NULL pValue", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetTextureStageState(0, D3DTSS_COLOROP, nullptr); }},
        {"IDirect3DDevice9", "SetSamplerState", "Sampler 16", D3DERR_INVALIDCALL,
         "MS reference SetSamplerState: samplers 0-15 and D3DVERTEXTEXTURESAMPLER0-3",
         [](Objects& o) { return o.device->SetSamplerState(kBadSampler, D3DSAMP_MAGFILTER, D3DTEXF_POINT); }},
        {"IDirect3DDevice9", "SetSamplerState", "Type 0 (no such state)", D3DERR_INVALIDCALL,
         "MS reference D3DSAMPLERSTATETYPE: 1 to 13",
         [](Objects& o) { return o.device->SetSamplerState(0, D3DSAMPLERSTATETYPE(0), 0); }},
        {"IDirect3DDevice9", "SetSamplerState", "Type 14", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) { return o.device->SetSamplerState(0, D3DSAMPLERSTATETYPE(14), 0); }},
        {"IDirect3DDevice9", "GetSamplerState", "Sampler 16", D3DERR_INVALIDCALL, "as SetSamplerState",
         [](Objects& o) {
             DWORD v;
             return o.device->GetSamplerState(kBadSampler, D3DSAMP_MAGFILTER, &v);
         }},
        {"IDirect3DDevice9", "GetSamplerState", "NULL pValue", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetSamplerState(0, D3DSAMP_MAGFILTER, nullptr); }},
        {"IDirect3DDevice9", "ValidateDevice", "NULL pNumPasses", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->ValidateDevice(nullptr); }},
        {"IDirect3DDevice9", "SetPaletteEntries", "NULL pEntries", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->SetPaletteEntries(0, nullptr); }},
        {"IDirect3DDevice9", "SetPaletteEntries", "PaletteNumber 65536 (past the 65,536 palettes)",
         D3DERR_INVALIDCALL, "MS reference Texture Palettes: at most 65,536 palettes; docs/api-behaviour.md",
         [](Objects& o) {
             PALETTEENTRY entries[256] = {};
             return o.device->SetPaletteEntries(65536, entries);
         }},
        {"IDirect3DDevice9", "GetPaletteEntries", "NULL pEntries", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetPaletteEntries(0, nullptr); }},
        {"IDirect3DDevice9", "GetPaletteEntries", "PaletteNumber 65536", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) {
             PALETTEENTRY entries[256];
             return o.device->GetPaletteEntries(65536, entries);
         }},
        {"IDirect3DDevice9", "SetCurrentTexturePalette", "PaletteNumber 65536", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) { return o.device->SetCurrentTexturePalette(65536); }},
        {"IDirect3DDevice9", "GetCurrentTexturePalette", "NULL PaletteNumber", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetCurrentTexturePalette(nullptr); }},
        {"IDirect3DDevice9", "SetSoftwareVertexProcessing", "FALSE on a software vertex processing device",
         D3DERR_INVALIDCALL,
         "MS reference SetSoftwareVertexProcessing: only mixed devices switch (src/api/device_state.cpp); Wine: D3D_OK",
         [](Objects& o) { return o.device->SetSoftwareVertexProcessing(FALSE); }},
        {"IDirect3DDevice9", "SetNPatchMode", "nSegments NaN (kept, as no N-patches are drawn)", D3D_OK,
         "MS reference SetNPatchMode: segments below 1.0 turn N-patches off; no D3DDEVCAPS_NPATCHES",
         [](Objects& o) -> HRESULT {
             const HRESULT hr = o.device->SetNPatchMode(std::numeric_limits<float>::quiet_NaN());
             EXPECT_EQ(o.device->SetNPatchMode(0.0f), D3D_OK);
             return hr;
         }},
    };
}

TEST(ApiMisuseTable, DeviceFixedFunctionAndSamplerState) {
    Objects o;
    RunRows(o, FixedFunctionRows());
}

std::vector<Row> StateBlockRows() {
    return {
        {"IDirect3DDevice9", "CreateStateBlock", "Type 0 (not a D3DSTATEBLOCKTYPE)", D3DERR_INVALIDCALL,
         "MS reference D3DSTATEBLOCKTYPE: ALL, PIXELSTATE, VERTEXSTATE",
         [](Objects& o) {
             IDirect3DStateBlock9* sb = reinterpret_cast<IDirect3DStateBlock9*>(0x1);
             const HRESULT hr = o.device->CreateStateBlock(D3DSTATEBLOCKTYPE(0), &sb);
             EXPECT_EQ(sb, nullptr);
             return hr;
         }},
        {"IDirect3DDevice9", "CreateStateBlock", "Type 4", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) {
             IDirect3DStateBlock9* sb = nullptr;
             return o.device->CreateStateBlock(D3DSTATEBLOCKTYPE(4), &sb);
         }},
        {"IDirect3DDevice9", "CreateStateBlock", "NULL ppSB", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->CreateStateBlock(D3DSBT_ALL, nullptr); }},
        {"IDirect3DDevice9", "EndStateBlock", "without BeginStateBlock", D3DERR_INVALIDCALL,
         "MS reference EndStateBlock: D3DERR_INVALIDCALL",
         [](Objects& o) {
             IDirect3DStateBlock9* sb = reinterpret_cast<IDirect3DStateBlock9*>(0x1);
             const HRESULT hr = o.device->EndStateBlock(&sb);
             EXPECT_EQ(sb, nullptr);
             return hr;
         }},
        {"IDirect3DDevice9", "BeginStateBlock", "while recording", D3DERR_INVALIDCALL,
         "MS reference BeginStateBlock: D3DERR_INVALIDCALL inside a recording",
         [](Objects& o) -> HRESULT {
             EXPECT_EQ(o.device->BeginStateBlock(), D3D_OK);
             const HRESULT hr = o.device->BeginStateBlock();
             IDirect3DStateBlock9* sb = nullptr;
             EXPECT_EQ(o.device->EndStateBlock(&sb), D3D_OK);
             if (sb) sb->Release();
             return hr;
         }},
        {"IDirect3DDevice9", "EndStateBlock", "NULL ppSB while recording", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) -> HRESULT {
             EXPECT_EQ(o.device->BeginStateBlock(), D3D_OK);
             const HRESULT hr = o.device->EndStateBlock(nullptr);
             // The recording is still open if the NULL call ended nothing.
             IDirect3DStateBlock9* sb = nullptr;
             if (o.device->EndStateBlock(&sb) == D3D_OK && sb) sb->Release();
             return hr;
         }},
        {"IDirect3DStateBlock9", "GetDevice", "NULL ppDevice", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.stateBlock->GetDevice(nullptr); }},
        {"IDirect3DStateBlock9", "Capture", "while the device records", D3DERR_INVALIDCALL,
         "MS reference Capture: not while a state block is being recorded",
         [](Objects& o) -> HRESULT {
             EXPECT_EQ(o.device->BeginStateBlock(), D3D_OK);
             const HRESULT hr = o.stateBlock->Capture();
             IDirect3DStateBlock9* sb = nullptr;
             EXPECT_EQ(o.device->EndStateBlock(&sb), D3D_OK);
             if (sb) sb->Release();
             return hr;
         }},
        {"IDirect3DStateBlock9", "Apply", "while the device records", D3DERR_INVALIDCALL,
         "MS reference Apply: not while a state block is being recorded",
         [](Objects& o) -> HRESULT {
             EXPECT_EQ(o.device->BeginStateBlock(), D3D_OK);
             const HRESULT hr = o.stateBlock->Apply();
             IDirect3DStateBlock9* sb = nullptr;
             EXPECT_EQ(o.device->EndStateBlock(&sb), D3D_OK);
             if (sb) sb->Release();
             return hr;
         }},
    };
}

TEST(ApiMisuseTable, StateBlocks) {
    Objects o;
    RunRows(o, StateBlockRows());
}

std::vector<Row> SwapChainRows() {
    return {
        {"IDirect3DSwapChain9", "Present", "dwFlags 0x80000000 (undefined D3DPRESENT bit)", D3DERR_INVALIDCALL,
         "MS reference D3DPRESENT flags: the defined D3DPRESENT_* bits only",
         [](Objects& o) { return o.swapChain->Present(nullptr, nullptr, nullptr, nullptr, 0x80000000u); }},
        {"IDirect3DSwapChain9", "Present", "an inverted pDestRect: nothing shown, succeeds", D3D_OK,
         "as IDirect3DDevice9::Present (rects honoured and clipped when windowed)",
         [](Objects& o) {
             const RECT r = Rect(8, 8, 0, 0);
             return o.swapChain->Present(nullptr, &r, nullptr, nullptr, 0);
         }},
        {"IDirect3DSwapChain9", "GetFrontBufferData", "NULL pDestSurface", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.swapChain->GetFrontBufferData(nullptr); }},
        {"IDirect3DSwapChain9", "GetFrontBufferData", "an X8R8G8B8 surface", D3DERR_INVALIDCALL,
         "MS reference GetFrontBufferData: the destination format is D3DFMT_A8R8G8B8",
         [](Objects& o) {
             IDirect3DSurface9* s = nullptr;
             EXPECT_EQ(o.device->CreateOffscreenPlainSurface(64, 48, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &s, nullptr),
                       D3D_OK);
             ComPtr<IDirect3DSurface9> surface(s);
             return o.swapChain->GetFrontBufferData(surface.get());
         }},
        {"IDirect3DSwapChain9", "GetBackBuffer", "iBackBuffer 1", D3DERR_INVALIDCALL, kInvalid,
         [](Objects& o) {
             IDirect3DSurface9* s = reinterpret_cast<IDirect3DSurface9*>(0x1);
             const HRESULT hr = o.swapChain->GetBackBuffer(1, D3DBACKBUFFER_TYPE_MONO, &s);
             EXPECT_EQ(s, nullptr);
             return hr;
         }},
        {"IDirect3DSwapChain9", "GetBackBuffer", "NULL ppBackBuffer", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.swapChain->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, nullptr); }},
        {"IDirect3DSwapChain9", "GetRasterStatus", "NULL pRasterStatus", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.swapChain->GetRasterStatus(nullptr); }},
        {"IDirect3DSwapChain9", "GetDisplayMode", "NULL pMode", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.swapChain->GetDisplayMode(nullptr); }},
        {"IDirect3DSwapChain9", "GetDevice", "NULL ppDevice", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.swapChain->GetDevice(nullptr); }},
        {"IDirect3DSwapChain9", "GetPresentParameters", "NULL pPresentationParameters", D3DERR_INVALIDCALL,
         kBadPointer, [](Objects& o) { return o.swapChain->GetPresentParameters(nullptr); }},
    };
}

TEST(ApiMisuseTable, SwapChain) {
    Objects o;
    RunRows(o, SwapChainRows());
}

// IDirect3DDevice9Ex and IDirect3DSwapChain9Ex rows, on a 9Ex device of
// the same size (the render check draws on it).
struct ExObjects {
    device_test::Window window = device_test::MakeWindow(64, 48);
    ComPtr<IDirect3D9Ex> d3d = device_test::MakeD3DEx();
    ComPtr<IDirect3DDevice9Ex> device;
    ComPtr<IDirect3DSwapChain9Ex> swapChain;
    ComPtr<IDirect3DSurface9> renderTarget;
    ExObjects() {
        D3DPRESENT_PARAMETERS pp = device_test::WindowedParams(window.get());
        pp.BackBufferFormat = D3DFMT_A8R8G8B8;
        IDirect3DDevice9Ex* d = nullptr;
        EXPECT_EQ(d3d->CreateDeviceEx(0, D3DDEVTYPE_HAL, window.get(), D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp,
                                      nullptr, &d),
                  D3D_OK);
        device.reset(d);
        IDirect3DSwapChain9* chain = nullptr;
        EXPECT_EQ(device->GetSwapChain(0, &chain), D3D_OK);
        IDirect3DSwapChain9Ex* chainEx = nullptr;
        EXPECT_EQ(chain->QueryInterface(IID_IDirect3DSwapChain9Ex, reinterpret_cast<void**>(&chainEx)), S_OK);
        chain->Release();
        swapChain.reset(chainEx);
        IDirect3DSurface9* s = nullptr;
        EXPECT_EQ(device->CreateRenderTarget(64, 48, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, &s, nullptr),
                  D3D_OK);
        renderTarget.reset(s);
    }
};

struct ExRow {
    const char* iface;
    const char* method;
    const char* argument;
    HRESULT expected;
    const char* rule;
    std::function<HRESULT(ExObjects&)> call;
};

std::vector<ExRow> DeviceExRows() {
    const char* d = "IDirect3DDevice9Ex";
    return {
        {d, "SetGPUThreadPriority", "Priority 8", D3DERR_INVALIDCALL,
         "MS reference SetGPUThreadPriority: -7 to 7; D3DERR_INVALIDCALL",
         [](ExObjects& o) { return o.device->SetGPUThreadPriority(8); }},
        {d, "SetGPUThreadPriority", "Priority -8", D3DERR_INVALIDCALL, "as above",
         [](ExObjects& o) { return o.device->SetGPUThreadPriority(-8); }},
        {d, "GetGPUThreadPriority", "NULL pPriority", D3DERR_INVALIDCALL, kBadPointer,
         [](ExObjects& o) { return o.device->GetGPUThreadPriority(nullptr); }},
        {d, "WaitForVBlank", "iSwapChain 1", D3DERR_INVALIDCALL, kInvalid,
         [](ExObjects& o) { return o.device->WaitForVBlank(1); }},
        {d, "CheckResourceResidency", "NULL pResourceArray with NumResources 1", D3DERR_INVALIDCALL, kBadPointer,
         [](ExObjects& o) { return o.device->CheckResourceResidency(nullptr, 1); }},
        {d, "CheckResourceResidency", "NumResources 65536", D3DERR_INVALIDCALL,
         "MS reference CheckResourceResidency: NumResources at most 65535",
         [](ExObjects& o) {
             IDirect3DResource9* resources[1] = {o.renderTarget.get()};
             return o.device->CheckResourceResidency(resources, 65536);
         }},
        {d, "CheckResourceResidency", "a NULL entry", D3DERR_INVALIDCALL, kBadPointer,
         [](ExObjects& o) {
             IDirect3DResource9* resources[2] = {o.renderTarget.get(), nullptr};
             return o.device->CheckResourceResidency(resources, 2);
         }},
        {d, "SetMaximumFrameLatency", "MaxLatency 21", D3DERR_INVALIDCALL,
         "MS reference SetMaximumFrameLatency: 1 to 20, 0 for the default",
         [](ExObjects& o) { return o.device->SetMaximumFrameLatency(21); }},
        {d, "GetMaximumFrameLatency", "NULL pMaxLatency", D3DERR_INVALIDCALL, kBadPointer,
         [](ExObjects& o) { return o.device->GetMaximumFrameLatency(nullptr); }},
        {d, "GetDisplayModeEx", "iSwapChain 1", D3DERR_INVALIDCALL, kInvalid,
         [](ExObjects& o) {
             D3DDISPLAYMODEEX mode{};
             mode.Size = sizeof mode;
             return o.device->GetDisplayModeEx(1, &mode, nullptr);
         }},
        {d, "ResetEx", "NULL pPresentationParameters", D3DERR_INVALIDCALL, kBadPointer,
         [](ExObjects& o) { return o.device->ResetEx(nullptr, nullptr); }},
        {d, "PresentEx", "dwFlags 0x80000000 (undefined D3DPRESENT bit)", D3DERR_INVALIDCALL,
         "MS reference PresentEx: the defined D3DPRESENT_* flags",
         [](ExObjects& o) { return o.device->PresentEx(nullptr, nullptr, nullptr, nullptr, 0x80000000u); }},
        {d, "CreateRenderTargetEx", "NULL ppSurface", D3DERR_INVALIDCALL, kBadPointer,
         [](ExObjects& o) {
             return o.device->CreateRenderTargetEx(8, 8, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, nullptr,
                                                   nullptr, 0);
         }},
        {d, "CreateRenderTargetEx", "Format D3DFMT_D24S8", D3DERR_INVALIDCALL,
         "MS reference CreateRenderTarget: a render target format (CheckDeviceFormat RENDERTARGET)",
         [](ExObjects& o) {
             IDirect3DSurface9* s = nullptr;
             return o.device->CreateRenderTargetEx(8, 8, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, 0, FALSE, &s, nullptr,
                                                   0);
         }},
        {d, "CreateOffscreenPlainSurfaceEx", "NULL ppSurface", D3DERR_INVALIDCALL, kBadPointer,
         [](ExObjects& o) {
             return o.device->CreateOffscreenPlainSurfaceEx(8, 8, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, nullptr,
                                                            nullptr, 0);
         }},
        {d, "CreateOffscreenPlainSurfaceEx", "Pool D3DPOOL_MANAGED", D3DERR_INVALIDCALL,
         "MS reference CreateOffscreenPlainSurface: D3DPOOL_MANAGED is not allowed",
         [](ExObjects& o) {
             IDirect3DSurface9* s = nullptr;
             return o.device->CreateOffscreenPlainSurfaceEx(8, 8, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &s, nullptr, 0);
         }},
        {d, "CreateDepthStencilSurfaceEx", "NULL ppSurface", D3DERR_INVALIDCALL, kBadPointer,
         [](ExObjects& o) {
             return o.device->CreateDepthStencilSurfaceEx(8, 8, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, 0, FALSE, nullptr,
                                                          nullptr, 0);
         }},
        {d, "CreateDepthStencilSurfaceEx", "Format D3DFMT_A8R8G8B8", D3DERR_INVALIDCALL,
         "MS reference CreateDepthStencilSurface: a depth stencil format",
         [](ExObjects& o) {
             IDirect3DSurface9* s = nullptr;
             return o.device->CreateDepthStencilSurfaceEx(8, 8, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, &s,
                                                          nullptr, 0);
         }},
        {d, "ComposeRects", "NULL pSrc", D3DERR_INVALIDCALL, kBadPointer,
         [](ExObjects& o) {
             return o.device->ComposeRects(nullptr, o.renderTarget.get(), nullptr, 1, nullptr, D3DCOMPOSERECTS_COPY,
                                           0, 0);
         }},
        {d, "ComposeRects", "NULL pSrcRectDescs", D3DERR_INVALIDCALL,
         "MS reference ComposeRects: pSrcRectDescs is a vertex buffer of D3DCOMPOSERECTDESC",
         [](ExObjects& o) {
             // Both surfaces D3DFMT_A1 (ComposeRects' one format), so only the descriptions are wrong.
             IDirect3DSurface9* s = nullptr;
             EXPECT_EQ(o.device->CreateOffscreenPlainSurface(64, 8, D3DFMT_A1, D3DPOOL_SYSTEMMEM, &s, nullptr),
                       D3D_OK);
             ComPtr<IDirect3DSurface9> src(s);
             EXPECT_EQ(o.device->CreateOffscreenPlainSurface(64, 8, D3DFMT_A1, D3DPOOL_SYSTEMMEM, &s, nullptr),
                       D3D_OK);
             ComPtr<IDirect3DSurface9> dst(s);
             return o.device->ComposeRects(src.get(), dst.get(), nullptr, 1, nullptr, D3DCOMPOSERECTS_COPY, 0, 0);
         }},
        {d, "SetConvolutionMonoKernel", "width 0", D3DERR_INVALIDCALL,
         "MS reference SetConvolutionMonoKernel: width and height 1 to D3DCONVOLUTIONMONO_MAXWIDTH/MAXHEIGHT",
         [](ExObjects& o) { return o.device->SetConvolutionMonoKernel(0, 1, nullptr, nullptr); }},
        {d, "SetConvolutionMonoKernel", "height 8 (past D3DCONVOLUTIONMONO_MAXHEIGHT 7)", D3DERR_INVALIDCALL,
         "as above",
         [](ExObjects& o) { return o.device->SetConvolutionMonoKernel(1, D3DCONVOLUTIONMONO_MAXHEIGHT + 1, nullptr, nullptr); }},
        {d, "ComposeRects", "Operation 0 (not a D3DCOMPOSERECTSOP)", D3DERR_INVALIDCALL,
         "MS reference D3DCOMPOSERECTSOP: COPY, OR, AND, NEG (1 to 4)",
         [](ExObjects& o) -> HRESULT {
             IDirect3DSurface9* s = nullptr;
             EXPECT_EQ(o.device->CreateOffscreenPlainSurface(64, 8, D3DFMT_A1, D3DPOOL_SYSTEMMEM, &s, nullptr),
                       D3D_OK);
             ComPtr<IDirect3DSurface9> src(s);
             EXPECT_EQ(o.device->CreateOffscreenPlainSurface(64, 8, D3DFMT_A1, D3DPOOL_SYSTEMMEM, &s, nullptr),
                       D3D_OK);
             ComPtr<IDirect3DSurface9> dst(s);
             IDirect3DVertexBuffer9* vb = nullptr;
             EXPECT_EQ(o.device->CreateVertexBuffer(64, 0, 0, D3DPOOL_DEFAULT, &vb, nullptr), D3D_OK);
             ComPtr<IDirect3DVertexBuffer9> descs(vb);
             EXPECT_EQ(o.device->CreateVertexBuffer(64, 0, 0, D3DPOOL_DEFAULT, &vb, nullptr), D3D_OK);
             ComPtr<IDirect3DVertexBuffer9> destinations(vb);
             return o.device->ComposeRects(src.get(), dst.get(), descs.get(), 1, destinations.get(),
                                           D3DCOMPOSERECTSOP(0), 0, 0);
         }},
        {"IDirect3DSwapChain9Ex", "GetLastPresentCount", "NULL pLastPresentCount", D3DERR_INVALIDCALL, kBadPointer,
         [](ExObjects& o) { return o.swapChain->GetLastPresentCount(nullptr); }},
        {"IDirect3DSwapChain9Ex", "GetPresentStats", "NULL pPresentationStatistics", D3DERR_INVALIDCALL,
         kBadPointer, [](ExObjects& o) { return o.swapChain->GetPresentStats(nullptr); }},
        {"IDirect3DSwapChain9Ex", "GetDisplayModeEx", "pMode->Size 0", D3DERR_INVALIDCALL,
         "MS reference D3DDISPLAYMODEEX: Size must be sizeof(D3DDISPLAYMODEEX)",
         [](ExObjects& o) {
             D3DDISPLAYMODEEX mode{};
             return o.swapChain->GetDisplayModeEx(&mode, nullptr);
         }},
    };
}

TEST(ApiMisuseTable, DeviceExAndSwapChainEx) {
    ExObjects o;
    ASSERT_NE(o.device, nullptr);
    for (const ExRow& row : DeviceExRows()) {
        SCOPED_TRACE(std::string(row.iface) + "::" + row.method + " (" + row.argument + "; " + row.rule + ")");
        EXPECT_EQ(row.call(o), row.expected);
    }
    INT priority = 99;
    EXPECT_EQ(o.device->GetGPUThreadPriority(&priority), D3D_OK);
    EXPECT_EQ(priority, 0);  // the failed sets changed nothing
    ExpectDeviceRenders(o.device.get());
}

// Reset with bad parameters leaves a (non-Ex) device "not reset" (MS
// reference Reset: "If a call to Reset fails, the device will be placed in
// the lost state"); a valid Reset makes it render again.
TEST(ApiMisuseTable, ResetWithBadParametersThenAValidReset) {
    device_test::DeviceFixture f(64, 48);
    struct ResetRow {
        const char* argument;
        const char* rule;
        std::function<HRESULT(IDirect3DDevice9*, HWND)> call;
    };
    const std::vector<ResetRow> rows = {
        {"NULL pPresentationParameters", kBadPointer,
         [](IDirect3DDevice9* d, HWND) { return d->Reset(nullptr); }},
        {"BackBufferCount 4", "MS reference D3DPRESENT_PARAMETERS: at most D3DPRESENT_BACK_BUFFERS_MAX",
         [](IDirect3DDevice9* d, HWND w) {
             D3DPRESENT_PARAMETERS pp = device_test::WindowedParams(w);
             pp.BackBufferCount = 4;
             return d->Reset(&pp);
         }},
        {"SwapEffect 0", "MS reference D3DSWAPEFFECT",
         [](IDirect3DDevice9* d, HWND w) {
             D3DPRESENT_PARAMETERS pp = device_test::WindowedParams(w);
             pp.SwapEffect = D3DSWAPEFFECT(0);
             return d->Reset(&pp);
         }},
        {"a D3DPOOL_DEFAULT render target still alive",
         "MS reference Reset: all D3DPOOL_DEFAULT resources must be released first",
         [](IDirect3DDevice9* d, HWND w) {
             IDirect3DSurface9* s = nullptr;
             EXPECT_EQ(d->CreateRenderTarget(8, 8, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, &s, nullptr),
                       D3D_OK);
             ComPtr<IDirect3DSurface9> held(s);
             D3DPRESENT_PARAMETERS pp = device_test::WindowedParams(w);
             return d->Reset(&pp);
         }},
    };
    for (const ResetRow& row : rows) {
        SCOPED_TRACE(std::string("IDirect3DDevice9::Reset (") + row.argument + "; " + row.rule + ")");
        EXPECT_EQ(row.call(f.device.get(), f.window.get()), D3DERR_INVALIDCALL);
        EXPECT_EQ(f.device->TestCooperativeLevel(), D3DERR_DEVICENOTRESET);
        EXPECT_EQ(f.ResetWindowed(), D3D_OK);
        ExpectDeviceRenders(f.device.get());
    }
}

}  // namespace
