// The batch entry SampleQuadsChannels (sample_quad.h): for every quad of
// its mask the bits of the per-quad channel entries (SampleQuadChannels,
// SampleQuadBiasChannels, SampleQuadLodChannels, themselves checked against
// the filtering definition in texture_sampling_channels_test), for the
// others the no-texture value (0, 0, 0, 1), nothing written outside the
// quads' lanes, under both output layouts (the shader's [4][16] lane
// registers: channel stride 16, quad stride 4; the fixed function's
// StageColors per quad: channel stride 4, quad stride 16). Covered: address
// modes (WRAP on power-of-two and other sizes, CLAMP, MIRROR, BORDER), MIP
// NONE / POINT / LINEAR, POINT and mixed filters, A8R8G8B8 (random and
// opaque alpha), X8R8G8B8, a decoded format, volume and cube textures,
// quad counts 1 to 4 and partial masks, NaN / infinite / huge coordinates,
// quads of one batch at different LODs, uniform and per-lane texldb bias /
// texldl LOD, and the AVX2 and SSE2 forms.
//
// The AVX2 form skips the alpha channel's arithmetic where every tap's
// alpha byte is 0xff; by the definition (byte / 255 = 1, and x + f (y - x)
// of ones is 1) such a texture reads alpha 1 exactly, and the SSE2 form
// (which has no such step) gives the same bits as the AVX2 one.
#include "texture_sampling_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace soft9 {
namespace {

using namespace sampling_test;

constexpr float kInf = std::numeric_limits<float>::infinity();
const float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kUnwritten = 12345.0f;

float SomeCoordinate(Random& random, float range) {
    switch (random.Next() % 20) {
        case 0: return kNaN;
        case 1: return kInf;
        case 2: return -kInf;
        case 3: return 1.0e9f;
        case 4: return -3.0e7f;
        case 5: return -0.0f;
        default: return random.Coordinate(-range, range);
    }
}

// A batch's inputs: quad q's lanes at [4q, 4q + 4) of each row.
struct BatchInput {
    float u[16], v[16], w[16], extra[16];
};

// Quad q of the batch: a footprint of 2^scale texels of a `size`-texel
// level 0 (so the batch's quads sit at different LODs), or four unrelated
// coordinates (specials included) one time in five.
void MakeQuad(Random& random, unsigned q, float size, BatchInput* in) {
    if (random.Next() % 5 == 0) {
        for (unsigned l = 0; l < 4; ++l) {
            in->u[4 * q + l] = SomeCoordinate(random, 3.0f);
            in->v[4 * q + l] = SomeCoordinate(random, 3.0f);
            in->w[4 * q + l] = SomeCoordinate(random, 3.0f);
        }
    } else {
        const float u0 = random.Coordinate(-3.0f, 3.0f), v0 = random.Coordinate(-3.0f, 3.0f);
        const float w0 = random.Coordinate(-1.0f, 1.0f);
        const float d = std::exp2(random.Coordinate(-3.0f, 5.0f)) / size;
        const float e = d * random.Coordinate(0.2f, 1.5f);
        for (unsigned l = 0; l < 4; ++l) {
            in->u[4 * q + l] = u0 + float(l & 1) * d;
            in->v[4 * q + l] = v0 + float(l >> 1) * e;
            in->w[4 * q + l] = w0 + float(l) * d;
        }
    }
    // texldb / texldl: the same value in the four lanes (the uniform
    // case), except one quad in three.
    const float common = random.Next() % 11 == 0 ? kNaN : random.Coordinate(-2.0f, 5.0f);
    const bool perLane = random.Next() % 3 == 0;
    for (unsigned l = 0; l < 4; ++l) in->extra[4 * q + l] = perLane ? random.Coordinate(-2.0f, 5.0f) : common;
}

::testing::AssertionResult SameFloatBits(float got, float want) {
    if (FloatBits(got) == FloatBits(want)) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got " << got << " (0x" << std::hex << FloatBits(got) << ") want "
                                         << want << " (0x" << FloatBits(want) << ")";
}

// One batch through SampleQuadsChannels in both layouts, each quad against
// the per-quad entry of lodInput.
void CheckBatch(const SamplerSetup& s, const BatchInput& in, unsigned quadCount, uint32_t quadMask, LodInput lodInput,
                const char* what) {
    // The per-quad results, or (0, 0, 0, 1) outside the mask.
    float want[4][4][4];  // [quad][channel][lane]
    for (unsigned q = 0; q < quadCount; ++q) {
        if (!((quadMask >> q) & 1)) {
            for (unsigned c = 0; c < 4; ++c)
                for (unsigned l = 0; l < 4; ++l) want[q][c][l] = c == 3 ? 1.0f : 0.0f;
            continue;
        }
        const float *u = in.u + 4 * q, *v = in.v + 4 * q, *w = in.w + 4 * q, *x = in.extra + 4 * q;
        switch (lodInput) {
            case LodInput::Implicit: SampleQuadChannels(s, u, v, w, &want[q][0][0], 4); break;
            case LodInput::Bias: SampleQuadBiasChannels(s, u, v, w, x, &want[q][0][0], 4); break;
            case LodInput::Explicit: SampleQuadLodChannels(s, u, v, w, x, &want[q][0][0], 4); break;
        }
    }
    SampleBatchLanes lanes;
    lanes.u = in.u, lanes.v = in.v, lanes.w = in.w;
    lanes.lod = lodInput == LodInput::Implicit ? nullptr : in.extra;

    // The shader's layout: [4][16] with a lane of margin either side.
    float shader[4][18];
    for (auto& row : shader)
        for (float& x : row) x = kUnwritten;
    lanes.out = &shader[0][1];
    lanes.channelStride = 18;
    lanes.quadStride = 4;
    SampleQuadsChannels(s, quadCount, quadMask, lodInput, lanes);

    // The fixed function's: one StageColors (4 x 4) per quad, with a gap
    // of 4 floats between quads.
    float stage[4][20];
    for (auto& block : stage)
        for (float& x : block) x = kUnwritten;
    lanes.out = &stage[0][0];
    lanes.channelStride = 4;
    lanes.quadStride = 20;
    SampleQuadsChannels(s, quadCount, quadMask, lodInput, lanes);

    for (unsigned q = 0; q < quadCount; ++q) {
        for (unsigned c = 0; c < 4; ++c) {
            for (unsigned l = 0; l < 4; ++l) {
                EXPECT_TRUE(SameFloatBits(shader[c][1 + 4 * q + l], want[q][c][l]))
                    << what << ": quad " << q << " of " << quadCount << " mask " << quadMask << " channel " << c
                    << " lane " << l << " (lane registers)";
                EXPECT_TRUE(SameFloatBits(stage[q][4 * c + l], want[q][c][l]))
                    << what << ": quad " << q << " of " << quadCount << " mask " << quadMask << " channel " << c
                    << " lane " << l << " (StageColors)";
            }
        }
    }
    for (unsigned c = 0; c < 4; ++c) {
        for (unsigned i = 0; i < 18; ++i) {
            if (i == 0 || i >= 1 + 4 * quadCount) {
                EXPECT_EQ(shader[c][i], kUnwritten) << what << ": wrote outside the batch's lanes";
            }
        }
    }
    for (unsigned q = 0; q < 4; ++q) {
        for (unsigned i = 0; i < 20; ++i) {
            if (q >= quadCount || i >= 16) {
                EXPECT_EQ(stage[q][i], kUnwritten) << what << ": wrote outside its quads";
            }
        }
    }
}

// Random batches: every quad count, full and partial masks, the three LOD
// inputs.
void CheckBatches(const SamplerSetup& s, Random& random, float size, int batches, const char* what) {
    for (int b = 0; b < batches; ++b) {
        BatchInput in;
        for (unsigned q = 0; q < 4; ++q) MakeQuad(random, q, size, &in);
        const unsigned quadCount = 1 + random.Next() % 4;
        const uint32_t quadMask = b % 3 == 0 ? random.Next() & 0xF : 0xF;  // bits beyond quadCount are ignored
        const LodInput lodInput = LodInput(b % 3);
        CheckBatch(s, in, quadCount, quadMask, lodInput, what);
    }
}

// alpha: 0 random, 1 every texel 0xff, 2 0xff but in about one texel in 40.
void FillRandom(TestTexture& t, const Size& size, Random& random, int alpha) {
    for (unsigned level = 0, w = size.width, h = size.height; level < size.levels; ++level) {
        for (unsigned y = 0; y < h; ++y) {
            for (unsigned x = 0; x < w; ++x) {
                D3DCOLOR c = random.Next();
                if (alpha == 1 || (alpha == 2 && random.Next() % 40 != 0)) c |= 0xff000000u;
                t.SetArgb(0, level, x, y, 0, c);
            }
        }
        w = w > 1 ? w / 2 : 1, h = h > 1 ? h / 2 : 1;
    }
}

// The quad-uniform 2-D cases (LINEAR filters) and their neighbours.
void TwoDimensionalBatchesBody() {
    Random random{97};
    const Size sizes[] = {{16, 8, 5}, {12, 7, 4}, {1, 4, 3}, {256, 256, 9}};
    const DWORD modes[] = {D3DTADDRESS_WRAP, D3DTADDRESS_CLAMP, D3DTADDRESS_MIRROR};
    for (D3DFORMAT format : {D3DFMT_A8R8G8B8, D3DFMT_X8R8G8B8}) {
        for (int alpha = 0; alpha < (format == D3DFMT_A8R8G8B8 ? 3 : 1); ++alpha) {
            for (const Size& size : sizes) {
                TestTexture t(format, TextureType::Texture2D, size.width, size.height, 1, size.levels, 4);
                FillRandom(t, size, random, alpha);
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
                            CheckBatches(s, random, float(size.width), 12, "2-D linear");
                        }
                    }
                }
            }
        }
    }
}
TEST(TextureSamplingBatch, TwoDimensionalBatchesEqualThePerQuadEntry) { UnderEveryForm(&TwoDimensionalBatchesBody); }

