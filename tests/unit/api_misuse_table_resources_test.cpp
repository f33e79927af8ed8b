// API misuse table (issue 10, point 1): resource creation and copies on
// IDirect3DDevice9, and the methods of the resources themselves (surfaces,
// 2D/cube/volume textures, volumes, vertex and index buffers). Each row
// calls one method with one invalid argument; after each group the device
// still clears and draws and the objects still work (misuse_table.h). The
// rules: docs/robustness.md, "API misuse table".
#include "misuse_table.h"

#include <climits>

namespace {

using namespace misuse;

constexpr const char* kInvalid = "MS reference: D3DERR_INVALIDCALL if a parameter is invalid";
constexpr const char* kSharedHandle = "docs/api-behaviour.md Device basics: shared handles are D3DERR_INVALIDCALL";

// Create* with a failure's out-pointer checked to be NULL.
template <typename T, typename Create>
HRESULT TryCreate(Create create) {
    T* object = reinterpret_cast<T*>(0x1);
    const HRESULT hr = create(&object);
    if (SUCCEEDED(hr)) {
        if (object) object->Release();
    } else {
        EXPECT_EQ(object, nullptr);
    }
    return hr;
}

HRESULT Texture(Objects& o, UINT w, UINT h, UINT levels, DWORD usage, D3DFORMAT format, D3DPOOL pool,
                HANDLE* shared = nullptr) {
    return TryCreate<IDirect3DTexture9>([&](IDirect3DTexture9** t) {
        return o.device->CreateTexture(w, h, levels, usage, format, pool, t, shared);
    });
}
HRESULT Cube(Objects& o, UINT edge, UINT levels, DWORD usage, D3DFORMAT format, D3DPOOL pool) {
    return TryCreate<IDirect3DCubeTexture9>([&](IDirect3DCubeTexture9** t) {
        return o.device->CreateCubeTexture(edge, levels, usage, format, pool, t, nullptr);
    });
}
HRESULT Volume(Objects& o, UINT w, UINT h, UINT d, UINT levels, DWORD usage, D3DFORMAT format, D3DPOOL pool) {
    return TryCreate<IDirect3DVolumeTexture9>([&](IDirect3DVolumeTexture9** t) {
        return o.device->CreateVolumeTexture(w, h, d, levels, usage, format, pool, t, nullptr);
    });
}

std::vector<Row> CreationRows() {
    const char* d = "IDirect3DDevice9";
    return {
        {d, "CreateTexture", "NULL ppTexture", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             return o.device->CreateTexture(8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, nullptr, nullptr);
         }},
        {d, "CreateTexture", "Width 0", D3DERR_INVALIDCALL, "MS reference CreateTexture: Width, Height >= 1",
         [](Objects& o) { return Texture(o, 0, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED); }},
        {d, "CreateTexture", "Width 65536 (past MaxTextureWidth)", D3DERR_INVALIDCALL,
         "docs/robustness.md Resource limits (the caps soft9 reports)",
         [](Objects& o) { return Texture(o, 65536, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED); }},
        {d, "CreateTexture", "Levels 5 for an 8x8 chain (4 levels)", D3DERR_INVALIDCALL,
         "MS reference CreateTexture: Levels at most the full chain",
         [](Objects& o) { return Texture(o, 8, 8, 5, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED); }},
        {d, "CreateTexture", "Format D3DFMT_UNKNOWN", D3DERR_INVALIDCALL, "MS reference D3DFORMAT / CheckDeviceFormat",
         [](Objects& o) { return Texture(o, 8, 8, 1, 0, D3DFMT_UNKNOWN, D3DPOOL_MANAGED); }},
        {d, "CreateTexture", "Format 0x12345678 (no such format)", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) { return Texture(o, 8, 8, 1, 0, D3DFORMAT(0x12345678), D3DPOOL_MANAGED); }},
        {d, "CreateTexture", "Pool 7 (no such pool)", D3DERR_INVALIDCALL, "MS reference D3DPOOL: 0 to 3",
         [](Objects& o) { return Texture(o, 8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL(7)); }},
        {d, "CreateTexture", "D3DUSAGE_RENDERTARGET in D3DPOOL_MANAGED", D3DERR_INVALIDCALL,
         "MS reference D3DUSAGE: render targets must be in D3DPOOL_DEFAULT",
         [](Objects& o) { return Texture(o, 8, 8, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED); }},
        {d, "CreateTexture", "D3DUSAGE_DYNAMIC in D3DPOOL_MANAGED", D3DERR_INVALIDCALL,
         "MS reference D3DUSAGE: D3DUSAGE_DYNAMIC cannot be used with D3DPOOL_MANAGED",
         [](Objects& o) { return Texture(o, 8, 8, 1, D3DUSAGE_DYNAMIC, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED); }},
        {d, "CreateTexture", "D3DUSAGE_DEPTHSTENCIL with D3DFMT_A8R8G8B8", D3DERR_INVALIDCALL,
         "MS reference CheckDeviceFormat: DEPTHSTENCIL usage needs a depth format",
         [](Objects& o) { return Texture(o, 8, 8, 1, D3DUSAGE_DEPTHSTENCIL, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT); }},
        {d, "CreateTexture", "D3DUSAGE_AUTOGENMIPMAP with Levels 2", D3DERR_INVALIDCALL,
         "MS reference Automatic Generation of Mipmaps: Levels must be 0 or 1",
         [](Objects& o) {
             return Texture(o, 8, 8, 2, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED);
         }},
        {d, "CreateTexture", "D3DUSAGE_RENDERTARGET with D3DFMT_DXT1", D3DERR_INVALIDCALL,
         "MS reference CheckDeviceFormat: DXT formats are no render targets",
         [](Objects& o) { return Texture(o, 8, 8, 1, D3DUSAGE_RENDERTARGET, D3DFMT_DXT1, D3DPOOL_DEFAULT); }},
        {d, "CreateTexture", "undefined usage bit 0x80000000", D3DERR_INVALIDCALL, "MS reference D3DUSAGE",
         [](Objects& o) { return Texture(o, 8, 8, 1, 0x80000000u, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED); }},
        {d, "CreateTexture", "non-NULL pSharedHandle", D3DERR_INVALIDCALL, kSharedHandle,
         [](Objects& o) {
             HANDLE shared = nullptr;
             return Texture(o, 8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &shared);
         }},
        {d, "CreateCubeTexture", "NULL ppCubeTexture", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             return o.device->CreateCubeTexture(8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, nullptr, nullptr);
         }},
        {d, "CreateCubeTexture", "EdgeLength 0", D3DERR_INVALIDCALL, kInvalid,
         [](Objects& o) { return Cube(o, 0, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED); }},
        {d, "CreateCubeTexture", "Levels 5 for edge 8", D3DERR_INVALIDCALL, "as CreateTexture",
         [](Objects& o) { return Cube(o, 8, 5, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED); }},
        {d, "CreateCubeTexture", "D3DUSAGE_RENDERTARGET in D3DPOOL_SYSTEMMEM", D3DERR_INVALIDCALL,
         "MS reference D3DUSAGE: render targets must be in D3DPOOL_DEFAULT",
         [](Objects& o) { return Cube(o, 8, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM); }},
        {d, "CreateVolumeTexture", "NULL ppVolumeTexture", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             return o.device->CreateVolumeTexture(8, 8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, nullptr,
                                                  nullptr);
         }},
        {d, "CreateVolumeTexture", "Depth 0", D3DERR_INVALIDCALL, kInvalid,
         [](Objects& o) { return Volume(o, 8, 8, 0, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED); }},
        {d, "CreateVolumeTexture", "Depth 4096 (past MaxVolumeExtent)", D3DERR_INVALIDCALL,
         "docs/robustness.md Resource limits",
         [](Objects& o) { return Volume(o, 8, 8, 4096, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED); }},
        {d, "CreateVolumeTexture", "D3DUSAGE_RENDERTARGET", D3DERR_INVALIDCALL,
         "MS reference CreateVolumeTexture: Usage 0 or D3DUSAGE_DYNAMIC (volumes are no render targets)",
         [](Objects& o) { return Volume(o, 8, 8, 8, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT); }},
        {d, "CreateVolumeTexture", "D3DFMT_D24S8", D3DERR_INVALIDCALL, "MS reference CheckDeviceFormat (VOLUMETEXTURE)",
         [](Objects& o) { return Volume(o, 8, 8, 8, 1, 0, D3DFMT_D24S8, D3DPOOL_MANAGED); }},
        {d, "CreateVertexBuffer", "NULL ppVertexBuffer", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->CreateVertexBuffer(64, 0, 0, D3DPOOL_MANAGED, nullptr, nullptr); }},
        {d, "CreateVertexBuffer", "Length 0", D3DERR_INVALIDCALL, "docs/api-behaviour.md Resources (Buffers)",
         [](Objects& o) {
             return TryCreate<IDirect3DVertexBuffer9>([&](IDirect3DVertexBuffer9** b) {
                 return o.device->CreateVertexBuffer(0, 0, 0, D3DPOOL_MANAGED, b, nullptr);
             });
         }},
        {d, "CreateVertexBuffer", "Pool D3DPOOL_SCRATCH", D3DERR_INVALIDCALL,
         "MS reference D3DPOOL: scratch is for textures and surfaces; docs/api-behaviour.md",
         [](Objects& o) {
             return TryCreate<IDirect3DVertexBuffer9>([&](IDirect3DVertexBuffer9** b) {
                 return o.device->CreateVertexBuffer(64, 0, 0, D3DPOOL_SCRATCH, b, nullptr);
             });
         }},
        {d, "CreateVertexBuffer", "FVF XYZ with Length 8 (less than one vertex)", D3DERR_INVALIDCALL,
         "MS reference CreateVertexBuffer: with an FVF, Length holds at least one vertex",
         [](Objects& o) {
             return TryCreate<IDirect3DVertexBuffer9>([&](IDirect3DVertexBuffer9** b) {
                 return o.device->CreateVertexBuffer(8, 0, D3DFVF_XYZ, D3DPOOL_MANAGED, b, nullptr);
             });
         }},
        {d, "CreateIndexBuffer", "NULL ppIndexBuffer", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             return o.device->CreateIndexBuffer(64, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED, nullptr, nullptr);
         }},
        {d, "CreateIndexBuffer", "Format D3DFMT_A8R8G8B8", D3DERR_INVALIDCALL,
         "MS reference CreateIndexBuffer: D3DFMT_INDEX16 or D3DFMT_INDEX32",
         [](Objects& o) {
             return TryCreate<IDirect3DIndexBuffer9>([&](IDirect3DIndexBuffer9** b) {
                 return o.device->CreateIndexBuffer(64, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, b, nullptr);
             });
         }},
        {d, "CreateIndexBuffer", "Length 0", D3DERR_INVALIDCALL, "docs/api-behaviour.md Resources (Buffers)",
         [](Objects& o) {
             return TryCreate<IDirect3DIndexBuffer9>([&](IDirect3DIndexBuffer9** b) {
                 return o.device->CreateIndexBuffer(0, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED, b, nullptr);
             });
         }},
        {d, "CreateRenderTarget", "NULL ppSurface", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             return o.device->CreateRenderTarget(8, 8, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, nullptr,
                                                 nullptr);
         }},
        {d, "CreateRenderTarget", "Format D3DFMT_D24S8", D3DERR_INVALIDCALL,
         "MS reference CreateRenderTarget: a render target format",
         [](Objects& o) {
             return TryCreate<IDirect3DSurface9>([&](IDirect3DSurface9** s) {
                 return o.device->CreateRenderTarget(8, 8, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, 0, FALSE, s, nullptr);
             });
         }},
        {d, "CreateRenderTarget", "MultiSample 17", D3DERR_INVALIDCALL, "MS reference D3DMULTISAMPLE_TYPE",
         [](Objects& o) {
             return TryCreate<IDirect3DSurface9>([&](IDirect3DSurface9** s) {
                 return o.device->CreateRenderTarget(8, 8, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_TYPE(17), 0, FALSE, s,
                                                     nullptr);
             });
         }},
        {d, "CreateRenderTarget", "MultisampleQuality 1000 (past the level count)", D3DERR_INVALIDCALL,
         "MS reference CreateRenderTarget: quality below CheckDeviceMultiSampleType's pQualityLevels",
         [](Objects& o) {
             return TryCreate<IDirect3DSurface9>([&](IDirect3DSurface9** s) {
                 return o.device->CreateRenderTarget(8, 8, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONMASKABLE, 1000, FALSE,
                                                     s, nullptr);
             });
         }},
        {d, "CreateRenderTarget", "Width 0", D3DERR_INVALIDCALL, kInvalid,
         [](Objects& o) {
             return TryCreate<IDirect3DSurface9>([&](IDirect3DSurface9** s) {
                 return o.device->CreateRenderTarget(0, 8, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, s, nullptr);
             });
         }},
        {d, "CreateDepthStencilSurface", "NULL ppSurface", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             return o.device->CreateDepthStencilSurface(8, 8, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, 0, FALSE, nullptr,
                                                        nullptr);
         }},
        {d, "CreateDepthStencilSurface", "Format D3DFMT_A8R8G8B8", D3DERR_INVALIDCALL,
         "MS reference CreateDepthStencilSurface: a depth stencil format",
         [](Objects& o) {
             return TryCreate<IDirect3DSurface9>([&](IDirect3DSurface9** s) {
                 return o.device->CreateDepthStencilSurface(8, 8, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, s,
                                                            nullptr);
             });
         }},
        {d, "CreateOffscreenPlainSurface", "NULL ppSurface", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             return o.device->CreateOffscreenPlainSurface(8, 8, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, nullptr, nullptr);
         }},
        {d, "CreateOffscreenPlainSurface", "Pool D3DPOOL_MANAGED", D3DERR_INVALIDCALL,
         "MS reference CreateOffscreenPlainSurface: D3DPOOL_MANAGED is not allowed",
         [](Objects& o) {
             return TryCreate<IDirect3DSurface9>([&](IDirect3DSurface9** s) {
                 return o.device->CreateOffscreenPlainSurface(8, 8, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, s, nullptr);
             });
         }},
        {d, "CreateOffscreenPlainSurface", "Height 0", D3DERR_INVALIDCALL, kInvalid,
         [](Objects& o) {
             return TryCreate<IDirect3DSurface9>([&](IDirect3DSurface9** s) {
                 return o.device->CreateOffscreenPlainSurface(8, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, s, nullptr);
             });
         }},
    };
}

