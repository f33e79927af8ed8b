// Reading and writing the pixels of a 2x2 quad in render-target memory, for
// any color format the texel codec encodes (core/format/texel_codec.h),
// with a direct path for A8R8G8B8 and X8R8G8B8.
//
// - UNORM formats store round(saturate(x) * (2^n - 1)) per channel; float
//   formats store the value unclamped (values above 1 stay).
// - Channels a format lacks read as the codec decodes them: alpha 1, so
//   DESTALPHA blending reads 1 on X8R8G8B8, R5G6B5...; X bits are written
//   as ones (X8R8G8B8's top byte 0xFF).
// - D3DRS_COLORWRITEENABLE(1-3): a channel outside the mask keeps the value
//   in memory (for formats without the channel the bit has no effect).
// - D3DRS_SRGBWRITEENABLE: r, g, b are converted linear -> sRGB as they are
//   written, and a destination read for blending is converted sRGB ->
//   linear, so blending happens in linear space (D3D9 "Gamma": "all
//   operations inside the pixel pipeline are performed in linear space";
//   this is the post-blend conversion of D3DPMISCCAPS_POSTBLENDSRGBCONVERT).
//   Alpha is never converted.
#pragma once

#include "core/format/srgb_transfer.h"
#include "core/raster/output_merger_quad.h"

#include <d3d9.h>

#include <cstddef>
#include <cstdint>

namespace soft9 {

struct ColorTargetView {
    uint8_t* data = nullptr;
    size_t pitch = 0;  // bytes from one row to the next
    unsigned width = 0, height = 0;
    D3DFORMAT format = D3DFMT_UNKNOWN;
    // Multisampled targets: bytes from one sample plane to the next (sample
    // s of every pixel is a single-sample image at data + s * sampleStride);
    // 0 for a single-sampled target.
    size_t sampleStride = 0;
};

enum class ColorTargetPath { Argb8888, Xrgb8888, Codec };

struct ColorTargetSetup {
    ColorTargetView view;
    ColorTargetPath path = ColorTargetPath::Codec;
    unsigned bytesPerPixel = 0;
    bool isFloat = false;      // float channels: no clamping
    DWORD writeMask = 0xF;     // D3DCOLORWRITEENABLE_RED | GREEN | BLUE | ALPHA bits
    bool srgb = false;
};

// Formats soft9 can render into: plain (1x1 block) color formats with an
// encoder and a decoder.
bool IsColorTargetFormat(D3DFORMAT format);

// Returns false for formats IsColorTargetFormat refuses.
bool MakeColorTargetSetup(const ColorTargetView& view, DWORD colorWriteEnable, bool srgbWrite,
                          ColorTargetSetup* setup);

// The live pixels of the quad at (x, y) as colors (linear when srgb); the
// values of the other pixels in `out` are unspecified. Memory is read only
// for live pixels.
void LoadColorQuad(const ColorTargetSetup& setup, unsigned x, unsigned y, QuadMask live, QuadColor* out);

// Writes the live pixels through the write mask (sRGB-encoding first when
// srgb).
void StoreColorQuad(const ColorTargetSetup& setup, unsigned x, unsigned y, QuadMask live, const QuadColor& color);

// Targets BlendSourceAlphaOverQuad takes: A8R8G8B8 or X8R8G8B8, every
// channel written, no sRGB conversion.
inline bool CanBlendSourceAlphaOver(const ColorTargetSetup& setup) {
    return setup.path != ColorTargetPath::Codec && !setup.srgb && (setup.writeMask & 0xFu) == 0xFu;
}

// For a target CanBlendSourceAlphaOver accepts and a BlendSetup with
// sourceAlphaOver: what LoadColorQuad, BlendQuad (s * As + d * (1 - As) per
// channel, alpha included, then saturated) and StoreColorQuad do, in one
// pass with the same float operations in the same order, so the same
// bits. `source` is clamped here as ClampSourceQuad would (in a copy).
void BlendSourceAlphaOverQuad(const ColorTargetSetup& setup, unsigned x, unsigned y, QuadMask live,
                              const QuadColor& source);

// For a target CanBlendSourceAlphaOver accepts, blending off: what
// ClampSourceQuad (UNORM: saturate) and StoreColorQuad do, in one pass on
// SSE2 registers (round(saturate(x) * 255) per channel, the X byte of
// X8R8G8B8 as ones), without writing the clamp back into `source`.
void WriteSourceQuad(const ColorTargetSetup& setup, unsigned x, unsigned y, QuadMask live, const QuadColor& source);


}  // namespace soft9
