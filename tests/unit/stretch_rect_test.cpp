// IDirect3DDevice9::StretchRect: copies, POINT and LINEAR resampling, format
// conversion, depth stencil copies and the restrictions of its reference
// page. Expected pixels are computed here from the D3D9 definitions.
#include "copy_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using namespace copy_test;
using device_test::DeviceFixture;

class StretchRectTest : public ::testing::Test {
protected:
    DeviceFixture f{64, 48, D3DFMT_X8R8G8B8};
    IDirect3DDevice9* device = f.device.get();
};

unsigned Channel(uint64_t argb, unsigned shift) { return unsigned(argb >> shift) & 0xff; }

// POINT: the source texel whose area holds the destination pixel's center,
// floor((d + 0.5) * srcSize / dstSize), in doubles (exact for these sizes).
unsigned PointTexel(unsigned d, unsigned srcSize, unsigned dstSize) {
    return unsigned(std::floor((d + 0.5) * srcSize / dstSize));
}

Pixels ExpectedPoint(const Pixels& src, RECT s, const Pixels& dst, RECT d) {
    Pixels out = dst;
    const unsigned sw = s.right - s.left, sh = s.bottom - s.top, dw = d.right - d.left, dh = d.bottom - d.top;
    for (unsigned y = 0; y < dh; ++y) {
        for (unsigned x = 0; x < dw; ++x) {
            out.At(d.left + x, d.top + y) = src.At(s.left + PointTexel(x, sw, dw), s.top + PointTexel(y, sh, dh));
        }
    }
    return out;
}

// LINEAR on A8R8G8B8: bilinear between the texel centers (i + 0.5) around
// u = (d + 0.5) * srcSize / dstSize - 0.5, clamped to the source rect,
// each channel rounded to nearest.
Pixels ExpectedLinear(const Pixels& src, RECT s, const Pixels& dst, RECT d) {
    Pixels out = dst;
    const int sw = s.right - s.left, sh = s.bottom - s.top, dw = d.right - d.left, dh = d.bottom - d.top;
    const auto tap = [](int dd, int srcSize, int dstSize, int* i0, int* i1, double* w) {
        const double u = (dd + 0.5) * srcSize / dstSize - 0.5;
        const int base = int(std::floor(u));
        *w = u - base;
        *i0 = std::clamp(base, 0, srcSize - 1);
        *i1 = std::clamp(base + 1, 0, srcSize - 1);
    };
    for (int y = 0; y < dh; ++y) {
        int y0, y1;
        double wy;
        tap(y, sh, dh, &y0, &y1, &wy);
        for (int x = 0; x < dw; ++x) {
            int x0, x1;
            double wx;
            tap(x, sw, dw, &x0, &x1, &wx);
            uint64_t result = 0;
            for (unsigned shift = 0; shift < 32; shift += 8) {
                const auto c = [&](int xx, int yy) {
                    return double(Channel(src.At(UINT(s.left + xx), UINT(s.top + yy)), shift));
                };
                const double v = (c(x0, y0) * (1 - wx) + c(x1, y0) * wx) * (1 - wy) +
                                 (c(x0, y1) * (1 - wx) + c(x1, y1) * wx) * wy;
                result |= uint64_t(std::floor(v + 0.5)) << shift;
            }
            out.At(UINT(d.left + x), UINT(d.top + y)) = result;
        }
    }
    return out;
}

TEST_F(StretchRectTest, ReportsItsFilterCaps) {
    D3DCAPS9 caps;
    ASSERT_EQ(device->GetDeviceCaps(&caps), D3D_OK);
    const DWORD filters = D3DPTFILTERCAPS_MINFPOINT | D3DPTFILTERCAPS_MAGFPOINT | D3DPTFILTERCAPS_MINFLINEAR |
                          D3DPTFILTERCAPS_MAGFLINEAR;
    EXPECT_EQ(caps.StretchRectFilterCaps & filters, filters);
    EXPECT_NE(caps.DevCaps2 & D3DDEVCAPS2_CAN_STRETCHRECT_FROM_TEXTURES, 0u);
}

