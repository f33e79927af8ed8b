// IDirect3D9::CreateDevice and IDirect3D9Ex::CreateDeviceEx: the Direct3D
// object's own argument checks (adapter, device type, NULL pointers, the 9Ex
// full-screen mode rules) and, with a headless window, that the device it
// returns belongs to it. Present-parameter and behavior-flag validation is
// the device's and is tested in device_*_test.cpp.
#include "device_test_support.h"

#include <soft9/soft9.h>

#include <d3d9.h>

#include <gtest/gtest.h>

#include <cstring>

namespace {

using device_test::ComPtr;
using device_test::RefCount;

struct HeadlessWindow {
    HWND hwnd;
    HeadlessWindow(UINT w, UINT h) : hwnd(Soft9CreateHeadlessWindow(w, h)) {}
    ~HeadlessWindow() { Soft9DestroyHeadlessWindow(hwnd); }
};

D3DPRESENT_PARAMETERS Windowed(HWND hwnd) {
    D3DPRESENT_PARAMETERS pp;
    std::memset(&pp, 0, sizeof pp);
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.BackBufferFormat = D3DFMT_UNKNOWN;
    pp.hDeviceWindow = hwnd;
    return pp;
}

D3DPRESENT_PARAMETERS Fullscreen(HWND hwnd, UINT w, UINT h, D3DFORMAT format) {
    D3DPRESENT_PARAMETERS pp = Windowed(hwnd);
    pp.Windowed = FALSE;
    pp.BackBufferWidth = w;
    pp.BackBufferHeight = h;
    pp.BackBufferFormat = format;
    pp.BackBufferCount = 1;
    pp.FullScreen_RefreshRateInHz = 60;
    return pp;
}

D3DDISPLAYMODEEX ModeEx(UINT w, UINT h, D3DFORMAT format) {
    D3DDISPLAYMODEEX mode;
    mode.Size = sizeof mode;
    mode.Width = w;
    mode.Height = h;
    mode.RefreshRate = 60;
    mode.Format = format;
    mode.ScanLineOrdering = D3DSCANLINEORDERING_PROGRESSIVE;
    return mode;
}

const DWORD kSoftwareVP = D3DCREATE_SOFTWARE_VERTEXPROCESSING;

TEST(Direct3D9CreateDevice, InvalidArgumentsFailBeforeTheDevice) {
    ComPtr<IDirect3D9> d3d = device_test::MakeD3D();
    HWND hwnd = reinterpret_cast<HWND>(0x1234);  // never reached: the checks come first
    D3DPRESENT_PARAMETERS pp = Windowed(hwnd);
    const D3DPRESENT_PARAMETERS original = pp;
    IDirect3DDevice9* device = reinterpret_cast<IDirect3DDevice9*>(1);

    EXPECT_EQ(d3d->CreateDevice(0, D3DDEVTYPE_HAL, hwnd, kSoftwareVP, &pp, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->CreateDevice(1, D3DDEVTYPE_HAL, hwnd, kSoftwareVP, &pp, &device), D3DERR_INVALIDCALL);
    EXPECT_EQ(device, nullptr);  // NULL on failure
    device = reinterpret_cast<IDirect3DDevice9*>(1);
    EXPECT_EQ(d3d->CreateDevice(0, D3DDEVTYPE_SW, hwnd, kSoftwareVP, &pp, &device), D3DERR_INVALIDCALL);
    EXPECT_EQ(device, nullptr);
    EXPECT_EQ(d3d->CreateDevice(0, D3DDEVTYPE(0), hwnd, kSoftwareVP, &pp, &device), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->CreateDevice(0, D3DDEVTYPE(99), hwnd, kSoftwareVP, &pp, &device), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->CreateDevice(0, D3DDEVTYPE_NULLREF, hwnd, kSoftwareVP, &pp, &device), D3DERR_NOTAVAILABLE);
    EXPECT_EQ(d3d->CreateDevice(0, D3DDEVTYPE_HAL, hwnd, kSoftwareVP, nullptr, &device), D3DERR_INVALIDCALL);
    EXPECT_EQ(device, nullptr);
    EXPECT_EQ(std::memcmp(&pp, &original, sizeof pp), 0);  // nothing written back
    EXPECT_EQ(RefCount(d3d.get()), 1u);
}

TEST(Direct3D9CreateDeviceEx, FullscreenModeRules) {
    ComPtr<IDirect3D9Ex> d3d = device_test::MakeD3DEx();
    HWND hwnd = reinterpret_cast<HWND>(0x1234);  // never reached
    IDirect3DDevice9Ex* device = reinterpret_cast<IDirect3DDevice9Ex*>(1);

    // Windowed: the mode must be NULL.
    D3DPRESENT_PARAMETERS pp = Windowed(hwnd);
    D3DDISPLAYMODEEX mode = ModeEx(640, 480, D3DFMT_X8R8G8B8);
    EXPECT_EQ(d3d->CreateDeviceEx(0, D3DDEVTYPE_HAL, hwnd, kSoftwareVP, &pp, &mode, &device), D3DERR_INVALIDCALL);
    EXPECT_EQ(device, nullptr);

    // Full screen: a sized mode of the adapter's list that matches the
    // present parameters.
    pp = Fullscreen(hwnd, 640, 480, D3DFMT_X8R8G8B8);
    EXPECT_EQ(d3d->CreateDeviceEx(0, D3DDEVTYPE_HAL, hwnd, kSoftwareVP, &pp, nullptr, &device), D3DERR_INVALIDCALL);
    mode.Size = sizeof mode - 4;
    EXPECT_EQ(d3d->CreateDeviceEx(0, D3DDEVTYPE_HAL, hwnd, kSoftwareVP, &pp, &mode, &device), D3DERR_INVALIDCALL);
    mode = ModeEx(641, 480, D3DFMT_X8R8G8B8);  // not a mode
    pp.BackBufferWidth = 641;
    EXPECT_EQ(d3d->CreateDeviceEx(0, D3DDEVTYPE_HAL, hwnd, kSoftwareVP, &pp, &mode, &device), D3DERR_INVALIDCALL);
    pp = Fullscreen(hwnd, 800, 600, D3DFMT_X8R8G8B8);  // size differs from the mode
    mode = ModeEx(640, 480, D3DFMT_X8R8G8B8);
    EXPECT_EQ(d3d->CreateDeviceEx(0, D3DDEVTYPE_HAL, hwnd, kSoftwareVP, &pp, &mode, &device), D3DERR_INVALIDCALL);
    pp = Fullscreen(hwnd, 640, 480, D3DFMT_R5G6B5);  // back buffer the display cannot flip
    EXPECT_EQ(d3d->CreateDeviceEx(0, D3DDEVTYPE_HAL, hwnd, kSoftwareVP, &pp, &mode, &device), D3DERR_INVALIDCALL);
    pp = Fullscreen(hwnd, 640, 480, D3DFMT_X8R8G8B8);
    pp.FullScreen_RefreshRateInHz = 75;
    EXPECT_EQ(d3d->CreateDeviceEx(0, D3DDEVTYPE_HAL, hwnd, kSoftwareVP, &pp, &mode, &device), D3DERR_INVALIDCALL);
    pp = Fullscreen(hwnd, 640, 480, D3DFMT_X8R8G8B8);
    mode.ScanLineOrdering = D3DSCANLINEORDERING_INTERLACED;
    EXPECT_EQ(d3d->CreateDeviceEx(0, D3DDEVTYPE_HAL, hwnd, kSoftwareVP, &pp, &mode, &device), D3DERR_INVALIDCALL);

    // The plain argument checks.
    pp = Windowed(hwnd);
    EXPECT_EQ(d3d->CreateDeviceEx(0, D3DDEVTYPE_HAL, hwnd, kSoftwareVP, &pp, nullptr, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->CreateDeviceEx(1, D3DDEVTYPE_HAL, hwnd, kSoftwareVP, &pp, nullptr, &device), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->CreateDeviceEx(0, D3DDEVTYPE_SW, hwnd, kSoftwareVP, &pp, nullptr, &device), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->CreateDeviceEx(0, D3DDEVTYPE_HAL, hwnd, kSoftwareVP, nullptr, nullptr, &device),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(device, nullptr);
    EXPECT_EQ(RefCount(d3d.get()), 1u);
}

TEST(Direct3D9CreateDevice, DeviceBelongsToItsDirect3DObject) {
    HeadlessWindow window(64, 32);
    ASSERT_NE(window.hwnd, nullptr);
    ComPtr<IDirect3D9> d3d = device_test::MakeD3D();
    D3DPRESENT_PARAMETERS pp = Windowed(window.hwnd);
    IDirect3DDevice9* device = nullptr;
    ASSERT_EQ(d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, window.hwnd, kSoftwareVP, &pp, &device), D3D_OK);
    ASSERT_NE(device, nullptr);
    EXPECT_EQ(RefCount(d3d.get()), 2u);  // the device holds its Direct3D object

    IDirect3D9* parent = nullptr;
    ASSERT_EQ(device->GetDirect3D(&parent), D3D_OK);
    EXPECT_EQ(parent, d3d.get());
    parent->Release();

    // A device of a plain Direct3D object is not a 9Ex device.
    void* ex = reinterpret_cast<void*>(1);
    EXPECT_EQ(device->QueryInterface(IID_IDirect3DDevice9Ex, &ex), E_NOINTERFACE);

    // The device asks its Direct3D object for caps: they agree.
    D3DCAPS9 fromD3D, fromDevice;
    ASSERT_EQ(d3d->GetDeviceCaps(0, D3DDEVTYPE_HAL, &fromD3D), D3D_OK);
    ASSERT_EQ(device->GetDeviceCaps(&fromDevice), D3D_OK);
    EXPECT_EQ(std::memcmp(&fromD3D, &fromDevice, sizeof fromD3D), 0);

    EXPECT_EQ(device->Release(), 0u);
    EXPECT_EQ(RefCount(d3d.get()), 1u);
}

TEST(Direct3D9CreateDevice, RefDeviceToo) {
    HeadlessWindow window(16, 16);
    ComPtr<IDirect3D9> d3d = device_test::MakeD3D();
    D3DPRESENT_PARAMETERS pp = Windowed(window.hwnd);
    IDirect3DDevice9* device = nullptr;
    ASSERT_EQ(d3d->CreateDevice(0, D3DDEVTYPE_REF, window.hwnd, kSoftwareVP, &pp, &device), D3D_OK);
    D3DDEVICE_CREATION_PARAMETERS params;
    ASSERT_EQ(device->GetCreationParameters(&params), D3D_OK);
    EXPECT_EQ(params.DeviceType, D3DDEVTYPE_REF);
    EXPECT_EQ(params.AdapterOrdinal, 0u);
    EXPECT_EQ(device->Release(), 0u);
}

TEST(Direct3D9CreateDeviceEx, WindowedExDevice) {
    HeadlessWindow window(64, 32);
    ComPtr<IDirect3D9Ex> d3d = device_test::MakeD3DEx();
    D3DPRESENT_PARAMETERS pp = Windowed(window.hwnd);
    IDirect3DDevice9Ex* device = nullptr;
    ASSERT_EQ(d3d->CreateDeviceEx(0, D3DDEVTYPE_HAL, window.hwnd, kSoftwareVP, &pp, nullptr, &device), D3D_OK);
    ASSERT_NE(device, nullptr);
    void* ex = nullptr;
    ASSERT_EQ(device->QueryInterface(IID_IDirect3DDevice9Ex, &ex), S_OK);
    static_cast<IUnknown*>(ex)->Release();
    EXPECT_EQ(RefCount(d3d.get()), 2u);
    EXPECT_EQ(device->Release(), 0u);
    EXPECT_EQ(RefCount(d3d.get()), 1u);
}

TEST(Direct3D9CreateDeviceEx, CreateDeviceOnAnExObjectMakesAnExDevice) {
    HeadlessWindow window(64, 32);
    ComPtr<IDirect3D9Ex> d3d = device_test::MakeD3DEx();
    D3DPRESENT_PARAMETERS pp = Windowed(window.hwnd);
    IDirect3DDevice9* device = nullptr;
    ASSERT_EQ(d3d->CreateDevice(0, D3DDEVTYPE_HAL, window.hwnd, kSoftwareVP, &pp, &device), D3D_OK);
    void* ex = nullptr;
    ASSERT_EQ(device->QueryInterface(IID_IDirect3DDevice9Ex, &ex), S_OK);
    static_cast<IUnknown*>(ex)->Release();
    EXPECT_EQ(device->Release(), 0u);
}

TEST(Direct3D9CreateDeviceEx, FullscreenDeviceWithAMatchingMode) {
    HeadlessWindow window(640, 480);
    ComPtr<IDirect3D9Ex> d3d = device_test::MakeD3DEx();
    D3DPRESENT_PARAMETERS pp = Fullscreen(window.hwnd, 640, 480, D3DFMT_A8R8G8B8);
    D3DDISPLAYMODEEX mode = ModeEx(640, 480, D3DFMT_X8R8G8B8);
    IDirect3DDevice9Ex* device = nullptr;
    ASSERT_EQ(d3d->CreateDeviceEx(0, D3DDEVTYPE_HAL, window.hwnd, kSoftwareVP, &pp, &mode, &device), D3D_OK);
    ASSERT_NE(device, nullptr);
    EXPECT_EQ(device->Release(), 0u);
}

}  // namespace