TEST(ApiMisuseTable, ResourceCreation) {
    Objects o;
    RunRows(o, CreationRows());
}

std::vector<Row> CopyRows() {
    const char* d = "IDirect3DDevice9";
    return {
        {d, "UpdateSurface", "NULL pSourceSurface", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->UpdateSurface(nullptr, nullptr, o.renderTarget.get(), nullptr); }},
        {d, "UpdateSurface", "a D3DPOOL_DEFAULT source", D3DERR_INVALIDCALL,
         "MS reference UpdateSurface: the source is in D3DPOOL_SYSTEMMEM",
         [](Objects& o) { return o.device->UpdateSurface(o.renderTarget.get(), nullptr, o.renderTarget.get(), nullptr); }},
        {d, "UpdateSurface", "a D3DPOOL_SYSTEMMEM destination", D3DERR_INVALIDCALL,
         "MS reference UpdateSurface: the destination is in D3DPOOL_DEFAULT",
         [](Objects& o) { return o.device->UpdateSurface(o.plain.get(), nullptr, o.plain.get(), nullptr); }},
        {d, "UpdateSurface", "pSourceRect outside the source (right 65 > 64)", D3DERR_INVALIDCALL,
         "MS reference UpdateSurface: the rectangle lies in the source",
         [](Objects& o) {
             const RECT r = Rect(0, 0, 65, 8);
             return o.device->UpdateSurface(o.plain.get(), &r, o.renderTarget.get(), nullptr);
         }},
        {d, "UpdateSurface", "pDestPoint so the copy runs past the destination", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) {
             const RECT r = Rect(0, 0, 8, 8);
             const POINT p = {60, 0};
             return o.device->UpdateSurface(o.plain.get(), &r, o.renderTarget.get(), &p);
         }},
        {d, "UpdateSurface", "mismatched formats (X8R8G8B8 into A8R8G8B8)", D3DERR_INVALIDCALL,
         "MS reference UpdateSurface: both surfaces have the same format",
         [](Objects& o) {
             IDirect3DSurface9* s = nullptr;
             EXPECT_EQ(o.device->CreateOffscreenPlainSurface(8, 8, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &s, nullptr),
                       D3D_OK);
             ComPtr<IDirect3DSurface9> source(s);
             return o.device->UpdateSurface(source.get(), nullptr, o.renderTarget.get(), nullptr);
         }},
        {d, "UpdateTexture", "NULL pSourceTexture", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->UpdateTexture(nullptr, o.defaultTexture.get()); }},
        {d, "UpdateTexture", "a D3DPOOL_MANAGED source", D3DERR_INVALIDCALL,
         "MS reference UpdateTexture: the source is in D3DPOOL_SYSTEMMEM, the destination in D3DPOOL_DEFAULT",
         [](Objects& o) { return o.device->UpdateTexture(o.texture.get(), o.defaultTexture.get()); }},
        {d, "UpdateTexture", "a cube destination for a 2D source", D3DERR_INVALIDCALL,
         "MS reference UpdateTexture: both textures of the same type",
         [](Objects& o) { return o.device->UpdateTexture(o.systemTexture.get(), o.cube.get()); }},
        {d, "UpdateTexture", "a 32x32 source into a 64x64 destination", D3DERR_INVALIDCALL,
         "MS reference UpdateTexture: the destination's top level matches a source level",
         [](Objects& o) {
             IDirect3DTexture9* t = nullptr;
             EXPECT_EQ(o.device->CreateTexture(32, 32, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &t, nullptr), D3D_OK);
             ComPtr<IDirect3DTexture9> big(t);
             EXPECT_EQ(o.device->CreateTexture(64, 64, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &t, nullptr), D3D_OK);
             ComPtr<IDirect3DTexture9> bigger(t);
             return o.device->UpdateTexture(big.get(), bigger.get());
         }},
        {d, "UpdateTexture", "mismatched formats (X8R8G8B8 into A8R8G8B8)", D3DERR_INVALIDCALL,
         "MS reference UpdateTexture: both textures of the same format",
         [](Objects& o) {
             IDirect3DTexture9* t = nullptr;
             EXPECT_EQ(o.device->CreateTexture(16, 16, 2, 0, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &t, nullptr), D3D_OK);
             ComPtr<IDirect3DTexture9> source(t);
             return o.device->UpdateTexture(source.get(), o.defaultTexture.get());
         }},
        {d, "GetRenderTargetData", "NULL pDestSurface", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetRenderTargetData(o.renderTarget.get(), nullptr); }},
        {d, "GetRenderTargetData", "a D3DPOOL_DEFAULT destination", D3DERR_INVALIDCALL,
         "MS reference GetRenderTargetData: the destination is in D3DPOOL_SYSTEMMEM",
         [](Objects& o) { return o.device->GetRenderTargetData(o.renderTarget.get(), o.renderTarget.get()); }},
        {d, "GetRenderTargetData", "a destination of another size", D3DERR_INVALIDCALL,
         "MS reference GetRenderTargetData: same size and format",
         [](Objects& o) {
             IDirect3DSurface9* s = nullptr;
             EXPECT_EQ(o.device->CreateOffscreenPlainSurface(32, 48, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &s, nullptr),
                       D3D_OK);
             ComPtr<IDirect3DSurface9> small(s);
             return o.device->GetRenderTargetData(o.renderTarget.get(), small.get());
         }},
        {d, "GetRenderTargetData", "a multisampled render target", D3DERR_INVALIDCALL,
         "MS reference GetRenderTargetData: the source cannot be multisampled (resolve it with StretchRect)",
         [](Objects& o) -> HRESULT {
             IDirect3DSurface9* s = nullptr;
             EXPECT_EQ(o.device->CreateRenderTarget(64, 48, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_4_SAMPLES, 0, FALSE, &s,
                                                    nullptr),
                       D3D_OK);
             ComPtr<IDirect3DSurface9> multisampled(s);
             return o.device->GetRenderTargetData(multisampled.get(), o.plain.get());
         }},
        {d, "GetRenderTargetData", "a source that is no render target", D3DERR_INVALIDCALL,
         "MS reference GetRenderTargetData: the source is a render target",
         [](Objects& o) { return o.device->GetRenderTargetData(o.plain.get(), o.plain.get()); }},
        {d, "StretchRect", "NULL pSourceSurface", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             return o.device->StretchRect(nullptr, nullptr, o.renderTarget.get(), nullptr, D3DTEXF_NONE);
         }},
        {d, "StretchRect", "pSourceRect outside the source", D3DERR_INVALIDCALL,
         "MS reference StretchRect: rectangles lie inside their surfaces",
         [](Objects& o) -> HRESULT {
             IDirect3DSurface9* bb = nullptr;
             EXPECT_EQ(o.device->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
             ComPtr<IDirect3DSurface9> backBuffer(bb);
             const RECT r = Rect(-1, 0, 8, 8);
             return o.device->StretchRect(o.renderTarget.get(), &r, backBuffer.get(), nullptr, D3DTEXF_NONE);
         }},
        {d, "StretchRect", "pDestRect outside the destination", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) -> HRESULT {
             IDirect3DSurface9* bb = nullptr;
             EXPECT_EQ(o.device->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
             ComPtr<IDirect3DSurface9> backBuffer(bb);
             const RECT r = Rect(0, 40, 8, 49);
             return o.device->StretchRect(o.renderTarget.get(), nullptr, backBuffer.get(), &r, D3DTEXF_NONE);
         }},
        {d, "StretchRect", "an empty pSourceRect (left == right)", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) -> HRESULT {
             IDirect3DSurface9* bb = nullptr;
             EXPECT_EQ(o.device->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
             ComPtr<IDirect3DSurface9> backBuffer(bb);
             const RECT r = Rect(4, 0, 4, 8);
             return o.device->StretchRect(o.renderTarget.get(), &r, backBuffer.get(), nullptr, D3DTEXF_NONE);
         }},
        {d, "StretchRect", "a D3DPOOL_SYSTEMMEM source", D3DERR_INVALIDCALL,
         "MS reference StretchRect: both surfaces in D3DPOOL_DEFAULT",
         [](Objects& o) {
             return o.device->StretchRect(o.plain.get(), nullptr, o.renderTarget.get(), nullptr, D3DTEXF_NONE);
         }},
        {d, "StretchRect", "Filter D3DTEXF_ANISOTROPIC", D3DERR_INVALIDCALL,
         "MS reference StretchRect: Filter is NONE, POINT or LINEAR",
         [](Objects& o) -> HRESULT {
             IDirect3DSurface9* bb = nullptr;
             EXPECT_EQ(o.device->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
             ComPtr<IDirect3DSurface9> backBuffer(bb);
             return o.device->StretchRect(o.renderTarget.get(), nullptr, backBuffer.get(), nullptr,
                                          D3DTEXF_ANISOTROPIC);
         }},
        {d, "StretchRect", "overlapping rectangles on one surface", D3DERR_INVALIDCALL,
         "MS reference StretchRect: source and destination may not overlap on one surface; docs/api-behaviour.md",
         [](Objects& o) {
             const RECT a = Rect(0, 0, 16, 16);
             const RECT b = Rect(8, 8, 24, 24);
             return o.device->StretchRect(o.renderTarget.get(), &a, o.renderTarget.get(), &b, D3DTEXF_NONE);
         }},
        {d, "ColorFill", "NULL pSurface", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->ColorFill(nullptr, nullptr, 0); }},
        {d, "ColorFill", "pRect outside the surface", D3DERR_INVALIDCALL,
         "docs/api-behaviour.md Resources (Copies: ColorFill refuses rects outside the surface)",
         [](Objects& o) {
             const RECT r = Rect(60, 40, 65, 48);
             return o.device->ColorFill(o.renderTarget.get(), &r, 0);
         }},
        {d, "ColorFill", "an inverted pRect", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) {
             const RECT r = Rect(8, 8, 4, 4);
             return o.device->ColorFill(o.renderTarget.get(), &r, 0);
         }},
        {d, "ColorFill", "a D3DPOOL_SYSTEMMEM surface", D3DERR_INVALIDCALL,
         "MS reference ColorFill: the surface is in D3DPOOL_DEFAULT",
         [](Objects& o) { return o.device->ColorFill(o.plain.get(), nullptr, 0); }},
    };
}

