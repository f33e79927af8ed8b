#include "core/raster/output_merger_target.h"

#include "core/format/format_info.h"
#include "core/format/texel_codec.h"
#include "core/raster/argb_quad_simd.h"
#include "core/raster/quad_simd.h"

#include <cmath>
#include <cstring>

namespace soft9 {
namespace {

inline uint8_t* PixelAddress(const ColorTargetSetup& setup, unsigned x, unsigned y, unsigned i) {
    return setup.view.data + size_t(y + QuadPixelDy(i)) * setup.view.pitch +
           size_t(x + QuadPixelDx(i)) * setup.bytesPerPixel;
}

// UNORM8 rule of the codec, round(x * 255) for x already saturated, in
// float (through int32, which SSE2 converts four at a time; uint32 it does
// not).
inline int32_t ToUnorm8(float saturated) { return int32_t(saturated * 255.0f + 0.5f); }

// Byte masks of a 0xAARRGGBB pixel for the D3DCOLORWRITEENABLE bits.
uint32_t ArgbWriteMask(DWORD writeMask) {
    uint32_t mask = 0;
    if (writeMask & D3DCOLORWRITEENABLE_RED) mask |= 0x00FF0000u;
    if (writeMask & D3DCOLORWRITEENABLE_GREEN) mask |= 0x0000FF00u;
    if (writeMask & D3DCOLORWRITEENABLE_BLUE) mask |= 0x000000FFu;
    if (writeMask & D3DCOLORWRITEENABLE_ALPHA) mask |= 0xFF000000u;
    return mask;
}

template <bool HasAlpha>
void LoadArgb(const ColorTargetSetup& setup, unsigned x, unsigned y, QuadMask live, QuadColor* out) {
    constexpr float kScale = 1.0f / 255.0f;
    uint32_t v[kQuadPixels];
    if (live == kFullQuad) {
        // A whole quad: two rows of two pixels, read as they lie.
        std::memcpy(&v[0], PixelAddress(setup, x, y, 0), 8);
        std::memcpy(&v[2], PixelAddress(setup, x, y, 2), 8);
    } else {
        for (unsigned i = 0; i < kQuadPixels; ++i) {
            // Only live pixels are read: a quad may hang over the surface edge.
            if ((live >> i) & 1u) std::memcpy(&v[i], PixelAddress(setup, x, y, i), 4);
            else v[i] = 0;
        }
    }
    // int32 conversions: SSE2 converts four at a time (uint32 it does not).
    for (unsigned i = 0; i < kQuadPixels; ++i) out->r[i] = float(int32_t((v[i] >> 16) & 0xFFu)) * kScale;
    for (unsigned i = 0; i < kQuadPixels; ++i) out->g[i] = float(int32_t((v[i] >> 8) & 0xFFu)) * kScale;
    for (unsigned i = 0; i < kQuadPixels; ++i) out->b[i] = float(int32_t(v[i] & 0xFFu)) * kScale;
    for (unsigned i = 0; i < kQuadPixels; ++i) out->a[i] = HasAlpha ? float(int32_t(v[i] >> 24)) * kScale : 1.0f;
}

template <bool HasAlpha>
void StoreArgb(const ColorTargetSetup& setup, unsigned x, unsigned y, QuadMask live, const QuadColor& color) {
    const uint32_t keep = ArgbWriteMask(setup.writeMask);
    // Saturate first (vector min/max, see quad_simd.h).
    QuadColor c;
    SaturateFour(color.r, c.r);
    SaturateFour(color.g, c.g);
    SaturateFour(color.b, c.b);
    SaturateFour(color.a, c.a);
    int32_t r[kQuadPixels], g[kQuadPixels], b[kQuadPixels], a[kQuadPixels];
    for (unsigned i = 0; i < kQuadPixels; ++i) r[i] = ToUnorm8(c.r[i]);
    for (unsigned i = 0; i < kQuadPixels; ++i) g[i] = ToUnorm8(c.g[i]);
    for (unsigned i = 0; i < kQuadPixels; ++i) b[i] = ToUnorm8(c.b[i]);
    // X8R8G8B8: the X byte is written as ones.
    for (unsigned i = 0; i < kQuadPixels; ++i) a[i] = HasAlpha ? ToUnorm8(c.a[i]) : 0xFF;
    uint32_t packed[kQuadPixels];
    for (unsigned i = 0; i < kQuadPixels; ++i) {
        packed[i] = (uint32_t(a[i]) << 24) | (uint32_t(r[i]) << 16) | (uint32_t(g[i]) << 8) | uint32_t(b[i]);
    }
    if (live == kFullQuad && keep == 0xFFFFFFFFu) {
        std::memcpy(PixelAddress(setup, x, y, 0), &packed[0], 8);
        std::memcpy(PixelAddress(setup, x, y, 2), &packed[2], 8);
        return;
    }
    for (unsigned i = 0; i < kQuadPixels; ++i) {
        if (!((live >> i) & 1u)) continue;
        uint8_t* p = PixelAddress(setup, x, y, i);
        uint32_t v = packed[i];
        if (keep != 0xFFFFFFFFu) {
            uint32_t old;
            std::memcpy(&old, p, 4);
            v = (old & ~keep) | (v & keep);
        }
        std::memcpy(p, &v, 4);
    }
}

#if defined(__SSE2__)
// BlendSourceAlphaOverQuad in SSE2 (argb_quad_simd.h): the four pixels in
// one register per channel, the steps of LoadArgb, BlendQuad and StoreArgb
// on four lanes, so the same bits.
template <bool HasAlpha>
void BlendSourceAlphaOverArgb(const ColorTargetSetup& setup, unsigned x, unsigned y, QuadMask live,
                              const QuadColor& source) {
    const __m128i pixels = LoadArgbQuad(setup, x, y, live);
    const __m128i packed = BlendSourceAlphaOverLanes<HasAlpha>(
        pixels, SaturateLanes(_mm_loadu_ps(source.r)), SaturateLanes(_mm_loadu_ps(source.g)),
        SaturateLanes(_mm_loadu_ps(source.b)), SaturateLanes(_mm_loadu_ps(source.a)));
    StoreArgbQuad(setup, x, y, live, packed);
}
#else
template <bool HasAlpha>
void BlendSourceAlphaOverArgb(const ColorTargetSetup& setup, unsigned x, unsigned y, QuadMask live,
                              const QuadColor& source) {
    QuadColor s = source;
    SaturateFour(s.r);
    SaturateFour(s.g);
    SaturateFour(s.b);
    SaturateFour(s.a);
    QuadColor d = s;  // the lanes not loaded hold defined values, as in the merger
    LoadArgb<HasAlpha>(setup, x, y, live, &d);
    // BlendQuad's factors and op, then its clamp: fs = As, fd = 1 - As,
    // out = s * fs + d * fd.
    QuadColor out;
    float inverse[kQuadPixels];
    for (unsigned i = 0; i < kQuadPixels; ++i) inverse[i] = 1.0f - s.a[i];
    for (unsigned i = 0; i < kQuadPixels; ++i) out.r[i] = s.r[i] * s.a[i] + d.r[i] * inverse[i];
    for (unsigned i = 0; i < kQuadPixels; ++i) out.g[i] = s.g[i] * s.a[i] + d.g[i] * inverse[i];
    for (unsigned i = 0; i < kQuadPixels; ++i) out.b[i] = s.b[i] * s.a[i] + d.b[i] * inverse[i];
    for (unsigned i = 0; i < kQuadPixels; ++i) out.a[i] = s.a[i] * s.a[i] + d.a[i] * inverse[i];
    StoreArgb<HasAlpha>(setup, x, y, live, out);  // saturates
}
#endif

void LoadCodec(const ColorTargetSetup& setup, unsigned x, unsigned y, QuadMask live, QuadColor* out) {
    for (unsigned i = 0; i < kQuadPixels; ++i) {
        if (!((live >> i) & 1u)) continue;
        Float4 texel{0.0f, 0.0f, 0.0f, 1.0f};
        DecodeBlock(setup.view.format, PixelAddress(setup, x, y, i), &texel);
        out->r[i] = texel.r;
        out->g[i] = texel.g;
        out->b[i] = texel.b;
        out->a[i] = texel.a;
    }
}

void StoreCodec(const ColorTargetSetup& setup, unsigned x, unsigned y, QuadMask live, const QuadColor& color) {
    const DWORD mask = setup.writeMask;
    const bool partial = (mask & 0xFu) != 0xFu;
    for (unsigned i = 0; i < kQuadPixels; ++i) {
        if (!((live >> i) & 1u)) continue;
        uint8_t* p = PixelAddress(setup, x, y, i);
        Float4 texel{color.r[i], color.g[i], color.b[i], color.a[i]};
        if (partial) {
            // Channels outside the mask keep what memory holds: decode,
            // replace the written channels, encode (exact for every value
            // a format stores).
            Float4 old{0.0f, 0.0f, 0.0f, 1.0f};
            DecodeBlock(setup.view.format, p, &old);
            if (!(mask & D3DCOLORWRITEENABLE_RED)) texel.r = old.r;
            if (!(mask & D3DCOLORWRITEENABLE_GREEN)) texel.g = old.g;
            if (!(mask & D3DCOLORWRITEENABLE_BLUE)) texel.b = old.b;
            if (!(mask & D3DCOLORWRITEENABLE_ALPHA)) texel.a = old.a;
        }
        EncodeBlock(setup.view.format, &texel, p);
    }
}

}  // namespace

bool IsColorTargetFormat(D3DFORMAT format) {
    const FormatInfo* info = FindFormat(format);
    if (!info || info->kind != FormatKind::Color || info->palettized) return false;
    if (info->blockWidth != 1 || info->blockHeight != 1 || info->bytesPerBlock == 0) return false;
    return CanDecodeTexels(format) && CanEncodeTexels(format);
}

bool MakeColorTargetSetup(const ColorTargetView& view, DWORD colorWriteEnable, bool srgbWrite,
                          ColorTargetSetup* setup) {
    *setup = ColorTargetSetup{};
    if (!IsColorTargetFormat(view.format)) return false;
    const FormatInfo* info = FindFormat(view.format);
    setup->view = view;
    setup->bytesPerPixel = info->bytesPerBlock;
    setup->isFloat = info->numeric == FormatNumeric::Float;
    setup->writeMask = colorWriteEnable & 0xFu;
    setup->srgb = srgbWrite;
    if (view.format == D3DFMT_A8R8G8B8) setup->path = ColorTargetPath::Argb8888;
    else if (view.format == D3DFMT_X8R8G8B8) setup->path = ColorTargetPath::Xrgb8888;
    else setup->path = ColorTargetPath::Codec;
    return true;
}

void LoadColorQuad(const ColorTargetSetup& setup, unsigned x, unsigned y, QuadMask live, QuadColor* out) {
    switch (setup.path) {
        case ColorTargetPath::Argb8888: LoadArgb<true>(setup, x, y, live, out); break;
        case ColorTargetPath::Xrgb8888: LoadArgb<false>(setup, x, y, live, out); break;
        case ColorTargetPath::Codec: LoadCodec(setup, x, y, live, out); break;
    }
    if (setup.srgb) {
        for (unsigned i = 0; i < kQuadPixels; ++i) {
            if (!((live >> i) & 1u)) continue;
            out->r[i] = SrgbToLinear(out->r[i]);
            out->g[i] = SrgbToLinear(out->g[i]);
            out->b[i] = SrgbToLinear(out->b[i]);
        }
    }
}

void StoreColorQuad(const ColorTargetSetup& setup, unsigned x, unsigned y, QuadMask live, const QuadColor& color) {
    if (!live || (setup.writeMask & 0xFu) == 0) return;
    const QuadColor* source = &color;
    QuadColor encoded;
    if (setup.srgb) {
        encoded = color;
        for (unsigned i = 0; i < kQuadPixels; ++i) {
            encoded.r[i] = LinearToSrgb(color.r[i]);
            encoded.g[i] = LinearToSrgb(color.g[i]);
            encoded.b[i] = LinearToSrgb(color.b[i]);
        }
        source = &encoded;
    }
    switch (setup.path) {
        case ColorTargetPath::Argb8888: StoreArgb<true>(setup, x, y, live, *source); break;
        case ColorTargetPath::Xrgb8888: StoreArgb<false>(setup, x, y, live, *source); break;
        case ColorTargetPath::Codec: StoreCodec(setup, x, y, live, *source); break;
    }
}

void BlendSourceAlphaOverQuad(const ColorTargetSetup& setup, unsigned x, unsigned y, QuadMask live,
                              const QuadColor& source) {
    if (!live) return;
    if (setup.path == ColorTargetPath::Argb8888) BlendSourceAlphaOverArgb<true>(setup, x, y, live, source);
    else BlendSourceAlphaOverArgb<false>(setup, x, y, live, source);
}

void WriteSourceQuad(const ColorTargetSetup& setup, unsigned x, unsigned y, QuadMask live, const QuadColor& source) {
    if (!live) return;
#if defined(__SSE2__)
    const __m128 r = SaturateLanes(_mm_loadu_ps(source.r)), g = SaturateLanes(_mm_loadu_ps(source.g));
    const __m128 b = SaturateLanes(_mm_loadu_ps(source.b)), a = SaturateLanes(_mm_loadu_ps(source.a));
    const __m128i packed = setup.path == ColorTargetPath::Argb8888 ? PackSaturatedArgb<true>(r, g, b, a)
                                                                   : PackSaturatedArgb<false>(r, g, b, a);
    StoreArgbQuad(setup, x, y, live, packed);
#else
    QuadColor s = source;
    SaturateFour(s.r);
    SaturateFour(s.g);
    SaturateFour(s.b);
    SaturateFour(s.a);
    StoreColorQuad(setup, x, y, live, s);
#endif
}

}  // namespace soft9
