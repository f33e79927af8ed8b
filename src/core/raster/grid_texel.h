// Texels for filtering and format conversion (StretchRect, UpdateSurface,
// automatic mipmaps), on top of the float4 codec (texel_codec.h).
//
// Why not filter the codec's Float4 directly: a normalized channel decodes to
// float(v / (2^n - 1)), which is not exact, so a filtered value that is
// exactly halfway between two stored values (the average of 2 and 3, say)
// could land an ulp below the tie and round down, where D3D9's rule (and
// soft9's results before the float codec) round half up. So a channel with
// an integer grid (UNORM or SNORM of n <= 16 bits) is kept as its stored
// integer v (recovered exactly from the float: |float(v/M) * M - v| < 2^-8),
// filters run in doubles on those integers (exact for the dyadic weights of
// 2:1 box filters and of most LINEAR stretches), and the result is rounded
// once, onto the destination's grid, before the codec encodes it (the codec
// encodes a value already on its grid exactly). Float channels, channels of
// mixed-sign bump formats and channels a format lacks (constant 0 or 1) are
// kept as the codec's values.
#pragma once

#include "core/format/format_info.h"

#include <cstdint>

namespace soft9 {

// How the channels (r, g, b, a) of one format are held.
struct TexelGrid {
    D3DFORMAT format = D3DFMT_UNKNOWN;
    enum class Kind : uint8_t { Raw, UNorm, SNorm };
    Kind kind[4] = {Kind::Raw, Kind::Raw, Kind::Raw, Kind::Raw};
    double scale[4] = {1, 1, 1, 1};  // 2^n - 1 (UNORM) or 2^(n-1) - 1 (SNORM); 1 for Raw
};

// One texel: channel c holds value * scale[c] of its format's grid.
struct GridTexel {
    double c[4];
};

// Whether the format is one texel per block with a float4 decoder (and, for
// the second, encoder) that needs no palette.
bool CanDecodeGridTexels(const FormatInfo& info);
bool CanEncodeGridTexels(const FormatInfo& info);

TexelGrid GridOf(const FormatInfo& info);

// Decodes the texel at src. False for formats CanDecodeGridTexels refuses.
bool DecodeGridTexel(const TexelGrid& grid, const uint8_t* src, GridTexel* out);

// Encodes `texel` (held on grid `from`) into the format of `to` at dst:
// grid channels round to nearest (UNORM halves up, SNORM halves away from
// zero) after clamping; NaN writes 0. False for formats
// CanEncodeGridTexels refuses.
bool EncodeGridTexel(const TexelGrid& from, const GridTexel& texel, const TexelGrid& to, uint8_t* dst);

}  // namespace soft9
