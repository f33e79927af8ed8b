// IDirect3DSwapChain9(Ex): the implicit swap chain's queries.
#include "device_test_support.h"

#include <gtest/gtest.h>

#include <cstring>

namespace {

using namespace device_test;

class SwapChainTest : public ::testing::Test {
protected:
    DeviceFixture f{64, 48, D3DFMT_A8R8G8B8, D3DFMT_UNKNOWN, 0, D3DSWAPEFFECT_FLIP, 2};
    ComPtr<IDirect3DSwapChain9> chain;

    void SetUp() override {
        IDirect3DSwapChain9* got = nullptr;
        ASSERT_EQ(f.device->GetSwapChain(0, &got), D3D_OK);
        chain.reset(got);
    }
};

TEST_F(SwapChainTest, OnlySwapChainZeroExists) {
    IDirect3DSwapChain9* other = reinterpret_cast<IDirect3DSwapChain9*>(0x1);
    EXPECT_EQ(f.device->GetSwapChain(1, &other), D3DERR_INVALIDCALL);
    EXPECT_EQ(other, nullptr);
    EXPECT_EQ(f.device->GetSwapChain(0, nullptr), D3DERR_INVALIDCALL);
    IDirect3DSwapChain9* again = nullptr;
    ASSERT_EQ(f.device->GetSwapChain(0, &again), D3D_OK);
    EXPECT_EQ(again, chain.get());
    again->Release();
}

TEST_F(SwapChainTest, PresentParametersAreTheCompletedOnes) {
    D3DPRESENT_PARAMETERS pp;
    ASSERT_EQ(chain->GetPresentParameters(&pp), D3D_OK);
    EXPECT_EQ(pp.BackBufferWidth, 64u);
    EXPECT_EQ(pp.BackBufferHeight, 48u);
    EXPECT_EQ(pp.BackBufferFormat, D3DFMT_A8R8G8B8);
    EXPECT_EQ(pp.BackBufferCount, 2u);
    EXPECT_EQ(pp.SwapEffect, D3DSWAPEFFECT_FLIP);
    EXPECT_EQ(pp.hDeviceWindow, f.window.get());
    EXPECT_EQ(pp.Windowed, TRUE);
    EXPECT_EQ(chain->GetPresentParameters(nullptr), D3DERR_INVALIDCALL);
}

TEST_F(SwapChainTest, BackBuffersByIndex) {
    IDirect3DSurface9* first = nullptr;
    IDirect3DSurface9* second = nullptr;
    ASSERT_EQ(chain->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &first), D3D_OK);
    ASSERT_EQ(chain->GetBackBuffer(1, D3DBACKBUFFER_TYPE_MONO, &second), D3D_OK);
    EXPECT_NE(first, second);
    IDirect3DSurface9* viaDevice = nullptr;
    ASSERT_EQ(f.device->GetBackBuffer(0, 1, D3DBACKBUFFER_TYPE_MONO, &viaDevice), D3D_OK);
    EXPECT_EQ(viaDevice, second);
    viaDevice->Release();
    first->Release();
    second->Release();

    IDirect3DSurface9* none = reinterpret_cast<IDirect3DSurface9*>(0x1);
    EXPECT_EQ(chain->GetBackBuffer(2, D3DBACKBUFFER_TYPE_MONO, &none), D3DERR_INVALIDCALL);
    EXPECT_EQ(none, nullptr);
    // D3D9 has no stereo: only MONO is valid.
    EXPECT_EQ(chain->GetBackBuffer(0, D3DBACKBUFFER_TYPE_LEFT, &none), D3DERR_INVALIDCALL);
    EXPECT_EQ(chain->GetBackBuffer(0, D3DBACKBUFFER_TYPE_RIGHT, &none), D3DERR_INVALIDCALL);
    EXPECT_EQ(chain->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(f.device->GetBackBuffer(1, 0, D3DBACKBUFFER_TYPE_MONO, &none), D3DERR_INVALIDCALL);
    EXPECT_EQ(f.device->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, nullptr), D3DERR_INVALIDCALL);
}

