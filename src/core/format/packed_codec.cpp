// The packed one-texel formats: each is a list of fields (which channel, how
// it is stored, which bits of the little-endian texel). Rules in
// texel_codec.h.
#include "core/format/codec_families.h"
#include "core/format/format_info.h"
#include "core/format/half_float.h"

#include <cmath>
#include <cstring>

namespace soft9 {
namespace codec {
namespace {

__extension__ typedef unsigned __int128 Bits128;

// Where a field's value goes: a color channel, luminance (r, g and b), or
// nowhere (X bits).
enum class Dst : uint8_t { R, G, B, A, L, X };
enum class Enc : uint8_t { UNorm, SNorm, Half, Single };

struct Field {
    Dst dst;
    Enc enc;
    uint8_t shift;
    uint8_t bits;
};

struct Layout {
    D3DFORMAT format;
    uint8_t count;
    Field fields[4];
};

constexpr Enc U = Enc::UNorm;
constexpr Enc S = Enc::SNorm;
constexpr Enc H = Enc::Half;
constexpr Enc F = Enc::Single;

// Names list channels from the most significant bit down (A8R8G8B8: alpha in
// bits 31-24); bump formats name U, V, W, Q, which land in r, g, b, a.
constexpr Layout kLayouts[] = {
    {D3DFMT_R8G8B8, 3, {{Dst::R, U, 16, 8}, {Dst::G, U, 8, 8}, {Dst::B, U, 0, 8}}},
    {D3DFMT_A8R8G8B8, 4, {{Dst::A, U, 24, 8}, {Dst::R, U, 16, 8}, {Dst::G, U, 8, 8}, {Dst::B, U, 0, 8}}},
    {D3DFMT_X8R8G8B8, 4, {{Dst::X, U, 24, 8}, {Dst::R, U, 16, 8}, {Dst::G, U, 8, 8}, {Dst::B, U, 0, 8}}},
    {D3DFMT_R5G6B5, 3, {{Dst::R, U, 11, 5}, {Dst::G, U, 5, 6}, {Dst::B, U, 0, 5}}},
    {D3DFMT_X1R5G5B5, 4, {{Dst::X, U, 15, 1}, {Dst::R, U, 10, 5}, {Dst::G, U, 5, 5}, {Dst::B, U, 0, 5}}},
    {D3DFMT_A1R5G5B5, 4, {{Dst::A, U, 15, 1}, {Dst::R, U, 10, 5}, {Dst::G, U, 5, 5}, {Dst::B, U, 0, 5}}},
    {D3DFMT_A4R4G4B4, 4, {{Dst::A, U, 12, 4}, {Dst::R, U, 8, 4}, {Dst::G, U, 4, 4}, {Dst::B, U, 0, 4}}},
    {D3DFMT_R3G3B2, 3, {{Dst::R, U, 5, 3}, {Dst::G, U, 2, 3}, {Dst::B, U, 0, 2}}},
    {D3DFMT_A8, 1, {{Dst::A, U, 0, 8}}},
    {D3DFMT_A8R3G3B2, 4, {{Dst::A, U, 8, 8}, {Dst::R, U, 5, 3}, {Dst::G, U, 2, 3}, {Dst::B, U, 0, 2}}},
    {D3DFMT_X4R4G4B4, 4, {{Dst::X, U, 12, 4}, {Dst::R, U, 8, 4}, {Dst::G, U, 4, 4}, {Dst::B, U, 0, 4}}},
    {D3DFMT_A2B10G10R10, 4, {{Dst::A, U, 30, 2}, {Dst::B, U, 20, 10}, {Dst::G, U, 10, 10}, {Dst::R, U, 0, 10}}},
    {D3DFMT_A8B8G8R8, 4, {{Dst::A, U, 24, 8}, {Dst::B, U, 16, 8}, {Dst::G, U, 8, 8}, {Dst::R, U, 0, 8}}},
    {D3DFMT_X8B8G8R8, 4, {{Dst::X, U, 24, 8}, {Dst::B, U, 16, 8}, {Dst::G, U, 8, 8}, {Dst::R, U, 0, 8}}},
    {D3DFMT_G16R16, 2, {{Dst::G, U, 16, 16}, {Dst::R, U, 0, 16}}},
    {D3DFMT_A2R10G10B10, 4, {{Dst::A, U, 30, 2}, {Dst::R, U, 20, 10}, {Dst::G, U, 10, 10}, {Dst::B, U, 0, 10}}},
    {D3DFMT_A16B16G16R16, 4, {{Dst::A, U, 48, 16}, {Dst::B, U, 32, 16}, {Dst::G, U, 16, 16}, {Dst::R, U, 0, 16}}},
    {D3DFMT_L8, 1, {{Dst::L, U, 0, 8}}},
    {D3DFMT_A8L8, 2, {{Dst::A, U, 8, 8}, {Dst::L, U, 0, 8}}},
    {D3DFMT_A4L4, 2, {{Dst::A, U, 4, 4}, {Dst::L, U, 0, 4}}},
    {D3DFMT_L16, 1, {{Dst::L, U, 0, 16}}},
    {D3DFMT_V8U8, 2, {{Dst::G, S, 8, 8}, {Dst::R, S, 0, 8}}},
    {D3DFMT_L6V5U5, 3, {{Dst::B, U, 10, 6}, {Dst::G, S, 5, 5}, {Dst::R, S, 0, 5}}},
    {D3DFMT_X8L8V8U8, 4, {{Dst::X, U, 24, 8}, {Dst::B, U, 16, 8}, {Dst::G, S, 8, 8}, {Dst::R, S, 0, 8}}},
    {D3DFMT_Q8W8V8U8, 4, {{Dst::A, S, 24, 8}, {Dst::B, S, 16, 8}, {Dst::G, S, 8, 8}, {Dst::R, S, 0, 8}}},
    {D3DFMT_V16U16, 2, {{Dst::G, S, 16, 16}, {Dst::R, S, 0, 16}}},
    {D3DFMT_A2W10V10U10, 4, {{Dst::A, U, 30, 2}, {Dst::B, S, 20, 10}, {Dst::G, S, 10, 10}, {Dst::R, S, 0, 10}}},
    {D3DFMT_Q16W16V16U16, 4, {{Dst::A, S, 48, 16}, {Dst::B, S, 32, 16}, {Dst::G, S, 16, 16}, {Dst::R, S, 0, 16}}},
    {D3DFMT_R16F, 1, {{Dst::R, H, 0, 16}}},
    {D3DFMT_G16R16F, 2, {{Dst::G, H, 16, 16}, {Dst::R, H, 0, 16}}},
    {D3DFMT_A16B16G16R16F, 4, {{Dst::A, H, 48, 16}, {Dst::B, H, 32, 16}, {Dst::G, H, 16, 16}, {Dst::R, H, 0, 16}}},
    {D3DFMT_R32F, 1, {{Dst::R, F, 0, 32}}},
    {D3DFMT_G32R32F, 2, {{Dst::G, F, 32, 32}, {Dst::R, F, 0, 32}}},
    {D3DFMT_A32B32G32R32F, 4, {{Dst::A, F, 96, 32}, {Dst::B, F, 64, 32}, {Dst::G, F, 32, 32}, {Dst::R, F, 0, 32}}},
};

const Layout* FindLayout(D3DFORMAT format) {
    for (const Layout& layout : kLayouts) {
        if (layout.format == format) return &layout;
    }
    return nullptr;
}

uint64_t Ones(unsigned bits) { return bits >= 64 ? ~uint64_t(0) : (uint64_t(1) << bits) - 1; }

// Clamps to [lo, hi]; NaN becomes 0.
double Clamp(double x, double lo, double hi) {
    if (!(x == x)) return 0.0;
    return x < lo ? lo : (x > hi ? hi : x);
}

uint64_t EncodeField(const Field& field, double x) {
    switch (field.enc) {
    case Enc::UNorm: return uint64_t(std::floor(Clamp(x, 0.0, 1.0) * double(Ones(field.bits)) + 0.5));
    case Enc::SNorm: {
        const double max = double(Ones(field.bits - 1u));
        const int64_t v = int64_t(std::round(Clamp(x, -1.0, 1.0) * max));  // half away from zero
        return uint64_t(v) & Ones(field.bits);
    }
    case Enc::Half: return FloatToHalf(float(x));
    case Enc::Single: {
        const float f = float(x);
        uint32_t bits;
        std::memcpy(&bits, &f, sizeof bits);
        return bits;
    }
    }
    return 0;
}

double DecodeField(const Field& field, uint64_t stored) {
    switch (field.enc) {
    case Enc::UNorm: return double(stored) / double(Ones(field.bits));
    case Enc::SNorm: {
        const uint64_t signBit = uint64_t(1) << (field.bits - 1u);
        const int64_t v = (stored & signBit) ? int64_t(stored) - int64_t(signBit << 1) : int64_t(stored);
        const double max = double(Ones(field.bits - 1u));
        return v < -int64_t(Ones(field.bits - 1u)) ? -1.0 : double(v) / max;
    }
    case Enc::Half: return double(HalfToFloat(uint16_t(stored)));
    case Enc::Single: {
        const uint32_t bits = uint32_t(stored);
        float f;
        std::memcpy(&f, &bits, sizeof f);
        return double(f);
    }
    }
    return 0.0;
}

}  // namespace

bool IsPacked(D3DFORMAT format) { return FindLayout(format) != nullptr; }

bool DecodePacked(D3DFORMAT format, const uint8_t* src, double rgba[4]) {
    const Layout* layout = FindLayout(format);
    const FormatInfo* info = FindFormat(format);
    if (!layout || !info || !src || !rgba) return false;
    Bits128 pixel = 0;
    for (unsigned i = 0; i < info->bytesPerBlock; ++i) pixel |= Bits128(src[i]) << (8 * i);

    bool hasColor = false;
    for (unsigned i = 0; i < layout->count; ++i) {
        const Dst d = layout->fields[i].dst;
        hasColor |= d == Dst::R || d == Dst::G || d == Dst::B || d == Dst::L;
    }
    const double missing = hasColor ? 1.0 : 0.0;
    rgba[0] = rgba[1] = rgba[2] = missing;
    rgba[3] = 1.0;
    for (unsigned i = 0; i < layout->count; ++i) {
        const Field& field = layout->fields[i];
        if (field.dst == Dst::X) continue;
        const double x = DecodeField(field, uint64_t(pixel >> field.shift) & Ones(field.bits));
        switch (field.dst) {
        case Dst::R: rgba[0] = x; break;
        case Dst::G: rgba[1] = x; break;
        case Dst::B: rgba[2] = x; break;
        case Dst::A: rgba[3] = x; break;
        case Dst::L: rgba[0] = rgba[1] = rgba[2] = x; break;
        case Dst::X: break;
        }
    }
    return true;
}

bool EncodePacked(D3DFORMAT format, const Float4& texel, uint8_t* dst) {
    const Layout* layout = FindLayout(format);
    const FormatInfo* info = FindFormat(format);
    if (!layout || !info || !dst) return false;
    Bits128 pixel = 0;
    for (unsigned i = 0; i < layout->count; ++i) {
        const Field& field = layout->fields[i];
        uint64_t stored = 0;
        switch (field.dst) {
        case Dst::R: stored = EncodeField(field, texel.r); break;
        case Dst::G: stored = EncodeField(field, texel.g); break;
        case Dst::B: stored = EncodeField(field, texel.b); break;
        case Dst::A: stored = EncodeField(field, texel.a); break;
        case Dst::L: {
            // A grey texel is its own luminance (the weighted sum could land
            // an ulp off and flip a rounding tie).
            const bool grey = texel.r == texel.g && texel.g == texel.b;
            stored = EncodeField(field, grey ? double(texel.r)
                                             : 0.2126 * double(texel.r) + 0.7152 * double(texel.g) +
                                                   0.0722 * double(texel.b));
            break;
        }
        case Dst::X: stored = Ones(field.bits); break;
        }
        pixel |= Bits128(stored & Ones(field.bits)) << field.shift;
    }
    for (unsigned i = 0; i < info->bytesPerBlock; ++i) dst[i] = uint8_t(pixel >> (8 * i));
    return true;
}

}  // namespace codec
}  // namespace soft9