// Every other sampler state and texture type: the batch's per-quad path.
void OtherStatesBody() {
    Random random{4242};
    struct Case {
        D3DFORMAT format;
        TextureType type;
        unsigned blockBytes;
    };
    const Case cases[] = {{D3DFMT_A8R8G8B8, TextureType::Texture2D, 4}, {D3DFMT_X8R8G8B8, TextureType::Volume, 4},
                          {D3DFMT_A8R8G8B8, TextureType::Cube, 4}, {D3DFMT_R5G6B5, TextureType::Texture2D, 2}};
    for (const Case& c : cases) {
        const unsigned depth = c.type == TextureType::Volume ? 4 : 1;
        TestTexture t(c.format, c.type, 8, 8, depth, 3, c.blockBytes);
        const unsigned faces = c.type == TextureType::Cube ? 6 : 1;
        for (unsigned f = 0; f < faces; ++f) {
            for (unsigned level = 0; level < 3; ++level) {
                const TextureLevelView& lv = t.view().levels[f][level];
                for (size_t i = 0; i < lv.slicePitch * lv.depth; ++i)
                    const_cast<uint8_t*>(lv.data)[i] = uint8_t(random.Next());
            }
        }
        for (int trial = 0; trial < 60; ++trial) {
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
            CheckBatches(s, random, 8.0f, 3, "other states");
        }
    }
}
TEST(TextureSamplingBatch, OtherStatesEqualThePerQuadEntry) { UnderEveryForm(&OtherStatesBody); }

