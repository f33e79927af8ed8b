// IDirect3DDevice9::ColorFill: fills of D3DPOOL_DEFAULT offscreen plain
// surfaces and render targets, the color converted to each format by the
// D3D9 UNORM rule computed here, and the refusals of its reference page.
#include "copy_test_support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace copy_test;
using device_test::DeviceFixture;

class ColorFillTest : public ::testing::Test {
protected:
    DeviceFixture f{64, 48, D3DFMT_X8R8G8B8};
    IDirect3DDevice9* device = f.device.get();
};

// round(c / 255 * (2^bits - 1)) placed at `shift`.
uint64_t Field(D3DCOLOR color, unsigned channelShift, unsigned bits, unsigned shift) {
    const unsigned c = (color >> channelShift) & 0xff;
    return uint64_t(std::floor(double(c) * double((1ull << bits) - 1) / 255.0 + 0.5)) << shift;
}
uint64_t Ones(unsigned bits, unsigned shift) { return ((1ull << bits) - 1) << shift; }

constexpr unsigned A = 24, R = 16, G = 8, B = 0;

struct FormatCase {
    D3DFORMAT format;
    unsigned bytes;
    uint64_t (*expected)(D3DCOLOR);
};

const FormatCase kFormats[] = {
    {D3DFMT_A8R8G8B8, 4, [](D3DCOLOR c) { return uint64_t(c); }},
    {D3DFMT_X8R8G8B8, 4, [](D3DCOLOR c) { return uint64_t(c | 0xff000000u); }},
    {D3DFMT_R8G8B8, 3, [](D3DCOLOR c) { return uint64_t(c & 0xffffffu); }},
    {D3DFMT_R5G6B5, 2, [](D3DCOLOR c) { return Field(c, R, 5, 11) | Field(c, G, 6, 5) | Field(c, B, 5, 0); }},
    {D3DFMT_X1R5G5B5, 2,
     [](D3DCOLOR c) { return Ones(1, 15) | Field(c, R, 5, 10) | Field(c, G, 5, 5) | Field(c, B, 5, 0); }},
    {D3DFMT_A1R5G5B5, 2,
     [](D3DCOLOR c) { return Field(c, A, 1, 15) | Field(c, R, 5, 10) | Field(c, G, 5, 5) | Field(c, B, 5, 0); }},
    {D3DFMT_A4R4G4B4, 2,
     [](D3DCOLOR c) { return Field(c, A, 4, 12) | Field(c, R, 4, 8) | Field(c, G, 4, 4) | Field(c, B, 4, 0); }},
    {D3DFMT_X4R4G4B4, 2,
     [](D3DCOLOR c) { return Ones(4, 12) | Field(c, R, 4, 8) | Field(c, G, 4, 4) | Field(c, B, 4, 0); }},
    {D3DFMT_A2R10G10B10, 4,
     [](D3DCOLOR c) { return Field(c, A, 2, 30) | Field(c, R, 10, 20) | Field(c, G, 10, 10) | Field(c, B, 10, 0); }},
    {D3DFMT_A2B10G10R10, 4,
     [](D3DCOLOR c) { return Field(c, A, 2, 30) | Field(c, B, 10, 20) | Field(c, G, 10, 10) | Field(c, R, 10, 0); }},
    {D3DFMT_A8B8G8R8, 4,
     [](D3DCOLOR c) { return Field(c, A, 8, 24) | Field(c, B, 8, 16) | Field(c, G, 8, 8) | Field(c, R, 8, 0); }},
    {D3DFMT_X8B8G8R8, 4,
     [](D3DCOLOR c) { return Ones(8, 24) | Field(c, B, 8, 16) | Field(c, G, 8, 8) | Field(c, R, 8, 0); }},
};

