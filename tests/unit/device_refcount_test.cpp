// Reference counting as D3D9 defines it (issue 2, point 9). The expected
// counts are those a mature implementation reports for the same calls.
#include "device_test_support.h"

#include <gtest/gtest.h>

namespace {

using namespace device_test;

class DeviceRefCountTest : public ::testing::Test {
protected:
    DeviceFixture f{64, 48, D3DFMT_X8R8G8B8, D3DFMT_D24S8};
    IDirect3DDevice9* device = f.device.get();
};

TEST_F(DeviceRefCountTest, FreshDeviceHasOneReference) { EXPECT_EQ(RefCount(device), 1u); }

TEST_F(DeviceRefCountTest, ImplicitObjectsAddADeviceReferenceWhileHeld) {
    IDirect3DSurface9* backBuffer = nullptr;
    ASSERT_EQ(device->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &backBuffer), D3D_OK);
    EXPECT_EQ(RefCount(backBuffer), 1u);
    EXPECT_EQ(RefCount(device), 2u);

    IDirect3DSurface9* depth = nullptr;
    ASSERT_EQ(device->GetDepthStencilSurface(&depth), D3D_OK);
    EXPECT_EQ(RefCount(depth), 1u);
    EXPECT_EQ(RefCount(device), 3u);

    // The render target is the back buffer: one more on the same surface.
    IDirect3DSurface9* target = nullptr;
    ASSERT_EQ(device->GetRenderTarget(0, &target), D3D_OK);
    EXPECT_EQ(target, backBuffer);
    EXPECT_EQ(RefCount(backBuffer), 2u);
    EXPECT_EQ(RefCount(device), 3u);
    EXPECT_EQ(target->Release(), 1u);

    IDirect3DSwapChain9* chain = nullptr;
    ASSERT_EQ(device->GetSwapChain(0, &chain), D3D_OK);
    EXPECT_EQ(RefCount(chain), 1u);
    EXPECT_EQ(RefCount(device), 4u);
    // Back buffers keep their own count; they do not forward to the chain.
    IDirect3DSurface9* again = nullptr;
    ASSERT_EQ(chain->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &again), D3D_OK);
    EXPECT_EQ(again, backBuffer);
    EXPECT_EQ(RefCount(backBuffer), 2u);
    EXPECT_EQ(RefCount(chain), 1u);
    EXPECT_EQ(RefCount(device), 4u);
    again->Release();

    EXPECT_EQ(chain->Release(), 0u);
    EXPECT_EQ(RefCount(device), 3u);
    EXPECT_EQ(backBuffer->Release(), 0u);
    EXPECT_EQ(RefCount(device), 2u);
    EXPECT_EQ(depth->Release(), 0u);
    EXPECT_EQ(RefCount(device), 1u);

    // Released implicit objects are still there and start again at 0.
    ASSERT_EQ(device->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &again), D3D_OK);
    EXPECT_EQ(again, backBuffer);
    EXPECT_EQ(again->Release(), 0u);
}

TEST_F(DeviceRefCountTest, CreatedSurfacesHoldTheDevice) {
    IDirect3DSurface9* target = nullptr;
    ASSERT_EQ(device->CreateRenderTarget(16, 16, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, &target, nullptr),
              D3D_OK);
    EXPECT_EQ(RefCount(target), 1u);
    EXPECT_EQ(RefCount(device), 2u);
    IDirect3DSurface9* depth = nullptr;
    ASSERT_EQ(device->CreateDepthStencilSurface(16, 16, D3DFMT_D16, D3DMULTISAMPLE_NONE, 0, FALSE, &depth, nullptr),
              D3D_OK);
    IDirect3DSurface9* plain = nullptr;
    ASSERT_EQ(device->CreateOffscreenPlainSurface(16, 16, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &plain, nullptr),
              D3D_OK);
    EXPECT_EQ(RefCount(device), 4u);
    EXPECT_EQ(plain->Release(), 0u);
    EXPECT_EQ(depth->Release(), 0u);
    EXPECT_EQ(target->Release(), 0u);
    EXPECT_EQ(RefCount(device), 1u);
}

TEST_F(DeviceRefCountTest, BindingDoesNotChangeReferenceCounts) {
    IDirect3DSurface9* target = nullptr;
    ASSERT_EQ(device->CreateRenderTarget(16, 16, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, &target, nullptr),
              D3D_OK);
    ASSERT_EQ(device->SetRenderTarget(0, target), D3D_OK);
    EXPECT_EQ(RefCount(target), 1u);
    EXPECT_EQ(RefCount(device), 2u);
    // Released while bound: the device keeps it alive without a count, and
    // the device reference goes with the application's last reference.
    EXPECT_EQ(target->Release(), 0u);
    EXPECT_EQ(RefCount(device), 1u);
    IDirect3DSurface9* current = nullptr;
    ASSERT_EQ(device->GetRenderTarget(0, &current), D3D_OK);
    EXPECT_EQ(current, target);
    EXPECT_EQ(RefCount(current), 1u);
    EXPECT_EQ(RefCount(device), 2u);
    EXPECT_EQ(current->Release(), 0u);

    IDirect3DSurface9* depth = nullptr;
    ASSERT_EQ(device->CreateDepthStencilSurface(16, 16, D3DFMT_D16, D3DMULTISAMPLE_NONE, 0, FALSE, &depth, nullptr),
              D3D_OK);
    ASSERT_EQ(device->SetDepthStencilSurface(depth), D3D_OK);
    EXPECT_EQ(RefCount(depth), 1u);
    EXPECT_EQ(depth->Release(), 0u);

    // Rebinding the back buffer drops the last hold on the released target.
    IDirect3DSurface9* backBuffer = nullptr;
    ASSERT_EQ(device->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &backBuffer), D3D_OK);
    ASSERT_EQ(device->SetRenderTarget(0, backBuffer), D3D_OK);
    EXPECT_EQ(RefCount(backBuffer), 1u);
    backBuffer->Release();
    EXPECT_EQ(RefCount(device), 1u);
}