TEST_F(StretchRectTest, CopiesRectanglesOfTheSameSize) {
    auto src = Target(device, 16, 16, D3DFMT_A8R8G8B8);
    auto dst = Target(device, 20, 12, D3DFMT_A8R8G8B8);
    const Pixels s = Fill(src.get(), 4, 1), d = Fill(dst.get(), 4, 2);
    const RECT from = {3, 2, 11, 9}, to = {12, 5, 20, 12};
    for (D3DTEXTUREFILTERTYPE filter : {D3DTEXF_NONE, D3DTEXF_POINT, D3DTEXF_LINEAR}) {
        Write(dst.get(), 4, d);
        ASSERT_EQ(device->StretchRect(src.get(), &from, dst.get(), &to, filter), D3D_OK);
        EXPECT_EQ(Read(dst.get(), 4).values, ExpectedPoint(s, from, d, to).values) << filter;
    }
    // NULL rects: the whole surfaces (equal sizes here).
    auto same = Target(device, 16, 16, D3DFMT_A8R8G8B8);
    ASSERT_EQ(device->StretchRect(src.get(), nullptr, same.get(), nullptr, D3DTEXF_NONE), D3D_OK);
    EXPECT_EQ(Read(same.get(), 4).values, s.values);
}

TEST_F(StretchRectTest, PointFilterMagnifiesAndMinifies) {
    auto src = Target(device, 9, 7, D3DFMT_A8R8G8B8);
    const Pixels s = Fill(src.get(), 4, 3);
    auto big = Target(device, 31, 23, D3DFMT_A8R8G8B8);
    const Pixels b = Fill(big.get(), 4, 4);
    const RECT from = {1, 1, 8, 6}, to = {2, 3, 29, 20};  // 7x5 -> 27x17
    ASSERT_EQ(device->StretchRect(src.get(), &from, big.get(), &to, D3DTEXF_POINT), D3D_OK);
    EXPECT_EQ(Read(big.get(), 4).values, ExpectedPoint(s, from, b, to).values);
    auto small = Target(device, 4, 3, D3DFMT_A8R8G8B8);
    const Pixels sm = Fill(small.get(), 4, 5);
    ASSERT_EQ(device->StretchRect(src.get(), nullptr, small.get(), nullptr, D3DTEXF_NONE), D3D_OK);  // 9x7 -> 4x3
    EXPECT_EQ(Read(small.get(), 4).values, ExpectedPoint(s, {0, 0, 9, 7}, sm, {0, 0, 4, 3}).values);
}

TEST_F(StretchRectTest, LinearFilterUsesTexelCenters) {
    auto src = Target(device, 6, 5, D3DFMT_A8R8G8B8);
    const Pixels s = Fill(src.get(), 4, 6);
    // Magnification 5x4 -> 13x11, with clamping at the rect's edges.
    auto big = Target(device, 16, 16, D3DFMT_A8R8G8B8);
    const Pixels b = Fill(big.get(), 4, 7);
    const RECT from = {1, 0, 6, 4}, to = {1, 2, 14, 13};
    ASSERT_EQ(device->StretchRect(src.get(), &from, big.get(), &to, D3DTEXF_LINEAR), D3D_OK);
    const Pixels got = Read(big.get(), 4), want = ExpectedLinear(s, from, b, to);
    for (UINT y = 0; y < 16; ++y) {
        for (UINT x = 0; x < 16; ++x) EXPECT_EQ(got.At(x, y), want.At(x, y)) << x << "," << y;
    }
    // Exact 2:1 minification averages each 2x2 block of texels.
    auto even = Target(device, 8, 6, D3DFMT_A8R8G8B8);
    const Pixels e = Fill(even.get(), 4, 8);
    auto half = Target(device, 4, 3, D3DFMT_A8R8G8B8);
    ASSERT_EQ(device->StretchRect(even.get(), nullptr, half.get(), nullptr, D3DTEXF_LINEAR), D3D_OK);
    const Pixels h = Read(half.get(), 4);
    for (UINT y = 0; y < 3; ++y) {
        for (UINT x = 0; x < 4; ++x) {
            for (unsigned shift = 0; shift < 32; shift += 8) {
                const unsigned sum = Channel(e.At(2 * x, 2 * y), shift) + Channel(e.At(2 * x + 1, 2 * y), shift) +
                                     Channel(e.At(2 * x, 2 * y + 1), shift) +
                                     Channel(e.At(2 * x + 1, 2 * y + 1), shift);
                EXPECT_EQ(Channel(h.At(x, y), shift), (sum * 2 + 4) / 8) << x << "," << y << " shift " << shift;
            }
        }
    }
}

