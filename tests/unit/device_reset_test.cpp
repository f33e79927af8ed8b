// Reset: rebuilding the implicit swap chain with new parameters, and the
// references that keep it from running.
#include "device_test_support.h"

#include <gtest/gtest.h>

namespace {

using namespace device_test;

class DeviceResetTest : public ::testing::Test {
protected:
    DeviceFixture f{64, 48, D3DFMT_X8R8G8B8, D3DFMT_D24S8};
    IDirect3DDevice9* device = f.device.get();

    D3DPRESENT_PARAMETERS Params(UINT w, UINT h) {
        D3DPRESENT_PARAMETERS pp = WindowedParams(f.window.get());
        pp.BackBufferWidth = w;
        pp.BackBufferHeight = h;
        return pp;
    }
};

TEST_F(DeviceResetTest, ResetRebuildsTheSwapChainAndState) {
    ASSERT_EQ(device->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE), D3D_OK);
    ASSERT_EQ(device->BeginScene(), D3D_OK);
    D3DPRESENT_PARAMETERS pp = Params(32, 16);
    pp.BackBufferFormat = D3DFMT_R5G6B5;
    ASSERT_EQ(device->Reset(&pp), D3D_OK);
    EXPECT_EQ(pp.BackBufferCount, 1u);
    ComPtr<IDirect3DSurface9> backBuffer = f.BackBuffer();
    D3DSURFACE_DESC desc;
    ASSERT_EQ(backBuffer->GetDesc(&desc), D3D_OK);
    EXPECT_EQ(desc.Width, 32u);
    EXPECT_EQ(desc.Height, 16u);
    EXPECT_EQ(desc.Format, D3DFMT_R5G6B5);
    // No automatic depth buffer any more, and states are back to defaults.
    IDirect3DSurface9* depth = reinterpret_cast<IDirect3DSurface9*>(0x1);
    EXPECT_EQ(device->GetDepthStencilSurface(&depth), D3DERR_NOTFOUND);
    DWORD value = 0;
    ASSERT_EQ(device->GetRenderState(D3DRS_CULLMODE, &value), D3D_OK);
    EXPECT_EQ(value, DWORD(D3DCULL_CCW));
    ASSERT_EQ(device->GetRenderState(D3DRS_ZENABLE, &value), D3D_OK);
    EXPECT_EQ(value, DWORD(D3DZB_FALSE));
    D3DVIEWPORT9 vp;
    ASSERT_EQ(device->GetViewport(&vp), D3D_OK);
    EXPECT_EQ(vp.Width, 32u);
    EXPECT_EQ(device->BeginScene(), D3D_OK);  // the scene ended with Reset
    EXPECT_EQ(device->EndScene(), D3D_OK);
    EXPECT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffffffff, 1.0f, 0), D3D_OK);
}

TEST_F(DeviceResetTest, HeldImplicitObjectsBlockReset) {
    D3DPRESENT_PARAMETERS pp = Params(32, 16);
    {
        ComPtr<IDirect3DSurface9> backBuffer = f.BackBuffer();
        EXPECT_EQ(device->Reset(&pp), D3DERR_INVALIDCALL);
    }
    {
        IDirect3DSurface9* depth = nullptr;
        ASSERT_EQ(device->GetDepthStencilSurface(&depth), D3D_OK);
        EXPECT_EQ(device->Reset(&pp), D3DERR_INVALIDCALL);
        depth->Release();
    }
    {
        IDirect3DSwapChain9* chain = nullptr;
        ASSERT_EQ(device->GetSwapChain(0, &chain), D3D_OK);
        EXPECT_EQ(device->Reset(&pp), D3DERR_INVALIDCALL);
        chain->Release();
    }
    EXPECT_EQ(device->Reset(&pp), D3D_OK);
}

TEST_F(DeviceResetTest, DefaultPoolResourcesBlockResetUnlessOnlyBound) {
    D3DPRESENT_PARAMETERS pp = Params(32, 16);
    IDirect3DSurface9* target = nullptr;
    ASSERT_EQ(device->CreateRenderTarget(8, 8, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, &target, nullptr),
              D3D_OK);
    EXPECT_EQ(device->Reset(&pp), D3DERR_INVALIDCALL);
    // System memory survives Reset.
    ComPtr<IDirect3DSurface9> plain = f.SystemMemorySurface(8, 8, D3DFMT_A8R8G8B8);
    ASSERT_EQ(device->SetRenderTarget(0, target), D3D_OK);
    target->Release();  // only the device holds it now
    EXPECT_EQ(device->Reset(&pp), D3D_OK);
    EXPECT_EQ(RefCount(device), 2u);  // the system memory surface
}

TEST_F(DeviceResetTest, InvalidParametersFailAndLeaveThemUnchanged) {
    D3DPRESENT_PARAMETERS pp = Params(32, 16);
    pp.BackBufferCount = 9;
    const D3DPRESENT_PARAMETERS before = pp;
    EXPECT_EQ(device->Reset(&pp), D3DERR_INVALIDCALL);
    EXPECT_TRUE(SamePresentParameters(pp, before));
    EXPECT_EQ(device->Reset(nullptr), D3DERR_INVALIDCALL);
    // The old swap chain is intact.
    ComPtr<IDirect3DSurface9> backBuffer = f.BackBuffer();
    D3DSURFACE_DESC desc;
    ASSERT_EQ(backBuffer->GetDesc(&desc), D3D_OK);
    EXPECT_EQ(desc.Width, 64u);
}

}  // namespace
