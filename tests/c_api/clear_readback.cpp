// The issue-2 acceptance program in C++ (`device->Clear(...)` style): same
// steps and checks as clear_readback.c. Built against the build tree and,
// in tests/install, against an installed prefix with pkg-config.
#include <d3d9.h>
#include <soft9/soft9.h>

#include <cstdio>
#include <cstring>

namespace {

int g_passed = 0, g_failed = 0;

void Check(bool ok, int line, const char* what, unsigned value) {
    if (ok) {
        ++g_passed;
    } else {
        ++g_failed;
        std::printf("FAIL line %d: %s (0x%08x)\n", line, what, value);
    }
}
#define CHECK(cond, what, value) Check((cond), __LINE__, (what), unsigned(value))

DWORD ReadPixel(IDirect3DSurface9* sysmem, int x, int y) {
    D3DLOCKED_RECT locked;
    DWORD value = 0xdeadbeef;
    if (SUCCEEDED(sysmem->LockRect(&locked, nullptr, D3DLOCK_READONLY))) {
        value = reinterpret_cast<const DWORD*>(static_cast<const BYTE*>(locked.pBits) + y * locked.Pitch)[x];
        sysmem->UnlockRect();
    }
    return value;
}

}  // namespace

int main() {
    HWND window = Soft9CreateHeadlessWindow(640, 480);
    IDirect3D9* d3d = Direct3DCreate9(D3D_SDK_VERSION);
    CHECK(window != nullptr, "Soft9CreateHeadlessWindow", 0);
    CHECK(d3d != nullptr, "Direct3DCreate9", 0);
    if (!window || !d3d) return 1;

    D3DPRESENT_PARAMETERS pp;
    std::memset(&pp, 0, sizeof(pp));
    pp.BackBufferWidth = 640;
    pp.BackBufferHeight = 480;
    pp.BackBufferFormat = D3DFMT_A8R8G8B8;
    pp.BackBufferCount = 1;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.hDeviceWindow = window;
    pp.Windowed = TRUE;
    pp.EnableAutoDepthStencil = TRUE;
    pp.AutoDepthStencilFormat = D3DFMT_D24S8;
    IDirect3DDevice9* device = nullptr;
    HRESULT hr = d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, window,
                                   D3DCREATE_HARDWARE_VERTEXPROCESSING, &pp, &device);
    CHECK(hr == D3D_OK && device, "CreateDevice", hr);
    if (!device) return 1;

    hr = device->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, 0xffff0000, 1.0f, 0);
    CHECK(hr == D3D_OK, "Clear", hr);

    IDirect3DSurface9* backbuffer = nullptr;
    IDirect3DSurface9* sysmem = nullptr;
    CHECK(device->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &backbuffer) == D3D_OK, "GetBackBuffer", 0);
    CHECK(device->CreateOffscreenPlainSurface(640, 480, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &sysmem, nullptr) ==
              D3D_OK,
          "CreateOffscreenPlainSurface", 0);
    if (!backbuffer || !sysmem) return 1;

    CHECK(device->GetRenderTargetData(backbuffer, sysmem) == D3D_OK, "GetRenderTargetData", 0);
    DWORD pixel = ReadPixel(sysmem, 1, 1);
    CHECK((pixel & 0x00ffffff) == 0x00ff0000, "pixel (1,1) after Clear(0xffff0000)", pixel);

    // D3DRECT's x2/y2 are exclusive; the second rect is clipped to 640x480.
    const D3DRECT rects[2] = {{10, 20, 30, 40}, {600, 400, 700, 500}};
    CHECK(device->Clear(2, rects, D3DCLEAR_TARGET, 0xff0000ff, 1.0f, 0) == D3D_OK, "Clear with rects", 0);
    CHECK(device->GetRenderTargetData(backbuffer, sysmem) == D3D_OK, "GetRenderTargetData", 0);
    struct Probe {
        int x, y;
        DWORD rgb;
    };
    const Probe probes[] = {
        {10, 20, 0x0000ff}, {29, 20, 0x0000ff}, {10, 39, 0x0000ff}, {29, 39, 0x0000ff},
        {20, 30, 0x0000ff}, {9, 20, 0xff0000},  {30, 20, 0xff0000}, {10, 19, 0xff0000},
        {10, 40, 0xff0000}, {30, 40, 0xff0000}, {600, 400, 0x0000ff}, {639, 479, 0x0000ff},
        {599, 479, 0xff0000}, {639, 399, 0xff0000}, {0, 0, 0xff0000}, {320, 240, 0xff0000},
    };
    for (const Probe& p : probes) {
        DWORD got = ReadPixel(sysmem, p.x, p.y) & 0x00ffffff;
        if (got != p.rgb) std::printf("pixel (%d,%d) expected 0x%06x\n", p.x, p.y, unsigned(p.rgb));
        CHECK(got == p.rgb, "probe pixel", got);
    }

    CHECK(device->Present(nullptr, nullptr, nullptr, nullptr) == D3D_OK, "Present", 0);

    sysmem->Release();
    backbuffer->Release();
    ULONG count = device->Release();
    CHECK(count == 0, "device Release count", count);
    count = d3d->Release();
    CHECK(count == 0, "IDirect3D9 Release count", count);
    Soft9DestroyHeadlessWindow(window);

    std::printf("%d passed, %d failed\n", g_passed, g_failed);
    return g_failed == 0 ? 0 : 1;
}
