// Present and GetFrontBufferData: what a headless window shows, rectangles,
// stretching, format conversion, swap effects and the invalid calls.
#include "device_test_support.h"

#include <gtest/gtest.h>

#include <vector>

namespace {

using namespace device_test;

// The front buffer of a device's swap chain, read into a window-sized
// A8R8G8B8 system memory surface.
class FrontBuffer {
public:
    FrontBuffer(IDirect3DDevice9* device, UINT width, UINT height) : device_(device), width_(width) {
        IDirect3DSurface9* surface = nullptr;
        EXPECT_EQ(device->CreateOffscreenPlainSurface(width, height, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &surface,
                                                      nullptr),
                  D3D_OK);
        surface_.reset(surface);
    }
    HRESULT Read() {
        const HRESULT hr = device_->GetFrontBufferData(0, surface_.get());
        return hr;
    }
    DWORD At(UINT x, UINT y) const { return DWORD(ReadRawPixel(surface_.get(), x, y, 4)); }
    IDirect3DSurface9* Surface() const { return surface_.get(); }

private:
    IDirect3DDevice9* device_;
    UINT width_;
    ComPtr<IDirect3DSurface9> surface_;
};

void ClearRect(IDirect3DDevice9* device, LONG x1, LONG y1, LONG x2, LONG y2, D3DCOLOR color) {
    const D3DRECT rect = {x1, y1, x2, y2};
    ASSERT_EQ(device->Clear(1, &rect, D3DCLEAR_TARGET, color, 1.0f, 0), D3D_OK);
}

TEST(PresentTest, FrontBufferIsBlackBeforeTheFirstPresent) {
    DeviceFixture f(32, 16);
    FrontBuffer front(f.device.get(), 32, 16);
    ASSERT_EQ(front.Read(), D3D_OK);
    EXPECT_EQ(front.At(0, 0), 0xff000000u);
    EXPECT_EQ(front.At(31, 15), 0xff000000u);
}

TEST(PresentTest, PresentedFrameReadsBackEverywhere) {
    DeviceFixture f(64, 48);
    ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff00ff00, 1.0f, 0), D3D_OK);
    ASSERT_EQ(f.device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    FrontBuffer front(f.device.get(), 64, 48);
    ASSERT_EQ(front.Read(), D3D_OK);
    for (UINT y = 0; y < 48; ++y) {
        for (UINT x = 0; x < 64; ++x) ASSERT_EQ(front.At(x, y), 0xff00ff00u) << x << "," << y;
    }
}

TEST(PresentTest, AlphaIsOpaqueInTheFrontBuffer) {
    DeviceFixture f(8, 8);
    ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_TARGET, 0x20406080, 1.0f, 0), D3D_OK);
    ASSERT_EQ(f.device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    FrontBuffer front(f.device.get(), 8, 8);
    ASSERT_EQ(front.Read(), D3D_OK);
    EXPECT_EQ(front.At(3, 3), 0xff406080u);
}

TEST(PresentTest, DesktopSizedSurfaceGetsTheWindowAtTheOrigin) {
    DeviceFixture f(64, 48);
    ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffabcdef, 1.0f, 0), D3D_OK);
    ASSERT_EQ(f.device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    D3DDISPLAYMODE mode;
    ASSERT_EQ(f.device->GetDisplayMode(0, &mode), D3D_OK);
    FrontBuffer desktop(f.device.get(), mode.Width, mode.Height);
    ASSERT_EQ(desktop.Read(), D3D_OK);
    EXPECT_EQ(desktop.At(0, 0), 0xffabcdefu);
    EXPECT_EQ(desktop.At(63, 47), 0xffabcdefu);
    EXPECT_EQ(desktop.At(64, 47), 0xff000000u);
    EXPECT_EQ(desktop.At(63, 48), 0xff000000u);
    EXPECT_EQ(desktop.At(mode.Width - 1, mode.Height - 1), 0xff000000u);
}

