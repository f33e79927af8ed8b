// EncodeD3DColor / DecodeToD3DColor against D3D9's conversion rules, with the
// expected bits computed here from the definition (round(x * (2^n - 1)),
// x = c / 255) in floating point, independently of the integer code under test.
#include "core/format/format_info.h"
#include "core/format/half_float.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace soft9 {
namespace {

// Reference UNORM conversions from the definition.
uint64_t RefEncode(unsigned c, unsigned bits) {
    const double max = std::ldexp(1.0, int(bits)) - 1.0;
    return uint64_t(std::llround(double(c) / 255.0 * max));
}
unsigned RefDecode(uint64_t v, unsigned bits) {
    const double max = std::ldexp(1.0, int(bits)) - 1.0;
    return unsigned(std::llround(double(v) / max * 255.0));
}

enum Comp { A, R, G, B, X };
struct Field {
    Comp comp;
    unsigned shift, bits;
};
struct PackedFormat {
    D3DFORMAT format;
    unsigned bytes;
    std::vector<Field> fields;
};

// The layouts as the D3DFORMAT names spell them (most significant first).
const std::vector<PackedFormat>& Issue2Formats() {
    static const std::vector<PackedFormat> formats = {
        {D3DFMT_A8R8G8B8, 4, {{A, 24, 8}, {R, 16, 8}, {G, 8, 8}, {B, 0, 8}}},
        {D3DFMT_X8R8G8B8, 4, {{X, 24, 8}, {R, 16, 8}, {G, 8, 8}, {B, 0, 8}}},
        {D3DFMT_R5G6B5, 2, {{R, 11, 5}, {G, 5, 6}, {B, 0, 5}}},
        {D3DFMT_A1R5G5B5, 2, {{A, 15, 1}, {R, 10, 5}, {G, 5, 5}, {B, 0, 5}}},
        {D3DFMT_X1R5G5B5, 2, {{X, 15, 1}, {R, 10, 5}, {G, 5, 5}, {B, 0, 5}}},
        {D3DFMT_A4R4G4B4, 2, {{A, 12, 4}, {R, 8, 4}, {G, 4, 4}, {B, 0, 4}}},
        {D3DFMT_X4R4G4B4, 2, {{X, 12, 4}, {R, 8, 4}, {G, 4, 4}, {B, 0, 4}}},
        {D3DFMT_A8B8G8R8, 4, {{A, 24, 8}, {B, 16, 8}, {G, 8, 8}, {R, 0, 8}}},
        {D3DFMT_X8B8G8R8, 4, {{X, 24, 8}, {B, 16, 8}, {G, 8, 8}, {R, 0, 8}}},
        {D3DFMT_A2R10G10B10, 4, {{A, 30, 2}, {R, 20, 10}, {G, 10, 10}, {B, 0, 10}}},
        {D3DFMT_A2B10G10R10, 4, {{A, 30, 2}, {B, 20, 10}, {G, 10, 10}, {R, 0, 10}}},
        {D3DFMT_R8G8B8, 3, {{R, 16, 8}, {G, 8, 8}, {B, 0, 8}}},
        {D3DFMT_R3G3B2, 1, {{R, 5, 3}, {G, 2, 3}, {B, 0, 2}}},
        {D3DFMT_A8R3G3B2, 2, {{A, 8, 8}, {R, 5, 3}, {G, 2, 3}, {B, 0, 2}}},
        {D3DFMT_A8, 1, {{A, 0, 8}}},
        {D3DFMT_G16R16, 4, {{G, 16, 16}, {R, 0, 16}}},
        {D3DFMT_A16B16G16R16, 8, {{A, 48, 16}, {B, 32, 16}, {G, 16, 16}, {R, 0, 16}}},
    };
    return formats;
}

unsigned CompOf(D3DCOLOR color, Comp comp) {
    switch (comp) {
    case A: return color >> 24;
    case R: return (color >> 16) & 0xff;
    case G: return (color >> 8) & 0xff;
    case B: return color & 0xff;
    default: return 0;
    }
}

uint64_t ReadLE(const uint8_t* bytes, unsigned count) {
    uint64_t v = 0;
    for (unsigned i = 0; i < count; ++i) v |= uint64_t(bytes[i]) << (8 * i);
    return v;
}

uint64_t ExpectedBits(const PackedFormat& f, D3DCOLOR color) {
    uint64_t v = 0;
    for (const Field& field : f.fields) {
        const uint64_t stored = field.comp == X ? (uint64_t(1) << field.bits) - 1 : RefEncode(CompOf(color, field.comp), field.bits);
        v |= stored << field.shift;
    }
    return v;
}

D3DCOLOR ExpectedDecode(const PackedFormat& f, uint64_t bits) {
    bool hasColor = false;
    for (const Field& field : f.fields) hasColor |= field.comp == R || field.comp == G || field.comp == B;
    unsigned c[4] = {0xff, hasColor ? 0xffu : 0u, hasColor ? 0xffu : 0u, hasColor ? 0xffu : 0u};
    for (const Field& field : f.fields) {
        if (field.comp == X) continue;
        c[field.comp] = RefDecode((bits >> field.shift) & ((uint64_t(1) << field.bits) - 1), field.bits);
    }
    return D3DCOLOR((c[A] << 24) | (c[R] << 16) | (c[G] << 8) | c[B]);
}

TEST(ColorCodec, RedTo565IsF800) {
    uint8_t out[2] = {};
    ASSERT_TRUE(EncodeD3DColor(D3DFMT_R5G6B5, 0xffff0000, out));
    EXPECT_EQ(ReadLE(out, 2), 0xF800u);
}

TEST(ColorCodec, KnownValues) {
    uint8_t out[4] = {};
    ASSERT_TRUE(EncodeD3DColor(D3DFMT_X8R8G8B8, 0x00123456, out));
    EXPECT_EQ(ReadLE(out, 4), 0xff123456u);  // X byte written as ones
    ASSERT_TRUE(EncodeD3DColor(D3DFMT_A8B8G8R8, 0x80123456, out));
    EXPECT_EQ(ReadLE(out, 4), 0x80563412u);
    ASSERT_TRUE(EncodeD3DColor(D3DFMT_A1R5G5B5, 0x80ffffff, out));  // 128/255 rounds to 1
    EXPECT_EQ(ReadLE(out, 2), 0xffffu);
    ASSERT_TRUE(EncodeD3DColor(D3DFMT_A1R5G5B5, 0x7f000000, out));  // 127/255 rounds to 0
    EXPECT_EQ(ReadLE(out, 2), 0x0000u);
    ASSERT_TRUE(EncodeD3DColor(D3DFMT_A2R10G10B10, 0xffffffff, out));
    EXPECT_EQ(ReadLE(out, 4), 0xffffffffu);
    ASSERT_TRUE(EncodeD3DColor(D3DFMT_A4R4G4B4, 0xff00ff00, out));
    EXPECT_EQ(ReadLE(out, 2), 0xf0f0u);

    D3DCOLOR color = 0;
    const uint8_t white565[2] = {0xff, 0xff};
    ASSERT_TRUE(DecodeToD3DColor(D3DFMT_R5G6B5, white565, &color));
    EXPECT_EQ(color, 0xffffffffu);
    const uint8_t x555[2] = {0x00, 0x7c};  // red only, X bit clear: still opaque
    ASSERT_TRUE(DecodeToD3DColor(D3DFMT_X1R5G5B5, x555, &color));
    EXPECT_EQ(color, 0xffff0000u);
    const uint8_t xrgb[4] = {0x56, 0x34, 0x12, 0x00};
    ASSERT_TRUE(DecodeToD3DColor(D3DFMT_X8R8G8B8, xrgb, &color));
    EXPECT_EQ(color, 0xff123456u);
}

// Every value of every channel, for every packed format: encode matches the
// definition, decode matches the definition, and decode(encode(c)) is c for
// 8-bit channels.
TEST(ColorCodec, EveryChannelValueFollowsTheDefinition) {
    for (const PackedFormat& f : Issue2Formats()) {
        const FormatInfo* info = FindFormat(f.format);
        ASSERT_NE(info, nullptr);
        SCOPED_TRACE(info->name);
        ASSERT_EQ(info->bytesPerBlock, f.bytes);
        for (unsigned c = 0; c < 256; ++c) {
            // Different values in each channel, so swapped channels show.
            const D3DCOLOR color = D3DCOLOR((c << 24) | (((c * 7 + 3) & 0xff) << 16) | (((255 - c) & 0xff) << 8) | ((c * 13 + 5) & 0xff));
            uint8_t out[8];
            std::memset(out, 0xcd, sizeof out);
            ASSERT_TRUE(EncodeD3DColor(f.format, color, out));
            const uint64_t bits = ReadLE(out, f.bytes);
            ASSERT_EQ(bits, ExpectedBits(f, color)) << "color " << std::hex << color;
            for (unsigned i = f.bytes; i < sizeof out; ++i) ASSERT_EQ(out[i], 0xcd) << "wrote past the pixel";

            D3DCOLOR decoded = 0;
            ASSERT_TRUE(DecodeToD3DColor(f.format, out, &decoded));
            ASSERT_EQ(decoded, ExpectedDecode(f, bits)) << "bits " << std::hex << bits;
            for (const Field& field : f.fields) {
                if (field.bits >= 8 && field.comp != X) {
                    ASSERT_EQ(CompOf(decoded, field.comp), CompOf(color, field.comp));
                }
            }
        }
    }
}

// Decoding every bit pattern of the 16-bit formats.
TEST(ColorCodec, EveryPatternOf16BitFormatsDecodes) {
    for (const PackedFormat& f : Issue2Formats()) {
        if (f.bytes != 2) continue;
        SCOPED_TRACE(FindFormat(f.format)->name);
        for (unsigned v = 0; v < 65536; ++v) {
            const uint8_t in[2] = {uint8_t(v), uint8_t(v >> 8)};
            D3DCOLOR decoded = 0;
            ASSERT_TRUE(DecodeToD3DColor(f.format, in, &decoded));
            ASSERT_EQ(decoded, ExpectedDecode(f, v)) << std::hex << v;
        }
    }
}

TEST(ColorCodec, LuminanceDecodesReplicated) {
    D3DCOLOR color = 0;
    const uint8_t l8 = 0x40;
    ASSERT_TRUE(DecodeToD3DColor(D3DFMT_L8, &l8, &color));
    EXPECT_EQ(color, 0xff404040u);
    const uint8_t a8l8[2] = {0x10, 0x80};
    ASSERT_TRUE(DecodeToD3DColor(D3DFMT_A8L8, a8l8, &color));
    EXPECT_EQ(color, 0x80101010u);
    const uint8_t a4l4 = 0x3f;  // alpha 3 -> 0x33, luminance 15 -> 0xff
    ASSERT_TRUE(DecodeToD3DColor(D3DFMT_A4L4, &a4l4, &color));
    EXPECT_EQ(color, 0x33ffffffu);
    const uint8_t l16[2] = {0xff, 0xff};
    ASSERT_TRUE(DecodeToD3DColor(D3DFMT_L16, l16, &color));
    EXPECT_EQ(color, 0xffffffffu);
    const uint8_t a8 = 0x7f;  // A8 reads (0, 0, 0, a)
    ASSERT_TRUE(DecodeToD3DColor(D3DFMT_A8, &a8, &color));
    EXPECT_EQ(color, 0x7f000000u);
    // Issue 3: luminance encodes with the BT.709 weights (texel_codec.h), so
    // a grey color gives its own level back.
    uint8_t out[2];
    ASSERT_TRUE(EncodeD3DColor(D3DFMT_L8, 0xff404040, out));
    EXPECT_EQ(out[0], 0x40);
    ASSERT_TRUE(EncodeD3DColor(D3DFMT_A8L8, 0x80ffffff, out));
    EXPECT_EQ(ReadLE(out, 2), 0x80ffu);
}

TEST(ColorCodec, FloatFormats) {
    uint8_t out[16] = {};
    ASSERT_TRUE(EncodeD3DColor(D3DFMT_R16F, 0xffff0000, out));
    EXPECT_EQ(ReadLE(out, 2), 0x3c00u);  // 1.0 as a half
    ASSERT_TRUE(EncodeD3DColor(D3DFMT_R32F, 0x00800000, out));
    float r;
    std::memcpy(&r, out, 4);
    EXPECT_FLOAT_EQ(r, 128.0f / 255.0f);
    ASSERT_TRUE(EncodeD3DColor(D3DFMT_A16B16G16R16F, 0xff0000ff, out));
    EXPECT_EQ(ReadLE(out, 8), 0x3c003c0000000000ull);  // A=1, B=1, G=0, R=0

    ASSERT_TRUE(EncodeD3DColor(D3DFMT_A32B32G32R32F, 0x40302010, out));
    float rgba[4];
    std::memcpy(rgba, out, 16);
    EXPECT_FLOAT_EQ(rgba[0], float(0x30) / 255.0f);  // R
    EXPECT_FLOAT_EQ(rgba[1], float(0x20) / 255.0f);  // G
    EXPECT_FLOAT_EQ(rgba[2], float(0x10) / 255.0f);  // B
    EXPECT_FLOAT_EQ(rgba[3], float(0x40) / 255.0f);  // A

    // Every byte value survives a round trip through every float format.
    const D3DFORMAT floats[] = {D3DFMT_R16F, D3DFMT_G16R16F, D3DFMT_A16B16G16R16F,
                                D3DFMT_R32F, D3DFMT_G32R32F, D3DFMT_A32B32G32R32F};
    for (D3DFORMAT format : floats) {
        SCOPED_TRACE(FindFormat(format)->name);
        for (unsigned c = 0; c < 256; ++c) {
            const D3DCOLOR color = D3DCOLOR(c * 0x01010101u);
            D3DCOLOR decoded = 0;
            ASSERT_TRUE(EncodeD3DColor(format, color, out));
            ASSERT_TRUE(DecodeToD3DColor(format, out, &decoded));
            // Channels the format lacks read as 1.0.
            const FormatInfo* info = FindFormat(format);
            const unsigned a = info->alphaBits ? c : 0xff;
            const unsigned g = info->greenBits ? c : 0xff;
            const unsigned b = info->blueBits ? c : 0xff;
            ASSERT_EQ(decoded, D3DCOLOR((a << 24) | (c << 16) | (g << 8) | b)) << c;
        }
    }
}

TEST(ColorCodec, FloatDecodeClamps) {
    D3DCOLOR color = 0;
    const float values[4] = {2.0f, -1.0f, NAN, 0.5f};  // R, G, B, A
    ASSERT_TRUE(DecodeToD3DColor(D3DFMT_A32B32G32R32F, values, &color));
    EXPECT_EQ(color, 0x80ff0000u);  // 0.5 -> 128 (127.5 rounds up)
}

TEST(ColorCodec, UnsupportedFormatsAreRefused) {
    uint8_t out[16];
    std::memset(out, 0xab, sizeof out);
    const D3DFORMAT refused[] = {D3DFMT_UNKNOWN, D3DFMT_DXT1, D3DFMT_YUY2, D3DFMT_P8, D3DFMT_V8U8,
                                 D3DFMT_D24S8,   D3DFMT_INDEX16, D3DFMT_A2B10G10R10_XR_BIAS, D3DFORMAT(999)};
    for (D3DFORMAT format : refused) {
        EXPECT_FALSE(EncodeD3DColor(format, 0xffffffff, out)) << unsigned(format);
        D3DCOLOR color = 0x12345678;
        EXPECT_FALSE(DecodeToD3DColor(format, out, &color)) << unsigned(format);
        EXPECT_EQ(color, 0x12345678u);
    }
    for (uint8_t byte : out) EXPECT_EQ(byte, 0xab);
    EXPECT_FALSE(EncodeD3DColor(D3DFMT_A8R8G8B8, 0, nullptr));
    EXPECT_FALSE(DecodeToD3DColor(D3DFMT_A8R8G8B8, out, nullptr));
}

TEST(HalfFloat, KnownValuesAndRoundTrip) {
    EXPECT_EQ(FloatToHalf(0.0f), 0x0000u);
    EXPECT_EQ(FloatToHalf(-0.0f), 0x8000u);
    EXPECT_EQ(FloatToHalf(1.0f), 0x3c00u);
    EXPECT_EQ(FloatToHalf(0.5f), 0x3800u);
    EXPECT_EQ(FloatToHalf(-2.0f), 0xc000u);
    EXPECT_EQ(FloatToHalf(65504.0f), 0x7bffu);
    EXPECT_EQ(FloatToHalf(65536.0f), 0x7c00u);   // overflow -> Inf
    EXPECT_EQ(FloatToHalf(std::ldexp(1.0f, -24)), 0x0001u);  // smallest subnormal
    EXPECT_EQ(FloatToHalf(std::ldexp(1.0f, -26)), 0x0000u);  // below half of it
    EXPECT_EQ(FloatToHalf(1.0f + std::ldexp(1.0f, -11)), 0x3c00u);  // tie to even
    EXPECT_EQ(FloatToHalf(1.0f + 3 * std::ldexp(1.0f, -11)), 0x3c02u);  // tie to even, up
    EXPECT_TRUE(std::isnan(HalfToFloat(FloatToHalf(NAN))));
    // Every finite half converts to float and back unchanged.
    for (unsigned h = 0; h < 65536; ++h) {
        if ((h & 0x7c00u) == 0x7c00u) continue;
        ASSERT_EQ(FloatToHalf(HalfToFloat(uint16_t(h))), h) << std::hex << h;
    }
    EXPECT_EQ(HalfToFloat(0x0001), std::ldexp(1.0f, -24));
    EXPECT_EQ(HalfToFloat(0x3555), 0.333251953125f);
}

}  // namespace
}  // namespace soft9
