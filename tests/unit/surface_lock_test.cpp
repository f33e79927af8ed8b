// IDirect3DSurface9::LockRect / UnlockRect / GetDC / ReleaseDC.
#include "device_test_support.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace {

using namespace device_test;

class SurfaceLockTest : public ::testing::Test {
protected:
    DeviceFixture f{64, 48, D3DFMT_X8R8G8B8, D3DFMT_D24S8};
    ComPtr<IDirect3DSurface9> plain = f.SystemMemorySurface(40, 30, D3DFMT_A8R8G8B8);
};

TEST_F(SurfaceLockTest, WholeSurfaceLockIsAlignedAndPadded) {
    D3DLOCKED_RECT locked;
    ASSERT_EQ(plain->LockRect(&locked, nullptr, 0), D3D_OK);
    EXPECT_EQ(reinterpret_cast<uintptr_t>(locked.pBits) % 64, 0u);
    EXPECT_GE(locked.Pitch, 40 * 4);
    EXPECT_EQ(locked.Pitch % 64, 0);
    // Every byte of every row is writable.
    for (int y = 0; y < 30; ++y) {
        auto* row = static_cast<uint32_t*>(locked.pBits) + y * (locked.Pitch / 4);
        for (int x = 0; x < 40; ++x) row[x] = uint32_t(x + 100 * y);
    }
    ASSERT_EQ(plain->UnlockRect(), D3D_OK);
    EXPECT_EQ(ReadRawPixel(plain.get(), 39, 29, 4), uint64_t(39 + 100 * 29));
}

TEST_F(SurfaceLockTest, SubRectLockPointsAtItsCorner) {
    D3DLOCKED_RECT whole, part;
    ASSERT_EQ(plain->LockRect(&whole, nullptr, 0), D3D_OK);
    ASSERT_EQ(plain->UnlockRect(), D3D_OK);
    const RECT rect = {4, 2, 10, 20};
    ASSERT_EQ(plain->LockRect(&part, &rect, D3DLOCK_NOSYSLOCK), D3D_OK);
    EXPECT_EQ(part.Pitch, whole.Pitch);
    EXPECT_EQ(static_cast<BYTE*>(part.pBits) - static_cast<BYTE*>(whole.pBits), 2 * whole.Pitch + 4 * 4);
    ASSERT_EQ(plain->UnlockRect(), D3D_OK);
    const RECT edge = {0, 0, 40, 30};  // right/bottom exclusive: the whole surface
    ASSERT_EQ(plain->LockRect(&part, &edge, 0), D3D_OK);
    ASSERT_EQ(plain->UnlockRect(), D3D_OK);
}

TEST_F(SurfaceLockTest, InvalidRectsAndFlagsFail) {
    D3DLOCKED_RECT locked;
    const RECT bad[] = {{0, 0, 41, 10}, {0, 0, 10, 31}, {-1, 0, 10, 10}, {0, -1, 10, 10},
                        {10, 10, 5, 20}, {10, 10, 20, 5}, {10, 10, 10, 20}, {10, 10, 20, 10}};
    for (const RECT& rect : bad) {
        locked.pBits = reinterpret_cast<void*>(0x1);
        EXPECT_EQ(plain->LockRect(&locked, &rect, 0), D3DERR_INVALIDCALL)
            << rect.left << "," << rect.top << "," << rect.right << "," << rect.bottom;
        EXPECT_EQ(locked.pBits, nullptr);
    }
    EXPECT_EQ(plain->LockRect(&locked, nullptr, 0x1), D3DERR_INVALIDCALL);
    EXPECT_EQ(plain->LockRect(nullptr, nullptr, 0), D3DERR_INVALIDCALL);
    // Documented flags are accepted.
    ASSERT_EQ(plain->LockRect(&locked, nullptr,
                              D3DLOCK_READONLY | D3DLOCK_NOSYSLOCK | D3DLOCK_DONOTWAIT | D3DLOCK_NO_DIRTY_UPDATE),
              D3D_OK);
    ASSERT_EQ(plain->UnlockRect(), D3D_OK);
    ASSERT_EQ(plain->LockRect(&locked, nullptr, D3DLOCK_DISCARD), D3D_OK);
    ASSERT_EQ(plain->UnlockRect(), D3D_OK);
}

