// ColorFill beyond the D3DCOLOR formats: "ColorFill will work with all
// formats" (reference page), so luminance, A8, float, bump, YUY2/UYVY and
// DXT surfaces fill through the float4 codec. Expected values follow the
// format definitions: the color as c / 255 per channel; UNORM stored =
// round(x * (2^n - 1)); luminance the BT.709 luma; floats x itself; YUY2 and
// UYVY BT.601 studio swing (soft9's matrix, texel_codec.h); DXT1 by the S3TC
// block definition.
#include "copy_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace {

using namespace copy_test;
using device_test::DeviceFixture;

class ColorFillFormatsTest : public ::testing::Test {
protected:
    DeviceFixture f{64, 48, D3DFMT_X8R8G8B8};
    IDirect3DDevice9* device = f.device.get();

    // A DEFAULT-pool plain surface, or null when soft9 does not offer one.
    ComPtr<IDirect3DSurface9> Plain(UINT w, UINT h, D3DFORMAT format) {
        IDirect3DSurface9* raw = nullptr;
        if (FAILED(device->CreateOffscreenPlainSurface(w, h, format, D3DPOOL_DEFAULT, &raw, nullptr))) return {};
        return ComPtr<IDirect3DSurface9>(raw);
    }
};

double Unit(D3DCOLOR color, unsigned shift) { return double((color >> shift) & 0xff) / 255.0; }
uint64_t UNorm(double x, unsigned bits) { return uint64_t(std::floor(x * double((1ull << bits) - 1) + 0.5)); }
double Luma(D3DCOLOR c) { return 0.2126 * Unit(c, 16) + 0.7152 * Unit(c, 8) + 0.0722 * Unit(c, 0); }
uint32_t FloatBits(double x) {
    const float f = float(x);
    uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    return bits;
}
// binary16 -> value (normal numbers and zero suffice here).
double HalfValue(uint16_t h) {
    const int exponent = (h >> 10) & 0x1f;
    const double fraction = double(h & 0x3ff) / 1024.0;
    const double magnitude = exponent == 0 ? std::ldexp(fraction, -14) : std::ldexp(1.0 + fraction, exponent - 15);
    return (h & 0x8000) ? -magnitude : magnitude;
}

void ExpectAll(IDirect3DSurface9* surface, UINT bytes, uint64_t want, D3DFORMAT format, D3DCOLOR color) {
    const Pixels p = Read(surface, bytes);
    for (uint64_t v : p.values) {
        ASSERT_EQ(v, want) << "format " << format << " color " << std::hex << color;
    }
}

const D3DCOLOR kColors[] = {0x80402010u, 0xffffffffu, 0x00000000u, 0x7f9ac355u, 0x01fe8081u, 0xffff0000u};

TEST_F(ColorFillFormatsTest, LuminanceAndAlphaFormats) {
    for (D3DCOLOR c : kColors) {
        if (auto s = Plain(5, 3, D3DFMT_L8)) {
            ASSERT_EQ(device->ColorFill(s.get(), nullptr, c), D3D_OK);
            ExpectAll(s.get(), 1, UNorm(Luma(c), 8), D3DFMT_L8, c);
        } else {
            ADD_FAILURE() << "no L8 surface";
        }
        if (auto s = Plain(5, 3, D3DFMT_A8L8)) {
            ASSERT_EQ(device->ColorFill(s.get(), nullptr, c), D3D_OK);
            ExpectAll(s.get(), 2, UNorm(Unit(c, 24), 8) << 8 | UNorm(Luma(c), 8), D3DFMT_A8L8, c);
        }
        if (auto s = Plain(5, 3, D3DFMT_A4L4)) {
            ASSERT_EQ(device->ColorFill(s.get(), nullptr, c), D3D_OK);
            ExpectAll(s.get(), 1, UNorm(Unit(c, 24), 4) << 4 | UNorm(Luma(c), 4), D3DFMT_A4L4, c);
        }
        if (auto s = Plain(5, 3, D3DFMT_L16)) {
            ASSERT_EQ(device->ColorFill(s.get(), nullptr, c), D3D_OK);
            ExpectAll(s.get(), 2, UNorm(Luma(c), 16), D3DFMT_L16, c);
        }
        if (auto s = Plain(5, 3, D3DFMT_A8)) {
            ASSERT_EQ(device->ColorFill(s.get(), nullptr, c), D3D_OK);
            ExpectAll(s.get(), 1, c >> 24, D3DFMT_A8, c);
        } else {
            ADD_FAILURE() << "no A8 surface";
        }
    }
}

