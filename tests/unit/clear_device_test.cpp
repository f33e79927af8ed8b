// IDirect3DDevice9::Clear through the public API (issue 2, point 8): rect
// lists read back inside, outside and on their edges (right and bottom are
// exclusive) for several formats, the Count/pRects combinations, viewport
// and scissor clipping, depth and stencil values, invalid calls.
#include "api/surface.h"
#include "core/format/format_info.h"
#include "device_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace {

using namespace device_test;

// The expected bit pattern of a D3DCOLOR in a color format, computed here
// from the format's definition (round to nearest per channel, X bits 1).
uint64_t Expected(D3DFORMAT format, D3DCOLOR color) {
    const unsigned a = color >> 24, r = (color >> 16) & 0xff, g = (color >> 8) & 0xff, b = color & 0xff;
    const auto q = [](unsigned c, unsigned bits) { return (c * ((1u << bits) - 1) + 127) / 255; };
    switch (format) {
    case D3DFMT_A8R8G8B8: return color;
    case D3DFMT_X8R8G8B8: return color | 0xff000000u;
    case D3DFMT_R5G6B5: return q(r, 5) << 11 | q(g, 6) << 5 | q(b, 5);
    case D3DFMT_X1R5G5B5: return 0x8000u | q(r, 5) << 10 | q(g, 5) << 5 | q(b, 5);
    case D3DFMT_A1R5G5B5: return q(a, 1) << 15 | q(r, 5) << 10 | q(g, 5) << 5 | q(b, 5);
    case D3DFMT_A4R4G4B4: return q(a, 4) << 12 | q(r, 4) << 8 | q(g, 4) << 4 | q(b, 4);
    case D3DFMT_X4R4G4B4: return 0xf000u | q(r, 4) << 8 | q(g, 4) << 4 | q(b, 4);
    case D3DFMT_A8B8G8R8: return uint64_t(a) << 24 | uint64_t(b) << 16 | g << 8 | r;
    case D3DFMT_A2R10G10B10: return uint64_t(q(a, 2)) << 30 | uint64_t(q(r, 10)) << 20 | q(g, 10) << 10 | q(b, 10);
    default: ADD_FAILURE() << "no expectation for format " << format; return 0;
    }
}

unsigned BytesOf(D3DFORMAT format) {
    switch (format) {
    case D3DFMT_A8R8G8B8:
    case D3DFMT_X8R8G8B8:
    case D3DFMT_A8B8G8R8:
    case D3DFMT_A2R10G10B10:
        return 4;
    default:
        return 2;
    }
}

constexpr D3DCOLOR kBackground = 0x80123456;
constexpr D3DCOLOR kFill = 0xc0e07f31;

class ClearFormatTest : public ::testing::TestWithParam<D3DFORMAT> {};

// Clear with two rects on a lockable render target of each format.
TEST_P(ClearFormatTest, RectListsHitExactlyTheirPixels) {
    const D3DFORMAT format = GetParam();
    DeviceFixture f(64, 48, D3DFMT_X8R8G8B8);
    IDirect3DSurface9* created = nullptr;
    ASSERT_EQ(f.device->CreateRenderTarget(40, 30, format, D3DMULTISAMPLE_NONE, 0, TRUE, &created, nullptr), D3D_OK);
    ComPtr<IDirect3DSurface9> target(created);
    ASSERT_EQ(f.device->SetRenderTarget(0, target.get()), D3D_OK);
    ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_TARGET, kBackground, 1.0f, 0), D3D_OK);
    const D3DRECT rects[2] = {{5, 5, 15, 10}, {20, 12, 25, 30}};
    ASSERT_EQ(f.device->Clear(2, rects, D3DCLEAR_TARGET, kFill, 1.0f, 0), D3D_OK);

    const unsigned bytes = BytesOf(format);
    const uint64_t fill = Expected(format, kFill), background = Expected(format, kBackground);
    struct Probe {
        UINT x, y;
        bool filled;
    };
    const Probe probes[] = {
        {5, 5, true},    {14, 9, true},  {14, 5, true},   {5, 9, true},   {10, 7, true},  // first rect and corners
        {4, 5, false},   {15, 5, false}, {5, 4, false},   {5, 10, false}, {15, 10, false}, {4, 4, false},
        {20, 12, true},  {24, 29, true}, {25, 29, false}, {19, 20, false}, {22, 11, false},
        {0, 0, false},   {39, 29, false},
    };
    for (const Probe& p : probes) {
        EXPECT_EQ(ReadRawPixel(target.get(), p.x, p.y, bytes), p.filled ? fill : background)
            << "format " << format << " pixel " << p.x << "," << p.y;
    }
}