TEST_F(ColorFillTest, FillsTheWholeSurfaceInEachFormat) {
    const D3DCOLOR colors[] = {0x80402010u, 0xffffffffu, 0x00000000u, 0x7f9ac355u, 0x01fe8081u};
    unsigned tested = 0;
    for (const FormatCase& c : kFormats) {
        IDirect3DSurface9* raw = nullptr;
        if (FAILED(device->CreateOffscreenPlainSurface(9, 7, c.format, D3DPOOL_DEFAULT, &raw, nullptr))) continue;
        ComPtr<IDirect3DSurface9> surface(raw);
        ++tested;
        for (D3DCOLOR color : colors) {
            ASSERT_EQ(device->ColorFill(surface.get(), nullptr, color), D3D_OK) << c.format;
            const Pixels p = Read(surface.get(), c.bytes);
            const uint64_t want = c.expected(color);
            for (uint64_t v : p.values) ASSERT_EQ(v, want) << "format " << c.format << " color " << std::hex << color;
        }
    }
    EXPECT_GE(tested, 8u);  // at least the formats issue 2 supports as plain surfaces
}

TEST_F(ColorFillTest, FillsOnlyTheRectangle) {
    auto rt = Target(device, 20, 16, D3DFMT_A8R8G8B8);
    const Pixels before = Fill(rt.get(), 4, 1);
    const RECT rect = {3, 4, 17, 9};
    ASSERT_EQ(device->ColorFill(rt.get(), &rect, 0x12345678u), D3D_OK);
    const Pixels after = Read(rt.get(), 4);
    for (UINT y = 0; y < 16; ++y) {
        for (UINT x = 0; x < 20; ++x) {
            const bool inside = LONG(x) >= rect.left && LONG(x) < rect.right && LONG(y) >= rect.top &&
                                LONG(y) < rect.bottom;
            EXPECT_EQ(after.At(x, y), inside ? 0x12345678u : before.At(x, y)) << x << "," << y;
        }
    }
}

TEST_F(ColorFillTest, FillsTheBackBufferAndWorksInsideAScene) {
    auto bb = f.BackBuffer();
    ASSERT_EQ(device->BeginScene(), D3D_OK);
    ASSERT_EQ(device->ColorFill(bb.get(), nullptr, 0x00abcdefu), D3D_OK);
    ASSERT_EQ(device->EndScene(), D3D_OK);
    device_test::RenderTargetReader reader(device, bb.get(), 4);
    reader.Update();
    EXPECT_EQ(reader.At(0, 0), 0xffabcdefu);  // X8R8G8B8: X bits written as ones
    EXPECT_EQ(reader.At(63, 47), 0xffabcdefu);
}

TEST_F(ColorFillTest, RefusesWhatTheReferenceRulesOut) {
    auto rt = Target(device, 16, 16, D3DFMT_A8R8G8B8);
    const Pixels before = Fill(rt.get(), 4, 2);
    auto sys = Offscreen(device, 16, 16, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
    auto scratch = Offscreen(device, 16, 16, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH);
    auto depth = Depth(device, 16, 16, D3DFMT_D16_LOCKABLE);
    EXPECT_EQ(device->ColorFill(sys.get(), nullptr, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->ColorFill(scratch.get(), nullptr, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->ColorFill(depth.get(), nullptr, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->ColorFill(nullptr, nullptr, 0), D3DERR_INVALIDCALL);
    const RECT bad[] = {{0, 0, 17, 4}, {0, 0, 4, 17}, {-1, 0, 4, 4}, {0, -1, 4, 4},
                        {4, 4, 2, 8},  {4, 4, 8, 2},  {4, 4, 4, 8}, {4, 4, 8, 4}};
    for (const RECT& r : bad) {
        EXPECT_EQ(device->ColorFill(rt.get(), &r, 0xff00ff00u), D3DERR_INVALIDCALL)
            << r.left << "," << r.top << "," << r.right << "," << r.bottom;
    }
    D3DLOCKED_RECT locked;
    ASSERT_EQ(rt->LockRect(&locked, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(device->ColorFill(rt.get(), nullptr, 0), D3DERR_INVALIDCALL);
    rt->UnlockRect();
    EXPECT_EQ(Read(rt.get(), 4).values, before.values);
    DeviceFixture other{32, 32, D3DFMT_X8R8G8B8};
    auto foreign = Target(other.device.get(), 8, 8, D3DFMT_A8R8G8B8);
    EXPECT_EQ(device->ColorFill(foreign.get(), nullptr, 0), D3DERR_INVALIDCALL);
}

}  // namespace
