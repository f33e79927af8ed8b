// IDirect3DSurface9 as a COM object and an IDirect3DResource9: QueryInterface,
// GetDevice, private data, priority, GetType, GetContainer, GetDesc.
#include "device_test_support.h"

#include <gtest/gtest.h>

namespace {

using namespace device_test;

const GUID kGuidA = {0x6b1f0a10, 0x1111, 0x4222, {0x83, 0x33, 0x44, 0x44, 0x55, 0x55, 0x66, 0x66}};
const GUID kGuidB = {0x6b1f0a11, 0x1111, 0x4222, {0x83, 0x33, 0x44, 0x44, 0x55, 0x55, 0x66, 0x66}};

class SurfaceResourceTest : public ::testing::Test {
protected:
    DeviceFixture f{64, 48, D3DFMT_X8R8G8B8, D3DFMT_D16};
    ComPtr<IDirect3DSurface9> plain = f.SystemMemorySurface(16, 8, D3DFMT_A8R8G8B8);
};

TEST_F(SurfaceResourceTest, QueryInterfaceAnswersTheSurfaceInterfaces) {
    for (const GUID* iid : {&IID_IUnknown, &IID_IDirect3DResource9, &IID_IDirect3DSurface9}) {
        void* object = nullptr;
        ASSERT_EQ(plain->QueryInterface(*iid, &object), S_OK);
        EXPECT_EQ(object, plain.get());
        EXPECT_EQ(RefCount(plain.get()), 2u);
        static_cast<IUnknown*>(object)->Release();
    }
    for (const GUID* iid : {&IID_IDirect3DTexture9, &IID_IDirect3DBaseTexture9, &IID_IDirect3DDevice9,
                            &IID_IDirect3DSwapChain9, &IID_IDirect3DVolume9}) {
        void* object = reinterpret_cast<void*>(0x1);
        EXPECT_EQ(plain->QueryInterface(*iid, &object), E_NOINTERFACE);
        EXPECT_EQ(object, nullptr);
    }
    EXPECT_EQ(plain->QueryInterface(IID_IUnknown, nullptr), E_POINTER);
    EXPECT_EQ(RefCount(plain.get()), 1u);
}

TEST_F(SurfaceResourceTest, GetDeviceAndGetType) {
    IDirect3DDevice9* device = nullptr;
    ASSERT_EQ(plain->GetDevice(&device), D3D_OK);
    EXPECT_EQ(device, f.device.get());
    device->Release();
    EXPECT_EQ(plain->GetDevice(nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(plain->GetType(), D3DRTYPE_SURFACE);
    plain->PreLoad();  // nothing to do, must not fail
}

TEST_F(SurfaceResourceTest, PriorityIsIgnoredOutsideTheManagedPool) {
    EXPECT_EQ(plain->SetPriority(5), 0u);
    EXPECT_EQ(plain->GetPriority(), 0u);
    ComPtr<IDirect3DSurface9> backBuffer = f.BackBuffer();
    EXPECT_EQ(backBuffer->SetPriority(7), 0u);
    EXPECT_EQ(backBuffer->GetPriority(), 0u);
}

TEST_F(SurfaceResourceTest, PrivateDataRoundTrip) {
    const DWORD data[3] = {0xdeadbeef, 0x01234567, 0x89abcdef};
    ASSERT_EQ(plain->SetPrivateData(kGuidA, data, sizeof data, 0), D3D_OK);
    DWORD size = 0;
    ASSERT_EQ(plain->GetPrivateData(kGuidA, nullptr, &size), D3D_OK);
    EXPECT_EQ(size, sizeof data);
    DWORD out[4] = {};
    size = 4;
    EXPECT_EQ(plain->GetPrivateData(kGuidA, out, &size), D3DERR_MOREDATA);
    EXPECT_EQ(size, sizeof data);
    EXPECT_EQ(out[0], 0u);
    size = sizeof out;
    ASSERT_EQ(plain->GetPrivateData(kGuidA, out, &size), D3D_OK);
    EXPECT_EQ(size, sizeof data);
    EXPECT_EQ(out[0], data[0]);
    EXPECT_EQ(out[2], data[2]);
    EXPECT_EQ(plain->GetPrivateData(kGuidA, out, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(plain->GetPrivateData(kGuidB, out, &size), D3DERR_NOTFOUND);

    // Setting again replaces; zero-length data is allowed.
    const BYTE one = 7;
    ASSERT_EQ(plain->SetPrivateData(kGuidA, &one, 1, 0), D3D_OK);
    size = sizeof out;
    ASSERT_EQ(plain->GetPrivateData(kGuidA, out, &size), D3D_OK);
    EXPECT_EQ(size, 1u);
    ASSERT_EQ(plain->SetPrivateData(kGuidB, nullptr, 0, 0), D3D_OK);
    size = sizeof out;
    ASSERT_EQ(plain->GetPrivateData(kGuidB, out, &size), D3D_OK);
    EXPECT_EQ(size, 0u);
    EXPECT_EQ(plain->SetPrivateData(kGuidB, nullptr, 4, 0), D3DERR_INVALIDCALL);

    ASSERT_EQ(plain->FreePrivateData(kGuidA), D3D_OK);
    EXPECT_EQ(plain->FreePrivateData(kGuidA), D3DERR_NOTFOUND);
    EXPECT_EQ(plain->GetPrivateData(kGuidA, out, &size), D3DERR_NOTFOUND);
}

TEST_F(SurfaceResourceTest, PrivateDataHoldsIUnknownReferences) {
    ComPtr<IDirect3DSurface9> other = f.SystemMemorySurface(4, 4, D3DFMT_X8R8G8B8);
    IUnknown* object = other.get();
    EXPECT_EQ(plain->SetPrivateData(kGuidA, object, 4, D3DSPD_IUNKNOWN), D3DERR_INVALIDCALL);
    ASSERT_EQ(plain->SetPrivateData(kGuidA, object, sizeof(IUnknown*), D3DSPD_IUNKNOWN), D3D_OK);
    EXPECT_EQ(RefCount(object), 2u);
    // Getting it back adds a reference.
    IUnknown* got = nullptr;
    DWORD size = sizeof got;
    ASSERT_EQ(plain->GetPrivateData(kGuidA, &got, &size), D3D_OK);
    EXPECT_EQ(got, object);
    EXPECT_EQ(size, sizeof(IUnknown*));
    EXPECT_EQ(RefCount(object), 3u);
    got->Release();
    // Replacing, freeing and destroying the owner release it.
    ASSERT_EQ(plain->SetPrivateData(kGuidA, &size, sizeof size, 0), D3D_OK);
    EXPECT_EQ(RefCount(object), 1u);
    ASSERT_EQ(plain->SetPrivateData(kGuidB, object, sizeof(IUnknown*), D3DSPD_IUNKNOWN), D3D_OK);
    ASSERT_EQ(plain->FreePrivateData(kGuidB), D3D_OK);
    EXPECT_EQ(RefCount(object), 1u);
    ASSERT_EQ(plain->SetPrivateData(kGuidB, object, sizeof(IUnknown*), D3DSPD_IUNKNOWN), D3D_OK);
    EXPECT_EQ(RefCount(object), 2u);
    plain.reset();
    EXPECT_EQ(RefCount(object), 1u);
}

TEST_F(SurfaceResourceTest, GetContainer) {
    // Standalone surfaces and the automatic depth stencil surface: the device.
    IDirect3DSurface9* depth = nullptr;
    ASSERT_EQ(f.device->GetDepthStencilSurface(&depth), D3D_OK);
    ComPtr<IDirect3DSurface9> depthRef(depth);
    for (IDirect3DSurface9* surface : {plain.get(), depth}) {
        void* container = nullptr;
        ASSERT_EQ(surface->GetContainer(IID_IDirect3DDevice9, &container), D3D_OK);
        EXPECT_EQ(container, f.device.get());
        static_cast<IUnknown*>(container)->Release();
        container = reinterpret_cast<void*>(0x1);
        EXPECT_EQ(surface->GetContainer(IID_IDirect3DSwapChain9, &container), E_NOINTERFACE);
        EXPECT_EQ(container, nullptr);
    }
    // Back buffers: their swap chain.
    ComPtr<IDirect3DSurface9> backBuffer = f.BackBuffer();
    IDirect3DSwapChain9* chain = nullptr;
    ASSERT_EQ(f.device->GetSwapChain(0, &chain), D3D_OK);
    void* container = nullptr;
    ASSERT_EQ(backBuffer->GetContainer(IID_IDirect3DSwapChain9, &container), D3D_OK);
    EXPECT_EQ(container, chain);
    static_cast<IUnknown*>(container)->Release();
    ASSERT_EQ(backBuffer->GetContainer(IID_IUnknown, &container), D3D_OK);
    EXPECT_EQ(container, static_cast<IUnknown*>(chain));
    static_cast<IUnknown*>(container)->Release();
    EXPECT_EQ(backBuffer->GetContainer(IID_IDirect3DDevice9, &container), E_NOINTERFACE);
    EXPECT_EQ(backBuffer->GetContainer(IID_IDirect3DSwapChain9, nullptr), D3DERR_INVALIDCALL);
    chain->Release();
}

TEST_F(SurfaceResourceTest, GetDescDescribesEachKind) {
    D3DSURFACE_DESC desc;
    ASSERT_EQ(plain->GetDesc(&desc), D3D_OK);
    EXPECT_EQ(desc.Format, D3DFMT_A8R8G8B8);
    EXPECT_EQ(desc.Type, D3DRTYPE_SURFACE);
    EXPECT_EQ(desc.Usage, 0u);
    EXPECT_EQ(desc.Pool, D3DPOOL_SYSTEMMEM);
    EXPECT_EQ(desc.MultiSampleType, D3DMULTISAMPLE_NONE);
    EXPECT_EQ(desc.MultiSampleQuality, 0u);
    EXPECT_EQ(desc.Width, 16u);
    EXPECT_EQ(desc.Height, 8u);
    EXPECT_EQ(plain->GetDesc(nullptr), D3DERR_INVALIDCALL);

    IDirect3DSurface9* target = nullptr;
    ASSERT_EQ(f.device->CreateRenderTarget(8, 4, D3DFMT_R5G6B5, D3DMULTISAMPLE_NONE, 0, FALSE, &target, nullptr),
              D3D_OK);
    ASSERT_EQ(target->GetDesc(&desc), D3D_OK);
    EXPECT_EQ(desc.Usage, DWORD(D3DUSAGE_RENDERTARGET));
    EXPECT_EQ(desc.Pool, D3DPOOL_DEFAULT);
    EXPECT_EQ(desc.Format, D3DFMT_R5G6B5);
    target->Release();

    IDirect3DSurface9* depth = nullptr;
    ASSERT_EQ(f.device->CreateDepthStencilSurface(8, 4, D3DFMT_D24X8, D3DMULTISAMPLE_NONE, 0, TRUE, &depth, nullptr),
              D3D_OK);
    ASSERT_EQ(depth->GetDesc(&desc), D3D_OK);
    EXPECT_EQ(desc.Usage, DWORD(D3DUSAGE_DEPTHSTENCIL));
    EXPECT_EQ(desc.Pool, D3DPOOL_DEFAULT);
    EXPECT_EQ(desc.Format, D3DFMT_D24X8);
    depth->Release();
}

}  // namespace
