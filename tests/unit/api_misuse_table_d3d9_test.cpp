// API misuse table (issue 10, point 1): IDirect3D9 and IDirect3D9Ex. Each
// row calls one method with one invalid argument; after the rows the device
// made before them still clears and draws (misuse_table.h). The rules:
// docs/robustness.md, "API misuse table".
#include "misuse_table.h"

#include <climits>

namespace {

using namespace misuse;

constexpr UINT kBadAdapter = 1;  // soft9 has one adapter (GetAdapterCount)
constexpr const char* kAdapterRule = "MS reference: Adapter must be below GetAdapterCount, else D3DERR_INVALIDCALL";

D3DPRESENT_PARAMETERS Windowed(HWND window) {
    D3DPRESENT_PARAMETERS pp = device_test::WindowedParams(window);
    pp.BackBufferFormat = D3DFMT_A8R8G8B8;
    return pp;
}

// CreateDevice with `pp` changed by `edit`: the code, with a failure's
// out-pointer checked to be NULL ("*ppReturnedDeviceInterface" is only
// written on success; soft9 clears it, as the tests require).
template <typename Edit>
HRESULT CreateWith(Objects& o, DWORD flags, Edit edit) {
    D3DPRESENT_PARAMETERS pp = Windowed(o.fixture.window.get());
    edit(pp);
    IDirect3DDevice9* device = reinterpret_cast<IDirect3DDevice9*>(0x1);
    const HRESULT hr = o.d3d->CreateDevice(0, D3DDEVTYPE_HAL, o.fixture.window.get(), flags, &pp, &device);
    if (SUCCEEDED(hr)) {
        device->Release();
    } else {
        EXPECT_EQ(device, nullptr);
    }
    return hr;
}

std::vector<Row> Direct3D9Rows() {
    const DWORD sw = D3DCREATE_SOFTWARE_VERTEXPROCESSING;
    return {
        {"IDirect3D9", "RegisterSoftwareDevice", "NULL function", D3DERR_INVALIDCALL,
         "docs/api-behaviour.md IDirect3D9 (no software device interface)",
         [](Objects& o) { return o.d3d->RegisterSoftwareDevice(nullptr); }},
        {"IDirect3D9", "GetAdapterIdentifier", "Adapter 1", D3DERR_INVALIDCALL, kAdapterRule,
         [](Objects& o) {
             D3DADAPTER_IDENTIFIER9 id;
             return o.d3d->GetAdapterIdentifier(kBadAdapter, 0, &id);
         }},
        {"IDirect3D9", "GetAdapterIdentifier", "NULL pIdentifier", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.d3d->GetAdapterIdentifier(0, 0, nullptr); }},
        {"IDirect3D9", "GetAdapterModeCount", "Adapter 1: returns 0", D3D_OK,
         "MS reference: the count of modes; none on an adapter that does not exist",
         [](Objects& o) { return HRESULT(o.d3d->GetAdapterModeCount(kBadAdapter, D3DFMT_X8R8G8B8)); }},
        {"IDirect3D9", "GetAdapterModeCount", "format D3DFMT_DXT1 (no display format): returns 0", D3D_OK,
         "MS reference: only display formats have modes",
         [](Objects& o) { return HRESULT(o.d3d->GetAdapterModeCount(0, D3DFMT_DXT1)); }},
        {"IDirect3D9", "EnumAdapterModes", "Adapter 1", D3DERR_INVALIDCALL, kAdapterRule,
         [](Objects& o) {
             D3DDISPLAYMODE mode;
             return o.d3d->EnumAdapterModes(kBadAdapter, D3DFMT_X8R8G8B8, 0, &mode);
         }},
        {"IDirect3D9", "EnumAdapterModes", "Mode = GetAdapterModeCount", D3DERR_INVALIDCALL,
         "MS reference: Mode is an index below GetAdapterModeCount; docs/api-behaviour.md IDirect3D9",
         [](Objects& o) {
             D3DDISPLAYMODE mode;
             return o.d3d->EnumAdapterModes(0, D3DFMT_X8R8G8B8, o.d3d->GetAdapterModeCount(0, D3DFMT_X8R8G8B8),
                                            &mode);
         }},
        {"IDirect3D9", "EnumAdapterModes", "Mode UINT_MAX", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) {
             D3DDISPLAYMODE mode;
             return o.d3d->EnumAdapterModes(0, D3DFMT_X8R8G8B8, UINT_MAX, &mode);
         }},
        {"IDirect3D9", "EnumAdapterModes", "format D3DFMT_DXT1 (no modes)", D3DERR_NOTAVAILABLE,
         "MS reference: D3DERR_NOTAVAILABLE if the surface format is not supported; docs/api-behaviour.md",
         [](Objects& o) {
             D3DDISPLAYMODE mode;
             return o.d3d->EnumAdapterModes(0, D3DFMT_DXT1, 0, &mode);
         }},
        {"IDirect3D9", "EnumAdapterModes", "NULL pMode", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.d3d->EnumAdapterModes(0, D3DFMT_X8R8G8B8, 0, nullptr); }},
        {"IDirect3D9", "GetAdapterDisplayMode", "Adapter 1", D3DERR_INVALIDCALL, kAdapterRule,
         [](Objects& o) {
             D3DDISPLAYMODE mode;
             return o.d3d->GetAdapterDisplayMode(kBadAdapter, &mode);
         }},
        {"IDirect3D9", "GetAdapterDisplayMode", "NULL pMode", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.d3d->GetAdapterDisplayMode(0, nullptr); }},
        {"IDirect3D9", "CheckDeviceType", "Adapter 1", D3DERR_INVALIDCALL, kAdapterRule,
         [](Objects& o) {
             return o.d3d->CheckDeviceType(kBadAdapter, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, D3DFMT_X8R8G8B8, TRUE);
         }},
        {"IDirect3D9", "CheckDeviceType", "DeviceType D3DDEVTYPE_SW", D3DERR_INVALIDCALL,
         "docs/api-behaviour.md IDirect3D9 (no software device registered)",
         [](Objects& o) {
             return o.d3d->CheckDeviceType(0, D3DDEVTYPE_SW, D3DFMT_X8R8G8B8, D3DFMT_X8R8G8B8, TRUE);
         }},
        {"IDirect3D9", "CheckDeviceFormat", "Adapter 1", D3DERR_INVALIDCALL, kAdapterRule,
         [](Objects& o) {
             return o.d3d->CheckDeviceFormat(kBadAdapter, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, 0, D3DRTYPE_TEXTURE,
                                             D3DFMT_A8R8G8B8);
         }},
        {"IDirect3D9", "CheckDeviceFormat", "RType 0 (not a D3DRESOURCETYPE)", D3DERR_INVALIDCALL,
         "MS reference CheckDeviceFormat: D3DERR_INVALIDCALL for an invalid parameter",
         [](Objects& o) {
             return o.d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, 0, D3DRESOURCETYPE(0),
                                             D3DFMT_A8R8G8B8);
         }},
        {"IDirect3D9", "CheckDeviceFormat", "RENDERTARGET usage for D3DFMT_DXT1", D3DERR_NOTAVAILABLE,
         "MS reference CheckDeviceFormat: D3DERR_NOTAVAILABLE if the format is not acceptable for the usage",
         [](Objects& o) {
             return o.d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, D3DUSAGE_RENDERTARGET,
                                             D3DRTYPE_TEXTURE, D3DFMT_DXT1);
         }},
        {"IDirect3D9", "CheckDeviceMultiSampleType", "Adapter 1", D3DERR_INVALIDCALL, kAdapterRule,
         [](Objects& o) {
             DWORD levels = 0;
             return o.d3d->CheckDeviceMultiSampleType(kBadAdapter, D3DDEVTYPE_HAL, D3DFMT_A8R8G8B8, TRUE,
                                                      D3DMULTISAMPLE_NONE, &levels);
         }},
        {"IDirect3D9", "CheckDeviceMultiSampleType", "MultiSampleType 17 (past D3DMULTISAMPLE_16_SAMPLES)",
         D3DERR_INVALIDCALL, "MS reference: D3DERR_INVALIDCALL for an invalid parameter (D3DMULTISAMPLE_TYPE)",
         [](Objects& o) {
             DWORD levels = 0;
             return o.d3d->CheckDeviceMultiSampleType(0, D3DDEVTYPE_HAL, D3DFMT_A8R8G8B8, TRUE,
                                                      D3DMULTISAMPLE_TYPE(17), &levels);
         }},
        {"IDirect3D9", "CheckDepthStencilMatch", "Adapter 1", D3DERR_INVALIDCALL, kAdapterRule,
         [](Objects& o) {
             return o.d3d->CheckDepthStencilMatch(kBadAdapter, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, D3DFMT_A8R8G8B8,
                                                  D3DFMT_D24S8);
         }},
        {"IDirect3D9", "CheckDeviceFormatConversion", "Adapter 1", D3DERR_INVALIDCALL, kAdapterRule,
         [](Objects& o) {
             return o.d3d->CheckDeviceFormatConversion(kBadAdapter, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8,
                                                       D3DFMT_A8R8G8B8);
         }},
        {"IDirect3D9", "GetDeviceCaps", "Adapter 1", D3DERR_INVALIDCALL, kAdapterRule,
         [](Objects& o) {
             D3DCAPS9 caps;
             return o.d3d->GetDeviceCaps(kBadAdapter, D3DDEVTYPE_HAL, &caps);
         }},
        {"IDirect3D9", "GetDeviceCaps", "NULL pCaps", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.d3d->GetDeviceCaps(0, D3DDEVTYPE_HAL, nullptr); }},
        {"IDirect3D9", "GetAdapterMonitor", "Adapter 1: returns NULL", D3D_OK,
         "MS reference: the monitor of an adapter; none for one that does not exist",
         [](Objects& o) { return o.d3d->GetAdapterMonitor(kBadAdapter) == nullptr ? D3D_OK : E_FAIL; }},
        {"IDirect3D9", "CreateDevice", "Adapter 1", D3DERR_INVALIDCALL, kAdapterRule,
         [](Objects& o) {
             D3DPRESENT_PARAMETERS pp = Windowed(o.fixture.window.get());
             IDirect3DDevice9* device = nullptr;
             return o.d3d->CreateDevice(kBadAdapter, D3DDEVTYPE_HAL, o.fixture.window.get(),
                                        D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &device);
         }},
        {"IDirect3D9", "CreateDevice", "NULL pPresentationParameters", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             IDirect3DDevice9* device = nullptr;
             return o.d3d->CreateDevice(0, D3DDEVTYPE_HAL, o.fixture.window.get(),
                                        D3DCREATE_SOFTWARE_VERTEXPROCESSING, nullptr, &device);
         }},
        {"IDirect3D9", "CreateDevice", "NULL ppReturnedDeviceInterface", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             D3DPRESENT_PARAMETERS pp = Windowed(o.fixture.window.get());
             return o.d3d->CreateDevice(0, D3DDEVTYPE_HAL, o.fixture.window.get(),
                                        D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, nullptr);
         }},
        {"IDirect3D9", "CreateDevice", "no vertex processing flag", D3DERR_INVALIDCALL,
         "MS reference D3DCREATE: one of the three vertex processing flags must be given; docs/api-behaviour.md",
         [](Objects& o) { return CreateWith(o, 0, [](D3DPRESENT_PARAMETERS&) {}); }},
        {"IDirect3D9", "CreateDevice", "two vertex processing flags", D3DERR_INVALIDCALL, "as above",
         [sw](Objects& o) {
             return CreateWith(o, sw | D3DCREATE_HARDWARE_VERTEXPROCESSING, [](D3DPRESENT_PARAMETERS&) {});
         }},
        {"IDirect3D9", "CreateDevice", "BackBufferCount 4 (> D3DPRESENT_BACK_BUFFERS_MAX)", D3DERR_INVALIDCALL,
         "MS reference D3DPRESENT_PARAMETERS: BackBufferCount 0 to D3DPRESENT_BACK_BUFFERS_MAX (3)",
         [sw](Objects& o) { return CreateWith(o, sw, [](D3DPRESENT_PARAMETERS& pp) { pp.BackBufferCount = 4; }); }},
        {"IDirect3D9", "CreateDevice", "SwapEffect 0", D3DERR_INVALIDCALL,
         "MS reference D3DSWAPEFFECT: the values 1 to 5",
         [sw](Objects& o) {
             return CreateWith(o, sw, [](D3DPRESENT_PARAMETERS& pp) { pp.SwapEffect = D3DSWAPEFFECT(0); });
         }},
        {"IDirect3D9", "CreateDevice", "SwapEffect COPY with 2 back buffers", D3DERR_INVALIDCALL,
         "MS reference D3DPRESENT_PARAMETERS: D3DSWAPEFFECT_COPY needs exactly one back buffer",
         [sw](Objects& o) {
             return CreateWith(o, sw, [](D3DPRESENT_PARAMETERS& pp) {
                 pp.SwapEffect = D3DSWAPEFFECT_COPY;
                 pp.BackBufferCount = 2;
             });
         }},
        {"IDirect3D9", "CreateDevice", "4 samples with SwapEffect FLIP", D3DERR_INVALIDCALL,
         "MS reference D3DPRESENT_PARAMETERS: multisampling needs D3DSWAPEFFECT_DISCARD",
         [sw](Objects& o) {
             return CreateWith(o, sw, [](D3DPRESENT_PARAMETERS& pp) {
                 pp.SwapEffect = D3DSWAPEFFECT_FLIP;
                 pp.MultiSampleType = D3DMULTISAMPLE_4_SAMPLES;
             });
         }},
        {"IDirect3D9", "CreateDevice", "EnableAutoDepthStencil with D3DFMT_A8R8G8B8", D3DERR_INVALIDCALL,
         "MS reference D3DPRESENT_PARAMETERS: AutoDepthStencilFormat is a valid depth stencil format",
         [sw](Objects& o) {
             return CreateWith(o, sw, [](D3DPRESENT_PARAMETERS& pp) {
                 pp.EnableAutoDepthStencil = TRUE;
                 pp.AutoDepthStencilFormat = D3DFMT_A8R8G8B8;
             });
         }},
        {"IDirect3D9", "CreateDevice", "windowed FullScreen_RefreshRateInHz 60", D3DERR_INVALIDCALL,
         "MS reference D3DPRESENT_PARAMETERS: must be 0 for windowed mode; docs/api-behaviour.md",
         [sw](Objects& o) {
             return CreateWith(o, sw, [](D3DPRESENT_PARAMETERS& pp) { pp.FullScreen_RefreshRateInHz = 60; });
         }},
    };
}