TEST(ApiMisuseTable, Copies) {
    Objects o;
    RunRows(o, CopyRows());
}

const GUID kTestGuid = {0x6b1e3c52, 0x1f0a, 0x4c3d, {0x9a, 0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x77}};
const GUID kUnsetGuid = {0x6b1e3c53, 0x1f0a, 0x4c3d, {0x9a, 0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x78}};

// The IDirect3DResource9 rows, once for each kind of resource.
void AddResourceRows(std::vector<Row>& rows, const char* iface,
                     std::function<IDirect3DResource9*(Objects&)> resource) {
    rows.push_back({iface, "GetDevice", "NULL ppDevice", D3DERR_INVALIDCALL, kBadPointer,
                    [resource](Objects& o) { return resource(o)->GetDevice(nullptr); }});
    rows.push_back({iface, "SetPrivateData", "NULL pData with SizeOfData 4", D3DERR_INVALIDCALL, kBadPointer,
                    [resource](Objects& o) { return resource(o)->SetPrivateData(kTestGuid, nullptr, 4, 0); }});
    rows.push_back({iface, "SetPrivateData", "D3DSPD_IUNKNOWN with SizeOfData 3", D3DERR_INVALIDCALL,
                    "MS reference SetPrivateData: with D3DSPD_IUNKNOWN SizeOfData is sizeof(IUnknown*)",
                    [resource](Objects& o) {
                        IUnknown* unknown = o.device;
                        return resource(o)->SetPrivateData(kTestGuid, &unknown, 3, D3DSPD_IUNKNOWN);
                    }});
    rows.push_back({iface, "GetPrivateData", "a GUID never set", D3DERR_NOTFOUND,
                    "MS reference GetPrivateData: D3DERR_NOTFOUND",
                    [resource](Objects& o) {
                        DWORD data = 0, size = sizeof data;
                        return resource(o)->GetPrivateData(kUnsetGuid, &data, &size);
                    }});
    rows.push_back({iface, "GetPrivateData", "a buffer too small (size written back)", D3DERR_MOREDATA,
                    "MS reference GetPrivateData: D3DERR_MOREDATA, *pSizeOfData set to the size needed",
                    [resource](Objects& o) -> HRESULT {
                        const DWORD value[2] = {1, 2};
                        EXPECT_EQ(resource(o)->SetPrivateData(kTestGuid, value, sizeof value, 0), D3D_OK);
                        DWORD data = 0, size = sizeof data;
                        const HRESULT hr = resource(o)->GetPrivateData(kTestGuid, &data, &size);
                        EXPECT_EQ(size, DWORD(sizeof value));
                        return hr;
                    }});
    rows.push_back({iface, "GetPrivateData", "NULL pSizeOfData", D3DERR_INVALIDCALL, kBadPointer,
                    [resource](Objects& o) {
                        DWORD data = 0;
                        return resource(o)->GetPrivateData(kTestGuid, &data, nullptr);
                    }});
    rows.push_back({iface, "FreePrivateData", "a GUID never set", D3DERR_NOTFOUND,
                    "MS reference FreePrivateData: D3DERR_NOTFOUND",
                    [resource](Objects& o) { return resource(o)->FreePrivateData(kUnsetGuid); }});
}

