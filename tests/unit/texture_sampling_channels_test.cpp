// The quad-uniform 2-D sampling paths (sample_quad.cpp's uniform plan and
// sample_soa.h's channel-split bilinear pass) and the channel-split entry
// points (SampleQuad*Channels), bit for bit against bilinear / trilinear
// filtering written out here from its definition (sample_quad.h,
// address_modes.h), for every address mode the pass specializes (WRAP on
// power-of-two and other sizes, CLAMP, and MIRROR / MIRRORONCE through the
// per-lane addressing), NaN, infinite and huge coordinates, MIPFILTER NONE
// / POINT / LINEAR, MAXMIPLEVEL, MIPMAPLODBIAS, texldb's bias and texldl's
// LOD (uniform over the quad or not), A8R8G8B8 and X8R8G8B8.
//
// The definition: a coordinate c is reduced per mode (WRAP c - floor(c),
// MIRROR c - 2 floor(c / 2), MIRRORONCE |c|, each clamped to [0, 1] / [0,
// 2] / [0, 2] with NaN -> 0; CLAMP c clamped to [-1, 2] with NaN -> -1);
// T = reduced * n - 0.5, i0 = floor(T), f = T - i0 on i0 + 1; the indices
// addressed (WRAP i mod n, MIRROR m = i mod 2n, m < n ? m : 2n - 1 - m,
// MIRRORONCE i < 0 ? -1 - i : i then at most n - 1, CLAMP clamp(i, 0, n -
// 1)); an 8-bit channel reads v / 255 (X8R8G8B8's alpha 1); rows lerp x +
// f (y - x) first, then the rows; lambda = 0.5 log2(max(|dx|^2, |dy|^2))
// of the texel-space derivatives (lane 1 - lane 0, lane 2 - lane 0) +
// MIPMAPLODBIAS (+ texldb's bias), or texldl's LOD + MIPMAPLODBIAS;
// lambda <= 0 (or NaN) reads level MAXMIPLEVEL, otherwise lambda clamped
// to [MAXMIPLEVEL, levels - 1]: POINT level floor(lambda + 0.5), LINEAR
// floor(lambda) and the next blended by frac(lambda).
#include "texture_sampling_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace soft9 {
namespace {

using namespace sampling_test;

constexpr float kInf = std::numeric_limits<float>::infinity();
const float kNaN = std::numeric_limits<float>::quiet_NaN();

float Clamp(float c, float lo, float hi) {
    c = c >= lo ? c : lo;  // NaN -> lo
    return c <= hi ? c : hi;
}

struct Definition {
    TestTexture* texture;
    bool opaque;
    DWORD mode[2];
    unsigned width[8], height[8];
    unsigned levels;