TEST_F(SurfaceLockTest, DoubleLockAndUnlockWithoutLockFail) {
    D3DLOCKED_RECT locked;
    EXPECT_EQ(plain->UnlockRect(), D3DERR_INVALIDCALL);
    ASSERT_EQ(plain->LockRect(&locked, nullptr, 0), D3D_OK);
    D3DLOCKED_RECT second;
    EXPECT_EQ(plain->LockRect(&second, nullptr, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(plain->UnlockRect(), D3D_OK);
    EXPECT_EQ(plain->UnlockRect(), D3DERR_INVALIDCALL);
    // Still usable.
    ASSERT_EQ(plain->LockRect(&locked, nullptr, 0), D3D_OK);
    EXPECT_EQ(plain->UnlockRect(), D3D_OK);
}

TEST_F(SurfaceLockTest, LockabilityFollowsHowTheSurfaceWasMade) {
    D3DLOCKED_RECT locked;
    // Back buffer without D3DPRESENTFLAG_LOCKABLE_BACKBUFFER.
    ComPtr<IDirect3DSurface9> backBuffer = f.BackBuffer();
    EXPECT_EQ(backBuffer->LockRect(&locked, nullptr, 0), D3DERR_INVALIDCALL);
    // Depth stencil surface of a non-lockable format.
    IDirect3DSurface9* depth = nullptr;
    ASSERT_EQ(f.device->GetDepthStencilSurface(&depth), D3D_OK);
    EXPECT_EQ(depth->LockRect(&locked, nullptr, 0), D3DERR_INVALIDCALL);
    depth->Release();
    // Render targets: the Lockable argument.
    IDirect3DSurface9* target = nullptr;
    ASSERT_EQ(f.device->CreateRenderTarget(8, 8, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, &target, nullptr),
              D3D_OK);
    EXPECT_EQ(target->LockRect(&locked, nullptr, 0), D3DERR_INVALIDCALL);
    target->Release();
    ASSERT_EQ(f.device->CreateRenderTarget(8, 8, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, TRUE, &target, nullptr),
              D3D_OK);
    EXPECT_EQ(target->LockRect(&locked, nullptr, 0), D3D_OK);
    EXPECT_EQ(target->UnlockRect(), D3D_OK);
    target->Release();
    // Lockable depth formats.
    for (D3DFORMAT format : {D3DFMT_D16_LOCKABLE, D3DFMT_D32F_LOCKABLE}) {
        ASSERT_EQ(f.device->CreateDepthStencilSurface(8, 8, format, D3DMULTISAMPLE_NONE, 0, FALSE, &depth, nullptr),
                  D3D_OK);
        EXPECT_EQ(depth->LockRect(&locked, nullptr, 0), D3D_OK) << format;
        EXPECT_EQ(depth->UnlockRect(), D3D_OK);
        depth->Release();
    }
    for (D3DFORMAT format : {D3DFMT_D16, D3DFMT_D24X8, D3DFMT_D32, D3DFMT_D15S1}) {
        ASSERT_EQ(f.device->CreateDepthStencilSurface(8, 8, format, D3DMULTISAMPLE_NONE, 0, FALSE, &depth, nullptr),
                  D3D_OK);
        EXPECT_EQ(depth->LockRect(&locked, nullptr, 0), D3DERR_INVALIDCALL) << format;
        depth->Release();
    }
}

TEST(SurfaceLockBackBufferTest, LockableBackBufferCanBeLocked) {
    DeviceFixture f(16, 8, D3DFMT_A8R8G8B8, D3DFMT_UNKNOWN, D3DPRESENTFLAG_LOCKABLE_BACKBUFFER);
    ComPtr<IDirect3DSurface9> backBuffer = f.BackBuffer();
    ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_TARGET, 0x11223344, 1.0f, 0), D3D_OK);
    EXPECT_EQ(ReadRawPixel(backBuffer.get(), 15, 7, 4), 0x11223344u);
}