std::vector<Row> ResourceRows() {
    std::vector<Row> rows;
    AddResourceRows(rows, "IDirect3DTexture9", [](Objects& o) { return o.texture.get(); });
    AddResourceRows(rows, "IDirect3DCubeTexture9", [](Objects& o) { return o.cube.get(); });
    AddResourceRows(rows, "IDirect3DVolumeTexture9", [](Objects& o) { return o.volumeTexture.get(); });
    AddResourceRows(rows, "IDirect3DSurface9", [](Objects& o) { return o.plain.get(); });
    AddResourceRows(rows, "IDirect3DVertexBuffer9", [](Objects& o) { return o.vertices.get(); });
    AddResourceRows(rows, "IDirect3DIndexBuffer9", [](Objects& o) { return o.indices.get(); });
    return rows;
}

TEST(ApiMisuseTable, ResourcePrivateDataAndDevice) {
    Objects o;
    RunRows(o, ResourceRows());
}

std::vector<Row> TextureRows() {
    const char* t = "IDirect3DTexture9";
    const char* c = "IDirect3DCubeTexture9";
    const char* v = "IDirect3DVolumeTexture9";
    const D3DCUBEMAP_FACES badFace = D3DCUBEMAP_FACES(6);
    return {
        {t, "GetLevelDesc", "Level 2 (2 levels)", D3DERR_INVALIDCALL, "MS reference GetLevelDesc: Level below GetLevelCount",
         [](Objects& o) {
             D3DSURFACE_DESC desc;
             return o.texture->GetLevelDesc(2, &desc);
         }},
        {t, "GetLevelDesc", "NULL pDesc", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.texture->GetLevelDesc(0, nullptr); }},
        {t, "GetSurfaceLevel", "Level UINT_MAX", D3DERR_INVALIDCALL, "as GetLevelDesc",
         [](Objects& o) {
             IDirect3DSurface9* s = reinterpret_cast<IDirect3DSurface9*>(0x1);
             const HRESULT hr = o.texture->GetSurfaceLevel(UINT_MAX, &s);
             EXPECT_EQ(s, nullptr);
             return hr;
         }},
        {t, "GetSurfaceLevel", "NULL ppSurfaceLevel", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.texture->GetSurfaceLevel(0, nullptr); }},
        {t, "LockRect", "Level 2", D3DERR_INVALIDCALL, "as GetLevelDesc",
         [](Objects& o) {
             D3DLOCKED_RECT locked;
             return o.texture->LockRect(2, &locked, nullptr, 0);
         }},
        {t, "LockRect", "NULL pLockedRect", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.texture->LockRect(0, nullptr, nullptr, 0); }},
        {t, "LockRect", "pRect outside level 1 (8x8)", D3DERR_INVALIDCALL,
         "MS reference LockRect: the rectangle lies in the level",
         [](Objects& o) {
             D3DLOCKED_RECT locked;
             const RECT r = Rect(0, 0, 9, 8);
             return o.texture->LockRect(1, &locked, &r, 0);
         }},
        {t, "LockRect", "an inverted pRect", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) {
             D3DLOCKED_RECT locked;
             const RECT r = Rect(4, 4, 2, 2);
             return o.texture->LockRect(0, &locked, &r, 0);
         }},
        {t, "LockRect", "a level already locked", D3DERR_INVALIDCALL,
         "MS reference LockRect: a locked surface cannot be locked again",
         [](Objects& o) -> HRESULT {
             D3DLOCKED_RECT locked;
             EXPECT_EQ(o.texture->LockRect(0, &locked, nullptr, 0), D3D_OK);
             const HRESULT hr = o.texture->LockRect(0, &locked, nullptr, 0);
             EXPECT_EQ(o.texture->UnlockRect(0), D3D_OK);
             return hr;
         }},
        {t, "UnlockRect", "Level 2", D3DERR_INVALIDCALL, "as GetLevelDesc",
         [](Objects& o) { return o.texture->UnlockRect(2); }},
        {t, "UnlockRect", "a level not locked", D3DERR_INVALIDCALL, "MS reference UnlockRect: D3DERR_INVALIDCALL",
         [](Objects& o) { return o.texture->UnlockRect(1); }},
        {t, "SetAutoGenFilterType", "D3DTEXF_NONE on an AUTOGENMIPMAP texture", D3DERR_INVALIDCALL,
         "MS reference SetAutoGenFilterType: D3DERR_INVALIDCALL for D3DTEXF_NONE",
         [](Objects& o) -> HRESULT {
             IDirect3DTexture9* raw = nullptr;
             EXPECT_EQ(o.device->CreateTexture(16, 16, 0, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED,
                                               &raw, nullptr),
                       D3D_OK);
             ComPtr<IDirect3DTexture9> autogen(raw);
             const HRESULT hr = autogen->SetAutoGenFilterType(D3DTEXF_NONE);
             EXPECT_EQ(autogen->GetAutoGenFilterType(), D3DTEXF_LINEAR);  // unchanged default
             return hr;
         }},
        {t, "SetAutoGenFilterType", "D3DTEXF_NONE without AUTOGENMIPMAP: no effect, no failure", D3D_OK,
         "MS reference SetAutoGenFilterType: no effect and no failure without D3DUSAGE_AUTOGENMIPMAP; Wine: "
         "D3DERR_INVALIDCALL",
         [](Objects& o) { return o.texture->SetAutoGenFilterType(D3DTEXF_NONE); }},
        {t, "SetLOD", "LODNew 100 (past the chain; clamped, returns the old LOD 0)", D3D_OK,
         "MS reference SetLOD: a LOD past the chain is clamped; returns the previous LOD",
         [](Objects& o) -> HRESULT {
             const DWORD previous = o.texture->SetLOD(100);
             const DWORD now = o.texture->SetLOD(0);
             EXPECT_EQ(now, 1u);  // clamped to the last level
             return HRESULT(previous);
         }},
        {t, "AddDirtyRect", "a rect outside the texture", D3DERR_INVALIDCALL,
         "MS reference AddDirtyRect: D3DERR_INVALIDCALL (the rectangle lies in the top level)",
         [](Objects& o) {
             const RECT r = Rect(0, 0, 17, 16);
             return o.systemTexture->AddDirtyRect(&r);
         }},
        {t, "SetPriority", "a D3DPOOL_DEFAULT texture (returns 0: only managed resources have one)", D3D_OK,
         "MS reference SetPriority: non-managed resources return 0",
         [](Objects& o) -> HRESULT {
             const DWORD previous = o.defaultTexture->SetPriority(5);
             EXPECT_EQ(o.defaultTexture->GetPriority(), 0u);
             return HRESULT(previous);
         }},
        {t, "SetLOD", "a D3DPOOL_DEFAULT texture (returns 0, no effect)", D3D_OK,
         "MS reference SetLOD: only managed textures have a LOD",
         [](Objects& o) -> HRESULT {
             const DWORD previous = o.defaultTexture->SetLOD(1);
             EXPECT_EQ(o.defaultTexture->GetLOD(), 0u);
             return HRESULT(previous);
         }},
        {c, "GetLevelDesc", "Level 1 (1 level)", D3DERR_INVALIDCALL, "as IDirect3DTexture9::GetLevelDesc",
         [](Objects& o) {
             D3DSURFACE_DESC desc;
             return o.cube->GetLevelDesc(1, &desc);
         }},
        {c, "GetLevelDesc", "NULL pDesc", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.cube->GetLevelDesc(0, nullptr); }},
        {c, "GetCubeMapSurface", "FaceType 6", D3DERR_INVALIDCALL, "MS reference D3DCUBEMAP_FACES: 0 to 5",
         [badFace](Objects& o) {
             IDirect3DSurface9* s = nullptr;
             return o.cube->GetCubeMapSurface(badFace, 0, &s);
         }},
        {c, "GetCubeMapSurface", "Level 1", D3DERR_INVALIDCALL, "as GetLevelDesc",
         [](Objects& o) {
             IDirect3DSurface9* s = nullptr;
             return o.cube->GetCubeMapSurface(D3DCUBEMAP_FACE_POSITIVE_X, 1, &s);
         }},
        {c, "GetCubeMapSurface", "NULL ppCubeMapSurface", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.cube->GetCubeMapSurface(D3DCUBEMAP_FACE_POSITIVE_X, 0, nullptr); }},
        {c, "LockRect", "FaceType 6", D3DERR_INVALIDCALL, "MS reference D3DCUBEMAP_FACES",
         [badFace](Objects& o) {
             D3DLOCKED_RECT locked;
             return o.cube->LockRect(badFace, 0, &locked, nullptr, 0);
         }},
        {c, "LockRect", "NULL pLockedRect", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.cube->LockRect(D3DCUBEMAP_FACE_POSITIVE_Y, 0, nullptr, nullptr, 0); }},
        {c, "LockRect", "pRect outside the face", D3DERR_INVALIDCALL, "MS reference LockRect",
         [](Objects& o) {
             D3DLOCKED_RECT locked;
             const RECT r = Rect(0, 0, 8, 9);
             return o.cube->LockRect(D3DCUBEMAP_FACE_POSITIVE_Y, 0, &locked, &r, 0);
         }},
        {c, "UnlockRect", "FaceType 6", D3DERR_INVALIDCALL, "MS reference D3DCUBEMAP_FACES",
         [badFace](Objects& o) { return o.cube->UnlockRect(badFace, 0); }},
        {c, "UnlockRect", "a face not locked", D3DERR_INVALIDCALL, "MS reference UnlockRect",
         [](Objects& o) { return o.cube->UnlockRect(D3DCUBEMAP_FACE_NEGATIVE_X, 0); }},
        {c, "AddDirtyRect", "FaceType 6", D3DERR_INVALIDCALL, "MS reference D3DCUBEMAP_FACES",
         [badFace](Objects& o) { return o.cube->AddDirtyRect(badFace, nullptr); }},
        {v, "GetLevelDesc", "Level 1", D3DERR_INVALIDCALL, "as IDirect3DTexture9::GetLevelDesc",
         [](Objects& o) {
             D3DVOLUME_DESC desc;
             return o.volumeTexture->GetLevelDesc(1, &desc);
         }},
        {v, "GetLevelDesc", "NULL pDesc", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.volumeTexture->GetLevelDesc(0, nullptr); }},
        {v, "GetVolumeLevel", "Level 1", D3DERR_INVALIDCALL, "as GetLevelDesc",
         [](Objects& o) {
             IDirect3DVolume9* vol = nullptr;
             return o.volumeTexture->GetVolumeLevel(1, &vol);
         }},
        {v, "GetVolumeLevel", "NULL ppVolumeLevel", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.volumeTexture->GetVolumeLevel(0, nullptr); }},
        {v, "LockBox", "Level 1", D3DERR_INVALIDCALL, "as GetLevelDesc",
         [](Objects& o) {
             D3DLOCKED_BOX box;
             return o.volumeTexture->LockBox(1, &box, nullptr, 0);
         }},
        {v, "LockBox", "NULL pLockedVolume", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.volumeTexture->LockBox(0, nullptr, nullptr, 0); }},
        {v, "LockBox", "Back 5 past Depth 4", D3DERR_INVALIDCALL, "MS reference LockBox: the box lies in the volume",
         [](Objects& o) {
             D3DLOCKED_BOX box;
             const D3DBOX b = {0, 0, 8, 8, 0, 5};
             return o.volumeTexture->LockBox(0, &box, &b, 0);
         }},
        {v, "LockBox", "Front == Back (empty box)", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) {
             D3DLOCKED_BOX box;
             const D3DBOX b = {0, 0, 8, 8, 2, 2};
             return o.volumeTexture->LockBox(0, &box, &b, 0);
         }},
        {v, "UnlockBox", "Level 1", D3DERR_INVALIDCALL, "as GetLevelDesc",
         [](Objects& o) { return o.volumeTexture->UnlockBox(1); }},
        {v, "AddDirtyBox", "a box outside the volume (Back 5 > Depth 4)", D3DERR_INVALIDCALL,
         "MS reference AddDirtyBox: D3DERR_INVALIDCALL",
         [](Objects& o) {
             const D3DBOX b = {0, 0, 8, 8, 0, 5};
             return o.volumeTexture->AddDirtyBox(&b);
         }},
        {v, "UnlockBox", "a level not locked", D3DERR_INVALIDCALL, "MS reference UnlockBox",
         [](Objects& o) { return o.volumeTexture->UnlockBox(0); }},
    };
}