// D3D9 UNORM conversion: n-bit channel = round(c / 255 * (2^n - 1)).
unsigned ToBits(unsigned c, unsigned bits) {
    return unsigned(std::floor(double(c) * ((1u << bits) - 1) / 255.0 + 0.5));
}

TEST_F(StretchRectTest, ConvertsBetweenFormatsCheckDeviceFormatConversionAllows) {
    ASSERT_EQ(f.d3d->CheckDeviceFormatConversion(0, D3DDEVTYPE_HAL, D3DFMT_A8R8G8B8, D3DFMT_R5G6B5), D3D_OK);
    auto src = Target(device, 8, 8, D3DFMT_A8R8G8B8);
    const Pixels s = Fill(src.get(), 4, 9);
    auto dst = Target(device, 8, 8, D3DFMT_R5G6B5);
    ASSERT_EQ(device->StretchRect(src.get(), nullptr, dst.get(), nullptr, D3DTEXF_NONE), D3D_OK);
    const Pixels d = Read(dst.get(), 2);
    for (UINT y = 0; y < 8; ++y) {
        for (UINT x = 0; x < 8; ++x) {
            const uint64_t c = s.At(x, y);
            const uint64_t want = (ToBits(Channel(c, 16), 5) << 11) | (ToBits(Channel(c, 8), 6) << 5) |
                                  ToBits(Channel(c, 0), 5);
            EXPECT_EQ(d.At(x, y), want) << x << "," << y;
        }
    }
    // X8R8G8B8 -> A8R8G8B8: the X channel reads as opaque alpha.
    auto x8 = Target(device, 8, 8, D3DFMT_X8R8G8B8);
    const Pixels xs = Fill(x8.get(), 4, 10);
    auto a8 = Target(device, 8, 8, D3DFMT_A8R8G8B8);
    ASSERT_EQ(device->StretchRect(x8.get(), nullptr, a8.get(), nullptr, D3DTEXF_POINT), D3D_OK);
    const Pixels as = Read(a8.get(), 4);
    for (size_t i = 0; i < as.values.size(); ++i) EXPECT_EQ(as.values[i], xs.values[i] | 0xff000000u) << i;
}

