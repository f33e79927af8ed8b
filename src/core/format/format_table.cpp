// The rows of the format table (see format_info.h), in the SDK's D3DFORMAT
// order. Sizes and channel widths are the D3DFORMAT definitions: a name lists
// channels from the most significant bit down (A8R8G8B8: alpha in bits 31-24).
#include "core/format/format_info.h"

#include <iterator>

namespace soft9 {
namespace {

using K = FormatKind;
using N = FormatNumeric;

#define SOFT9_ROW(fmt) fmt, #fmt

// Plain (1x1 block) format: bits, then A R G B L widths.
#define PLAIN(fmt, kind, bpp, a, r, g, b, l, numeric, pal) \
    {SOFT9_ROW(fmt), kind, bpp, 1, 1, (bpp) / 8, 0, 0, true, a, r, g, b, l, numeric, pal}
#define COLOR(fmt, bpp, a, r, g, b, numeric) PLAIN(fmt, K::Color, bpp, a, r, g, b, 0, numeric, false)
#define LUMA(fmt, bpp, a, l) PLAIN(fmt, K::Color, bpp, a, 0, 0, 0, l, N::UNorm, false)
// Bump formats: V, U (and W, Q) are reported in the red/green/blue/alpha
// widths by position (U as red, V as green, W as blue, Q as alpha), L as luminance.
#define BUMP(fmt, bpp, q, u, v, w, l, numeric) PLAIN(fmt, K::Color, bpp, q, u, v, w, l, numeric, false)
#define DEPTH(fmt, bpp, d, s, lockable) \
    {SOFT9_ROW(fmt), K::Depth, bpp, 1, 1, (bpp) / 8, d, s, lockable, 0, 0, 0, 0, 0, N::None, false}
#define BLOCK(fmt, kind, bpp, bw, bh, bytes, a, r, g, b) \
    {SOFT9_ROW(fmt), kind, bpp, bw, bh, bytes, 0, 0, true, a, r, g, b, 0, N::UNorm, false}

constexpr FormatInfo kFormats[] = {
    COLOR(D3DFMT_R8G8B8, 24, 0, 8, 8, 8, N::UNorm),
    COLOR(D3DFMT_A8R8G8B8, 32, 8, 8, 8, 8, N::UNorm),
    COLOR(D3DFMT_X8R8G8B8, 32, 0, 8, 8, 8, N::UNorm),
    COLOR(D3DFMT_R5G6B5, 16, 0, 5, 6, 5, N::UNorm),
    COLOR(D3DFMT_X1R5G5B5, 16, 0, 5, 5, 5, N::UNorm),
    COLOR(D3DFMT_A1R5G5B5, 16, 1, 5, 5, 5, N::UNorm),
    COLOR(D3DFMT_A4R4G4B4, 16, 4, 4, 4, 4, N::UNorm),
    COLOR(D3DFMT_R3G3B2, 8, 0, 3, 3, 2, N::UNorm),
    COLOR(D3DFMT_A8, 8, 8, 0, 0, 0, N::UNorm),
    COLOR(D3DFMT_A8R3G3B2, 16, 8, 3, 3, 2, N::UNorm),
    COLOR(D3DFMT_X4R4G4B4, 16, 0, 4, 4, 4, N::UNorm),
    COLOR(D3DFMT_A2B10G10R10, 32, 2, 10, 10, 10, N::UNorm),
    COLOR(D3DFMT_A8B8G8R8, 32, 8, 8, 8, 8, N::UNorm),
    COLOR(D3DFMT_X8B8G8R8, 32, 0, 8, 8, 8, N::UNorm),
    COLOR(D3DFMT_G16R16, 32, 0, 16, 16, 0, N::UNorm),
    COLOR(D3DFMT_A2R10G10B10, 32, 2, 10, 10, 10, N::UNorm),
    COLOR(D3DFMT_A16B16G16R16, 64, 16, 16, 16, 16, N::UNorm),
    PLAIN(D3DFMT_A8P8, K::Other, 16, 8, 0, 0, 0, 0, N::None, true),
    PLAIN(D3DFMT_P8, K::Other, 8, 0, 0, 0, 0, 0, N::None, true),
    LUMA(D3DFMT_L8, 8, 0, 8),
    LUMA(D3DFMT_A8L8, 16, 8, 8),
    LUMA(D3DFMT_A4L4, 8, 4, 4),
    BUMP(D3DFMT_V8U8, 16, 0, 8, 8, 0, 0, N::SNorm),
    BUMP(D3DFMT_L6V5U5, 16, 0, 5, 5, 0, 6, N::Mixed),
    BUMP(D3DFMT_X8L8V8U8, 32, 0, 8, 8, 0, 8, N::Mixed),
    BUMP(D3DFMT_Q8W8V8U8, 32, 8, 8, 8, 8, 0, N::SNorm),
    BUMP(D3DFMT_V16U16, 32, 0, 16, 16, 0, 0, N::SNorm),
    BUMP(D3DFMT_A2W10V10U10, 32, 2, 10, 10, 10, 0, N::Mixed),
    BLOCK(D3DFMT_UYVY, K::Video, 16, 2, 1, 4, 0, 8, 8, 8),
    BLOCK(D3DFMT_R8G8_B8G8, K::Video, 16, 2, 1, 4, 0, 8, 8, 8),
    BLOCK(D3DFMT_YUY2, K::Video, 16, 2, 1, 4, 0, 8, 8, 8),
    BLOCK(D3DFMT_G8R8_G8B8, K::Video, 16, 2, 1, 4, 0, 8, 8, 8),
    // DXT channel widths are those of the endpoint colors (5:6:5) and of the
    // explicit (DXT2/3: 4 bits) or interpolated (DXT4/5: 8 bits) alpha; DXT1
    // has 1-bit alpha through its 3-color blocks.
    BLOCK(D3DFMT_DXT1, K::Compressed, 4, 4, 4, 8, 1, 5, 6, 5),
    BLOCK(D3DFMT_DXT2, K::Compressed, 8, 4, 4, 16, 4, 5, 6, 5),
    BLOCK(D3DFMT_DXT3, K::Compressed, 8, 4, 4, 16, 4, 5, 6, 5),
    BLOCK(D3DFMT_DXT4, K::Compressed, 8, 4, 4, 16, 8, 5, 6, 5),
    BLOCK(D3DFMT_DXT5, K::Compressed, 8, 4, 4, 16, 8, 5, 6, 5),
    DEPTH(D3DFMT_D16_LOCKABLE, 16, 16, 0, true),
    DEPTH(D3DFMT_D32, 32, 32, 0, false),
    DEPTH(D3DFMT_D15S1, 16, 15, 1, false),
    DEPTH(D3DFMT_D24S8, 32, 24, 8, false),
    DEPTH(D3DFMT_D24X8, 32, 24, 0, false),
    DEPTH(D3DFMT_D24X4S4, 32, 24, 4, false),
    DEPTH(D3DFMT_D16, 16, 16, 0, false),
    DEPTH(D3DFMT_D32F_LOCKABLE, 32, 32, 0, true),
    DEPTH(D3DFMT_D24FS8, 32, 24, 8, false),
    DEPTH(D3DFMT_D32_LOCKABLE, 32, 32, 0, true),
    DEPTH(D3DFMT_S8_LOCKABLE, 8, 0, 8, true),
    LUMA(D3DFMT_L16, 16, 0, 16),
    // Vertex data and index buffers are byte arrays: a "pixel" is one byte of
    // vertex data, or one index.
    PLAIN(D3DFMT_VERTEXDATA, K::VertexData, 8, 0, 0, 0, 0, 0, N::None, false),
    PLAIN(D3DFMT_INDEX16, K::Index, 16, 0, 0, 0, 0, 0, N::None, false),
    PLAIN(D3DFMT_INDEX32, K::Index, 32, 0, 0, 0, 0, 0, N::None, false),
    BUMP(D3DFMT_Q16W16V16U16, 64, 16, 16, 16, 16, 0, N::SNorm),
    // MULTI2_ARGB8 has no pixel layout of its own (multi-element texture):
    // not in the table.
    COLOR(D3DFMT_R16F, 16, 0, 16, 0, 0, N::Float),
    COLOR(D3DFMT_G16R16F, 32, 0, 16, 16, 0, N::Float),
    COLOR(D3DFMT_A16B16G16R16F, 64, 16, 16, 16, 16, N::Float),
    COLOR(D3DFMT_R32F, 32, 0, 32, 0, 0, N::Float),
    COLOR(D3DFMT_G32R32F, 64, 0, 32, 32, 0, N::Float),
    COLOR(D3DFMT_A32B32G32R32F, 128, 32, 32, 32, 32, N::Float),
    BUMP(D3DFMT_CxV8U8, 16, 0, 8, 8, 0, 0, N::SNorm),
    // A1 (9Ex): one bit per pixel, eight pixels to a byte.
    BLOCK(D3DFMT_A1, K::Color, 1, 8, 1, 1, 1, 0, 0, 0),
    COLOR(D3DFMT_A2B10G10R10_XR_BIAS, 32, 2, 10, 10, 10, N::UNorm),
};

#undef SOFT9_ROW
#undef PLAIN
#undef COLOR
#undef LUMA
#undef BUMP
#undef DEPTH
#undef BLOCK

}  // namespace

const FormatInfo* FindFormat(D3DFORMAT format) {
    for (const FormatInfo& info : kFormats) {
        if (info.format == format) return &info;
    }
    return nullptr;
}

const FormatInfo* AllFormats(size_t* count) {
    if (count) *count = std::size(kFormats);
    return kFormats;
}

unsigned SurfacePitch(const FormatInfo& info, unsigned width) {
    const uint64_t blocks = (uint64_t(width) + info.blockWidth - 1) / info.blockWidth;
    const uint64_t bytes = blocks * info.bytesPerBlock;
    const uint64_t aligned = (bytes + 3) & ~uint64_t(3);
    return aligned > 0xffffffffu ? 0xffffffffu : unsigned(aligned);
}

size_t SurfaceSize(const FormatInfo& info, unsigned width, unsigned height) {
    const uint64_t rows = (uint64_t(height) + info.blockHeight - 1) / info.blockHeight;
    return size_t(uint64_t(SurfacePitch(info, width)) * rows);
}

}  // namespace soft9