TEST_F(ColorFillFormatsTest, SixteenBitUNormFormats) {
    for (D3DCOLOR c : kColors) {
        auto s = Plain(4, 4, D3DFMT_A16B16G16R16);
        ASSERT_TRUE(s);
        ASSERT_EQ(device->ColorFill(s.get(), nullptr, c), D3D_OK);
        // c / 255 * 65535 = c * 257.
        const uint64_t want = uint64_t(c >> 24) * 257 << 48 | uint64_t(c & 0xff) * 257 << 32 |
                              uint64_t((c >> 8) & 0xff) * 257 << 16 | uint64_t((c >> 16) & 0xff) * 257;
        ExpectAll(s.get(), 8, want, D3DFMT_A16B16G16R16, c);
        auto g = Plain(4, 4, D3DFMT_G16R16);
        ASSERT_TRUE(g);
        ASSERT_EQ(device->ColorFill(g.get(), nullptr, c), D3D_OK);
        ExpectAll(g.get(), 4, uint64_t((c >> 8) & 0xff) * 257 << 16 | uint64_t((c >> 16) & 0xff) * 257,
                  D3DFMT_G16R16, c);
    }
}

TEST_F(ColorFillFormatsTest, FloatFormatsStoreTheUnitValue) {
    for (D3DCOLOR c : kColors) {
        auto r32 = Plain(3, 2, D3DFMT_R32F);
        ASSERT_TRUE(r32);
        ASSERT_EQ(device->ColorFill(r32.get(), nullptr, c), D3D_OK);
        ExpectAll(r32.get(), 4, FloatBits(Unit(c, 16)), D3DFMT_R32F, c);
        auto g32 = Plain(3, 2, D3DFMT_G32R32F);
        ASSERT_TRUE(g32);
        ASSERT_EQ(device->ColorFill(g32.get(), nullptr, c), D3D_OK);
        ExpectAll(g32.get(), 8, uint64_t(FloatBits(Unit(c, 8))) << 32 | FloatBits(Unit(c, 16)), D3DFMT_G32R32F, c);

        auto h = Plain(3, 2, D3DFMT_A16B16G16R16F);
        ASSERT_TRUE(h);
        ASSERT_EQ(device->ColorFill(h.get(), nullptr, c), D3D_OK);
        const Pixels p = Read(h.get(), 8);
        const unsigned shifts[4] = {16, 8, 0, 24};  // r, g, b, a at bits 0, 16, 32, 48
        for (unsigned i = 0; i < 4; ++i) {
            const double want = Unit(c, shifts[i]);
            const double got = HalfValue(uint16_t(p.At(0, 0) >> (16 * i)));
            // The nearest half: within half a unit in the last place
            // (2^-11 in [0.5, 1), finer below).
            EXPECT_LE(std::fabs(got - want), std::ldexp(1.0, -12)) << std::hex << c << " channel " << i;
            if (want == 0.0 || want == 1.0) {
                EXPECT_EQ(got, want);
            }
        }
        for (uint64_t v : p.values) EXPECT_EQ(v, p.At(0, 0));

        auto r16 = Plain(3, 2, D3DFMT_R16F);
        ASSERT_TRUE(r16);
        ASSERT_EQ(device->ColorFill(r16.get(), nullptr, c), D3D_OK);
        EXPECT_EQ(Read(r16.get(), 2).At(2, 1), p.At(0, 0) & 0xffff);  // same red half as above
    }
}

