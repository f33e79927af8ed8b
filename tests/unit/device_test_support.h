// Helpers for the device, surface, swap chain, clear and headless tests:
// owning pointers, a headless window, a device made from a few parameters,
// and pixel read-back through the public API.
#pragma once

#include <d3d9.h>
#include <soft9/soft9.h>

#include <gtest/gtest.h>

#include <cstring>
#include <memory>

namespace device_test {

struct ComRelease {
    void operator()(IUnknown* object) const {
        if (object) object->Release();
    }
};

template <typename T>
using ComPtr = std::unique_ptr<T, ComRelease>;

// The reference count, read without changing it.
inline ULONG RefCount(IUnknown* object) {
    object->AddRef();
    return object->Release();
}

struct WindowDestroy {
    void operator()(HWND__* window) const { Soft9DestroyHeadlessWindow(window); }
};
using Window = std::unique_ptr<HWND__, WindowDestroy>;

inline Window MakeWindow(UINT width, UINT height) { return Window(Soft9CreateHeadlessWindow(width, height)); }

inline ComPtr<IDirect3D9> MakeD3D() { return ComPtr<IDirect3D9>(Direct3DCreate9(D3D_SDK_VERSION)); }

inline ComPtr<IDirect3D9Ex> MakeD3DEx() {
    IDirect3D9Ex* d3d = nullptr;
    EXPECT_EQ(Direct3DCreate9Ex(D3D_SDK_VERSION, &d3d), S_OK);
    return ComPtr<IDirect3D9Ex>(d3d);
}

// Windowed, DISCARD, everything else zero (sizes from the window).
inline D3DPRESENT_PARAMETERS WindowedParams(HWND window) {
    D3DPRESENT_PARAMETERS pp;
    std::memset(&pp, 0, sizeof pp);
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.hDeviceWindow = window;
    return pp;
}

// Field by field: the structure has padding before hDeviceWindow, which a
// copy need not preserve.
inline bool SamePresentParameters(const D3DPRESENT_PARAMETERS& a, const D3DPRESENT_PARAMETERS& b) {
    return a.BackBufferWidth == b.BackBufferWidth && a.BackBufferHeight == b.BackBufferHeight &&
           a.BackBufferFormat == b.BackBufferFormat && a.BackBufferCount == b.BackBufferCount &&
           a.MultiSampleType == b.MultiSampleType && a.MultiSampleQuality == b.MultiSampleQuality &&
           a.SwapEffect == b.SwapEffect && a.hDeviceWindow == b.hDeviceWindow && a.Windowed == b.Windowed &&
           a.EnableAutoDepthStencil == b.EnableAutoDepthStencil &&
           a.AutoDepthStencilFormat == b.AutoDepthStencilFormat && a.Flags == b.Flags &&
           a.FullScreen_RefreshRateInHz == b.FullScreen_RefreshRateInHz &&
           a.PresentationInterval == b.PresentationInterval;
}

inline ComPtr<IDirect3DDevice9> MakeDevice(IDirect3D9* d3d, HWND window, D3DPRESENT_PARAMETERS pp,
                                           DWORD flags = D3DCREATE_SOFTWARE_VERTEXPROCESSING,
                                           D3DDEVTYPE type = D3DDEVTYPE_HAL) {
    IDirect3DDevice9* device = nullptr;
    const HRESULT hr = d3d->CreateDevice(D3DADAPTER_DEFAULT, type, window, flags, &pp, &device);
    EXPECT_EQ(hr, D3D_OK);
    return ComPtr<IDirect3DDevice9>(device);
}

// A window, its Direct3D object and a windowed device: the fixture most
// tests start from. The members are released in reverse order.
struct DeviceFixture {
    Window window;
    ComPtr<IDirect3D9> d3d;
    ComPtr<IDirect3DDevice9> device;

