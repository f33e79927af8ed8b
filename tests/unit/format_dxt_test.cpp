// DXT1-5 decoding against the block definitions (the seed's DXT1 section,
// L6516-L6573, and the S3TC definitions of DXT2-5), and the encoder's
// exactness on representable blocks. Expected texels are computed here.
#include "core/format/format_info.h"
#include "core/format/texel_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace soft9 {
namespace {

struct Rgb {
    int r, g, b;
};
Rgb Expand(unsigned c) {
    const int r = (c >> 11) & 31, g = (c >> 5) & 63, b = c & 31;
    return {(r << 3) | (r >> 2), (g << 2) | (g >> 4), (b << 3) | (b >> 2)};
}

// An 8-byte color block: color0, color1, then texel i's 2-bit code at bits 2i.
void ColorBlock(uint8_t* p, unsigned c0, unsigned c1, const int codes[16]) {
    uint32_t bits = 0;
    for (int i = 0; i < 16; ++i) bits |= uint32_t(codes[i]) << (2 * i);
    const unsigned words[4] = {c0, c1, bits & 0xffffu, bits >> 16};
    for (int i = 0; i < 4; ++i) p[2 * i] = uint8_t(words[i]), p[2 * i + 1] = uint8_t(words[i] >> 8);
}

void ExpectTexel(const Float4& t, int r, int g, int b, int a) {
    EXPECT_EQ(t.r, float(r) / 255.0f);
    EXPECT_EQ(t.g, float(g) / 255.0f);
    EXPECT_EQ(t.b, float(b) / 255.0f);
    EXPECT_EQ(t.a, float(a) / 255.0f);
}

const int kCycle[16] = {0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3};

TEST(Dxt, BlockSizes) {
    unsigned w = 0, h = 0;
    for (D3DFORMAT f : {D3DFMT_DXT1, D3DFMT_DXT2, D3DFMT_DXT3, D3DFMT_DXT4, D3DFMT_DXT5}) {
        ASSERT_TRUE(TexelBlockSize(f, &w, &h));
        EXPECT_EQ(w, 4u);
        EXPECT_EQ(h, 4u);
        EXPECT_EQ(FindFormat(f)->bytesPerBlock, f == D3DFMT_DXT1 ? 8u : 16u);
        EXPECT_TRUE(CanEncodeTexels(f));
    }
}

// Seed L6540-L6541: color_0 = red > color_1 = blue gives the 4-color block
// with the 2/3-1/3 mixes (170, 0, 85) and (85, 0, 170).
TEST(Dxt, SeedL6540_RedBlueFourColorBlock) {
    uint8_t block[8];
    ColorBlock(block, 0xF800, 0x001F, kCycle);
    Float4 t[16];
    ASSERT_TRUE(DecodeBlock(D3DFMT_DXT1, block, t));
    for (int i = 0; i < 16; i += 4) {
        ExpectTexel(t[i + 0], 255, 0, 0, 255);
        ExpectTexel(t[i + 1], 0, 0, 255, 255);
        ExpectTexel(t[i + 2], 170, 0, 85, 255);
        ExpectTexel(t[i + 3], 85, 0, 170, 255);
    }
}

// Seed L6549-L6550: color_0 <= color_1 is the 3-color block plus transparent
// black (1-bit alpha).
TEST(Dxt, SeedL6549_ThreeColorBlockWithTransparentBlack) {
    uint8_t block[8];
    ColorBlock(block, 0x001F, 0xF800, kCycle);
    Float4 t[16];
    ASSERT_TRUE(DecodeBlock(D3DFMT_DXT1, block, t));
    ExpectTexel(t[0], 0, 0, 255, 255);
    ExpectTexel(t[1], 255, 0, 0, 255);
    ExpectTexel(t[2], 127, 0, 127, 255);  // (c0 + c1) / 2, truncated as the seed writes it
    ExpectTexel(t[3], 0, 0, 0, 0);
    // Equal colors are 3-color blocks too.
    ColorBlock(block, 0xFFFF, 0xFFFF, kCycle);
    ASSERT_TRUE(DecodeBlock(D3DFMT_DXT1, block, t));
    for (int i = 0; i < 3; ++i) ExpectTexel(t[i], 255, 255, 255, 255);
    ExpectTexel(t[3], 0, 0, 0, 0);
}

// Texel[y][x] takes bits 2 (4y + x): Word_0 = 1 makes only texel (0, 0) use color_1.
TEST(Dxt, CodeBitOrder) {
    const uint8_t block[8] = {0x00, 0xF8, 0x1F, 0x00, 0x01, 0x00, 0x00, 0x00};
    Float4 t[16];
    ASSERT_TRUE(DecodeBlock(D3DFMT_DXT1, block, t));
    ExpectTexel(t[0], 0, 0, 255, 255);
    for (int i = 1; i < 16; ++i) ExpectTexel(t[i], 255, 0, 0, 255);
    // Texel (x=2, y=1) is bits 12-13 of Word_0.
    const uint8_t block2[8] = {0x00, 0xF8, 0x1F, 0x00, 0x00, 0x10, 0x00, 0x00};
    ASSERT_TRUE(DecodeBlock(D3DFMT_DXT1, block2, t));
    ExpectTexel(t[1 * 4 + 2], 0, 0, 255, 255);
    ExpectTexel(t[1 * 4 + 1], 255, 0, 0, 255);
}

TEST(Dxt, ExplicitAlphaDxt2And3) {
    uint8_t block[16];
    uint64_t alpha = 0;
    for (int i = 0; i < 16; ++i) alpha |= uint64_t(15 - i) << (4 * i);
    for (int i = 0; i < 8; ++i) block[i] = uint8_t(alpha >> (8 * i));
    // color0 < color1: still a 4-color block in DXT2-5 (no transparent code).
    const unsigned c0 = 0x001F, c1 = 0xF800;
    ColorBlock(block + 8, c0, c1, kCycle);
    const Rgb a = Expand(c0), b = Expand(c1);
    const Rgb mix2 = {(2 * a.r + b.r + 1) / 3, (2 * a.g + b.g + 1) / 3, (2 * a.b + b.b + 1) / 3};
    const Rgb mix3 = {(a.r + 2 * b.r + 1) / 3, (a.g + 2 * b.g + 1) / 3, (a.b + 2 * b.b + 1) / 3};
    const Rgb palette[4] = {a, b, mix2, mix3};
    // DXT2 is premultiplied: decoding returns the stored colors as they are.
    for (D3DFORMAT f : {D3DFMT_DXT2, D3DFMT_DXT3}) {
        Float4 t[16];
        ASSERT_TRUE(DecodeBlock(f, block, t));
        for (int i = 0; i < 16; ++i) {
            const Rgb& c = palette[kCycle[i]];
            ExpectTexel(t[i], c.r, c.g, c.b, (15 - i) * 17);
        }
    }
}

int InterpolatedAlpha(int a0, int a1, int code) {
    if (code == 0) return a0;
    if (code == 1) return a1;
    if (a0 > a1) return int(std::floor(((8 - code) * a0 + (code - 1) * a1) / 7.0 + 0.5));
    if (code == 6) return 0;
    if (code == 7) return 255;
    return int(std::floor(((6 - code) * a0 + (code - 1) * a1) / 5.0 + 0.5));
}

TEST(Dxt, InterpolatedAlphaDxt4And5) {
    for (const int* endpoints : {(const int[]){200, 20}, (const int[]){20, 200}, (const int[]){90, 90}}) {
        uint8_t block[16];
        block[0] = uint8_t(endpoints[0]);
        block[1] = uint8_t(endpoints[1]);
        uint64_t codes = 0;
        for (int i = 0; i < 16; ++i) codes |= uint64_t(i % 8) << (3 * i);
        for (int i = 0; i < 6; ++i) block[2 + i] = uint8_t(codes >> (8 * i));
        ColorBlock(block + 8, 0xFFFF, 0xFFFF, kCycle);  // white, 4-color mode
        for (D3DFORMAT f : {D3DFMT_DXT4, D3DFMT_DXT5}) {
            Float4 t[16];
            ASSERT_TRUE(DecodeBlock(f, block, t));
            for (int i = 0; i < 16; ++i) {
                ExpectTexel(t[i], 255, 255, 255, InterpolatedAlpha(endpoints[0], endpoints[1], i % 8));
            }
        }
    }
}

uint32_t Next(uint32_t* state) {
    *state = *state * 1664525u + 1013904223u;
    return *state >> 8;
}

bool SameTexels(const Float4* a, const Float4* b) {
    for (int i = 0; i < 16; ++i) {
        if (a[i].r != b[i].r || a[i].g != b[i].g || a[i].b != b[i].b || a[i].a != b[i].a) return false;
    }
    return true;
}

// Any block decode() produces, made of the endpoints and their mixes,
// encodes to a block that decodes identically.
TEST(Dxt, EncodeOfDecodedBlocksIsExact) {
    uint32_t state = 12345;
    for (D3DFORMAT f : {D3DFMT_DXT1, D3DFMT_DXT3, D3DFMT_DXT5}) {
        int failures = 0;
        for (int n = 0; n < 3000; ++n) {
            uint8_t block[16];
            for (uint8_t& byte : block) byte = uint8_t(Next(&state));
            Float4 decoded[16], again[16];
            ASSERT_TRUE(DecodeBlock(f, block, decoded));
            uint8_t encoded[16];
            ASSERT_TRUE(EncodeBlock(f, decoded, encoded));
            ASSERT_TRUE(DecodeBlock(f, encoded, again));
            if (!SameTexels(decoded, again)) {
                ++failures;
                ADD_FAILURE() << "block " << std::hex << int(block[0]) << " " << int(block[1]) << " " << int(block[2])
                              << " " << int(block[3]) << " codes " << int(block[4]) << " " << int(block[5]) << " "
                              << int(block[6]) << " " << int(block[7]) << " -> " << int(encoded[0]) << " "
                              << int(encoded[1]) << " " << int(encoded[2]) << " " << int(encoded[3]);
            }
        }
        EXPECT_EQ(failures, 0) << FindFormat(f)->name;
    }
}

// The same for blocks that use only one or two codes (say, only the two
// mixes, or one mix and transparent), whose endpoints appear in no texel.
TEST(Dxt, EncodeOfBlocksUsingFewCodesIsExact) {
    uint32_t state = 777;
    for (D3DFORMAT f : {D3DFMT_DXT1, D3DFMT_DXT5}) {
        int failures = 0;
        for (int n = 0; n < 4000; ++n) {
            uint8_t block[16];
            for (uint8_t& byte : block) byte = uint8_t(Next(&state));
            uint8_t* colors = f == D3DFMT_DXT1 ? block : block + 8;
            const unsigned k0 = Next(&state) & 3, k1 = Next(&state) & 3;
            uint32_t codes = 0;
            for (int i = 0; i < 16; ++i) codes |= ((Next(&state) & 1) ? k1 : k0) << (2 * i);
            for (int i = 0; i < 4; ++i) colors[4 + i] = uint8_t(codes >> (8 * i));
            if (f == D3DFMT_DXT5) {
                const unsigned a0 = Next(&state) & 7, a1 = Next(&state) & 7;
                uint64_t alphaCodes = 0;
                for (int i = 0; i < 16; ++i) alphaCodes |= uint64_t((Next(&state) & 1) ? a1 : a0) << (3 * i);
                for (int i = 0; i < 6; ++i) block[2 + i] = uint8_t(alphaCodes >> (8 * i));
            }
            Float4 decoded[16], again[16];
            ASSERT_TRUE(DecodeBlock(f, block, decoded));
            uint8_t encoded[16];
            ASSERT_TRUE(EncodeBlock(f, decoded, encoded));
            ASSERT_TRUE(DecodeBlock(f, encoded, again));
            if (!SameTexels(decoded, again)) ++failures;
        }
        EXPECT_EQ(failures, 0) << FindFormat(f)->name;
    }
}

TEST(Dxt, EncodeSeedBlocksExactly) {
    for (unsigned c0c1 : {0xF800001Fu, 0x001FF800u, 0xFFFFFFFFu}) {
        uint8_t block[8];
        ColorBlock(block, c0c1 >> 16, c0c1 & 0xffff, kCycle);
        Float4 decoded[16], again[16];
        ASSERT_TRUE(DecodeBlock(D3DFMT_DXT1, block, decoded));
        uint8_t encoded[8];
        ASSERT_TRUE(EncodeBlock(D3DFMT_DXT1, decoded, encoded));
        ASSERT_TRUE(DecodeBlock(D3DFMT_DXT1, encoded, again));
        EXPECT_TRUE(SameTexels(decoded, again)) << std::hex << c0c1;
    }
}

// Arbitrary texels are approximated: a smooth gradient stays close, DXT1
// alpha below one half becomes transparent black.
TEST(Dxt, EncodeApproximatesOtherBlocks) {
    Float4 in[16], out[16];
    for (int i = 0; i < 16; ++i) {
        const float x = float(i) / 15.0f;
        in[i] = {x, 0.5f * x + 0.1f, 1.0f - x, i < 4 ? 0.25f : 1.0f};
    }
    uint8_t block[16];
    ASSERT_TRUE(EncodeBlock(D3DFMT_DXT1, in, block));
    ASSERT_TRUE(DecodeBlock(D3DFMT_DXT1, block, out));
    for (int i = 0; i < 16; ++i) {
        if (i < 4) {
            EXPECT_EQ(out[i].a, 0.0f);
            EXPECT_EQ(out[i].r, 0.0f);
            continue;
        }
        EXPECT_EQ(out[i].a, 1.0f);
        EXPECT_NEAR(out[i].r, in[i].r, 0.2f) << i;  // 3 colors over a 12-step ramp
        EXPECT_NEAR(out[i].g, in[i].g, 0.2f) << i;
        EXPECT_NEAR(out[i].b, in[i].b, 0.2f) << i;
    }
    for (D3DFORMAT f : {D3DFMT_DXT3, D3DFMT_DXT5}) {
        ASSERT_TRUE(EncodeBlock(f, in, block));
        ASSERT_TRUE(DecodeBlock(f, block, out));
        for (int i = 0; i < 16; ++i) {
            // 4 colors over a 16-step ramp: at most half a step (1/6) off,
            // plus endpoint quantization.
            EXPECT_NEAR(out[i].r, in[i].r, 0.18f) << i;
            EXPECT_NEAR(out[i].g, in[i].g, 0.18f) << i;
            EXPECT_NEAR(out[i].b, in[i].b, 0.18f) << i;
            EXPECT_NEAR(out[i].a, in[i].a, f == D3DFMT_DXT3 ? 1.0f / 30 : 1.0f / 255) << i;
        }
    }
    // Out-of-range and NaN inputs are clamped, not a failure.
    for (Float4& t : in) t = {NAN, -4.0f, 9.0f, NAN};
    ASSERT_TRUE(EncodeBlock(D3DFMT_DXT5, in, block));
    ASSERT_TRUE(DecodeBlock(D3DFMT_DXT5, block, out));
    ExpectTexel(out[0], 0, 0, 255, 0);
}

}  // namespace
}  // namespace soft9
