// StretchPixels at full precision for formats wider than 8 bits per channel
// (A2R10G10B10, A16B16G16R16, A16B16G16R16F, R32F): conversions and LINEAR
// filtering go through the float4 codec, not D3DCOLOR. Expected values come
// from the bit layouts of the D3D9 formats (D3DFORMAT reference): UNORM
// x = v / (2^n - 1), stored = round(x * (2^n - 1)), halves rounded up; half
// floats are IEEE binary16.
#include "core/raster/blit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace {

using soft9::BlitFilter;

struct Image {
    const soft9::FormatInfo* info;
    unsigned width, height;
    std::vector<uint8_t> bytes;
    Image(D3DFORMAT format, unsigned w, unsigned h)
        : info(soft9::FindFormat(format)), width(w), height(h), bytes(size_t(w) * h * info->bytesPerBlock, 0xcd) {}
    soft9::BlitSurface View() { return {bytes.data(), size_t(width) * info->bytesPerBlock, width, height, info}; }
    uint8_t* At(unsigned x, unsigned y) { return bytes.data() + (size_t(y) * width + x) * info->bytesPerBlock; }
    void Put(unsigned x, unsigned y, uint64_t value) {
        for (unsigned i = 0; i < info->bytesPerBlock && i < 8; ++i) At(x, y)[i] = uint8_t(value >> (8 * i));
    }
    uint64_t Get(unsigned x, unsigned y) {
        uint64_t value = 0;
        for (unsigned i = 0; i < info->bytesPerBlock && i < 8; ++i) value |= uint64_t(At(x, y)[i]) << (8 * i);
        return value;
    }
};

// round(v / from * to), halves up, in integers.
uint64_t Rescale(uint64_t v, uint64_t from, uint64_t to) { return (2 * v * to + from) / (2 * from); }

uint32_t Argb2101010(uint32_t a, uint32_t r, uint32_t g, uint32_t b) { return a << 30 | r << 20 | g << 10 | b; }
uint64_t Abgr16(uint64_t a, uint64_t b, uint64_t g, uint64_t r) { return a << 48 | b << 32 | g << 16 | r; }

// binary16 of a float the format represents exactly (normal numbers only):
// sign, 5-bit exponent biased by 15, 10-bit fraction.
uint16_t Half(float f) {
    int exponent;
    const float m = std::frexp(std::fabs(f), &exponent);  // f = m * 2^exponent, m in [0.5, 1)
    const uint16_t sign = f < 0 ? 0x8000 : 0;
    const uint16_t fraction = uint16_t(std::lround((m * 2 - 1) * 1024));
    return uint16_t(sign | uint16_t(exponent - 1 + 15) << 10 | fraction);
}

uint32_t FloatBits(float f) {
    uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    return bits;
}

void Stretch(Image& src, Image& dst, BlitFilter filter) {
    ASSERT_TRUE(soft9::CanStretchPixels(src.info->format, dst.info->format));
    soft9::StretchPixels(src.View(), {0, 0, src.width, src.height}, dst.View(), {0, 0, dst.width, dst.height},
                         filter);
}

TEST(BlitPrecisionTest, A2R10G10B10ToA16B16G16R16KeepsTenBits) {
    Image src(D3DFMT_A2R10G10B10, 1, 1), dst(D3DFMT_A16B16G16R16, 1, 1);
    src.Put(0, 0, Argb2101010(2, 513, 7, 1000));
    Stretch(src, dst, BlitFilter::Point);
    // Through D3DCOLOR, 513 would have become 128 * 257 = 32896.
    EXPECT_EQ(dst.Get(0, 0), Abgr16(Rescale(2, 3, 65535), Rescale(1000, 1023, 65535), Rescale(7, 1023, 65535),
                                    Rescale(513, 1023, 65535)));
}