TEST(PresentTest, GetFrontBufferDataRejects) {
    DeviceFixture f(32, 16);
    ASSERT_EQ(f.device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    IDirect3DDevice9* device = f.device.get();
    const auto make = [&](UINT w, UINT h, D3DFORMAT format, D3DPOOL pool) {
        IDirect3DSurface9* surface = nullptr;
        EXPECT_EQ(device->CreateOffscreenPlainSurface(w, h, format, pool, &surface, nullptr), D3D_OK);
        return ComPtr<IDirect3DSurface9>(surface);
    };
    EXPECT_EQ(device->GetFrontBufferData(0, make(32, 16, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM).get()),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(device->GetFrontBufferData(0, make(32, 16, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH).get()),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(device->GetFrontBufferData(0, make(32, 16, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT).get()),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(device->GetFrontBufferData(0, make(31, 16, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM).get()),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(device->GetFrontBufferData(0, make(32, 15, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM).get()),
              D3DERR_INVALIDCALL);
    ComPtr<IDirect3DSurface9> good = make(32, 16, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
    EXPECT_EQ(device->GetFrontBufferData(1, good.get()), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->GetFrontBufferData(0, nullptr), D3DERR_INVALIDCALL);
    D3DLOCKED_RECT locked;
    ASSERT_EQ(good->LockRect(&locked, nullptr, 0), D3D_OK);
    EXPECT_EQ(device->GetFrontBufferData(0, good.get()), D3DERR_INVALIDCALL);
    ASSERT_EQ(good->UnlockRect(), D3D_OK);
    EXPECT_EQ(device->GetFrontBufferData(0, good.get()), D3D_OK);
}

TEST(PresentTest, BackBufferIsStretchedToTheClientArea) {
    // A 16x8 back buffer on a 64x32 window: each back buffer pixel covers 4x4.
    Window window = MakeWindow(64, 32);
    ComPtr<IDirect3D9> d3d = MakeD3D();
    D3DPRESENT_PARAMETERS pp = WindowedParams(window.get());
    pp.BackBufferWidth = 16;
    pp.BackBufferHeight = 8;
    pp.BackBufferFormat = D3DFMT_X8R8G8B8;
    ComPtr<IDirect3DDevice9> device = MakeDevice(d3d.get(), window.get(), pp);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff0000ff, 1.0f, 0), D3D_OK);
    ClearRect(device.get(), 0, 0, 8, 4, 0xffff0000);  // top-left quadrant red
    ClearRect(device.get(), 15, 7, 16, 8, 0xff00ff00);  // bottom-right pixel green
    ASSERT_EQ(device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    FrontBuffer front(device.get(), 64, 32);
    ASSERT_EQ(front.Read(), D3D_OK);
    EXPECT_EQ(front.At(0, 0), 0xffff0000u);
    EXPECT_EQ(front.At(31, 15), 0xffff0000u);
    EXPECT_EQ(front.At(32, 15), 0xff0000ffu);
    EXPECT_EQ(front.At(31, 16), 0xff0000ffu);
    EXPECT_EQ(front.At(60, 28), 0xff00ff00u);
    EXPECT_EQ(front.At(63, 31), 0xff00ff00u);
    EXPECT_EQ(front.At(59, 31), 0xff0000ffu);
}

TEST(PresentTest, SourceAndDestRectsSelectAndPlace) {
    DeviceFixture f(64, 48, D3DFMT_X8R8G8B8, D3DFMT_UNKNOWN, 0, D3DSWAPEFFECT_COPY);
    IDirect3DDevice9* device = f.device.get();
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff101010, 1.0f, 0), D3D_OK);
    ASSERT_EQ(device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff202020, 1.0f, 0), D3D_OK);
    ClearRect(device, 0, 0, 4, 4, 0xffff0000);
    // Source (0,0)-(4,4) onto dest (10,20)-(18,28): red, doubled; the rest
    // of the window keeps the previous frame.
    const RECT source = {0, 0, 4, 4};
    const RECT dest = {10, 20, 18, 28};
    ASSERT_EQ(device->Present(&source, &dest, nullptr, nullptr), D3D_OK);
    FrontBuffer front(device, 64, 48);
    ASSERT_EQ(front.Read(), D3D_OK);
    EXPECT_EQ(front.At(10, 20), 0xffff0000u);
    EXPECT_EQ(front.At(17, 27), 0xffff0000u);
    EXPECT_EQ(front.At(18, 27), 0xff101010u);
    EXPECT_EQ(front.At(9, 20), 0xff101010u);
    EXPECT_EQ(front.At(0, 0), 0xff101010u);
    // Rectangles past the edges are clipped, inverted ones present nothing.
    const RECT beyond = {-100, -100, 1000, 1000};
    ASSERT_EQ(device->Present(&beyond, &beyond, nullptr, nullptr), D3D_OK);
    ASSERT_EQ(front.Read(), D3D_OK);
    EXPECT_EQ(front.At(0, 0), 0xffff0000u);
    EXPECT_EQ(front.At(63, 47), 0xff202020u);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff303030, 1.0f, 0), D3D_OK);
    const RECT inverted = {10, 10, 0, 0};
    ASSERT_EQ(device->Present(&inverted, nullptr, nullptr, nullptr), D3D_OK);
    ASSERT_EQ(front.Read(), D3D_OK);
    EXPECT_EQ(front.At(30, 30), 0xff202020u);
}