INSTANTIATE_TEST_SUITE_P(Formats, ClearFormatTest,
                         ::testing::Values(D3DFMT_A8R8G8B8, D3DFMT_X8R8G8B8, D3DFMT_R5G6B5, D3DFMT_X1R5G5B5,
                                           D3DFMT_A1R5G5B5, D3DFMT_A4R4G4B4, D3DFMT_X4R4G4B4, D3DFMT_A8B8G8R8,
                                           D3DFMT_A2R10G10B10));

class BackBufferClearTest : public ::testing::TestWithParam<D3DFORMAT> {};

// The back buffer read through GetRenderTargetData, for every back buffer
// format.
TEST_P(BackBufferClearTest, ReadsBackThroughGetRenderTargetData) {
    const D3DFORMAT format = GetParam();
    DeviceFixture f(32, 16, format);
    ComPtr<IDirect3DSurface9> backBuffer = f.BackBuffer();
    RenderTargetReader reader(f.device.get(), backBuffer.get(), BytesOf(format));
    ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_TARGET, kBackground, 1.0f, 0), D3D_OK);
    const D3DRECT rect = {1, 2, 31, 3};
    ASSERT_EQ(f.device->Clear(1, &rect, D3DCLEAR_TARGET, kFill, 1.0f, 0), D3D_OK);
    reader.Update();
    EXPECT_EQ(reader.At(1, 2), Expected(format, kFill));
    EXPECT_EQ(reader.At(30, 2), Expected(format, kFill));
    EXPECT_EQ(reader.At(0, 2), Expected(format, kBackground));
    EXPECT_EQ(reader.At(31, 2), Expected(format, kBackground));
    EXPECT_EQ(reader.At(1, 1), Expected(format, kBackground));
    EXPECT_EQ(reader.At(1, 3), Expected(format, kBackground));
}

INSTANTIATE_TEST_SUITE_P(Formats, BackBufferClearTest,
                         ::testing::Values(D3DFMT_A8R8G8B8, D3DFMT_X8R8G8B8, D3DFMT_R5G6B5, D3DFMT_X1R5G5B5,
                                           D3DFMT_A1R5G5B5, D3DFMT_A2R10G10B10));

// Fixture with an X8R8G8B8 back buffer, a D24S8 depth buffer and a reader.
class ClearTest : public ::testing::Test {
protected:
    DeviceFixture f{64, 48, D3DFMT_A8R8G8B8, D3DFMT_D24S8};
    IDirect3DDevice9* device = f.device.get();
    ComPtr<IDirect3DSurface9> backBuffer = f.BackBuffer();
    RenderTargetReader reader{device, backBuffer.get(), 4};

    void Background() {
        ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0), D3D_OK);
    }
    uint64_t Pixel(UINT x, UINT y) {
        reader.Update();
        return reader.At(x, y);
    }
};

TEST_F(ClearTest, NullRectsClearTheWholeViewport) {
    Background();
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    EXPECT_EQ(Pixel(0, 0), 0xffff0000u);
    EXPECT_EQ(Pixel(63, 47), 0xffff0000u);
}

