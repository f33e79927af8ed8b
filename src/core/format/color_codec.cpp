// EncodeD3DColor / DecodeToD3DColor: D3DCOLOR <-> one pixel of a plain color
// format, driven by a bit-layout table (which channel sits in which bits).
//
// Conversion rules (D3D9's, see format_info.h):
//   UNORM encode  stored = round(c / 255 * (2^n - 1))   (0xff -> all ones)
//   UNORM decode  c      = round(stored / (2^n - 1) * 255)
//   float         x = c / 255 is stored as a half or single float; decoding
//                 clamps to [0, 1] (NaN -> 0) before the UNORM 8-bit rounding.
//   X bits        written as ones, read as 1.0 (0xff alpha)
// Both roundings are exact integer arithmetic, so results do not depend on
// the compiler's floating point.
#include "core/format/format_info.h"
#include "core/format/half_float.h"

#include <cmath>
#include <cstring>
#include <iterator>

namespace soft9 {
namespace {

__extension__ typedef unsigned __int128 Bits128;

enum class Src : uint8_t { R, G, B, A, X, L };
enum class Store : uint8_t { UNorm, Half, Single };

struct Channel {
    Src source;
    uint8_t shift;  // bit offset in the little-endian pixel
    uint8_t bits;
};

struct Layout {
    D3DFORMAT format;
    Store store;
    bool encodable;  // luminance formats decode only (issue 3 picks their encode rule)
    uint8_t count;
    Channel channels[4];
};

constexpr Layout kLayouts[] = {
    {D3DFMT_R8G8B8, Store::UNorm, true, 3, {{Src::R, 16, 8}, {Src::G, 8, 8}, {Src::B, 0, 8}}},
    {D3DFMT_A8R8G8B8, Store::UNorm, true, 4, {{Src::A, 24, 8}, {Src::R, 16, 8}, {Src::G, 8, 8}, {Src::B, 0, 8}}},
    {D3DFMT_X8R8G8B8, Store::UNorm, true, 4, {{Src::X, 24, 8}, {Src::R, 16, 8}, {Src::G, 8, 8}, {Src::B, 0, 8}}},
    {D3DFMT_R5G6B5, Store::UNorm, true, 3, {{Src::R, 11, 5}, {Src::G, 5, 6}, {Src::B, 0, 5}}},
    {D3DFMT_X1R5G5B5, Store::UNorm, true, 4, {{Src::X, 15, 1}, {Src::R, 10, 5}, {Src::G, 5, 5}, {Src::B, 0, 5}}},
    {D3DFMT_A1R5G5B5, Store::UNorm, true, 4, {{Src::A, 15, 1}, {Src::R, 10, 5}, {Src::G, 5, 5}, {Src::B, 0, 5}}},
    {D3DFMT_A4R4G4B4, Store::UNorm, true, 4, {{Src::A, 12, 4}, {Src::R, 8, 4}, {Src::G, 4, 4}, {Src::B, 0, 4}}},
    {D3DFMT_R3G3B2, Store::UNorm, true, 3, {{Src::R, 5, 3}, {Src::G, 2, 3}, {Src::B, 0, 2}}},
    {D3DFMT_A8, Store::UNorm, true, 1, {{Src::A, 0, 8}}},
    {D3DFMT_A8R3G3B2, Store::UNorm, true, 4, {{Src::A, 8, 8}, {Src::R, 5, 3}, {Src::G, 2, 3}, {Src::B, 0, 2}}},
    {D3DFMT_X4R4G4B4, Store::UNorm, true, 4, {{Src::X, 12, 4}, {Src::R, 8, 4}, {Src::G, 4, 4}, {Src::B, 0, 4}}},
    {D3DFMT_A2B10G10R10, Store::UNorm, true, 4, {{Src::A, 30, 2}, {Src::B, 20, 10}, {Src::G, 10, 10}, {Src::R, 0, 10}}},
    {D3DFMT_A8B8G8R8, Store::UNorm, true, 4, {{Src::A, 24, 8}, {Src::B, 16, 8}, {Src::G, 8, 8}, {Src::R, 0, 8}}},
    {D3DFMT_X8B8G8R8, Store::UNorm, true, 4, {{Src::X, 24, 8}, {Src::B, 16, 8}, {Src::G, 8, 8}, {Src::R, 0, 8}}},
    {D3DFMT_G16R16, Store::UNorm, true, 2, {{Src::G, 16, 16}, {Src::R, 0, 16}}},
    {D3DFMT_A2R10G10B10, Store::UNorm, true, 4, {{Src::A, 30, 2}, {Src::R, 20, 10}, {Src::G, 10, 10}, {Src::B, 0, 10}}},
    {D3DFMT_A16B16G16R16, Store::UNorm, true, 4, {{Src::A, 48, 16}, {Src::B, 32, 16}, {Src::G, 16, 16}, {Src::R, 0, 16}}},
    {D3DFMT_L8, Store::UNorm, false, 1, {{Src::L, 0, 8}}},
    {D3DFMT_A8L8, Store::UNorm, false, 2, {{Src::A, 8, 8}, {Src::L, 0, 8}}},
    {D3DFMT_A4L4, Store::UNorm, false, 2, {{Src::A, 4, 4}, {Src::L, 0, 4}}},
    {D3DFMT_L16, Store::UNorm, false, 1, {{Src::L, 0, 16}}},
    {D3DFMT_R16F, Store::Half, true, 1, {{Src::R, 0, 16}}},
    {D3DFMT_G16R16F, Store::Half, true, 2, {{Src::G, 16, 16}, {Src::R, 0, 16}}},
    {D3DFMT_A16B16G16R16F, Store::Half, true, 4, {{Src::A, 48, 16}, {Src::B, 32, 16}, {Src::G, 16, 16}, {Src::R, 0, 16}}},
    {D3DFMT_R32F, Store::Single, true, 1, {{Src::R, 0, 32}}},
    {D3DFMT_G32R32F, Store::Single, true, 2, {{Src::G, 32, 32}, {Src::R, 0, 32}}},
    {D3DFMT_A32B32G32R32F, Store::Single, true, 4, {{Src::A, 96, 32}, {Src::B, 64, 32}, {Src::G, 32, 32}, {Src::R, 0, 32}}},
};

const Layout* FindLayout(D3DFORMAT format) {
    for (const Layout& layout : kLayouts) {
        if (layout.format == format) return &layout;
    }
    return nullptr;
}

uint64_t Ones(unsigned bits) { return bits >= 64 ? ~uint64_t(0) : (uint64_t(1) << bits) - 1; }

// round(c / 255 * max) for c in [0, 255]
uint64_t EncodeUNorm(unsigned c, unsigned bits) {
    const uint64_t max = Ones(bits);
    return (uint64_t(c) * max * 2 + 255) / 510;
}

// round(v / max * 255)
unsigned DecodeUNorm(uint64_t v, unsigned bits) {
    const uint64_t max = Ones(bits);
    return unsigned((v * 255 * 2 + max) / (2 * max));
}

unsigned FloatToByte(float x) {
    if (!(x > 0.0f)) return 0;  // also NaN
    if (x >= 1.0f) return 255;
    // round(x * 255): the product is exact enough in double for every float.
    return unsigned(std::floor(double(x) * 255.0 + 0.5));
}

unsigned ComponentOf(D3DCOLOR color, Src source) {
    switch (source) {
    case Src::A: return (color >> 24) & 0xff;
    case Src::R: return (color >> 16) & 0xff;
    case Src::G: return (color >> 8) & 0xff;
    case Src::B: return color & 0xff;
    default: return 0xff;
    }
}

}  // namespace

bool EncodeD3DColor(D3DFORMAT format, D3DCOLOR color, void* dst) {
    const Layout* layout = FindLayout(format);
    const FormatInfo* info = FindFormat(format);
    if (!layout || !layout->encodable || !info || !dst) return false;

    Bits128 pixel = 0;
    for (unsigned i = 0; i < layout->count; ++i) {
        const Channel& ch = layout->channels[i];
        uint64_t stored;
        if (ch.source == Src::X) {
            stored = Ones(ch.bits);
        } else {
            const unsigned c = ComponentOf(color, ch.source);
            switch (layout->store) {
            case Store::UNorm: stored = EncodeUNorm(c, ch.bits); break;
            case Store::Half: stored = FloatToHalf(float(c) / 255.0f); break;
            case Store::Single: {
                const float x = float(c) / 255.0f;
                uint32_t bits;
                std::memcpy(&bits, &x, sizeof bits);
                stored = bits;
                break;
            }
            default: return false;
            }
        }
        pixel |= Bits128(stored) << ch.shift;
    }
    // Little-endian byte order, as the pixel sits in memory on x86-64 and as
    // D3D9 defines its packed formats.
    auto* out = static_cast<uint8_t*>(dst);
    for (unsigned i = 0; i < info->bytesPerBlock; ++i) out[i] = uint8_t(pixel >> (8 * i));
    return true;
}

bool DecodeToD3DColor(D3DFORMAT format, const void* src, D3DCOLOR* out) {
    const Layout* layout = FindLayout(format);
    const FormatInfo* info = FindFormat(format);
    if (!layout || !info || !src || !out) return false;

    Bits128 pixel = 0;
    const auto* in = static_cast<const uint8_t*>(src);
    for (unsigned i = 0; i < info->bytesPerBlock; ++i) pixel |= Bits128(in[i]) << (8 * i);

    // Defaults for channels the format lacks: alpha 1; colors 1 for formats
    // with some color channel (G16R16 -> (r,g,1,1)), 0 for A8 -> (0,0,0,a).
    bool hasColor = false;
    for (unsigned i = 0; i < layout->count; ++i) {
        const Src s = layout->channels[i].source;
        if (s == Src::R || s == Src::G || s == Src::B || s == Src::L) hasColor = true;
    }
    unsigned a = 0xff;
    unsigned r = hasColor ? 0xff : 0, g = r, b = r;
    for (unsigned i = 0; i < layout->count; ++i) {
        const Channel& ch = layout->channels[i];
        const uint64_t stored = uint64_t(pixel >> ch.shift) & Ones(ch.bits);
        unsigned c;
        switch (layout->store) {
        case Store::UNorm: c = DecodeUNorm(stored, ch.bits); break;
        case Store::Half: c = FloatToByte(HalfToFloat(uint16_t(stored))); break;
        case Store::Single: {
            const uint32_t bits = uint32_t(stored);
            float x;
            std::memcpy(&x, &bits, sizeof x);
            c = FloatToByte(x);
            break;
        }
        default: return false;
        }
        switch (ch.source) {
        case Src::A: a = c; break;
        case Src::R: r = c; break;
        case Src::G: g = c; break;
        case Src::B: b = c; break;
        case Src::L: r = g = b = c; break;
        case Src::X: break;  // unused bits: alpha stays 1
        }
    }
    *out = (D3DCOLOR(a) << 24) | (D3DCOLOR(r) << 16) | (D3DCOLOR(g) << 8) | D3DCOLOR(b);
    return true;
}

}  // namespace soft9
