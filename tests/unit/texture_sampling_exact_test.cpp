// Bit-exact bilinear and trilinear sampling of 2-D textures (the SSE2 level
// pass and mip blend of sample_quad.cpp, and the decoded shadow of
// decoded_shadow.h): every result is compared bit for bit with the filter
// written out here from its definition (sample_quad.h, address_modes.h):
// T = reduce(u) * n - 0.5 with reduce = frac for WRAP and clamp to [-1, 2]
// for CLAMP, i0 = floor(T), weight f = T - i0 on i0 + 1, the taps addressed
// by the mode, an 8-bit UNORM channel read as v / 255 (sRGB-decoded with
// SRGBTEXTURE), rows blended first as x + f (y - x), then the rows, then the
// two mip levels by frac(lambda).
#include "texture_sampling_test_support.h"

#include "core/format/srgb_transfer.h"
#include "core/texture/decoded_shadow.h"
#include "core/texture/srgb.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace soft9 {
namespace {

using namespace sampling_test;

TEST(TextureSamplingExact, UnormByteIsTheCorrectlyRoundedQuotient) {
    // An 8-bit UNORM channel v reads as v / 255: the float nearest to it,
    // which is what one IEEE division gives.
    const float* table = UnormByteTable();
    for (int i = 0; i < 256; ++i) {
        volatile float v = float(i);
        EXPECT_EQ(FloatBits(table[i]), FloatBits(v / 255.0f)) << i;
        EXPECT_EQ(FloatBits(table[i]), FloatBits(float(double(i) / 255.0))) << i;
    }
}

struct Reference {
    const TestTexture* texture;
    unsigned levelWidth[4], levelHeight[4];
    bool wrap[2];
    bool srgb, opaque;