    static float Reduce(float c, DWORD mode) {
        switch (mode) {
            case D3DTADDRESS_WRAP: return Clamp(c - std::floor(c), 0.0f, 1.0f);
            case D3DTADDRESS_MIRROR: return Clamp(c - 2.0f * std::floor(c * 0.5f), 0.0f, 2.0f);
            case D3DTADDRESS_MIRRORONCE: return Clamp(std::fabs(c), 0.0f, 2.0f);
            default: return Clamp(c, -1.0f, 2.0f);
        }
    }
    static int Address(int i, int n, DWORD mode) {
        switch (mode) {
            case D3DTADDRESS_WRAP: return ((i % n) + n) % n;
            case D3DTADDRESS_MIRROR: {
                const int m = ((i % (2 * n)) + 2 * n) % (2 * n);
                return m < n ? m : 2 * n - 1 - m;
            }
            case D3DTADDRESS_MIRRORONCE: return std::min(i < 0 ? -1 - i : i, n - 1);
            default: return std::min(std::max(i, 0), n - 1);
        }
    }
    Float4 Texel(unsigned level, int x, int y) const {
        D3DCOLOR c;
        std::memcpy(&c, texture->Block(0, level, unsigned(x), unsigned(y), 0, 4), 4);
        const auto unorm = [](unsigned byte) { return float(byte) / 255.0f; };
        return {unorm((c >> 16) & 0xff), unorm((c >> 8) & 0xff), unorm(c & 0xff), opaque ? 1.0f : unorm(c >> 24)};
    }
    static Float4 Lerp(const Float4& x, const Float4& y, float f) {
        return {x.r + f * (y.r - x.r), x.g + f * (y.g - x.g), x.b + f * (y.b - x.b), x.a + f * (y.a - x.a)};
    }
    Float4 Bilinear(unsigned level, float u, float v) const {
        const int n[2] = {int(width[level]), int(height[level])};
        const float c[2] = {u, v};
        int i0[2], i1[2];
        float f[2];
        for (int a = 0; a < 2; ++a) {
            const float t = Reduce(c[a], mode[a]) * float(n[a]) - 0.5f;
            const float fl = std::floor(t);
            f[a] = t - fl;
            i0[a] = Address(int(fl), n[a], mode[a]);
            i1[a] = Address(int(fl) + 1, n[a], mode[a]);
        }
        const Float4 row0 = Lerp(Texel(level, i0[0], i0[1]), Texel(level, i1[0], i0[1]), f[0]);
        const Float4 row1 = Lerp(Texel(level, i0[0], i1[1]), Texel(level, i1[0], i1[1]), f[0]);
        return Lerp(row0, row1, f[1]);
    }
    // The filtered texel at (u, v) for lambda under MIPFILTER mip.
    Float4 Filtered(float u, float v, float lambda, DWORD mip, unsigned maxMipLevel) const {
        const unsigned first = std::min(maxMipLevel, levels - 1), last = levels - 1;
        if (!(lambda > 0.0f) || mip == D3DTEXF_NONE) return Bilinear(first, u, v);
        const float lc = Clamp(lambda, float(first), float(last));
        if (mip == D3DTEXF_POINT) return Bilinear(std::min(unsigned(lc + 0.5f), last), u, v);
        const unsigned l0 = unsigned(lc), l1 = std::min(l0 + 1, last);
        const float frac = l1 == l0 ? 0.0f : lc - float(l0);
        const Float4 a = Bilinear(l0, u, v);
        return frac > 0.0f ? Lerp(a, Bilinear(l1, u, v), frac) : a;
    }
};

::testing::AssertionResult SameBits(const Float4& got, const Float4& want) {
    const float g[4] = {got.r, got.g, got.b, got.a}, w[4] = {want.r, want.g, want.b, want.a};
    for (int i = 0; i < 4; ++i) {
        if (FloatBits(g[i]) != FloatBits(w[i])) {
            return ::testing::AssertionFailure() << "channel " << i << ": got " << g[i] << " want " << w[i];
        }
    }
    return ::testing::AssertionSuccess();
}

// A coordinate: mostly ordinary values, sometimes a special one.
float SomeCoordinate(Random& random, float range) {
    switch (random.Next() % 24) {
        case 0: return kNaN;
        case 1: return kInf;
        case 2: return -kInf;
        case 3: return 1.0e9f;
        case 4: return -3.0e7f;
        case 5: return -0.0f;
        case 6: return -1.0e-9f;
        case 7: return float(int(random.Next() % 7) - 3);  // an integer
        case 8: return float(int(random.Next() % 64) - 32) / 16.0f;  // a texel edge or centre of small sizes
        default: return random.Coordinate(-range, range);
    }
}

enum class Entry { Implicit, Bias, Lod };

// Samples one quad through the Float4 entry and the channel entry (stride
// 16, the shader's lane registers) and checks both against the definition.
void CheckQuad(const SamplerSetup& s, const Definition& def, const SamplerStates& states, Entry entry,
               const float* u, const float* v, const float* extra, const char* what) {
    const float w[4] = {0, 0, 0, 0};
    Float4 out[4];
    float channels[4][16];
    for (auto& row : channels)
        for (float& x : row) x = 12345.0f;
    switch (entry) {
        case Entry::Implicit:
            SampleQuad(s, u, v, w, out);
            SampleQuadChannels(s, u, v, w, &channels[0][4], 16);
            break;
        case Entry::Bias:
            SampleQuadBias(s, u, v, w, extra, out);
            SampleQuadBiasChannels(s, u, v, w, extra, &channels[0][4], 16);
            break;
        case Entry::Lod:
            SampleQuadLod(s, u, v, w, extra, out);
            SampleQuadLodChannels(s, u, v, w, extra, &channels[0][4], 16);
            break;
    }
    float bias = 0.0f;
    std::memcpy(&bias, &states.mipMapLodBias, 4);
    const bool needsLod = states.mipFilter != D3DTEXF_NONE || states.magFilter != states.minFilter;
    float quadLambda = 0.0f;
    {
        const float dux = (u[1] - u[0]) * float(def.width[0]), dvx = (v[1] - v[0]) * float(def.height[0]);
        const float duy = (u[2] - u[0]) * float(def.width[0]), dvy = (v[2] - v[0]) * float(def.height[0]);
        const float x2 = 0.0f + dux * dux + dvx * dvx, y2 = 0.0f + duy * duy + dvy * dvy;
        quadLambda = 0.5f * std::log2(std::max(x2, y2));
    }
    for (int l = 0; l < 4; ++l) {
        float lambda = 1.0f;
        if (needsLod) {
            lambda = entry == Entry::Lod ? extra[l] + bias
                                         : quadLambda + bias + (entry == Entry::Bias ? extra[l] : 0.0f);
        }
        const Float4 want = def.Filtered(u[l], v[l], lambda, states.mipFilter, states.maxMipLevel);
        EXPECT_TRUE(SameBits(out[l], want)) << what << " lane " << l << " at " << u[l] << ", " << v[l] << " lambda "
                                            << lambda;
        const Float4 split = {channels[0][4 + l], channels[1][4 + l], channels[2][4 + l], channels[3][4 + l]};
        EXPECT_TRUE(SameBits(split, want)) << what << " (channels) lane " << l;
    }
    for (int c = 0; c < 4; ++c) {
        for (int l = 0; l < 16; ++l) {
            if (l < 4 || l >= 8) {
                EXPECT_EQ(channels[c][l], 12345.0f) << "wrote outside its lanes";
            }
        }
    }
}

// Bilinear and trilinear quads of every mode pair, size, format and mip
// filter through the quad's own LOD, with quads small and large (level 0
// to the last), as texld and the fixed-function stages sample.
void QuadLodEqualsTheDefinitionBitForBitBody() {
    Random random{2027};
    const DWORD modes[] = {D3DTADDRESS_WRAP, D3DTADDRESS_CLAMP, D3DTADDRESS_MIRROR, D3DTADDRESS_MIRRORONCE};
    const Size sizes[] = {{16, 8, 5}, {5, 3, 3}, {1, 4, 3}, {2, 2, 2}, {12, 7, 4}};
    for (D3DFORMAT format : {D3DFMT_A8R8G8B8, D3DFMT_X8R8G8B8}) {
        for (const Size& size : sizes) {
            TestTexture t(format, TextureType::Texture2D, size.width, size.height, 1, size.levels, 4);
            Definition def{&t, format == D3DFMT_X8R8G8B8, {}, {}, {}, size.levels};
            for (unsigned level = 0, w = size.width, h = size.height; level < size.levels; ++level) {
                def.width[level] = w, def.height[level] = h;
                for (unsigned y = 0; y < h; ++y)
                    for (unsigned x = 0; x < w; ++x) t.SetArgb(0, level, x, y, 0, random.Next());
                w = std::max(w / 2, 1u), h = std::max(h / 2, 1u);
            }
            for (DWORD mu : modes) {
                for (DWORD mv : modes) {
                    for (DWORD mip : {D3DTEXF_NONE, D3DTEXF_POINT, D3DTEXF_LINEAR}) {
                        SamplerStates states;
                        states.magFilter = states.minFilter = D3DTEXF_LINEAR;
                        states.mipFilter = mip;
                        states.addressU = mu, states.addressV = mv;
                        states.maxMipLevel = random.Next() % 4 == 0 ? 1 : 0;
                        const float bias = random.Next() % 3 == 0 ? random.Coordinate(-1.0f, 1.0f) : 0.0f;
                        std::memcpy(&states.mipMapLodBias, &bias, 4);
                        const SamplerSetup s = MakeSampler(t.view(), states);
                        def.mode[0] = mu, def.mode[1] = mv;
                        for (int trial = 0; trial < 40; ++trial) {
                            float u[4], v[4];
                            if (trial % 4 == 0) {
                                for (int l = 0; l < 4; ++l) {
                                    u[l] = SomeCoordinate(random, 3.0f);
                                    v[l] = SomeCoordinate(random, 3.0f);
                                }
                            } else {
                                // A quad with a footprint of about 2^-2 to 2^4 texels.
                                const float u0 = SomeCoordinate(random, 3.0f), v0 = random.Coordinate(-3.0f, 3.0f);
                                const float d = std::exp2(random.Coordinate(-2.0f, 4.0f)) / float(size.width);
                                const float e = d * random.Coordinate(0.2f, 1.5f);
                                for (int l = 0; l < 4; ++l) {
                                    u[l] = u0 + float(l & 1) * d;
                                    v[l] = v0 + float(l >> 1) * e;
                                }
                            }
                            CheckQuad(s, def, states, Entry::Implicit, u, v, nullptr, "texld");
                        }
                    }
                }
            }
        }
    }
}
TEST(TextureSamplingChannels, QuadLodEqualsTheDefinitionBitForBit) { UnderEveryForm(&QuadLodEqualsTheDefinitionBitForBitBody); }

// texldb and texldl: the same bias / LOD in all four lanes takes the
// quad-uniform path, different ones the per-lane path; both match the
// definition lane by lane.
void BiasAndLodEqualTheDefinitionBitForBitBody() {
    Random random{31337};
    TestTexture t(D3DFMT_A8R8G8B8, TextureType::Texture2D, 16, 16, 1, 5, 4);
    Definition def{&t, false, {D3DTADDRESS_WRAP, D3DTADDRESS_CLAMP}, {}, {}, 5};
    for (unsigned level = 0, n = 16; level < 5; ++level, n /= 2) {
        def.width[level] = def.height[level] = n;
        for (unsigned y = 0; y < n; ++y)
            for (unsigned x = 0; x < n; ++x) t.SetArgb(0, level, x, y, 0, random.Next());
    }
    for (DWORD mip : {D3DTEXF_POINT, D3DTEXF_LINEAR}) {
        SamplerStates states;
        states.magFilter = states.minFilter = D3DTEXF_LINEAR;
        states.mipFilter = mip;
        states.addressU = D3DTADDRESS_WRAP, states.addressV = D3DTADDRESS_CLAMP;
        const SamplerSetup s = MakeSampler(t.view(), states);
        for (int trial = 0; trial < 400; ++trial) {
            float u[4], v[4], extra[4];
            const float u0 = random.Coordinate(-2.0f, 2.0f), v0 = random.Coordinate(-2.0f, 2.0f);
            const float d = random.Coordinate(0.01f, 0.5f);
            for (int l = 0; l < 4; ++l) {
                u[l] = u0 + float(l & 1) * d;
                v[l] = v0 + float(l >> 1) * d;
            }
            const float common = trial % 17 == 0 ? kNaN : random.Coordinate(-2.0f, 5.0f);
            for (int l = 0; l < 4; ++l) extra[l] = trial % 3 == 0 ? random.Coordinate(-2.0f, 5.0f) : common;
            CheckQuad(s, def, states, trial % 2 ? Entry::Bias : Entry::Lod, u, v, extra, "texldb/texldl");
        }
    }
}
TEST(TextureSamplingChannels, BiasAndLodEqualTheDefinitionBitForBit) { UnderEveryForm(&BiasAndLodEqualTheDefinitionBitForBitBody); }

// A CLAMP axis of 16384 texels (beyond the 16-bit index clamp, which
// covers up to 16383) and a WRAP axis of 1: both forms of the index step.
void WideClampAndSingleTexelWrapBody() {
    Random random{5};
    TestTexture t(D3DFMT_A8R8G8B8, TextureType::Texture2D, 16384, 1, 1, 1, 4);
    for (unsigned x = 0; x < 16384; ++x) t.SetArgb(0, 0, x, 0, 0, random.Next());
    Definition def{&t, false, {D3DTADDRESS_CLAMP, D3DTADDRESS_WRAP}, {16384}, {1}, 1};
    SamplerStates states;
    states.magFilter = states.minFilter = D3DTEXF_LINEAR;
    states.addressU = D3DTADDRESS_CLAMP;
    const SamplerSetup s = MakeSampler(t.view(), states);
    for (int trial = 0; trial < 300; ++trial) {
        float u[4], v[4];
        for (int l = 0; l < 4; ++l) {
            u[l] = SomeCoordinate(random, 2.5f);
            v[l] = SomeCoordinate(random, 2.5f);
        }
        CheckQuad(s, def, states, Entry::Implicit, u, v, nullptr, "16384 x 1");
    }
}
TEST(TextureSamplingChannels, WideClampAndSingleTexelWrap) { UnderEveryForm(&WideClampAndSingleTexelWrapBody); }

// Every other sampler state (POINT, BORDER, anisotropy, sRGB, cube and
// volume textures, the decoded Float4 texels of R5G6B5): the channel entry
// gives the Float4 entry's bits (those paths are checked against their
// definitions in texture_sampling_test and texture_sampling_types_test).
void ChannelEntryMatchesTheFloat4EntryEverywhereBody() {
    Random random{8};
    struct Case {
        D3DFORMAT format;
        TextureType type;
        unsigned blockBytes;
    };
    const Case cases[] = {{D3DFMT_A8R8G8B8, TextureType::Texture2D, 4}, {D3DFMT_X8R8G8B8, TextureType::Volume, 4},
                          {D3DFMT_A8R8G8B8, TextureType::Cube, 4},      {D3DFMT_R5G6B5, TextureType::Texture2D, 2},
                          {D3DFMT_A8L8, TextureType::Texture2D, 2}};
    for (const Case& c : cases) {
        const unsigned depth = c.type == TextureType::Volume ? 4 : 1;
        TestTexture t(c.format, c.type, 8, 8, depth, 3, c.blockBytes);
        const unsigned faces = c.type == TextureType::Cube ? 6 : 1;
        for (unsigned f = 0; f < faces; ++f) {
            for (unsigned level = 0; level < 3; ++level) {
                const TextureLevelView& lv = t.view().levels[f][level];
                for (size_t i = 0; i < lv.slicePitch * lv.depth; ++i) const_cast<uint8_t*>(lv.data)[i] = uint8_t(random.Next());
            }
        }
        for (int trial = 0; trial < 300; ++trial) {
            SamplerStates states;
            const DWORD filters[] = {D3DTEXF_POINT, D3DTEXF_LINEAR, D3DTEXF_ANISOTROPIC};
            states.magFilter = filters[random.Next() % 2];
            states.minFilter = filters[random.Next() % 3];
            states.mipFilter = random.Next() % 3;
            states.addressU = 1 + random.Next() % 5;
            states.addressV = 1 + random.Next() % 5;
            states.addressW = 1 + random.Next() % 5;
            states.borderColor = random.Next();
            states.maxAnisotropy = 1 + random.Next() % 4;
            states.srgbTexture = random.Next() % 4 == 0;
            const SamplerSetup s = MakeSampler(t.view(), states);
            float u[4], v[4], w[4], extra[4];
            for (int l = 0; l < 4; ++l) {
                u[l] = SomeCoordinate(random, 2.0f);
                v[l] = SomeCoordinate(random, 2.0f);
                w[l] = SomeCoordinate(random, 2.0f);
                extra[l] = random.Coordinate(-1.0f, 3.0f);
            }
            Float4 want[4];
            float got[4][4];
            const int entry = trial % 3;
            if (entry == 0) {
                SampleQuad(s, u, v, w, want);
                SampleQuadChannels(s, u, v, w, &got[0][0], 4);
            } else if (entry == 1) {
                SampleQuadBias(s, u, v, w, extra, want);
                SampleQuadBiasChannels(s, u, v, w, extra, &got[0][0], 4);
            } else {
                SampleQuadLod(s, u, v, w, extra, want);
                SampleQuadLodChannels(s, u, v, w, extra, &got[0][0], 4);
            }
            for (int l = 0; l < 4; ++l) {
                EXPECT_TRUE(SameBits({got[0][l], got[1][l], got[2][l], got[3][l]}, want[l]))
                    << "format " << c.format << " trial " << trial << " lane " << l;
            }
        }
    }
}
TEST(TextureSamplingChannels, ChannelEntryMatchesTheFloat4EntryEverywhere) { UnderEveryForm(&ChannelEntryMatchesTheFloat4EntryEverywhereBody); }

// A sampler without a texture reads (0, 0, 0, 1) in the channel form too.
TEST(TextureSamplingChannels, InvalidSamplerGivesOpaqueBlack) {
    const SamplerSetup s;
    const float u[4] = {0, 0, 0, 0};
    float out[4][4];
    SampleQuadChannels(s, u, u, u, &out[0][0], 4);
    for (int l = 0; l < 4; ++l) {
        EXPECT_TRUE(SameBits({out[0][l], out[1][l], out[2][l], out[3][l]}, {0, 0, 0, 1}));
    }
}

}  // namespace
}  // namespace soft9
