// DecodeBlock / EncodeBlock for the one-texel formats, palettes and the
// 4:2:2 video formats. Expected bits and values are computed here from the
// D3D9 definitions (bit layouts as the D3DFORMAT names spell them, UNORM
// v / (2^n - 1), SNORM v / (2^(n-1) - 1)), never by the code under test.
#include "core/format/format_info.h"
#include "core/format/texel_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace soft9 {
namespace {

enum Ch { R, G, B, A, L, X };
enum Kind { UN, SN, HF, F32 };
struct Field {
    Ch ch;
    Kind kind;
    unsigned shift, bits;
};
struct Layout {
    D3DFORMAT format;
    unsigned bytes;
    std::vector<Field> fields;
};

const std::vector<Layout>& Layouts() {
    static const std::vector<Layout> layouts = {
        {D3DFMT_A8R8G8B8, 4, {{A, UN, 24, 8}, {R, UN, 16, 8}, {G, UN, 8, 8}, {B, UN, 0, 8}}},
        {D3DFMT_X8R8G8B8, 4, {{X, UN, 24, 8}, {R, UN, 16, 8}, {G, UN, 8, 8}, {B, UN, 0, 8}}},
        {D3DFMT_A8B8G8R8, 4, {{A, UN, 24, 8}, {B, UN, 16, 8}, {G, UN, 8, 8}, {R, UN, 0, 8}}},
        {D3DFMT_X8B8G8R8, 4, {{X, UN, 24, 8}, {B, UN, 16, 8}, {G, UN, 8, 8}, {R, UN, 0, 8}}},
        {D3DFMT_R8G8B8, 3, {{R, UN, 16, 8}, {G, UN, 8, 8}, {B, UN, 0, 8}}},
        {D3DFMT_R5G6B5, 2, {{R, UN, 11, 5}, {G, UN, 5, 6}, {B, UN, 0, 5}}},
        {D3DFMT_X1R5G5B5, 2, {{X, UN, 15, 1}, {R, UN, 10, 5}, {G, UN, 5, 5}, {B, UN, 0, 5}}},
        {D3DFMT_A1R5G5B5, 2, {{A, UN, 15, 1}, {R, UN, 10, 5}, {G, UN, 5, 5}, {B, UN, 0, 5}}},
        {D3DFMT_A4R4G4B4, 2, {{A, UN, 12, 4}, {R, UN, 8, 4}, {G, UN, 4, 4}, {B, UN, 0, 4}}},
        {D3DFMT_X4R4G4B4, 2, {{X, UN, 12, 4}, {R, UN, 8, 4}, {G, UN, 4, 4}, {B, UN, 0, 4}}},
        {D3DFMT_A2R10G10B10, 4, {{A, UN, 30, 2}, {R, UN, 20, 10}, {G, UN, 10, 10}, {B, UN, 0, 10}}},
        {D3DFMT_A2B10G10R10, 4, {{A, UN, 30, 2}, {B, UN, 20, 10}, {G, UN, 10, 10}, {R, UN, 0, 10}}},
        {D3DFMT_G16R16, 4, {{G, UN, 16, 16}, {R, UN, 0, 16}}},
        {D3DFMT_A16B16G16R16, 8, {{A, UN, 48, 16}, {B, UN, 32, 16}, {G, UN, 16, 16}, {R, UN, 0, 16}}},
        {D3DFMT_R3G3B2, 1, {{R, UN, 5, 3}, {G, UN, 2, 3}, {B, UN, 0, 2}}},
        {D3DFMT_A8R3G3B2, 2, {{A, UN, 8, 8}, {R, UN, 5, 3}, {G, UN, 2, 3}, {B, UN, 0, 2}}},
        {D3DFMT_A8, 1, {{A, UN, 0, 8}}},
        {D3DFMT_L8, 1, {{L, UN, 0, 8}}},
        {D3DFMT_A8L8, 2, {{A, UN, 8, 8}, {L, UN, 0, 8}}},
        {D3DFMT_A4L4, 1, {{A, UN, 4, 4}, {L, UN, 0, 4}}},
        {D3DFMT_L16, 2, {{L, UN, 0, 16}}},
        // Bump formats: U -> r, V -> g, W -> b, Q -> a; L (unsigned) -> b.
        {D3DFMT_V8U8, 2, {{G, SN, 8, 8}, {R, SN, 0, 8}}},
        {D3DFMT_L6V5U5, 2, {{B, UN, 10, 6}, {G, SN, 5, 5}, {R, SN, 0, 5}}},
        {D3DFMT_X8L8V8U8, 4, {{X, UN, 24, 8}, {B, UN, 16, 8}, {G, SN, 8, 8}, {R, SN, 0, 8}}},
        {D3DFMT_Q8W8V8U8, 4, {{A, SN, 24, 8}, {B, SN, 16, 8}, {G, SN, 8, 8}, {R, SN, 0, 8}}},
        {D3DFMT_V16U16, 4, {{G, SN, 16, 16}, {R, SN, 0, 16}}},
        {D3DFMT_A2W10V10U10, 4, {{A, UN, 30, 2}, {B, SN, 20, 10}, {G, SN, 10, 10}, {R, SN, 0, 10}}},
        {D3DFMT_Q16W16V16U16, 8, {{A, SN, 48, 16}, {B, SN, 32, 16}, {G, SN, 16, 16}, {R, SN, 0, 16}}},
        {D3DFMT_R16F, 2, {{R, HF, 0, 16}}},
        {D3DFMT_G16R16F, 4, {{G, HF, 16, 16}, {R, HF, 0, 16}}},
        {D3DFMT_A16B16G16R16F, 8, {{A, HF, 48, 16}, {B, HF, 32, 16}, {G, HF, 16, 16}, {R, HF, 0, 16}}},
        {D3DFMT_R32F, 4, {{R, F32, 0, 32}}},
        {D3DFMT_G32R32F, 8, {{G, F32, 32, 32}, {R, F32, 0, 32}}},
        {D3DFMT_A32B32G32R32F, 16, {{A, F32, 96, 32}, {B, F32, 64, 32}, {G, F32, 32, 32}, {R, F32, 0, 32}}},
    };
    return layouts;
}

__extension__ typedef unsigned __int128 U128;

U128 ReadLE(const uint8_t* p, unsigned n) {
    U128 v = 0;
    for (unsigned i = 0; i < n; ++i) v |= U128(p[i]) << (8 * i);
    return v;
}
uint64_t Mask(unsigned bits) { return bits >= 64 ? ~uint64_t(0) : (uint64_t(1) << bits) - 1; }

// Input values per channel, chosen per kind: UNORM in [0,1], SNORM in
// [-1,1], floats exactly representable as halves (so their bits are known).
float Input(Kind kind, Ch ch) {
    static const float un[] = {0.2f, 0.6f, 0.9f, 0.4f, 0.3f};
    static const float sn[] = {-0.3f, 0.7f, -1.0f, 0.5f, 0.0f};
    static const float hf[] = {0.25f, -2.0f, 1.5f, 0.5f, 0.0f};
    const int i = ch == L ? 4 : int(ch);
    return kind == UN ? un[i] : (kind == SN ? sn[i] : hf[i]);
}
// Their half-float bit patterns (IEEE binary16), for HF fields.
uint16_t HalfBits(Ch ch) {
    static const uint16_t bits[] = {0x3400, 0xc000, 0x3e00, 0x3800};
    return bits[ch];
}

uint64_t ExpectedStored(const Field& f, float x) {
    switch (f.kind) {
    case UN: return uint64_t(std::llround(double(x) * double(Mask(f.bits))));
    case SN: return uint64_t(std::llround(double(x) * double(Mask(f.bits - 1)))) & Mask(f.bits);
    case HF: return HalfBits(f.ch);
    case F32: {
        uint32_t b;
        std::memcpy(&b, &x, 4);
        return b;
    }
    }
    return 0;
}

float ExpectedValue(const Field& f, uint64_t stored) {
    switch (f.kind) {
    case UN: return float(double(stored) / double(Mask(f.bits)));
    case SN: {
        int64_t v = int64_t(stored);
        if (stored >> (f.bits - 1)) v -= int64_t(1) << f.bits;
        if (v == -(int64_t(1) << (f.bits - 1))) return -1.0f;
        return float(double(v) / double(Mask(f.bits - 1)));
    }
    case HF: return Input(HF, f.ch);
    case F32: {
        float v;
        const uint32_t b = uint32_t(stored);
        std::memcpy(&v, &b, 4);
        return v;
    }
    }
    return 0;
}

TEST(TexelCodec, RoundTripEveryPackedFormat) {
    for (const Layout& layout : Layouts()) {
        const FormatInfo* info = FindFormat(layout.format);
        ASSERT_NE(info, nullptr);
        SCOPED_TRACE(info->name);
        ASSERT_EQ(info->bytesPerBlock, layout.bytes);
        ASSERT_TRUE(CanDecodeTexels(layout.format));
        ASSERT_TRUE(CanEncodeTexels(layout.format));
        unsigned w = 0, h = 0;
        ASSERT_TRUE(TexelBlockSize(layout.format, &w, &h));
        EXPECT_EQ(w * h, 1u);

        // The input texel: each channel's value for the kind of field that
        // stores it; luminance formats get a grey input.
        Kind kind = UN;
        for (const Field& f : layout.fields) {
            if (f.ch != X) kind = f.kind;
        }
        float in[4] = {Input(kind, R), Input(kind, G), Input(kind, B), Input(kind, A)};
        bool luminance = false, hasColor = false;
        for (const Field& f : layout.fields) {
            if (f.ch == X) continue;
            in[f.ch == L ? 0 : f.ch] = Input(f.kind, f.ch);
            luminance |= f.ch == L;
            hasColor |= f.ch == R || f.ch == G || f.ch == B || f.ch == L;
        }
        if (luminance) in[1] = in[2] = in[0] = Input(UN, L);
        const Float4 texel = {in[0], in[1], in[2], in[3]};

        uint8_t bytes[20];
        std::memset(bytes, 0xcd, sizeof bytes);
        ASSERT_TRUE(EncodeBlock(layout.format, &texel, bytes));
        for (unsigned i = layout.bytes; i < sizeof bytes; ++i) ASSERT_EQ(bytes[i], 0xcd) << "wrote past the texel";

        U128 expectedBits = 0;
        float expected[4] = {hasColor ? 1.0f : 0.0f, hasColor ? 1.0f : 0.0f, hasColor ? 1.0f : 0.0f, 1.0f};
        for (const Field& f : layout.fields) {
            if (f.ch == X) {
                expectedBits |= U128(Mask(f.bits)) << f.shift;  // X bits written as ones
                continue;
            }
            const float x = f.ch == L ? Input(UN, L) : in[f.ch];
            const uint64_t stored = ExpectedStored(f, x);
            expectedBits |= U128(stored) << f.shift;
            const float value = ExpectedValue(f, stored);
            if (f.ch == L) {
                expected[0] = expected[1] = expected[2] = value;
            } else {
                expected[f.ch] = value;
            }
        }
        const U128 bits = ReadLE(bytes, layout.bytes);
        EXPECT_EQ(uint64_t(bits), uint64_t(expectedBits));
        EXPECT_EQ(uint64_t(bits >> 64), uint64_t(expectedBits >> 64));

        Float4 out = {-7, -7, -7, -7};
        ASSERT_TRUE(DecodeBlock(layout.format, bytes, &out));
        EXPECT_EQ(out.r, expected[0]);
        EXPECT_EQ(out.g, expected[1]);
        EXPECT_EQ(out.b, expected[2]);
        EXPECT_EQ(out.a, expected[3]);

        // Decoded values encode back to the same bits.
        uint8_t again[20];
        ASSERT_TRUE(EncodeBlock(layout.format, &out, again));
        EXPECT_EQ(std::memcmp(bytes, again, layout.bytes), 0);
    }
}

// Every bit pattern of the 8- and 16-bit formats survives decode -> encode
// (the X bits aside, which encode as ones).
TEST(TexelCodec, DecodeEncodeIsIdentityOnSmallFormats) {
    for (const Layout& layout : Layouts()) {
        if (layout.bytes > 2 || layout.fields[0].kind == HF) continue;
        SCOPED_TRACE(FindFormat(layout.format)->name);
        uint64_t xMask = 0;
        for (const Field& f : layout.fields) {
            if (f.ch == X) xMask |= Mask(f.bits) << f.shift;
        }
        for (unsigned v = 0; v < (1u << (8 * layout.bytes)); ++v) {
            const uint8_t in[2] = {uint8_t(v), uint8_t(v >> 8)};
            Float4 t;
            ASSERT_TRUE(DecodeBlock(layout.format, in, &t));
            uint8_t out[2] = {0, 0};
            ASSERT_TRUE(EncodeBlock(layout.format, &t, out));
            const unsigned got = unsigned(ReadLE(out, layout.bytes));
            // SNORM: the most negative code reads -1 and writes back as -max.
            unsigned want = unsigned(v | xMask);
            for (const Field& f : layout.fields) {
                if (f.kind == SN && ((v >> f.shift) & Mask(f.bits)) == (1u << (f.bits - 1))) {
                    want += 1u << f.shift;
                }
            }
            ASSERT_EQ(got, want) << std::hex << v;
        }
    }
}

TEST(TexelCodec, SignedNormalizedRules) {
    Float4 t;
    const uint8_t minimum[2] = {0x80, 0x81};  // U = -128, V = -127: both -1
    ASSERT_TRUE(DecodeBlock(D3DFMT_V8U8, minimum, &t));
    EXPECT_EQ(t.r, -1.0f);
    EXPECT_EQ(t.g, -1.0f);
    EXPECT_EQ(t.b, 1.0f);  // missing W reads 1
    EXPECT_EQ(t.a, 1.0f);
    const Float4 big = {-2.0f, 2.0f, 0, 0};  // clamped
    uint8_t out[2];
    ASSERT_TRUE(EncodeBlock(D3DFMT_V8U8, &big, out));
    EXPECT_EQ(out[0], 0x81);
    EXPECT_EQ(out[1], 0x7f);
    const Float4 half = {0.5f, -0.5f, 0, 0};  // 63.5 rounds away from zero
    ASSERT_TRUE(EncodeBlock(D3DFMT_V8U8, &half, out));
    EXPECT_EQ(out[0], 64);
    EXPECT_EQ(out[1], uint8_t(-64));
    const Float4 nan = {NAN, 0.0f, 0, 0};
    ASSERT_TRUE(EncodeBlock(D3DFMT_V8U8, &nan, out));
    EXPECT_EQ(out[0], 0);
    // L6V5U5: U = 15 (1.0), V = -16 (-1.0), L = 63 (1.0).
    const uint8_t l6[2] = {0x0f, 0xfe};  // bits: L 111111, V 10000, U 01111
    ASSERT_TRUE(DecodeBlock(D3DFMT_L6V5U5, l6, &t));
    EXPECT_EQ(t.r, 1.0f);
    EXPECT_EQ(t.g, -1.0f);
    EXPECT_EQ(t.b, 1.0f);
}

TEST(TexelCodec, HalfFloatSpecialValues) {
    Float4 t;
    const uint8_t denormal[2] = {0x01, 0x00};
    ASSERT_TRUE(DecodeBlock(D3DFMT_R16F, denormal, &t));
    EXPECT_EQ(t.r, std::ldexp(1.0f, -24));
    EXPECT_EQ(t.g, 1.0f);  // D3D9: missing g, b, a read 1
    EXPECT_EQ(t.b, 1.0f);
    EXPECT_EQ(t.a, 1.0f);
    const uint8_t inf[2] = {0x00, 0xfc};  // -inf
    ASSERT_TRUE(DecodeBlock(D3DFMT_R16F, inf, &t));
    EXPECT_TRUE(std::isinf(t.r) && t.r < 0);
    const uint8_t nan[2] = {0x01, 0x7e};
    ASSERT_TRUE(DecodeBlock(D3DFMT_R16F, nan, &t));
    EXPECT_TRUE(std::isnan(t.r));

    uint8_t out[2];
    const Float4 tiny = {std::ldexp(3.0f, -26), 0, 0, 0};  // 0.75 * 2^-24: nearest subnormal is 1 ulp
    ASSERT_TRUE(EncodeBlock(D3DFMT_R16F, &tiny, out));
    EXPECT_EQ(out[0] | (out[1] << 8), 0x0001);
    const Float4 huge = {65520.0f, 0, 0, 0};  // halfway above 65504: rounds to inf (even)
    ASSERT_TRUE(EncodeBlock(D3DFMT_R16F, &huge, out));
    EXPECT_EQ(out[0] | (out[1] << 8), 0x7c00);
    const Float4 quiet = {NAN, 0, 0, 0};
    ASSERT_TRUE(EncodeBlock(D3DFMT_R16F, &quiet, out));
    EXPECT_EQ(out[1] & 0x7c, 0x7c);
    EXPECT_NE(out[0] | (out[1] & 3), 0);
    // Floats are stored unclamped.
    const Float4 wide = {-3.5f, 1e30f, 0, 0};
    uint8_t f32[8];
    ASSERT_TRUE(EncodeBlock(D3DFMT_G32R32F, &wide, f32));
    float back[2];
    std::memcpy(back, f32, 8);
    EXPECT_EQ(back[0], -3.5f);
    EXPECT_EQ(back[1], 1e30f);
}

TEST(TexelCodec, LuminanceEncodesWithLumaWeights) {
    const Float4 red = {1.0f, 0.0f, 0.0f, 1.0f};
    uint8_t out[2];
    ASSERT_TRUE(EncodeBlock(D3DFMT_L8, &red, out));
    EXPECT_EQ(out[0], uint8_t(std::lround(0.2126 * 255)));  // 54
    const Float4 grey = {0.5f, 0.5f, 0.5f, 0.25f};
    ASSERT_TRUE(EncodeBlock(D3DFMT_A8L8, &grey, out));
    EXPECT_EQ(out[0], 128);  // 127.5 rounds up
    EXPECT_EQ(out[1], 64);   // 63.75
}

TEST(TexelCodec, PalettizedFormats) {
    PALETTEENTRY palette[256];
    for (int i = 0; i < 256; ++i) {
        palette[i] = {BYTE(i), BYTE(255 - i), BYTE(i / 2), BYTE(i ^ 0x5a)};
    }
    Float4 t;
    const uint8_t p8 = 200;
    ASSERT_TRUE(DecodeBlock(D3DFMT_P8, &p8, &t, palette));
    EXPECT_EQ(t.r, 200.0f / 255.0f);
    EXPECT_EQ(t.g, 55.0f / 255.0f);
    EXPECT_EQ(t.b, 100.0f / 255.0f);
    EXPECT_EQ(t.a, float(200 ^ 0x5a) / 255.0f);  // peFlags is the alpha (ALPHAPALETTE)
    const uint8_t a8p8[2] = {7, 0x40};          // index 7, alpha 0x40
    ASSERT_TRUE(DecodeBlock(D3DFMT_A8P8, a8p8, &t, palette));
    EXPECT_EQ(t.r, 7.0f / 255.0f);
    EXPECT_EQ(t.a, 64.0f / 255.0f);
    // No palette, no decode; no encoder at all.
    t = {9, 9, 9, 9};
    EXPECT_FALSE(DecodeBlock(D3DFMT_P8, &p8, &t));
    EXPECT_EQ(t.r, 9.0f);
    EXPECT_TRUE(CanDecodeTexels(D3DFMT_P8));
    EXPECT_FALSE(CanEncodeTexels(D3DFMT_P8));
    uint8_t out[2] = {1, 2};
    EXPECT_FALSE(EncodeBlock(D3DFMT_A8P8, &t, out));
    EXPECT_EQ(out[0], 1);
}

// BT.601 studio swing, with the usual published coefficients.
void ExpectedRgb(int y, int cb, int cr, float out[3]) {
    const double yy = (y - 16) / 219.0, pb = (cb - 128) / 224.0, pr = (cr - 128) / 224.0;
    const double rgb[3] = {yy + 1.402 * pr, yy - 0.344136 * pb - 0.714136 * pr, yy + 1.772 * pb};
    for (int i = 0; i < 3; ++i) out[i] = float(rgb[i] < 0 ? 0 : (rgb[i] > 1 ? 1 : rgb[i]));
}

TEST(TexelCodec, VideoFormatsAreBt601) {
    unsigned w = 0, h = 0;
    ASSERT_TRUE(TexelBlockSize(D3DFMT_YUY2, &w, &h));
    EXPECT_EQ(w, 2u);
    EXPECT_EQ(h, 1u);
    const int y0 = 81, y1 = 145, cb = 90, cr = 240;  // a red-ish pair
    const uint8_t yuy2[4] = {uint8_t(y0), uint8_t(cb), uint8_t(y1), uint8_t(cr)};
    const uint8_t uyvy[4] = {uint8_t(cb), uint8_t(y0), uint8_t(cr), uint8_t(y1)};
    for (D3DFORMAT format : {D3DFMT_YUY2, D3DFMT_UYVY}) {
        Float4 t[2];
        ASSERT_TRUE(DecodeBlock(format, format == D3DFMT_YUY2 ? yuy2 : uyvy, t));
        for (int i = 0; i < 2; ++i) {
            float rgb[3];
            ExpectedRgb(i ? y1 : y0, cb, cr, rgb);
            EXPECT_NEAR(t[i].r, rgb[0], 2e-6);
            EXPECT_NEAR(t[i].g, rgb[1], 2e-6);
            EXPECT_NEAR(t[i].b, rgb[2], 2e-6);
            EXPECT_EQ(t[i].a, 1.0f);
        }
    }
    // Black, white and grey encode to the studio levels.
    const Float4 pair[2] = {{0, 0, 0, 1}, {1, 1, 1, 1}};
    uint8_t out[4];
    ASSERT_TRUE(EncodeBlock(D3DFMT_YUY2, pair, out));
    EXPECT_EQ(out[0], 16);
    EXPECT_EQ(out[1], 128);
    EXPECT_EQ(out[2], 235);
    EXPECT_EQ(out[3], 128);
    // In-gamut decoded pairs with equal chroma round-trip.
    const uint8_t grey[4] = {120, 100, 135, 110};  // UYVY, in gamut
    Float4 t[2];
    ASSERT_TRUE(DecodeBlock(D3DFMT_UYVY, grey, t));
    ASSERT_TRUE(EncodeBlock(D3DFMT_UYVY, t, out));
    EXPECT_EQ(std::memcmp(out, grey, 4), 0);
}

TEST(TexelCodec, FormatsWithoutCodec) {
    Float4 t = {5, 5, 5, 5};
    uint8_t bytes[16] = {};
    for (D3DFORMAT f : {D3DFMT_INDEX16, D3DFMT_INDEX32, D3DFMT_VERTEXDATA, D3DFMT_D24S8, D3DFMT_D16_LOCKABLE,
                        D3DFMT_UNKNOWN, D3DFMT_A2B10G10R10_XR_BIAS, D3DFORMAT(4242)}) {
        EXPECT_FALSE(CanDecodeTexels(f)) << f;
        EXPECT_FALSE(CanEncodeTexels(f)) << f;
        EXPECT_FALSE(TexelBlockSize(f, nullptr, nullptr)) << f;
        EXPECT_FALSE(DecodeBlock(f, bytes, &t)) << f;
        EXPECT_FALSE(EncodeBlock(f, &t, bytes)) << f;
    }
    EXPECT_EQ(t.r, 5.0f);
    for (uint8_t b : bytes) EXPECT_EQ(b, 0);
    // The buffer formats are still in the table, with their sizes.
    EXPECT_EQ(FindFormat(D3DFMT_INDEX16)->bytesPerBlock, 2u);
    EXPECT_EQ(FindFormat(D3DFMT_INDEX32)->bytesPerBlock, 4u);
    EXPECT_EQ(FindFormat(D3DFMT_VERTEXDATA)->bytesPerBlock, 1u);
    EXPECT_FALSE(DecodeBlock(D3DFMT_A8R8G8B8, nullptr, &t));
    EXPECT_FALSE(DecodeBlock(D3DFMT_A8R8G8B8, bytes, nullptr));
    EXPECT_FALSE(EncodeBlock(D3DFMT_A8R8G8B8, nullptr, bytes));
    EXPECT_FALSE(EncodeBlock(D3DFMT_A8R8G8B8, &t, nullptr));
}

}  // namespace
}  // namespace soft9