    DeviceFixture(UINT width = 64, UINT height = 48, D3DFORMAT format = D3DFMT_A8R8G8B8,
                  D3DFORMAT depth = D3DFMT_UNKNOWN, DWORD presentFlags = 0,
                  D3DSWAPEFFECT swapEffect = D3DSWAPEFFECT_DISCARD, UINT backBufferCount = 1) {
        window = MakeWindow(width, height);
        d3d = MakeD3D();
        D3DPRESENT_PARAMETERS pp = WindowedParams(window.get());
        pp.BackBufferFormat = format;
        pp.BackBufferCount = backBufferCount;
        pp.SwapEffect = swapEffect;
        pp.Flags = presentFlags;
        if (depth != D3DFMT_UNKNOWN) {
            pp.EnableAutoDepthStencil = TRUE;
            pp.AutoDepthStencilFormat = depth;
        }
        device = MakeDevice(d3d.get(), window.get(), pp);
    }

    D3DCAPS9 Caps() const {
        D3DCAPS9 caps;
        EXPECT_EQ(device->GetDeviceCaps(&caps), D3D_OK);
        return caps;
    }

    // Reset to a windowed A8R8G8B8 swap chain sized from the window.
    HRESULT ResetWindowed() const {
        D3DPRESENT_PARAMETERS pp = WindowedParams(window.get());
        pp.BackBufferFormat = D3DFMT_A8R8G8B8;
        return device->Reset(&pp);
    }

    ComPtr<IDirect3DSurface9> BackBuffer(UINT index = 0) const {
        IDirect3DSurface9* surface = nullptr;
        EXPECT_EQ(device->GetBackBuffer(0, index, D3DBACKBUFFER_TYPE_MONO, &surface), D3D_OK);
        return ComPtr<IDirect3DSurface9>(surface);
    }

    ComPtr<IDirect3DSurface9> SystemMemorySurface(UINT width, UINT height, D3DFORMAT format) const {
        IDirect3DSurface9* surface = nullptr;
        EXPECT_EQ(device->CreateOffscreenPlainSurface(width, height, format, D3DPOOL_SYSTEMMEM, &surface, nullptr),
                  D3D_OK);
        return ComPtr<IDirect3DSurface9>(surface);
    }
};

// Locks `surface` (lockable) and returns the raw pixel bits of (x, y): up
// to 8 bytes, little-endian.
inline uint64_t ReadRawPixel(IDirect3DSurface9* surface, UINT x, UINT y, UINT bytesPerPixel) {
    D3DLOCKED_RECT locked;
    uint64_t value = 0;
    EXPECT_EQ(surface->LockRect(&locked, nullptr, D3DLOCK_READONLY), D3D_OK);
    if (locked.pBits) {
        std::memcpy(&value, static_cast<const BYTE*>(locked.pBits) + size_t(y) * locked.Pitch + x * bytesPerPixel,
                    bytesPerPixel);
        surface->UnlockRect();
    }
    return value;
}

// Copies a render target to system memory (GetRenderTargetData) and reads
// the raw bits of one pixel.
class RenderTargetReader {
public:
    RenderTargetReader(IDirect3DDevice9* device, IDirect3DSurface9* target, UINT bytesPerPixel)
        : device_(device), target_(target), bytes_(bytesPerPixel) {
        D3DSURFACE_DESC desc;
        EXPECT_EQ(target->GetDesc(&desc), D3D_OK);
        IDirect3DSurface9* copy = nullptr;
        EXPECT_EQ(device->CreateOffscreenPlainSurface(desc.Width, desc.Height, desc.Format, D3DPOOL_SYSTEMMEM,
                                                      &copy, nullptr),
                  D3D_OK);
        copy_.reset(copy);
    }
    // Refreshes the copy; call after each Clear.
    void Update() { EXPECT_EQ(device_->GetRenderTargetData(target_, copy_.get()), D3D_OK); }
    uint64_t At(UINT x, UINT y) const { return ReadRawPixel(copy_.get(), x, y, bytes_); }

private:
    IDirect3DDevice9* device_;
    IDirect3DSurface9* target_;
    UINT bytes_;
    ComPtr<IDirect3DSurface9> copy_;
};

}  // namespace device_test
