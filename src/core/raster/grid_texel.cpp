// GridTexel: the float4 codec with channels held on their format's integer
// grid (see grid_texel.h for why).
#include "core/raster/grid_texel.h"

#include "core/format/texel_codec.h"

#include <cmath>

namespace soft9 {
namespace {

bool PlainTexel(const FormatInfo& info) {
    return info.kind == FormatKind::Color && !info.palettized && info.blockWidth == 1 && info.blockHeight == 1;
}

// Clamps to [lo, hi]; NaN becomes 0.
double Clamp(double x, double lo, double hi) {
    if (!(x == x)) return 0.0;
    return x < lo ? lo : (x > hi ? hi : x);
}

}  // namespace

bool CanDecodeGridTexels(const FormatInfo& info) { return PlainTexel(info) && CanDecodeTexels(info.format); }

bool CanEncodeGridTexels(const FormatInfo& info) { return PlainTexel(info) && CanEncodeTexels(info.format); }

TexelGrid GridOf(const FormatInfo& info) {
    TexelGrid grid;
    grid.format = info.format;
    TexelGrid::Kind kind;
    switch (info.numeric) {
    case FormatNumeric::UNorm: kind = TexelGrid::Kind::UNorm; break;
    case FormatNumeric::SNorm: kind = TexelGrid::Kind::SNorm; break;
    default: return grid;  // float, mixed-sign bump: the codec's values
    }
    // Luminance replicates into r, g and b (texel_codec.h).
    const unsigned bits[4] = {info.redBits ? info.redBits : info.luminanceBits,
                              info.greenBits ? info.greenBits : info.luminanceBits,
                              info.blueBits ? info.blueBits : info.luminanceBits, info.alphaBits};
    for (int c = 0; c < 4; ++c) {
        const unsigned n = kind == TexelGrid::Kind::SNorm ? bits[c] - 1 : bits[c];
        if (bits[c] == 0 || n == 0 || bits[c] > 16) continue;  // constant channel or no exact grid
        grid.kind[c] = kind;
        grid.scale[c] = double((1u << n) - 1);
    }
    return grid;
}

bool DecodeGridTexel(const TexelGrid& grid, const uint8_t* src, GridTexel* out) {
    Float4 f;
    if (!DecodeBlock(grid.format, src, &f)) return false;
    const float v[4] = {f.r, f.g, f.b, f.a};
    for (int c = 0; c < 4; ++c) {
        out->c[c] = grid.kind[c] == TexelGrid::Kind::Raw ? double(v[c]) : std::round(double(v[c]) * grid.scale[c]);
    }
    return true;
}

bool EncodeGridTexel(const TexelGrid& from, const GridTexel& texel, const TexelGrid& to, uint8_t* dst) {
    float v[4];
    for (int c = 0; c < 4; ++c) {
        const double x = texel.c[c];
        const double scale = to.scale[c];
        // Onto the destination grid in one rounding; the same grid needs no
        // division (exact for every tie).
        const double units = from.scale[c] == scale ? x : x * scale / from.scale[c];
        switch (to.kind[c]) {
        case TexelGrid::Kind::Raw: v[c] = float(x / from.scale[c]); break;
        case TexelGrid::Kind::UNorm: v[c] = float(std::floor(Clamp(units, 0.0, scale) + 0.5) / scale); break;
        case TexelGrid::Kind::SNorm: v[c] = float(std::round(Clamp(units, -scale, scale)) / scale); break;
        }
    }
    const Float4 out = {v[0], v[1], v[2], v[3]};
    return EncodeBlock(to.format, &out, dst);
}

}  // namespace soft9