// An opaque A8R8G8B8 texture reads alpha 1 exactly (255 / 255, and lerps
// of ones), and the AVX2 form gives the SSE2 form's bits on it and on a
// texture with a few transparent texels among opaque ones (where some
// taps' alpha bytes are 0xff and others not).
TEST(TextureSamplingBatch, OpaqueTapsReadAlphaOneInEveryForm) {
    Random random{7};
    const Size size{32, 32, 6};
    for (int alpha : {1, 2}) {
        TestTexture t(D3DFMT_A8R8G8B8, TextureType::Texture2D, size.width, size.height, 1, size.levels, 4);
        FillRandom(t, size, random, alpha);
        for (DWORD mip : {D3DTEXF_NONE, D3DTEXF_LINEAR}) {
            for (DWORD mode : {D3DTADDRESS_WRAP, D3DTADDRESS_CLAMP}) {
                SamplerStates states;
                states.magFilter = states.minFilter = D3DTEXF_LINEAR;
                states.mipFilter = mip;
                states.addressU = states.addressV = mode;
                const SamplerSetup s = MakeSampler(t.view(), states);
                const bool avx2 = UseSampleQuadAvx2(true);
                for (int b = 0; b < 400; ++b) {
                    BatchInput in;
                    for (unsigned q = 0; q < 4; ++q) MakeQuad(random, q, float(size.width), &in);
                    SampleBatchLanes lanes;
                    lanes.u = in.u, lanes.v = in.v, lanes.w = in.w;
                    float first[4][16], second[4][16];
                    lanes.out = &first[0][0];
                    lanes.channelStride = 16;
                    lanes.quadStride = 4;
                    UseSampleQuadAvx2(avx2);
                    SampleQuadsChannels(s, 4, 0xF, LodInput::Implicit, lanes);
                    UseSampleQuadAvx2(false);
                    lanes.out = &second[0][0];
                    SampleQuadsChannels(s, 4, 0xF, LodInput::Implicit, lanes);
                    for (unsigned l = 0; l < 16; ++l) {
                        if (alpha == 1) {
                            EXPECT_TRUE(SameFloatBits(first[3][l], 1.0f)) << "lane " << l;
                        }
                        for (unsigned c = 0; c < 4; ++c) {
                            EXPECT_TRUE(SameFloatBits(first[c][l], second[c][l]))
                                << "alpha " << alpha << " channel " << c << " lane " << l;
                        }
                    }
                }
                UseSampleQuadAvx2(true);
            }
        }
    }
}

// A sampler without a texture reads (0, 0, 0, 1) in every quad.
TEST(TextureSamplingBatch, InvalidSamplerGivesOpaqueBlack) {
    const SamplerSetup s;
    float coords[16] = {};
    float out[4][16];
    SampleBatchLanes lanes;
    lanes.u = lanes.v = lanes.w = coords;
    lanes.out = &out[0][0];
    lanes.channelStride = 16;
    lanes.quadStride = 4;
    SampleQuadsChannels(s, 4, 0xF, LodInput::Implicit, lanes);
    for (unsigned c = 0; c < 4; ++c)
        for (unsigned l = 0; l < 16; ++l) EXPECT_TRUE(SameFloatBits(out[c][l], c == 3 ? 1.0f : 0.0f));
}

}  // namespace
}  // namespace soft9