TEST_F(ColorFillFormatsTest, BumpFormatsTakeThePositiveRange) {
    auto s = Plain(4, 2, D3DFMT_V8U8);
    if (!s) GTEST_SKIP() << "no V8U8 plain surface";
    const D3DCOLOR c = 0x00ff8000u;  // U (red) 1.0, V (green) 128/255
    ASSERT_EQ(device->ColorFill(s.get(), nullptr, c), D3D_OK);
    // SNORM: stored = round(x * 127).
    const uint64_t u = uint64_t(std::lround(1.0 * 127)), v = uint64_t(std::lround(128.0 / 255.0 * 127));
    ExpectAll(s.get(), 2, v << 8 | u, D3DFMT_V8U8, c);
}

// BT.601 studio swing, rounded to nearest.
struct Yuv {
    unsigned y, cb, cr;
};
Yuv ToYuv(D3DCOLOR c) {
    const double r = Unit(c, 16), g = Unit(c, 8), b = Unit(c, 0);
    const double y = 0.299 * r + 0.587 * g + 0.114 * b;
    return {unsigned(std::floor(16 + 219 * y + 0.5)), unsigned(std::floor(128 + 224 * (b - y) / 1.772 + 0.5)),
            unsigned(std::floor(128 + 224 * (r - y) / 1.402 + 0.5))};
}

TEST_F(ColorFillFormatsTest, YuvSurfacesFillEveryMacroPixel) {
    EXPECT_EQ(ToYuv(0xffff0000u).y, 81u);  // the worked values of BT.601 red
    EXPECT_EQ(ToYuv(0xffff0000u).cb, 90u);
    EXPECT_EQ(ToYuv(0xffff0000u).cr, 240u);
    for (D3DFORMAT format : {D3DFMT_YUY2, D3DFMT_UYVY}) {
        auto s = Plain(8, 4, format);
        ASSERT_TRUE(s) << "CheckDeviceFormat offers " << format << " as a plain surface";
        for (D3DCOLOR c : kColors) {
            ASSERT_EQ(device->ColorFill(s.get(), nullptr, c), D3D_OK);
            const Yuv yuv = ToYuv(c);
            const uint64_t want = format == D3DFMT_YUY2
                                      ? (uint64_t(yuv.cr) << 24 | uint64_t(yuv.y) << 16 | yuv.cb << 8 | yuv.y)
                                      : (uint64_t(yuv.y) << 24 | uint64_t(yuv.cr) << 16 | yuv.y << 8 | yuv.cb);
            D3DLOCKED_RECT locked;
            ASSERT_EQ(s->LockRect(&locked, nullptr, D3DLOCK_READONLY), D3D_OK);
            for (UINT y = 0; y < 4; ++y) {
                for (UINT x = 0; x < 4; ++x) {
                    uint32_t v;
                    std::memcpy(&v, static_cast<const uint8_t*>(locked.pBits) + y * locked.Pitch + 4 * x, 4);
                    EXPECT_EQ(v, want) << format << " " << std::hex << c;
                }
            }
            s->UnlockRect();
        }
        // A rectangle must hold whole macro-pixels (or end at the edge).
        const RECT odd[] = {{1, 0, 4, 2}, {0, 0, 3, 2}};
        for (const RECT& r : odd) EXPECT_EQ(device->ColorFill(s.get(), &r, 0), D3DERR_INVALIDCALL) << r.left;
        auto edge = Plain(7, 2, format);
        ASSERT_TRUE(edge);
        const RECT toEdge = {4, 0, 7, 2};
        EXPECT_EQ(device->ColorFill(edge.get(), &toEdge, 0xffffffffu), D3D_OK);
    }
}

TEST_F(ColorFillFormatsTest, YuvRectangleFillsOnlyItsMacroPixels) {
    auto s = Plain(8, 2, D3DFMT_YUY2);
    ASSERT_TRUE(s);
    ASSERT_EQ(device->ColorFill(s.get(), nullptr, 0xff000000u), D3D_OK);  // Y 16, Cb = Cr = 128
    const RECT rect = {2, 1, 6, 2};
    ASSERT_EQ(device->ColorFill(s.get(), &rect, 0xffffffffu), D3D_OK);  // Y 235
    D3DLOCKED_RECT locked;
    ASSERT_EQ(s->LockRect(&locked, nullptr, D3DLOCK_READONLY), D3D_OK);
    for (UINT y = 0; y < 2; ++y) {
        for (UINT m = 0; m < 4; ++m) {
            uint32_t v;
            std::memcpy(&v, static_cast<const uint8_t*>(locked.pBits) + y * locked.Pitch + 4 * m, 4);
            const bool inside = y == 1 && (m == 1 || m == 2);
            EXPECT_EQ(v, inside ? 0x80eb80ebu : 0x80108010u) << y << "," << m;
        }
    }
    s->UnlockRect();
}