TEST(PresentTest, DestWindowOverridePresentsToAnotherWindow) {
    DeviceFixture a(32, 32);
    DeviceFixture b(16, 16);
    ASSERT_EQ(b.device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff0000ff, 1.0f, 0), D3D_OK);
    ASSERT_EQ(b.device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    // Device A presents into window B: B's image changes, A's does not.
    ASSERT_EQ(a.device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    ASSERT_EQ(a.device->Present(nullptr, nullptr, b.window.get(), nullptr), D3D_OK);
    FrontBuffer frontA(a.device.get(), 32, 32);
    ASSERT_EQ(frontA.Read(), D3D_OK);
    EXPECT_EQ(frontA.At(5, 5), 0xff000000u);
    FrontBuffer frontB(b.device.get(), 16, 16);
    ASSERT_EQ(frontB.Read(), D3D_OK);
    EXPECT_EQ(frontB.At(5, 5), 0xffff0000u);
    EXPECT_EQ(frontB.At(15, 15), 0xffff0000u);
}

TEST(PresentTest, BackBufferFormatsAreConverted) {
    struct Case {
        D3DFORMAT format;
        D3DCOLOR clear, shown;
    } cases[] = {{D3DFMT_R5G6B5, 0xffff0000, 0xffff0000},
                 {D3DFMT_R5G6B5, 0xff00ff00, 0xff00ff00},
                 {D3DFMT_X1R5G5B5, 0xff0000ff, 0xff0000ff},
                 {D3DFMT_A1R5G5B5, 0x00ffffff, 0xffffffff},
                 {D3DFMT_A2R10G10B10, 0xff804020, 0xff804020}};
    for (const Case& c : cases) {
        DeviceFixture f(8, 8, c.format);
        ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_TARGET, c.clear, 1.0f, 0), D3D_OK);
        ASSERT_EQ(f.device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
        FrontBuffer front(f.device.get(), 8, 8);
        ASSERT_EQ(front.Read(), D3D_OK);
        EXPECT_EQ(front.At(4, 4), c.shown) << c.format;
    }
}

TEST(PresentTest, CopyKeepsTheBackBuffer) {
    DeviceFixture f(8, 8, D3DFMT_A8R8G8B8, D3DFMT_UNKNOWN, D3DPRESENTFLAG_LOCKABLE_BACKBUFFER, D3DSWAPEFFECT_COPY);
    ComPtr<IDirect3DSurface9> backBuffer = f.BackBuffer();
    ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff123456, 1.0f, 0), D3D_OK);
    ASSERT_EQ(f.device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    EXPECT_EQ(ReadRawPixel(backBuffer.get(), 2, 2, 4), 0xff123456u);
}

TEST(PresentTest, FlipRotatesTheBuffers) {
    // Two back buffers: after each Present back buffer 0 becomes the front
    // buffer and the old front buffer becomes back buffer 1.
    DeviceFixture f(8, 8, D3DFMT_A8R8G8B8, D3DFMT_UNKNOWN, D3DPRESENTFLAG_LOCKABLE_BACKBUFFER, D3DSWAPEFFECT_FLIP, 2);
    ComPtr<IDirect3DSurface9> first = f.BackBuffer(0);
    ComPtr<IDirect3DSurface9> second = f.BackBuffer(1);
    FrontBuffer front(f.device.get(), 8, 8);
    ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);  // renders to bb 0
    ASSERT_EQ(f.device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    ASSERT_EQ(front.Read(), D3D_OK);
    EXPECT_EQ(front.At(0, 0), 0xffff0000u);
    ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff00ff00, 1.0f, 0), D3D_OK);
    ASSERT_EQ(f.device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    ASSERT_EQ(front.Read(), D3D_OK);
    EXPECT_EQ(front.At(0, 0), 0xff00ff00u);
    // Red was the front buffer before the second flip: now back buffer 1.
    EXPECT_EQ(ReadRawPixel(second.get(), 0, 0, 4), 0xffff0000u);
    // The surfaces the application holds are still the back buffers.
    ComPtr<IDirect3DSurface9> firstAgain = f.BackBuffer(0);
    EXPECT_EQ(firstAgain.get(), first.get());
}

TEST(PresentTest, SingleBufferFlipGetsThePreviousFrame) {
    DeviceFixture f(8, 8, D3DFMT_A8R8G8B8, D3DFMT_UNKNOWN, D3DPRESENTFLAG_LOCKABLE_BACKBUFFER, D3DSWAPEFFECT_FLIP);
    ComPtr<IDirect3DSurface9> backBuffer = f.BackBuffer();
    ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    ASSERT_EQ(f.device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff00ff00, 1.0f, 0), D3D_OK);
    ASSERT_EQ(f.device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    EXPECT_EQ(ReadRawPixel(backBuffer.get(), 0, 0, 4), 0xffff0000u);
}