TEST(BlitPrecisionTest, A16B16G16R16ToA2R10G10B10RoundsOnce) {
    Image src(D3DFMT_A16B16G16R16, 1, 1), dst(D3DFMT_A2R10G10B10, 1, 1);
    src.Put(0, 0, Abgr16(40000, 65535, 32, 12345));
    Stretch(src, dst, BlitFilter::Point);
    EXPECT_EQ(dst.Get(0, 0), Argb2101010(uint32_t(Rescale(40000, 65535, 3)), uint32_t(Rescale(12345, 65535, 1023)),
                                         uint32_t(Rescale(32, 65535, 1023)), 1023));
}

TEST(BlitPrecisionTest, A8R8G8B8ToA2R10G10B10) {
    Image src(D3DFMT_A8R8G8B8, 1, 1), dst(D3DFMT_A2R10G10B10, 1, 1);
    src.Put(0, 0, 0x80ff4001u);
    Stretch(src, dst, BlitFilter::Point);
    EXPECT_EQ(dst.Get(0, 0), Argb2101010(uint32_t(Rescale(0x80, 255, 3)), 1023, uint32_t(Rescale(0x40, 255, 1023)),
                                         uint32_t(Rescale(1, 255, 1023))));
}

TEST(BlitPrecisionTest, LinearA16B16G16R16ShrinkAveragesInSixteenBits) {
    Image src(D3DFMT_A16B16G16R16, 2, 1), dst(D3DFMT_A16B16G16R16, 1, 1);
    src.Put(0, 0, Abgr16(12345, 0, 1000, 65534));
    src.Put(1, 0, Abgr16(12345, 65535, 1001, 65535));
    Stretch(src, dst, BlitFilter::Linear);
    // Midpoint of the two texel centers: the plain average, halves up.
    EXPECT_EQ(dst.Get(0, 0), Abgr16(12345, (0 + 65535 + 1) / 2, (1000 + 1001 + 1) / 2, (65534 + 65535 + 1) / 2));
}

TEST(BlitPrecisionTest, LinearA2R10G10B10TiesRoundUp) {
    Image src(D3DFMT_A2R10G10B10, 1, 2), dst(D3DFMT_A2R10G10B10, 1, 1);
    src.Put(0, 0, Argb2101010(0, 513, 0, 1022));
    src.Put(0, 1, Argb2101010(1, 514, 3, 1023));
    Stretch(src, dst, BlitFilter::Linear);
    EXPECT_EQ(dst.Get(0, 0), Argb2101010(1, 514, 2, 1023));
}

TEST(BlitPrecisionTest, LinearA16B16G16R16ToA2R10G10B10) {
    Image src(D3DFMT_A16B16G16R16, 2, 1), dst(D3DFMT_A2R10G10B10, 1, 1);
    src.Put(0, 0, Abgr16(65535, 100, 30000, 7));
    src.Put(1, 0, Abgr16(0, 301, 30001, 8));
    Stretch(src, dst, BlitFilter::Linear);
    // round((v0 + v1) / 2 / 65535 * 1023) = round((v0 + v1) * 1023 / 131070).
    const auto mean = [](uint64_t v0, uint64_t v1, uint64_t to) { return uint32_t(Rescale(v0 + v1, 2 * 65535, to)); };
    EXPECT_EQ(dst.Get(0, 0), Argb2101010(mean(65535, 0, 3), mean(7, 8, 1023), mean(30000, 30001, 1023),
                                         mean(100, 301, 1023)));
}

TEST(BlitPrecisionTest, LinearHalfFloatKeepsRangeAndPrecision) {
    Image src(D3DFMT_A16B16G16R16F, 2, 1), dst(D3DFMT_A16B16G16R16F, 1, 1);
    src.Put(0, 0, Abgr16(Half(1.0f), Half(-2.0f), Half(1.0f), Half(3.0f)));
    src.Put(1, 0, Abgr16(Half(0.5f), Half(-6.0f), Half(1.5f), Half(5.0f)));
    Stretch(src, dst, BlitFilter::Linear);
    // Float channels are not clamped to [0, 1].
    EXPECT_EQ(dst.Get(0, 0), Abgr16(Half(0.75f), Half(-4.0f), Half(1.25f), Half(4.0f)));
}