    float Reduce(float c, bool wrapAxis) const {
        if (wrapAxis) {
            c = c - std::floor(c);
            c = c >= 0.0f ? c : 0.0f;
            return c <= 1.0f ? c : 1.0f;
        }
        c = c >= -1.0f ? c : -1.0f;
        return c <= 2.0f ? c : 2.0f;
    }
    static int Address(int i, int n, bool wrapAxis) {
        if (wrapAxis) i = ((i % n) + n) % n;
        return i < 0 ? 0 : (i >= n ? n - 1 : i);
    }
    float Channel(unsigned byte, bool color) const {
        const float x = float(byte) / 255.0f;
        return color && srgb ? SrgbToLinear(x) : x;
    }
    Float4 Texel(unsigned level, int x, int y) const {
        D3DCOLOR c;
        std::memcpy(&c, const_cast<TestTexture*>(texture)->Block(0, level, unsigned(x), unsigned(y), 0, 4), 4);
        return {Channel((c >> 16) & 0xff, true), Channel((c >> 8) & 0xff, true), Channel(c & 0xff, true),
                opaque ? 1.0f : Channel(c >> 24, false)};
    }
    static Float4 Lerp(const Float4& x, const Float4& y, float f) {
        return {x.r + f * (y.r - x.r), x.g + f * (y.g - x.g), x.b + f * (y.b - x.b), x.a + f * (y.a - x.a)};
    }
    Float4 Bilinear(unsigned level, float u, float v) const {
        const int n[2] = {int(levelWidth[level]), int(levelHeight[level])};
        const float c[2] = {u, v};
        int i0[2], i1[2];
        float f[2];
        for (int a = 0; a < 2; ++a) {
            const float t = Reduce(c[a], wrap[a]) * float(n[a]) - 0.5f;
            const float fl = std::floor(t);
            f[a] = t - fl;
            i0[a] = Address(int(fl), n[a], wrap[a]);
            i1[a] = Address(int(fl) + 1, n[a], wrap[a]);
        }
        const Float4 row0 = Lerp(Texel(level, i0[0], i0[1]), Texel(level, i1[0], i0[1]), f[0]);
        const Float4 row1 = Lerp(Texel(level, i0[0], i1[1]), Texel(level, i1[0], i1[1]), f[0]);
        return Lerp(row0, row1, f[1]);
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

void FillRandom(TestTexture& t, unsigned level, unsigned w, unsigned h, Random& random) {
    for (unsigned y = 0; y < h; ++y)
        for (unsigned x = 0; x < w; ++x) t.SetArgb(0, level, x, y, 0, random.Next());
}

// Bilinear magnification (no mip filter, one level) at random points of a
// 5x3 texture, per lane different, both address modes on each axis, with
// and without sRGB, A8R8G8B8 and X8R8G8B8.
TEST(TextureSamplingExact, BilinearEqualsTheDefinitionBitForBit) {
    Random random{12345};
    for (D3DFORMAT format : {D3DFMT_A8R8G8B8, D3DFMT_X8R8G8B8}) {
        TestTexture t(format, TextureType::Texture2D, 5, 3, 1, 1, 4);
        FillRandom(t, 0, 5, 3, random);
        for (int combo = 0; combo < 8; ++combo) {
            const bool wrapU = combo & 1, wrapV = combo & 2, srgb = combo & 4;
            SamplerStates states;
            states.magFilter = states.minFilter = D3DTEXF_LINEAR;
            states.addressU = wrapU ? D3DTADDRESS_WRAP : D3DTADDRESS_CLAMP;
            states.addressV = wrapV ? D3DTADDRESS_WRAP : D3DTADDRESS_CLAMP;
            states.srgbTexture = srgb;
            const SamplerSetup s = MakeSampler(t.view(), states);
            const Reference ref{&t, {5, 0}, {3, 0}, {wrapU, wrapV}, srgb, format == D3DFMT_X8R8G8B8};
            for (int trial = 0; trial < 200; ++trial) {
                float u[4], v[4], w[4] = {0, 0, 0, 0};
                for (int l = 0; l < 4; ++l) {
                    u[l] = random.Coordinate(-3.0f, 3.0f);
                    v[l] = random.Coordinate(-3.0f, 3.0f);
                }
                Float4 out[4];
                SampleQuad(s, u, v, w, out);
                for (int l = 0; l < 4; ++l) {
                    EXPECT_TRUE(SameBits(out[l], ref.Bilinear(0, u[l], v[l])))
                        << "format " << format << " combo " << combo << " lane " << l << " at " << u[l] << ","
                        << v[l];
                }
            }
        }
    }
}

// Trilinear with an explicit LOD per lane (texldl: lambda = lod): levels
// floor(lambda) and the next, blended by frac(lambda).
TEST(TextureSamplingExact, TrilinearEqualsTheDefinitionBitForBit) {
    Random random{777};
    TestTexture t(D3DFMT_A8R8G8B8, TextureType::Texture2D, 8, 4, 1, 2, 4);
    FillRandom(t, 0, 8, 4, random);
    FillRandom(t, 1, 4, 2, random);
    SamplerStates states;
    states.magFilter = states.minFilter = states.mipFilter = D3DTEXF_LINEAR;
    const SamplerSetup s = MakeSampler(t.view(), states);
    const Reference ref{&t, {8, 4}, {4, 2}, {true, true}, false, false};
    for (int trial = 0; trial < 300; ++trial) {
        float u[4], v[4], w[4] = {0, 0, 0, 0}, lod[4];
        for (int l = 0; l < 4; ++l) {
            u[l] = random.Coordinate(-2.0f, 2.0f);
            v[l] = random.Coordinate(-2.0f, 2.0f);
            lod[l] = random.Coordinate(0.01f, 0.99f);
        }
        Float4 out[4];
        SampleQuadLod(s, u, v, w, lod, out);
        for (int l = 0; l < 4; ++l) {
            const Float4 want = Reference::Lerp(ref.Bilinear(0, u[l], v[l]), ref.Bilinear(1, u[l], v[l]), lod[l]);
            EXPECT_TRUE(SameBits(out[l], want)) << "lane " << l << " lod " << lod[l];
        }
    }
}

// Trilinear with the quad's own LOD (texld and the fixed-function stages):
// lambda = 0.5 log2 of the larger squared texel-space derivative length
// (lane 1 - lane 0 along x, lane 2 - lane 0 along y, times the level-0
// size), the same for all four lanes.
TEST(TextureSamplingExact, TrilinearFromTheQuadFootprintBitForBit) {
    Random random{4242};
    TestTexture t(D3DFMT_A8R8G8B8, TextureType::Texture2D, 8, 8, 1, 4, 4);
    for (unsigned level = 0; level < 4; ++level) FillRandom(t, level, 8 >> level, 8 >> level, random);
    SamplerStates states;
    states.magFilter = states.minFilter = states.mipFilter = D3DTEXF_LINEAR;
    const SamplerSetup s = MakeSampler(t.view(), states);
    const Reference ref{&t, {8, 4, 2, 1}, {8, 4, 2, 1}, {true, true}, false, false};
    for (int trial = 0; trial < 300; ++trial) {
        const float u0 = random.Coordinate(-2.0f, 2.0f), v0 = random.Coordinate(-2.0f, 2.0f);
        const float d = random.Coordinate(0.05f, 0.9f), e = d * random.Coordinate(0.2f, 1.0f);
        float u[4], v[4], w[4] = {0, 0, 0, 0};
        for (int l = 0; l < 4; ++l) {
            u[l] = u0 + float(l & 1) * d;
            v[l] = v0 + float(l >> 1) * e;
        }
        const float dux = (u[1] - u[0]) * 8.0f, dvx = (v[1] - v[0]) * 8.0f;
        const float duy = (u[2] - u[0]) * 8.0f, dvy = (v[2] - v[0]) * 8.0f;
        const float lengthX2 = 0.0f + dux * dux + dvx * dvx, lengthY2 = 0.0f + duy * duy + dvy * dvy;
        const float lambda = 0.5f * std::log2(std::max(lengthX2, lengthY2));
        Float4 out[4];
        SampleQuad(s, u, v, w, out);
        for (int l = 0; l < 4; ++l) {
            Float4 want;
            if (!(lambda > 0.0f)) {
                want = ref.Bilinear(0, u[l], v[l]);
            } else {
                const float lc = std::min(lambda, 3.0f);
                const unsigned l0 = unsigned(lc), l1 = std::min(l0 + 1, 3u);
                want = ref.Bilinear(l0, u[l], v[l]);
                if (l1 != l0 && lc - float(l0) > 0.0f) {
                    want = Reference::Lerp(want, ref.Bilinear(l1, u[l], v[l]), lc - float(l0));
                }
            }
            EXPECT_TRUE(SameBits(out[l], want)) << "lane " << l << " lambda " << lambda;
        }
    }
}

// A DXT1 texture sampled through its decoded shadow gives the texels of
// the S3TC definition (endpoints widened by bit replication, c2 = (2 c0 +
// c1 + 1) / 3, c3 = (c0 + 2 c1 + 1) / 3 for color0 > color1), filtered as
// above; a change noted on the shadow is sampled at the next setup.
TEST(TextureSamplingExact, Dxt1ShadowSamplesTheDecodedTexels) {
    TestTexture dxt(D3DFMT_DXT1, TextureType::Texture2D, 8, 8, 1, 1, 8, 4, 4);
    TestTexture expanded(D3DFMT_A8R8G8B8, TextureType::Texture2D, 8, 8, 1, 1, 4);
    auto widen = [](unsigned v, unsigned bits) { return (v << (8 - bits)) | (v >> (2 * bits - 8)); };
    auto fill = [&](unsigned salt) {
        for (unsigned by = 0; by < 2; ++by) {
            for (unsigned bx = 0; bx < 2; ++bx) {
                const unsigned c0 = 0x8000u + 0x1234u * (bx + 2 * by + salt), c1 = 0x0841u * (3 * bx + by + salt);
                uint8_t* block = dxt.Block(0, 0, bx, by, 0, 8);
                const uint32_t codes = 0x1b6ce4a5u * (bx + 3 * by + 1 + salt);
                block[0] = uint8_t(c0), block[1] = uint8_t(c0 >> 8), block[2] = uint8_t(c1), block[3] = uint8_t(c1 >> 8);
                std::memcpy(block + 4, &codes, 4);
                const unsigned r0 = widen(c0 >> 11, 5), g0 = widen((c0 >> 5) & 63, 6), b0 = widen(c0 & 31, 5);
                const unsigned r1 = widen(c1 >> 11, 5), g1 = widen((c1 >> 5) & 63, 6), b1 = widen(c1 & 31, 5);
                ASSERT_GT(c0, c1);
                const D3DCOLOR palette[4] = {
                    D3DCOLOR(0xff000000u | r0 << 16 | g0 << 8 | b0), D3DCOLOR(0xff000000u | r1 << 16 | g1 << 8 | b1),
                    D3DCOLOR(0xff000000u | ((2 * r0 + r1 + 1) / 3) << 16 | ((2 * g0 + g1 + 1) / 3) << 8 |
                             ((2 * b0 + b1 + 1) / 3)),
                    D3DCOLOR(0xff000000u | ((r0 + 2 * r1 + 1) / 3) << 16 | ((g0 + 2 * g1 + 1) / 3) << 8 |
                             ((b0 + 2 * b1 + 1) / 3))};
                for (unsigned i = 0; i < 16; ++i) {
                    expanded.SetArgb(0, 0, bx * 4 + i % 4, by * 4 + i / 4, 0, palette[(codes >> (2 * i)) & 3]);
                }
            }
        }
    };
    DecodedShadow shadow;
    dxt.view().shadow = &shadow;
    SamplerStates states;
    states.magFilter = states.minFilter = D3DTEXF_LINEAR;
    Random random{99};
    for (unsigned salt = 0; salt < 2; ++salt) {
        fill(salt);
        if (salt) shadow.NoteContentChanged();
        const SamplerSetup s = MakeSampler(dxt.view(), states);
        EXPECT_NE(s.texture, &dxt.view()) << "sampled from the shadow";
        const Reference ref{&expanded, {8, 0}, {8, 0}, {true, true}, false, false};
        for (int trial = 0; trial < 200; ++trial) {
            float u[4], v[4], w[4] = {0, 0, 0, 0};
            for (int l = 0; l < 4; ++l) {
                u[l] = random.Coordinate(-1.0f, 2.0f);
                v[l] = random.Coordinate(-1.0f, 2.0f);
            }
            Float4 out[4];
            SampleQuad(s, u, v, w, out);
            for (int l = 0; l < 4; ++l) {
                EXPECT_TRUE(SameBits(out[l], ref.Bilinear(0, u[l], v[l]))) << "salt " << salt << " lane " << l;
            }
        }
    }
}

// Formats whose channels are no byte / 255 keep float texels: R5G6B5's
// red r / 31, green g / 63.
TEST(TextureSamplingExact, R5G6B5ShadowKeepsTheUnormQuotients) {
    TestTexture t(D3DFMT_R5G6B5, TextureType::Texture2D, 4, 4, 1, 1, 2);
    for (unsigned y = 0; y < 4; ++y)
        for (unsigned x = 0; x < 4; ++x) {
            const uint16_t texel = uint16_t((x * 7 + y) << 11 | (x * 13 + y * 3) << 5 | (31 - x - y));
            std::memcpy(t.Block(0, 0, x, y, 0, 2), &texel, 2);
        }
    DecodedShadow shadow;
    t.view().shadow = &shadow;
    const SamplerSetup s = MakeSampler(t.view(), SamplerStates{});  // point sampling
    EXPECT_NE(s.texture, &t.view());
    for (unsigned y = 0; y < 4; ++y)
        for (unsigned x = 0; x < 4; ++x) {
            const Float4 got = SampleAt(s, (x + 0.5f) / 4, (y + 0.5f) / 4);
            const Float4 want = {float((x * 7 + y) / 31.0), float((x * 13 + y * 3) / 63.0), float((31 - x - y) / 31.0),
                                 1.0f};
            EXPECT_TRUE(SameBits(got, want)) << x << "," << y;
        }
}

}  // namespace
}  // namespace soft9