TEST_F(ClearTest, CountZeroWithRectsClearsNothing) {
    Background();
    const D3DRECT rect = {10, 10, 20, 20};
    EXPECT_EQ(device->Clear(0, &rect, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    EXPECT_EQ(Pixel(15, 15), 0xff000000u);
    EXPECT_EQ(Pixel(0, 0), 0xff000000u);
}

TEST_F(ClearTest, CountWithNullRectsClearsTheWholeViewport) {
    Background();
    EXPECT_EQ(device->Clear(3, nullptr, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    EXPECT_EQ(Pixel(0, 0), 0xffff0000u);
    EXPECT_EQ(Pixel(63, 47), 0xffff0000u);
}

TEST_F(ClearTest, EmptyAndInvertedRectsClearNothing) {
    Background();
    const D3DRECT rects[] = {{20, 20, 10, 10}, {10, 10, 10, 20}, {10, 10, 20, 10}, {30, 30, 29, 40}};
    EXPECT_EQ(device->Clear(4, rects, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    for (UINT y = 0; y < 48; y += 3) {
        for (UINT x = 0; x < 64; x += 3) ASSERT_EQ(Pixel(x, y), 0xff000000u) << x << "," << y;
    }
    // A valid rect next to an inverted one still clears.
    const D3DRECT mixed[] = {{0, 0, 5, 5}, {20, 20, 10, 10}};
    EXPECT_EQ(device->Clear(2, mixed, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    EXPECT_EQ(Pixel(4, 4), 0xffff0000u);
    EXPECT_EQ(Pixel(5, 5), 0xff000000u);
    EXPECT_EQ(Pixel(15, 15), 0xff000000u);
}

TEST_F(ClearTest, RectsAreClippedToTheTarget) {
    Background();
    const D3DRECT rects[] = {{-10, -10, 5, 5}, {60, 40, 100, 100}, {LONG(0x80000000), 0, 1, 1}};
    EXPECT_EQ(device->Clear(3, rects, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    EXPECT_EQ(Pixel(0, 0), 0xffff0000u);
    EXPECT_EQ(Pixel(4, 4), 0xffff0000u);
    EXPECT_EQ(Pixel(5, 5), 0xff000000u);
    EXPECT_EQ(Pixel(63, 47), 0xffff0000u);
    EXPECT_EQ(Pixel(60, 40), 0xffff0000u);
    EXPECT_EQ(Pixel(59, 39), 0xff000000u);
}

TEST_F(ClearTest, ViewportClipsClearAndItsRects) {
    Background();
    const D3DVIEWPORT9 viewport = {10, 10, 20, 20, 0.0f, 1.0f};
    ASSERT_EQ(device->SetViewport(&viewport), D3D_OK);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    EXPECT_EQ(Pixel(9, 9), 0xff000000u);
    EXPECT_EQ(Pixel(10, 10), 0xffff0000u);
    EXPECT_EQ(Pixel(29, 29), 0xffff0000u);
    EXPECT_EQ(Pixel(30, 30), 0xff000000u);
    EXPECT_EQ(Pixel(30, 15), 0xff000000u);

    // Clearing the viewport region back, then a rect that straddles it.
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0), D3D_OK);
    const D3DRECT rect = {0, 0, 15, 15};
    ASSERT_EQ(device->Clear(1, &rect, D3DCLEAR_TARGET, 0xff00ff00, 1.0f, 0), D3D_OK);
    EXPECT_EQ(Pixel(5, 5), 0xff000000u);
    EXPECT_EQ(Pixel(10, 10), 0xff00ff00u);
    EXPECT_EQ(Pixel(14, 14), 0xff00ff00u);
    EXPECT_EQ(Pixel(15, 15), 0xff000000u);
}

TEST_F(ClearTest, ScissorClipsOnlyWhenEnabled) {
    Background();
    const RECT scissor = {5, 6, 10, 12};
    ASSERT_EQ(device->SetScissorRect(&scissor), D3D_OK);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    EXPECT_EQ(Pixel(0, 0), 0xffff0000u);  // test disabled: whole target

    Background();
    ASSERT_EQ(device->SetRenderState(D3DRS_SCISSORTESTENABLE, TRUE), D3D_OK);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    EXPECT_EQ(Pixel(0, 0), 0xff000000u);
    EXPECT_EQ(Pixel(5, 6), 0xffff0000u);
    EXPECT_EQ(Pixel(9, 11), 0xffff0000u);
    EXPECT_EQ(Pixel(10, 11), 0xff000000u);
    EXPECT_EQ(Pixel(9, 12), 0xff000000u);
    EXPECT_EQ(Pixel(4, 6), 0xff000000u);

    // An inverted scissor rect leaves nothing to clear.
    ASSERT_EQ(device->SetRenderState(D3DRS_SCISSORTESTENABLE, FALSE), D3D_OK);
    Background();
    const RECT inverted = {10, 10, 5, 5};
    ASSERT_EQ(device->SetScissorRect(&inverted), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_SCISSORTESTENABLE, TRUE), D3D_OK);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    EXPECT_EQ(Pixel(7, 7), 0xff000000u);
}

TEST_F(ClearTest, InvalidCallsChangeNothingAndTheDeviceStillClears) {
    Background();
    EXPECT_EQ(device->Clear(0, nullptr, 0, 0xffff0000, 1.0f, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->Clear(0, nullptr, 0x8 | D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xffff0000, 1.5f, 0),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(device->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, -0.25f, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, std::numeric_limits<float>::quiet_NaN(), 0),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(Pixel(3, 3), 0xff000000u);
    // Z is not looked at when the depth buffer is not cleared.
    EXPECT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff0000ff, 7.0f, 0), D3D_OK);
    EXPECT_EQ(Pixel(3, 3), 0xff0000ffu);
}

TEST_F(ClearTest, DepthAndStencilNeedTheirBuffers) {
    ASSERT_EQ(device->SetDepthStencilSurface(nullptr), D3D_OK);
    EXPECT_EQ(device->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, 1.0f, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->Clear(0, nullptr, D3DCLEAR_STENCIL, 0, 1.0f, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0, 1.0f, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0), D3D_OK);

    IDirect3DSurface9* created = nullptr;
    ASSERT_EQ(device->CreateDepthStencilSurface(64, 48, D3DFMT_D24X8, D3DMULTISAMPLE_NONE, 0, FALSE, &created,
                                                nullptr),
              D3D_OK);
    ComPtr<IDirect3DSurface9> noStencil(created);
    ASSERT_EQ(device->SetDepthStencilSurface(noStencil.get()), D3D_OK);
    EXPECT_EQ(device->Clear(0, nullptr, D3DCLEAR_STENCIL, 0, 1.0f, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->Clear(0, nullptr, D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, 0, 1.0f, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, 1.0f, 0), D3D_OK);
}

// Depth values read back from the lockable depth formats.
class DepthClearTest : public ::testing::Test {
protected:
    DeviceFixture f{32, 16, D3DFMT_X8R8G8B8};

    ComPtr<IDirect3DSurface9> DepthSurface(D3DFORMAT format) {
        IDirect3DSurface9* created = nullptr;
        EXPECT_EQ(f.device->CreateDepthStencilSurface(32, 16, format, D3DMULTISAMPLE_NONE, 0, FALSE, &created,
                                                      nullptr),
                  D3D_OK);
        EXPECT_EQ(f.device->SetDepthStencilSurface(created), D3D_OK);
        return ComPtr<IDirect3DSurface9>(created);
    }
};

TEST_F(DepthClearTest, D16LockableHoldsRoundedDepth) {
    ComPtr<IDirect3DSurface9> depth = DepthSurface(D3DFMT_D16_LOCKABLE);
    const struct {
        float z;
        uint64_t stored;
    } cases[] = {{0.0f, 0}, {1.0f, 0xffff}, {0.25f, 16384 /* 16383.75 */}, {0.6f, 39321 /* 39321.0 */}};
    for (const auto& c : cases) {
        ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, c.z, 0), D3D_OK);
        EXPECT_EQ(ReadRawPixel(depth.get(), 0, 0, 2), c.stored) << c.z;
        EXPECT_EQ(ReadRawPixel(depth.get(), 31, 15, 2), c.stored) << c.z;
    }
    // A rect clears only its pixels.
    ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, 1.0f, 0), D3D_OK);
    const D3DRECT rect = {4, 4, 8, 8};
    ASSERT_EQ(f.device->Clear(1, &rect, D3DCLEAR_ZBUFFER, 0, 0.0f, 0), D3D_OK);
    EXPECT_EQ(ReadRawPixel(depth.get(), 4, 4, 2), 0u);
    EXPECT_EQ(ReadRawPixel(depth.get(), 7, 7, 2), 0u);
    EXPECT_EQ(ReadRawPixel(depth.get(), 8, 7, 2), 0xffffu);
    EXPECT_EQ(ReadRawPixel(depth.get(), 3, 4, 2), 0xffffu);
}

TEST_F(DepthClearTest, D32FLockableHoldsTheFloat) {
    ComPtr<IDirect3DSurface9> depth = DepthSurface(D3DFMT_D32F_LOCKABLE);
    for (float z : {0.0f, 0.25f, 0.6f, 1.0f}) {
        ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, z, 0), D3D_OK);
        uint32_t bits;
        std::memcpy(&bits, &z, 4);
        EXPECT_EQ(ReadRawPixel(depth.get(), 5, 9, 4), bits) << z;
    }
}

TEST_F(DepthClearTest, NonLockableDepthCannotBeLocked) {
    ComPtr<IDirect3DSurface9> depth = DepthSurface(D3DFMT_D24S8);
    D3DLOCKED_RECT locked;
    EXPECT_EQ(depth->LockRect(&locked, nullptr, 0), D3DERR_INVALIDCALL);
}

// Stencil and depth clears keep each other's bits (checked in the surface
// memory, since D24S8 cannot be locked).
TEST_F(DepthClearTest, StencilClearKeepsDepthAndDepthClearKeepsStencil) {
    for (D3DFORMAT format : {D3DFMT_D24S8, D3DFMT_D15S1, D3DFMT_D24X4S4, D3DFMT_D24FS8}) {
        ComPtr<IDirect3DSurface9> depth = DepthSurface(format);
        soft9::Surface* surface = soft9::Surface::FromInterface(depth.get());
        ASSERT_NE(surface, nullptr);
        uint64_t depthMask = 0, stencilMask = 0;
        ASSERT_TRUE(soft9::DepthStencilMasks(format, &depthMask, &stencilMask));
        const unsigned bytes = surface->Info().bytesPerBlock;
        const auto stored = [&](UINT x, UINT y) {
            uint64_t v = 0;
            std::memcpy(&v, surface->Data() + y * surface->Pitch() + x * bytes, bytes);
            return v;
        };
        ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, 0, 1.0f, 0xffffffff), D3D_OK);
        const uint64_t full = stored(3, 3);
        const uint64_t farDepth = full & depthMask;  // all ones, or the float 1.0 for D24FS8
        EXPECT_NE(farDepth, 0u) << format;
        EXPECT_EQ(full & stencilMask, stencilMask) << format;  // stencil: all its bits

        ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_STENCIL, 0, 0.0f, 0), D3D_OK);
        EXPECT_EQ(stored(3, 3) & depthMask, farDepth) << format;
        EXPECT_EQ(stored(3, 3) & stencilMask, 0u) << format;

        ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_STENCIL, 0, 0.0f, 0xffffffff), D3D_OK);
        ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, 0.0f, 0), D3D_OK);
        EXPECT_EQ(stored(3, 3) & depthMask, 0u) << format;
        EXPECT_EQ(stored(3, 3) & stencilMask, stencilMask) << format;
    }
}