// The DXT1 color of index i of a block (S3TC): 565 endpoints, two
// interpolants when color0 > color1, else one and transparent black.
struct Rgb {
    double r, g, b;
    bool transparent;
};
Rgb Dxt1Texel(uint16_t c0, uint16_t c1, unsigned index) {
    const auto expand = [](uint16_t c) {
        return Rgb{double(c >> 11) / 31.0, double((c >> 5) & 63) / 63.0, double(c & 31) / 31.0, false};
    };
    const Rgb a = expand(c0), b = expand(c1);
    const auto mix = [&](double wa, double wb) {
        return Rgb{a.r * wa + b.r * wb, a.g * wa + b.g * wb, a.b * wa + b.b * wb, false};
    };
    switch (index) {
    case 0: return a;
    case 1: return b;
    case 2: return c0 > c1 ? mix(2.0 / 3, 1.0 / 3) : mix(0.5, 0.5);
    default: return c0 > c1 ? mix(1.0 / 3, 2.0 / 3) : Rgb{0, 0, 0, true};
    }
}

TEST_F(ColorFillFormatsTest, Dxt1BlocksEncodeTheColor) {
    auto s = Plain(8, 8, D3DFMT_DXT1);
    if (!s) GTEST_SKIP() << "no DXT1 plain surface";
    const D3DCOLOR red = 0xffff0000u;  // 565 exact: (31, 0, 0)
    ASSERT_EQ(device->ColorFill(s.get(), nullptr, red), D3D_OK);
    D3DLOCKED_RECT locked;
    ASSERT_EQ(s->LockRect(&locked, nullptr, D3DLOCK_READONLY), D3D_OK);
    for (UINT by = 0; by < 2; ++by) {
        for (UINT bx = 0; bx < 2; ++bx) {
            const uint8_t* block = static_cast<const uint8_t*>(locked.pBits) + by * locked.Pitch + 8 * bx;
            const uint16_t c0 = uint16_t(block[0] | block[1] << 8), c1 = uint16_t(block[2] | block[3] << 8);
            const uint32_t indices = uint32_t(block[4] | block[5] << 8 | block[6] << 16 | uint32_t(block[7]) << 24);
            for (unsigned t = 0; t < 16; ++t) {
                const Rgb texel = Dxt1Texel(c0, c1, (indices >> (2 * t)) & 3);
                EXPECT_FALSE(texel.transparent);
                EXPECT_NEAR(texel.r, 1.0, 1e-9);
                EXPECT_NEAR(texel.g, 0.0, 1e-9);
                EXPECT_NEAR(texel.b, 0.0, 1e-9);
            }
        }
    }
    s->UnlockRect();
    const RECT unaligned = {2, 0, 8, 4};
    EXPECT_EQ(device->ColorFill(s.get(), &unaligned, 0), D3DERR_INVALIDCALL);
    const RECT aligned = {4, 4, 8, 8};
    EXPECT_EQ(device->ColorFill(s.get(), &aligned, 0xff000000u), D3D_OK);
}

TEST_F(ColorFillFormatsTest, PalettizedFormatsAreRefused) {
    auto s = Plain(4, 4, D3DFMT_P8);
    if (!s) GTEST_SKIP() << "no P8 plain surface";
    const Pixels before = Fill(s.get(), 1);
    EXPECT_EQ(device->ColorFill(s.get(), nullptr, 0xffffffffu), D3DERR_INVALIDCALL);
    EXPECT_EQ(Read(s.get(), 1).values, before.values);
}

}  // namespace
