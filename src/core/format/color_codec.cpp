// EncodeD3DColor / DecodeToD3DColor: D3DCOLOR <-> one pixel of a plain color
// format, on top of the packed texel codec (packed_codec.cpp).
//
//   encode  x = c / 255, then the format's rule (texel_codec.h):
//           UNORM stored = round(x * (2^n - 1)), X bits ones, floats store x
//   decode  c = round(clamp(x, 0, 1) * 255) with x decoded in double
//           precision (NaN -> 0), so the UNORM path gives exactly
//           round(stored / (2^n - 1) * 255)
// Only formats whose every value a D3DCOLOR can carry are accepted: the
// unsigned packed formats, luminance and float formats. Signed bump formats,
// palettized, video and block-compressed formats are refused (their pixels
// are not one D3DCOLOR); use DecodeBlock/EncodeBlock for them.
#include "core/format/format_info.h"

#include "core/format/codec_families.h"

#include <cmath>

namespace soft9 {
namespace {

bool AcceptsD3DColor(D3DFORMAT format) {
    const FormatInfo* info = FindFormat(format);
    return info && codec::IsPacked(format) && (info->numeric == FormatNumeric::UNorm ||
                                               info->numeric == FormatNumeric::Float);
}

unsigned ToByte(double x) {
    if (!(x > 0.0)) return 0;  // also NaN
    if (x >= 1.0) return 255;
    return unsigned(std::floor(x * 255.0 + 0.5));
}

}  // namespace

bool EncodeD3DColor(D3DFORMAT format, D3DCOLOR color, void* dst) {
    if (!AcceptsD3DColor(format) || !dst) return false;
    const Float4 texel = {float((color >> 16) & 0xff) / 255.0f, float((color >> 8) & 0xff) / 255.0f,
                          float(color & 0xff) / 255.0f, float(color >> 24) / 255.0f};
    return codec::EncodePacked(format, texel, static_cast<uint8_t*>(dst));
}

bool DecodeToD3DColor(D3DFORMAT format, const void* src, D3DCOLOR* out) {
    if (!AcceptsD3DColor(format) || !src || !out) return false;
    double rgba[4];
    if (!codec::DecodePacked(format, static_cast<const uint8_t*>(src), rgba)) return false;
    *out = (D3DCOLOR(ToByte(rgba[3])) << 24) | (D3DCOLOR(ToByte(rgba[0])) << 16) | (D3DCOLOR(ToByte(rgba[1])) << 8) |
           D3DCOLOR(ToByte(rgba[2]));
    return true;
}

}  // namespace soft9
