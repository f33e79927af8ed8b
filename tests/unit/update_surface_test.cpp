// IDirect3DDevice9::UpdateSurface: SYSTEMMEM -> DEFAULT rectangle copies and
// every restriction of its reference page.
#include "copy_test_support.h"

#include <gtest/gtest.h>

namespace {

using namespace copy_test;
using device_test::DeviceFixture;

class UpdateSurfaceTest : public ::testing::Test {
protected:
    DeviceFixture f{64, 48, D3DFMT_X8R8G8B8};
    IDirect3DDevice9* device = f.device.get();
};

// Expected result of copying src's rect to dst at point, computed pixel by
// pixel from the definition.
Pixels ExpectedCopy(const Pixels& src, RECT rect, const Pixels& dst, POINT at) {
    Pixels out = dst;
    for (LONG y = rect.top; y < rect.bottom; ++y) {
        for (LONG x = rect.left; x < rect.right; ++x) {
            out.At(UINT(at.x + x - rect.left), UINT(at.y + y - rect.top)) = src.At(UINT(x), UINT(y));
        }
    }
    return out;
}

TEST_F(UpdateSurfaceTest, CopiesARectangleToAPoint) {
    auto src = Offscreen(device, 16, 12, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
    auto dst = Offscreen(device, 20, 18, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
    const Pixels s = Fill(src.get(), 4, 1), d = Fill(dst.get(), 4, 2);
    const RECT rect = {2, 3, 9, 11};
    const POINT at = {11, 6};
    ASSERT_EQ(device->UpdateSurface(src.get(), &rect, dst.get(), &at), D3D_OK);
    EXPECT_EQ(Read(dst.get(), 4).values, ExpectedCopy(s, rect, d, at).values);
}

TEST_F(UpdateSurfaceTest, NullRectAndPointCopyTheWholeSourceToTheOrigin) {
    auto src = Offscreen(device, 8, 6, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
    auto dst = Offscreen(device, 16, 16, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
    const Pixels s = Fill(src.get(), 4, 3), d = Fill(dst.get(), 4, 4);
    ASSERT_EQ(device->UpdateSurface(src.get(), nullptr, dst.get(), nullptr), D3D_OK);
    EXPECT_EQ(Read(dst.get(), 4).values, ExpectedCopy(s, {0, 0, 8, 6}, d, {0, 0}).values);
    // NULL rect with a point: the whole source placed there.
    const POINT at = {8, 10};
    ASSERT_EQ(device->UpdateSurface(src.get(), nullptr, dst.get(), &at), D3D_OK);
    EXPECT_EQ(Read(dst.get(), 4).values,
              ExpectedCopy(s, {0, 0, 8, 6}, ExpectedCopy(s, {0, 0, 8, 6}, d, {0, 0}), at).values);
    // A rect with NULL point goes to (0, 0).
    auto dst2 = Offscreen(device, 16, 16, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
    const Pixels d2 = Fill(dst2.get(), 4, 5);
    const RECT rect = {3, 1, 7, 5};
    ASSERT_EQ(device->UpdateSurface(src.get(), &rect, dst2.get(), nullptr), D3D_OK);
    EXPECT_EQ(Read(dst2.get(), 4).values, ExpectedCopy(s, rect, d2, {0, 0}).values);
}

TEST_F(UpdateSurfaceTest, CopiesIntoRenderTargetsAndSixteenBitFormats) {
    auto src = Offscreen(device, 10, 10, D3DFMT_R5G6B5, D3DPOOL_SYSTEMMEM);
    auto dst = Target(device, 10, 10, D3DFMT_R5G6B5);
    const Pixels s = Fill(src.get(), 2, 6), d = Fill(dst.get(), 2, 7);
    const RECT rect = {1, 2, 10, 5};
    const POINT at = {0, 7};
    ASSERT_EQ(device->UpdateSurface(src.get(), &rect, dst.get(), &at), D3D_OK);
    EXPECT_EQ(Read(dst.get(), 2).values, ExpectedCopy(s, rect, d, at).values);
    // The back buffer (a render target of the device) takes copies too.
    auto bb = f.BackBuffer();
    auto sys = Offscreen(device, 64, 48, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM);
    const Pixels p = Fill(sys.get(), 4, 8);
    ASSERT_EQ(device->UpdateSurface(sys.get(), nullptr, bb.get(), nullptr), D3D_OK);
    auto back = Offscreen(device, 64, 48, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM);
    ASSERT_EQ(device->GetRenderTargetData(bb.get(), back.get()), D3D_OK);
    EXPECT_EQ(Read(back.get(), 4).values, p.values);
}

TEST_F(UpdateSurfaceTest, RefusesWhatTheReferenceRulesOut) {
    auto src = Offscreen(device, 16, 16, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
    auto dst = Offscreen(device, 16, 16, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
    Fill(src.get(), 4, 9);
    const Pixels before = Fill(dst.get(), 4, 10);
    auto sysDest = Offscreen(device, 16, 16, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
    auto scratch = Offscreen(device, 16, 16, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH);
    auto defaultSrc = Offscreen(device, 16, 16, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
    auto otherFormat = Offscreen(device, 16, 16, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT);
    auto rt = Target(device, 16, 16, D3DFMT_A8R8G8B8);

    // Pools: source SYSTEMMEM, destination DEFAULT.
    EXPECT_EQ(device->UpdateSurface(defaultSrc.get(), nullptr, dst.get(), nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->UpdateSurface(scratch.get(), nullptr, dst.get(), nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->UpdateSurface(rt.get(), nullptr, dst.get(), nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->UpdateSurface(src.get(), nullptr, sysDest.get(), nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->UpdateSurface(src.get(), nullptr, scratch.get(), nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->UpdateSurface(src.get(), nullptr, src.get(), nullptr), D3DERR_INVALIDCALL);  // same surface
    // Formats must match.
    EXPECT_EQ(device->UpdateSurface(src.get(), nullptr, otherFormat.get(), nullptr), D3DERR_INVALIDCALL);
    // NULL surfaces.
    EXPECT_EQ(device->UpdateSurface(nullptr, nullptr, dst.get(), nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->UpdateSurface(src.get(), nullptr, nullptr, nullptr), D3DERR_INVALIDCALL);
    // Rectangles: inside the source, non-empty, not inverted; the copy must
    // fit at the destination point.
    const RECT bad[] = {{0, 0, 17, 4}, {0, 0, 4, 17}, {-1, 0, 4, 4}, {0, -1, 4, 4},
                        {4, 4, 2, 8},  {4, 4, 8, 2},  {4, 4, 4, 8}, {4, 4, 8, 4}};
    for (const RECT& r : bad) {
        EXPECT_EQ(device->UpdateSurface(src.get(), &r, dst.get(), nullptr), D3DERR_INVALIDCALL)
            << r.left << "," << r.top << "," << r.right << "," << r.bottom;
    }
    const RECT quarter = {0, 0, 8, 8};
    const POINT badPoints[] = {{9, 0}, {0, 9}, {-1, 0}, {0, -1}};
    for (const POINT& p : badPoints) {
        EXPECT_EQ(device->UpdateSurface(src.get(), &quarter, dst.get(), &p), D3DERR_INVALIDCALL) << p.x << "," << p.y;
    }
    const POINT edge = {8, 8};
    auto small = Offscreen(device, 8, 8, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
    EXPECT_EQ(device->UpdateSurface(src.get(), nullptr, small.get(), nullptr), D3DERR_INVALIDCALL);  // too big
    // Locked surfaces on either side.
    D3DLOCKED_RECT locked;
    ASSERT_EQ(src->LockRect(&locked, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(device->UpdateSurface(src.get(), nullptr, dst.get(), nullptr), D3DERR_INVALIDCALL);
    src->UnlockRect();
    ASSERT_EQ(dst->LockRect(&locked, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(device->UpdateSurface(src.get(), nullptr, dst.get(), nullptr), D3DERR_INVALIDCALL);
    dst->UnlockRect();
    // Nothing above changed the destination.
    EXPECT_EQ(Read(dst.get(), 4).values, before.values);
    // ...and the largest legal copy at the edge works.
    EXPECT_EQ(device->UpdateSurface(src.get(), &quarter, dst.get(), &edge), D3D_OK);
}

TEST_F(UpdateSurfaceTest, RefusesDepthStencilFormats) {
    auto depth = Depth(device, 16, 16, D3DFMT_D16_LOCKABLE);
    auto src = Offscreen(device, 16, 16, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
    EXPECT_EQ(device->UpdateSurface(src.get(), nullptr, depth.get(), nullptr), D3DERR_INVALIDCALL);
    // A system-memory surface of a depth format, where soft9 can make one.
    IDirect3DSurface9* sysDepth = nullptr;
    if (SUCCEEDED(device->CreateOffscreenPlainSurface(16, 16, D3DFMT_D16_LOCKABLE, D3DPOOL_SYSTEMMEM, &sysDepth,
                                                      nullptr))) {
        ComPtr<IDirect3DSurface9> owned(sysDepth);
        EXPECT_EQ(device->UpdateSurface(sysDepth, nullptr, depth.get(), nullptr), D3DERR_INVALIDCALL);
    }
}

TEST_F(UpdateSurfaceTest, RefusesSurfacesOfAnotherDevice) {
    DeviceFixture other{32, 32, D3DFMT_X8R8G8B8};
    auto src = Offscreen(other.device.get(), 16, 16, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
    auto dst = Offscreen(device, 16, 16, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
    EXPECT_EQ(device->UpdateSurface(src.get(), nullptr, dst.get(), nullptr), D3DERR_INVALIDCALL);
}

}  // namespace