TEST(BlitPrecisionTest, HalfFloatToA16B16G16R16) {
    Image src(D3DFMT_A16B16G16R16F, 1, 1), dst(D3DFMT_A16B16G16R16, 1, 1);
    src.Put(0, 0, Abgr16(Half(2.0f), Half(-1.0f), Half(0.375f), Half(0.1240234375f)));
    Stretch(src, dst, BlitFilter::Point);
    // Clamped to [0, 1] for UNORM; round(0.375 * 65535) = 24576 (24575.625),
    // round(0.1240234375 * 65535) = 8128 (8127.87...).
    EXPECT_EQ(dst.Get(0, 0), Abgr16(65535, 0, 24576, 8128));
}

TEST(BlitPrecisionTest, R32FToA16B16G16R16ReadsMissingChannelsAsOne) {
    Image src(D3DFMT_R32F, 1, 1), dst(D3DFMT_A16B16G16R16, 1, 1);
    src.Put(0, 0, FloatBits(0.25f));
    Stretch(src, dst, BlitFilter::Point);
    // R32F samples as (r, 1, 1, 1); round(0.25 * 65535) = 16384 (16383.75).
    EXPECT_EQ(dst.Get(0, 0), Abgr16(65535, 65535, 65535, 16384));
}

TEST(BlitPrecisionTest, LinearR32FAveragesInFloat) {
    Image src(D3DFMT_R32F, 2, 2), dst(D3DFMT_R32F, 1, 1);
    const float v[4] = {0.1f, 0.2f, 1000.0f, -3.0f};
    for (unsigned i = 0; i < 4; ++i) src.Put(i % 2, i / 2, FloatBits(v[i]));
    Stretch(src, dst, BlitFilter::Linear);
    const double mean = (double(v[0]) + double(v[1]) + double(v[2]) + double(v[3])) / 4;
    EXPECT_EQ(dst.Get(0, 0), FloatBits(float(mean)));
}

TEST(BlitPrecisionTest, R32FToA16B16G16R16FRoundsToNearestHalf) {
    Image src(D3DFMT_R32F, 1, 1), dst(D3DFMT_A16B16G16R16F, 1, 1);
    // 1 + 2^-11 + 2^-13 lies above the midpoint of the halves 1 and 1 + 2^-10.
    src.Put(0, 0, FloatBits(1.0f + std::ldexp(1.0f, -11) + std::ldexp(1.0f, -13)));
    Stretch(src, dst, BlitFilter::Point);
    EXPECT_EQ(dst.Get(0, 0), Abgr16(Half(1.0f), Half(1.0f), Half(1.0f), Half(1.0f + std::ldexp(1.0f, -10))));
}

TEST(BlitPrecisionTest, EightBitTiesStillRoundUp) {
    Image src(D3DFMT_X8R8G8B8, 2, 1), dst(D3DFMT_X8R8G8B8, 1, 1);
    src.Put(0, 0, 0x000200fau);
    src.Put(1, 0, 0x000301ffu);
    Stretch(src, dst, BlitFilter::Linear);
    EXPECT_EQ(dst.Get(0, 0), 0xff0301fdu);  // X written as ones; (2+3)/2, (0+1)/2, (250+255)/2 up
}

TEST(BlitPrecisionTest, SameFormatPointStaysBitExact) {
    Image src(D3DFMT_A16B16G16R16F, 2, 1), dst(D3DFMT_A16B16G16R16F, 4, 1);
    src.Put(0, 0, 0x7e00fc00ffff7c01ull);  // NaNs and infinities copy unchanged
    src.Put(1, 0, 0x0001800080017bffull);
    Stretch(src, dst, BlitFilter::Point);
    EXPECT_EQ(dst.Get(0, 0), 0x7e00fc00ffff7c01ull);
    EXPECT_EQ(dst.Get(1, 0), 0x7e00fc00ffff7c01ull);
    EXPECT_EQ(dst.Get(2, 0), 0x0001800080017bffull);
    EXPECT_EQ(dst.Get(3, 0), 0x0001800080017bffull);
}

}  // namespace