TEST(ApiMisuseTable, Textures) {
    Objects o;
    RunRows(o, TextureRows());
}

std::vector<Row> SurfaceVolumeBufferRows() {
    const char* s = "IDirect3DSurface9";
    const char* vol = "IDirect3DVolume9";
    const char* vb = "IDirect3DVertexBuffer9";
    const char* ib = "IDirect3DIndexBuffer9";
    return {
        {s, "GetContainer", "NULL ppContainer", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.level->GetContainer(IID_IDirect3DTexture9, nullptr); }},
        {s, "GetContainer", "IID_IDirect3DCubeTexture9 for a 2D level", E_NOINTERFACE,
         "MS reference GetContainer: the container's QueryInterface answers (E_NOINTERFACE)",
         [](Objects& o) {
             void* container = reinterpret_cast<void*>(0x1);
             const HRESULT hr = o.level->GetContainer(IID_IDirect3DCubeTexture9, &container);
             EXPECT_EQ(container, nullptr);
             return hr;
         }},
        {s, "GetDesc", "NULL pDesc", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.plain->GetDesc(nullptr); }},
        {s, "LockRect", "NULL pLockedRect", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.plain->LockRect(nullptr, nullptr, 0); }},
        {s, "LockRect", "pRect outside the surface (bottom 49 > 48)", D3DERR_INVALIDCALL,
         "MS reference LockRect: the rectangle lies in the surface",
         [](Objects& o) {
             D3DLOCKED_RECT locked;
             const RECT r = Rect(0, 40, 8, 49);
             return o.plain->LockRect(&locked, &r, 0);
         }},
        {s, "LockRect", "negative pRect", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) {
             D3DLOCKED_RECT locked;
             const RECT r = Rect(-4, 0, 8, 8);
             return o.plain->LockRect(&locked, &r, 0);
         }},
        {s, "LockRect", "locked twice", D3DERR_INVALIDCALL, "MS reference LockRect",
         [](Objects& o) -> HRESULT {
             D3DLOCKED_RECT locked;
             EXPECT_EQ(o.plain->LockRect(&locked, nullptr, 0), D3D_OK);
             const HRESULT hr = o.plain->LockRect(&locked, nullptr, 0);
             EXPECT_EQ(o.plain->UnlockRect(), D3D_OK);
             return hr;
         }},
        {s, "LockRect", "a non-lockable render target", D3DERR_INVALIDCALL,
         "MS reference CreateRenderTarget: Lockable FALSE surfaces cannot be locked",
         [](Objects& o) -> HRESULT {
             IDirect3DSurface9* rt = nullptr;
             EXPECT_EQ(o.device->CreateRenderTarget(8, 8, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, &rt,
                                                    nullptr),
                       D3D_OK);
             ComPtr<IDirect3DSurface9> target(rt);
             D3DLOCKED_RECT locked;
             return target->LockRect(&locked, nullptr, 0);
         }},
        {s, "UnlockRect", "not locked", D3DERR_INVALIDCALL, "MS reference UnlockRect",
         [](Objects& o) { return o.plain->UnlockRect(); }},
        {s, "GetDC", "NULL phdc", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.plain->GetDC(nullptr); }},
        {s, "ReleaseDC", "a DC never got", D3DERR_INVALIDCALL, "MS reference ReleaseDC; docs/api-behaviour.md (no GDI)",
         [](Objects& o) { return o.plain->ReleaseDC(nullptr); }},
        {vol, "GetDevice", "NULL ppDevice", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.volume->GetDevice(nullptr); }},
        {vol, "SetPrivateData", "NULL pData with SizeOfData 4", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.volume->SetPrivateData(kTestGuid, nullptr, 4, 0); }},
        {vol, "GetPrivateData", "a GUID never set", D3DERR_NOTFOUND, "MS reference GetPrivateData",
         [](Objects& o) {
             DWORD data, size = sizeof data;
             return o.volume->GetPrivateData(kUnsetGuid, &data, &size);
         }},
        {vol, "FreePrivateData", "a GUID never set", D3DERR_NOTFOUND, "MS reference FreePrivateData",
         [](Objects& o) { return o.volume->FreePrivateData(kUnsetGuid); }},
        {vol, "GetContainer", "NULL ppContainer", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.volume->GetContainer(IID_IDirect3DVolumeTexture9, nullptr); }},
        {vol, "GetContainer", "IID_IDirect3DTexture9", E_NOINTERFACE, "MS reference GetContainer",
         [](Objects& o) {
             void* container = nullptr;
             return o.volume->GetContainer(IID_IDirect3DTexture9, &container);
         }},
        {vol, "GetDesc", "NULL pDesc", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.volume->GetDesc(nullptr); }},
        {vol, "LockBox", "NULL pLockedVolume", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.volume->LockBox(nullptr, nullptr, 0); }},
        {vol, "LockBox", "Right 9 past Width 8", D3DERR_INVALIDCALL, "MS reference LockBox",
         [](Objects& o) {
             D3DLOCKED_BOX box;
             const D3DBOX b = {0, 0, 9, 8, 0, 4};
             return o.volume->LockBox(&box, &b, 0);
         }},
        {vol, "UnlockBox", "not locked", D3DERR_INVALIDCALL, "MS reference UnlockBox",
         [](Objects& o) { return o.volume->UnlockBox(); }},
        {vb, "Lock", "NULL ppbData", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.vertices->Lock(0, 0, nullptr, 0); }},
        {vb, "Lock", "OffsetToLock past the end: succeeds, the pointer clamped to the end", D3D_OK,
         "docs/api-behaviour.md Resources (Buffers): lock ranges are not validated, as on Windows",
         [](Objects& o) -> HRESULT {
             void* data = nullptr;
             const HRESULT hr = o.vertices->Lock(1000, 16, &data, 0);
             if (SUCCEEDED(hr)) {
                 EXPECT_EQ(o.vertices->Unlock(), D3D_OK);
             }
             return hr;
         }},
        {vb, "Unlock", "not locked", D3DERR_INVALIDCALL,
         "docs/api-behaviour.md Resources (Buffers: Unlock without a lock); Wine: D3D_OK",
         [](Objects& o) { return o.vertices->Unlock(); }},
        {vb, "GetDesc", "NULL pDesc", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.vertices->GetDesc(nullptr); }},
        {ib, "Lock", "NULL ppbData", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.indices->Lock(0, 0, nullptr, 0); }},
        {ib, "Unlock", "not locked", D3DERR_INVALIDCALL, "docs/api-behaviour.md Resources (Buffers)",
         [](Objects& o) { return o.indices->Unlock(); }},
        {ib, "GetDesc", "NULL pDesc", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.indices->GetDesc(nullptr); }},
    };
}