TEST(ApiMisuseTable, Direct3D9) {
    Objects o;
    RunRows(o, Direct3D9Rows());
}

D3DDISPLAYMODEFILTER FilterOf(D3DFORMAT format) {
    D3DDISPLAYMODEFILTER filter{};
    filter.Size = sizeof filter;
    filter.Format = format;
    filter.ScanLineOrdering = D3DSCANLINEORDERING_PROGRESSIVE;
    return filter;
}

// The Ex rows run against an IDirect3D9Ex made next to the fixture's
// device (the render check then draws on that device).
struct ExRow {
    const char* method;
    const char* argument;
    HRESULT expected;
    const char* rule;
    std::function<HRESULT(IDirect3D9Ex*, HWND)> call;
};

std::vector<ExRow> Direct3D9ExRows() {
    return {
        {"GetAdapterModeCountEx", "Adapter 1: returns 0", D3D_OK, kAdapterRule,
         [](IDirect3D9Ex* d3d, HWND) {
             const D3DDISPLAYMODEFILTER filter = FilterOf(D3DFMT_X8R8G8B8);
             return HRESULT(d3d->GetAdapterModeCountEx(kBadAdapter, &filter));
         }},
        {"GetAdapterModeCountEx", "NULL pFilter: returns 0", D3D_OK,
         "MS reference: pFilter describes the modes to count (required)",
         [](IDirect3D9Ex* d3d, HWND) { return HRESULT(d3d->GetAdapterModeCountEx(0, nullptr)); }},
        {"GetAdapterModeCountEx", "filter Size 0: returns 0", D3D_OK,
         "MS reference D3DDISPLAYMODEFILTER: Size must be sizeof(D3DDISPLAYMODEFILTER)",
         [](IDirect3D9Ex* d3d, HWND) {
             D3DDISPLAYMODEFILTER filter = FilterOf(D3DFMT_X8R8G8B8);
             filter.Size = 0;
             return HRESULT(d3d->GetAdapterModeCountEx(0, &filter));
         }},
        {"EnumAdapterModesEx", "Adapter 1", D3DERR_INVALIDCALL, kAdapterRule,
         [](IDirect3D9Ex* d3d, HWND) {
             const D3DDISPLAYMODEFILTER filter = FilterOf(D3DFMT_X8R8G8B8);
             D3DDISPLAYMODEEX mode{};
             mode.Size = sizeof mode;
             return d3d->EnumAdapterModesEx(kBadAdapter, &filter, 0, &mode);
         }},
        {"EnumAdapterModesEx", "Mode UINT_MAX", D3DERR_INVALIDCALL, "MS reference: Mode below the count",
         [](IDirect3D9Ex* d3d, HWND) {
             const D3DDISPLAYMODEFILTER filter = FilterOf(D3DFMT_X8R8G8B8);
             D3DDISPLAYMODEEX mode{};
             mode.Size = sizeof mode;
             return d3d->EnumAdapterModesEx(0, &filter, UINT_MAX, &mode);
         }},
        {"EnumAdapterModesEx", "NULL pMode", D3DERR_INVALIDCALL, kBadPointer,
         [](IDirect3D9Ex* d3d, HWND) {
             const D3DDISPLAYMODEFILTER filter = FilterOf(D3DFMT_X8R8G8B8);
             return d3d->EnumAdapterModesEx(0, &filter, 0, nullptr);
         }},
        {"EnumAdapterModesEx", "pMode->Size 0", D3DERR_INVALIDCALL,
         "MS reference D3DDISPLAYMODEEX: Size must be sizeof(D3DDISPLAYMODEEX)",
         [](IDirect3D9Ex* d3d, HWND) {
             const D3DDISPLAYMODEFILTER filter = FilterOf(D3DFMT_X8R8G8B8);
             D3DDISPLAYMODEEX mode{};
             return d3d->EnumAdapterModesEx(0, &filter, 0, &mode);
         }},
        {"GetAdapterDisplayModeEx", "Adapter 1", D3DERR_INVALIDCALL, kAdapterRule,
         [](IDirect3D9Ex* d3d, HWND) {
             D3DDISPLAYMODEEX mode{};
             mode.Size = sizeof mode;
             D3DDISPLAYROTATION rotation;
             return d3d->GetAdapterDisplayModeEx(kBadAdapter, &mode, &rotation);
         }},
        {"GetAdapterLUID", "Adapter 1", D3DERR_INVALIDCALL, kAdapterRule,
         [](IDirect3D9Ex* d3d, HWND) {
             LUID luid;
             return d3d->GetAdapterLUID(kBadAdapter, &luid);
         }},
        {"GetAdapterLUID", "NULL pLUID", D3DERR_INVALIDCALL, kBadPointer,
         [](IDirect3D9Ex* d3d, HWND) { return d3d->GetAdapterLUID(0, nullptr); }},
        {"CreateDeviceEx", "NULL pPresentationParameters", D3DERR_INVALIDCALL, kBadPointer,
         [](IDirect3D9Ex* d3d, HWND window) {
             IDirect3DDevice9Ex* device = nullptr;
             return d3d->CreateDeviceEx(0, D3DDEVTYPE_HAL, window, D3DCREATE_SOFTWARE_VERTEXPROCESSING, nullptr,
                                        nullptr, &device);
         }},
        {"CreateDeviceEx", "NULL ppReturnedDeviceInterface", D3DERR_INVALIDCALL, kBadPointer,
         [](IDirect3D9Ex* d3d, HWND window) {
             D3DPRESENT_PARAMETERS pp = Windowed(window);
             return d3d->CreateDeviceEx(0, D3DDEVTYPE_HAL, window, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp,
                                        nullptr, nullptr);
         }},
        {"CreateDeviceEx", "windowed with a pFullscreenDisplayMode", D3DERR_INVALIDCALL,
         "MS reference CreateDeviceEx: pFullscreenDisplayMode must be NULL for windowed mode",
         [](IDirect3D9Ex* d3d, HWND window) {
             D3DPRESENT_PARAMETERS pp = Windowed(window);
             D3DDISPLAYMODEEX mode{};
             mode.Size = sizeof mode;
             mode.Width = 640;
             mode.Height = 480;
             mode.Format = D3DFMT_X8R8G8B8;
             IDirect3DDevice9Ex* device = nullptr;
             const HRESULT hr = d3d->CreateDeviceEx(0, D3DDEVTYPE_HAL, window, D3DCREATE_SOFTWARE_VERTEXPROCESSING,
                                                    &pp, &mode, &device);
             if (device) device->Release();
             return hr;
         }},
        {"CreateDeviceEx", "full-screen with a NULL pFullscreenDisplayMode", D3DERR_INVALIDCALL,
         "MS reference CreateDeviceEx: pFullscreenDisplayMode is required for full-screen mode",
         [](IDirect3D9Ex* d3d, HWND window) {
             D3DPRESENT_PARAMETERS pp = Windowed(window);
             pp.Windowed = FALSE;
             pp.BackBufferWidth = 640;
             pp.BackBufferHeight = 480;
             pp.BackBufferFormat = D3DFMT_X8R8G8B8;
             IDirect3DDevice9Ex* device = nullptr;
             const HRESULT hr = d3d->CreateDeviceEx(0, D3DDEVTYPE_HAL, window, D3DCREATE_SOFTWARE_VERTEXPROCESSING,
                                                    &pp, nullptr, &device);
             if (device) device->Release();
             return hr;
         }},
    };
}

TEST(ApiMisuseTable, Direct3D9Ex) {
    Objects o;
    ComPtr<IDirect3D9Ex> d3d = device_test::MakeD3DEx();
    ASSERT_NE(d3d, nullptr);
    for (const ExRow& row : Direct3D9ExRows()) {
        SCOPED_TRACE(std::string("IDirect3D9Ex::") + row.method + " (" + row.argument + "; " + row.rule + ")");
        EXPECT_EQ(row.call(d3d.get(), o.fixture.window.get()), row.expected);
    }
    // The Ex object still enumerates and the device still draws.
    const D3DDISPLAYMODEFILTER filter = FilterOf(D3DFMT_X8R8G8B8);
    EXPECT_GT(d3d->GetAdapterModeCountEx(0, &filter), 0u);
    ExpectObjectsUsable(o);
    ExpectDeviceRenders(o.device);
}

}  // namespace