TEST_F(SurfaceLockTest, LockWorksForEveryFormatTheTableSizes) {
    struct Case {
        D3DFORMAT format;
        UINT bytes;
    } cases[] = {{D3DFMT_A8R8G8B8, 4}, {D3DFMT_X8R8G8B8, 4}, {D3DFMT_R5G6B5, 2},   {D3DFMT_A1R5G5B5, 2},
                 {D3DFMT_X1R5G5B5, 2}, {D3DFMT_A4R4G4B4, 2}, {D3DFMT_R8G8B8, 3},   {D3DFMT_A2R10G10B10, 4},
                 {D3DFMT_A8B8G8R8, 4}, {D3DFMT_L8, 1},       {D3DFMT_A16B16G16R16F, 8}, {D3DFMT_A32B32G32R32F, 16}};
    for (const Case& c : cases) {
        ComPtr<IDirect3DSurface9> surface = f.SystemMemorySurface(7, 5, c.format);
        ASSERT_TRUE(surface) << c.format;
        D3DLOCKED_RECT locked;
        ASSERT_EQ(surface->LockRect(&locked, nullptr, 0), D3D_OK) << c.format;
        EXPECT_GE(UINT(locked.Pitch), 7 * c.bytes) << c.format;
        static_cast<BYTE*>(locked.pBits)[4 * locked.Pitch + 7 * c.bytes - 1] = 0x5a;  // last byte
        ASSERT_EQ(surface->UnlockRect(), D3D_OK);
    }
}

TEST_F(SurfaceLockTest, BlockFormatRectsFollowBlocks) {
    IDirect3DSurface9* created = nullptr;
    ASSERT_EQ(f.device->CreateOffscreenPlainSurface(16, 16, D3DFMT_DXT1, D3DPOOL_SCRATCH, &created, nullptr), D3D_OK);
    ComPtr<IDirect3DSurface9> dxt(created);
    D3DLOCKED_RECT whole, part;
    ASSERT_EQ(dxt->LockRect(&whole, nullptr, 0), D3D_OK);
    ASSERT_EQ(dxt->UnlockRect(), D3D_OK);
    const RECT aligned = {4, 8, 12, 16};
    ASSERT_EQ(dxt->LockRect(&part, &aligned, 0), D3D_OK);
    // Row 8 is block row 2; column 4 is block 1 of 8 bytes.
    EXPECT_EQ(static_cast<BYTE*>(part.pBits) - static_cast<BYTE*>(whole.pBits), 2 * whole.Pitch + 8);
    ASSERT_EQ(dxt->UnlockRect(), D3D_OK);
    const RECT unaligned = {1, 0, 4, 4};
    EXPECT_EQ(dxt->LockRect(&part, &unaligned, 0), D3DERR_INVALIDCALL);
}

TEST_F(SurfaceLockTest, GetDCIsUnavailableWithoutGdi) {
    HDC dc = reinterpret_cast<HDC>(0x1);
    EXPECT_EQ(plain->GetDC(&dc), D3DERR_INVALIDCALL);
    EXPECT_EQ(dc, nullptr);
    EXPECT_EQ(plain->GetDC(nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(plain->ReleaseDC(nullptr), D3DERR_INVALIDCALL);
    // The surface still locks afterwards.
    D3DLOCKED_RECT locked;
    EXPECT_EQ(plain->LockRect(&locked, nullptr, 0), D3D_OK);
    EXPECT_EQ(plain->UnlockRect(), D3D_OK);
}

}  // namespace