TEST_F(SwapChainTest, QueryInterfaceAndGetDevice) {
    void* object = nullptr;
    ASSERT_EQ(chain->QueryInterface(IID_IUnknown, &object), S_OK);
    EXPECT_EQ(object, static_cast<IUnknown*>(chain.get()));
    static_cast<IUnknown*>(object)->Release();
    ASSERT_EQ(chain->QueryInterface(IID_IDirect3DSwapChain9, &object), S_OK);
    static_cast<IUnknown*>(object)->Release();
    // Not a 9Ex device: no IDirect3DSwapChain9Ex.
    EXPECT_EQ(chain->QueryInterface(IID_IDirect3DSwapChain9Ex, &object), E_NOINTERFACE);
    EXPECT_EQ(object, nullptr);
    EXPECT_EQ(chain->QueryInterface(IID_IDirect3DSurface9, &object), E_NOINTERFACE);
    EXPECT_EQ(chain->QueryInterface(IID_IUnknown, nullptr), E_POINTER);
    IDirect3DDevice9* device = nullptr;
    ASSERT_EQ(chain->GetDevice(&device), D3D_OK);
    EXPECT_EQ(device, f.device.get());
    device->Release();
    EXPECT_EQ(chain->GetDevice(nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(RefCount(chain.get()), 1u);
}

TEST_F(SwapChainTest, DisplayModeMatchesTheDevice) {
    D3DDISPLAYMODE fromChain, fromDevice;
    ASSERT_EQ(chain->GetDisplayMode(&fromChain), D3D_OK);
    ASSERT_EQ(f.device->GetDisplayMode(0, &fromDevice), D3D_OK);
    EXPECT_EQ(std::memcmp(&fromChain, &fromDevice, sizeof fromChain), 0);
    EXPECT_EQ(chain->GetDisplayMode(nullptr), D3DERR_INVALIDCALL);
}

TEST(SwapChainExTest, ExMethodsCountPresents) {
    Window window = MakeWindow(32, 32);
    ComPtr<IDirect3D9Ex> d3d = MakeD3DEx();
    D3DPRESENT_PARAMETERS pp = WindowedParams(window.get());
    IDirect3DDevice9Ex* device = nullptr;
    ASSERT_EQ(d3d->CreateDeviceEx(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, window.get(), D3DCREATE_SOFTWARE_VERTEXPROCESSING,
                                  &pp, nullptr, &device),
              D3D_OK);
    ComPtr<IDirect3DDevice9Ex> deviceRef(device);
    IDirect3DSwapChain9* plain = nullptr;
    ASSERT_EQ(device->GetSwapChain(0, &plain), D3D_OK);
    ComPtr<IDirect3DSwapChain9> plainRef(plain);
    IDirect3DSwapChain9Ex* chain = nullptr;
    ASSERT_EQ(plain->QueryInterface(IID_IDirect3DSwapChain9Ex, reinterpret_cast<void**>(&chain)), S_OK);
    ComPtr<IDirect3DSwapChain9Ex> chainRef(chain);

    UINT count = 99;
    ASSERT_EQ(chain->GetLastPresentCount(&count), D3D_OK);
    EXPECT_EQ(count, 0u);
    ASSERT_EQ(device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    ASSERT_EQ(chain->Present(nullptr, nullptr, nullptr, nullptr, 0), D3D_OK);
    ASSERT_EQ(chain->GetLastPresentCount(&count), D3D_OK);
    EXPECT_EQ(count, 2u);
    D3DPRESENTSTATS stats;
    ASSERT_EQ(chain->GetPresentStats(&stats), D3D_OK);
    EXPECT_EQ(stats.PresentCount, 2u);
    EXPECT_EQ(chain->GetLastPresentCount(nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(chain->GetPresentStats(nullptr), D3DERR_INVALIDCALL);

    D3DDISPLAYMODEEX mode{};
    mode.Size = sizeof mode;
    D3DDISPLAYROTATION rotation;
    ASSERT_EQ(chain->GetDisplayModeEx(&mode, &rotation), D3D_OK);
    EXPECT_EQ(rotation, D3DDISPLAYROTATION_IDENTITY);
    D3DDISPLAYMODE adapter;
    ASSERT_EQ(d3d->GetAdapterDisplayMode(D3DADAPTER_DEFAULT, &adapter), D3D_OK);
    EXPECT_EQ(mode.Width, adapter.Width);
    EXPECT_EQ(mode.Format, adapter.Format);
    mode.Size = 4;
    EXPECT_EQ(chain->GetDisplayModeEx(&mode, &rotation), D3DERR_INVALIDCALL);
}

}  // namespace
