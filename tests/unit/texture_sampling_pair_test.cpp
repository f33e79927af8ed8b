// The batch entry's one-level bilinear case (SampleQuadsChannels with
// MINFILTER = MAGFILTER = LINEAR and MIPFILTER NONE on A8R8G8B8 /
// X8R8G8B8, which the AVX2 form samples two quads per register and, where
// every lane's two taps of a row are adjacent, with one 8-byte read per
// row): each lane against the bilinear filter computed here from its
// definition, spec partD D20 [INTERPRET] (Tx = u * W - 0.5, x0 = floor(Tx),
// a = Tx - x0, the taps through the address mode: D19 / partD line 56's
// WRAP, CLAMP to [0, W - 1]) and D12's nested lerps x + f * (y - x) (first
// along x, then along y), on the level MAXMIPLEVEL names (D22 [INTERPRET]:
// MIPFILTER NONE uses level 0 or MAXMIPLEVEL whatever the LOD, so
// MIPMAPLODBIAS and the quad's footprint cannot matter). Coordinates are
// multiples of 1/64 on sizes up to 8, so Tx and a are exact.
#include "texture_sampling_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

namespace soft9 {
namespace {

using namespace sampling_test;

constexpr float kUnwritten = 12345.0f;

D3DCOLOR TexelColor(unsigned level, unsigned x, unsigned y) {
    // Distinct channels per texel and level, alpha varying (not opaque).
    const uint32_t h = (level * 131u + x * 37u + y * 91u) * 2654435761u;
    return (h & 0x00ffffffu) | (((h >> 24) | 0x10u) << 24);
}

struct Level {
    unsigned width, height;
};

// The definition's value of channel c (0 r, 1 g, 2 b, 3 a) at (u, v).
float Bilinear(const Level& lv, unsigned level, DWORD modeU, DWORD modeV, bool opaque, float u, float v, int c) {
    const auto axis = [](DWORD mode, float coord, unsigned n, int* i0, int* i1, float* frac) {
        const float t = coord * float(n) - 0.5f;
        const float f = std::floor(t);
        *frac = t - f;
        const int i = int(f);
        const auto address = [&](int k) {
            if (mode == D3DTADDRESS_CLAMP) return k < 0 ? 0 : (k > int(n) - 1 ? int(n) - 1 : k);
            return ((k % int(n)) + int(n)) % int(n);  // WRAP
        };
        *i0 = address(i);
        *i1 = address(i + 1);
    };
    int x0, x1, y0, y1;
    float a, b;
    axis(modeU, u, lv.width, &x0, &x1, &a);
    axis(modeV, v, lv.height, &y0, &y1, &b);
    const auto texel = [&](int x, int y) {
        const D3DCOLOR color = TexelColor(level, unsigned(x), unsigned(y));
        const unsigned shift[4] = {16, 8, 0, 24};
        if (c == 3 && opaque) return 1.0f;
        return float((color >> shift[c]) & 0xff) / 255.0f;
    };
    const auto lerp = [](float x, float y, float f) { return x + f * (y - x); };
    return lerp(lerp(texel(x0, y0), texel(x1, y0), a), lerp(texel(x0, y1), texel(x1, y1), a), b);
}

struct Case {
    const char* what;
    unsigned quadCount;
    uint32_t quadMask;
};

void CheckOneLevelBilinear(D3DFORMAT format, unsigned width, unsigned height, DWORD modeU, DWORD modeV,
                           DWORD maxMipLevel) {
    const unsigned levels = 3;
    TestTexture t(format, TextureType::Texture2D, width, height, 1, levels, 4);
    Level sizes[levels];
    for (unsigned level = 0, w = width, h = height; level < levels; ++level) {
        sizes[level] = {w, h};
        for (unsigned y = 0; y < h; ++y)
            for (unsigned x = 0; x < w; ++x) t.SetArgb(0, level, x, y, 0, TexelColor(level, x, y));
        w = w > 1 ? w / 2 : 1, h = h > 1 ? h / 2 : 1;
    }
    SamplerStates states;
    states.magFilter = states.minFilter = D3DTEXF_LINEAR;
    states.mipFilter = D3DTEXF_NONE;
    states.addressU = modeU, states.addressV = modeV;
    states.maxMipLevel = maxMipLevel;
    const float bias = 3.25f;  // cannot matter with MIPFILTER NONE and MIN = MAG
    std::memcpy(&states.mipMapLodBias, &bias, 4);
    const SamplerSetup s = MakeSampler(t.view(), states);
    ASSERT_TRUE(s.valid);
    EXPECT_TRUE(s.oneLevelBilinear);
    const unsigned level = maxMipLevel < levels ? maxMipLevel : levels - 1;
    const bool opaque = format == D3DFMT_X8R8G8B8;

    // Quads 0 and 1: inside the texture, a large footprint (x1 = x0 + 1 in
    // every lane); quads 2 and 3: lanes on both sides of the edges (taps
    // that wrap or clamp), and coordinates beyond [0, 1].
    float u[16], v[16];
    for (unsigned l = 0; l < 4; ++l) {
        const float dx = float(l & 1), dy = float(l >> 1);
        u[l] = 0.203125f + dx * 0.5f, v[l] = 0.265625f + dy * 0.25f;
        u[4 + l] = 0.390625f + dx * 0.015625f, v[4 + l] = 0.609375f + dy * 0.015625f;
        u[8 + l] = 0.984375f + dx * 0.03125f, v[8 + l] = -0.015625f + dy * 0.046875f;
        u[12 + l] = -1.25f + dx * 3.53125f, v[12 + l] = 1.96875f + dy * 0.0625f;
    }
    const Case cases[] = {{"all four", 4, 0xF}, {"pairs of one quad", 4, 0x9}, {"the second of a pair", 4, 0x2},
                          {"three quads", 3, 0x7}, {"one quad", 1, 0x1}};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        SampleBatchLanes lanes;
        lanes.u = u, lanes.v = v;
        // The shader's lane registers (quad stride 4) and StageColors per
        // quad (quad stride 16), each with a margin after the last quad.
        for (const unsigned quadStride : {4u, 16u}) {
            const unsigned channelStride = quadStride == 4 ? 16u : 4u;
            float out[4 * 16 + 8];
            for (float& x : out) x = kUnwritten;
            lanes.out = out;
            lanes.channelStride = channelStride;
            lanes.quadStride = quadStride;
            SampleQuadsChannels(s, c.quadCount, c.quadMask, LodInput::Implicit, lanes);
            for (unsigned q = 0; q < 4; ++q) {
                for (unsigned ch = 0; ch < 4; ++ch) {
                    for (unsigned l = 0; l < 4; ++l) {
                        const float got = out[q * quadStride + ch * channelStride + l];
                        if (q >= c.quadCount) {
                            EXPECT_EQ(FloatBits(got), FloatBits(kUnwritten)) << "quad " << q << " written";
                        } else if (!((c.quadMask >> q) & 1)) {
                            EXPECT_EQ(FloatBits(got), FloatBits(ch == 3 ? 1.0f : 0.0f)) << "quad " << q;
                        } else {
                            const unsigned k = 4 * q + l;
                            const float want = Bilinear(sizes[level], level, modeU, modeV, opaque, u[k], v[k], int(ch));
                            EXPECT_EQ(FloatBits(got), FloatBits(want))
                                << "quad " << q << " lane " << l << " channel " << ch << " (u, v) = (" << u[k]
                                << ", " << v[k] << "): got " << got << " want " << want;
                        }
                    }
                }
            }
            for (unsigned i = 4 * 16; i < 4 * 16 + 8; ++i) EXPECT_EQ(FloatBits(out[i]), FloatBits(kUnwritten));
        }
    }
}

TEST(TextureSamplingPair, OneLevelBilinearIsTheDefinitionsFilter) {
    UnderEveryForm([] {
        for (D3DFORMAT format : {D3DFMT_A8R8G8B8, D3DFMT_X8R8G8B8}) {
            for (DWORD mu : {D3DTADDRESS_WRAP, D3DTADDRESS_CLAMP}) {
                for (DWORD mv : {D3DTADDRESS_WRAP, D3DTADDRESS_CLAMP}) {
                    for (DWORD maxMip : {0u, 1u, 7u}) {
                        SCOPED_TRACE(::testing::Message() << "format " << format << " modes " << mu << "/" << mv
                                                          << " MAXMIPLEVEL " << maxMip);
                        CheckOneLevelBilinear(format, 8, 8, mu, mv, maxMip);
                        CheckOneLevelBilinear(format, 5, 6, mu, mv, maxMip);  // sizes not powers of two
                    }
                }
            }
        }
    });
}

// The setup takes the one-level case exactly where the LOD cannot change
// the result and the format and modes are the pass's.
TEST(TextureSamplingPair, OneLevelBilinearOnlyWhereTheLodCannotMatter) {
    TestTexture t(D3DFMT_A8R8G8B8, TextureType::Texture2D, 8, 8, 1, 4, 4);
    const auto decide = [&](void (*change)(SamplerStates*)) {
        SamplerStates states;
        states.magFilter = states.minFilter = D3DTEXF_LINEAR;
        states.mipFilter = D3DTEXF_NONE;
        change(&states);
        return MakeSampler(t.view(), states).oneLevelBilinear;
    };
    EXPECT_TRUE(decide([](SamplerStates*) {}));
    EXPECT_TRUE(decide([](SamplerStates* s) { s->addressU = D3DTADDRESS_CLAMP; }));
    EXPECT_TRUE(decide([](SamplerStates* s) { s->maxMipLevel = 2; }));
    EXPECT_FALSE(decide([](SamplerStates* s) { s->mipFilter = D3DTEXF_POINT; }));
    EXPECT_FALSE(decide([](SamplerStates* s) { s->mipFilter = D3DTEXF_LINEAR; }));
    EXPECT_FALSE(decide([](SamplerStates* s) { s->minFilter = D3DTEXF_POINT; }));
    EXPECT_FALSE(decide([](SamplerStates* s) { s->magFilter = s->minFilter = D3DTEXF_POINT; }));
    EXPECT_FALSE(decide([](SamplerStates* s) { s->addressV = D3DTADDRESS_MIRROR; }));
    EXPECT_FALSE(decide([](SamplerStates* s) { s->addressU = D3DTADDRESS_BORDER; }));
    EXPECT_FALSE(decide([](SamplerStates* s) { s->srgbTexture = 1; }));
    EXPECT_FALSE(decide([](SamplerStates* s) {
        s->minFilter = D3DTEXF_ANISOTROPIC;
        s->maxAnisotropy = 4;
    }));
    TestTexture volume(D3DFMT_A8R8G8B8, TextureType::Volume, 4, 4, 4, 1, 4);
    SamplerStates states;
    states.magFilter = states.minFilter = D3DTEXF_LINEAR;
    EXPECT_FALSE(MakeSampler(volume.view(), states).oneLevelBilinear);
}

}  // namespace
}  // namespace soft9
