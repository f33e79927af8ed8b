// Render targets, depth stencil surface, viewport and scissor rect.
#include "device_test_support.h"

#include <gtest/gtest.h>

#include <limits>

namespace {

using namespace device_test;

class RenderTargetTest : public ::testing::Test {
protected:
    DeviceFixture f{64, 48, D3DFMT_X8R8G8B8, D3DFMT_D24S8};
    IDirect3DDevice9* device = f.device.get();

    ComPtr<IDirect3DSurface9> NewTarget(UINT w, UINT h) {
        IDirect3DSurface9* surface = nullptr;
        EXPECT_EQ(device->CreateRenderTarget(w, h, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, TRUE, &surface, nullptr),
                  D3D_OK);
        return ComPtr<IDirect3DSurface9>(surface);
    }
    D3DVIEWPORT9 Viewport() {
        D3DVIEWPORT9 vp{};
        EXPECT_EQ(device->GetViewport(&vp), D3D_OK);
        return vp;
    }
    RECT Scissor() {
        RECT r{};
        EXPECT_EQ(device->GetScissorRect(&r), D3D_OK);
        return r;
    }
};

TEST_F(RenderTargetTest, DefaultsCoverTheBackBuffer) {
    const D3DVIEWPORT9 vp = Viewport();
    EXPECT_EQ(vp.X, 0u);
    EXPECT_EQ(vp.Y, 0u);
    EXPECT_EQ(vp.Width, 64u);
    EXPECT_EQ(vp.Height, 48u);
    EXPECT_EQ(vp.MinZ, 0.0f);
    EXPECT_EQ(vp.MaxZ, 1.0f);
    const RECT scissor = Scissor();
    EXPECT_EQ(scissor.left, 0);
    EXPECT_EQ(scissor.top, 0);
    EXPECT_EQ(scissor.right, 64);
    EXPECT_EQ(scissor.bottom, 48);
}

TEST_F(RenderTargetTest, SetRenderTargetResetsViewportAndScissor) {
    const D3DVIEWPORT9 small = {1, 2, 10, 10, 0.25f, 0.75f};
    ASSERT_EQ(device->SetViewport(&small), D3D_OK);
    const RECT scissor = {1, 2, 3, 4};
    ASSERT_EQ(device->SetScissorRect(&scissor), D3D_OK);
    ComPtr<IDirect3DSurface9> target = NewTarget(32, 16);
    ASSERT_EQ(device->SetRenderTarget(0, target.get()), D3D_OK);
    const D3DVIEWPORT9 vp = Viewport();
    EXPECT_EQ(vp.X, 0u);
    EXPECT_EQ(vp.Y, 0u);
    EXPECT_EQ(vp.Width, 32u);
    EXPECT_EQ(vp.Height, 16u);
    EXPECT_EQ(vp.MinZ, 0.0f);
    EXPECT_EQ(vp.MaxZ, 1.0f);
    const RECT reset = Scissor();
    EXPECT_EQ(reset.right, 32);
    EXPECT_EQ(reset.bottom, 16);
    IDirect3DSurface9* current = nullptr;
    ASSERT_EQ(device->GetRenderTarget(0, &current), D3D_OK);
    EXPECT_EQ(current, target.get());
    current->Release();
}

TEST_F(RenderTargetTest, SetRenderTargetRejects) {
    EXPECT_EQ(device->SetRenderTarget(0, nullptr), D3DERR_INVALIDCALL);
    ComPtr<IDirect3DSurface9> target = NewTarget(8, 8);
    D3DCAPS9 caps;
    ASSERT_EQ(device->GetDeviceCaps(&caps), D3D_OK);
    EXPECT_EQ(device->SetRenderTarget(caps.NumSimultaneousRTs, target.get()), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->SetRenderTarget(4, target.get()), D3DERR_INVALIDCALL);
    ComPtr<IDirect3DSurface9> plain = f.SystemMemorySurface(8, 8, D3DFMT_A8R8G8B8);
    EXPECT_EQ(device->SetRenderTarget(0, plain.get()), D3DERR_INVALIDCALL);
    IDirect3DSurface9* depth = nullptr;
    ASSERT_EQ(device->GetDepthStencilSurface(&depth), D3D_OK);
    EXPECT_EQ(device->SetRenderTarget(0, depth), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->SetDepthStencilSurface(target.get()), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->SetDepthStencilSurface(plain.get()), D3DERR_INVALIDCALL);
    depth->Release();
    // Nothing changed: the back buffer is still the target.
    ComPtr<IDirect3DSurface9> backBuffer = f.BackBuffer();
    IDirect3DSurface9* current = nullptr;
    ASSERT_EQ(device->GetRenderTarget(0, &current), D3D_OK);
    EXPECT_EQ(current, backBuffer.get());
    current->Release();
}

TEST_F(RenderTargetTest, GetRenderTargetRejects) {
    IDirect3DSurface9* surface = reinterpret_cast<IDirect3DSurface9*>(0x1);
    EXPECT_EQ(device->GetRenderTarget(4, &surface), D3DERR_INVALIDCALL);
    EXPECT_EQ(surface, nullptr);
    EXPECT_EQ(device->GetRenderTarget(0, nullptr), D3DERR_INVALIDCALL);
}

TEST_F(RenderTargetTest, DepthStencilCanBeUnsetAndReplaced) {
    IDirect3DSurface9* original = nullptr;
    ASSERT_EQ(device->GetDepthStencilSurface(&original), D3D_OK);
    ASSERT_EQ(device->SetDepthStencilSurface(nullptr), D3D_OK);
    IDirect3DSurface9* surface = reinterpret_cast<IDirect3DSurface9*>(0x1);
    EXPECT_EQ(device->GetDepthStencilSurface(&surface), D3DERR_NOTFOUND);
    EXPECT_EQ(surface, nullptr);
    EXPECT_EQ(device->GetDepthStencilSurface(nullptr), D3DERR_INVALIDCALL);

    IDirect3DSurface9* created = nullptr;
    ASSERT_EQ(device->CreateDepthStencilSurface(64, 48, D3DFMT_D16, D3DMULTISAMPLE_NONE, 0, FALSE, &created, nullptr),
              D3D_OK);
    ASSERT_EQ(device->SetDepthStencilSurface(created), D3D_OK);
    ASSERT_EQ(device->GetDepthStencilSurface(&surface), D3D_OK);
    EXPECT_EQ(surface, created);
    surface->Release();
    created->Release();
    ASSERT_EQ(device->SetDepthStencilSurface(original), D3D_OK);
    original->Release();
    // Clears again reach the automatic surface.
    EXPECT_EQ(device->Clear(0, nullptr, D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, 0, 0.5f, 1), D3D_OK);
}

TEST_F(RenderTargetTest, ViewportMustFitTheRenderTarget) {
    const D3DVIEWPORT9 good[] = {{0, 0, 64, 48, 0.0f, 1.0f}, {63, 47, 1, 1, 0.0f, 0.0f}, {10, 10, 0, 0, 1.0f, 1.0f},
                                 {0, 0, 64, 48, 0.9f, 0.1f}};
    for (const D3DVIEWPORT9& vp : good) {
        EXPECT_EQ(device->SetViewport(&vp), D3D_OK) << vp.X << "," << vp.Y << " " << vp.Width << "x" << vp.Height;
        const D3DVIEWPORT9 got = Viewport();
        EXPECT_EQ(std::memcmp(&got, &vp, sizeof vp), 0);
    }
    const D3DVIEWPORT9 reference = {2, 3, 4, 5, 0.0f, 1.0f};
    ASSERT_EQ(device->SetViewport(&reference), D3D_OK);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const D3DVIEWPORT9 bad[] = {{60, 0, 10, 10, 0.0f, 1.0f},  {0, 40, 10, 10, 0.0f, 1.0f},
                                {0, 0, 65, 48, 0.0f, 1.0f},   {0, 0, 64, 49, 0.0f, 1.0f},
                                {0xffffffffu, 0, 2, 2, 0, 1}, {0, 0, 0xffffffffu, 2, 0, 1},
                                {0, 0, 8, 8, -0.5f, 1.0f},    {0, 0, 8, 8, 0.0f, 1.5f},
                                {0, 0, 8, 8, nan, 1.0f}};
    for (const D3DVIEWPORT9& vp : bad) {
        EXPECT_EQ(device->SetViewport(&vp), D3DERR_INVALIDCALL)
            << vp.X << "," << vp.Y << " " << vp.Width << "x" << vp.Height << " z " << vp.MinZ << ".." << vp.MaxZ;
    }
    EXPECT_EQ(device->SetViewport(nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->GetViewport(nullptr), D3DERR_INVALIDCALL);
    const D3DVIEWPORT9 kept = Viewport();
    EXPECT_EQ(std::memcmp(&kept, &reference, sizeof kept), 0);
}

TEST_F(RenderTargetTest, ViewportIsCheckedAgainstTheCurrentTarget) {
    ComPtr<IDirect3DSurface9> target = NewTarget(16, 16);
    ASSERT_EQ(device->SetRenderTarget(0, target.get()), D3D_OK);
    const D3DVIEWPORT9 wide = {0, 0, 32, 16, 0.0f, 1.0f};
    EXPECT_EQ(device->SetViewport(&wide), D3DERR_INVALIDCALL);
    const D3DVIEWPORT9 fits = {0, 0, 16, 16, 0.0f, 1.0f};
    EXPECT_EQ(device->SetViewport(&fits), D3D_OK);
}

TEST_F(RenderTargetTest, ScissorRectIsStoredAsGiven) {
    const RECT rects[] = {{1, 2, 3, 4}, {10, 10, 5, 5}, {-5, -5, 1000, 1000}};
    for (const RECT& r : rects) {
        ASSERT_EQ(device->SetScissorRect(&r), D3D_OK);
        const RECT got = Scissor();
        EXPECT_EQ(std::memcmp(&got, &r, sizeof r), 0);
    }
    EXPECT_EQ(device->SetScissorRect(nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->GetScissorRect(nullptr), D3DERR_INVALIDCALL);
}

TEST_F(RenderTargetTest, ClearGoesToTheCurrentTarget) {
    ComPtr<IDirect3DSurface9> target = NewTarget(8, 8);
    ComPtr<IDirect3DSurface9> backBuffer = f.BackBuffer();
    RenderTargetReader reader(device, backBuffer.get(), 4);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff00ff00, 1.0f, 0), D3D_OK);
    ASSERT_EQ(device->SetRenderTarget(0, target.get()), D3D_OK);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    EXPECT_EQ(ReadRawPixel(target.get(), 7, 7, 4), 0xffff0000u);
    reader.Update();
    EXPECT_EQ(reader.At(0, 0), 0xff00ff00u);
}

}  // namespace