TEST_F(DepthClearTest, StencilValueKeepsItsLowBits) {
    ComPtr<IDirect3DSurface9> depth = DepthSurface(D3DFMT_D24S8);
    soft9::Surface* surface = soft9::Surface::FromInterface(depth.get());
    uint64_t depthMask = 0, stencilMask = 0;
    ASSERT_TRUE(soft9::DepthStencilMasks(D3DFMT_D24S8, &depthMask, &stencilMask));
    unsigned shift = 0;
    while (!((stencilMask >> shift) & 1)) ++shift;
    ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_STENCIL, 0, 0.0f, 0x1a5), D3D_OK);
    uint32_t v;
    std::memcpy(&v, surface->Data(), 4);
    EXPECT_EQ((v & stencilMask) >> shift, 0xa5u);
}

TEST(ClearSurfaceTest, ClearingTheSameSurfaceTwiceGivesTheLastValue) {
    DeviceFixture f(16, 16, D3DFMT_A8R8G8B8, D3DFMT_UNKNOWN, D3DPRESENTFLAG_LOCKABLE_BACKBUFFER);
    ComPtr<IDirect3DSurface9> backBuffer = f.BackBuffer();
    const D3DRECT overlapping[] = {{0, 0, 10, 10}, {5, 5, 16, 16}};
    ASSERT_EQ(f.device->Clear(2, overlapping, D3DCLEAR_TARGET, 0x01020304, 1.0f, 0), D3D_OK);
    EXPECT_EQ(ReadRawPixel(backBuffer.get(), 7, 7, 4), 0x01020304u);
    EXPECT_EQ(ReadRawPixel(backBuffer.get(), 15, 0, 4), 0u);  // new surfaces start zeroed
}

}  // namespace
