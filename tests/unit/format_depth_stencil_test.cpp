// EncodeDepthStencil / DepthStencilMasks: depth = round(z * (2^n - 1)) in the
// bits the format name gives (most significant first), stencil in the rest.
#include "core/format/format_info.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace soft9 {
namespace {

uint64_t Encode(D3DFORMAT format, float z, DWORD stencil) {
    uint8_t out[8] = {};
    EXPECT_TRUE(EncodeDepthStencil(format, z, stencil, out));
    uint64_t v = 0;
    for (unsigned i = 0; i < FindFormat(format)->bytesPerBlock; ++i) v |= uint64_t(out[i]) << (8 * i);
    return v;
}

uint64_t RefFixed(float z, unsigned bits) {
    return uint64_t(std::llround(double(z) * (std::ldexp(1.0, int(bits)) - 1.0)));
}

TEST(DepthStencilCodec, FixedPointDepths) {
    const float zs[] = {0.0f, 0.25f, 0.5f, 1.0f / 3.0f, 0.999f, 1.0f};
    for (float z : zs) {
        SCOPED_TRACE(z);
        EXPECT_EQ(Encode(D3DFMT_D16, z, 0), RefFixed(z, 16));
        EXPECT_EQ(Encode(D3DFMT_D16_LOCKABLE, z, 0), RefFixed(z, 16));
        EXPECT_EQ(Encode(D3DFMT_D32, z, 0), RefFixed(z, 32));
        EXPECT_EQ(Encode(D3DFMT_D24X8, z, 0), RefFixed(z, 24) << 8);
        EXPECT_EQ(Encode(D3DFMT_D24S8, z, 0xab), (RefFixed(z, 24) << 8) | 0xab);
        EXPECT_EQ(Encode(D3DFMT_D24X4S4, z, 0xab), (RefFixed(z, 24) << 8) | 0x0b);
        EXPECT_EQ(Encode(D3DFMT_D15S1, z, 1), (RefFixed(z, 15) << 1) | 1);
        EXPECT_EQ(Encode(D3DFMT_D15S1, z, 2), RefFixed(z, 15) << 1);  // only the low stencil bit
    }
    EXPECT_EQ(Encode(D3DFMT_D24S8, 1.0f, 0xff), 0xffffffffu);
    EXPECT_EQ(Encode(D3DFMT_D16, 1.0f, 0), 0xffffu);
    EXPECT_EQ(Encode(D3DFMT_D32, 1.0f, 0), 0xffffffffu);
}

TEST(DepthStencilCodec, ZIsClamped) {
    EXPECT_EQ(Encode(D3DFMT_D16, 2.0f, 0), 0xffffu);
    EXPECT_EQ(Encode(D3DFMT_D16, -1.0f, 0), 0u);
    EXPECT_EQ(Encode(D3DFMT_D16, NAN, 0), 0u);
}

TEST(DepthStencilCodec, FloatDepths) {
    const uint64_t bits = Encode(D3DFMT_D32F_LOCKABLE, 0.75f, 0);
    float z;
    const uint32_t word = uint32_t(bits);
    std::memcpy(&z, &word, 4);
    EXPECT_EQ(z, 0.75f);

    // D24FS8: 20e4 float in bits 31-8: 1.0 -> exponent 15, mantissa 0.
    EXPECT_EQ(Encode(D3DFMT_D24FS8, 1.0f, 0x5a), (uint64_t(15) << 28) | 0x5a);
    EXPECT_EQ(Encode(D3DFMT_D24FS8, 0.5f, 0), uint64_t(14) << 28);
    EXPECT_EQ(Encode(D3DFMT_D24FS8, 0.75f, 0), (uint64_t(14) << 28) | (uint64_t(1) << 27));
    EXPECT_EQ(Encode(D3DFMT_D24FS8, 0.0f, 0), 0u);
    // Depths keep their order through the encoding.
    uint64_t previous = 0;
    for (int i = 1; i <= 4096; ++i) {
        const float z = std::pow(float(i) / 4096.0f, 4.0f);
        const uint64_t v = Encode(D3DFMT_D24FS8, z, 0);
        ASSERT_GE(v, previous) << z;
        previous = v;
    }
    // The smallest values are subnormal and still nonzero.
    EXPECT_GT(Encode(D3DFMT_D24FS8, std::ldexp(1.0f, -20), 0), 0u);
}

TEST(DepthStencilCodec, Masks) {
    struct Masks {
        D3DFORMAT format;
        uint64_t depth, stencil;
    };
    const Masks expected[] = {
        {D3DFMT_D16, 0xffff, 0},
        {D3DFMT_D16_LOCKABLE, 0xffff, 0},
        {D3DFMT_D15S1, 0xfffe, 0x1},
        {D3DFMT_D24S8, 0xffffff00, 0xff},
        {D3DFMT_D24X8, 0xffffff00, 0},
        {D3DFMT_D24X4S4, 0xffffff00, 0xf},
        {D3DFMT_D24FS8, 0xffffff00, 0xff},
        {D3DFMT_D32, 0xffffffff, 0},
        {D3DFMT_D32F_LOCKABLE, 0xffffffff, 0},
        {D3DFMT_D32_LOCKABLE, 0xffffffff, 0},
        {D3DFMT_S8_LOCKABLE, 0, 0xff},
    };
    for (const Masks& m : expected) {
        SCOPED_TRACE(FindFormat(m.format)->name);
        uint64_t depth = 1, stencil = 1;
        ASSERT_TRUE(DepthStencilMasks(m.format, &depth, &stencil));
        EXPECT_EQ(depth, m.depth);
        EXPECT_EQ(stencil, m.stencil);
        EXPECT_EQ(depth & stencil, 0u);
        // Mask bits agree with the table's bit counts.
        const FormatInfo* info = FindFormat(m.format);
        EXPECT_EQ(unsigned(__builtin_popcountll(depth)), info->depthBits);
        EXPECT_EQ(unsigned(__builtin_popcountll(stencil)), info->stencilBits);
        // An encoded pixel has no bits outside the masks.
        const uint64_t v = Encode(m.format, 1.0f, 0xffffffff);
        EXPECT_EQ(v & ~(depth | stencil), 0u);
        if (m.format != D3DFMT_D24FS8 && m.format != D3DFMT_D32F_LOCKABLE) {
            EXPECT_EQ(v, depth | stencil);  // fixed point: z = 1 sets every depth bit
        }
    }
    EXPECT_TRUE(DepthStencilMasks(D3DFMT_D24S8, nullptr, nullptr));
}

TEST(DepthStencilCodec, ColorFormatsAreRefused) {
    uint8_t out[4] = {1, 2, 3, 4};
    EXPECT_FALSE(EncodeDepthStencil(D3DFMT_A8R8G8B8, 1.0f, 0, out));
    EXPECT_FALSE(EncodeDepthStencil(D3DFMT_UNKNOWN, 1.0f, 0, out));
    EXPECT_FALSE(EncodeDepthStencil(D3DFMT_D24S8, 1.0f, 0, nullptr));
    EXPECT_EQ(out[0], 1);
    uint64_t mask = 7;
    EXPECT_FALSE(DepthStencilMasks(D3DFMT_X8R8G8B8, &mask, &mask));
    EXPECT_EQ(mask, 7u);
}

// Issue 3: reading depth back (lockable formats, and soft9's own use).
TEST(DepthStencilCodec, DecodeFixedAndFloatDepths) {
    float z = -1;
    DWORD stencil = 99;
    const uint8_t d16[2] = {0x00, 0x80};
    ASSERT_TRUE(DecodeDepthStencil(D3DFMT_D16_LOCKABLE, d16, &z, &stencil));
    EXPECT_EQ(z, float(32768.0 / 65535.0));
    EXPECT_EQ(stencil, 0u);
    const uint8_t d24s8[4] = {0xa5, 0xff, 0xff, 0xff};  // depth all ones, stencil 0xa5
    ASSERT_TRUE(DecodeDepthStencil(D3DFMT_D24S8, d24s8, &z, &stencil));
    EXPECT_EQ(z, 1.0f);
    EXPECT_EQ(stencil, 0xa5u);
    const uint8_t d15s1[2] = {0x03, 0x00};  // depth 1, stencil 1
    ASSERT_TRUE(DecodeDepthStencil(D3DFMT_D15S1, d15s1, &z, &stencil));
    EXPECT_EQ(z, float(1.0 / 32767.0));
    EXPECT_EQ(stencil, 1u);
    const float value = 0.375f;
    ASSERT_TRUE(DecodeDepthStencil(D3DFMT_D32F_LOCKABLE, &value, &z, nullptr));
    EXPECT_EQ(z, 0.375f);
    const uint8_t d24fs8[4] = {0x07, 0x00, 0x00, 0xf0};  // 20e4 1.0 = 0xF00000, stencil 7
    ASSERT_TRUE(DecodeDepthStencil(D3DFMT_D24FS8, d24fs8, &z, &stencil));
    EXPECT_EQ(z, 1.0f);
    EXPECT_EQ(stencil, 7u);
    const uint8_t s8 = 0x3c;
    ASSERT_TRUE(DecodeDepthStencil(D3DFMT_S8_LOCKABLE, &s8, nullptr, &stencil));
    EXPECT_EQ(stencil, 0x3cu);
    EXPECT_FALSE(DecodeDepthStencil(D3DFMT_A8R8G8B8, d24s8, &z, &stencil));
    EXPECT_FALSE(DecodeDepthStencil(D3DFMT_D16, nullptr, &z, &stencil));
}

TEST(DepthStencilCodec, DecodeInvertsEncode) {
    for (D3DFORMAT f : {D3DFMT_D16_LOCKABLE, D3DFMT_D16, D3DFMT_D15S1, D3DFMT_D24S8, D3DFMT_D24X8, D3DFMT_D24X4S4,
                        D3DFMT_D32, D3DFMT_D32_LOCKABLE, D3DFMT_D32F_LOCKABLE, D3DFMT_D24FS8}) {
        const FormatInfo* info = FindFormat(f);
        SCOPED_TRACE(info->name);
        const double step = f == D3DFMT_D24FS8 ? std::ldexp(1.0, -20) : 1.0 / (std::ldexp(1.0, int(info->depthBits)) - 1.0);
        for (float z : {0.0f, 0.1f, 0.5f, 0.7f, 1.0f}) {
            uint8_t bytes[8] = {};
            ASSERT_TRUE(EncodeDepthStencil(f, z, 0xffu, bytes));
            float back = -1;
            DWORD stencil = 0;
            ASSERT_TRUE(DecodeDepthStencil(f, bytes, &back, &stencil));
            EXPECT_NEAR(back, z, step * 0.5 + 1e-7) << z;
            EXPECT_EQ(stencil, info->stencilBits ? (1u << info->stencilBits) - 1 : 0u);
        }
    }
}

}  // namespace
}  // namespace soft9
