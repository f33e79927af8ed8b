// EncodeDepthStencil / DepthStencilMasks: where depth and stencil sit in the
// depth formats and how z in [0,1] becomes depth bits.
//
// Layouts follow the D3DFORMAT names, most significant bits first: D24S8 has
// depth in bits 31-8 and stencil in bits 7-0, D15S1 depth in bits 15-1 and
// stencil in bit 0, D24X4S4 depth 31-8, unused 7-4, stencil 3-0.
// Fixed-point depth: stored = round(z * (2^n - 1)). D32F_LOCKABLE stores z as
// an IEEE float. D24FS8 stores z as an unsigned 24-bit float with 4 exponent
// and 20 mantissa bits ("20e4"), exponent bias 15, so 1.0 is 0xF00000 and
// values below 2^-14 are subnormal; D3D9 defines no lockable view of it, so
// this layout is soft9's own and only has to order depths correctly.
#include "core/format/format_info.h"

#include <cmath>
#include <cstring>

namespace soft9 {
namespace {

struct DepthLayout {
    D3DFORMAT format;
    enum class Depth : uint8_t { None, Fixed, Float32, Float24 } depthKind;
    uint8_t depthShift, depthBits;
    uint8_t stencilShift, stencilBits;
};

using DK = DepthLayout::Depth;

constexpr DepthLayout kDepthLayouts[] = {
    {D3DFMT_D16_LOCKABLE, DK::Fixed, 0, 16, 0, 0},
    {D3DFMT_D32, DK::Fixed, 0, 32, 0, 0},
    {D3DFMT_D15S1, DK::Fixed, 1, 15, 0, 1},
    {D3DFMT_D24S8, DK::Fixed, 8, 24, 0, 8},
    {D3DFMT_D24X8, DK::Fixed, 8, 24, 0, 0},
    {D3DFMT_D24X4S4, DK::Fixed, 8, 24, 0, 4},
    {D3DFMT_D16, DK::Fixed, 0, 16, 0, 0},
    {D3DFMT_D32F_LOCKABLE, DK::Float32, 0, 32, 0, 0},
    {D3DFMT_D24FS8, DK::Float24, 8, 24, 0, 8},
    {D3DFMT_D32_LOCKABLE, DK::Fixed, 0, 32, 0, 0},
    {D3DFMT_S8_LOCKABLE, DK::None, 0, 0, 0, 8},
};

const DepthLayout* FindDepthLayout(D3DFORMAT format) {
    for (const DepthLayout& layout : kDepthLayouts) {
        if (layout.format == format) return &layout;
    }
    return nullptr;
}

uint64_t Ones(unsigned bits) { return bits >= 64 ? ~uint64_t(0) : (uint64_t(1) << bits) - 1; }

// z in [0,1] -> unsigned float with 4 exponent bits (bias 15), 20 mantissa bits.
uint32_t EncodeFloat24(float z) {
    if (!(z > 0.0f)) return 0;
    if (z >= 1.0f) return 15u << 20;
    uint32_t bits;
    std::memcpy(&bits, &z, sizeof bits);
    const int exponent = int((bits >> 23) & 0xff) - 127 + 15;  // biased for 20e4
    uint32_t mantissa = (bits & 0x7fffffu) | 0x800000u;        // with the implicit 1
    // Normal: drop 3 mantissa bits. Subnormal (exponent <= 0): value is
    // m * 2^-34, so shift the 24-bit mantissa by 4 - exponent.
    const unsigned shift = exponent >= 1 ? 3u : unsigned(4 - exponent);
    if (shift >= 25) return 0;
    uint32_t kept = mantissa >> shift;
    const uint32_t rest = mantissa & ((1u << shift) - 1);
    const uint32_t halfway = 1u << (shift - 1);
    if (rest > halfway || (rest == halfway && (kept & 1u))) ++kept;
    if (exponent >= 1) {
        // kept holds 1.mantissa in 21 bits; a rounding carry bumps the exponent.
        return (uint32_t(exponent) << 20) + (kept - (1u << 20));
    }
    return kept;  // subnormal: exponent field 0 (a carry makes it the smallest normal)
}

}  // namespace

bool EncodeDepthStencil(D3DFORMAT format, float z, DWORD stencil, void* dst) {
    const DepthLayout* layout = FindDepthLayout(format);
    const FormatInfo* info = FindFormat(format);
    if (!layout || !info || !dst) return false;
    if (!(z >= 0.0f)) z = 0.0f;  // also NaN
    if (z > 1.0f) z = 1.0f;

    uint64_t depth = 0;
    switch (layout->depthKind) {
    case DK::None: break;
    case DK::Fixed:
        // round(z * (2^n - 1)); double holds 32-bit results exactly.
        depth = uint64_t(std::floor(double(z) * double(Ones(layout->depthBits)) + 0.5));
        break;
    case DK::Float32: {
        uint32_t bits;
        std::memcpy(&bits, &z, sizeof bits);
        depth = bits;
        break;
    }
    case DK::Float24: depth = EncodeFloat24(z); break;
    }
    const uint64_t pixel = ((depth & Ones(layout->depthBits)) << layout->depthShift) |
                           ((uint64_t(stencil) & Ones(layout->stencilBits)) << layout->stencilShift);
    auto* out = static_cast<uint8_t*>(dst);
    for (unsigned i = 0; i < info->bytesPerBlock; ++i) out[i] = uint8_t(pixel >> (8 * i));
    return true;
}

bool DecodeDepthStencil(D3DFORMAT format, const void* src, float* z, DWORD* stencil) {
    const DepthLayout* layout = FindDepthLayout(format);
    const FormatInfo* info = FindFormat(format);
    if (!layout || !info || !src) return false;
    const auto* in = static_cast<const uint8_t*>(src);
    uint64_t pixel = 0;
    for (unsigned i = 0; i < info->bytesPerBlock; ++i) pixel |= uint64_t(in[i]) << (8 * i);
    const uint64_t depth = (pixel >> layout->depthShift) & Ones(layout->depthBits);
    float value = 0.0f;
    switch (layout->depthKind) {
    case DK::None: break;
    case DK::Fixed: value = float(double(depth) / double(Ones(layout->depthBits))); break;
    case DK::Float32: {
        const uint32_t bits = uint32_t(depth);
        std::memcpy(&value, &bits, sizeof value);
        break;
    }
    case DK::Float24: {
        // 4-bit exponent (bias 15), 20-bit mantissa; exponent 0 is subnormal.
        const int exponent = int(depth >> 20);
        const double mantissa = double(depth & 0xfffffu);
        value = exponent == 0 ? float(std::ldexp(mantissa, -14 - 20))
                              : float(std::ldexp(1.0 + mantissa / 1048576.0, exponent - 15));
        break;
    }
    }
    if (z) *z = value;
    if (stencil) *stencil = DWORD((pixel >> layout->stencilShift) & Ones(layout->stencilBits));
    return true;
}

bool DepthStencilMasks(D3DFORMAT format, uint64_t* depthMask, uint64_t* stencilMask) {
    const DepthLayout* layout = FindDepthLayout(format);
    if (!layout) return false;
    if (depthMask) *depthMask = Ones(layout->depthBits) << layout->depthShift;
    if (stencilMask) *stencilMask = Ones(layout->stencilBits) << layout->stencilShift;
    return true;
}

}  // namespace soft9