TEST(ApiMisuseTable, SurfacesVolumesBuffers) {
    Objects o;
    RunRows(o, SurfaceVolumeBufferRows());
}

}  // namespace

namespace {

// Rectangles and points at the ends of LONG: widths (right - left) and
// ends (point + width) that overflow 32 bits must not wrap into a rectangle
// that passes the checks. Each call is D3DERR_INVALIDCALL (MS reference:
// the rectangle lies inside its surface) except where the method clips
// (Clear's rects, the scissor rect, windowed Present's rects: D3D_OK,
// nothing outside drawn).
constexpr LONG kMin = LONG(0x80000000);
constexpr LONG kMax = LONG(0x7FFFFFFF);

std::vector<RECT> ExtremeRects() {
    return {Rect(kMin, 0, kMax, 8), Rect(0, kMin, 8, kMax), Rect(kMax, 0, kMin, 8), Rect(kMax - 1, 0, kMax, 8),
            Rect(-1, -1, 1, 1),     Rect(kMin, kMin, kMin + 8, kMin + 8), Rect(60, 40, kMax, kMax)};
}

TEST(ApiMisuseTable, ExtremeRectanglesAndPoints) {
    Objects o;
    IDirect3DSurface9* bb = nullptr;
    ASSERT_EQ(o.device->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
    ComPtr<IDirect3DSurface9> backBuffer(bb);
    for (const RECT& r : ExtremeRects()) {
        SCOPED_TRACE(testing::Message() << "rect " << r.left << "," << r.top << "," << r.right << "," << r.bottom);
        D3DLOCKED_RECT locked;
        EXPECT_EQ(o.plain->LockRect(&locked, &r, 0), D3DERR_INVALIDCALL);
        EXPECT_EQ(o.texture->LockRect(0, &locked, &r, 0), D3DERR_INVALIDCALL);
        EXPECT_EQ(o.cube->LockRect(D3DCUBEMAP_FACE_POSITIVE_X, 0, &locked, &r, 0), D3DERR_INVALIDCALL);
        EXPECT_EQ(o.device->UpdateSurface(o.plain.get(), &r, o.renderTarget.get(), nullptr), D3DERR_INVALIDCALL);
        EXPECT_EQ(o.device->StretchRect(o.renderTarget.get(), &r, backBuffer.get(), nullptr, D3DTEXF_NONE),
                  D3DERR_INVALIDCALL);
        EXPECT_EQ(o.device->StretchRect(o.renderTarget.get(), nullptr, backBuffer.get(), &r, D3DTEXF_LINEAR),
                  D3DERR_INVALIDCALL);
        EXPECT_EQ(o.device->ColorFill(o.renderTarget.get(), &r, 0xFFFFFFFF), D3DERR_INVALIDCALL);
        EXPECT_EQ(o.systemTexture->AddDirtyRect(&r), D3DERR_INVALIDCALL);
        EXPECT_EQ(o.cube->AddDirtyRect(D3DCUBEMAP_FACE_POSITIVE_X, &r), D3DERR_INVALIDCALL);
        // Clipping methods: accepted, clipped to the target.
        const D3DRECT clearRect = {r.left, r.top, r.right, r.bottom};
        EXPECT_EQ(o.device->Clear(1, &clearRect, D3DCLEAR_TARGET, 0xFFFFFFFF, 1.0f, 0), D3D_OK);
        EXPECT_EQ(o.device->Present(&r, &r, nullptr, nullptr), D3D_OK);
        EXPECT_EQ(o.device->SetScissorRect(&r), D3D_OK);
        EXPECT_EQ(o.device->SetRenderState(D3DRS_SCISSORTESTENABLE, TRUE), D3D_OK);
        const ScreenVertex t[3] = {{0, 0, 0.5f, 1, 0xFFFFFFFF}, {64, 0, 0.5f, 1, 0xFFFFFFFF}, {0, 48, 0.5f, 1, 0xFFFFFFFF}};
        EXPECT_EQ(o.device->SetFVF(kScreenFvf), D3D_OK);
        EXPECT_EQ(o.device->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, t, sizeof t[0]), D3D_OK);
        EXPECT_EQ(o.device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xFFFFFFFF, 1.0f, 0), D3D_OK);
    }
    for (const POINT& p : {POINT{kMax, 0}, POINT{0, kMax}, POINT{kMin, 0}, POINT{kMax - 4, kMax - 4}}) {
        SCOPED_TRACE(testing::Message() << "point " << p.x << "," << p.y);
        const RECT r = Rect(0, 0, 8, 8);
        EXPECT_EQ(o.device->UpdateSurface(o.plain.get(), &r, o.renderTarget.get(), &p), D3DERR_INVALIDCALL);
    }
    for (const D3DBOX& b : {D3DBOX{0, 0, 0xFFFFFFFFu, 8, 0, 4}, D3DBOX{0xFFFFFFFFu, 0, 8, 8, 0, 4},
                            D3DBOX{0, 0, 8, 8, 0xFFFFFFFFu, 4}, D3DBOX{0, 0, 8, 8, 0, 0xFFFFFFFFu}}) {
        SCOPED_TRACE(testing::Message() << "box " << b.Left << "," << b.Right << "," << b.Front << "," << b.Back);
        D3DLOCKED_BOX locked;
        EXPECT_EQ(o.volume->LockBox(&locked, &b, 0), D3DERR_INVALIDCALL);
        EXPECT_EQ(o.volumeTexture->LockBox(0, &locked, &b, 0), D3DERR_INVALIDCALL);
        EXPECT_EQ(o.volumeTexture->AddDirtyBox(&b), D3DERR_INVALIDCALL);
    }
    ExpectObjectsUsable(o);
    ExpectDeviceRenders(o.device);
}

}  // namespace