TEST_F(DeviceRefCountTest, GetDeviceAndGetContainerAddReferences) {
    IDirect3DSurface9* backBuffer = nullptr;
    ASSERT_EQ(device->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &backBuffer), D3D_OK);
    IDirect3DDevice9* owner = nullptr;
    ASSERT_EQ(backBuffer->GetDevice(&owner), D3D_OK);
    EXPECT_EQ(owner, device);
    EXPECT_EQ(RefCount(device), 3u);
    owner->Release();
    IDirect3DSwapChain9* chain = nullptr;
    ASSERT_EQ(backBuffer->GetContainer(IID_IDirect3DSwapChain9, reinterpret_cast<void**>(&chain)), D3D_OK);
    EXPECT_EQ(RefCount(chain), 1u);
    EXPECT_EQ(RefCount(device), 3u);
    IDirect3DDevice9* chainDevice = nullptr;
    ASSERT_EQ(chain->GetDevice(&chainDevice), D3D_OK);
    EXPECT_EQ(chainDevice, device);
    chainDevice->Release();
    chain->Release();
    backBuffer->Release();
    EXPECT_EQ(RefCount(device), 1u);
}

TEST_F(DeviceRefCountTest, ExtraReleasesDoNotWrap) {
    IDirect3DSurface9* backBuffer = nullptr;
    ASSERT_EQ(device->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &backBuffer), D3D_OK);
    EXPECT_EQ(backBuffer->Release(), 0u);
    // An application bug: the count stays at 0 and the device is unharmed.
    EXPECT_EQ(backBuffer->Release(), 0u);
    EXPECT_EQ(RefCount(device), 1u);
}

TEST(DeviceLifetimeTest, FinalReleaseFreesBoundAndOwnedObjects) {
    // Runs under LeakSanitizer/valgrind in the sanitizer builds: everything
    // below must be freed by the device's final Release.
    Window window = MakeWindow(32, 32);
    ComPtr<IDirect3D9> d3d = MakeD3D();
    D3DPRESENT_PARAMETERS pp = WindowedParams(window.get());
    pp.EnableAutoDepthStencil = TRUE;
    pp.AutoDepthStencilFormat = D3DFMT_D16;
    pp.BackBufferCount = 3;
    pp.SwapEffect = D3DSWAPEFFECT_FLIP;
    IDirect3DDevice9* device = nullptr;
    ASSERT_EQ(d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, window.get(), D3DCREATE_HARDWARE_VERTEXPROCESSING,
                                &pp, &device),
              D3D_OK);
    IDirect3DSurface9* target = nullptr;
    ASSERT_EQ(device->CreateRenderTarget(8, 8, D3DFMT_R5G6B5, D3DMULTISAMPLE_NONE, 0, TRUE, &target, nullptr),
              D3D_OK);
    ASSERT_EQ(device->SetRenderTarget(0, target), D3D_OK);
    target->Release();
    IDirect3DSurface9* depth = nullptr;
    ASSERT_EQ(device->CreateDepthStencilSurface(8, 8, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, 0, FALSE, &depth, nullptr),
              D3D_OK);
    ASSERT_EQ(device->SetDepthStencilSurface(depth), D3D_OK);
    depth->Release();
    static const GUID kGuid = {0x1, 0x2, 0x3, {0x4, 0x5, 0x6, 0x7, 0x8, 0x9, 0xa, 0xb}};
    // An object outside D3D held as private data of a back buffer: the
    // device's final Release must release it too.
    struct Counted : IUnknown {
        ULONG refs = 1;
        HRESULT STDMETHODCALLTYPE QueryInterface(REFIID, void** out) override {
            *out = nullptr;
            return E_NOINTERFACE;
        }
        ULONG STDMETHODCALLTYPE AddRef() override { return ++refs; }
        ULONG STDMETHODCALLTYPE Release() override { return --refs; }
    } counted;
    IDirect3DSurface9* backBuffer = nullptr;
    ASSERT_EQ(device->GetBackBuffer(0, 2, D3DBACKBUFFER_TYPE_MONO, &backBuffer), D3D_OK);
    ASSERT_EQ(backBuffer->SetPrivateData(kGuid, static_cast<IUnknown*>(&counted), sizeof(IUnknown*), D3DSPD_IUNKNOWN),
              D3D_OK);
    EXPECT_EQ(counted.refs, 2u);
    backBuffer->Release();
    IDirect3DSurface9* plain = nullptr;
    ASSERT_EQ(device->CreateOffscreenPlainSurface(8, 8, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH, &plain, nullptr), D3D_OK);
    plain->Release();
    EXPECT_EQ(device->Release(), 0u);
    EXPECT_EQ(counted.refs, 1u);
}

}  // namespace
