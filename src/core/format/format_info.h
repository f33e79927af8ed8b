// The pixel format table: what soft9 knows about every D3DFORMAT it handles
// (sizes, block layout, channel widths, depth/stencil bits), plus the
// conversions issue 2 needs (D3DCOLOR <-> plain color formats, depth/stencil
// encoding for Clear).
//
// One row per format lives in format_table.cpp; everything that asks "how big
// is a pixel of F" or "how many depth bits has F" reads that row, so adding a
// format is one line there (and its codec: texel_codec.h dispatches to
// packed_codec.cpp, palette_codec.cpp, yuv_codec.cpp, dxt_codec.cpp /
// dxt_encoder.cpp; depth in depth_stencil_codec.cpp).
#pragma once

#include <d3d9.h>

#include <cstddef>
#include <cstdint>

namespace soft9 {

enum class FormatKind { Color, Depth, Compressed, Video, Index, VertexData, Other };

// How the channel bits of a color format are to be read. Only informative for
// the table's users (issue 3's decoders key on it); the sizes above do not
// depend on it.
enum class FormatNumeric {
    None,       // not a color format (depth, index, vertex data, palette index)
    UNorm,      // unsigned normalized integer channels
    SNorm,      // signed normalized (bump-map V/U/W/Q channels)
    Mixed,      // some signed, some unsigned channels (L6V5U5, X8L8V8U8, A2W10V10U10)
    Float,      // IEEE half or single floats
};

struct FormatInfo {
    D3DFORMAT format;
    const char* name;  // "D3DFMT_A8R8G8B8"
    FormatKind kind;
    unsigned bitsPerPixel;  // per pixel; for block formats the block average (DXT1: 4)
    // 1,1,bpp/8 for plain formats; 4,4,8/16 for DXT; 2,1,4 for the 4:2:2
    // video formats (a macro-pixel of two pixels).
    unsigned blockWidth, blockHeight, bytesPerBlock;
    unsigned depthBits, stencilBits;
    bool lockable;  // depth formats only: D16_LOCKABLE, D32F_LOCKABLE, ...; color formats: true
    unsigned alphaBits, redBits, greenBits, blueBits;
    // Appended to the interface of the contract (callers may ignore them):
    unsigned luminanceBits;  // L8, A8L8, L16, ...
    FormatNumeric numeric;
    bool palettized;  // P8, A8P8
};

// nullptr when soft9 does not know the format (or for D3DFMT_UNKNOWN).
const FormatInfo* FindFormat(D3DFORMAT format);

// Every row of the table, in D3DFORMAT order of the SDK (for enumeration in
// tests and in CheckDeviceFormat's support table).
const FormatInfo* AllFormats(size_t* count);

// Row pitch in bytes of a surface `width` pixels wide: whole blocks for block
// formats, rounded up to a multiple of 4 bytes (DWORD alignment, as Windows
// drivers give at least; applications must use the pitch LockRect returns).
unsigned SurfacePitch(const FormatInfo& info, unsigned width);
// Total bytes of a width x height surface: pitch times the rows of blocks.
size_t SurfaceSize(const FormatInfo& info, unsigned width, unsigned height);

// Converts a D3DCOLOR (A8R8G8B8) to the bit pattern of a plain color format,
// written to dst (bytesPerBlock bytes, little-endian). Channels follow D3D9's
// UNORM rule: stored = round(x * (2^n - 1)) with x = c / 255; X (unused) bits
// are written as ones; float formats store x; luminance takes the BT.709
// luma of the color. Implemented on the texel codec (texel_codec.h). Returns
// false (dst untouched) for formats whose pixel is not one unsigned texel
// (signed bump, palette, video, DXT, depth): use EncodeBlock for those.
bool EncodeD3DColor(D3DFORMAT format, D3DCOLOR color, void* dst);

// Reads one pixel of a plain color format back as D3DCOLOR: c = round(x * 255)
// with x = stored / (2^n - 1). Channels the format lacks read as D3D9 samples
// them: missing color channels 1.0 for float and two-channel formats
// (R16F -> (r,1,1,1)), X and missing alpha 1.0 (0xff); A8 reads (0,0,0,a);
// luminance replicates into r, g and b. Returns false for the formats
// EncodeD3DColor refuses (DecodeBlock decodes them to float4).
bool DecodeToD3DColor(D3DFORMAT format, const void* src, D3DCOLOR* out);

// Depth/stencil: encodes z in [0,1] (clamped) and the low stencilBits of
// `stencil` into the format's bits (bytesPerBlock bytes, little-endian; X bits
// written as 0). Returns false for non-depth formats.
bool EncodeDepthStencil(D3DFORMAT format, float z, DWORD stencil, void* dst);

// The inverse: z in [0,1] and the stencil value of one depth pixel (fixed
// point z = stored / (2^n - 1), D32F_LOCKABLE the float as stored, D24FS8 the
// 20e4 float). Lock exposes the bits of the lockable formats (D16_LOCKABLE,
// D32F_LOCKABLE, D32_LOCKABLE, S8_LOCKABLE); the others decode too, for
// soft9's own use. Either output may be NULL. Returns false for non-depth
// formats.
bool DecodeDepthStencil(D3DFORMAT format, const void* src, float* z, DWORD* stencil);

// The bits of one pixel (as a little-endian integer of bytesPerBlock bytes)
// that hold depth and stencil, so Clear(ZBUFFER) alone keeps stencil bits and
// vice versa. Either pointer may be NULL. Returns false for non-depth formats.
bool DepthStencilMasks(D3DFORMAT format, uint64_t* depthMask, uint64_t* stencilMask);

}  // namespace soft9
