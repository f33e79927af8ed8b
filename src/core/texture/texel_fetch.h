// Internal to sample_quad.cpp: reading one texel (already addressed, inside
// its level) as Float4, per format family. A fetcher lives for one level
// pass over a quad, so the decoded-block path can keep the last block.
#pragma once

#include "core/format/texel_codec.h"
#include "core/texture/sampler_setup.h"
#include "core/texture/srgb.h"

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace soft9 {
namespace texel_fetch {

inline uint32_t Load32(const uint8_t* p) {
    uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

// D3DFMT_A8R8G8B8: a little-endian DWORD 0xAARRGGBB (bytes B, G, R, A).
struct A8R8G8B8 {
    const float* color;
    const float* alpha;
    explicit A8R8G8B8(const SamplerSetup& s) : color(s.colorTable), alpha(s.alphaTable) {}
    Float4 Load(const uint8_t* base, size_t rowPitch, size_t slicePitch, int x, int y, int z) {
        const uint32_t p = Load32(base + size_t(z) * slicePitch + size_t(y) * rowPitch + size_t(x) * 4);
        return {color[(p >> 16) & 0xff], color[(p >> 8) & 0xff], color[p & 0xff], alpha[p >> 24]};
    }
};

// D3DFMT_X8R8G8B8: the X byte reads as alpha 1 (texel_codec.h).
struct X8R8G8B8 {
    const float* color;
    explicit X8R8G8B8(const SamplerSetup& s) : color(s.colorTable) {}
    Float4 Load(const uint8_t* base, size_t rowPitch, size_t slicePitch, int x, int y, int z) {
        const uint32_t p = Load32(base + size_t(z) * slicePitch + size_t(y) * rowPitch + size_t(x) * 4);
        return {color[(p >> 16) & 0xff], color[(p >> 8) & 0xff], color[p & 0xff], 1.0f};
    }
};

// A decoded shadow's Float4 texels (decoded_shadow.h; the layout of
// D3DFMT_A32B32G32R32F), sRGB-decoded here as Decoded does after DecodeBlock.
struct Float4Texels {
    bool srgb;
    explicit Float4Texels(const SamplerSetup& s) : srgb(s.srgb) {}
    Float4 Load(const uint8_t* base, size_t rowPitch, size_t slicePitch, int x, int y, int z) {
        Float4 t;
        std::memcpy(&t, base + size_t(z) * slicePitch + size_t(y) * rowPitch + size_t(x) * sizeof(Float4), sizeof t);
        if (srgb) {
            t.r = SrgbToLinear(t.r);
            t.g = SrgbToLinear(t.g);
            t.b = SrgbToLinear(t.b);
        }
        return t;
    }
};

// Every other format: DecodeBlock on the texel's block (one texel, a 4x4
// DXT block or a 2x1 YUV macro-pixel), the last block kept.
struct Decoded {
    D3DFORMAT format;
    const PALETTEENTRY* palette;
    unsigned bw, bh, bytes;
    bool srgb;
    const uint8_t* cached = nullptr;
    Float4 block[16];

    explicit Decoded(const SamplerSetup& s)
        : format(s.texture->format),
          palette(s.texture->palette),
          bw(s.blockWidth),
          bh(s.blockHeight),
          bytes(s.bytesPerBlock),
          srgb(s.srgb) {}

    Float4 Load(const uint8_t* base, size_t rowPitch, size_t slicePitch, int x, int y, int z) {
        const unsigned ux = unsigned(x), uy = unsigned(y);
        const uint8_t* p = base + size_t(z) * slicePitch + size_t(uy / bh) * rowPitch + size_t(ux / bw) * bytes;
        if (p != cached) {
            if (!DecodeBlock(format, p, block, palette)) {
                for (Float4& t : block) t = {0, 0, 0, 1};
            }
            if (srgb) {
                for (unsigned i = 0; i < bw * bh; ++i) {
                    block[i].r = SrgbToLinear(block[i].r);
                    block[i].g = SrgbToLinear(block[i].g);
                    block[i].b = SrgbToLinear(block[i].b);
                }
            }
            cached = p;
        }
        return block[(uy % bh) * bw + ux % bw];
    }
};

}  // namespace texel_fetch
}  // namespace soft9
