// The clear kernels of core/raster/clear.h, tested on plain memory.
#include "core/raster/clear.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

namespace {

using soft9::ClearRect;
using soft9::ClearTarget;

// A width x height image of bpp-byte pixels with a padded pitch, pre-filled
// with a marker byte so writes outside the rects show.
struct Image {
    unsigned width, height, bpp;
    size_t pitch;
    std::vector<uint8_t> bytes;

    Image(unsigned w, unsigned h, unsigned b) : width(w), height(h), bpp(b), pitch(size_t(w) * b + 13) {
        bytes.assign(pitch * h + 32, 0xcd);
    }
    ClearTarget Target() { return {bytes.data(), pitch, width, height, bpp}; }
    const uint8_t* At(unsigned x, unsigned y) const { return bytes.data() + y * pitch + size_t(x) * bpp; }
};

bool Inside(const ClearRect& r, unsigned x, unsigned y) {
    return x >= r.left && x < r.right && y >= r.top && y < r.bottom;
}

void CheckImage(const Image& image, const std::vector<ClearRect>& rects, const uint8_t* pixel) {
    for (unsigned y = 0; y < image.height; ++y) {
        for (unsigned x = 0; x < image.width; ++x) {
            bool inside = false;
            for (const ClearRect& r : rects) inside = inside || Inside(r, x, y);
            for (unsigned b = 0; b < image.bpp; ++b) {
                const uint8_t expected = inside ? pixel[b] : 0xcd;
                ASSERT_EQ(image.At(x, y)[b], expected) << "pixel " << x << "," << y << " byte " << b;
            }
        }
    }
    // Row padding and the bytes after the image are never written.
    for (unsigned y = 0; y < image.height; ++y) {
        for (size_t i = size_t(image.width) * image.bpp; i < image.pitch; ++i) {
            ASSERT_EQ(image.bytes[y * image.pitch + i], 0xcd);
        }
    }
}

class FillRectsTest : public ::testing::TestWithParam<unsigned> {};

TEST_P(FillRectsTest, FillsExactlyTheRects) {
    const unsigned bpp = GetParam();
    Image image(37, 23, bpp);
    uint8_t pixel[16];
    for (unsigned i = 0; i < 16; ++i) pixel[i] = uint8_t(0x11 * (i + 1));
    const std::vector<ClearRect> rects = {{0, 0, 1, 1}, {3, 2, 17, 9}, {10, 5, 37, 23}, {36, 0, 37, 23}};
    soft9::FillRects(image.Target(), rects.data(), rects.size(), pixel);
    CheckImage(image, rects, pixel);
}

TEST_P(FillRectsTest, UniformBytesUseTheSamePath) {
    const unsigned bpp = GetParam();
    Image image(19, 7, bpp);
    uint8_t pixel[16];
    std::memset(pixel, 0x42, sizeof pixel);
    const std::vector<ClearRect> rects = {{2, 1, 18, 6}};
    soft9::FillRects(image.Target(), rects.data(), rects.size(), pixel);
    CheckImage(image, rects, pixel);
}

INSTANTIATE_TEST_SUITE_P(PixelSizes, FillRectsTest, ::testing::Values(1u, 2u, 3u, 4u, 6u, 8u, 12u, 16u));

TEST(FillRectsLargeTest, BandsCoverEveryRowOnceAcrossWorkers) {
    // Large enough to be split into bands on the worker pool.
    Image image(1031, 517, 4);
    const uint8_t pixel[4] = {0x01, 0x02, 0x03, 0x04};
    const std::vector<ClearRect> rects = {{1, 1, 1030, 516}};
    soft9::FillRects(image.Target(), rects.data(), rects.size(), pixel);
    CheckImage(image, rects, pixel);
}

TEST(FillRectsMaskedTest, KeepsTheBitsOutsideTheMask) {
    Image image(9, 5, 4);
    for (unsigned y = 0; y < 5; ++y) {
        for (unsigned x = 0; x < 9; ++x) {
            const uint32_t v = 0x11223300u + x + 16 * y;
            std::memcpy(image.bytes.data() + y * image.pitch + 4 * x, &v, 4);
        }
    }
    const ClearRect rect = {2, 1, 7, 4};
    // Replace the low 8 bits (a stencil byte) with 0xab; keep the rest.
    soft9::FillRectsMasked(image.Target(), &rect, 1, 0xffffffabull, 0xffull);
    for (unsigned y = 0; y < 5; ++y) {
        for (unsigned x = 0; x < 9; ++x) {
            uint32_t v;
            std::memcpy(&v, image.At(x, y), 4);
            const uint32_t before = 0x11223300u + x + 16 * y;
            const uint32_t expected = Inside(rect, x, y) ? ((before & 0xffffff00u) | 0xabu) : before;
            EXPECT_EQ(v, expected) << x << "," << y;
        }
    }
}

TEST(FillRectsMaskedTest, WorksForEachDepthPixelSize) {
    for (unsigned bpp : {1u, 2u, 4u, 8u}) {
        Image image(5, 3, bpp);
        const ClearRect rect = {1, 1, 4, 2};
        soft9::FillRectsMasked(image.Target(), &rect, 1, 0x0f0f0f0f0f0f0f0full, 0x00ff00ff00ff00ffull);
        uint8_t expected[8];
        for (unsigned b = 0; b < 8; ++b) expected[b] = (b % 2 == 0) ? 0x0f : 0xcd;
        for (unsigned y = 0; y < 3; ++y) {
            for (unsigned x = 0; x < 5; ++x) {
                for (unsigned b = 0; b < bpp; ++b) {
                    const uint8_t want = Inside(rect, x, y) ? expected[b] : 0xcd;
                    EXPECT_EQ(image.At(x, y)[b], want) << bpp << ": " << x << "," << y << " byte " << b;
                }
            }
        }
    }
}

}  // namespace
