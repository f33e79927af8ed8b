// The format table: every format soft9 lists has the sizes its D3DFORMAT
// definition gives, and pitches/sizes round up to whole blocks.
#include "core/format/format_info.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace soft9 {
namespace {

struct ExpectedSize {
    D3DFORMAT format;
    FormatKind kind;
    unsigned bitsPerPixel, blockWidth, blockHeight, bytesPerBlock;
};

// The D3DFORMAT definitions (issue 3's list plus the 9Ex additions).
const ExpectedSize kExpected[] = {
    {D3DFMT_R8G8B8, FormatKind::Color, 24, 1, 1, 3},
    {D3DFMT_A8R8G8B8, FormatKind::Color, 32, 1, 1, 4},
    {D3DFMT_X8R8G8B8, FormatKind::Color, 32, 1, 1, 4},
    {D3DFMT_R5G6B5, FormatKind::Color, 16, 1, 1, 2},
    {D3DFMT_X1R5G5B5, FormatKind::Color, 16, 1, 1, 2},
    {D3DFMT_A1R5G5B5, FormatKind::Color, 16, 1, 1, 2},
    {D3DFMT_A4R4G4B4, FormatKind::Color, 16, 1, 1, 2},
    {D3DFMT_R3G3B2, FormatKind::Color, 8, 1, 1, 1},
    {D3DFMT_A8, FormatKind::Color, 8, 1, 1, 1},
    {D3DFMT_A8R3G3B2, FormatKind::Color, 16, 1, 1, 2},
    {D3DFMT_X4R4G4B4, FormatKind::Color, 16, 1, 1, 2},
    {D3DFMT_A2B10G10R10, FormatKind::Color, 32, 1, 1, 4},
    {D3DFMT_A8B8G8R8, FormatKind::Color, 32, 1, 1, 4},
    {D3DFMT_X8B8G8R8, FormatKind::Color, 32, 1, 1, 4},
    {D3DFMT_G16R16, FormatKind::Color, 32, 1, 1, 4},
    {D3DFMT_A2R10G10B10, FormatKind::Color, 32, 1, 1, 4},
    {D3DFMT_A16B16G16R16, FormatKind::Color, 64, 1, 1, 8},
    {D3DFMT_A8P8, FormatKind::Other, 16, 1, 1, 2},
    {D3DFMT_P8, FormatKind::Other, 8, 1, 1, 1},
    {D3DFMT_L8, FormatKind::Color, 8, 1, 1, 1},
    {D3DFMT_A8L8, FormatKind::Color, 16, 1, 1, 2},
    {D3DFMT_A4L4, FormatKind::Color, 8, 1, 1, 1},
    {D3DFMT_V8U8, FormatKind::Color, 16, 1, 1, 2},
    {D3DFMT_L6V5U5, FormatKind::Color, 16, 1, 1, 2},
    {D3DFMT_X8L8V8U8, FormatKind::Color, 32, 1, 1, 4},
    {D3DFMT_Q8W8V8U8, FormatKind::Color, 32, 1, 1, 4},
    {D3DFMT_V16U16, FormatKind::Color, 32, 1, 1, 4},
    {D3DFMT_A2W10V10U10, FormatKind::Color, 32, 1, 1, 4},
    {D3DFMT_UYVY, FormatKind::Video, 16, 2, 1, 4},
    {D3DFMT_R8G8_B8G8, FormatKind::Video, 16, 2, 1, 4},
    {D3DFMT_YUY2, FormatKind::Video, 16, 2, 1, 4},
    {D3DFMT_G8R8_G8B8, FormatKind::Video, 16, 2, 1, 4},
    {D3DFMT_DXT1, FormatKind::Compressed, 4, 4, 4, 8},
    {D3DFMT_DXT2, FormatKind::Compressed, 8, 4, 4, 16},
    {D3DFMT_DXT3, FormatKind::Compressed, 8, 4, 4, 16},
    {D3DFMT_DXT4, FormatKind::Compressed, 8, 4, 4, 16},
    {D3DFMT_DXT5, FormatKind::Compressed, 8, 4, 4, 16},
    {D3DFMT_D16_LOCKABLE, FormatKind::Depth, 16, 1, 1, 2},
    {D3DFMT_D32, FormatKind::Depth, 32, 1, 1, 4},
    {D3DFMT_D15S1, FormatKind::Depth, 16, 1, 1, 2},
    {D3DFMT_D24S8, FormatKind::Depth, 32, 1, 1, 4},
    {D3DFMT_D24X8, FormatKind::Depth, 32, 1, 1, 4},
    {D3DFMT_D24X4S4, FormatKind::Depth, 32, 1, 1, 4},
    {D3DFMT_D16, FormatKind::Depth, 16, 1, 1, 2},
    {D3DFMT_D32F_LOCKABLE, FormatKind::Depth, 32, 1, 1, 4},
    {D3DFMT_D24FS8, FormatKind::Depth, 32, 1, 1, 4},
    {D3DFMT_D32_LOCKABLE, FormatKind::Depth, 32, 1, 1, 4},
    {D3DFMT_S8_LOCKABLE, FormatKind::Depth, 8, 1, 1, 1},
    {D3DFMT_L16, FormatKind::Color, 16, 1, 1, 2},
    {D3DFMT_VERTEXDATA, FormatKind::VertexData, 8, 1, 1, 1},
    {D3DFMT_INDEX16, FormatKind::Index, 16, 1, 1, 2},
    {D3DFMT_INDEX32, FormatKind::Index, 32, 1, 1, 4},
    {D3DFMT_Q16W16V16U16, FormatKind::Color, 64, 1, 1, 8},
    {D3DFMT_R16F, FormatKind::Color, 16, 1, 1, 2},
    {D3DFMT_G16R16F, FormatKind::Color, 32, 1, 1, 4},
    {D3DFMT_A16B16G16R16F, FormatKind::Color, 64, 1, 1, 8},
    {D3DFMT_R32F, FormatKind::Color, 32, 1, 1, 4},
    {D3DFMT_G32R32F, FormatKind::Color, 64, 1, 1, 8},
    {D3DFMT_A32B32G32R32F, FormatKind::Color, 128, 1, 1, 16},
    {D3DFMT_CxV8U8, FormatKind::Color, 16, 1, 1, 2},
    {D3DFMT_A1, FormatKind::Color, 1, 8, 1, 1},
    {D3DFMT_A2B10G10R10_XR_BIAS, FormatKind::Color, 32, 1, 1, 4},
};

TEST(FormatTable, ListsEveryFormatWithItsSizes) {
    for (const ExpectedSize& e : kExpected) {
        const FormatInfo* info = FindFormat(e.format);
        ASSERT_NE(info, nullptr) << "format " << unsigned(e.format);
        SCOPED_TRACE(info->name);
        EXPECT_EQ(info->format, e.format);
        EXPECT_EQ(info->kind, e.kind);
        EXPECT_EQ(info->bitsPerPixel, e.bitsPerPixel);
        EXPECT_EQ(info->blockWidth, e.blockWidth);
        EXPECT_EQ(info->blockHeight, e.blockHeight);
        EXPECT_EQ(info->bytesPerBlock, e.bytesPerBlock);
        // bits per pixel is the block's bits spread over its pixels
        EXPECT_EQ(info->bitsPerPixel * e.blockWidth * e.blockHeight, e.bytesPerBlock * 8);
        EXPECT_EQ(std::string(info->name).rfind("D3DFMT_", 0), 0u);
    }
}

TEST(FormatTable, ChannelBitsAddUpForColorFormats) {
    size_t count = 0;
    const FormatInfo* all = AllFormats(&count);
    ASSERT_GT(count, 0u);
    std::set<D3DFORMAT> seen;
    for (size_t i = 0; i < count; ++i) {
        const FormatInfo& info = all[i];
        SCOPED_TRACE(info.name);
        EXPECT_TRUE(seen.insert(info.format).second) << "listed twice";
        EXPECT_EQ(FindFormat(info.format), &info);
        const unsigned channelBits =
            info.alphaBits + info.redBits + info.greenBits + info.blueBits + info.luminanceBits;
        if (info.kind == FormatKind::Color && info.blockWidth == 1) {
            EXPECT_LE(channelBits, info.bitsPerPixel);
        }
        if (info.kind == FormatKind::Depth) {
            EXPECT_LE(info.depthBits + info.stencilBits, info.bitsPerPixel);
        } else {
            EXPECT_EQ(info.depthBits, 0u);
            EXPECT_EQ(info.stencilBits, 0u);
        }
    }
    EXPECT_EQ(count, std::size(kExpected));
}

TEST(FormatTable, ChannelWidthsOfTheIssue2Formats) {
    struct Channels {
        D3DFORMAT format;
        unsigned a, r, g, b;
    };
    const Channels expected[] = {
        {D3DFMT_A8R8G8B8, 8, 8, 8, 8},    {D3DFMT_X8R8G8B8, 0, 8, 8, 8},    {D3DFMT_R5G6B5, 0, 5, 6, 5},
        {D3DFMT_A1R5G5B5, 1, 5, 5, 5},    {D3DFMT_X1R5G5B5, 0, 5, 5, 5},    {D3DFMT_A4R4G4B4, 4, 4, 4, 4},
        {D3DFMT_X4R4G4B4, 0, 4, 4, 4},    {D3DFMT_A8B8G8R8, 8, 8, 8, 8},    {D3DFMT_X8B8G8R8, 0, 8, 8, 8},
        {D3DFMT_A2R10G10B10, 2, 10, 10, 10}, {D3DFMT_A2B10G10R10, 2, 10, 10, 10}, {D3DFMT_R8G8B8, 0, 8, 8, 8},
    };
    for (const Channels& c : expected) {
        const FormatInfo* info = FindFormat(c.format);
        ASSERT_NE(info, nullptr);
        SCOPED_TRACE(info->name);
        EXPECT_EQ(info->alphaBits, c.a);
        EXPECT_EQ(info->redBits, c.r);
        EXPECT_EQ(info->greenBits, c.g);
        EXPECT_EQ(info->blueBits, c.b);
        EXPECT_TRUE(info->lockable);
        EXPECT_EQ(info->numeric, FormatNumeric::UNorm);
    }
}

TEST(FormatTable, DepthFormatsBitsAndLockability) {
    struct Depth {
        D3DFORMAT format;
        unsigned depth, stencil;
        bool lockable;
    };
    const Depth expected[] = {
        {D3DFMT_D16, 16, 0, false},   {D3DFMT_D16_LOCKABLE, 16, 0, true}, {D3DFMT_D15S1, 15, 1, false},
        {D3DFMT_D24S8, 24, 8, false}, {D3DFMT_D24X8, 24, 0, false},       {D3DFMT_D24X4S4, 24, 4, false},
        {D3DFMT_D24FS8, 24, 8, false}, {D3DFMT_D32, 32, 0, false},        {D3DFMT_D32F_LOCKABLE, 32, 0, true},
        {D3DFMT_D32_LOCKABLE, 32, 0, true}, {D3DFMT_S8_LOCKABLE, 0, 8, true},
    };
    for (const Depth& d : expected) {
        const FormatInfo* info = FindFormat(d.format);
        ASSERT_NE(info, nullptr);
        SCOPED_TRACE(info->name);
        EXPECT_EQ(info->depthBits, d.depth);
        EXPECT_EQ(info->stencilBits, d.stencil);
        EXPECT_EQ(info->lockable, d.lockable);
    }
}

TEST(FormatTable, UnknownFormatsAreNotListed) {
    EXPECT_EQ(FindFormat(D3DFMT_UNKNOWN), nullptr);
    EXPECT_EQ(FindFormat(D3DFORMAT(12345)), nullptr);
    EXPECT_EQ(FindFormat(D3DFORMAT(MAKEFOURCC('A', 'B', 'C', 'D'))), nullptr);
}

TEST(FormatTable, PitchIsWholeBlocksRoundedToFourBytes) {
    const FormatInfo& argb = *FindFormat(D3DFMT_A8R8G8B8);
    EXPECT_EQ(SurfacePitch(argb, 0), 0u);
    EXPECT_EQ(SurfacePitch(argb, 1), 4u);
    EXPECT_EQ(SurfacePitch(argb, 640), 2560u);
    EXPECT_EQ(SurfaceSize(argb, 640, 480), size_t(2560) * 480);

    const FormatInfo& rgb565 = *FindFormat(D3DFMT_R5G6B5);
    EXPECT_EQ(SurfacePitch(rgb565, 1), 4u);  // 2 bytes, DWORD aligned
    EXPECT_EQ(SurfacePitch(rgb565, 3), 8u);
    EXPECT_EQ(SurfacePitch(rgb565, 4), 8u);

    const FormatInfo& rgb888 = *FindFormat(D3DFMT_R8G8B8);
    EXPECT_EQ(SurfacePitch(rgb888, 5), 16u);  // 15 bytes -> 16
    EXPECT_EQ(SurfaceSize(rgb888, 5, 3), 48u);

    const FormatInfo& dxt1 = *FindFormat(D3DFMT_DXT1);
    EXPECT_EQ(SurfacePitch(dxt1, 1), 8u);   // one 4x4 block
    EXPECT_EQ(SurfacePitch(dxt1, 5), 16u);  // two blocks
    EXPECT_EQ(SurfaceSize(dxt1, 5, 5), 32u);
    EXPECT_EQ(SurfaceSize(dxt1, 4, 4), 8u);

    const FormatInfo& dxt5 = *FindFormat(D3DFMT_DXT5);
    EXPECT_EQ(SurfacePitch(dxt5, 8), 32u);
    EXPECT_EQ(SurfaceSize(dxt5, 8, 1), 32u);

    const FormatInfo& yuy2 = *FindFormat(D3DFMT_YUY2);
    EXPECT_EQ(SurfacePitch(yuy2, 3), 8u);  // two macro-pixels
    EXPECT_EQ(SurfaceSize(yuy2, 3, 2), 16u);

    const FormatInfo& float4 = *FindFormat(D3DFMT_A32B32G32R32F);
    EXPECT_EQ(SurfaceSize(float4, 3, 3), 144u);
}

TEST(FormatTable, HugeSizesDoNotWrap) {
    const FormatInfo& float4 = *FindFormat(D3DFMT_A32B32G32R32F);
    EXPECT_EQ(SurfacePitch(float4, 0xffffffffu), 0xffffffffu);  // saturates
    EXPECT_GE(SurfaceSize(float4, 65536, 65536), size_t(65536) * 65536 * 16);
}

}  // namespace
}  // namespace soft9