TEST(PresentTest, PresentInsideASceneRendering_toTheBackBufferFails) {
    DeviceFixture f(8, 8);
    ASSERT_EQ(f.device->BeginScene(), D3D_OK);
    EXPECT_EQ(f.device->Present(nullptr, nullptr, nullptr, nullptr), D3DERR_INVALIDCALL);
    // With another render target current, presenting inside the scene is fine.
    IDirect3DSurface9* target = nullptr;
    ASSERT_EQ(f.device->CreateRenderTarget(8, 8, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, &target, nullptr),
              D3D_OK);
    ComPtr<IDirect3DSurface9> targetRef(target);
    ASSERT_EQ(f.device->SetRenderTarget(0, target), D3D_OK);
    EXPECT_EQ(f.device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    ASSERT_EQ(f.device->EndScene(), D3D_OK);
    ComPtr<IDirect3DSurface9> backBuffer = f.BackBuffer();
    ASSERT_EQ(f.device->SetRenderTarget(0, backBuffer.get()), D3D_OK);
    EXPECT_EQ(f.device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
}

TEST(PresentTest, PresentWithALockedBackBufferFails) {
    DeviceFixture f(8, 8, D3DFMT_A8R8G8B8, D3DFMT_UNKNOWN, D3DPRESENTFLAG_LOCKABLE_BACKBUFFER);
    ComPtr<IDirect3DSurface9> backBuffer = f.BackBuffer();
    D3DLOCKED_RECT locked;
    ASSERT_EQ(backBuffer->LockRect(&locked, nullptr, 0), D3D_OK);
    EXPECT_EQ(f.device->Present(nullptr, nullptr, nullptr, nullptr), D3DERR_INVALIDCALL);
    ASSERT_EQ(backBuffer->UnlockRect(), D3D_OK);
    EXPECT_EQ(f.device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
}

TEST(PresentTest, SwapChainPresentChecksFlags) {
    DeviceFixture f(8, 8);
    IDirect3DSwapChain9* chain = nullptr;
    ASSERT_EQ(f.device->GetSwapChain(0, &chain), D3D_OK);
    ComPtr<IDirect3DSwapChain9> chainRef(chain);
    EXPECT_EQ(chain->Present(nullptr, nullptr, nullptr, nullptr, D3DPRESENT_DONOTWAIT), D3D_OK);
    EXPECT_EQ(chain->Present(nullptr, nullptr, nullptr, nullptr, 0x10000), D3DERR_INVALIDCALL);
    FrontBuffer front(f.device.get(), 8, 8);
    ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff445566, 1.0f, 0), D3D_OK);
    ASSERT_EQ(chain->Present(nullptr, nullptr, nullptr, nullptr, 0), D3D_OK);
    ASSERT_EQ(chain->GetFrontBufferData(front.Surface()), D3D_OK);
    EXPECT_EQ(front.At(1, 1), 0xff445566u);
}

TEST(PresentTest, UnknownWindowsKeepTheFrameInTheSwapChain) {
    Window window = MakeWindow(8, 8);
    ComPtr<IDirect3D9> d3d = MakeD3D();
    HWND unknown = reinterpret_cast<HWND>(0x7777);
    D3DPRESENT_PARAMETERS pp = WindowedParams(unknown);
    pp.BackBufferWidth = 12;
    pp.BackBufferHeight = 6;
    ComPtr<IDirect3DDevice9> device = MakeDevice(d3d.get(), unknown, pp);
    ASSERT_TRUE(device);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff998877, 1.0f, 0), D3D_OK);
    ASSERT_EQ(device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    FrontBuffer front(device.get(), 12, 6);
    ASSERT_EQ(front.Read(), D3D_OK);
    EXPECT_EQ(front.At(11, 5), 0xff998877u);
}

TEST(PresentTest, DestroyedWindowDoesNotBreakPresent) {
    Window window = MakeWindow(8, 8);
    ComPtr<IDirect3D9> d3d = MakeD3D();
    D3DPRESENT_PARAMETERS pp = WindowedParams(window.get());
    ComPtr<IDirect3DDevice9> device = MakeDevice(d3d.get(), window.get(), pp);
    window.reset();  // the handle is now unknown
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff010203, 1.0f, 0), D3D_OK);
    EXPECT_EQ(device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    FrontBuffer front(device.get(), 8, 8);
    ASSERT_EQ(front.Read(), D3D_OK);
    EXPECT_EQ(front.At(0, 0), 0xff010203u);
}

}  // namespace
