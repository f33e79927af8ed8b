// P8 and A8P8: an 8-bit index into a 256-entry palette of PALETTEENTRY
// (peRed, peGreen, peBlue, peFlags). soft9 reports
// D3DPTEXTURECAPS_ALPHAPALETTE, so an entry's peFlags is its alpha; A8P8
// carries its own alpha in the high byte instead. There is no encoder: which
// palette an encoder should search is the caller's business (and why these
// formats answer D3DOK_NOAUTOGEN).
#include "core/format/codec_families.h"

namespace soft9 {
namespace codec {

bool IsPalettized(D3DFORMAT format) { return format == D3DFMT_P8 || format == D3DFMT_A8P8; }

bool DecodePalettized(D3DFORMAT format, const uint8_t* src, const PALETTEENTRY* palette, Float4* out) {
    if (!IsPalettized(format) || !src || !palette || !out) return false;
    const PALETTEENTRY& entry = palette[src[0]];
    const unsigned alpha = format == D3DFMT_A8P8 ? src[1] : entry.peFlags;
    *out = {float(entry.peRed) / 255.0f, float(entry.peGreen) / 255.0f, float(entry.peBlue) / 255.0f,
            float(alpha) / 255.0f};
    return true;
}

}  // namespace codec
}  // namespace soft9