TEST_F(StretchRectTest, RefusesConversionsCheckDeviceFormatConversionRefuses) {
    auto src = Target(device, 8, 8, D3DFMT_A8R8G8B8);
    auto dst = Target(device, 8, 8, D3DFMT_A4R4G4B4);
    ASSERT_NE(f.d3d->CheckDeviceFormatConversion(0, D3DDEVTYPE_HAL, D3DFMT_A8R8G8B8, D3DFMT_A4R4G4B4), D3D_OK);
    EXPECT_EQ(device->StretchRect(src.get(), nullptr, dst.get(), nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
}

TEST_F(StretchRectTest, FollowsTheSurfaceKindTable) {
    auto rt = Target(device, 16, 16, D3DFMT_A8R8G8B8);
    auto rtSmall = Target(device, 8, 8, D3DFMT_A8R8G8B8);
    auto plain = Offscreen(device, 16, 16, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
    auto plain2 = Offscreen(device, 16, 16, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
    auto plainSmall = Offscreen(device, 8, 8, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
    auto sys = Offscreen(device, 16, 16, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
    auto scratch = Offscreen(device, 16, 16, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH);
    const Pixels p = Fill(plain.get(), 4, 11);
    // Offscreen plain -> render target, stretched or not.
    ASSERT_EQ(device->StretchRect(plain.get(), nullptr, rt.get(), nullptr, D3DTEXF_NONE), D3D_OK);
    EXPECT_EQ(Read(rt.get(), 4).values, p.values);
    EXPECT_EQ(device->StretchRect(plain.get(), nullptr, rtSmall.get(), nullptr, D3DTEXF_LINEAR), D3D_OK);
    // Offscreen plain -> offscreen plain only without stretching.
    ASSERT_EQ(device->StretchRect(plain.get(), nullptr, plain2.get(), nullptr, D3DTEXF_NONE), D3D_OK);
    EXPECT_EQ(Read(plain2.get(), 4).values, p.values);
    const Pixels before = Read(plainSmall.get(), 4);
    EXPECT_EQ(device->StretchRect(plain.get(), nullptr, plainSmall.get(), nullptr, D3DTEXF_POINT), D3DERR_INVALIDCALL);
    // A render target never goes to an offscreen plain surface.
    EXPECT_EQ(device->StretchRect(rtSmall.get(), nullptr, plainSmall.get(), nullptr, D3DTEXF_NONE),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(Read(plainSmall.get(), 4).values, before.values);
    // Both surfaces in D3DPOOL_DEFAULT.
    EXPECT_EQ(device->StretchRect(sys.get(), nullptr, rt.get(), nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->StretchRect(scratch.get(), nullptr, rt.get(), nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->StretchRect(rt.get(), nullptr, sys.get(), nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    // The back buffer is a render target source and destination.
    auto bb = f.BackBuffer();
    auto bbSized = Target(device, 64, 48, D3DFMT_X8R8G8B8);
    EXPECT_EQ(device->StretchRect(bb.get(), nullptr, bbSized.get(), nullptr, D3DTEXF_NONE), D3D_OK);
    EXPECT_EQ(device->StretchRect(plain.get(), nullptr, bb.get(), nullptr, D3DTEXF_LINEAR), D3D_OK);
    EXPECT_EQ(device->StretchRect(nullptr, nullptr, rt.get(), nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->StretchRect(rt.get(), nullptr, nullptr, nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
}

TEST_F(StretchRectTest, SameSurfaceCopiesOnlyBetweenDisjointRectanglesOfOneSize) {
    auto rt = Target(device, 16, 16, D3DFMT_A8R8G8B8);
    const Pixels s = Fill(rt.get(), 4, 12);
    const RECT a = {0, 0, 6, 5}, b = {8, 9, 14, 14};
    ASSERT_EQ(device->StretchRect(rt.get(), &a, rt.get(), &b, D3DTEXF_NONE), D3D_OK);
    const Pixels expected = ExpectedPoint(s, a, s, b);
    EXPECT_EQ(Read(rt.get(), 4).values, expected.values);
    const RECT overlapping = {3, 2, 9, 7}, stretched = {8, 8, 16, 16};
    EXPECT_EQ(device->StretchRect(rt.get(), &a, rt.get(), &overlapping, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->StretchRect(rt.get(), &a, rt.get(), &stretched, D3DTEXF_LINEAR), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->StretchRect(rt.get(), nullptr, rt.get(), nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    EXPECT_EQ(Read(rt.get(), 4).values, expected.values);
}

TEST_F(StretchRectTest, RefusesBadFiltersAndRectangles) {
    auto src = Target(device, 16, 16, D3DFMT_A8R8G8B8);
    auto dst = Target(device, 8, 8, D3DFMT_A8R8G8B8);
    Fill(src.get(), 4, 13);
    const Pixels before = Fill(dst.get(), 4, 14);
    for (D3DTEXTUREFILTERTYPE filter : {D3DTEXF_ANISOTROPIC, D3DTEXF_PYRAMIDALQUAD, D3DTEXF_GAUSSIANQUAD,
                                        D3DTEXF_CONVOLUTIONMONO, D3DTEXTUREFILTERTYPE(99)}) {
        EXPECT_EQ(device->StretchRect(src.get(), nullptr, dst.get(), nullptr, filter), D3DERR_INVALIDCALL) << filter;
    }
    // Inverted (mirroring), empty, negative and outside rectangles.
    const RECT bad[] = {{8, 0, 0, 8}, {0, 8, 8, 0}, {0, 0, 0, 8}, {0, 0, 8, 0},
                        {-1, 0, 8, 8}, {0, -1, 8, 8}, {0, 0, 17, 8}, {0, 0, 8, 17}};
    for (const RECT& r : bad) {
        EXPECT_EQ(device->StretchRect(src.get(), &r, dst.get(), nullptr, D3DTEXF_POINT), D3DERR_INVALIDCALL)
            << r.left << "," << r.top << "," << r.right << "," << r.bottom;
    }
    const RECT badDest[] = {{8, 0, 0, 8}, {0, 0, 0, 8}, {-1, 0, 4, 4}, {0, 0, 9, 8}, {0, 0, 8, 9}};
    for (const RECT& r : badDest) {
        EXPECT_EQ(device->StretchRect(src.get(), nullptr, dst.get(), &r, D3DTEXF_POINT), D3DERR_INVALIDCALL)
            << r.left << "," << r.top << "," << r.right << "," << r.bottom;
    }
    // Locked surfaces.
    D3DLOCKED_RECT locked;
    ASSERT_EQ(src->LockRect(&locked, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(device->StretchRect(src.get(), nullptr, dst.get(), nullptr, D3DTEXF_POINT), D3DERR_INVALIDCALL);
    src->UnlockRect();
    ASSERT_EQ(dst->LockRect(&locked, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(device->StretchRect(src.get(), nullptr, dst.get(), nullptr, D3DTEXF_POINT), D3DERR_INVALIDCALL);
    dst->UnlockRect();
    EXPECT_EQ(Read(dst.get(), 2 * 2).values, before.values);
    // Another device's surface.
    DeviceFixture other{32, 32, D3DFMT_X8R8G8B8};
    auto foreign = Target(other.device.get(), 8, 8, D3DFMT_A8R8G8B8);
    EXPECT_EQ(device->StretchRect(foreign.get(), nullptr, dst.get(), nullptr, D3DTEXF_POINT), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->StretchRect(src.get(), nullptr, foreign.get(), nullptr, D3DTEXF_POINT), D3DERR_INVALIDCALL);
}

TEST_F(StretchRectTest, CopiesWholeDepthStencilSurfacesOutsideScenes) {
    auto src = Depth(device, 16, 8, D3DFMT_D16_LOCKABLE);
    auto dst = Depth(device, 16, 8, D3DFMT_D16_LOCKABLE);
    const Pixels s = Fill(src.get(), 2, 15);
    Fill(dst.get(), 2, 16);
    ASSERT_EQ(device->StretchRect(src.get(), nullptr, dst.get(), nullptr, D3DTEXF_NONE), D3D_OK);
    EXPECT_EQ(Read(dst.get(), 2).values, s.values);
    // Explicit full rectangles are whole-surface copies too.
    const RECT full = {0, 0, 16, 8};
    EXPECT_EQ(device->StretchRect(src.get(), &full, dst.get(), &full, D3DTEXF_POINT), D3D_OK);

    const Pixels before = Fill(dst.get(), 2, 17);
    const RECT part = {0, 0, 8, 8};
    EXPECT_EQ(device->StretchRect(src.get(), &part, dst.get(), &part, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->StretchRect(src.get(), nullptr, dst.get(), &part, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    auto smaller = Depth(device, 8, 8, D3DFMT_D16_LOCKABLE);
    EXPECT_EQ(device->StretchRect(src.get(), nullptr, smaller.get(), nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    auto otherFormat = Depth(device, 16, 8, D3DFMT_D24S8);
    EXPECT_EQ(device->StretchRect(src.get(), nullptr, otherFormat.get(), nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    auto discardable = Depth(device, 16, 8, D3DFMT_D24S8, TRUE);
    auto plainD24 = Depth(device, 16, 8, D3DFMT_D24S8);
    EXPECT_EQ(device->StretchRect(discardable.get(), nullptr, plainD24.get(), nullptr, D3DTEXF_NONE),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(device->StretchRect(plainD24.get(), nullptr, discardable.get(), nullptr, D3DTEXF_NONE),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(device->StretchRect(otherFormat.get(), nullptr, plainD24.get(), nullptr, D3DTEXF_NONE), D3D_OK);
    // Depth and color never mix.
    auto rt = Target(device, 16, 8, D3DFMT_A8R8G8B8);
    EXPECT_EQ(device->StretchRect(rt.get(), nullptr, dst.get(), nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->StretchRect(src.get(), nullptr, rt.get(), nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    // Not inside BeginScene/EndScene (color copies are fine there).
    ASSERT_EQ(device->BeginScene(), D3D_OK);
    EXPECT_EQ(device->StretchRect(src.get(), nullptr, dst.get(), nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    auto rt2 = Target(device, 16, 8, D3DFMT_A8R8G8B8);
    EXPECT_EQ(device->StretchRect(rt.get(), nullptr, rt2.get(), nullptr, D3DTEXF_NONE), D3D_OK);
    ASSERT_EQ(device->EndScene(), D3D_OK);
    EXPECT_EQ(Read(dst.get(), 2).values, before.values);
}

}  // namespace
